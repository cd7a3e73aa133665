#include "render_options.hpp"

#include <cmath>
#include <cctype>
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

// rsvg-convert's page lengths in px at `dpi`, or nullopt: the lengths of
// formats/length.hpp (parse_length, a bare number px), with a blank allowed
// between the number and its unit and the pica (pc, 12 pt), as rsvg-convert
// reads them.
std::optional<double> css_length(const std::string& text, double dpi) {
    std::string t = trim(text);
    std::size_t unit = t.size();
    while (unit > 0 && std::isalpha(static_cast<unsigned char>(t[unit - 1]))) --unit;
    std::string number = trim(t.substr(0, unit)), suffix = t.substr(unit);
    if (suffix == "pc") {
        auto v = parse_number(number);
        return v ? std::optional<double>(*v * dpi / 6) : std::nullopt;
    }
    auto l = parse_length(number + suffix, LengthUnit::px);
    return l ? std::optional<double>(l->px(dpi)) : std::nullopt;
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
