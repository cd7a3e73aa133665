#include "render_options.hpp"

#include <cmath>
#include <cstring>
#include <optional>

#include "validators.hpp"

#include <splice/formats/errors.hpp>
#include <splice/formats/pts_reader.hpp>

namespace splice::cmd {

using namespace splice::formats;

namespace {

std::string trim(std::string s) {
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.pop_back();
    std::size_t i = 0;
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    return s.substr(i);
}

// The number and the px per unit at `dpi`, or nullopt.
std::optional<double> css_length(const std::string& text, double dpi) {
    static const struct {
        const char* unit;
        double per_inch;  // units per inch; 0: px
    } kUnits[] = {{"px", 0}, {"in", 1}, {"cm", 2.54}, {"mm", 25.4}, {"pt", 72}, {"pc", 6}};
    std::string t = trim(text);
    for (const auto& u : kUnits) {
        std::size_t n = std::strlen(u.unit);
        if (t.size() > n && t.compare(t.size() - n, n, u.unit) == 0) {
            auto v = parse_number(trim(t.substr(0, t.size() - n)));
            if (!v) return std::nullopt;
            return u.per_inch == 0 ? *v : *v * dpi / u.per_inch;
        }
    }
    return parse_number(t);
}

}  // namespace

double css_length_px(const std::string& text, double dpi, const std::string& option) {
    auto v = css_length(text, dpi);
    if (!v || !std::isfinite(*v))
        throw Error(kExitUsage, option + ": expected a length (a number, or with px, in, cm, mm, pt or pc), found " +
                                    quote(text));
    return *v;
}

CLI::Validator css_length() {
    return CLI::Validator(
        [](std::string& v) {
            auto x = css_length(v, 96);
            if (x && std::isfinite(*x)) return std::string();
            return "expected a length (a number, or with px, in, cm, mm, pt or pc), found " + v;
        },
        "LENGTH");
}

const char* show_names() {
    return "points, polygon, joints, hull, tangents, comb, casteljau=U, osculating=U, labels, axes, grid, legend";
}

ShowList parse_show(const std::string& list) {
    ShowList s;
    std::size_t start = 0;
    while (start <= list.size()) {
        std::size_t comma = list.find(',', start);
        std::string item = trim(list.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        start = comma == std::string::npos ? list.size() + 1 : comma + 1;
        if (item.empty()) continue;
        std::string key = item, value;
        if (auto eq = item.find('='); eq != std::string::npos) {
            key = item.substr(0, eq);
            value = item.substr(eq + 1);
        }
        auto param = [&]() {
            auto u = parse_number(value);
            if (!u || *u < 0 || *u > 1)
                throw Error(kExitUsage, "--show: " + key + " needs a parameter in [0, 1] (" + key + "=0.5), found " +
                                            quote(item));
            return *u;
        };
        bool flag = value.empty() && item.find('=') == std::string::npos;
        if (key == "casteljau") s.casteljau.push_back(param());
        else if (key == "osculating") s.osculating.push_back(param());
        else if (flag && key == "points") s.points = true;
        else if (flag && key == "polygon") s.polygon = true;
        else if (flag && key == "joints") s.joints = true;
        else if (flag && key == "hull") s.hull = true;
        else if (flag && key == "tangents") s.tangents = true;
        else if (flag && key == "comb") s.comb = true;
        else if (flag && key == "labels") s.labels = true;
        else if (flag && key == "axes") s.axes = true;
        else if (flag && key == "grid") s.grid = true;
        else if (flag && key == "legend") s.legend = true;
        else throw Error(kExitUsage, "--show: unknown element " + quote(item) + " (expected " + show_names() + ")");
    }
    return s;
}

std::vector<double> parse_dash(const std::string& text, const std::string& option) {
    std::vector<double> d;
    for (const Length& l : parse_dash_lengths(text, option)) {
        if (l.on_output())
            throw Error(kExitUsage, option + ": expected lengths in input units like 4,2 (no unit here), found " + quote(text));
        d.push_back(l.value);
    }
    return d;
}

std::vector<Length> parse_dash_lengths(const std::string& text, const std::string& option) {
    std::vector<Length> d;
    if (trim(text) == "none") return d;
    std::string cur;
    double sum = 0;
    auto flush = [&] {
        if (cur.empty()) return;
        auto v = parse_length(cur);
        if (!v || v->value < 0)
            throw Error(kExitUsage, option + ": expected non-negative lengths like 4,2 or 3pt,2pt, found " + quote(cur));
        if (!d.empty() && d.front().on_output() != v->on_output())
            throw Error(kExitUsage, option + ": dash lengths are all in input units or all with a unit, found " + quote(text));
        d.push_back(*v);
        sum += v->px();
        cur.clear();
    };
    for (char c : text) {
        if (c == ',' || c == ' ') flush();
        else cur += c;
    }
    flush();
    if (d.empty() || sum <= 0) throw Error(kExitUsage, option + ": expected lengths like 4,2 (not all 0), or none");
    return d;
}

void add_frame_option(CLI::App* sub, std::vector<double>& frame) {
    sub->add_option("--frame", frame,
                    "the drawn region X0,Y0,X1,Y1 in input units, whatever the curves reach (over the file's `frame`; "
                    "no margin): moving a point no longer changes the picture's size")
        ->delimiter(',')
        ->expected(4)
        ->check(finite_number());
}

CurveStyle::Region frame_option(const std::vector<double>& v) {
    CurveStyle::Region r{v[0], v[1], v[2], v[3]};
    if (!(r.x1 > r.x0) || !(r.y1 > r.y0))
        throw Error(kExitUsage, "--frame: expected X0,Y0,X1,Y1 with X0 < X1 and Y0 < Y1");
    if (!std::isfinite(r.x1 - r.x0) || !std::isfinite(r.y1 - r.y0))
        throw Error(kExitUsage, "--frame: the region is larger than the largest double (1.8e308)");
    return r;
}

}  // namespace splice::cmd
