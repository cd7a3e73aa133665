#include <splice/formats/files.hpp>

#include <sys/stat.h>

#include <splice/formats/input.hpp>
#include <splice/formats/output.hpp>

namespace splice::formats {

std::string read_binary(const std::string& path, std::size_t limit) {
    LineReader in(path);
    return in.read_all(limit);
}

bool file_exists(const std::string& path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0;
}

void write_atomically(const std::string& path, const std::string& bytes, const std::string& input) {
    Output out(path, false, input);
    out.write(bytes);
    out.commit();
}

}  // namespace splice::formats
