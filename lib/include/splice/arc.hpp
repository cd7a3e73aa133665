// Elliptical arcs (SVG's `A` command) as cubic Bézier segments.
//
// Method (SVG 1.1 implementation notes F.6.5 and F.6.6):
//  1. Endpoint → centre parameterisation: with x1' = R(−φ)·(p0 − p1)/2, the
//     centre c' = ±√((rx²ry² − rx²y1'² − ry²x1'²)/(rx²y1'² + ry²x1'²)) ·
//     (rx·y1'/ry, −ry·x1'/rx), sign + when large_arc ≠ sweep; start angle θ1
//     and sweep Δθ from the angles of (x1' − c')/r and (−x1' − c')/r, Δθ
//     adjusted to be negative for sweep = 0 and positive for sweep = 1.
//  2. Out-of-range radii: when Λ = x1'²/rx² + y1'²/ry² > 1 no ellipse with
//     those radii passes through both points, and both radii are scaled by
//     √Λ (the smallest ellipse of that shape that does). Negative radii use
//     their absolute value.
//  3. Degenerate cases: identical end points → no segment at all (the spec
//     omits the arc); rx = 0 or ry = 0 → a straight line.
//  4. Each piece spans at most 90°: a piece of angle δ of the unit circle
//     from angle α is P0 = (cos α, sin α), P1 = P0 + k·(−sin α, cos α),
//     P2 = P3 − k·(−sin β, cos β), P3 = (cos β, sin β) with β = α + δ and
//     k = 4/3·tan(δ/4), then mapped through the ellipse's axes and rotation.
//
// Error figure: for a circle of radius r, a 90° piece deviates radially by at
// most 2.7253e-4·r (0.027 %; the maximum of |Q(u)| − 1 over u), and the error
// falls with the sixth power of the angle: δ = 45° gives 4.2e-6·r. For an
// ellipse the bound holds with r = max(rx, ry) (the affine image of the
// circle's error). With a tolerance t > 0 pieces are halved until
// 2.7253e-4·max(rx, ry)·(δ/90°)⁶ ≤ t, so the true distance stays within t.
// A relative tolerance ρ > 0 does the same with t = ρ·max(rx, ry) (the radii
// after scaling up), the tighter of the two when both are given: splice
// distance reads arcs within 1e-9 of their radius (16 pieces a quarter).
// The pieces' joints lie exactly on the ellipse up to rounding; the first
// piece starts at p0 and the last ends at p1 bit for bit.
#pragma once

#include <array>
#include <utility>

#include <splice/cubic_bezier.hpp>

namespace splice {

struct ArcParams {
    Vec2 p0;                // current point
    double rx = 0, ry = 0;  // radii as written
    double x_axis_rotation = 0;  // φ in degrees
    bool large_arc = false, sweep = false;
    Vec2 p1;                // end point
};

// 2.7253e-4: the radial error of one 90° piece on the unit circle.
inline constexpr double kArcQuarterError = 2.7253e-4;

// Receives the pieces: `line` when the arc degenerates to a straight line.
struct ArcResult {
    enum Kind { none, line, cubics } kind = none;
    int count = 0;  // number of cubics for Kind::cubics
    Vec2 center{};
    double rx = 0, ry = 0;      // radii after scaling up
    double theta1 = 0, delta = 0;  // radians
    // A bound on the pieces' distance from the true arc: kArcQuarterError ·
    // max(rx, ry) · (|delta| / count / 90°)⁶ (0 for a line or nothing).
    double error = 0;
};

// Converts one arc; calls out(const CubicBezier&) per piece, in order.
// tolerance ≤ 0 and relative ≤ 0: pieces of at most 90° only.
ArcResult arc_to_cubics(const ArcParams& arc, double tolerance, double relative, void (*out)(void*, const CubicBezier&),
                        void* ctx);

template <class F>
ArcResult arc_to_cubics(const ArcParams& arc, double tolerance, double relative, F&& f) {
    return arc_to_cubics(arc, tolerance, relative, [](void* c, const CubicBezier& q) { (*static_cast<F*>(c))(q); },
                         static_cast<void*>(&f));
}

// The same arc in exactly `pieces` equal pieces (at least its count of 90°
// pieces: fewer are raised to that), e.g. to compare two arcs piece by piece.
ArcResult arc_to_cubics_in(const ArcParams& arc, int pieces, void (*out)(void*, const CubicBezier&), void* ctx);

template <class F>
ArcResult arc_to_cubics_in(const ArcParams& arc, int pieces, F&& f) {
    return arc_to_cubics_in(arc, pieces, [](void* c, const CubicBezier& q) { (*static_cast<F*>(c))(q); }, static_cast<void*>(&f));
}

template <class F>
ArcResult arc_to_cubics(const ArcParams& arc, double tolerance, F&& f) {
    return arc_to_cubics(arc, tolerance, 0.0, std::forward<F>(f));
}

// Exact degree elevation of the quadratic (p0, q, p2): controls at
// p0 + 2/3 (q − p0) and p2 + 2/3 (q − p2).
constexpr CubicBezier quadratic_to_cubic(Vec2 p0, Vec2 q, Vec2 p2) {
    return {p0, p0 + (2.0 / 3.0) * (q - p0), p2 + (2.0 / 3.0) * (q - p2), p2};
}

}  // namespace splice
