// The numerical kernels of lib/, one per idea (each caller uses these, none
// keeps a copy): quadratic roots, cubic Bernstein weights, a unit vector, a
// small dense linear solve and Gauss–Legendre rules. Each states its
// degenerate cases; tests/unit/test_numeric.cpp tests each once. Not installed.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

#include <splice/vec2.hpp>

namespace splice::detail {

// Real roots of a·u² + b·u + c in the open interval (lo, hi), ascending; returns
// the count (0, 1 or 2). The pair is q/a and c/q with q = −(b + sign(b)·√disc)/2,
// disc = b² − 4ac (no cancellation between −b and ±√disc). Degenerate cases:
//   |a| ≤ 1e-14·(|a| + |b| + |c|)  linear: −c/b (none when b = 0); the far
//       root, beyond 1e13 times the near one's scale, is dropped (callers
//       search unit-size intervals);
//   −1e-12·b² ≤ disc ≤ 0  one double root −b/(2a) (a tangency that rounding
//       pushed below zero counts as touching);
//   disc < −1e-12·b²  none; a = b = c = 0: none (no isolated root).
// Non-finite coefficients give no roots; lo and hi are never roots (open).
inline int quadratic_roots(double a, double b, double c, double lo, double hi, double out[2]) {
    int n = 0;
    auto keep = [&](double u) {
        if (u > lo && u < hi) out[n++] = u;
    };
    const double scale = std::fabs(a) + std::fabs(b) + std::fabs(c);
    if (!(scale > 0)) return 0;
    if (std::fabs(a) <= 1e-14 * scale) {
        if (b != 0) keep(-c / b);
        return n;
    }
    const double disc = b * b - 4 * a * c;
    if (disc <= 0 && disc >= -1e-12 * b * b) {
        keep(-b / (2 * a));
        return n;
    }
    if (!(disc > 0)) return 0;
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    keep(q / a);
    if (q != 0) keep(c / q);
    if (n == 2 && out[0] > out[1]) std::swap(out[0], out[1]);
    return n;
}

// The branch-free form of quadratic_roots for hot loops (flatten.cpp's exact
// chord check): the zeros of x1 + 2·qb·u + qa·u² (so a = qa, b = 2·qb, c = x1),
// each clamped into [u0, u1] instead of dropped: r1 = q/qa and r2 = x1/q with
// q = −(qb + sign(qb)·√max(disc, 0)), disc = qb² − qa·x1 (the same values as
// quadratic_roots' pair: 4·disc and 2·q exactly). NaN (qa = 0, or q = 0)
// clamps to u0. Every result is a point of [u0, u1]; every root quadratic_roots
// finds in (u0, u1) is among them up to rounding (a disc < 0 gives the vertex
// −qb/qa, a point like any other). The argument order of min and max is the
// NaN rule: std::min(NaN, u1) is NaN and std::max(u0, NaN) is u0.
struct ClampedRoots {
    double r1, r2;
};
inline ClampedRoots clamped_quadratic_roots(double qa, double qb, double x1, double u0, double u1) {
    const double disc = qb * qb - qa * x1;
    const double q = -(qb + std::copysign(std::sqrt(std::max(disc, 0.0)), qb));
    return {std::max(u0, std::min(q / qa, u1)), std::max(u0, std::min(x1 / q, u1))};
}

// The cubic Bernstein weights at u: (1−u)³, 3u(1−u)², 3u²(1−u), u³. u = 0 and
// u = 1 give (1, 0, 0, 0) and (0, 0, 0, 1) exactly; the sum is 1 up to
// rounding; u outside [0, 1] extrapolates (weights of either sign).
struct Bernstein3 {
    double b0, b1, b2, b3;
};
inline Bernstein3 bernstein3(double u) {
    const double s = 1 - u;
    return {s * s * s, 3 * u * s * s, 3 * u * u * s, u * u * u};
}

// v / |v|, or `if_zero` when |v| is not positive (the zero vector, NaN): each
// caller says what a vanishing direction means to it.
inline Vec2 unit(Vec2 v, Vec2 if_zero) {
    const double l = length(v);
    return l > 0 ? v / l : if_zero;
}

// Solves a·z = r for the n×n matrix a (row-major, a[i·n + k]) by Gaussian
// elimination with partial pivoting; r holds z on return. T is double, or Vec2
// for two right-hand sides at once. Rows whose factor is 0 are skipped (banded
// and sparse systems cost less). Returns false when a pivot's magnitude is
// not above 1e-300 (singular to working precision) or a component of z is not
// finite; a and r are then unspecified. n = 0: true, nothing to solve.
inline bool finite_value(double v) { return std::isfinite(v); }
inline bool finite_value(Vec2 v) { return is_finite(v); }
template <class T>
bool solve_linear(double* a, T* r, std::size_t n) {
    for (std::size_t c = 0; c < n; ++c) {
        std::size_t piv = c;
        for (std::size_t i = c + 1; i < n; ++i)
            if (std::fabs(a[i * n + c]) > std::fabs(a[piv * n + c])) piv = i;
        if (!(std::fabs(a[piv * n + c]) > 1e-300)) return false;
        if (piv != c) {
            for (std::size_t k = 0; k < n; ++k) std::swap(a[c * n + k], a[piv * n + k]);
            std::swap(r[c], r[piv]);
        }
        for (std::size_t i = c + 1; i < n; ++i) {
            const double f = a[i * n + c] / a[c * n + c];
            if (f == 0) continue;
            for (std::size_t k = c; k < n; ++k) a[i * n + k] -= f * a[c * n + k];
            r[i] -= f * r[c];
        }
    }
    for (std::size_t c = n; c-- > 0;) {
        T v = r[c];
        for (std::size_t k = c + 1; k < n; ++k) v -= a[c * n + k] * r[k];
        r[c] = v / a[c * n + c];
    }
    for (std::size_t c = 0; c < n; ++c)
        if (!finite_value(r[c])) return false;
    return true;
}

// n-point Gauss–Legendre rule on [0, 1] (N ≥ 1): nodes and weights (weights sum to 1;
// the rule as in M. Abramowitz and I. Stegun, "Handbook of Mathematical
// Functions", 1964, §25.4, mapped from [−1, 1]),
// computed once by Newton's iteration on the Legendre polynomial P_n.
template <int N>
struct GaussLegendre {
    std::array<double, N> x{}, w{};
    GaussLegendre() {
        for (int i = 0; i < N; ++i) {
            double z = std::cos(M_PI * (i + 0.75) / (N + 0.5)), dp = 1;
            for (int it = 0; it < 100; ++it) {
                double p0 = 1, p1 = z;
                for (int k = 2; k <= N; ++k) {
                    double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
                    p0 = p1;
                    p1 = p2;
                }
                dp = N * (z * p1 - p0) / (z * z - 1);
                double dz = p1 / dp;
                z -= dz;
                if (std::fabs(dz) < 1e-17) break;
            }
            x[i] = (1 - z) / 2;
            w[i] = 1 / ((1 - z * z) * dp * dp);  // 2/((1-z²)P'²) on [-1,1], halved for [0,1]
        }
    }
};

template <int N>
const GaussLegendre<N>& gauss_legendre() {
    static const GaussLegendre<N> rule;
    return rule;
}

}  // namespace splice::detail
