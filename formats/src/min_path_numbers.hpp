// The number layer of convert --max-error (min_path.cpp): numbers on decimal
// grids (k·10^-d) as the shortest text SVG reads, the shortest decimal in an
// interval, the packed size of a command's numbers (`.5`, `-` and a second
// `.` as separators), and the point of a grid nearest a target. Shared by the
// command search and MinPathOut in min_path.cpp only (one translation unit:
// the functions are inline so that the search's hot loops keep them inlined).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <splice/formats/number.hpp>
#include <splice/quantize.hpp>
#include <splice/vec2.hpp>

namespace splice::formats::min_path_numbers {

using I = std::int64_t;

// Multiples of 10^-d beyond this many units are not exact in a double.
inline constexpr double kMaxUnits = 4e15;

// k · 10^-d as the shortest text SVG reads: no leading zero, no trailing zeros.
inline std::string grid_number(I k, int d) {
    if (k == 0) return "0";
    std::string s = k < 0 ? "-" : "";
    std::string digits = std::to_string(k < 0 ? -k : k);
    if (d <= 0) return s + digits + std::string(static_cast<std::size_t>(-d), '0');
    if (digits.size() <= static_cast<std::size_t>(d)) digits.insert(0, static_cast<std::size_t>(d) + 1 - digits.size(), '0');
    std::string whole = digits.substr(0, digits.size() - d), frac = digits.substr(digits.size() - d);
    while (!frac.empty() && frac.back() == '0') frac.pop_back();
    if (whole == "0") whole.clear();
    s += whole;
    if (!frac.empty()) s += '.' + frac;
    return s;
}

// What a reader makes of grid_number(k, d): the decimal k·10^-d rounded
// once to a double, which is k / 10^d (or k · 10^-d) when both are exact
// doubles (|k| < 2^53, |d| ≤ 22), one correctly rounded operation.
inline constexpr double p10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                          1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// 10^d (exact for |d| ≤ 22).
inline double pow10(int d) { return d >= 0 && d <= 22 ? p10[d] : d < 0 && d >= -22 ? 1 / p10[-d] : std::pow(10.0, d); }

// |a - b| without hypot (the coordinates here are far from overflow; an
// overflow gives ∞, which no budget accepts).
inline double dist(Vec2 a, Vec2 b) {
    double x = a.x - b.x, y = a.y - b.y;
    return std::sqrt(x * x + y * y);
}

inline double grid_value(I k, int d, const std::string& text) {
    if (d >= 0 && d <= 22) return static_cast<double>(k) / p10[d];
    if (d < 0 && d >= -22) return static_cast<double>(k) * p10[-d];
    return std::strtod(text.c_str(), nullptr);
}

struct Num {
    std::string text;
    double value = 0;  // what a reader makes of text
};

// The shortest decimal text whose value lies in [lo, hi]: the fewest
// decimals that put a multiple of 10^-d in the interval, and of those the
// multiple nearest `target` (leaving the most of the budget to the rest).
inline std::optional<Num> shortest_in(double lo, double hi, double target) {
    if (!(lo <= hi)) return std::nullopt;
    if (lo <= 0 && 0 <= hi) return Num{"0", 0};
    double mag = std::max(std::fabs(lo), std::fabs(hi));
    if (!std::isfinite(mag)) return std::nullopt;
    for (int d = -static_cast<int>(std::floor(std::log10(mag))); d <= 20; ++d) {
        double scale = pow10(d);
        double kl = std::ceil(lo * scale), kh = std::floor(hi * scale);
        if (!(std::fabs(kl) < kMaxUnits && std::fabs(kh) < kMaxUnits)) return std::nullopt;
        if (kl > kh) continue;
        I a = static_cast<I>(kl), b = static_cast<I>(kh);
        I k = std::clamp<I>(std::llround(target * scale), a, b);
        for (I c : {k, k + 1, k - 1}) {
            if (c < a || c > b) continue;
            std::string s = grid_number(c, d);
            double v = grid_value(c, d, s);
            if (lo <= v && v <= hi) return Num{std::move(s), v};
        }
    }
    return std::nullopt;
}

// Where the packing of the next command starts from: the last command
// letter (0 at the start) and whether the last number had a dot.
struct PackState {
    char last = 0;
    bool dot = false;
};

// Whether argument j of `letter` follows an arc flag (the sweep flag, or
// the coordinate after it): a flag is one character, so what follows it
// needs no separator (SVG's grammar: `flag comma-wsp? flag comma-wsp?
// coordinate-pair`; `a1 1 0 01.5 2` is large 0, sweep 1, x 1.5).
inline bool after_flag(char letter, std::size_t j) { return (letter == 'A' || letter == 'a') && (j % 7 == 4 || j % 7 == 5); }

// The command `letter` (dropped when it repeats the last one) and its
// numbers, packed as SVG allows; `st` becomes the state after it.
inline std::string encode(char letter, const std::vector<std::string>& args, PackState& st) {
    std::string s;
    bool after_number = st.last != 0 && st.last != 'Z';
    if (letter != st.last || st.last == 0) {
        s += letter;
        after_number = false;
    }
    // After M the implicit command is L (after m, l).
    st.last = letter == 'M' ? 'L' : letter == 'm' ? 'l' : letter;
    for (std::size_t j = 0; j < args.size(); ++j) {
        const std::string& n = args[j];
        bool has_dot = n.find('.') != std::string::npos;
        if (after_number && !after_flag(letter, j) && n[0] != '-' && !(n[0] == '.' && st.dot)) s += ' ';
        s += n;
        after_number = true;
        st.dot = has_dot;
    }
    return s;
}

// encode(letter, args, st).size(), without building the text.
inline std::size_t encoded_size(char letter, const std::vector<std::string>& args, PackState st) {
    std::size_t n = 0;
    bool after_number = st.last != 0 && st.last != 'Z';
    if (letter != st.last || st.last == 0) ++n, after_number = false;
    for (std::size_t j = 0; j < args.size(); ++j) {
        const std::string& a = args[j];
        bool has_dot = a.find('.') != std::string::npos;
        if (after_number && !after_flag(letter, j) && a[0] != '-' && !(a[0] == '.' && st.dot)) ++n;
        n += a.size();
        after_number = true;
        st.dot = has_dot;
    }
    return n;
}

// A point written within a disc: its two numbers, where a reader puts it
// (origin + values), and how far that is from the exact point.
struct PointChoice {
    std::string x, y;
    Vec2 at;
    double error = 0;
};

// The shortest numbers for `target` within `r`, as offsets from `origin`
// (the origin for absolute commands, the current point for relative ones):
// x within r/√2 first (so y keeps at least as much), then y with what is
// left, then x again with what y left.
inline std::optional<PointChoice> choose_point(Vec2 target, double r, Vec2 origin) {
    auto pick = [&](double t, double o, double b) { return shortest_in(t - b - o, t + b - o, t - o); };
    auto nx = pick(target.x, origin.x, r / std::sqrt(2.0));
    if (!nx) return std::nullopt;
    double ex = std::fabs(origin.x + nx->value - target.x);
    auto ny = pick(target.y, origin.y, std::sqrt(std::max(0.0, r * r - ex * ex)));
    if (!ny) return std::nullopt;
    double ey = std::fabs(origin.y + ny->value - target.y);
    if (auto nx2 = pick(target.x, origin.x, std::sqrt(std::max(0.0, r * r - ey * ey))); nx2 && nx2->text.size() < nx->text.size())
        nx = std::move(nx2);
    Vec2 at{origin.x + nx->value, origin.y + ny->value};
    return PointChoice{std::move(nx->text), std::move(ny->text), at, dist(at, target)};
}


// What packing needs of a number's text: its length, first character, and
// whether it has a dot.
struct Shape {
    std::size_t len = 0;
    char first = 0;
    bool dot = false;
};

inline Shape shape_of(const std::string& s) { return {s.size(), s[0], s.find('.') != std::string::npos}; }

// shape_of(grid_number(k, d)), without building the text.
inline Shape grid_shape(I k, int d) {
    if (k == 0) return {1, '0', false};
    bool neg = k < 0;
    I a = neg ? -k : k;
    while (d > 0 && a % 10 == 0) a /= 10, --d;
    std::size_t n = 1;
    for (I t = a; t >= 10; t /= 10) ++n;
    Shape sh;
    if (d <= 0) sh = {n + static_cast<std::size_t>(-d), '1', false};
    else if (n > static_cast<std::size_t>(d)) sh = {n + 1, '1', true};
    else sh = {static_cast<std::size_t>(d) + 1, '.', true};
    if (neg) ++sh.len, sh.first = '-';
    return sh;
}

// encode(letter, ·, st).size() for numbers of these shapes (not for A, whose
// flags pack as encoded_size says).
inline std::size_t packed_size(char letter, std::initializer_list<Shape> args, PackState st) {
    std::size_t n = 0;
    bool after_number = st.last != 0 && st.last != 'Z';
    if (letter != st.last || st.last == 0) ++n, after_number = false;
    for (const Shape& a : args) {
        if (after_number && a.first != '-' && !(a.first == '.' && st.dot)) ++n;
        n += a.len;
        after_number = true;
        st.dot = a.dot;
    }
    return n;
}

// `target` on the grid 10^-d as an offset from `origin`, its text not yet built.
struct GridPoint {
    I kx, ky;
    int d;
    Vec2 at;
    Shape sx, sy;
    std::string x() const { return grid_number(kx, d); }
    std::string y() const { return grid_number(ky, d); }
};

inline std::optional<GridPoint> grid_point(Vec2 target, Vec2 origin, int d) {
    double scale = pow10(d);
    double kx = std::round((target.x - origin.x) * scale), ky = std::round((target.y - origin.y) * scale);
    if (!(std::fabs(kx) < kMaxUnits && std::fabs(ky) < kMaxUnits)) return std::nullopt;
    I ix = static_cast<I>(kx), iy = static_cast<I>(ky);
    // grid_value's text argument is used only beyond 10^±22.
    Vec2 at{origin.x + (std::abs(d) <= 22 ? grid_value(ix, d, {}) : grid_value(ix, d, grid_number(ix, d))),
            origin.y + (std::abs(d) <= 22 ? grid_value(iy, d, {}) : grid_value(iy, d, grid_number(iy, d)))};
    return GridPoint{ix, iy, d, at, grid_shape(ix, d), grid_shape(iy, d)};
}

}  // namespace splice::formats::min_path_numbers
