#include <splice/arc.hpp>

#include <cmath>
#include <numbers>

namespace splice {
namespace {

constexpr double kPi = std::numbers::pi;

// Signed angle from u to v, in (−π, π].
double angle_between(Vec2 u, Vec2 v) { return std::atan2(cross(u, v), dot(u, v)); }

// pieces > 0: exactly that many (at least the 90° count); else from the tolerances.
ArcResult convert(const ArcParams& arc, double tolerance, double relative, int pieces, void (*out)(void*, const CubicBezier&),
                  void* ctx) {
    ArcResult r;
    if (arc.p0 == arc.p1) return r;  // F.6.2: omitted
    double rx = std::fabs(arc.rx), ry = std::fabs(arc.ry);
    if (rx == 0 || ry == 0 || !std::isfinite(rx) || !std::isfinite(ry)) {
        r.kind = ArcResult::line;
        return r;
    }
    double phi = std::fmod(arc.x_axis_rotation, 360.0) * kPi / 180;
    double cs = std::cos(phi), sn = std::sin(phi);
    Vec2 h = (arc.p0 - arc.p1) / 2.0;
    double x1 = cs * h.x + sn * h.y, y1 = -sn * h.x + cs * h.y;
    double lambda = (x1 * x1) / (rx * rx) + (y1 * y1) / (ry * ry);
    if (lambda > 1) {
        double s = std::sqrt(lambda);
        rx *= s;
        ry *= s;
    }
    double rx2 = rx * rx, ry2 = ry * ry, x12 = x1 * x1, y12 = y1 * y1;
    double num = rx2 * ry2 - rx2 * y12 - ry2 * x12, den = rx2 * y12 + ry2 * x12;
    double coef = den > 0 ? std::sqrt(std::fmax(0.0, num / den)) : 0.0;
    if (arc.large_arc == arc.sweep) coef = -coef;
    double cxp = coef * rx * y1 / ry, cyp = -coef * ry * x1 / rx;
    Vec2 mid = (arc.p0 + arc.p1) / 2.0;
    Vec2 c{cs * cxp - sn * cyp + mid.x, sn * cxp + cs * cyp + mid.y};
    Vec2 u{(x1 - cxp) / rx, (y1 - cyp) / ry}, v{(-x1 - cxp) / rx, (-y1 - cyp) / ry};
    double theta1 = angle_between({1, 0}, u);
    double delta = angle_between(u, v);
    if (!arc.sweep && delta > 0) delta -= 2 * kPi;
    if (arc.sweep && delta < 0) delta += 2 * kPi;

    // Coordinates near the double range overflow above (found by fuzzing:
    // NaN angles). Every piece lies within |c| + 2·(rx + ry) of the origin;
    // when that is not finite, draw the straight line, as for zero radii.
    if (!std::isfinite(theta1) || !std::isfinite(delta) ||
        !std::isfinite(std::fabs(c.x) + std::fabs(c.y) + 2 * (rx + ry))) {
        r.kind = ArcResult::line;
        return r;
    }
    int n = static_cast<int>(std::ceil(std::fabs(delta) / (kPi / 2) - 1e-12));
    if (n < 1) n = 1;
    if (pieces > n) n = pieces < 4096 ? pieces : 4096;
    if (pieces > 0) tolerance = relative = 0;
    if (relative > 0) {
        const double t = relative * std::fmax(rx, ry);
        if (!(tolerance > 0) || t < tolerance) tolerance = t;
    }
    if (tolerance > 0) {
        double rmax = std::fmax(rx, ry);
        while (n < 1024) {
            double q = std::fabs(delta) / n / (kPi / 2);
            if (kArcQuarterError * rmax * q * q * q * q * q * q <= tolerance) break;
            n *= 2;
        }
    }
    double step = delta / n, k = 4.0 / 3.0 * std::tan(step / 4);
    // Unit-circle point (x, y) → ellipse.
    auto map = [&](double x, double y) { return Vec2{c.x + rx * cs * x - ry * sn * y, c.y + rx * sn * x + ry * cs * y}; };
    Vec2 start = arc.p0;
    double ca = std::cos(theta1), sa = std::sin(theta1);  // each piece's end angle starts the next
    for (int i = 0; i < n; ++i) {
        double b = i + 1 == n ? theta1 + delta : theta1 + step * (i + 1);
        double cb = std::cos(b), sb = std::sin(b);
        Vec2 end = i + 1 == n ? arc.p1 : map(cb, sb);
        CubicBezier q{start, map(ca - k * sa, sa + k * ca), map(cb + k * sb, sb - k * cb), end};
        out(ctx, q);
        start = end;
        ca = cb;
        sa = sb;
    }
    r.kind = ArcResult::cubics;
    r.count = n;
    r.center = c;
    r.rx = rx;
    r.ry = ry;
    r.theta1 = theta1;
    r.delta = delta;
    const double q = std::fabs(delta) / n / (kPi / 2);
    r.error = kArcQuarterError * std::fmax(rx, ry) * q * q * q * q * q * q;
    return r;
}

}  // namespace

ArcResult arc_to_cubics(const ArcParams& arc, double tolerance, double relative, void (*out)(void*, const CubicBezier&),
                        void* ctx) {
    return convert(arc, tolerance, relative, 0, out, ctx);
}

ArcResult arc_to_cubics_in(const ArcParams& arc, int pieces, void (*out)(void*, const CubicBezier&), void* ctx) {
    return convert(arc, 0, 0, pieces < 1 ? 1 : pieces, out, ctx);
}

}  // namespace splice
