// Animation curves θ(t) as the web's timing functions.
//
// An animation curve is a chain of cubics that is a function of x = time
// (check_function_of_x). The web's easing curves are cubics too, each drawn
// in the unit square of its interval: a segment from (t0, v0) to (t1, v1)
// with controls P1, P2 is the easing cubic-bezier(x1, y1, x2, y2) with
// x = (P.x − t0)/(t1 − t0) and y = (P.y − v0)/(v1 − v0). Two formats limit
// where the controls may lie:
//   SplineBox::time         x1, x2 in [0, 1] (CSS cubic-bezier(), Web
//                           Animations keyframe easing);
//   SplineBox::unit_square  x and y in [0, 1] (SVG SMIL keySplines).
// spline_keys() splits the chain (by de Casteljau, so the pieces are the
// same curve) at the extrema of θ (for the unit square, and where a segment's
// ends are level) and then in halves until every piece fits its box: exact up
// to rounding. linear_stops() is the other kind of easing,
// CSS linear(): stops on the curve joined by straight lines, as few as the
// greedy walk finds with every chord within `tolerance` of θ (in θ's units,
// measured at equal t), and the worst distance it measured.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <splice/cubic_bezier.hpp>

namespace splice {

enum class SplineBox { time, unit_square };

struct KeySpline {
    double x1 = 0, y1 = 0, x2 = 1, y2 = 1;
};

// keys[i] = (t, θ) at the start of piece i; keys.size() == splines.size() + 1.
// A piece with θ flat (its ends equal up to 1e-12 of the value range) is the
// straight spline (0, 0, 1, 1); so is a piece of zero duration (a jump).
struct SplineKeys {
    std::vector<Vec2> keys;
    std::vector<KeySpline> splines;
};

struct SplineKeysResult {
    std::optional<SplineKeys> keys;
    std::string problem;  // when keys is empty: which segment cannot be expressed
};

// `chain` must pass check_function_of_x; a chain whose x decreases is read
// backwards (time always runs forwards).
SplineKeysResult spline_keys(std::span<const CubicBezier> chain, SplineBox box);

struct LinearStop {
    double t = 0, value = 0;
};
struct LinearStops {
    std::vector<LinearStop> stops;
    double max_error = 0;  // measured: the largest |θ(t) − line(t)| found
    double at_t = 0;       // where
};

// Greedy from the start: each next stop is the farthest point of the curve
// whose chord stays within `tolerance` of θ (checked at 48 values of u per
// cubic the chord spans, refined by golden section around the worst). Every
// segment end is a candidate, so a corner of θ is a stop.
LinearStops linear_stops(std::span<const CubicBezier> chain, double tolerance);

// The largest |θ(t) − line(t)| over [a.t, b.t] for the chord from a to b
// (the same measure linear_stops uses; exported so a caller can measure
// stops after rounding them for output).
struct ChordError {
    double error = 0, t = 0;
};
ChordError chord_error(std::span<const CubicBezier> chain, LinearStop a, LinearStop b);

// The chain in time order (reversed when x decreases).
std::vector<CubicBezier> forwards_in_time(std::span<const CubicBezier> chain);

}  // namespace splice
