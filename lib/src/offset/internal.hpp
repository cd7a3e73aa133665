// What the offset files share (offset/cubic.cpp defines it; loops.cpp and
// stroke.cpp use it): the direction helpers, the per-cubic offset and the
// arcs at corners. Not installed.
#pragma once

#include <vector>

#include <splice/cubic_bezier.hpp>

namespace splice::detail {

// v turned a quarter left: (−y, x).
inline Vec2 perp(Vec2 v) { return {-v.y, v.x}; }
// v turned by a radians (counter-clockwise when y grows upwards).
Vec2 rotate(Vec2 v, double a);
// The signed angle from a to b, in (−π, π].
double turn(Vec2 a, Vec2 b);
// The size the round-off thresholds are relative to: the control legs' length.
double legs(const CubicBezier& c);
// The unit tangent of travel at u, from the right (after u) or the left; at a
// cusp the first non-zero derivative's direction; the chord's when the cubic is a point.
Vec2 tangent(const CubicBezier& c, double u, bool from_right);

// One cubic of a raw offset, and whether it lies on a reversed stretch (1 − D·κ < 0).
struct OffsetPiece {
    CubicBezier c;
    bool reversed = false;
    std::size_t source = 0;  // the source cubic it offsets (a corner's arc: the one before it)
};

// The raw offset of one cubic at distance d within tol: pieces between cuts,
// arcs at the source's cusps, appended to out; returns the largest measured error.
double offset_pieces(const CubicBezier& c, double d, double tol, std::vector<OffsetPiece>& out);

// A circular arc about `center` from `from` sweeping `phi` radians, within tol,
// appended to out (flagged `reversed`); `worst` grows to the arc's error bound.
void arc_pieces(Vec2 center, Vec2 from, double phi, double tol, bool reversed, std::vector<OffsetPiece>& out,
                double& worst);

}  // namespace splice::detail
