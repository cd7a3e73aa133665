#include <splice/overlay.hpp>

#include <splice/analysis.hpp>

#include <algorithm>
#include <cmath>

namespace splice {

std::vector<Vec2> convex_hull(std::vector<Vec2> p) {
    std::sort(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    p.erase(std::unique(p.begin(), p.end()), p.end());
    if (p.size() < 3) return p;
    std::vector<Vec2> h(2 * p.size());
    std::size_t k = 0;
    // Lower chain left to right, then upper chain right to left; pop while the
    // last two points and the new one do not turn left (drops collinear ones).
    for (std::size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
        h[k++] = p[i];
    }
    for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
        while (k >= lower && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
        h[k++] = p[i];
    }
    h.resize(k - 1);  // the last point repeats the first
    return h;
}

double comb_curvature(const CubicBezier& c, double u) {
    double k = curvature(c, u);  // analysis.hpp: infinite at a cusp
    return std::isfinite(k) ? k : 0;
}

std::optional<Vec2> unit_normal(const CubicBezier& c, double u) {
    Vec2 d = c.derivative(u);
    double s = length(d);
    if (s == 0) return std::nullopt;
    return Vec2{-d.y / s, d.x / s};
}

std::optional<Circle> osculating_circle(const CubicBezier& c, double u, double max_radius) {
    double k = comb_curvature(c, u);
    auto n = unit_normal(c, u);
    if (k == 0 || !n || !std::isfinite(k)) return std::nullopt;
    double r = 1 / std::fabs(k);
    if (!(r <= max_radius)) return std::nullopt;
    return Circle{c.eval(u) + (1 / k) * *n, r};
}

std::vector<std::vector<Vec2>> casteljau_levels(const std::vector<Vec2>& control, double u) {
    std::vector<std::vector<Vec2>> levels;
    if (control.empty()) return levels;
    levels.push_back(control);
    while (levels.back().size() > 1) {
        const auto& prev = levels.back();
        std::vector<Vec2> next(prev.size() - 1);
        for (std::size_t i = 0; i + 1 < prev.size(); ++i) next[i] = lerp(prev[i], prev[i + 1], u);
        levels.push_back(std::move(next));
    }
    return levels;
}

}  // namespace splice
