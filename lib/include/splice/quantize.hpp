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

namespace splice {

// A bound on the Hausdorff distance between the cubic c and the arc of the
// circle (center, radius) from angle t0 to t1 (|t1 - t0| ≤ π/2): the
// hausdorff_bound from c to the arc's standard cubic B (arc.hpp's pieces,
// k = 4/3·tan(δ/4)) plus how far B is from the arc itself (triangle
// inequality). For the latter B must turn monotonically about the centre
// (every Bernstein coefficient of cross(B - centre, B') of the sign of
// t1 - t0); then B's point at each angle and the arc's are on one ray, so
// both Hausdorff directions are within max |‖B(u) - centre‖ - radius|,
// bounded from the degree-6 polynomial ‖B - centre‖² - radius² by branch and
// bound. Infinity when B is not monotone or the angle is beyond π/2.
double arc_distance_bound(const CubicBezier& c, Vec2 center, double radius, double t0, double t1);

// arc_distance_bound(…) ≤ tol, decided with early exits (true only when proved).
bool within_arc_distance_bound(const CubicBezier& c, Vec2 center, double radius, double t0, double t1, double tol);

}  // namespace splice
