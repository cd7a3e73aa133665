#include <splice/frame.hpp>

#include <algorithm>
#include <cmath>

namespace splice {
namespace {

// Three significant digits, as the correctly rounded quotient of integers, so
// the SVG shows "0.011" rather than 0.011000000000000001.
double round_to_3_digits(double v) {
    if (!(v > 0)) return v;
    double scale = std::pow(10.0, 2 - std::floor(std::log10(v)));
    double r = std::round(v * scale) / scale;
    return std::isfinite(scale) && std::isfinite(r) && r > 0 ? r : v;  // subnormal sizes stay as they are
}

}  // namespace

bool Frame::is_finite() const {
    return std::isfinite(x) && std::isfinite(y) && std::isfinite(width) && std::isfinite(height) &&
           std::isfinite(stroke_width);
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
    double big = std::max(f.width, f.height);
    f.stroke_width = big >= 100 ? 1.0 : round_to_3_digits(big / 100);
    if (!(f.stroke_width > 0)) f.stroke_width = big;  // frames a few subnormals wide
    return f;
}

}  // namespace splice
