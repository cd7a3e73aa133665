#include <splice/formats/files.hpp>

#include <sys/stat.h>

#include <splice/formats/errors.hpp>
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

void refuse_overwriting(const std::string& target, const std::vector<std::string>& inputs) {
    struct stat t;
    if (target.empty() || target == "-" || ::stat(target.c_str(), &t) != 0) return;
    for (const auto& in : inputs) {
        struct stat s;
        if (in.empty() || in == "-" || ::stat(in.c_str(), &s) != 0) continue;
        if (s.st_dev == t.st_dev && s.st_ino == t.st_ino)
            throw Error(kExitCantCreate, display_name(target) + ": refusing to overwrite the input file");
    }
}

void write_atomically(const std::string& path, const std::string& bytes, const std::string& input) {
    Output out(path, false, input);
    out.write(bytes);
    out.commit();
}

}  // namespace splice::formats
