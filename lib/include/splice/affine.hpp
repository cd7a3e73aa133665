// Affine: 2-D affine transforms, the value SVG's `transform` functions denote.
//
// SVG's matrix(a b c d e f) maps (x, y) to (a·x + c·y + e, b·x + d·y + f).
// Composition follows SVG's order: in `transform="A B"` the point is mapped
// by B first, then by A, and that is `A * B` here; a child's transform
// inside a group's is `group * child`.
#pragma once

#include <cmath>
#include <numbers>

#include <splice/cubic_bezier.hpp>

namespace splice {

struct Affine {
    double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;

    constexpr Vec2 apply(Vec2 p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
    // The linear part only (for vectors).
    constexpr Vec2 apply_linear(Vec2 v) const { return {a * v.x + c * v.y, b * v.x + d * v.y}; }
    constexpr CubicBezier apply(const CubicBezier& q) const { return {apply(q.p0), apply(q.p1), apply(q.p2), apply(q.p3)}; }
    constexpr bool is_identity() const { return a == 1 && b == 0 && c == 0 && d == 1 && e == 0 && f == 0; }
    constexpr double determinant() const { return a * d - b * c; }
    // The largest factor by which the transform stretches a length (the
    // largest singular value); an error bound of t after the transform needs
    // t / max_scale() before it.
    double max_scale() const {
        double p = a * a + b * b + c * c + d * d;
        double q = determinant();
        double disc = std::sqrt(std::fmax(0.0, p * p - 4 * q * q));
        return std::sqrt((p + disc) / 2);
    }

    static constexpr Affine translate(double tx, double ty) { return {1, 0, 0, 1, tx, ty}; }
    static constexpr Affine scale(double sx, double sy) { return {sx, 0, 0, sy, 0, 0}; }
    // Rotation by `degrees` (positive turns +x towards +y, as in SVG).
    static Affine rotate(double degrees) {
        double r = degrees * std::numbers::pi / 180, cs = std::cos(r), sn = std::sin(r);
        // Exact quarter turns keep integer coordinates integer.
        double m = std::fmod(degrees, 360.0);
        if (m < 0) m += 360;
        if (m == 0) cs = 1, sn = 0;
        else if (m == 90) cs = 0, sn = 1;
        else if (m == 180) cs = -1, sn = 0;
        else if (m == 270) cs = 0, sn = -1;
        return {cs, sn, -sn, cs, 0, 0};
    }
    // rotate(θ, cx, cy) = translate(cx, cy) rotate(θ) translate(−cx, −cy).
    static Affine rotate(double degrees, double cx, double cy);
    static Affine skew_x(double degrees) { return {1, 0, std::tan(degrees * std::numbers::pi / 180), 1, 0, 0}; }
    static Affine skew_y(double degrees) { return {1, std::tan(degrees * std::numbers::pi / 180), 0, 1, 0, 0}; }

    friend constexpr bool operator==(const Affine&, const Affine&) = default;
};

// (m * n).apply(p) == m.apply(n.apply(p)).
constexpr Affine operator*(const Affine& m, const Affine& n) {
    return {m.a * n.a + m.c * n.b,       m.b * n.a + m.d * n.b,       m.a * n.c + m.c * n.d,
            m.b * n.c + m.d * n.d,       m.a * n.e + m.c * n.f + m.e, m.b * n.e + m.d * n.f + m.f};
}

inline Affine Affine::rotate(double degrees, double cx, double cy) {
    return translate(cx, cy) * rotate(degrees) * translate(-cx, -cy);
}

}  // namespace splice
