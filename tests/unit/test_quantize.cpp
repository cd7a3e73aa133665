// lib/quantize.hpp and formats' MinPathOut: the grid bound, the chord bound,
// and the packed text of a minified path.
#include <doctest/doctest.h>

#include <cmath>

#include <splice/formats/min_path.hpp>
#include <splice/distance.hpp>
#include <splice/quantize.hpp>

using namespace splice;

TEST_CASE("safe_decimals: the coarsest power of ten whose rounding error is within tol") {
    CHECK(safe_decimals(0.01) == 2);     // 0.01·√2/2 = 0.00707 ≤ 0.01; 0.1·√2/2 > 0.01
    CHECK(safe_decimals(0.0070) == 3);   // 0.00707 > 0.0070
    CHECK(safe_decimals(0.71) == 0);     // 1·√2/2 = 0.7071 ≤ 0.71
    CHECK(safe_decimals(8) == -1);       // tens: 7.07 ≤ 8
    for (double tol : {1e-12, 3e-7, 0.5, 123.0}) {
        int d = safe_decimals(tol);
        CHECK(grid_error(std::pow(10.0, -d)) <= tol);
        CHECK(grid_error(std::pow(10.0, -(d - 1))) > tol);
    }
}

TEST_CASE("chord_deviation: the control points' distance from the chord") {
    CHECK(chord_deviation({{0, 0}, {1, 0}, {2, 0}, {3, 0}}) == 0);
    CHECK(chord_deviation({{0, 0}, {1, 0.5}, {2, -0.25}, {3, 0}}) == doctest::Approx(0.5));
    CHECK(chord_deviation({{0, 0}, {-1, 0}, {3, 0}, {2, 0}}) == doctest::Approx(1));  // beyond the ends
}

TEST_CASE("MinPathOut packs numbers and picks shorthands") {
    formats::MinPathOut m(0.01);
    m.move_to({0.5, 0.25});
    m.line_to({10.5, 0.25});    // horizontal
    m.line_to({10.5, 20.25});   // vertical
    m.close();
    std::string d = m.minify("a");
    CHECK(d == "M.5.25h10v20Z");  // relative is shorter here
    CHECK(m.report().paths == 1);
    CHECK(m.report().distance <= 0.01);

    formats::MinPathOut s(0.001);
    s.move_to({0, 0});
    s.cubic_to({1, 2}, {2, 1}, {3, 0});
    s.cubic_to({4, -1}, {5, -2}, {6, 0});  // first control = reflection of (2, 1) about (3, 0)
    CHECK(s.minify("b") == "M0 0C1 2 2 1 3 0S5-2 6 0");

    // A quadratic (as its cubic), then one whose control is the reflection.
    formats::MinPathOut q(0.001);
    q.move_to({0, 0});
    q.cubic_to({1, 1}, {2, 1}, {3, 0});
    q.cubic_to({4, -1}, {5, -1}, {6, 0});
    CHECK(q.minify("q") == "M0 0Q1.5 1.5 3 0T6 0");
}

TEST_CASE("parametric_distance: the largest |a(u) - b(u)|, never below it") {
    CubicBezier a{{0, 0}, {1, 0}, {2, 0}, {3, 0}};
    CHECK(parametric_distance(a, a) == 0);
    CubicBezier up{{0, 1}, {1, 1}, {2, 1}, {3, 1}};
    CHECK(parametric_distance(a, up) == doctest::Approx(1));
    // One control point moved by 1: the curve moves by 3u(1-u)², at most 4/9 (u = 1/3).
    CubicBezier bent{{0, 0}, {1, 1}, {2, 0}, {3, 0}};
    double u = 0;
    double d = parametric_distance(a, bent, &u);
    CHECK(d >= 4.0 / 9);
    CHECK(d == doctest::Approx(4.0 / 9).epsilon(1e-6));
    CHECK(u == doctest::Approx(1.0 / 3).epsilon(1e-2));
    // Opposite moves of both controls partly cancel: below the per-point bound 3/4.
    CubicBezier twist{{0, 0}, {1, 1}, {2, -1}, {3, 0}};
    CHECK(parametric_distance(a, twist) < 0.75);
}

TEST_CASE("shortest_decimal_in: the fewest decimals in the interval, nearest the target") {
    CHECK(formats::shortest_decimal_in(0.1234, 0.1299, 0.125) == ".125");
    CHECK(formats::shortest_decimal_in(1.95, 2.04, 2.01) == "2");
    CHECK(formats::shortest_decimal_in(99.5, 100.4, 100.2) == "100");
    CHECK(formats::shortest_decimal_in(-0.0049, -0.001, -0.003) == "-.003");
    CHECK(formats::shortest_decimal_in(-0.5, 0.5, 0.3) == "0");
    CHECK(formats::shortest_decimal_in(1234.4, 1234.6, 1234.5) == "1234.5");
}

TEST_CASE("hausdorff_bound: moves along the curve are not counted, a move across is") {
    // The same straight line at another speed (controls 0.01 further on):
    // the parametric distance counts the difference in speed, the
    // Hausdorff distance is 0.
    CubicBezier even{{0, 0}, {1, 0}, {2, 0}, {3, 0}}, fast{{0, 0}, {1.01, 0}, {2.01, 0}, {3, 0}};
    CHECK(parametric_distance(even, fast) > 0.007);
    CHECK(hausdorff_bound(even, fast) < 1e-4);
    CHECK(within_hausdorff_bound(even, fast, 1e-4));
    CHECK_FALSE(within_hausdorff_bound(even, fast, 1e-9));  // and not 0: φ is only a cubic
    // A curve's controls rounded to a coarse grid, both moved along the
    // direction of travel (c1 along p1 - p0, c2 along p3 - p2): the bound sits between
    // the measured Hausdorff distance and the parametric distance.
    CubicBezier arch{{0, 0}, {1.0004, 2.0008}, {3.0004, 1.9992}, {4, 0}}, rounded{{0, 0}, {1, 2}, {3, 2}, {4, 0}};
    double along = hausdorff_bound(arch, rounded), par = parametric_distance(arch, rounded);
    double measured = hausdorff(std::span(&arch, 1), std::span(&rounded, 1)).distance;
    CHECK(along >= measured);
    CHECK(along < 0.5 * par);
    // Moved across by δ as well: the faster line shifted sideways is exactly
    // δ from the other; the bound must find at least δ and refuse below it.
    const double delta = 1e-3;
    CubicBezier shifted{{0, delta}, {1.01, delta}, {2.01, delta}, {3, delta}};
    CHECK(parametric_distance(even, shifted) > 5 * delta);
    CHECK(hausdorff_bound(even, shifted) >= delta);
    CHECK(hausdorff_bound(even, shifted) < 1.1 * delta);
    CHECK_FALSE(within_hausdorff_bound(even, shifted, delta * (1 - 1e-6)));
    CHECK(within_hausdorff_bound(even, shifted, 1.1 * delta));
}

TEST_CASE("hausdorff_bound is never below the measured Hausdorff distance") {
    // Perturbed copies of a few cubics, each bound against distance.hpp's measurement.
    const CubicBezier base[] = {{{0, 0}, {1, 2}, {3, 2}, {4, 0}}, {{0, 0}, {3, 3}, {0, 3}, {3, 0}}, {{1, 1}, {1, 1}, {5, 2}, {6, 0}}};
    unsigned seed = 12345;
    auto jitter = [&](double s) {
        seed = seed * 1103515245u + 12345u;
        return s * (((seed >> 8) & 0xffff) / 32768.0 - 1);
    };
    for (const CubicBezier& a : base)
        for (int k = 0; k < 20; ++k) {
            double s = 1e-3 * (1 + k % 5);
            CubicBezier b{a.p0 + Vec2{jitter(s), jitter(s)}, a.p1 + Vec2{jitter(3 * s), jitter(3 * s)},
                          a.p2 + Vec2{jitter(3 * s), jitter(3 * s)}, a.p3 + Vec2{jitter(s), jitter(s)}};
            double bound = hausdorff_bound(a, b), measured = hausdorff(std::span(&a, 1), std::span(&b, 1)).distance;
            CHECK(bound >= measured * (1 - 1e-6));
            CHECK(bound <= parametric_distance(a, b));
            CHECK_FALSE(within_hausdorff_bound(a, b, measured * (1 - 1e-4)));
        }
}

TEST_CASE("arc_distance_bound: the true arc, not a cubic of it") {
    const double pi = std::acos(-1.0), k = 4.0 / 3 * std::tan(pi / 8);
    // The standard cubic of a quarter of the unit circle bulges out by
    // 2.7253e-4 (arc.hpp): the bound finds that and refuses anything below.
    CubicBezier quarter{{1, 0}, {1, k}, {k, 1}, {0, 1}};
    double b = arc_distance_bound(quarter, {0, 0}, 1, 0, pi / 2);
    CHECK(b >= 2.7253e-4);
    CHECK(b < 2.74e-4);
    CHECK_FALSE(within_arc_distance_bound(quarter, {0, 0}, 1, 0, pi / 2, 2.72e-4));  // just below: refused
    CHECK(within_arc_distance_bound(quarter, {0, 0}, 1, 0, pi / 2, 2.75e-4));
    // Scaled by 80 (a circle of radius 80 as four cubics): 0.0218, above a TOL of 0.02.
    CubicBezier big{{80, 0}, {80, 80 * k}, {80 * k, 80}, {0, 80}};
    CHECK(arc_distance_bound(big, {0, 0}, 80, 0, pi / 2) > 0.02);
    // The other way round and about another centre: the same.
    CubicBezier back{{3, 3}, {3 + k, 3}, {4, 2 + k}, {4, 2}};
    CHECK(arc_distance_bound(back, {3, 2}, 1, pi / 2, 0) == doctest::Approx(b).epsilon(1e-3));
    // A radius 1 % off: about 0.01.
    double off = arc_distance_bound(quarter, {0, 0}, 1.01, 0, pi / 2);
    CHECK(off > 0.0097);
    CHECK(off < 0.0103);
    // More than a quarter in one piece, or no radius: no bound.
    CHECK(arc_distance_bound(quarter, {0, 0}, 1, 0, pi / 2 + 0.01) == INFINITY);
    CHECK(arc_distance_bound(quarter, {0, 0}, 0, 0, pi / 2) == INFINITY);
}
