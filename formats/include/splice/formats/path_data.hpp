// SVG path data (the `d` attribute): the whole SVG 1.1 / SVG 2 grammar, in
// three layers, each testable alone:
//
//  1. Tokens (PathCursor): numbers in SVG's grammar (`.5`, `1.`, `1e-3`,
//     `+1`, packed as in `M1.5.5-.5-.5`), arc flags as single characters
//     (so `a1 1 0 00 1 1` reads), comma-whitespace separators. Numbers are
//     converted exactly (correctly rounded) without locale: a fast path for
//     up to 19 digits and |exponent| ≤ 22, std::from_chars otherwise.
//  2. Faithful commands (PathParser): the commands as written, with their
//     byte offset, relative flag and arguments; implicit repetition made
//     explicit (the second pair of `M 1 2 3 4` is an implicit `L`).
//  3. Simplified absolute geometry (parse_path → PathSink): M, L, C and Z
//     only. Relative → absolute; H/V → L; Q/T → C by exact elevation; S/T
//     reflect the previous control point only after C/S (resp. Q/T), else
//     use the current point; A → C through lib's arc.hpp; after Z the
//     current point is the subpath's start, so `Z m 1 1` moves relative to it,
//     and a drawing command after Z starts a new subpath there.
//
// Errors follow SVG's rule: everything up to the last complete command is
// delivered, then parsing stops and the error (byte offset inside the
// attribute + message) is returned; callers decide whether it is a warning
// or an error. The work is linear in the input and needs O(1) memory.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <splice/arc.hpp>
#include <splice/cubic_bezier.hpp>
#include <splice/formats/errors.hpp>  // column_of, for PathError's offset
#include <splice/vec2.hpp>

namespace splice::formats {

struct PathError {
    std::size_t offset = 0;  // byte offset in the attribute value
    std::string message;
};

// ---- layer 1 ----

class PathCursor {
public:
    explicit PathCursor(std::string_view s) : p_(s.data()), begin_(s.data()), end_(s.data() + s.size()) {}
    bool at_end() const { return p_ == end_; }
    char peek() const { return *p_; }
    std::size_t offset() const { return static_cast<std::size_t>(p_ - begin_); }
    void advance() { ++p_; }
    void skip_wsp() {
        while (p_ != end_ && is_wsp(*p_)) ++p_;
    }
    // wsp* [',' wsp*]; true when a comma was consumed.
    bool skip_comma_wsp() {
        skip_wsp();
        if (p_ != end_ && *p_ == ',') {
            ++p_;
            skip_wsp();
            return true;
        }
        return false;
    }
    bool at_number_start() const {
        if (p_ == end_) return false;
        char c = *p_;
        return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
    }
    // A number in SVG's grammar; false (cursor unchanged) when there is none.
    // Sets *out_of_range for a well-formed number beyond the double range.
    bool number(double& out, bool* out_of_range = nullptr);
    // A flag: exactly one '0' or '1'.
    bool flag(bool& out) {
        if (p_ != end_ && (*p_ == '0' || *p_ == '1')) {
            out = *p_++ == '1';
            return true;
        }
        return false;
    }
    static constexpr bool is_wsp(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

private:
    const char* p_;
    const char* begin_;
    const char* end_;
};

// ---- layer 2 ----

struct PathCommand {
    char letter = 0;         // as written (an implicit repeat has its command's letter; after M it is L)
    bool implicit = false;   // repeated without a letter
    std::size_t offset = 0;  // of the letter, or of the first number of an implicit repeat
    int nargs = 0;
    double args[7] = {};     // A: rx ry φ large-arc sweep x y (flags as 0/1)

    bool relative() const { return letter >= 'a'; }
    char upper() const { return relative() ? static_cast<char>(letter - 32) : letter; }
};

// Number of arguments of a command letter (either case); -1 if not a command.
int path_arg_count(char letter);

class PathParser {
public:
    explicit PathParser(std::string_view d) : cur_(d), text_(d) {}
    // The next command; false at the end of the data or at an error.
    bool next(PathCommand& cmd);
    const std::optional<PathError>& error() const { return error_; }

private:
    bool fail(std::string message);
    std::string found() const;

    PathCursor cur_;
    std::string_view text_;
    char last_ = 0;
    bool done_ = false;
    bool need_number_ = false;  // a comma ended the previous command
    std::optional<PathError> error_;
};

// ---- layer 3 ----

class PathSink {
public:
    virtual ~PathSink() = default;
    virtual void move_to(Vec2 p) = 0;
    virtual void line_to(Vec2 p) = 0;
    virtual void cubic_to(Vec2 c1, Vec2 c2, Vec2 p) = 0;
    virtual void close() = 0;
    // An elliptic arc (A) as the data wrote it, for a sink that can write it
    // back as one (MinPathOut): `pieces` are the cubics every other sink
    // receives instead (empty when the arc draws nothing). The arc's start
    // is the current point.
    virtual bool keeps_arcs() const { return false; }
    virtual void arc_to(const ArcParams& /*arc*/, std::span<const CubicBezier> /*pieces*/) {}
    // After an arc sent as cubic_to pieces (keeps_arcs() false): the last
    // `count` cubics are within `error` of the true arc (ArcResult::error,
    // in this sink's coordinates), for a sink that accounts for it (MinPathOut).
    virtual void approximated(std::size_t /*count*/, double /*error*/) {}
};

struct PathOptions {
    // Arc pieces: at most 90°; with a tolerance > 0 also within this distance
    // (in the coordinates of the data) of the true arc. See arc.hpp.
    double arc_tolerance = 0;
    // > 0: also within this × the arc's larger radius (splice distance).
    double arc_relative_tolerance = 0;
};

// Parses `d` into absolute M/L/C/Z on `sink`. Returns the first error (the
// sink has then received everything before the failing command), or nothing.
std::optional<PathError> parse_path(std::string_view d, PathSink& sink, const PathOptions& options = {});

// One elliptic arc from the sink's current point, as parse_path sends an `A`:
// arc_to when the sink keeps arcs, else its cubic pieces (then approximated),
// a line when it degenerates to one, nothing when it draws nothing.
void arc_into(const ArcParams& arc, PathSink& sink, const PathOptions& options);

}  // namespace splice::formats
