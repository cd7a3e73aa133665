// Fit: cubic Bézier approximation of an exact curve within a tolerance, with
// the error measured, not estimated.
//
// The exact curve is a RationalBezier f on [0, 1] (a high-degree Bézier, a
// rational Bézier, or one NURBS piece). A piece [a, b] of it is replaced by
// the cubic Hermite fit that matches f's end points and end derivatives:
//
//   V0 = f(a), V1 = f(a) + (b − a) f'(a) / 3, V2 = f(b) − (b − a) f'(b) / 3, V3 = f(b)
//
// whose error shrinks as (b − a)⁴, so the segment count grows as
// tolerance^(−1/4): ×10^(1/2) per two decades of tolerance. Each fit is then
// checked: the deviation max_s |c(s) − f(a + s(b − a))| is measured on
// kFitSamples evenly spaced parameters plus a golden-section refinement
// around the largest sample. That parametric deviation bounds the distance
// between the two curves in both directions (every point of one has a point
// of the other at most that far away). A piece that misses the tolerance is
// split at its middle and both halves are fitted again.
//
// Joints: consecutive fitted cubics share their end point exactly (it is the
// same computed f(m)), and their tangents agree up to rounding (C1 within a
// piece of f).
#pragma once

#include <vector>

#include <splice/cubic_bezier.hpp>
#include <splice/rational.hpp>

namespace splice {

inline constexpr int kFitSamples = 24;
// A tolerance below this fraction of a curve's size cannot be measured in
// double precision (rounding noise in evaluating f is about 1e-15 of it).
inline constexpr double kMinRelativeTolerance = 1e-10;
// Default tolerance: this fraction of the curve's bounding-box diagonal.
inline constexpr double kDefaultRelativeTolerance = 1e-3;

// What an approximation promised and what it measured, reported per curve.
struct Accuracy {
    double tolerance = 0;   // the absolute tolerance used (input units)
    double max_error = 0;   // the measured worst deviation of any emitted cubic
    long long fitted = 0;   // cubics that are approximations (0: all exact)
};

// The Hermite fit of f over [a, b], as above.
CubicBezier hermite_fit(const RationalBezier& f, double a, double b);
// The measured deviation max_s |c(s) − f(a + s(b − a))| (samples + refinement).
double deviation(const CubicBezier& c, const RationalBezier& f, double a, double b);

struct FitResult {
    double max_error = 0;
    long long count = 0;
    bool met = true;  // false when a piece could not be brought under the tolerance
};

// Appends cubics approximating f within `tolerance` to `out`, in order.
// Degree ≤ 3 polynomial curves are converted exactly instead (elevation).
FitResult fit_cubics(const RationalBezier& f, double tolerance, std::vector<CubicBezier>& out);

// Samples f at kFitSamples + 1 evenly spaced parameters into `box`
// (used for the default tolerance: the curve's own box, not its control polygon's).
void add_samples(const RationalBezier& f, Rect& box);

}  // namespace splice
