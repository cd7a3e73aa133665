#include <splice/quantize.hpp>

#include <cmath>

#include <splice/distance.hpp>

namespace splice {

double grid_error(double q) { return q * (std::sqrt(2.0) / 2); }

int safe_decimals(double tol) {
    int d = static_cast<int>(std::floor(-std::log10(tol * std::sqrt(2.0))));
    // log10 is not exact: step until 10^-d is the largest power within tol.
    while (grid_error(std::pow(10.0, -d)) > tol) ++d;
    while (grid_error(std::pow(10.0, -(d - 1))) <= tol) --d;
    return d;
}

double chord_deviation(const CubicBezier& c) {
    return std::fmax(distance_to_segment(c.p1, c.p0, c.p3), distance_to_segment(c.p2, c.p0, c.p3));
}

}  // namespace splice
