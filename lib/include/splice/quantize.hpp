// Error bounds for writing curves with fewer digits (convert --max-error).
//
// Moving every control point of a cubic by at most δ moves each point of the
// curve by at most δ (B(u) is a convex combination of the control points with
// the same weights before and after), so the Hausdorff distance between the
// two curves is at most δ. Rounding both coordinates to a grid of step q moves
// a point by at most q·√2/2: that is grid_error(q).
//
// A cubic lies in the convex hull of its control points; when p1 and p2 are
// within e of the chord p0p3, so is the hull, hence the curve (curve → chord
// ≤ e); the curve runs continuously from p0 to p3, so its projection on the
// chord's line covers the chord and every chord point has a curve point at
// most e away (chord → curve ≤ e). chord_deviation is that e.
//
// These are the bounds that make the finest grid tried safe without
// measuring; the writer still measures what it wrote (distance.hpp).
#pragma once

#include <splice/cubic_bezier.hpp>

namespace splice {

// The largest distance a point moves when both coordinates are rounded to
// multiples of q.
double grid_error(double q);

// The fewest decimals d such that grid_error(10^-d) ≤ tol (tol > 0); a
// negative d is a grid of 10^-d (d = -1: tens).
int safe_decimals(double tol);

// max(distance(p1, chord), distance(p2, chord)): a bound on the Hausdorff
// distance between the cubic and its chord p0p3.
double chord_deviation(const CubicBezier& c);

}  // namespace splice

namespace splice {

// A bound on the Hausdorff distance between two cubics from their common
// parametrisation: max over u in [0, 1] of |a(u) - b(u)| (every point a(u)
// has b(u) that near, and back). The difference a - b is a cubic; its
// largest norm is found by branch and bound on de Casteljau halves (a
// piece's control points bound it, its end points are attained), so the
// value returned is an upper bound within a relative 1e-6 of the maximum,
// never below it. `at` receives the u where the attained maximum lies.
double parametric_distance(const CubicBezier& a, const CubicBezier& b, double* at = nullptr);

// A bound on the Hausdorff distance that does not count moves along the
// curve: for φ continuous from [0, 1] onto itself, every a(u) has b(φ(u))
// within max_u |a(u) - b(φ(u))|, and every b(v) is some b(φ(u)) (φ is
// onto), so that maximum bounds Hausdorff (Fréchet too, φ being monotone).
// φ is the cubic with Bernstein coefficients (0, h1, h2, 1), h1 ≤ h2 in
// [0, 1] (monotone), fitted to absorb a - b along b' to first order; b∘φ is
// then a degree-9 curve whose Bernstein coefficients are convex
// combinations of b's control points, and the maximum is found by the same
// branch and bound. Returns the smaller of that and parametric_distance,
// never below the maximum it bounds; `at` as for parametric_distance.
double hausdorff_bound(const CubicBezier& a, const CubicBezier& b, double* at = nullptr);

// hausdorff_bound(a, b) ≤ tol, decided with early exits (true only when proved).
bool within_hausdorff_bound(const CubicBezier& a, const CubicBezier& b, double tol);

}  // namespace splice
