// The one rule for a tolerance too fine for double precision, used by
// flatten (--flatness), fit and offset (--tolerance): below 1e-12 of the
// input's size (its largest coordinate, or |D| for offset when larger)
// rounding decides, not the curve, and the work to meet such a tolerance
// grows without bound (fit of an arc at 1e-15 ran out of memory). Such a
// tolerance is refused at once as a usage error (64) that names the smallest
// one that works.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include <splice/cubic_bezier.hpp>
#include <splice/fit_curve.hpp>
#include <splice/formats/number.hpp>

#include "analysis_common.hpp"

namespace splice::cmd {

// The size a tolerance is measured against: the largest coordinate of `box`, or `extra` when larger.
inline double tolerance_scale(const Rect& box, double extra = 0) {
    double s = std::fabs(extra);
    if (!box.empty) s = std::max({s, std::fabs(box.min.x), std::fabs(box.min.y), std::fabs(box.max.x), std::fabs(box.max.y)});
    return s;
}

// The smallest tolerance accepted at that size, rounded up to two digits (what the message prints).
inline double smallest_tolerance(double scale) {
    double t = kMinCoordinateTolerance * scale;
    if (!(t > 0) || !std::isfinite(t)) return t;
    double e = std::pow(10.0, std::floor(std::log10(t)) - 1);
    double r = std::ceil(t / e * (1 - 1e-12)) * e;
    return r < t ? t : r;
}

// Refuses `value` of `option` below the floor: "--tolerance 1e-15 is below
// 1e-12 of the coordinates (100): too fine for double precision; the smallest
// that works is 1e-10". `what` names the size ("the coordinates", "the
// coordinates and distance").
inline void check_tolerance_floor(const std::string& option, double value, double scale,
                                  const std::string& what = "the coordinates") {
    if (!(value < kMinCoordinateTolerance * scale)) return;
    usage_error(option + " " + formats::number_string(value, 6) + " is below 1e-12 of " + what + " (" +
                formats::number_string(scale, 6) + "): too fine for double precision; the smallest that works is " +
                formats::number_string(smallest_tolerance(scale), 6));
}

}  // namespace splice::cmd
