// Arc: circles, ellipses and circular arcs as cubic Bézier control points.
//
// The standard construction: an arc of angle θ ≤ 90° from angle a to a + θ on
// the unit circle is the cubic
//
//   V0 = (cos a, sin a),            V1 = V0 + k (−sin a, cos a),
//   V3 = (cos(a+θ), sin(a+θ)),      V2 = V3 − k (−sin(a+θ), cos(a+θ)),
//   k  = 4/3 · tan(θ/4)             (θ = 90°: k = 4/3 (√2 − 1) ≈ 0.5522847498)
//
// which meets the circle at both ends and at its middle, with the circle's
// tangents at the ends. Between those points it lies outside the circle: for
// a quarter circle the radius of the cubic reaches 1 + 2.7253e-4 (at u ≈ 0.2113
// and 0.7887), so a full circle of four cubics has a radial error of
// ≈ 0.027 % of r (kQuarterCircleRadialError, measured by the tests). An ellipse is
// the circle scaled by (rx, ry), so its error is at most 0.027 % of the larger
// radius. Output is bezier-spline (degree 3) control points: 3k + 1 points
// for an arc of k pieces, 3k for a closed circle or ellipse (last piece ends
// at the first point).
#pragma once

#include <vector>

#include <splice/vec2.hpp>

namespace splice {

inline constexpr double kQuarterCircleRadialError = 2.7253e-4;  // relative, rounded to 5 digits

// 12 control points of a closed circle (4 cubics), starting at (cx + r, cy),
// counter-clockwise in a y-up frame. Precondition: r > 0.
std::vector<Vec2> circle_points(Vec2 center, double r);
// 12 control points of a closed axis-aligned ellipse (4 cubics).
std::vector<Vec2> ellipse_points(Vec2 center, double rx, double ry);
// An open circular arc from `start` to `end` degrees (counter-clockwise when
// end > start; |end − start| ≤ 360), in pieces of at most 90°.
std::vector<Vec2> arc_points(Vec2 center, double r, double start_degrees, double end_degrees);

}  // namespace splice
