// The pieces of flatten.cpp that the optimal method (flatten_optimal.cpp) shares:
// the unit-size chain, the density of chords and the exact chord check.
// Internal to lib/src; the interface is flatten.hpp. Inline: they run in
// optimal's hot loop.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include <splice/flatten.hpp>

#include "numeric.hpp"
#include "scale.hpp"

namespace splice::flatten_detail {

constexpr int kMaxDepth = 60;           // recursion bound for the halving methods
constexpr double kCornerAngle = 1e-6;   // radians: a joint that turns less is never a corner
constexpr double kSharpAngle = 0.1;     // radians: a joint that turns more is always a corner

// The chain scaled by 2^-scale to unit size (see flatten_append), cubic by
// cubic on demand: the very values a scaled copy would hold, without the copy
// (an allocation, and a pass through memory, as large as the chain).
struct UnitChain {
    std::span<const CubicBezier> original;
    int scale = 0;
    bool by_factor = true;  // 2^-scale is a normal double: one product per coordinate
    double down = 1;
    CubicBezier operator[](std::size_t k) const {
        const CubicBezier& c = original[k];
        return by_factor ? CubicBezier{c.p0 * down, c.p1 * down, c.p2 * down, c.p3 * down} : detail::scaled(c, -scale);
    }
    Vec2 end(std::size_t k) const { return by_factor ? original[k].p3 * down : detail::scaled(original[k].p3, -scale); }
    std::size_t size() const { return original.size(); }
};

// ---- optimal: density integral, equal-density cuts, exact chord check ------


// √(x² + y²) without hypot's care for overflow (coordinates here are far
// below 1e150) and at a fraction of its cost; hot loops only.
inline double norm(Vec2 v) { return std::sqrt(dot(v, v)); }

// g(u) = √|κ|·|Q'| = √(|Q' × Q''| / |Q'|): the density of chords per √(8 TOL),
// from the legs L1 = V1 − V0, L2 = V2 − V1, L3 = V3 − V2 (Q'/3 and Q''/6 are
// their Bernstein combinations); 0 where there is no tangent (NaN) or it is ∞.
inline double density(Vec2 l1, Vec2 l2, Vec2 l3, double u) {
    const double v = 1 - u;
    const Vec2 d1 = v * v * l1 + 2 * u * v * l2 + u * u * l3;  // Q'/3
    const Vec2 d2 = v * (l2 - l1) + u * (l3 - l2);             // Q''/6
    const double g = std::sqrt(6 * std::fabs(cross(d1, d2)) / norm(d1));
    return g < 1e150 ? g : 0.0;
}
inline double density(const CubicBezier& c, double u) { return density(c.p1 - c.p0, c.p2 - c.p1, c.p3 - c.p2, u); }

struct Range {
    double min, max;
};

// Range over [u0, u1] of f(u) = f0 + f1·u + f2·u² + f3·u³: the ends and the
// zeros of f' inside.
inline Range power_range(double f0, double f1, double f2, double f3, double u0, double u1) {
    auto f = [&](double u) { return f0 + u * (f1 + u * (f2 + u * f3)); };
    double e0 = f(u0), e1 = f(u1);
    Range r{std::min(e0, e1), std::max(e0, e1)};
    double roots[2];
    int n = detail::quadratic_roots(3 * f3, 2 * f2, f1, u0, u1, roots);
    for (int i = 0; i < n; ++i) {
        double v = f(roots[i]);
        r.min = std::min(r.min, v);
        r.max = std::max(r.max, v);
    }
    return r;
}

// The exact bound √(h² + overshoot²) of the curve between a and b against the
// chord pa pb (see the header). The offset h(u) = d × (Q(u) − a) and the
// projection d·(Q(u) − a) are cubics in u; in power form their extremes
// need no subsegment.
inline double chord_error(const UnitChain& chain, ChainPosition a, Vec2 pa, ChainPosition b, Vec2 pb) {
    Vec2 d = pb - pa;
    double len = norm(d);
    double h = 0, lo = 0, hi = 0, far = 0;
    for (std::size_t k = a.segment; k <= b.segment; ++k) {
        double u0 = k == a.segment ? a.u : 0, u1 = k == b.segment ? b.u : 1;
        if (!(u1 > u0)) continue;
        const CubicBezier c = chain[k];
        if (len == 0) {  // a closed loop's single chord: the hull's farthest point bounds it
            CubicBezier q = c.subsegment(u0, u1);
            for (Vec2 w : {q.p0, q.p1, q.p2, q.p3}) far = std::max(far, length(w - pa));
            continue;
        }
        // Q(u) − a = C0 + C1·u + C2·u² + C3·u³
        Vec2 c0 = c.p0 - pa, c1 = 3.0 * (c.p1 - c.p0), c2 = 3.0 * (c.p0 - 2.0 * c.p1 + c.p2),
             c3 = c.p3 - c.p0 + 3.0 * (c.p1 - c.p2);
        Range off = power_range(cross(d, c0), cross(d, c1), cross(d, c2), cross(d, c3), u0, u1);
        Range along = power_range(dot(d, c0), dot(d, c1), dot(d, c2), dot(d, c3), u0, u1);
        h = std::max(h, std::max(-off.min, off.max));
        lo = std::min(lo, along.min);
        hi = std::max(hi, along.max);
    }
    if (len == 0) return far;
    h /= len;
    double over = std::max({-lo / len, hi / len - len, 0.0});
    return std::sqrt(h * h + over * over);
}

// Global parameter midpoint of two positions (for pieces where the density vanishes).
inline ChainPosition parameter_midpoint(ChainPosition a, ChainPosition b) {
    double ga = static_cast<double>(a.segment) + a.u, gb = static_cast<double>(b.segment) + b.u;
    double m = 0.5 * (ga + gb);
    auto k = static_cast<std::size_t>(m);
    if (k > b.segment) k = b.segment;
    double u = m - static_cast<double>(k);
    if (k == b.segment && u > b.u) u = b.u;
    return {k, std::clamp(u, 0.0, 1.0)};
}

// The optimal method on the unit-size chain (flatten_optimal.cpp): appends
// the vertices after the chain's start.
void flatten_optimal(const UnitChain& chain, double tol, std::vector<Vertex>& out);

}  // namespace splice::flatten_detail
