// Shapes: the bundled circle / ellipse / arc generators of `splice convert`.
//
// A shape becomes a bezier-spline curve (degree 3, closed for circle and
// ellipse) through the 4-cubic construction of <splice/circle.hpp>, and goes to
// the handler exactly as a .pts curve would: begin_curve, its control points,
// its segments, an Accuracy (tolerance = the construction's documented radial
// error bound, kQuarterCircleRadialError × the larger radius; max_error = the
// deviation measured on the emitted cubics), end_curve.
#pragma once

#include <string>
#include <vector>

#include <splice/formats/pts_reader.hpp>

namespace splice::formats {

struct Shape {
    enum Kind { circle, ellipse, arc } kind = circle;
    // circle: cx cy r · ellipse: cx cy rx ry · arc: cx cy r start end (degrees)
    std::vector<double> values;
};

// Throws Error(64) naming `option` when the values are unusable (radius ≤ 0,
// sweep 0 or above 360°, a non-finite number).
void write_shape(const Shape& shape, const std::string& option, CurveHandler& handler);

}  // namespace splice::formats
