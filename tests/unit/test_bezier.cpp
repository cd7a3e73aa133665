// Bézier math: de Casteljau = Bernstein, partition of unity, convex hull,
// end points, derivatives, split, elevation, tight bounds.
#include <doctest/doctest.h>

#include <cmath>

#include <splice/bezier.hpp>
#include <splice/cubic_bezier.hpp>

#include "support.hpp"

using namespace splice;

namespace {

Vec2 rnd() { return {test::uniform(-100, 100), test::uniform(-100, 100)}; }

Bezier random_bezier(int degree) {
    Bezier b;
    for (int i = 0; i <= degree; ++i) b.points.push_back(rnd());
    return b;
}

bool near(Vec2 a, Vec2 b, double tol) { return std::fabs(a.x - b.x) <= tol && std::fabs(a.y - b.y) <= tol; }

// Is p inside (or on) the convex hull of pts? Checks every separating line
// through two points: p is outside iff some line has all points on one side
// and p strictly on the other.
bool in_hull(const std::vector<Vec2>& pts, Vec2 p, double tol) {
    for (size_t i = 0; i < pts.size(); ++i)
        for (size_t j = 0; j < pts.size(); ++j) {
            if (i == j) continue;
            Vec2 e = pts[j] - pts[i];
            double len = length(e);
            if (len == 0) continue;
            bool all_left = true;
            for (Vec2 q : pts) all_left = all_left && cross(e, q - pts[i]) / len >= -tol;
            if (all_left && cross(e, p - pts[i]) / len < -tol) return false;
        }
    return true;
}

}  // namespace

TEST_CASE("de Casteljau equals the Bernstein form for degrees 1 to 10") {
    for (int n = 1; n <= 10; ++n) {
        Bezier b = random_bezier(n);
        for (int k = 0; k <= 50; ++k) {
            double u = k / 50.0;
            CHECK(near(b.eval(u), b.eval_bernstein(u), 1e-9));
        }
    }
}

TEST_CASE("CubicBezier::eval agrees with the cubic Bernstein polynomials of the notes") {
    for (int trial = 0; trial < 20; ++trial) {
        CubicBezier c{rnd(), rnd(), rnd(), rnd()};
        for (int k = 0; k <= 40; ++k) {
            double u = k / 40.0, s = 1 - u;
            Vec2 expect = s * s * s * c.p0 + 3 * u * s * s * c.p1 + 3 * u * u * s * c.p2 + u * u * u * c.p3;
            CHECK(near(c.eval(u), expect, 1e-10));
        }
    }
}

TEST_CASE("Bernstein polynomials are a partition of unity with values in [0, 1]") {
    for (int n = 1; n <= 20; ++n)
        for (int k = 0; k <= 100; ++k) {
            double u = k / 100.0, sum = 0;
            for (int i = 0; i <= n; ++i) {
                double b = bernstein(n, i, u);
                CHECK(b >= 0);
                CHECK(b <= 1 + 1e-15);
                sum += b;
            }
            CHECK(sum == doctest::Approx(1).epsilon(1e-13));
        }
}

TEST_CASE("the curve stays in the convex hull of its control points") {
    for (int trial = 0; trial < 50; ++trial) {
        Bezier b = random_bezier(1 + trial % 6);
        for (int k = 0; k <= 30; ++k) CHECK(in_hull(b.points, b.eval(k / 30.0), 1e-9));
    }
}

TEST_CASE("end points are interpolated exactly") {
    for (int n = 1; n <= 8; ++n) {
        Bezier b = random_bezier(n);
        CHECK(b.eval(0) == b.points.front());
        CHECK(b.eval(1) == b.points.back());
    }
    CubicBezier c{rnd(), rnd(), rnd(), rnd()};
    CHECK(c.eval(0) == c.p0);
    CHECK(c.eval(1) == c.p3);
}

TEST_CASE("end derivatives are those of the notes: Q'(0) = 3(V1-V0), Q''(0) = 6(V0-2V1+V2)") {
    CubicBezier c{{0, 0}, {1, 2}, {3, 3}, {4, 0}};
    CHECK(c.derivative(0) == 3.0 * (c.p1 - c.p0));
    CHECK(c.derivative(1) == 3.0 * (c.p3 - c.p2));
    CHECK(c.second_derivative(0) == 6.0 * (c.p0 - 2.0 * c.p1 + c.p2));
    CHECK(c.second_derivative(1) == 6.0 * (c.p1 - 2.0 * c.p2 + c.p3));
    // Against central differences in the interior.
    for (double u : {0.2, 0.5, 0.7}) {
        double h = 1e-5;
        Vec2 fd = (c.eval(u + h) - c.eval(u - h)) / (2 * h);
        CHECK(near(c.derivative(u), fd, 1e-6));
        Vec2 fd2 = (c.derivative(u + h) - c.derivative(u - h)) / (2 * h);
        CHECK(near(c.second_derivative(u), fd2, 1e-5));
    }
}

TEST_CASE("split halves reproduce the curve and share the split point") {
    CubicBezier c{rnd(), rnd(), rnd(), rnd()};
    auto [l, r] = c.split(0.3);
    CHECK(l.p3 == r.p0);
    for (int k = 0; k <= 10; ++k) {
        double u = k / 10.0;
        CHECK(near(l.eval(u), c.eval(0.3 * u), 1e-9));
        CHECK(near(r.eval(u), c.eval(0.3 + 0.7 * u), 1e-9));
    }
    CubicBezier s = c.subsegment(0.2, 0.6);
    for (int k = 0; k <= 10; ++k) CHECK(near(s.eval(k / 10.0), c.eval(0.2 + 0.4 * k / 10.0), 1e-9));
    Bezier b = random_bezier(5);
    auto [bl, br] = b.split(0.4);
    CHECK(bl.points.back() == br.points.front());
    for (int k = 0; k <= 10; ++k) CHECK(near(bl.eval(k / 10.0), b.eval(0.4 * k / 10.0), 1e-9));
}

TEST_CASE("degree elevation and to_cubic keep the curve") {
    for (int n = 1; n <= 3; ++n) {
        Bezier b = random_bezier(n);
        Bezier e = b.elevate();
        CubicBezier c = b.to_cubic();
        for (int k = 0; k <= 20; ++k) {
            double u = k / 20.0;
            CHECK(near(e.eval(u), b.eval(u), 1e-10));
            CHECK(near(c.eval(u), b.eval(u), 1e-10));
        }
        CHECK(c.p0 == b.points.front());
        CHECK(c.p3 == b.points.back());
    }
}

TEST_CASE("tight bounds contain the curve and touch it") {
    for (int trial = 0; trial < 50; ++trial) {
        CubicBezier c{rnd(), rnd(), rnd(), rnd()};
        Rect r = tight_bounds(c);
        Rect sampled;
        for (int k = 0; k <= 2000; ++k) {
            Vec2 p = c.eval(k / 2000.0);
            sampled.add(p);
            CHECK(p.x >= r.min.x - 1e-9);
            CHECK(p.x <= r.max.x + 1e-9);
            CHECK(p.y >= r.min.y - 1e-9);
            CHECK(p.y <= r.max.y + 1e-9);
        }
        // Dense sampling gets within a small distance of the exact extremes.
        CHECK(sampled.min.x - r.min.x < 1e-3);
        CHECK(r.max.x - sampled.max.x < 1e-3);
        CHECK(sampled.min.y - r.min.y < 1e-3);
        CHECK(r.max.y - sampled.max.y < 1e-3);
    }
}
