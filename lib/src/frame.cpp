#include <splice/frame.hpp>

#include <algorithm>
#include <cmath>

namespace splice {

bool Frame::is_finite() const {
    return std::isfinite(x) && std::isfinite(y) && std::isfinite(width) && std::isfinite(height);
}

Frame frame_for(const Rect& bounds, std::optional<double> margin) {
    double w = bounds.width(), h = bounds.height();
    double side = std::max(w, h);
    double m = margin ? *margin : (side > 0 ? 0.05 * side : 1.0);
    Frame f;
    f.x = bounds.min.x - m;
    f.y = bounds.min.y - m;
    f.width = w + 2 * m;
    f.height = h + 2 * m;
    if (f.width <= 0) f.width = 1;  // a zero margin around a point or a line
    if (f.height <= 0) f.height = 1;
    return f;
}

}  // namespace splice
