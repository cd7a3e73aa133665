// Fitting an exact curve: cubic Bézier approximation of an exact curve within
// a tolerance, with the error measured, not estimated (fit_points.hpp fits
// cubics to a sequence of points instead).
//
// The exact curve is a RationalBezier f on [0, 1] (a high-degree Bézier, a
// rational Bézier, or one NURBS piece). A piece [a, b] of it is replaced by
// one of two cubics with f's end points and end tangent directions (the
// midpoint one when it meets the tolerance, else the Hermite one when it does,
// else the better of the two is split):
//
//   Hermite   V1 = f(a) + (b − a) f'(a)/3, V2 = f(b) − (b − a) f'(b)/3
//             (error shrinks as (b − a)⁴: segment count ∝ tolerance^(−1/4),
//             ×10^(1/2) per two decades of tolerance, or better)
//   midpoint  handle lengths chosen so that the cubic's middle is f's middle
//             (on a circular arc this is the standard construction)
//
// Each fit is then checked: the error is the larger of two one-sided
// distances, cubic → curve (each sampled cubic point projected onto f over
// [a, b] by Gauss–Newton from its parametric guess) and curve → cubic (the
// reverse), each measured on kFitSamples + 1 evenly spaced parameters plus a
// golden-section refinement around the largest sample. A projection that
// stops at a local minimum only overstates the distance, so the measure errs
// on the safe side. A piece that misses the tolerance is split at its
// parametric middle and both halves are fitted again.
//
// Joints: consecutive fitted cubics share their end point exactly (it is the
// same computed f(m)), and their tangent directions agree (G1; C1 when both
// sides are Hermite fits).
#pragma once

#include <vector>

#include <splice/cubic_bezier.hpp>
#include <splice/progress.hpp>
#include <splice/rational.hpp>

namespace splice {

inline constexpr int kFitSamples = 24;
// The smallest tolerance a conversion accepts: this fraction of the curve's
// bounding-box diagonal, and of its largest coordinate (rounding noise in
// evaluating f is about 1e-15 of the coordinates; the margin covers high degrees).
inline constexpr double kMinRelativeTolerance = 1e-10;
inline constexpr double kMinCoordinateTolerance = 1e-12;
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
// The measured two-sided distance between c and f over [a, b] (see above).
double deviation(const CubicBezier& c, const RationalBezier& f, double a, double b);

struct FitResult {
    double max_error = 0;
    long long count = 0;
    bool met = true;  // false when a piece could not be brought under the tolerance
};

// Appends cubics approximating f within `tolerance` to `out`, in order.
// Degree ≤ 3 polynomial curves are converted exactly instead (elevation).
// `progress` (may be empty) is told how much of f's parameter range is
// fitted, in thousandths (done of 1000).
FitResult fit_cubics(const RationalBezier& f, double tolerance, std::vector<CubicBezier>& out,
                     const ProgressFn& progress = {});

// Samples f at kFitSamples + 1 evenly spaced parameters into `box`
// (used for the default tolerance: the curve's own box, not its control polygon's).
void add_samples(const RationalBezier& f, Rect& box);

}  // namespace splice
