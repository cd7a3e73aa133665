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
    Reader(LineReader& in, const Overrides& o, const PtsOptions& po, CurveHandler& h)
        : in_(&in), overrides_(o), options_(po), handler_(h) {
        name_of_current_ = &*names_.insert(in.name()).first;
        in_name_ = in.name();
        top_size_ = in.file_size();
        dir_ = in.name() == display_name("-") ? std::string() : directory_of(in.name());
    }

    void run() {
        std::string_view line;
        while (in_->next(line)) parse_line(line);
        end_of_curve();
        if (declared_ && !has_points_) fail(curve_pos_, "curve " + quote(name_) + " has no points");
        if (curves_ == 0) throw Error(kExitData, in_->name() + ": no control points");
        handler_.figure(figure_);
    }

    // The directive table's names, in its order (pts_directive_names()).
    static std::vector<std::string_view> directive_names() {
        std::vector<std::string_view> names;
        for (const Directive& d : directives()) names.push_back(d.name);
        return names;
    }

private:
    [[noreturn]] void fail(Pos p, const std::string& message) {
        throw Error(kExitData, located(p.file ? *p.file : in_->name(), p.line, p.column, message));
    }
    Pos pos_of(const Token& t) const { return {in_->line_number(), column_of(line_, t.offset), name_of_current_}; }
    Pos end_pos() const { return {in_->line_number(), column_of(line_, line_.size()), name_of_current_}; }

    // Splits a line (comment removed) into tokens: separators are blanks or one comma.
    void tokenize(std::string_view line) {
        tokens_.clear();
        std::size_t i = 0, n = line.size();
        bool after_token = false, comma = false;
        while (i < n) {
            char c = line[i];
            if (is_space(c)) { ++i; continue; }
            if (c == ',') {
                if (!after_token || comma) fail({in_->line_number(), column_of(line_, i)}, "unexpected ','");
                comma = true;
                ++i;
                continue;
            }
            std::size_t start = i;
            while (i < n && !is_space(line[i]) && line[i] != ',') {
                // A functional colour, rgb(255, 0, 0): one word up to its ')',
                // commas and blanks inside, as on the command line.
                if (line[i] == '(' && i > start && std::all_of(line.begin() + start, line.begin() + i, is_alpha)) {
                    std::size_t close = line.find(')', i);
                    if (close == std::string_view::npos)
                        fail({in_->line_number(), column_of(line_, i)},
                             "expected ')' to close " + quote(line.substr(start, i - start + 1)));
                    i = close;
                }
                ++i;
            }
            tokens_.push_back({line.substr(start, i - start), start});
            after_token = true;
            comma = false;
        }
        if (comma) fail(end_pos(), "expected a number after ','");
    }

    void parse_line(std::string_view line) {
        line_ = line;
        if (has_points_ && plain_point(line)) return;
        if (text_directive(line)) return;
        std::size_t hash = comment_start(line);
        tokenize(hash == std::string_view::npos ? line : line.substr(0, hash));
        if (tokens_.empty()) return;
        const Token& first = tokens_[0];
        std::string_view w = first.text;
        bool word = is_alpha(w[0]) && !ascii_iequals(w, "nan") && !ascii_iequals(w, "inf") && !ascii_iequals(w, "infinity");
        if (word) directive(hash == std::string_view::npos ? line : line.substr(0, hash));
        else point();
    }

    double number(const Token& t) {
        auto v = parse_number(t.text);
        if (!v) {
            std::string_view s = t.text;
            bool nonfinite = ascii_iequals(s, "nan") || ascii_iequals(s, "inf") || ascii_iequals(s, "infinity") ||
                             ascii_iequals(s, "+inf") || ascii_iequals(s, "-inf") || ascii_iequals(s, "-nan") || ascii_iequals(s, "+nan") ||
                             ascii_iequals(s, "-infinity") || ascii_iequals(s, "+infinity");
            double big;
            auto r = std::from_chars(s.data() + (s[0] == '+'), s.data() + s.size(), big);
            if (!nonfinite && r.ec == std::errc::result_out_of_range && r.ptr == s.data() + s.size())
                fail(pos_of(t), "number out of range, found " + quote(s));
            fail(pos_of(t), std::string(nonfinite ? "expected a finite number" : "expected a number") + ", found " +
                                quote(s));
        }
        return *v;
    }

    long long integer(const Token& t) {
        long long v = 0;
        auto r = std::from_chars(t.text.data() + (t.text[0] == '+'), t.text.data() + t.text.size(), v);
        if (r.ec != std::errc() || r.ptr != t.text.data() + t.text.size())
            fail(pos_of(t), "expected an integer, found " + quote(t.text));
        return v;
    }

    void expect_args(std::size_t count) {
        std::string_view name = tokens_[0].text;
        if (tokens_.size() - 1 < count)
            fail(end_pos(), "directive " + quote(name) +
                                (count == 1 ? std::string(" needs a value") : " needs " + std::to_string(count) + " values"));
        if (tokens_.size() - 1 > count) fail(pos_of(tokens_[count + 1]), "unexpected " + quote(tokens_[count + 1].text) +
                                                                               " after " + quote(name));
    }

    // A directive with one or more values (knots).
    void expect_some_args() {
        if (tokens_.size() < 2) fail(end_pos(), "directive " + quote(tokens_[0].text) + " needs a value");
    }

    Settings& target(const Token& directive) {
        if (has_points_)
            fail(pos_of(directive), "directive " + quote(directive.text) +
                                        " must come before the curve's first point (start a new curve with `curve`)");
        return declared_ ? current_ : defaults_;
    }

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

    static std::span<const Directive> directives() {
        using R = Reader;
        using B = BasisParams;
        using S = Settings;
        static const Directive table[] = {
            {"curve", Arity::some, Where::anywhere, &R::curve},
            {"include", Arity::some, Where::anywhere, &R::include},
            {"basis", Arity::one, Where::before_points, &R::basis},
            {"tension", Arity::one, Where::before_points, &R::plain_number, &B::tension, &S::tension_pos},
            {"degree", Arity::one, Where::before_points, &R::degree},
            {"closed", Arity::optional_one, Where::before_points, &R::closed},
            {"ends", Arity::one, Where::before_points, &R::ends},
            {"stroke", Arity::one, Where::before_points, &R::paint},
            {"fill", Arity::one, Where::before_points, &R::paint},
            {"stroke-width", Arity::one, Where::before_points, &R::stroke_width},
            {"dash", Arity::some, Where::before_points, &R::dash},
            {"y-up", Arity::optional_one, Where::before_points, &R::y_up},
            {"frame", Arity::four, Where::before_points, &R::frame},
            {"size", Arity::two, Where::before_points, &R::size},
            {"continuity", Arity::one, Where::before_points, &R::plain_number, &B::continuity, &S::continuity_pos},
            {"bias", Arity::one, Where::before_points, &R::plain_number, &B::bias, &S::bias_pos},
            {"alpha", Arity::one, Where::before_points, &R::plain_number, &B::alpha, &S::alpha_pos},
            {"tolerance", Arity::one, Where::before_points, &R::tolerance},
            {"knots", Arity::some, Where::before_points, &R::knots},
            {"start-tangent", Arity::two, Where::before_points, &R::tangent},
            {"end-tangent", Arity::two, Where::before_points, &R::tangent},
            {"title", Arity::some, Where::text, &R::figure_text},
            {"xlabel", Arity::some, Where::text, &R::figure_text},
            {"ylabel", Arity::some, Where::text, &R::figure_text},
            {"text", Arity::some, Where::text, &R::note},
            {"legend", Arity::optional_one, Where::figure, &R::legend},
            {"font", Arity::some, Where::text, &R::font},
            {"font-size", Arity::one, Where::figure, &R::font_size},
            {"marker-size", Arity::one, Where::figure, &R::font_size},
            {"label-size", Arity::one, Where::figure, &R::font_size},
            {"palette", Arity::one, Where::figure, &R::palette},
            {"theme", Arity::one, Where::figure, &R::theme},
        };
        return table;
    }

    void directive(std::string_view line) {
        const Token& d = tokens_[0];
        directive_line_ = line;
        const auto table = directives();
        auto row = std::find_if(table.begin(), table.end(), [&](const Directive& r) { return ascii_iequals(d.text, r.name); });
        if (row == table.end()) {
            std::vector<std::string> names;
            for (const Directive& r : table) names.emplace_back(r.name);
            fail(pos_of(d), "unknown directive " + quote(d.text) + did_you_mean(ascii_lower(d.text), names));
        }
        if (row->where == Where::anywhere) return (this->*row->parse)(*row, defaults_);
        if (row->where == Where::figure) {
            check_arity(row->arity);
            return (this->*row->parse)(*row, defaults_);
        }
        // The tangents have always checked their place before their values.
        if (row->arity != Arity::two) check_arity(row->arity);
        Settings& s = target(d);
        if (row->arity == Arity::two) check_arity(row->arity);
        (this->*row->parse)(*row, s);
    }

    void check_arity(Arity a) {
        switch (a) {
        case Arity::one: expect_args(1); break;
        case Arity::optional_one:
            if (tokens_.size() > 2) expect_args(1);
            break;
        case Arity::some: expect_some_args(); break;
        case Arity::two: expect_args(2); break;
        case Arity::four: expect_args(4); break;
        }
    }

    // `curve [name …]`: ends the current curve, starts one with the file's defaults.
    void curve(const Directive&, Settings&) {
        const Token& d = tokens_[0];
        end_of_curve();
        if (declared_ && !has_points_) fail(curve_pos_, "curve " + quote(name_) + " has no points");
        declared_ = true;
        has_points_ = false;
        current_ = defaults_;
        curve_pos_ = pos_of(d);
        std::string_view rest = directive_line_.substr(d.offset + d.text.size());
        while (!rest.empty() && is_space(rest.front())) rest.remove_prefix(1);
        while (!rest.empty() && is_space(rest.back())) rest.remove_suffix(1);
        name_ = std::string(rest);
    }

    void basis(const Directive&, Settings& s) {
        if (!find_basis(tokens_[1].text))
            fail(pos_of(tokens_[1]), "unknown basis " + quote(tokens_[1].text) + " (expected one of: " +
                                         basis_names() + ")" + did_you_mean(ascii_lower(tokens_[1].text), basis_name_list()));
        s.basis = std::string(tokens_[1].text);
        s.basis_pos = pos_of(tokens_[1]);
    }

    void plain_number(const Directive& row, Settings& s) {
        s.params.*row.number = number(tokens_[1]);
        s.*row.pos = pos_of(tokens_[1]);
    }

    void degree(const Directive&, Settings& s) {
        long long v = integer(tokens_[1]);
        if (v < 1 || v > 64) fail(pos_of(tokens_[1]), "degree must be between 1 and 64, found " + quote(tokens_[1].text));
        s.params.degree = static_cast<int>(v);
        s.degree_pos = pos_of(tokens_[1]);
    }

    // A flag directive's optional value: true|yes|on|1 or false|no|off|0.
    bool flag_value() {
        if (tokens_.size() != 2) return true;
        std::string_view a = tokens_[1].text;
        if (ascii_iequals(a, "true") || ascii_iequals(a, "yes") || ascii_iequals(a, "on") || a == "1") return true;
        if (ascii_iequals(a, "false") || ascii_iequals(a, "no") || ascii_iequals(a, "off") || a == "0") return false;
        fail(pos_of(tokens_[1]), "expected true or false, found " + quote(a));
    }

    void closed(const Directive&, Settings& s) {
        bool v = flag_value();
        s.params.closed = v;
        s.closed_pos = pos_of(tokens_.size() == 2 ? tokens_[1] : tokens_[0]);
    }

    // `y-up [true|false]`: the whole figure's orientation, so only before the first curve.
    void y_up(const Directive&, Settings& s) {
        if (&s != &defaults_)
            fail(pos_of(tokens_[0]), "y-up is the whole figure's orientation: put it before the first `curve` and point");
        s.style.y_up = flag_value();
    }

    // `frame X0 Y0 X1 Y1`: the drawn region, for the whole figure.
    void frame(const Directive&, Settings& s) {
        if (&s != &defaults_)
            fail(pos_of(tokens_[0]), "frame is the whole figure's: put it before the first `curve` and point");
        double v[4];
        for (int i = 0; i < 4; ++i) v[i] = number(tokens_[static_cast<std::size_t>(i + 1)]);
        if (!(v[2] > v[0])) fail(pos_of(tokens_[3]), "frame: X1 must be greater than X0, found " + quote(tokens_[3].text));
        if (!(v[3] > v[1])) fail(pos_of(tokens_[4]), "frame: Y1 must be greater than Y0, found " + quote(tokens_[4].text));
        if (!std::isfinite(v[2] - v[0]) || !std::isfinite(v[3] - v[1]))
            fail(pos_of(tokens_[1]), "frame: the region is larger than the largest double (1.8e308)");
        s.style.frame = CurveStyle::Region{v[0], v[1], v[2], v[3]};
    }

    // `size W H`: the picture's size, as -w and -h (a bare number is px).
    void size(const Directive&, Settings& s) {
        if (&s != &defaults_)
            fail(pos_of(tokens_[0]), "size is the whole figure's: put it before the first `curve` and point");
        Length l[2];
        for (std::size_t i = 0; i < 2; ++i) {
            auto v = parse_length(tokens_[i + 1].text, LengthUnit::px);
            if (!v || !(v->value > 0))
                fail(pos_of(tokens_[i + 1]), std::string("size: expected a positive length (a number of px, or with a unit: ") +
                                                 std::string(kLengthUnits) + "), found " + quote(tokens_[i + 1].text));
            l[i] = *v;
        }
        s.style.width = l[0];
        s.style.height = l[1];
    }

    // A width or dash length: a number (input units) or a number with a unit.
    Length length(const Token& t) {
        auto l = parse_length(t.text);
        if (!l) {
            std::string_view s = t.text;
            if (!s.empty() && s[0] != '-' && s[0] != '.' && s[0] != '+' && !(s[0] >= '0' && s[0] <= '9')) number(t);
            fail(pos_of(t), "expected a number, or a length with a unit (" + std::string(kLengthUnits) + "), found " + quote(s));
        }
        return *l;
    }

    void ends(const Directive&, Settings& s) {
        std::string_view a = tokens_[1].text;
        std::optional<Ends> e = parse_choice(kEndsChoices, a, true);
        if (!e) {
            // The words this curve's basis takes (validate() says the same of a known word it refuses).
            if (ascii_iequals(s.basis, "interpolating"))
                fail(pos_of(tokens_[1]), "expected natural, clamped or not-a-knot, found " + quote(a));
            fail(pos_of(tokens_[1]), "expected interpolate or free, found " + quote(a));
        }
        s.params.ends = *e;
        s.ends_pos = pos_of(tokens_[1]);
    }

    void paint(const Directive& row, Settings& s) {
        auto p = parse_paint(tokens_[1].text);
        if (!p) fail(pos_of(tokens_[1]), "expected a color (#rgb, #rrggbb, #rrggbbaa, rgb(), hsl(), a CSS name) or none, found " +
                                             quote(tokens_[1].text));
        (std::string_view(row.name) == "stroke" ? s.style.stroke : s.style.fill) = *p;
    }

    void stroke_width(const Directive&, Settings& s) {
        Length w = length(tokens_[1]);
        if (!(w.value > 0)) fail(pos_of(tokens_[1]), "stroke-width must be positive, found " + quote(tokens_[1].text));
        s.style.stroke_width = w;
    }

    void dash(const Directive&, Settings& s) {
        std::vector<Length> dash;
        if (tokens_.size() == 2 && ascii_iequals(tokens_[1].text, "none")) {
            s.style.dash = dash;
            return;
        }
        double sum = 0;
        for (std::size_t i = 1; i < tokens_.size(); ++i) {
            Length v = length(tokens_[i]);
            if (v.value < 0) fail(pos_of(tokens_[i]), "dash lengths must not be negative, found " + quote(tokens_[i].text));
            if (!dash.empty() && dash.front().on_output() != v.on_output())
                fail(pos_of(tokens_[i]), "dash lengths are all in input units or all with a unit, found " +
                                             quote(tokens_[1].text) + " and " + quote(tokens_[i].text));
            dash.push_back(v);
            sum += v.px();
        }
        if (sum <= 0) fail(pos_of(tokens_[1]), "dash lengths must not all be 0 (use `dash none` for a solid line)");
        s.style.dash = dash;
    }

    void tolerance(const Directive&, Settings& s) {
        double v = number(tokens_[1]);
        if (!(v > 0)) fail(pos_of(tokens_[1]), "tolerance must be positive, found " + quote(tokens_[1].text));
        s.params.tolerance = v;
        s.tolerance_pos = pos_of(tokens_[1]);
    }

    void knots(const Directive&, Settings& s) {
        s.params.knots.clear();
        s.knot_pos.clear();
        for (std::size_t i = 1; i < tokens_.size(); ++i) {
            s.params.knots.push_back(number(tokens_[i]));
            s.knot_pos.push_back(pos_of(tokens_[i]));
        }
        s.knots_pos = pos_of(tokens_[0]);
    }

    void tangent(const Directive& row, Settings& s) {
        bool start = std::string_view(row.name) == "start-tangent";
        (start ? s.params.start_tangent : s.params.end_tangent) = Vec2{number(tokens_[1]), number(tokens_[2])};
        (start ? s.start_tangent_pos : s.end_tangent_pos) = pos_of(tokens_[1]);
    }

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
    void include(const Directive&, Settings&) {
        const Token& d = tokens_[0];
        const Pos at = pos_of(d);
        std::string_view rest = directive_line_.substr(d.offset + d.text.size());
        while (!rest.empty() && is_space(rest.front())) rest.remove_prefix(1);
        while (!rest.empty() && is_space(rest.back())) rest.remove_suffix(1);
        if (rest.empty()) fail(end_pos(), "directive \"include\" needs a file name");
        if (!options_.includes) fail(at, "include is not allowed here");
        if (depth_ >= kMaxIncludeDepth)
            fail(at, "include nested deeper than " + std::to_string(kMaxIncludeDepth) + " files");
        std::string path = rest.front() == '/' || dir_.empty() ? std::string(rest) : dir_ + std::string(rest);
        const std::string shown = quote(rest);  // as written; the location names the including file
        const IncludeFiles& fs = options_.files ? *options_.files : system_files();
        if (!resolver_) {
            resolver_.emplace(fs, in_name_, options_.include_path, top_size_);
            // The input itself, for cycles.
            std::string real;
            IncludeFiles::Kind kind{};
            IncludeFiles::FileId id{};
            if (in_name_ != display_name("-") && fs.real_path(in_name_, real) == 0 && fs.identify(real, kind, id) == 0)
                open_files_.push_back(id);
        }
        IncludeResolver::Result found = resolver_->open(path);
        if (!found.file) fail(at, "include " + shown + ": " + found.problem);
        const IncludeResolver::File& file = *found.file;
        for (const auto& f : open_files_)
            if (f == file.id) fail(at, "include " + shown + ": include cycle (the file is already being read)");
        // An include that is one of the files this run writes (-o, --depfile).
        auto written = [&](const std::string& p) {
            IncludeFiles::Kind kind{};
            IncludeFiles::FileId id{};
            std::string real;
            return !p.empty() && p != "-" && fs.real_path(p, real) == 0 && fs.identify(real, kind, id) == 0 &&
                   id == file.id;
        };
        if (written(options_.output))
            throw Error(kExitUsage, located(at.file ? *at.file : in_->name(), at.line, at.column,
                                            "include " + shown + ": is the output file (-o); refusing to overwrite an input"));
        for (const std::string& out : options_.also_written)
            if (written(out))
                throw Error(kExitUsage, located(at.file ? *at.file : in_->name(), at.line, at.column,
                                                "include " + shown + ": is " + out + ", which this run writes; refusing to overwrite an input"));
        LineReader inner(path, file.data);
        // Recorded once per file, where it was first included from.
        if (options_.dependencies && recorded_.insert(file.real).second) options_.dependencies->push_back(path);
        const std::string* name = &*names_.insert(inner.name()).first;
        // Save what the included lines overwrite; the directive is this line's last use of them.
        LineReader* outer = in_;
        const std::string* outer_name = name_of_current_;
        std::string outer_dir = dir_;
        in_ = &inner;
        name_of_current_ = name;
        dir_ = directory_of(path);
        open_files_.push_back(file.id);
        ++depth_;
        std::string_view line;
        try {
            while (in_->next(line)) parse_line(line);
        } catch (const Error& e) {
            // The file that included the failing one (the nearest, to keep the line short).
            std::string m = e.what();
            if (m.find(" (included from ") != std::string::npos) throw;
            throw Error(e.exit_code(), m + " (included from " + *at.file + ":" + std::to_string(at.line) + ")");
        }
        --depth_;
        open_files_.pop_back();
        in_ = outer;
        name_of_current_ = outer_name;
        dir_ = outer_dir;
    }
    // "dir/" of "dir/file" ("" for a bare name).
    static std::string directory_of(const std::string& path) {
        auto slash = path.rfind('/');
        return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
    }

    // Applies the command line over the file, validates, starts the converter.
    void start_curve(Pos first_point) {
        Settings s = declared_ ? current_ : defaults_;
        if (!declared_) curve_pos_ = first_point;
        apply_overrides(overrides_, s.basis, s.params);
        driver_ = std::make_unique<CurveDriver>(s.basis, s.params);
        const BasisSpec* spec = driver_->spec();
        if (!spec)
            throw SettingError(kExitUsage, Setting::basis, s.basis,
                               {Setting::basis, ": unknown basis " + quote(s.basis) + " (expected one of: " + basis_names() + ")" +
                                                    did_you_mean(ascii_lower(s.basis), basis_name_list())});
        if (auto diag = driver_->check(); diag && !overrides_.points_only) report_setting(*diag, s);
        info_.name = declared_ ? name_ : std::string();
        info_.basis = spec;
        info_.params = s.params;
        info_.index = curves_;
        info_.style = s.style;
        settings_ = s;
        handler_.begin_curve(info_);
        if (!overrides_.points_only) driver_->start(handler_);
        points_in_curve_ = 0;
        ++curves_;
    }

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
    bool has_decimal_comma() const {
        for (std::size_t i = 1; i + 1 < line_.size(); ++i)
            if (line_[i] == ',' && line_[i - 1] >= '0' && line_[i - 1] <= '9' && line_[i + 1] >= '0' && line_[i + 1] <= '9')
                return true;
        return false;
    }

    void point() {
        Pos first = pos_of(tokens_[0]);
        if (!has_points_) start_curve(first);
        has_points_ = true;
        const BasisSpec& spec = *info_.basis;
        const int columns = spec.columns;
        // A weighted basis takes its weight column optionally (default 1).
        const int least = spec.weighted ? columns - 1 : columns;
        // Problems are reported left to right: a bad number before a surplus one.
        std::array<double, 8> record{};
        const std::size_t used = std::min(tokens_.size(), static_cast<std::size_t>(columns));
        for (std::size_t i = 0; i < used; ++i) record[i] = number(tokens_[i]);
        if (tokens_.size() > static_cast<std::size_t>(columns)) {
            // Also the error of a weight column on a basis without one: three numbers where two are expected.
            const Token& extra = tokens_[static_cast<std::size_t>(columns)];
            fail(pos_of(extra), "expected " + std::to_string(columns) + " numbers per point, found " +
                                    std::to_string(tokens_.size()) + " (" + quote(extra.text) + ")" +
                                    (has_decimal_comma() ? "; a decimal comma? write 1.5, not 1,5" : ""));
        }
        if (tokens_.size() < static_cast<std::size_t>(least))
            fail(end_pos(), "expected " + std::to_string(least) +
                                (least != columns ? " or " + std::to_string(columns) : std::string()) +
                                " numbers per point, found " + std::to_string(tokens_.size()));
        if (tokens_.size() < static_cast<std::size_t>(columns)) record[static_cast<std::size_t>(columns - 1)] = 1.0;
        auto& cols = recent_[static_cast<std::size_t>(points_in_curve_ % recent_.size())];
        cols = {};
        for (std::size_t i = 0; i < tokens_.size() && i < cols.size(); ++i) cols[i] = pos_of(tokens_[i]);
        accept_point(record);
    }

    void accept_point(const std::array<double, 8>& record) {
        ++points_in_curve_;
        std::span<const double> r(record.data(), static_cast<std::size_t>(info_.basis->columns));
        handler_.control_point(r);
        if (overrides_.points_only) return;
        if (auto d = driver_->push(r)) report_curve(*d);
    }

    // The common line of a long file, read without tokens: a point of the
    // current curve, its numbers plain decimals (parse_plain_decimal) between
    // blanks and tabs, as many as point() takes. Anything else (a comma, a
    // comment, an exponent, a word, too many or too few numbers) returns false
    // before any effect, and the line goes the general way, which also words
    // the errors. Everything before the last number is ASCII, so a number's
    // column is its byte offset plus one (column_of).
    bool plain_point(std::string_view line) {
        const BasisSpec& spec = *info_.basis;
        const int columns = spec.columns;
        const int least = spec.weighted ? columns - 1 : columns;
        std::array<double, 8> record{};
        std::array<std::size_t, 4> offsets{};
        const char* const begin = line.data();
        const char* p = begin;
        const char* const end = p + line.size();
        int k = 0;
        for (;;) {
            while (p != end && (*p == ' ' || *p == '\t')) ++p;
            if (p == end) break;
            if (k == columns) return false;
            const char* q = parse_plain_decimal(p, end, record[static_cast<std::size_t>(k)]);
            if (!q || (q != end && *q != ' ' && *q != '\t')) return false;
            if (static_cast<std::size_t>(k) < offsets.size()) offsets[static_cast<std::size_t>(k)] = static_cast<std::size_t>(p - begin);
            ++k;
            p = q;
        }
        if (k < least || k == 0) return false;
        if (k < columns) record[static_cast<std::size_t>(columns - 1)] = 1.0;
        auto& cols = recent_[static_cast<std::size_t>(points_in_curve_ % recent_.size())];
        cols = {};
        const long long line_no = in_->line_number();
        for (int i = 0; i < k && i < static_cast<int>(cols.size()); ++i)
            cols[static_cast<std::size_t>(i)] = {line_no, static_cast<long long>(offsets[static_cast<std::size_t>(i)]) + 1,
                                                 name_of_current_};
        accept_point(record);
        return true;
    }

    void end_of_curve() {
        if (!driver_) return;
        if (auto d = overrides_.points_only ? MaybeDiagnostic{} : driver_->finish()) report_curve(*d);
        driver_.reset();
        handler_.end_curve();
    }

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
