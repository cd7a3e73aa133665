// The .pts reader: curves, points, settings and includes (the Reader class
// is in pts_reader_internal.hpp; the figure directives in pts_figure.cpp).
#include "pts_reader_internal.hpp"

#include <charconv>
#include <cmath>

namespace splice::formats {

namespace pts_detail {

Reader::Reader(LineReader& in, const Overrides& o, const PtsOptions& po, CurveHandler& h)
    : in_(&in), overrides_(o), options_(po), handler_(h) {
    name_of_current_ = &*names_.insert(in.name()).first;
    in_name_ = in.name();
    top_size_ = in.file_size();
    dir_ = in.name() == display_name("-") ? std::string() : directory_of(in.name());
}

void Reader::run() {
    std::string_view line;
    while (in_->next(line)) parse_line(line);
    end_of_curve();
    if (declared_ && !has_points_) fail(curve_pos_, "curve " + quote(name_) + " has no points");
    if (curves_ == 0) throw Error(kExitData, in_->name() + ": no control points");
    handler_.figure(figure_);
}

std::vector<std::string_view> Reader::directive_names() {
    std::vector<std::string_view> names;
    for (const Directive& d : directives()) names.push_back(d.name);
    return names;
}

void Reader::tokenize(std::string_view line) {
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

void Reader::parse_line(std::string_view line) {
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

double Reader::number(const Token& t) {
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

long long Reader::integer(const Token& t) {
    long long v = 0;
    auto r = std::from_chars(t.text.data() + (t.text[0] == '+'), t.text.data() + t.text.size(), v);
    if (r.ec != std::errc() || r.ptr != t.text.data() + t.text.size())
        fail(pos_of(t), "expected an integer, found " + quote(t.text));
    return v;
}

void Reader::expect_args(std::size_t count) {
    std::string_view name = tokens_[0].text;
    if (tokens_.size() - 1 < count)
        fail(end_pos(), "directive " + quote(name) +
                            (count == 1 ? std::string(" needs a value") : " needs " + std::to_string(count) + " values"));
    if (tokens_.size() - 1 > count) fail(pos_of(tokens_[count + 1]), "unexpected " + quote(tokens_[count + 1].text) +
                                                                           " after " + quote(name));
}

void Reader::expect_some_args() {
    if (tokens_.size() < 2) fail(end_pos(), "directive " + quote(tokens_[0].text) + " needs a value");
}

Settings& Reader::target(const Token& directive) {
    if (has_points_)
        fail(pos_of(directive), "directive " + quote(directive.text) +
                                    " must come before the curve's first point (start a new curve with `curve`)");
    return declared_ ? current_ : defaults_;
}

std::span<const Reader::Directive> Reader::directives() {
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

void Reader::directive(std::string_view line) {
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

void Reader::check_arity(Arity a) {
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

void Reader::curve(const Directive&, Settings&) {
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

void Reader::basis(const Directive&, Settings& s) {
    if (!find_basis(tokens_[1].text))
        fail(pos_of(tokens_[1]), "unknown basis " + quote(tokens_[1].text) + " (expected one of: " +
                                     basis_names() + ")" + did_you_mean(ascii_lower(tokens_[1].text), basis_name_list()));
    s.basis = std::string(tokens_[1].text);
    s.basis_pos = pos_of(tokens_[1]);
}

void Reader::plain_number(const Directive& row, Settings& s) {
    s.params.*row.number = number(tokens_[1]);
    s.*row.pos = pos_of(tokens_[1]);
}

void Reader::degree(const Directive&, Settings& s) {
    long long v = integer(tokens_[1]);
    if (v < 1 || v > 64) fail(pos_of(tokens_[1]), "degree must be between 1 and 64, found " + quote(tokens_[1].text));
    s.params.degree = static_cast<int>(v);
    s.degree_pos = pos_of(tokens_[1]);
}

bool Reader::flag_value() {
    if (tokens_.size() != 2) return true;
    std::string_view a = tokens_[1].text;
    if (ascii_iequals(a, "true") || ascii_iequals(a, "yes") || ascii_iequals(a, "on") || a == "1") return true;
    if (ascii_iequals(a, "false") || ascii_iequals(a, "no") || ascii_iequals(a, "off") || a == "0") return false;
    fail(pos_of(tokens_[1]), "expected true or false, found " + quote(a));
}

void Reader::closed(const Directive&, Settings& s) {
    bool v = flag_value();
    s.params.closed = v;
    s.closed_pos = pos_of(tokens_.size() == 2 ? tokens_[1] : tokens_[0]);
}

void Reader::y_up(const Directive&, Settings& s) {
    if (&s != &defaults_)
        fail(pos_of(tokens_[0]), "y-up is the whole figure's orientation: put it before the first `curve` and point");
    s.style.y_up = flag_value();
}

void Reader::frame(const Directive&, Settings& s) {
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

void Reader::size(const Directive&, Settings& s) {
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

Length Reader::length(const Token& t) {
    auto l = parse_length(t.text);
    if (!l) {
        std::string_view s = t.text;
        if (!s.empty() && s[0] != '-' && s[0] != '.' && s[0] != '+' && !(s[0] >= '0' && s[0] <= '9')) number(t);
        fail(pos_of(t), "expected a number, or a length with a unit (" + std::string(kLengthUnits) + "), found " + quote(s));
    }
    return *l;
}

void Reader::ends(const Directive&, Settings& s) {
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

void Reader::paint(const Directive& row, Settings& s) {
    auto p = parse_paint(tokens_[1].text);
    if (!p) fail(pos_of(tokens_[1]), "expected a color (#rgb, #rrggbb, #rrggbbaa, rgb(), hsl(), a CSS name) or none, found " +
                                         quote(tokens_[1].text));
    (std::string_view(row.name) == "stroke" ? s.style.stroke : s.style.fill) = *p;
}

void Reader::stroke_width(const Directive&, Settings& s) {
    Length w = length(tokens_[1]);
    if (!(w.value > 0)) fail(pos_of(tokens_[1]), "stroke-width must be positive, found " + quote(tokens_[1].text));
    s.style.stroke_width = w;
}

void Reader::dash(const Directive&, Settings& s) {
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

void Reader::tolerance(const Directive&, Settings& s) {
    double v = number(tokens_[1]);
    if (!(v > 0)) fail(pos_of(tokens_[1]), "tolerance must be positive, found " + quote(tokens_[1].text));
    s.params.tolerance = v;
    s.tolerance_pos = pos_of(tokens_[1]);
}

void Reader::knots(const Directive&, Settings& s) {
    s.params.knots.clear();
    s.knot_pos.clear();
    for (std::size_t i = 1; i < tokens_.size(); ++i) {
        s.params.knots.push_back(number(tokens_[i]));
        s.knot_pos.push_back(pos_of(tokens_[i]));
    }
    s.knots_pos = pos_of(tokens_[0]);
}

void Reader::tangent(const Directive& row, Settings& s) {
    bool start = std::string_view(row.name) == "start-tangent";
    (start ? s.params.start_tangent : s.params.end_tangent) = Vec2{number(tokens_[1]), number(tokens_[2])};
    (start ? s.start_tangent_pos : s.end_tangent_pos) = pos_of(tokens_[1]);
}

void Reader::include(const Directive&, Settings&) {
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

std::string Reader::directory_of(const std::string& path) {
    auto slash = path.rfind('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

void Reader::start_curve(Pos first_point) {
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

bool Reader::has_decimal_comma() const {
    for (std::size_t i = 1; i + 1 < line_.size(); ++i)
        if (line_[i] == ',' && line_[i - 1] >= '0' && line_[i - 1] <= '9' && line_[i + 1] >= '0' && line_[i + 1] <= '9')
            return true;
    return false;
}

void Reader::point() {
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

void Reader::accept_point(const std::array<double, 8>& record) {
    ++points_in_curve_;
    std::span<const double> r(record.data(), static_cast<std::size_t>(info_.basis->columns));
    handler_.control_point(r);
    if (overrides_.points_only) return;
    if (auto d = driver_->push(r)) report_curve(*d);
}

bool Reader::plain_point(std::string_view line) {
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

void Reader::end_of_curve() {
    if (!driver_) return;
    if (auto d = overrides_.points_only ? MaybeDiagnostic{} : driver_->finish()) report_curve(*d);
    driver_.reset();
    handler_.end_curve();
}

}  // namespace pts_detail

using pts_detail::Reader;

std::optional<double> parse_number(std::string_view s) {
    if (s.empty()) return std::nullopt;
    const char* b = s.data();
    const char* e = s.data() + s.size();
    if (*b == '+') ++b;
    if (b == e) return std::nullopt;
    // Only decimal digits, one dot, one exponent: rules out inf, nan, hex floats.
    char c0 = *b == '-' ? (b + 1 < e ? b[1] : '\0') : *b;
    if (!((c0 >= '0' && c0 <= '9') || c0 == '.')) return std::nullopt;
    for (const char* p = b; p < e; ++p) {
        char c = *p;
        if (c == 'x' || c == 'X' || c == 'p' || c == 'P') return std::nullopt;
    }
    double v = 0;
    if (parse_plain_decimal(b, e, v) == e) return v;
    auto r = std::from_chars(b, e, v, std::chars_format::general);
    if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v)) return std::nullopt;
    return v;
}

void read_pts(LineReader& in, const Overrides& overrides, CurveHandler& handler, const PtsOptions& options) {
    Reader(in, overrides, options, handler).run();
}

std::vector<std::string_view> pts_directive_names() { return Reader::directive_names(); }

}  // namespace splice::formats