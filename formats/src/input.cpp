#include <splice/formats/input.hpp>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>
#include <cstdio>
#include <cstdint>
#include <sys/stat.h>
#include <unistd.h>

#include <splice/ascii.hpp>
#include <splice/formats/bezier_reader.hpp>
#include <splice/formats/errors.hpp>
#include <splice/formats/huge_pages.hpp>
#include <splice/formats/path_data.hpp>

#include "byte_buffer.hpp"

namespace splice::formats {

std::string display_name(const std::string& path) { return path == "-" ? "<stdin>" : path; }

bool has_extension(std::string_view path, std::string_view ext) {
    if (path.size() < ext.size()) return false;
    for (std::size_t i = 0; i < ext.size(); ++i) {
        if (ascii_lower(path[path.size() - ext.size() + i]) != ext[i]) return false;
    }
    return true;
}

namespace {

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

}  // namespace

bool is_wide_text(std::string_view t) {
    auto u = [&](std::size_t i) { return i < t.size() ? static_cast<unsigned char>(t[i]) : 0x100u; };
    return (u(0) == 0xFE && u(1) == 0xFF) || (u(0) == 0xFF && u(1) == 0xFE) ||
           (u(0) == 0 && u(1) == 0 && u(2) == 0xFE && u(3) == 0xFF) || (u(0) == '<' && u(1) == 0) ||
           (u(0) == 0 && u(1) == '<') || (u(0) == 0 && u(1) == 0 && u(2) == 0);
}

InputKind sniff_input(const std::string& path, LineReader& in) {
    if (has_extension(path, ".svg")) return InputKind::svg;
    if (has_extension(path, ".pdf")) return InputKind::pdf;
    if (has_extension(path, ".png")) return InputKind::png;
    std::string_view head = in.peek();
    if (is_wide_text(head)) throw Error(kExitData, located(display_name(path), 1, 1, kWideTextMessage));
    if (starts_with(head, "\xEF\xBB\xBF")) head.remove_prefix(3);
    if (starts_with(head, "\x89PNG\r\n\x1A\n")) return InputKind::png;
    std::string_view text = head;
    while (!text.empty() && PathCursor::is_wsp(text.front())) text.remove_prefix(1);
    if (starts_with(text, "%PDF-")) return InputKind::pdf;
    if (starts_with(text, "<")) return InputKind::svg;
    if (looks_like_bezier(head)) return InputKind::bezier;
    return InputKind::pts;
}

const char* input_kind_name(InputKind kind) {
    switch (kind) {
        case InputKind::svg: return "SVG";
        case InputKind::pdf: return "PDF";
        case InputKind::png: return "PNG";
        case InputKind::bezier: return "Bézier text";
        case InputKind::pts: break;
    }
    return ".pts";
}

LineReader::LineReader(const std::string& path) : name_(display_name(path)) {
    if (path == "-") {
        fd_ = STDIN_FILENO;
    } else {
        // <fcntl.h> declares a function named splice, which would clash with
        // our namespace; fopen gives the same descriptor.
        file_ = std::fopen(path.c_str(), "rbe");
        if (!file_) throw Error(kExitNoInput, name_ + ": cannot open: " + std::strerror(errno));
        fd_ = fileno(file_);
        struct stat st {};
        if (fstat(fd_, &st) == 0 && S_ISDIR(st.st_mode)) {
            std::fclose(file_);
            file_ = nullptr;
            fd_ = -1;
            throw Error(kExitNoInput, name_ + ": cannot read: is a directory");
        }
        // A small regular file gets a buffer of its size (plus the byte that
        // sees end of file): a figure's input then never costs a 256 KiB mmap.
        if (S_ISREG(st.st_mode) && st.st_size >= 0 && st.st_size < (256 << 10)) {
            resize_buffer(buf_, buf_size_, std::max<std::size_t>(static_cast<std::size_t>(st.st_size) + 1, 4u << 10), 0);
            return;
        }
    }
    resize_buffer(buf_, buf_size_, 256u << 10, 0);
}

LineReader::LineReader(std::string name, std::string_view data) : name_(std::move(name)), eof_(true) {
    resize_buffer(buf_, buf_size_, data.size(), 0);
    if (!data.empty()) std::memcpy(buf_.get(), data.data(), data.size());
    end_ = buf_size_;
    if (buf_size_ > kMaxLine) {
        // Keep the line-length rule of file inputs: find a line longer than the limit.
        std::size_t start = 0;
        long long line = 1;
        for (std::size_t i = 0; i <= buf_size_; ++i) {
            if (i == buf_size_ || buf_[i] == '\n') {
                if (i - start > kMaxLine) throw Error(kExitData, located(name_, line, 1, "line longer than 64 MiB"));
                start = i + 1;
                ++line;
            }
        }
    }
}

std::size_t LineReader::file_size() const {
    struct stat st {};
    if (!file_ || fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode) || st.st_size < 0) return 0;
    return static_cast<std::size_t>(st.st_size);
}

LineReader::~LineReader() {
    if (file_) std::fclose(file_);
}

// Appends more input after end_; false at end of input.
bool LineReader::fill() {
    if (eof_) return false;
    if (begin_ > 0 && begin_ == end_) begin_ = end_ = 0;
    if (end_ == buf_size_) {
        if (begin_ > 0) {
            std::memmove(buf_.get(), buf_.get() + begin_, end_ - begin_);
            end_ -= begin_;
            begin_ = 0;
        } else {
            if (buf_size_ >= kMaxLine)
                throw Error(kExitData, located(name_, line_no_ + 1, 1, "line longer than 64 MiB"));
            resize_buffer(buf_, buf_size_, buf_size_ * 2, end_);
        }
    }
    for (;;) {
        ssize_t n = read(fd_, buf_.get() + end_, buf_size_ - end_);
        if (n < 0) {
            if (errno == EINTR) continue;
            int e = errno;
            throw Error(e == EISDIR ? kExitNoInput : kExitIo, name_ + ": read error: " + std::strerror(e));
        }
        if (n == 0) {
            eof_ = true;
            return false;
        }
        end_ += static_cast<std::size_t>(n);
        return true;
    }
}

std::string_view LineReader::peek() {
    // Enough to sniff a format: the first line that is not blank or a
    // comment, complete with its newline (at most 512 bytes are waited for,
    // or the whole input if it is shorter). Never waits for more, so a pipe
    // that delivers a few lines is not stalled.
    auto enough = [this] {
        if (end_ - begin_ >= 512) return true;
        std::size_t i = begin_;
        if (end_ - i >= 3 && std::memcmp(buf_.get() + i, "\xEF\xBB\xBF", 3) == 0) i += 3;
        for (;;) {
            while (i < end_ && (buf_[i] == ' ' || buf_[i] == '\t' || buf_[i] == '\r')) ++i;
            if (i >= end_) return false;
            const void* nl = std::memchr(buf_.get() + i, '\n', end_ - i);
            if (!nl) return false;
            std::size_t stop = static_cast<std::size_t>(static_cast<const char*>(nl) - buf_.get());
            if (stop > i && buf_[i] != '#') return true;  // a data line, complete
            i = stop + 1;
        }
    };
    while (!enough() && fill()) {}
    return {buf_.get() + begin_, end_ - begin_};
}

bool LineReader::next(std::string_view& line) {
    std::size_t searched = 0;  // bytes after begin_ known to hold no newline
    for (;;) {
        const char* base = buf_.get() + begin_;
        std::size_t avail = end_ - begin_;
        const char* nl = avail > searched
                             ? static_cast<const char*>(std::memchr(base + searched, '\n', avail - searched))
                             : nullptr;  // (an empty in-memory input has no buffer at all)
        std::size_t len;
        if (nl) {
            len = static_cast<std::size_t>(nl - base);
        } else {
            searched = avail;
            if (fill()) continue;  // fill() keeps offsets relative to begin_
            if (avail == 0) return false;
            len = avail;  // a last line without a newline
        }
        std::size_t b = begin_, e = begin_ + len;
        begin_ = nl ? e + 1 : e;
        if (e > b && buf_[e - 1] == '\r') --e;
        if (!started_) {
            started_ = true;
            if (e - b >= 3 && std::memcmp(buf_.get() + b, "\xEF\xBB\xBF", 3) == 0) b += 3;
        }
        ++line_no_;
        line = std::string_view(buf_.get() + b, e - b);
        return true;
    }
}

std::string LineReader::read_all(std::size_t limit) {
    std::string all;
    std::size_t held = end_ - begin_;
    // A regular file's size is known: read straight into one buffer of that
    // size (no copy through buf_), then on until the end in case it grew.
    struct stat st {};
    if (file_ && fstat(fd_, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
        off_t at = lseek(fd_, 0, SEEK_CUR);
        std::size_t size = static_cast<std::size_t>(st.st_size);
        std::size_t left = at >= 0 && static_cast<std::size_t>(at) < size ? size - static_cast<std::size_t>(at) : 0;
        std::size_t want = held + left;
        if (want > limit) want = limit + 1;  // enough to know it is too large
        all.reserve(want + 1);
        advise_huge_pages(all.data(), all.capacity());  // a 48 MB SVG: 24 faults, not 12,000
        all.resize(want);
        std::memcpy(all.data(), buf_.get() + begin_, std::min(held, want));
        std::size_t got = std::min(held, want);
        while (got < want && !eof_) {
            ssize_t n = read(fd_, all.data() + got, want - got);
            if (n < 0) {
                if (errno == EINTR) continue;
                int e = errno;
                throw Error(e == EISDIR ? kExitNoInput : kExitIo, name_ + ": read error: " + std::strerror(e));
            }
            if (n == 0) eof_ = true;
            got += static_cast<std::size_t>(n);
        }
        all.resize(got);
        begin_ = end_ = 0;
    } else {
        all.append(buf_.get() + begin_, held);
        begin_ = end_ = 0;
    }
    while (!eof_) {
        if (all.size() > limit) break;
        if (!fill()) break;
        all.append(buf_.get(), end_);
        begin_ = end_ = 0;
    }
    if (all.size() > limit)
        throw SettingError(kExitData, Setting::max_input_size, std::to_string(limit),
                           {name_ + ": input larger than the limit of " + std::to_string(limit) + " bytes (raise it with ",
                            Setting::max_input_size, ")"});
    return all;
}

}  // namespace splice::formats
