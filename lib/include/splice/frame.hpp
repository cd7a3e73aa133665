// Frame: how a picture of curves is framed, shared by every SVG writer and
// renderer so that `splice convert` and `splice render` draw the same picture.
//
// The frame is the curves' tight bounds grown by a margin on every side. The
// default margin is 5 % of the bounds' larger side (1 unit when the curves
// are a single point). The pen is not the frame's: it is a size on the output
// (formats/length.hpp), whatever the coordinates.
#pragma once

#include <optional>

#include <splice/cubic_bezier.hpp>

namespace splice {

struct Frame {
    double x = 0, y = 0, width = 0, height = 0;
    // False when the curves span more than the double range (a circle of
    // radius 1e308): such a frame cannot be written or drawn.
    bool is_finite() const;
};

Frame frame_for(const Rect& bounds, std::optional<double> margin = std::nullopt);

}  // namespace splice
