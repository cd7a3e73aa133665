// The real file system behind system_files() (include_files.hpp). This file
// names no namespace splice: <fcntl.h> declares a function of that name.
#include "include_system.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <string>

namespace splice_system {

namespace {

int kind_of(mode_t m) { return S_ISREG(m) ? 0 : S_ISDIR(m) ? 1 : 2; }

}  // namespace

int working_directory(std::string& out) {
    char* p = ::realpath(".", nullptr);
    if (!p) return errno;
    out = p;
    std::free(p);
    return 0;
}

int real_path(const std::string& path, std::string& out) {
    char* p = ::realpath(path.c_str(), nullptr);
    if (!p) return errno;
    out = p;
    std::free(p);
    return 0;
}

int identify(const std::string& path, int& kind, unsigned long long& dev, unsigned long long& ino) {
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0) return errno;
    kind = kind_of(st.st_mode);
    dev = st.st_dev;
    ino = st.st_ino;
    return 0;
}

// O_NOFOLLOW: a last component swapped for a link since the check is ELOOP;
// O_NONBLOCK: a FIFO swapped in never blocks the open. The opened file's own
// path (/proc/self/fd) is what the caller compares with the path it checked.
int read_file(const std::string& real, std::size_t limit, ReadResult& out) {
    int fd = ::open(real.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) return errno;
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        int e = errno;
        ::close(fd);
        return e;
    }
    out.kind = kind_of(st.st_mode);
    out.dev = st.st_dev;
    out.ino = st.st_ino;
    char link[PATH_MAX + 1];
    std::string self = "/proc/self/fd/" + std::to_string(fd);
    ssize_t n = ::readlink(self.c_str(), link, PATH_MAX);
    out.opened = n > 0 ? std::string(link, static_cast<std::size_t>(n)) : std::string();
    if (out.kind != 0) {
        ::close(fd);
        return 0;
    }
    std::size_t size = st.st_size > 0 ? static_cast<std::size_t>(st.st_size) : 0;
    if (size > limit) {
        out.too_large = true;
        ::close(fd);
        return 0;
    }
    out.data.resize(size + 1);
    std::size_t got = 0;
    for (;;) {
        if (got == out.data.size()) {
            if (got > limit) break;
            out.data.resize(std::min(out.data.size() * 2 + 1, limit + 1));
        }
        ssize_t r = ::read(fd, out.data.data() + got, out.data.size() - got);
        if (r < 0) {
            if (errno == EINTR) continue;
            int e = errno;
            ::close(fd);
            return e;
        }
        if (r == 0) break;
        got += static_cast<std::size_t>(r);
    }
    ::close(fd);
    if (got > limit) {
        out.too_large = true;
        out.data.clear();
        return 0;
    }
    out.data.resize(got);
    return 0;
}

}  // namespace splice_system
