#include <splice/formats/files.hpp>

#include <string_view>

#include <sys/stat.h>

#include <splice/formats/errors.hpp>
#include <splice/formats/input.hpp>
#include <splice/formats/output.hpp>

namespace splice::formats {

std::string read_binary(const std::string& path, std::size_t limit) {
    LineReader in(path);
    return in.read_all(limit);
}

std::string read_png_file(const std::string& path, long long max_pixels) {
    LineReader in(path);
    std::string_view head = in.peek();
    if (head.substr(0, 8) != std::string_view("\x89PNG\r\n\x1A\n", 8))
        throw Error(kExitData, display_name(path) + ": not a PNG file (it does not start with the PNG signature)");
    double most = 4.1 * static_cast<double>(max_pixels > 0 ? max_pixels : 0) + (1u << 20);
    std::size_t limit = most >= 4e9 ? std::size_t(4e9) : static_cast<std::size_t>(most);
    try {
        return in.read_all(limit);
    } catch (const Error& e) {
        if (e.exit_code() != kExitData) throw;
        throw SettingError(kExitData, Setting::max_pixels, std::to_string(max_pixels),
                           {display_name(path) + ": larger than a PNG of ", Setting::max_pixels,
                            " pixels can be (" + std::to_string(limit) + " bytes)"});
    }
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
