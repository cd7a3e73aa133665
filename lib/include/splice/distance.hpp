// Distance: nearest points on cubics and the Hausdorff distance between two
// sets of cubics, measured on the curves themselves (never on control points).
//
// nearest_point  minimises |Q(u) - p|² over [0, 1]: its derivative
//                2 (Q(u) - p)·Q'(u) is a quintic, written in Bernstein form
//                (product of the cubic Q - p and the quadratic Q'); its roots
//                are isolated by de Casteljau subdivision (no sign change in
//                the coefficients: no root; one: one root) and polished by the
//                Illinois variant of regula falsi (bracketed); the end points
//                are candidates too. Sub-intervals whose control box is no
//                nearer than the best point so far are pruned (branch and
//                bound). Exact to rounding. The Illinois iteration stops on
//                its bracket's width (with a bisection step whenever a step
//                fails to halve it), never on two estimates being close: at a
//                cusp the quintic's root sits on the split point u = ½, and
//                creeping estimates from that end used to be taken for the
//                root (a cusp curve was 1.64 from itself).
//                Computed on copies scaled by an exact power of two to unit
//                size (curve and point), so any finite coordinates work: the
//                products used to overflow from ~1e154 and underflow below
//                ~1e-160. A distance beyond ~1.8e308 is +infinity.
// directed       h(A → B) = max over points a of A of min over B |a - b|.
//                The distance to B is 1-Lipschitz along the arc of A, so A is
//                sampled at a spacing δ (4,096 samples over A, 8 to 4,096 per
//                cubic): the true value is at most the sampled one + δ/2.
//                The 16 largest sampled peaks are then polished by
//                golden-section search, which makes the result exact to
//                rounding wherever the maximum is a smooth peak. The result is
//                attained at `from`, so it never exceeds the truth.
//                Nearest points on B come from a uniform grid over B's
//                control boxes (about one cell per cubic), searched in rings
//                outward until no unvisited cell can be nearer; a cubic whose
//                control box is no nearer than the best so far is skipped
//                (the box contains the curve).
// points_to_curves  h(P → B) for a set of points P: each point's nearest point
//                on B, through the same grid (exact, no sampling).
// hausdorff      max(h(A → B), h(B → A)), with the points where it is attained.
#pragma once

#include <span>
#include <vector>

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

// h(A → B) measured locally: each cubic a[k] against the cubics of B listed
// in near[k] (indices into b) alone, sampled and polished as
// directed_distance. The distance to a part of B is at least the distance to
// all of it, so every sample's distance is at least its true one; the work
// grows with the lists' lengths, not with how crowded B is around A (the
// global index meets every cubic near a query point: about √n of them when n
// cubics cross one box). An empty list: +infinity at that cubic.
DirectedDistance directed_distance_near(std::span<const CubicBezier> a, std::span<const CubicBezier> b,
                                        std::span<const std::vector<std::size_t>> near);

// h(points → B): the largest distance from any of the points to B, each
// point's nearest point on B exact (nearest_point), found through the grid
// that directed_distance uses. No points: 0; empty B: +infinity.
double points_to_curves(std::span<const Vec2> points, std::span<const CubicBezier> b);

struct HausdorffDistance {
    double distance = 0;
    Vec2 from, to;
    bool from_a = true;  // `from` lies on A (else on B)
};
HausdorffDistance hausdorff(std::span<const CubicBezier> a, std::span<const CubicBezier> b);

}  // namespace splice
