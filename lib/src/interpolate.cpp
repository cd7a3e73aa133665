#include <splice/interpolate.hpp>

#include <cassert>

namespace splice {
namespace {

// Solves a tridiagonal system in place (Thomas): a = sub-, b = main, c = super-diagonal.
std::vector<Vec2> thomas(std::vector<double> a, std::vector<double> b, std::vector<double> c, std::vector<Vec2> r) {
    const std::size_t n = b.size();
    for (std::size_t i = 1; i < n; ++i) {
        double m = a[i] / b[i - 1];
        b[i] -= m * c[i - 1];
        r[i] -= m * r[i - 1];
    }
    std::vector<Vec2> x(n);
    x[n - 1] = r[n - 1] / b[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) x[i] = (r[i] - c[i] * x[i + 1]) / b[i];
    return x;
}

std::vector<Vec2> closed_tangents(std::span<const Vec2> P) {
    // Cyclic 1-4-1 system A D = r. Write A = T + u vᵀ with u = (γ, 0, …, 0, 1),
    // v = (1, 0, …, 0, 1/γ), T tridiagonal with corrected corners, then
    // D = y − z (vᵀy)/(1 + vᵀz) where T y = r, T z = u (Sherman–Morrison).
    const std::size_t n = P.size();
    std::vector<Vec2> r(n);
    for (std::size_t i = 0; i < n; ++i) r[i] = 3.0 * (P[(i + 1) % n] - P[(i + n - 1) % n]);
    const double gamma = -4.0;
    std::vector<double> a(n, 1.0), b(n, 4.0), c(n, 1.0);
    b[0] = 4.0 - gamma;
    b[n - 1] = 4.0 - 1.0 / gamma;  // corner products: a₀·c_{n−1} = 1·1
    std::vector<Vec2> y = thomas(a, b, c, r);
    std::vector<Vec2> u(n);
    u[0] = {gamma, gamma};
    u[n - 1] = {1.0, 1.0};
    std::vector<Vec2> z = thomas(a, b, c, u);
    Vec2 vy = y[0] + y[n - 1] / gamma;
    Vec2 vz = z[0] + z[n - 1] / gamma;
    std::vector<Vec2> d(n);
    for (std::size_t i = 0; i < n; ++i)
        d[i] = {y[i].x - z[i].x * vy.x / (1 + vz.x), y[i].y - z[i].y * vy.y / (1 + vz.y)};
    return d;
}

}  // namespace

std::vector<Vec2> interpolating_tangents(std::span<const Vec2> P, EndCondition start, EndCondition end, bool closed) {
    if (closed) {
        assert(P.size() >= 3);
        return closed_tangents(P);
    }
    assert(P.size() >= 2);
    const std::size_t n = P.size() - 1;  // segments
    // Too few points for not-a-knot: the polynomial of degree n through them.
    if (n == 1) {
        if (start.kind == EndCondition::not_a_knot) start.kind = EndCondition::natural;
        if (end.kind == EndCondition::not_a_knot) end.kind = EndCondition::natural;
    }
    if (n == 2 && start.kind == EndCondition::not_a_knot && end.kind == EndCondition::not_a_knot) {
        return {(-3.0 * P[0] + 4.0 * P[1] - P[2]) / 2.0, (P[2] - P[0]) / 2.0, (P[0] - 4.0 * P[1] + 3.0 * P[2]) / 2.0};
    }
    std::vector<double> a(n + 1, 1.0), b(n + 1, 4.0), c(n + 1, 1.0);
    std::vector<Vec2> r(n + 1);
    for (std::size_t i = 1; i < n; ++i) r[i] = 3.0 * (P[i + 1] - P[i - 1]);
    a[0] = 0;
    c[n] = 0;
    switch (start.kind) {
    case EndCondition::natural: b[0] = 2; c[0] = 1; r[0] = 3.0 * (P[1] - P[0]); break;
    case EndCondition::clamped: b[0] = 1; c[0] = 0; r[0] = start.tangent; break;
    case EndCondition::not_a_knot:  // row 0 unused: D₀ is eliminated into row 1
        b[0] = 1; c[0] = 0; r[0] = {};
        a[1] = 0; b[1] = 2; c[1] = 1; r[1] = (5.0 * P[2] - 4.0 * P[1] - P[0]) / 2.0;
        break;
    }
    switch (end.kind) {
    case EndCondition::natural: a[n] = 1; b[n] = 2; r[n] = 3.0 * (P[n] - P[n - 1]); break;
    case EndCondition::clamped: a[n] = 0; b[n] = 1; r[n] = end.tangent; break;
    case EndCondition::not_a_knot:
        a[n] = 0; b[n] = 1; r[n] = {};
        a[n - 1] = 1; b[n - 1] = 2; c[n - 1] = 0;
        r[n - 1] = (P[n] + 4.0 * P[n - 1] - 5.0 * P[n - 2]) / 2.0;
        break;
    }
    std::vector<Vec2> d = thomas(a, b, c, r);
    if (start.kind == EndCondition::not_a_knot) d[0] = d[2] - 2.0 * (P[0] - 2.0 * P[1] + P[2]);
    if (end.kind == EndCondition::not_a_knot) d[n] = d[n - 2] + 2.0 * (P[n - 2] - 2.0 * P[n - 1] + P[n]);
    return d;
}

}  // namespace splice
