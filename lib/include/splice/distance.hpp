// Distance: nearest points on cubics and the Hausdorff distance between two
// sets of cubics, measured on the curves themselves (never on control points).
//
// nearest_point  minimises |Q(u) - p|² over [0, 1]: its derivative
//                2 (Q(u) - p)·Q'(u) is a quintic, written in Bernstein form
//                (product of the cubic Q - p and the quadratic Q'); its roots
//                are isolated by de Casteljau subdivision (no sign change in
//                the coefficients: no root) and polished by bisection, and
//                the end points are candidates too. Exact to rounding.
// directed       h(A → B) = max over points a of A of min over B |a - b|.
//                Each cubic of A is sampled at 32 parameters; the distance
//                function d(u) is Lipschitz with constant max|Q'|, so every
//                interval whose samples could hide a larger value (d_i + L·Δu
//                above the best so far) is refined by golden-section search.
//                Cubics of B are skipped when their control box is farther
//                than the best candidate (the box contains the curve).
// hausdorff      max(h(A → B), h(B → A)), with the points where it is attained.
#pragma once

#include <span>

#include <splice/cubic_bezier.hpp>

namespace splice {

struct NearestPoint {
    double u = 0;
    double distance = 0;
};
NearestPoint nearest_point(const CubicBezier& c, Vec2 p);

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b);

struct DirectedDistance {
    double distance = 0;
    Vec2 from, to;  // the point of A where the maximum is reached, and its nearest point on B
};
// Empty B: infinite distance; empty A: 0.
DirectedDistance directed_distance(std::span<const CubicBezier> a, std::span<const CubicBezier> b);

struct HausdorffDistance {
    double distance = 0;
    Vec2 from, to;
    bool from_a = true;  // `from` lies on A (else on B)
};
HausdorffDistance hausdorff(std::span<const CubicBezier> a, std::span<const CubicBezier> b);

}  // namespace splice
