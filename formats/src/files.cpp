#include <splice/formats/files.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include <sys/stat.h>
#include <unistd.h>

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

namespace {

// `path` made absolute and resolved: the longest leading part that exists
// through realpath (symbolic links, "..", "."), the rest appended with "."
// and ".." applied to the text. Two names of one file that does not exist
// yet resolve alike ("out/../out/a.png" and "out/a.png").
std::string resolved_path(const std::string& path) {
    std::string abs = path;
    if (abs.empty() || abs[0] != '/') {
        char* cwd = getcwd(nullptr, 0);
        abs = std::string(cwd ? cwd : ".") + "/" + path;
        std::free(cwd);
    }
    // Split where the existing part ends.
    std::string head = abs, tail;
    for (;;) {
        if (char* real = realpath(head.c_str(), nullptr)) {
            head = real;
            std::free(real);
            break;
        }
        auto slash = head.rfind('/');
        if (slash == std::string::npos || slash == 0) {
            tail = head.substr(slash == 0 ? 1 : 0) + (tail.empty() ? "" : "/" + tail);
            head = "/";
            break;
        }
        tail = head.substr(slash + 1) + (tail.empty() ? "" : "/" + tail);
        head.resize(slash);
    }
    std::vector<std::string> parts;
    auto add = [&](std::string_view text) {
        std::size_t at = 0;
        while (at <= text.size()) {
            std::size_t end = std::min(text.find('/', at), text.size());
            std::string_view part = text.substr(at, end - at);
            if (part == "..") {
                if (!parts.empty()) parts.pop_back();
            } else if (!part.empty() && part != ".") {
                parts.emplace_back(part);
            }
            at = end + 1;
        }
    };
    add(head);
    add(tail);
    std::string out;
    for (const auto& part : parts) out += "/" + part;
    return out.empty() ? "/" : out;
}

bool usable(const std::string& name) { return !name.empty() && name != "-"; }

}  // namespace

bool same_file(const std::string& a, const std::string& b) {
    if (!usable(a) || !usable(b)) return false;
    struct stat sa, sb;
    bool ea = ::stat(a.c_str(), &sa) == 0, eb = ::stat(b.c_str(), &sb) == 0;
    if (ea && eb) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    if (ea != eb) return false;  // one exists, the other not: two files (a dangling link is the latter)
    return a == b || resolved_path(a) == resolved_path(b);
}

const std::string* same_file_among(const struct stat& st, const std::vector<std::string>& files) {
    for (const auto& f : files) {
        struct stat s;
        if (usable(f) && ::stat(f.c_str(), &s) == 0 && s.st_dev == st.st_dev && s.st_ino == st.st_ino) return &f;
    }
    return nullptr;
}

void refuse_overwriting(const std::string& target, const std::vector<std::string>& inputs) {
    if (!usable(target) || std::none_of(inputs.begin(), inputs.end(), usable)) return;
    struct stat t;
    if (::stat(target.c_str(), &t) != 0) return;  // an input exists: a target that does not is none of them
    if (!S_ISREG(t.st_mode)) return;  // a device or FIFO (/dev/null, /dev/stdout) is written, never replaced
    if (const std::string* in = same_file_among(t, inputs))
        throw Error(kExitUsage, display_name(target) + ": refusing to overwrite the input file" +
                                    (*in == target ? std::string() : " " + display_name(*in) + " (the same file)"));
}

void make_dirs(const std::string& path) {
    std::string cur;
    for (std::size_t i = 0; i <= path.size(); ++i) {
        if (i == path.size() || path[i] == '/') {
            if (!cur.empty() && ::mkdir(cur.c_str(), 0777) != 0) {
                int err = errno;
                struct stat st {};
                if (err == EEXIST && ::stat(cur.c_str(), &st) == 0 && !S_ISDIR(st.st_mode)) err = ENOTDIR;
                if (err != EEXIST) throw Error(kExitCantCreate, cur + ": cannot create directory: " + std::strerror(err));
            }
        }
        if (i < path.size()) cur += path[i];
    }
}

void write_atomically(const std::string& path, const std::string& bytes, const std::string& input) {
    Output out(path, false, input);
    out.write(bytes);
    out.commit();
}

}  // namespace splice::formats
