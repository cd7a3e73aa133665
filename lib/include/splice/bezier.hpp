// Bezier: a Bézier curve of any degree n (n + 1 control points).
//
// Two independent evaluations are kept on purpose: de Casteljau (stable,
// the one used for output) and the Bernstein sum Σ C(n,i) uⁱ(1-u)ⁿ⁻ⁱ Vᵢ (the
// notes' closed form, used by tests as an independent check). Degree
// elevation is exact in exact arithmetic: the elevated curve is the same
// polynomial, so elevating degree ≤ 3 to a cubic changes nothing but rounding.
#pragma once

#include <vector>

#include <splice/cubic_bezier.hpp>

namespace splice {

// b_i^n(u) = C(n, i) uⁱ (1-u)ⁿ⁻ⁱ.
double bernstein(int n, int i, double u);
// C(n, k) as a double (exact for n ≤ 64 up to rounding of the final value).
double binomial(int n, int k);

struct Bezier {
    std::vector<Vec2> points;  // degree = points.size() - 1

    int degree() const { return static_cast<int>(points.size()) - 1; }
    Vec2 eval(double u) const;            // de Casteljau
    Vec2 eval_bernstein(double u) const;  // Σ bᵢⁿ(u) Vᵢ
    Bezier derivative() const;            // n(Vᵢ₊₁ - Vᵢ), degree n - 1
    std::pair<Bezier, Bezier> split(double u) const;
    // One degree higher, same curve: Wᵢ = i/(n+1) Vᵢ₋₁ + (1 - i/(n+1)) Vᵢ.
    Bezier elevate() const;
    // Exact cubic of a curve of degree 1 to 3 (precondition: 1 ≤ degree ≤ 3).
    CubicBezier to_cubic() const;
};

}  // namespace splice
