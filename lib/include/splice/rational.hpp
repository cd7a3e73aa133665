// RationalBezier: one rational Bézier curve of any degree, the exact form of
// every piece splice approximates (high-degree Bézier, rational Bézier, NURBS
// pieces after knot insertion).
//
// Q(u) = Σ bᵢⁿ(u) wᵢ Vᵢ / Σ bᵢⁿ(u) wᵢ,  u in [0, 1], wᵢ > 0 (the notes'
// "Rational polynomial curves": control points lofted to (wᵢVᵢ, wᵢ),
// evaluated in homogeneous coordinates and normalised by w(u)). With all
// weights equal the curve is the polynomial Bézier of the same points.
// Evaluation is de Casteljau on the homogeneous points; u = 0 and u = 1
// return the end control points exactly.
#pragma once

#include <utility>
#include <vector>

#include <splice/bezier.hpp>

namespace splice {

// A homogeneous point (w·x, w·y, w).
struct Vec3 {
    double x = 0, y = 0, w = 0;
};
constexpr Vec3 lerp(Vec3 a, Vec3 b, double u) {
    return {(1 - u) * a.x + u * b.x, (1 - u) * a.y + u * b.y, (1 - u) * a.w + u * b.w};
}
constexpr Vec3 lift(Vec2 p, double w) { return {p.x * w, p.y * w, w}; }

struct RationalBezier {
    std::vector<Vec2> points;
    std::vector<double> weights;  // same size as points, all > 0

    static RationalBezier polynomial(std::vector<Vec2> points);
    static RationalBezier from_homogeneous(const std::vector<Vec3>& h);

    int degree() const { return static_cast<int>(points.size()) - 1; }
    Vec2 eval(double u) const { return eval_with_derivative(u).first; }
    // Q(u) and Q'(u) = (H'(u).xy − Q(u)·H'(u).w) / H(u).w.
    std::pair<Vec2, Vec2> eval_with_derivative(double u) const;
    // All weights equal: the curve is the polynomial Bézier of its points.
    bool is_polynomial() const;
};

}  // namespace splice
