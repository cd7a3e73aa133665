#include <splice/cubic_bezier.hpp>

#include <cmath>

#include "numeric.hpp"

namespace splice {
namespace {

// Roots in (0, 1) of one coordinate's derivative:
// Q'(u)/3 = (1-u)²d0 + 2u(1-u)d1 + u²d2 = (d0 - 2d1 + d2)u² + 2(d1 - d0)u + d0.
int derivative_roots(double d0, double d1, double d2, double out[2]) {
    return detail::quadratic_roots(d0 - 2 * d1 + d2, 2 * (d1 - d0), d0, 0.0, 1.0, out);
}

}  // namespace

Rect tight_bounds(const CubicBezier& c) {
    Rect r;
    r.add(c.p0);
    r.add(c.p3);
    double roots[2];
    int n = derivative_roots(c.p1.x - c.p0.x, c.p2.x - c.p1.x, c.p3.x - c.p2.x, roots);
    for (int i = 0; i < n; ++i) r.add(c.eval(roots[i]));
    n = derivative_roots(c.p1.y - c.p0.y, c.p2.y - c.p1.y, c.p3.y - c.p2.y, roots);
    for (int i = 0; i < n; ++i) r.add(c.eval(roots[i]));
    return r;
}

Rect control_bounds(const CubicBezier& c) {
    Rect r;
    r.add(c.p0);
    r.add(c.p1);
    r.add(c.p2);
    r.add(c.p3);
    return r;
}

}  // namespace splice
