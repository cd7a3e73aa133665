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

#include <algorithm>
#include <queue>

namespace splice {

double parametric_distance(const CubicBezier& a, const CubicBezier& b, double* at) {
    struct Piece {
        CubicBezier d;
        double u0, u1, upper;
        bool operator<(const Piece& o) const { return upper < o.upper; }
    };
    auto upper = [](const CubicBezier& d) {
        return std::max({length(d.p0), length(d.p1), length(d.p2), length(d.p3)});
    };
    CubicBezier d{a.p0 - b.p0, a.p1 - b.p1, a.p2 - b.p2, a.p3 - b.p3};
    double lower = length(d.p0), where = 0;
    if (length(d.p3) > lower) lower = length(d.p3), where = 1;
    std::priority_queue<Piece> heap;
    heap.push({d, 0, 1, upper(d)});
    for (int i = 0; i < 400; ++i) {
        Piece p = heap.top();
        if (p.upper <= lower * (1 + 1e-6)) break;
        heap.pop();
        auto [l, r] = p.d.split(0.5);
        double um = 0.5 * (p.u0 + p.u1), m = length(l.p3);
        if (m > lower) lower = m, where = um;
        heap.push({l, p.u0, um, upper(l)});
        heap.push({r, um, p.u1, upper(r)});
    }
    if (at) *at = where;
    return std::max(lower, heap.top().upper);
}

}  // namespace splice
