// The .pts reader's Reader class, shared by pts_reader.cpp (the curves,
// points and includes) and pts_figure.cpp (the figure's directives:
// title, xlabel, ylabel, text, legend, font, font-size, marker-size,
// label-size, palette, theme).
// Internal to formats/src; the interface is pts_reader.hpp.
#pragma once

#include <splice/formats/pts_reader.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <iterator>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <utility>
#include <vector>

#include <sys/stat.h>

#include <splice/ascii.hpp>
#include <splice/basis.hpp>
#include <splice/choices.hpp>
#include <splice/ends.hpp>
#include <splice/formats/errors.hpp>
#include <splice/formats/files.hpp>
#include <splice/formats/include_files.hpp>
#include <splice/formats/number.hpp>

namespace splice::formats::pts_detail {

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
inline bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

// The basis names, for "did you mean".
inline std::vector<std::string> basis_name_list() {
    std::vector<std::string> names;
    for (const auto& b : bases()) names.emplace_back(b.name);
    return names;
}


// Where a comment starts: the first '#', except the '#' that starts the
// color of a `stroke` or `fill` directive (`stroke #1f77b4  # blue`).
inline std::size_t comment_start(std::string_view line) {
    std::size_t i = 0, n = line.size();
    while (i < n && is_space(line[i])) ++i;
    std::size_t w = i;
    while (i < n && !is_space(line[i]) && line[i] != '#') ++i;
    std::string_view word = line.substr(w, i - w);
    if (ascii_iequals(word, "stroke") || ascii_iequals(word, "fill")) {
        std::size_t j = i;
        while (j < n && is_space(line[j])) ++j;
        if (j > i && j < n && line[j] == '#') {
            std::size_t after = line.find('#', j + 1);
            return after;
        }
    }
    return line.find('#');
}

struct Token {
    std::string_view text;
    std::size_t offset;  // byte offset in the line
};

struct Pos {
    long long line = 0, column = 0;
    const std::string* file = nullptr;  // set where includes may change the file; null: the current one
};

// Settings of a curve, with where each came from (for messages).
struct Settings {
    std::string basis = "catmull-rom";
    BasisParams params;
    Pos basis_pos, tension_pos, degree_pos, closed_pos, ends_pos;
    CurveStyle style;
    Pos continuity_pos, bias_pos, alpha_pos, tolerance_pos, knots_pos, start_tangent_pos, end_tangent_pos;
    std::vector<Pos> knot_pos;  // one per knot, for "knots must be non-decreasing" and the like
};

class Reader {
public:
    Reader(LineReader& in, const Overrides& o, const PtsOptions& po, CurveHandler& h);

    void run();

    // The directive table's names, in its order (pts_directive_names()).
    static std::vector<std::string_view> directive_names();

private:
    [[noreturn]] void fail(Pos p, const std::string& message) {
        throw Error(kExitData, located(p.file ? *p.file : in_->name(), p.line, p.column, message));
    }
    Pos pos_of(const Token& t) const { return {in_->line_number(), column_of(line_, t.offset), name_of_current_}; }
    Pos end_pos() const { return {in_->line_number(), column_of(line_, line_.size()), name_of_current_}; }

    // Splits a line (comment removed) into tokens: separators are blanks or one comma.
    void tokenize(std::string_view line);

    void parse_line(std::string_view line);

    double number(const Token& t);

    long long integer(const Token& t);

    void expect_args(std::size_t count);

    // A directive with one or more values (knots).
    void expect_some_args();

    Settings& target(const Token& directive);

    // ---- directives ----

    // How many values a directive takes.
    enum class Arity { one, optional_one, some, two, four };
    // Where a directive may stand: before the current curve's first point
    // (the file's defaults before any point or `curve`, else the curve's
    // settings), or anywhere (`curve`).
    // `figure`: the whole figure's (figure.hpp), anywhere, the last one wins;
    // `text`: the same, its line read by text_directive() (quotes, commas and
    // '#' inside them are the text's).
    enum class Where { before_points, anywhere, figure, text };
    struct Directive {
        const char* name;
        Arity arity;
        Where where;
        void (Reader::*parse)(const Directive&, Settings&);
        double BasisParams::*number = nullptr;  // for plain_number
        Pos Settings::*pos = nullptr;           // for plain_number
    };

    static std::span<const Directive> directives();

    void directive(std::string_view line);

    void check_arity(Arity a);

    // `curve [name …]`: ends the current curve, starts one with the file's defaults.
    void curve(const Directive&, Settings&);

    void basis(const Directive&, Settings& s);

    void plain_number(const Directive& row, Settings& s);

    void degree(const Directive&, Settings& s);

    // A flag directive's optional value: true|yes|on|1 or false|no|off|0.
    bool flag_value();

    void closed(const Directive&, Settings& s);

    // `y-up [true|false]`: the whole figure's orientation, so only before the first curve.
    void y_up(const Directive&, Settings& s);

    // `frame X0 Y0 X1 Y1`: the drawn region, for the whole figure.
    void frame(const Directive&, Settings& s);

    // `size W H`: the picture's size, as -w and -h (a bare number is px).
    void size(const Directive&, Settings& s);

    // A width or dash length: a number (input units) or a number with a unit.
    Length length(const Token& t);

    void ends(const Directive&, Settings& s);

    void paint(const Directive& row, Settings& s);

    void stroke_width(const Directive&, Settings& s);

    void dash(const Directive&, Settings& s);

    void tolerance(const Directive&, Settings& s);

    void knots(const Directive&, Settings& s);

    void tangent(const Directive& row, Settings& s);

    // ---- the figure's directives (figure.hpp), in pts_figure.cpp ----

    bool text_directive(std::string_view line);
    void no_anchor(const Directive& row);
    void figure_text(const Directive& row, Settings&);
    void font(const Directive& row, Settings&);
    void note(const Directive&, Settings&);
    void legend(const Directive&, Settings&);
    void font_size(const Directive& row, Settings&);
    void palette(const Directive&, Settings&);
    void theme(const Directive&, Settings&);

    // `include FILE`: the lines of FILE read here, as if written in place.
    // FILE is the rest of the line (blanks inside kept), relative to the
    // including file's directory (standard input: the current directory).
    // Refused, located at the include line: when the options forbid it,
    // past kMaxIncludeDepth, a missing or unreadable file, a directory, a
    // device, FIFO or socket (checked before opening, so nothing blocks), a
    // symbolic link loop, and a file already being read (a cycle).
    void include(const Directive&, Settings&);
    // "dir/" of "dir/file" ("" for a bare name).
    static std::string directory_of(const std::string& path);

    // Applies the command line over the file, validates, starts the converter.
    void start_curve(Pos first_point);

    [[noreturn]] void report_setting(const Diagnostic& d, const Settings& s) {
        struct Field {
            const char* name;
            bool overridden;
            Pos pos;
        };
        const Field fields[] = {{"tension", overrides_.tension.has_value(), s.tension_pos},
                                {"degree", overrides_.degree.has_value(), s.degree_pos},
                                {"closed", overrides_.closed.has_value(), s.closed_pos},
                                {"ends", overrides_.ends.has_value(), s.ends_pos},
                                {"basis", overrides_.basis.has_value(), s.basis_pos},
                                {"continuity", false, s.continuity_pos},
                                {"bias", false, s.bias_pos},
                                {"alpha", false, s.alpha_pos},
                                {"tolerance", overrides_.tolerance.has_value(), s.tolerance_pos},
                                {"knots", false, s.knots_pos},
                                {"start-tangent", false, s.start_tangent_pos},
                                {"end-tangent", false, s.end_tangent_pos}};
        if (d.field == "knots" && d.index >= 0 && static_cast<std::size_t>(d.index) < s.knot_pos.size())
            fail(s.knot_pos[static_cast<std::size_t>(d.index)], d.message);
        for (const Field& f : fields) {
            if (d.field != f.name) continue;
            if (f.overridden) throw Error(kExitUsage, "--" + d.field + ": " + d.message);
            if (f.pos.line > 0) fail(f.pos, d.message);
        }
        fail(curve_pos_, d.message);
    }

    [[noreturn]] void report_curve(const Diagnostic& d) {
        if ((d.field == "point" || d.field == "weight") && d.index >= 0) {
            std::size_t column = d.field == "weight" ? 2 : 0;
            if (points_in_curve_ - d.index <= static_cast<long long>(recent_.size())) {
                const auto& cols = recent_[static_cast<std::size_t>(d.index) % recent_.size()];
                fail(cols[column].line > 0 ? cols[column] : cols[0], d.message);
            }
            fail(curve_pos_, d.message + " (point " + std::to_string(d.index + 1) + ")");
        }
        if (!d.field.empty()) report_setting(d, settings_);
        fail(curve_pos_, d.message);
    }

    // A comma between two digits with no space around it: "1,5" (which reads
    // as the two numbers 1 and 5), the likely cause of too many numbers.
    bool has_decimal_comma() const;

    void point();

    void accept_point(const std::array<double, 8>& record);

    // The common line of a long file, read without tokens: a point of the
    // current curve, its numbers plain decimals (parse_plain_decimal) between
    // blanks and tabs, as many as point() takes. Anything else (a comma, a
    // comment, an exponent, a word, too many or too few numbers) returns false
    // before any effect, and the line goes the general way, which also words
    // the errors. Everything before the last number is ASCII, so a number's
    // column is its byte offset plus one (column_of).
    bool plain_point(std::string_view line);

    void end_of_curve();

    static constexpr int kMaxIncludeDepth = 16;

    LineReader* in_;  // the file being read: the input, or an included file
    const Overrides& overrides_;
    const PtsOptions& options_;
    std::set<std::string> names_;  // every file read, once (Pos::file points here)
    std::string in_name_;          // the input's name
    std::size_t top_size_ = 0;     // its size (the include bound grows with it)
    std::optional<IncludeResolver> resolver_;  // made at the first include
    std::set<std::string> recorded_;           // real paths already in options_.dependencies
    const std::string* name_of_current_ = nullptr;
    std::string dir_;  // the current file's directory, for relative includes
    std::vector<IncludeFiles::FileId> open_files_;  // the include stack, for cycles
    int depth_ = 0;
    CurveHandler& handler_;
    std::string_view line_;
    std::string_view directive_line_;  // the directive's line without its comment
    std::vector<Token> tokens_;
    Figure figure_;
    std::string value_;               // a text directive's value (text_directive)
    Pos value_pos_;
    std::vector<Token> after_value_;  // the words after its closing quote
    Settings defaults_, current_, settings_;
    bool declared_ = false;    // a `curve` line opened the current curve
    bool has_points_ = false;  // the current curve has points
    std::string name_;
    Pos curve_pos_;
    CurveInfo info_;
    std::unique_ptr<CurveDriver> driver_;
    long long curves_ = 0;
    long long points_in_curve_ = 0;
    std::array<std::array<Pos, 4>, 16> recent_{};  // token positions of the last points, by column
};


}  // namespace splice::formats::pts_detail
