// CubicBezier: the one output segment type of every conversion.
//
// Q(u) = (1-u)³V0 + 3u(1-u)²V1 + 3u²(1-u)V2 + u³V3, u in [0, 1] (the notes'
// "Finding Q(u)"). Members are the short intrinsic operations; longer kernels
// (bounds, arc length, curvature) are free functions.
#pragma once

#include <array>
#include <utility>

#include <splice/vec2.hpp>

namespace splice {

struct CubicBezier {
    Vec2 p0, p1, p2, p3;

    // de Casteljau at u: three levels of lerps (the notes' V_i^1, V_i^2, Q).
    constexpr Vec2 eval(double u) const {
        Vec2 a = lerp(p0, p1, u), b = lerp(p1, p2, u), c = lerp(p2, p3, u);
        Vec2 d = lerp(a, b, u), e = lerp(b, c, u);
        return lerp(d, e, u);
    }
    // Q'(u) = 3[(1-u)²(V1-V0) + 2u(1-u)(V2-V1) + u²(V3-V2)]; Q'(0) = 3(V1-V0).
    constexpr Vec2 derivative(double u) const {
        Vec2 d0 = p1 - p0, d1 = p2 - p1, d2 = p3 - p2;
        double s = 1 - u;
        return 3.0 * (s * s * d0 + 2.0 * u * s * d1 + u * u * d2);
    }
    // Q''(u) = 6[(1-u)(V0 - 2V1 + V2) + u(V1 - 2V2 + V3)]; Q''(0) = 6(V0 - 2V1 + V2).
    constexpr Vec2 second_derivative(double u) const {
        Vec2 a = p0 - 2.0 * p1 + p2, b = p1 - 2.0 * p2 + p3;
        return 6.0 * ((1 - u) * a + u * b);
    }
    // Q''' is constant: 6(-V0 + 3V1 - 3V2 + V3).
    constexpr Vec2 third_derivative() const { return 6.0 * (p3 - p0 + 3.0 * (p1 - p2)); }

    // Split at u by de Casteljau; the halves share the split point exactly.
    constexpr std::pair<CubicBezier, CubicBezier> split(double u) const {
        Vec2 a = lerp(p0, p1, u), b = lerp(p1, p2, u), c = lerp(p2, p3, u);
        Vec2 d = lerp(a, b, u), e = lerp(b, c, u);
        Vec2 m = lerp(d, e, u);
        return {CubicBezier{p0, a, d, m}, CubicBezier{m, e, c, p3}};
    }
    // The piece over [u0, u1] reparameterised to [0, 1].
    constexpr CubicBezier subsegment(double u0, double u1) const {
        if (u0 == 0 && u1 == 1) return *this;
        CubicBezier right = u0 == 0 ? *this : split(u0).second;
        if (u1 == 1) return right;
        double t = (u1 - u0) / (1 - u0);
        return right.split(t).first;
    }
    // A straight line as a cubic: controls at 1/3 and 2/3, so the speed is constant.
    static constexpr CubicBezier line(Vec2 a, Vec2 b) {
        return {a, a + (b - a) / 3.0, b - (b - a) / 3.0, b};
    }

    friend constexpr bool operator==(const CubicBezier&, const CubicBezier&) = default;
};

struct Rect {
    Vec2 min{}, max{};
    bool empty = true;

    void add(Vec2 p) {
        if (empty) { min = max = p; empty = false; return; }
        if (p.x < min.x) min.x = p.x;
        if (p.y < min.y) min.y = p.y;
        if (p.x > max.x) max.x = p.x;
        if (p.y > max.y) max.y = p.y;
    }
    void add(const Rect& r) {
        if (!r.empty) { add(r.min); add(r.max); }
    }
    double width() const { return empty ? 0.0 : max.x - min.x; }
    double height() const { return empty ? 0.0 : max.y - min.y; }
};

// The tight bounding box: end points plus the extrema where Q'(u) = 0 in (0, 1).
Rect tight_bounds(const CubicBezier& c);
// The bounding box of the four control points (contains the curve: convex hull).
Rect control_bounds(const CubicBezier& c);

}  // namespace splice
