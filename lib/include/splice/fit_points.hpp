// Fitting data: few cubic Béziers through a sequence of points, within a
// measured tolerance (the way back from points to curves; fit_curve.hpp is the
// way from exact curves to cubics and lends its Accuracy record).
//
// The guarantee (what fit_points returns when `met`): every input point is
// within `tolerance` of the curve, and every point of the curve is within
// `tolerance` of the input polyline (the points joined in order, and the last
// to the first when closed). Both sides are measured, not estimated:
//   point → curve    |Q(uᵢ) − Pᵢ| at the point's parameter (an upper bound of
//                    its distance to the curve); where that exceeds the
//                    tolerance, the exact nearest point (distance.hpp).
//   curve → polyline the distance d(u) to the polyline is 1-Lipschitz in arc
//                    length and the speed of a cubic is at most
//                    M = 3·max|Vₖ₊₁ − Vₖ| (its hodograph's control points), so
//                    on [a, b], d ≤ (d(a) + d(b) + M(b − a))/2; intervals are
//                    halved until that bound is ≤ tolerance (a certificate,
//                    not a sample). d is measured against the piece's own part
//                    of the polyline, an upper bound of the distance to all of it.
//
// Method (G1 and C1):
//   1. Exact repeated points are dropped; corners are found: the turn between
//      the chords over a window of arc length ≈ tolerance before and after a
//      point (so noise smaller than the tolerance makes none), kept where it
//      exceeds `corner_degrees` and is the largest within the window.
//   2. Between corners, greedy farthest reach: from a breakpoint, the last
//      point e such that one cubic fits [s, e] is found by doubling and
//      bisection. One cubic is Schneider's fit (Graphics Gems, 1990): chord
//      length parameters, linear least squares for the free control points,
//      Newton reparameterisation, then the certificate above. Unlike
//      Schneider the end tangent is not estimated but solved for (the far
//      control point is free), and the next piece starts with that tangent
//      (G1) or that whole handle mirrored (C1): the greedy reach, not the
//      split at the worst point, is what saves segments (cf. Levien's kurbo
//      fit_to_bezpath, which also places breakpoints by reach).
//   3. Closed input without corners: the last piece ends with the first
//      piece's start tangent (G1) or handle (C1), so the seam is smooth.
// C2: a cubic B-spline least-squares fit (clamped knots when open, uniform
// periodic when closed), parameters refined by Newton steps, knots added in
// every span that misses the certificate, until all pass. Its Bézier pieces
// come from the bspline basis converter, so the `.pts` form reproduces them.
// The joints are C2 in the spline's own parameter (non-uniform knots): as
// Bézier segments each on [0, 1] the derivatives scale by the ratio of the
// knot spans, i.e. G2 with C2 after that rescaling.
// C1: the same spline with uniform knots (refined by adding spans
// everywhere), so the segments are C2, hence C1, as they stand; where that
// fails, the greedy reach with each handle mirrored into the next piece.
//
// Coordinates are scaled by an exact power of two to unit size first, so any
// finite input works (1e-12 or 1e12 alike).
#pragma once

#include <span>
#include <vector>

#include <splice/choices.hpp>
#include <splice/cubic_bezier.hpp>
#include <splice/diagnostic.hpp>
#include <splice/progress.hpp>

namespace splice {

enum class FitContinuity { g1, c1, c2 };
inline constexpr Choice<FitContinuity> kFitContinuities[] = {
    {"g1", FitContinuity::g1}, {"c1", FitContinuity::c1}, {"c2", FitContinuity::c2}};

struct FitDataOptions {
    double tolerance = 0;  // absolute, > 0
    FitContinuity continuity = FitContinuity::g1;
    double corner_degrees = 60;  // a turn sharper than this stays a corner (180: none)
    bool closed = false;
};

struct FitData {
    std::vector<CubicBezier> segments;  // in order; joints shared bit for bit
    bool closed = false;                // the last segment ends at the first's start
    std::vector<std::size_t> corners;   // segments whose start is a corner (not smooth)
    double max_error = 0;               // the measured worst distance (see above)
    bool met = true;                    // false: some piece could not be brought under the tolerance
    // C2 only: the cubic B-spline (de Boor points; knots clamped when open,
    // empty when closed: uniform periodic, segment i on points i-1..i+2).
    std::vector<Vec2> control;
    std::vector<double> knots;
    // For each segment, the input points it stands for: `count` of them from
    // index `first` of fit_points' input (wrapping past the end when closed).
    // The segment was certified against the polyline through them (and the
    // points it fits among them), so a caller can measure each segment
    // against what those points came from alone (cmd/fit.cpp: an SVG path).
    struct Source {
        std::size_t first = 0, count = 0;
    };
    std::vector<Source> sources;
};

// Non-finite points or tolerance: a Diagnostic ("point" with its index, or
// "tolerance"); nothing else is refused (one point, repeated points, collinear
// points are fitted).
MaybeDiagnostic check_fit_input(std::span<const Vec2> points, const FitDataOptions& options);

// Precondition: check_fit_input found nothing. `progress` (may be empty) is
// told how far the fit is: done of total, in input points reached (doubled
// for c1 and c2: the spline's rounds count the points of the spans that pass).
FitData fit_points(std::span<const Vec2> points, const FitDataOptions& options, const ProgressFn& progress = {});

// The two one-sided distances of the guarantee, measured independently of
// the fit: every point against the curve (points_to_curves, exact nearest
// points) and the curve against the polyline (directed_distance, distance.hpp).
struct FitError {
    double points_to_curve = 0, curve_to_polyline = 0;
    double worst() const { return points_to_curve > curve_to_polyline ? points_to_curve : curve_to_polyline; }
};
FitError measure_fit(std::span<const CubicBezier> curve, std::span<const Vec2> points, bool closed);

}  // namespace splice
