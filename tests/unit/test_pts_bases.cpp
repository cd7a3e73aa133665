// The .pts reader's directives for the bases (docs/bases.md), and every validation
// error with its exact FILE:LINE:COL message.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "support.hpp"

using test::error_of;
using test::read_text;

TEST_CASE("new directives reach the basis parameters") {
    auto c = read_text(
        "basis nurbs\n"
        "degree 2\n"
        "knots 0 0 0 1 2 2 2\n"
        "tolerance 0.01\n"
        "0 0\n1 1 0.5\n2 0\n3 1\n");
    REQUIRE(c.size() == 1);
    CHECK(c[0].info.basis->name == "nurbs");
    CHECK(c[0].info.params.degree == 2);
    CHECK(c[0].info.params.knots == std::vector<double>{0, 0, 0, 1, 2, 2, 2});
    CHECK(c[0].info.params.tolerance == 0.01);
    // A point without a weight has weight 1: records are always x y w for nurbs.
    REQUIRE(c[0].points.size() == 4);
    CHECK(c[0].points[0] == std::vector<double>{0, 0, 1});
    CHECK(c[0].points[1] == std::vector<double>{1, 1, 0.5});
    CHECK(!c[0].segments.empty());

    auto k = read_text("basis kochanek-bartels\ntension 0.3\ncontinuity -0.5\nbias 0.25\n0 0\n1 1\n2 0\n");
    CHECK(k[0].info.params.tension == 0.3);
    CHECK(k[0].info.params.continuity == -0.5);
    CHECK(k[0].info.params.bias == 0.25);
    CHECK(k[0].segments.size() == 2);

    auto i = read_text("basis interpolating\nends not-a-knot\n0 0\n1 1\n2 0\n3 1\n"
                       "curve clamped\nbasis interpolating\nstart-tangent 1 0\nend-tangent 0 -2\n0 0\n1 1\n2 0\n");
    REQUIRE(i.size() == 2);
    CHECK(i[0].info.params.ends == splice::Ends::not_a_knot);
    REQUIRE(i[1].info.params.start_tangent);
    CHECK(*i[1].info.params.start_tangent == splice::Vec2{1, 0});
    CHECK(*i[1].info.params.end_tangent == splice::Vec2{0, -2});
    CHECK(i[1].segments.front().derivative(0) == splice::Vec2{1, 0});

    auto a = read_text("basis catmull-rom\nalpha 0.5\n0 0\n1 1\n2 0\n");
    CHECK(a[0].info.params.alpha == 0.5);

    auto h = read_text("basis hermite\n0 0 1 0\n1 1 0 1\n");
    REQUIRE(h[0].segments.size() == 1);
    CHECK(h[0].segments[0].p1 == splice::Vec2{1.0 / 3, 0});
}

TEST_CASE("every validation of the new bases is an error at its line and column") {
    struct Case {
        const char* text;
        const char* message;
    };
    const Case cases[] = {
        {"basis nurbs\nknots 0 0 0 0 1 0.5 2 2 2\n0 0\n1 1\n2 0\n3 1\n4 0\n",
         "t.pts:2:17: knots must be non-decreasing, found 0.5 after 1"},
        {"basis nurbs\nknots 0 0 0 0 1 2 2 2\n0 0\n1 1\n2 0\n3 1\n4 0\n",
         "t.pts:2:1: nurbs of degree 3 with 5 points needs 9 knots (points + degree + 1), got 8"},
        {"basis nurbs\nknots 0 0 0 0 1 1 1 1 2 2 2 2\n0 0\n1 1\n2 0\n3 1\n4 0\n5 1\n6 0\n7 1\n",
         "t.pts:2:21: knot 1 is repeated 4 times; degree 3 allows at most 3 inside the curve (more would break it "
         "apart)"},
        {"basis nurbs\ndegree 2\nknots 1 1 1 1 2 2 2\n0 0\n1 1\n2 0\n3 1\n",
         "t.pts:3:13: knot 1 is repeated 4 times; degree 2 allows at most 3 at an end"},
        {"basis nurbs\nknots 0 0 0 0 1 nan 2 2 2\n0 0\n", "t.pts:2:17: expected a finite number, found \"nan\""},
        {"basis nurbs\nknots\n0 0\n", "t.pts:2:6: directive \"knots\" needs a value"},
        {"basis nurbs\n0 0\n1 1 0\n2 0\n3 1\n", "t.pts:3:5: weight must be positive, found 0"},
        {"basis rational-bezier\n0 0\n1 1 -2.5\n2 0\n", "t.pts:3:5: weight must be positive, found -2.5"},
        {"basis nurbs\ndegree 0\n0 0\n1 1\n", "t.pts:2:8: degree must be between 1 and 64, found \"0\""},
        {"basis nurbs\ndegree 65\n0 0\n1 1\n", "t.pts:2:8: degree must be between 1 and 64, found \"65\""},
        {"basis nurbs\ndegree 4\n0 0\n1 1\n2 0\n3 1\n",
         "t.pts:2:8: nurbs of degree 4 needs at least 5 points (degree + 1), got 4"},
        {"basis bspline\ndegree 3\nknots 0 0 0 0 1 1 1\n0 0\n1 1\n2 0\n",
         "t.pts:2:8: bspline of degree 3 needs at least 4 points (degree + 1), got 3"},
        {"basis catmull-rom\n0 0\n1 1 1\n2 0\n",
         "t.pts:3:5: expected 2 numbers per point, found 3 (\"1\")"},
        {"basis bspline\n0 0\n1 1 2\n", "t.pts:3:5: expected 2 numbers per point, found 3 (\"2\")"},
        {"basis rational-bezier\n0 0 1 4\n", "t.pts:2:7: expected 3 numbers per point, found 4 (\"4\")"},
        {"basis nurbs\n0\n", "t.pts:2:2: expected 2 or 3 numbers per point, found 1"},
        {"basis hermite\n0 0 1\n", "t.pts:2:6: expected 4 numbers per point, found 3"},
        {"basis interpolating\nstart-tangent 1\n0 0\n1 1\n", "t.pts:2:16: directive \"start-tangent\" needs 2 values"},
        {"basis interpolating\nend-tangent 1 2 3\n0 0\n1 1\n", "t.pts:2:17: unexpected \"3\" after \"end-tangent\""},
        {"basis interpolating\nends clamped\nstart-tangent 1 0\n0 0\n1 1\n",
         "t.pts:2:6: ends clamped needs an end-tangent"},
        {"basis interpolating\nclosed\nstart-tangent 1 0\n0 0\n1 1\n2 0\n",
         "t.pts:3:15: a closed interpolating curve has no ends: remove start-tangent and end-tangent"},
        {"basis interpolating\nends free\n0 0\n1 1\n",
         "t.pts:2:6: interpolating ends must be natural, clamped or not-a-knot"},
        {"basis interpolating\nends sideways\n0 0\n1 1\n",
         "t.pts:2:6: expected natural, clamped or not-a-knot, found \"sideways\""},
        {"basis bspline\nends sideways\n0 0\n1 1\n", "t.pts:2:6: expected interpolate or free, found \"sideways\""},
        {"basis bspline\nends natural\n0 0\n1 1\n2 0\n3 1\n",
         "t.pts:2:6: ends natural, clamped and not-a-knot are for the interpolating basis; bspline takes interpolate "
         "or free"},
        {"basis catmull-rom\nalpha 2\n0 0\n1 1\n",
         "t.pts:2:7: alpha must be between 0 (uniform) and 1 (chordal), 0.5 is centripetal"},
        {"tolerance -1\n0 0\n1 1\n", "t.pts:1:11: tolerance must be positive, found \"-1\""},
        {"basis bezier\ntolerance 1e-30\n0 0\n1 1\n2 0\n3 1\n4 5\n",
         "t.pts:2:11: tolerance 1e-30 is below what double precision can measure on this curve "
         "(6.403124237432848e-10)"},
        {"basis nurbs\nclosed\nknots 0 1 2 3 4 5 6 7 8\n0 0\n1 1\n2 0\n3 1\n4 0\n",
         "t.pts:2:1: nurbs: closed cannot be combined with knots (for a periodic curve with your own knots, repeat the "
         "first degree points and give all the knots)"},
        {"basis rational-bezier\nclosed\n0 0\n1 1\n", "t.pts:2:1: rational-bezier cannot be closed"},
        {"basis kochanek-bartels\n0 0\n1 1\ncontinuity 1\n",
         "t.pts:4:1: directive \"continuity\" must come before the curve's first point (start a new curve with "
         "`curve`)"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.text);
        int status = 0;
        CHECK(error_of(c.text, &status) == c.message);
        CHECK(status == 65);
    }
}

TEST_CASE("a bad --tolerance override is a usage error naming the option") {
    splice::formats::Overrides o;
    o.tolerance = 1e-300;
    int status = 0;
    std::string m = error_of("basis bezier\n0 0\n1 1\n2 0\n3 1\n4 5\n", &status, o);
    CHECK(status == 64);
    CHECK(m.rfind("--tolerance: tolerance 1e-300 is below", 0) == 0);
}

TEST_CASE("extreme weights and coordinates: an overflow error, never a hang or a NaN") {
    // Found by feeding hostile values: once, NaN errors made the fitter split 2^48 times.
    CHECK(error_of("basis nurbs\n0 0 1e-300\n1 1 1e300\n2 0 1\n3 1 1e-300\n") ==
          "t.pts:2:1: arithmetic overflow: the coordinates or weights are too extreme to approximate");
    CHECK(error_of("basis bezier\n0 0\n1e308 1\n-1e308 0\n1e308 1\n0 0\n") ==
          "t.pts:2:1: arithmetic overflow: the coordinates or weights are too extreme to approximate");
    // Huge but representable: converted, scale-invariant segment count.
    auto big = read_text("basis bezier\n0 0\n1e300 1e300\n2e300 -1e300\n3e300 1e300\n4e300 0\n");
    auto small = read_text("basis bezier\n0 0\n1 1\n2 -1\n3 1\n4 0\n");
    CHECK(big[0].segments.size() == small[0].segments.size());
    for (const auto& c : big[0].segments) CHECK(splice::is_finite(c.p1));
}
