#include <splice/cubic_bezier.hpp>

#include <cmath>

namespace splice {
namespace {

// Roots in (0, 1) of a·u² + b·u + c, the derivative of one coordinate:
// Q'(u)/3 = (1-u)²d0 + 2u(1-u)d1 + u²d2 = (d0 - 2d1 + d2)u² + 2(d1 - d0)u + d0.
int derivative_roots(double d0, double d1, double d2, double out[2]) {
    double a = d0 - 2 * d1 + d2, b = 2 * (d1 - d0), c = d0;
    int n = 0;
    auto keep = [&](double u) {
        if (u > 0 && u < 1) out[n++] = u;
    };
    double scale = std::fabs(a) + std::fabs(b) + std::fabs(c);
    if (scale == 0) return 0;
    if (std::fabs(a) <= 1e-12 * scale) {
        if (b != 0) keep(-c / b);
        return n;
    }
    double disc = b * b - 4 * a * c;
    if (disc < 0) return 0;
    double s = std::sqrt(disc);
    // Numerically stable pair (no cancellation between -b and ±s).
    double q = -0.5 * (b + std::copysign(s, b));
    keep(q / a);
    if (q != 0) keep(c / q);
    return n;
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
