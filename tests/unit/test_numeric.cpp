// The numerical kernels of lib/ (lib/src/numeric.hpp), each once, with the
// degenerate cases its comment states; and the branch-free form of the
// quadratic roots (flatten.cpp's hot loop) against the kernel it mirrors.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

#include "numeric.hpp"

using namespace splice;
using namespace splice::detail;

namespace {

int roots(double a, double b, double c, double lo, double hi, double out[2]) {
    return quadratic_roots(a, b, c, lo, hi, out);
}

}  // namespace

TEST_CASE("quadratic_roots: two, one, none, ascending, the open interval") {
    double r[2];
    // (u − 0.25)(u − 0.75) = u² − u + 0.1875: ascending.
    REQUIRE(roots(1, -1, 0.1875, 0, 1, r) == 2);
    CHECK(r[0] == doctest::Approx(0.25));
    CHECK(r[1] == doctest::Approx(0.75));
    REQUIRE(roots(-1, 1, -0.1875, 0, 1, r) == 2);  // the same, negated
    CHECK(r[0] < r[1]);
    // Only the roots inside (lo, hi); the ends themselves are not inside.
    REQUIRE(roots(1, -1, 0.1875, 0.5, 1, r) == 1);
    CHECK(r[0] == doctest::Approx(0.75));
    CHECK(roots(1, -1, 0, 0, 1, r) == 0);  // roots 0 and 1: the ends
    CHECK(roots(1, 0, 1, -10, 10, r) == 0);  // u² + 1: none
    // No cancellation: u² − 1e8·u + 1 has a root near 1e-8, to full precision.
    REQUIRE(roots(1, -1e8, 1, 0, 1, r) == 1);
    CHECK(std::fabs(r[0] - 1e-8) < 1e-22);
}

TEST_CASE("quadratic_roots: the degenerate cases") {
    double r[2];
    // a = 0: linear; a = b = 0: none; all zero: none.
    REQUIRE(roots(0, 2, -1, 0, 1, r) == 1);
    CHECK(r[0] == 0.5);
    CHECK(roots(0, 0, 1, 0, 1, r) == 0);
    CHECK(roots(0, 0, 0, 0, 1, r) == 0);
    // |a| ≤ 1e-14·(|a| + |b| + |c|): linear, −c/b exactly.
    REQUIRE(roots(1e-16, 2, -1, 0, 1, r) == 1);
    CHECK(r[0] == 0.5);
    // A double root, exact or pushed below zero by rounding: once.
    REQUIRE(roots(1, -1, 0.25, 0, 1, r) == 1);  // (u − ½)²
    CHECK(r[0] == 0.5);
    REQUIRE(roots(1, -1, 0.25 * (1 + 1e-14), 0, 1, r) == 1);  // disc = −1e-14·b²
    CHECK(r[0] == 0.5);
    CHECK(roots(1, -1, 0.25 * (1 + 1e-9), 0, 1, r) == 0);  // disc = −1e-9·b²: none
    // Non-finite coefficients: none.
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    CHECK(roots(nan, 1, 0, 0, 1, r) == 0);
    CHECK(roots(1, inf, 0, 0, 1, r) == 0);
}

TEST_CASE("clamped_quadratic_roots agrees with quadratic_roots (flatten's hot loop)") {
    // x1 + 2·qb·u + qa·u²: every root quadratic_roots finds in (u0, u1) is one of
    // the two clamped candidates, and every candidate lies in [u0, u1].
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> coef(-2, 2), end(0, 1);
    auto check = [](double qa, double qb, double x1, double u0, double u1) {
        const ClampedRoots c = clamped_quadratic_roots(qa, qb, x1, u0, u1);
        CHECK(c.r1 >= u0);
        CHECK(c.r1 <= u1);
        CHECK(c.r2 >= u0);
        CHECK(c.r2 <= u1);
        double r[2];
        const int n = quadratic_roots(qa, 2 * qb, x1, u0, u1, r);
        for (int i = 0; i < n; ++i) {
            CAPTURE(qa);
            CAPTURE(qb);
            CAPTURE(x1);
            const double tol = 1e-12 * (1 + std::fabs(r[i]));
            CHECK(std::min(std::fabs(c.r1 - r[i]), std::fabs(c.r2 - r[i])) <= tol);
        }
    };
    for (int i = 0; i < 20000; ++i) {
        double u0 = end(rng), u1 = end(rng);
        if (u0 > u1) std::swap(u0, u1);
        check(coef(rng), coef(rng), coef(rng), u0, u1);
    }
    // The degenerate rows: linear (qa = 0), a double root, all zero, no real root.
    check(0, 1, -1, 0, 1);
    check(1, -0.5, 0.25, 0, 1);
    check(0, 0, 0, 0, 1);
    check(1, 0, 1, 0, 1);
    const ClampedRoots z = clamped_quadratic_roots(0, 0, 0, 0.25, 0.75);  // NaN clamps to u0
    CHECK(z.r1 == 0.25);
    CHECK(z.r2 == 0.25);
}

TEST_CASE("bernstein3: exact at the ends, a partition of unity, extrapolating") {
    const Bernstein3 a = bernstein3(0), b = bernstein3(1), m = bernstein3(0.5);
    CHECK((a.b0 == 1 && a.b1 == 0 && a.b2 == 0 && a.b3 == 0));
    CHECK((b.b0 == 0 && b.b1 == 0 && b.b2 == 0 && b.b3 == 1));
    CHECK((m.b0 == 0.125 && m.b1 == 0.375 && m.b2 == 0.375 && m.b3 == 0.125));
    for (double u : {0.1, 0.3, 0.77, 0.999}) {
        const Bernstein3 w = bernstein3(u);
        CHECK(w.b0 + w.b1 + w.b2 + w.b3 == doctest::Approx(1).epsilon(1e-15));
    }
    const Bernstein3 x = bernstein3(2);  // outside: weights of either sign
    CHECK(x.b0 == -1);
    CHECK(x.b1 == 6);
    CHECK(x.b2 == -12);
    CHECK(x.b3 == 8);
}

TEST_CASE("unit: a direction, or what the caller says for none") {
    Vec2 u = unit({3, 4}, {});
    CHECK(u.x == doctest::Approx(0.6));
    CHECK(u.y == doctest::Approx(0.8));
    CHECK(unit({0, 0}, {1, 0}) == Vec2{1, 0});
    CHECK(unit({0, 0}, {}) == Vec2{});
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK(unit({nan, 1}, {0, 1}) == Vec2{0, 1});
}

TEST_CASE("solve_linear: pivoting, two right-hand sides, singular and empty systems") {
    // A zero first pivot: only partial pivoting solves it.
    double a[9] = {0, 2, 1, 1, 1, 1, 2, 1, 0};
    double r[3] = {5, 4, 4};  // z = (1, 2, 1)
    REQUIRE(solve_linear(a, r, 3));
    CHECK(r[0] == doctest::Approx(1));
    CHECK(r[1] == doctest::Approx(2));
    CHECK(r[2] == doctest::Approx(1));
    double b[4] = {2, 1, 1, 3};
    Vec2 v[2] = {{3, 1}, {4, 2}};  // x: (1, 1); y: (0.2, 0.6)
    REQUIRE(solve_linear(b, v, 2));
    CHECK(v[0].x == doctest::Approx(1));
    CHECK(v[1].x == doctest::Approx(1));
    CHECK(v[0].y == doctest::Approx(0.2));
    CHECK(v[1].y == doctest::Approx(0.6));
    double s[4] = {1, 2, 2, 4}, t[2] = {1, 2};  // singular
    CHECK_FALSE(solve_linear(s, t, 2));
    double huge[4] = {1e-300, 0, 0, 1}, h[2] = {1e300, 1};  // pivot at the limit: refused
    CHECK_FALSE(solve_linear(huge, h, 2));
    double e[1] = {2}, f[1] = {std::numeric_limits<double>::infinity()};  // a non-finite solution
    CHECK_FALSE(solve_linear(e, f, 1));
    CHECK(solve_linear(static_cast<double*>(nullptr), static_cast<double*>(nullptr), 0));
}

TEST_CASE("gauss_legendre: weights sum to 1, exact for degree 2N − 1") {
    const auto& g = gauss_legendre<4>();
    double sum = 0, m7 = 0;
    for (int i = 0; i < 4; ++i) sum += g.w[i], m7 += g.w[i] * std::pow(g.x[i], 7);
    CHECK(sum == doctest::Approx(1).epsilon(1e-15));
    CHECK(m7 == doctest::Approx(1.0 / 8).epsilon(1e-14));
    const auto& one = gauss_legendre<1>();
    CHECK(one.x[0] == doctest::Approx(0.5));
    CHECK(one.w[0] == doctest::Approx(1));
}
