// Overlay geometry: the constructions the lecture's figures draw over a
// curve (convex hull, curvature and its comb, de Casteljau levels, the
// osculating circle). Pure math; `splice render --show` draws them.
//
// Curvature of Q(u) (the notes' "Curvature"):
//   k(u) = cross(Q'(u), Q''(u)) / |Q'(u)|³      (signed: > 0 turns left)
// The osculating circle at u has radius 1/|k| and its centre on the normal
// N(u) = perp(Q'(u))/|Q'(u)| at Q(u) + N(u)/k(u) (perp rotates by +90°).
#pragma once

#include <optional>
#include <vector>

#include <splice/bezier.hpp>
#include <splice/cubic_bezier.hpp>

namespace splice {

// Convex hull of the points, counter-clockwise (in a y-up frame), no
// repeated or collinear points; fewer than 3 distinct points give the
// distinct ones (1 or 2). Andrew's monotone chain, O(n log n).
std::vector<Vec2> convex_hull(std::vector<Vec2> points);

// Signed curvature κ(u) for drawing (analysis.hpp's curvature), with 0
// where it is not finite (a cusp: no tooth is drawn there).
double comb_curvature(const CubicBezier& c, double u);

// Unit normal perp(Q'(u))/|Q'(u)|, or nullopt where Q'(u) = 0.
std::optional<Vec2> unit_normal(const CubicBezier& c, double u);

struct Circle {
    Vec2 centre;
    double radius = 0;
};
// The osculating circle at u; nullopt where k(u) = 0 (a straight piece or a
// cusp), or where the radius exceeds `max_radius`.
std::optional<Circle> osculating_circle(const CubicBezier& c, double u, double max_radius);

// Every level of de Casteljau's construction at u: level 0 is the control
// polygon, level r has n + 1 - r points, the last level is the point Q(u).
std::vector<std::vector<Vec2>> casteljau_levels(const std::vector<Vec2>& control, double u);

}  // namespace splice
