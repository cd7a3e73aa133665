// Input: files and standard input, read in chunks and split into lines.
//
// "-" is standard input, shown as "<stdin>" in messages. A missing or
// unreadable input is Error 66; a read error later is 74. Lines end at LF;
// a CR before the LF is dropped; a UTF-8 byte-order mark at the start of the
// input is skipped. Memory is one buffer, grown only for very long lines (up
// to kMaxLine; longer lines are an error).
#pragma once

#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>


namespace splice::formats {

class LineReader {
public:
    static constexpr std::size_t kMaxLine = 64u << 20;
    // The default limit for inputs read whole (SVG, PDF): max_input_size.
    static constexpr std::size_t kDefaultMaxInput = 64u << 20;

    explicit LineReader(const std::string& path);
    // Reads from memory (tests, fuzzers); `name` is shown in messages.
    LineReader(std::string name, std::string_view data);
    ~LineReader();
    LineReader(const LineReader&) = delete;
    LineReader& operator=(const LineReader&) = delete;

    // The next line without its end; false at the end of the input.
    bool next(std::string_view& line);
    long long line_number() const { return line_no_; }
    const std::string& name() const { return name_; }
    // The first bytes of the input (for format sniffing), without consuming
    // them: up to and including the first line that is not blank or a
    // comment (or 512 bytes, or the whole input if shorter); reads no more
    // than needed for that.
    std::string_view peek();
    // The whole remaining input (for formats that need it all, e.g. SVG).
    // More than `limit` bytes is a SettingError (65, max_input_size), found
    // before reading much past it.
    std::string read_all(std::size_t limit);
    // The size of a regular file being read; 0 for anything else (stdin, pipes, memory).
    std::size_t file_size() const;

private:
    bool fill();

    std::string name_;
    int fd_ = -1;  // -1: in-memory input, all of it already in buf_
    std::FILE* file_ = nullptr;
    bool eof_ = false;
    bool started_ = false;
    std::unique_ptr<char[]> buf_;  // buf_size_ bytes, grown without zeroing (input.cpp)
    std::size_t buf_size_ = 0;
    std::size_t begin_ = 0, end_ = 0;
    long long line_no_ = 0;
};

// The name shown for a path in messages ("-" → "<stdin>").
std::string display_name(const std::string& path);

// Whether `path` ends in `ext` (lower case, with its dot), ignoring case: the
// one extension test for inputs and outputs.
bool has_extension(std::string_view path, std::string_view ext);

// What an input holds. Every command asks sniff_input, so they all agree.
enum class InputKind { pts, bezier, svg, pdf, png };

// The kind of an input, from its name and first bytes (LineReader::peek, not
// consumed). In order: the extension .svg, .pdf or .png (any case) decides;
// else, after a UTF-8 BOM, the PNG signature is PNG; after blanks too, "%PDF-"
// is PDF and '<' is SVG (an XML declaration, a DOCTYPE, a comment or <svg>);
// a first data line of exactly eight numbers is the Bézier text of
// `convert --to bezier` (see looks_like_bezier); anything else is .pts.
// Wide text (is_wide_text) without one of those extensions is refused
// here (65, at 1:1), so stdin and .pts files say what is wrong.
InputKind sniff_input(const std::string& path, LineReader& in);

// Whether text starts like UTF-16 or UTF-32 (a BOM of either, or a NUL byte
// beside '<' or among the first three bytes): splice reads UTF-8 only, and
// every reader refuses such text with the same message, located at 1:1.
bool is_wide_text(std::string_view head);
inline constexpr const char* kWideTextMessage =
    "UTF-16 or UTF-32 text; splice reads UTF-8 (convert it with iconv -t UTF-8)";

// "SVG", "PDF", "PNG", "Bézier text", ".pts": for messages.
const char* input_kind_name(InputKind kind);

}  // namespace splice::formats
