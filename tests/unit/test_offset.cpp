// Offsets and outlines (offset.hpp). The error is checked here independently
// of the library's own measure: both ways, the exact offset Q(u) + D·N(u)
// sampled at 2001 parameters against the output (nearest_point), and 51
// points of every output cubic against the exact offset (the nearest of 2001
// samples, refined by a ternary search), never above TOL.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <splice/circle.hpp>
#include <splice/distance.hpp>
#include <splice/offset.hpp>

#include "support.hpp"

using namespace splice;

namespace {

constexpr double kPi = std::numbers::pi;

Vec2 exact(const CubicBezier& c, double u, double d) {
    Vec2 v = c.derivative(u);
    double l = std::hypot(v.x, v.y);
    return c.eval(u) + d * Vec2{-v.y / l, v.x / l};
}

bool finite(const std::vector<CubicBezier>& out) {
    for (const auto& q : out)
        if (!is_finite(q.p0) || !is_finite(q.p1) || !is_finite(q.p2) || !is_finite(q.p3)) return false;
    return true;
}

double to_output(const std::vector<CubicBezier>& out, Vec2 p) {
    double best = INFINITY;
    for (const auto& q : out) best = std::min(best, nearest_point(q, p).distance);
    return best;
}

// The exact offset of c sampled at 2001 parameters; the distance from p to it
// is refined by a ternary search about every local minimum of the samples
// (near a swallowtail the nearest sample may lie on the wrong branch), and
// includes the circles of radius |d| about `pivots` (the arcs at corners and
// at cusps of Q).
struct Exact {
    static constexpr int n = 2000;
    const CubicBezier& c;
    double d;
    std::vector<Vec2> pivots;
    std::vector<Vec2> pts;
    std::vector<bool> ok;
    double gap = 0;  // the largest distance between consecutive samples
    Exact(const CubicBezier& c_, double d_, std::vector<Vec2> pv) : c(c_), d(d_), pivots(std::move(pv)) {
        for (int i = 0; i <= n; ++i) {
            double u = static_cast<double>(i) / n;
            Vec2 v = c.derivative(u);
            ok.push_back(std::hypot(v.x, v.y) != 0);
            pts.push_back(ok.back() ? exact(c, u, d) : Vec2{});
            if (i > 0 && ok[i] && ok[i - 1]) gap = std::max(gap, distance(pts[i], pts[i - 1]));
        }
    }
    double distance_to(Vec2 p) const {
        std::vector<double> e(n + 1, INFINITY);
        for (int i = 0; i <= n; ++i)
            if (ok[i]) e[i] = distance(pts[i], p);
        double best = *std::min_element(e.begin(), e.end());
        for (int i = 0; i <= n; ++i) {
            if (!ok[i] || e[i] > best + gap || (i > 0 && e[i - 1] < e[i]) || (i < n && e[i + 1] < e[i])) continue;
            double lo = std::max(0, i - 1) / double(n), hi = std::min(n, i + 1) / double(n);
            auto f = [&](double u) {
                Vec2 v = c.derivative(u);
                return std::hypot(v.x, v.y) == 0 ? INFINITY : distance(exact(c, u, d), p);
            };
            for (int k = 0; k < 80; ++k) {
                double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
                if (f(m1) < f(m2)) hi = m2;
                else lo = m1;
            }
            best = std::min(best, f(0.5 * (lo + hi)));
        }
        for (Vec2 q : pivots) best = std::min(best, std::fabs(distance(p, q) - std::fabs(d)));
        return best;
    }
};

// The two-sided measured error of `out` against the exact offset of c.
double error_of(const CubicBezier& c, double d, const std::vector<CubicBezier>& out,
                const std::vector<Vec2>& pivots = {}) {
    double worst = 0;
    for (int i = 0; i <= 2000; ++i) {
        double u = i / 2000.0;
        Vec2 v = c.derivative(u);
        if (std::hypot(v.x, v.y) < 1e-6 * (distance(c.p0, c.p1) + distance(c.p1, c.p2) + distance(c.p2, c.p3))) continue;
        worst = std::max(worst, to_output(out, exact(c, u, d)));
    }
    Exact ex(c, d, pivots);
    for (const auto& q : out)
        for (int j = 0; j <= 50; ++j) worst = std::max(worst, ex.distance_to(q.eval(j / 50.0)));
    return worst;
}

CubicBezier random_cubic(double s) {
    auto p = [&] { return Vec2{test::uniform(-s, s), test::uniform(-s, s)}; };
    return {p(), p(), p(), p()};
}

// Sum of the signed areas (shoelace on 200 points a cubic) of closed paths.
double signed_area(const OffsetResult& r) {
    double a = 0;
    for (const auto& p : r.paths)
        for (const auto& q : p.segments)
            for (int i = 0; i < 200; ++i) a += 0.5 * cross(q.eval(i / 200.0), q.eval((i + 1) / 200.0));
    return a;
}

void check_closed_and_connected(const OffsetResult& r) {
    for (const auto& p : r.paths) {
        REQUIRE_FALSE(p.segments.empty());
        CHECK(p.closed);
        CHECK(p.segments.back().p3 == p.segments.front().p0);
        for (std::size_t i = 1; i < p.segments.size(); ++i) CHECK(p.segments[i].p0 == p.segments[i - 1].p3);
        CHECK(finite(p.segments));
    }
}

}  // namespace

// The 4-cubic circle of radius 10 about the origin, counter-clockwise from (10, 0) (lib's
// circle_points), closed exactly.
static std::vector<CubicBezier> circle_of_radius_10() {
    std::vector<Vec2> p = circle_points({0, 0}, 10);
    std::vector<CubicBezier> c;
    for (std::size_t i = 0; i < 4; ++i) c.push_back({p[3 * i], p[3 * i + 1], p[3 * i + 2], p[(3 * i + 3) % 12]});
    return c;
}

TEST_CASE("the offset of random cubics is never above TOL, measured independently") {
    int checked = 0;
    for (int k = 0; k < 60; ++k) {
        CubicBezier c = random_cubic(50);
        double d = test::uniform(-20, 20);
        double tol = std::pow(10.0, -test::uniform(1, 3.5));
        std::vector<CubicBezier> out;
        double reported = offset_cubic(c, d, tol, out);
        CAPTURE(k);
        CAPTURE(d);
        CAPTURE(tol);
        REQUIRE(finite(out));
        CHECK(reported <= tol);
        CHECK(error_of(c, d, out) <= tol);
        ++checked;
    }
    CHECK(checked == 60);
}

TEST_CASE("adversarial cubics: cusps, loops, collinear and coincident control points") {
    struct Case {
        const char* name;
        CubicBezier c;
        std::vector<Vec2> pivots;  // the cusps of Q, where the offset is joined by an arc
    };
    std::vector<Case> cases{
        {"cusp at u = 0.5", {{0, 0}, {1, 1}, {0, 1}, {1, 0}}, {{0.5, 0.75}}},
        {"loop", {{0, 0}, {20, 10}, {-10, 10}, {10, 0}}, {}},
        {"near-cusp", {{0, 0}, {1, 1}, {1e-4, 1}, {1, 0}}, {}},
        {"collinear", {{0, 0}, {1, 0}, {2, 0}, {3, 0}}, {}},
        {"collinear, doubling back", {{0, 0}, {3, 0}, {-1, 0}, {2, 0}}, {}},
        {"p0 = p1", {{0, 0}, {0, 0}, {5, 5}, {10, 0}}, {}},
        {"p2 = p3", {{0, 0}, {5, 5}, {10, 0}, {10, 0}}, {}},
        {"p0 = p1 = p2", {{1, 1}, {1, 1}, {1, 1}, {4, 5}}, {}},
        {"tiny turn (radius 0.01)", {{0, 0}, {10, 0.02}, {10, -0.02}, {0, 0.001}}, {}},
    };
    // Doubling back along a line: the cusps are where Q' = 0.
    {
        CubicBezier c = cases[4].c;
        Vec2 d0 = c.p1 - c.p0, d1 = c.p2 - c.p1, d2 = c.p3 - c.p2;
        double a = d0.x - 2 * d1.x + d2.x, b = 2 * (d1.x - d0.x), cc = d0.x;
        for (double s : {-1.0, 1.0}) cases[4].pivots.push_back(c.eval((-b + s * std::sqrt(b * b - 4 * a * cc)) / (2 * a)));
    }
    for (const auto& cs : cases)
        for (double d : {0.3, -0.3, 2.0, -2.0, 50.0}) {
            for (double tol : {1e-2, 1e-4}) {
                CAPTURE(cs.name);
                CAPTURE(d);
                CAPTURE(tol);
                std::vector<CubicBezier> out;
                double reported = offset_cubic(cs.c, d, tol, out);
                REQUIRE(finite(out));
                REQUIRE_FALSE(out.empty());
                CHECK(reported <= tol);
                CHECK(error_of(cs.c, d, out, cs.pivots) <= tol);
            }
        }
}

TEST_CASE("degenerate input: a single point, D = 0") {
    std::vector<CubicBezier> out;
    CubicBezier dot{{3, 4}, {3, 4}, {3, 4}, {3, 4}};
    CHECK(offset_cubic(dot, 2, 0.01, out) == 0);
    CHECK(out.empty());
    CubicBezier dots[] = {dot, dot};
    CHECK(offset_chain(dots, false, {2, 0.01, false}).paths.empty());
    CubicBezier c{{0, 0}, {1, 2}, {3, 2}, {4, 0}};
    OffsetResult same = offset_chain(std::span(&c, 1), false, {0, 0.01, false});
    REQUIRE(same.paths.size() == 1);
    CHECK(same.paths[0].segments == std::vector<CubicBezier>{c});
    // A point stroked: a disc with round caps, a square with square caps, nothing with butt.
    StrokeOptions so;
    so.half_width = 2;
    so.tolerance = 1e-3;
    CHECK(stroke_outline(dots, false, so).paths.empty());
    so.cap = Cap::round;
    CHECK(std::fabs(signed_area(stroke_outline(dots, false, so)) - kPi * 4) < 0.01);
    so.cap = Cap::square;
    CHECK(std::fabs(signed_area(stroke_outline(dots, false, so)) - 16) < 1e-6);
}

TEST_CASE("sign convention: D > 0 is left of travel when y is up") {
    CubicBezier line = CubicBezier::line({0, 0}, {10, 0});
    std::vector<CubicBezier> out;
    offset_cubic(line, 1.5, 1e-6, out);
    REQUIRE(out.size() == 1);
    CHECK(out[0].p0 == Vec2{0, 1.5});
    CHECK(out[0].p3 == Vec2{10, 1.5});
    out.clear();
    offset_cubic(line, -1.5, 1e-6, out);
    CHECK(out[0].p0.y == -1.5);
    // A counter-clockwise circle offset by D > 0 shrinks (its left is inside).
    std::vector<CubicBezier> circle = circle_of_radius_10();
    OffsetResult in = offset_chain(circle, true, {2, 1e-4, false});
    REQUIRE(in.paths.size() == 1);
    CHECK(in.paths[0].closed);
    for (const auto& q : in.paths[0].segments) CHECK(std::fabs(length(q.eval(0.5)) - 8) < 0.01);
}

TEST_CASE("the offset holds at huge and tiny scales") {
    CubicBezier c{{0, 0}, {2, 3}, {5, -1}, {7, 2}};
    for (double s : {1e-9, 1e-3, 1e3, 1e9}) {
        CubicBezier q = test::scaled_chain({c}, s)[0];
        for (double d : {0.5, -3.0, 40.0}) {
            CAPTURE(s);
            CAPTURE(d);
            std::vector<CubicBezier> out;
            double tol = 1e-3 * s;
            double reported = offset_cubic(q, d * s, tol, out);
            REQUIRE(finite(out));
            CHECK(reported <= tol);
            CHECK(error_of(q, d * s, out) <= tol);
        }
    }
}

TEST_CASE("loops are removed: what is left stays |D| away from the curve") {
    // A quarter turn of radius 1 between two straight legs, offset inwards by 3: the offset of
    // the turn runs backwards (radius 1 < 3) and the legs' offsets cross at (-2, 2).
    double k = 0.5522847498;
    std::vector<CubicBezier> u{CubicBezier::line({-10, -1}, {0, -1}), {{0, -1}, {k, -1}, {1, -k}, {1, 0}},
                               CubicBezier::line({1, 0}, {1, 10})};
    double d = 3, tol = 1e-3;
    auto min_distance_to_curve = [&](const std::vector<CubicBezier>& out) {
        double m = INFINITY;
        for (const auto& q : out)
            for (int j = 0; j <= 100; ++j) m = std::min(m, to_output(u, q.eval(j / 100.0)));
        return m;
    };
    OffsetResult kept = offset_chain(u, false, {d, tol, true});
    OffsetResult trimmed = offset_chain(u, false, {d, tol, false});
    REQUIRE(kept.paths.size() == 1);
    REQUIRE(trimmed.paths.size() == 1);
    CHECK(finite(trimmed.paths[0].segments));
    CHECK(min_distance_to_curve(kept.paths[0].segments) < d - 0.5);  // the loop comes close to the curve
    CHECK(min_distance_to_curve(trimmed.paths[0].segments) >= d - tol);
    // From the start's offset through the crossing to the end's, connected.
    const auto& t = trimmed.paths[0].segments;
    CHECK(distance(t.front().p0, Vec2{-10, 2}) < 1e-9);
    CHECK(distance(t.back().p3, Vec2{-2, 10}) < 1e-9);
    CHECK(t.size() == 2);
    if (t.size() == 2) CHECK(distance(t[0].p3, Vec2{-2, 2}) < 1e-6);
    for (std::size_t i = 1; i < t.size(); ++i) CHECK(t[i].p0 == t[i - 1].p3);
    // Outwards there is no loop: both agree.
    CHECK(offset_chain(u, false, {-d, tol, true}).paths[0].segments.size() ==
          offset_chain(u, false, {-d, tol, false}).paths[0].segments.size());
}

TEST_CASE("corners are joined by arcs of radius |D| (the exact parallel curve)") {
    std::vector<CubicBezier> l{CubicBezier::line({0, 0}, {10, 0}), CubicBezier::line({10, 0}, {10, 10})};
    OffsetResult r = offset_chain(l, false, {-2, 1e-4, false});  // right of travel: the outer side
    REQUIRE(r.paths.size() == 1);
    CHECK(r.max_error <= 1e-4);
    for (const auto& q : r.paths[0].segments)
        for (int j = 0; j <= 50; ++j) CHECK(std::fabs(to_output(l, q.eval(j / 50.0)) - 2) <= 1e-4);
}

TEST_CASE("stroke outlines are closed, connected and of the stroke's area") {
    std::vector<CubicBezier> line{CubicBezier::line({0, 0}, {10, 0})};
    StrokeOptions so;
    so.half_width = 1;
    so.tolerance = 1e-4;
    struct Expect {
        Cap cap;
        double area;
    };
    for (auto [cap, area] : {Expect{Cap::butt, 20}, Expect{Cap::square, 24}, Expect{Cap::round, 20 + kPi}}) {
        so.cap = cap;
        OffsetResult r = stroke_outline(line, false, so);
        REQUIRE(r.paths.size() == 1);
        check_closed_and_connected(r);
        CHECK(std::fabs(std::fabs(signed_area(r)) - area) < 1e-3);
    }
    // A closed circle of radius 10, width 2: two loops, opposite ways, the ring's area.
    std::vector<CubicBezier> circle = circle_of_radius_10();
    OffsetResult ring = stroke_outline(circle, true, so);
    REQUIRE(ring.paths.size() == 2);
    check_closed_and_connected(ring);
    CHECK(std::fabs(std::fabs(signed_area(ring)) - kPi * (121 - 81)) < 0.05);
    // A right-angle corner: miter adds the square corner, bevel half of it, round a quarter disc.
    std::vector<CubicBezier> corner{CubicBezier::line({0, 0}, {10, 0}), CubicBezier::line({10, 0}, {10, 10})};
    so.cap = Cap::butt;
    struct JoinArea {
        Join join;
        double extra;
    };
    for (auto [join, extra] : {JoinArea{Join::miter, 1}, JoinArea{Join::bevel, 0.5}, JoinArea{Join::round, kPi / 4}}) {
        so.join = join;
        OffsetResult r = stroke_outline(corner, false, so);
        check_closed_and_connected(r);
        // Two 10 × 2 rectangles plus the join. The inner side goes through the joint, so the
        // 1 × 1 square where the rectangles overlap has winding number 2 (nonzero paints it once,
        // the signed area counts it twice): 40 + join, not the painted 39 + join.
        CHECK(std::fabs(std::fabs(signed_area(r)) - (40 + extra)) < 1e-3);
    }
    // Miter limit: a 90° corner's miter ratio is √2; below that limit it is bevelled.
    so.join = Join::miter;
    so.miter_limit = 1.4;
    CHECK(std::fabs(std::fabs(signed_area(stroke_outline(corner, false, so))) - 40.5) < 1e-3);
}

TEST_CASE("dashes split the chain by arc length, across the seam of a closed chain") {
    std::vector<CubicBezier> line{CubicBezier::line({0, 0}, {10, 0})};
    double pattern[] = {2, 1};
    auto d = dash_chain(line, false, pattern);
    REQUIRE(d.size() == 4);
    double starts[] = {0, 3, 6, 9}, ends[] = {2, 5, 8, 10};
    for (int i = 0; i < 4; ++i) {
        CHECK(d[i].front().p0.x == doctest::Approx(starts[i]));
        CHECK(d[i].back().p3.x == doctest::Approx(ends[i]));
    }
    // An odd pattern is repeated: 3 → 3 on, 3 off.
    double odd[] = {3};
    CHECK(dash_chain(line, false, odd).size() == 2);
    // A closed square of side 10.25 with dashes 3,2: the dash that starts at 40 runs across the
    // seam (at 41) into the first one (0..3), making one open piece from (0, 1).
    double s = 10.25;
    std::vector<CubicBezier> sq{CubicBezier::line({0, 0}, {s, 0}), CubicBezier::line({s, 0}, {s, s}),
                                CubicBezier::line({s, s}, {0, s}), CubicBezier::line({0, s}, {0, 0})};
    double p32[] = {3, 2};
    auto ds = dash_chain(sq, true, p32);
    CHECK(ds.size() == 8);  // dashes at 0, 5, …, 35, and the one at 40 joined with the first
    CHECK(std::fabs(ds.front().front().p0.x) < 1e-9);
    CHECK(ds.front().front().p0.y == doctest::Approx(1));
    CHECK(ds.front().back().p3.x == doctest::Approx(3));
    CHECK(dash_chain(sq, false, p32).size() == 9);
}

TEST_CASE("loops of a closed offset, across the seam too, are removed and the rest kept") {
    // The closed Catmull-Rom loop of golden/inputs/catmull-closed.pts: tight at its five points,
    // so its inward offset by 25 makes a small swallowtail at each, one of them at the seam.
    std::vector<CubicBezier> c{{{0, 40}, {5, 21.666666666666668}, {40, 1.6666666666666667}, {60, 0}},
                               {{60, 0}, {80, -1.6666666666666667}, {113.33333333333333, 13.333333333333334}, {120, 30}},
                               {{120, 30}, {126.66666666666667, 46.666666666666664}, {115, 86.66666666666667}, {100, 100}},
                               {{100, 100}, {85, 113.33333333333333}, {46.666666666666664, 120}, {30, 110}},
                               {{30, 110}, {13.333333333333334, 100}, {-5, 58.333333333333336}, {0, 40}}};
    double d = 25, tol = 1e-2;
    OffsetResult kept = offset_chain(c, true, {d, tol, true});
    OffsetResult r = offset_chain(c, true, {d, tol, false});
    REQUIRE(r.paths.size() == 1);
    const auto& s = r.paths[0].segments;
    CHECK(r.paths[0].closed);
    CHECK(s.back().p3 == s.front().p0);
    for (std::size_t i = 1; i < s.size(); ++i) CHECK(s[i].p0 == s[i - 1].p3);
    Rect box;
    double m = INFINITY, mk = INFINITY;
    for (const auto& q : s)
        for (int j = 0; j <= 50; ++j) box.add(q.eval(j / 50.0)), m = std::min(m, to_output(c, q.eval(j / 50.0)));
    for (const auto& q : kept.paths[0].segments)
        for (int j = 0; j <= 50; ++j) mk = std::min(mk, to_output(c, q.eval(j / 50.0)));
    CHECK(mk < d - 10 * tol);    // the raw offset's loops come closer to the curve
    CHECK(m >= d - tol);         // what is left does not
    CHECK(box.width() > 50);     // and it is the inner loop, not a scrap of it
    CHECK(box.height() > 50);
}

namespace {

// The output sampled as a polyline (each cubic at 33 points).
std::vector<Vec2> polyline_of(const std::vector<CubicBezier>& out) {
    std::vector<Vec2> pts;
    for (const auto& q : out)
        for (int j = pts.empty() ? 0 : 1; j <= 32; ++j) pts.push_back(q.eval(j / 32.0));
    return pts;
}

// The points where the polyline crosses itself (segments not next to each other).
std::vector<Vec2> self_crossings_of(const std::vector<Vec2>& pts) {
    std::vector<Vec2> out;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
        for (std::size_t j = i + 2; j + 1 < pts.size(); ++j) {
            if (i == 0 && j + 2 == pts.size()) continue;  // a closed polyline's first and last meet
            Vec2 a = pts[i], b = pts[i + 1], c = pts[j], d = pts[j + 1];
            double den = cross(b - a, d - c);
            if (den == 0) continue;
            double s = cross(c - a, d - c) / den, t = cross(c - a, b - a) / den;
            if (s > 0 && s < 1 && t > 0 && t < 1) out.push_back(a + s * (b - a));
        }
    return out;
}

}  // namespace

TEST_CASE("a smooth tight turn: the swallowtail past its cusps is removed, the rest kept and joined") {
    // cli_offset's tight cubic: its curvature radius falls below 15 at the turn.
    std::vector<CubicBezier> c{{{0, 0}, {120, 0}, {-40, 60}, {80, 60}}};
    const double d = 15, tol = 0.01;
    REQUIRE(offset_cusps(c[0], d).size() == 2);
    OffsetResult kept = offset_chain(c, false, {d, tol, true});
    OffsetResult r = offset_chain(c, false, {d, tol, false});
    REQUIRE(r.paths.size() == 1);
    const auto& s = r.paths[0].segments;
    for (std::size_t i = 1; i < s.size(); ++i) CHECK(s[i].p0 == s[i - 1].p3);
    double m = INFINITY, mk = INFINITY;
    for (Vec2 p : polyline_of(s)) m = std::min(m, to_output(c, p));
    for (Vec2 p : polyline_of(kept.paths[0].segments)) mk = std::min(mk, to_output(c, p));
    CHECK(mk < d - 1);       // the raw offset's swallowtail comes close to the curve
    CHECK(m >= d - 2 * tol);  // what is left does not
    CHECK(self_crossings_of(polyline_of(s)).empty());
    // Both ends are the exact offset's ends.
    CHECK(distance(s.front().p0, Vec2{0, 15}) < 1e-9);
    CHECK(distance(s.back().p3, Vec2{80, 75}) < 1e-9);
}

TEST_CASE("a figure-eight keeps its own crossing and both lobes; only its corners' loops go") {
    // A bowtie of lines crossing at the origin, closed: the left lobe runs counter-clockwise
    // (its left offset is inside, with loops at its corners B and A), the right one clockwise
    // (offset outside, arcs at D and C). Under the old rule every crossing closed a loop, so the
    // crossing of the two diagonals' offsets near the origin made the whole left lobe a loop
    // holding reversed arcs, and it was removed.
    const Vec2 A{-40, -20}, B{-40, 20}, C{40, -20}, D{40, 20};
    std::vector<CubicBezier> bow{CubicBezier::line(A, D), CubicBezier::line(D, C), CubicBezier::line(C, B),
                                 CubicBezier::line(B, A)};
    const double d = 3, tol = 1e-3;
    OffsetResult r = offset_chain(bow, true, {d, tol, false});
    OffsetResult kept = offset_chain(bow, true, {d, tol, true});
    REQUIRE(r.paths.size() == 1);
    CHECK(r.paths[0].closed);
    const auto pts = polyline_of(r.paths[0].segments);
    auto nearest = [&](Vec2 q) {
        double best = INFINITY;
        for (Vec2 p : pts) best = std::min(best, distance(p, q));
        return best;
    };
    // Both lobes are there: the left one's inner offset of B→A (x = −37), the right one's outer
    // offset of D→C (x = 43), with the arcs of radius 3 round D and C.
    CHECK(nearest({-37, 0}) < 0.3);
    CHECK(nearest({43, 0}) < 0.3);
    CHECK(nearest(D + Vec2{3 / std::sqrt(2.0), 3 / std::sqrt(2.0)}) < 0.3);
    // The figure's own crossing is kept: the offset crosses itself near the origin.
    auto xs = self_crossings_of(pts);
    REQUIRE(!xs.empty());
    for (Vec2 x : xs) CHECK(distance(x, Vec2{0, 0}) < 4 * d);
    // The corners' loops are gone: away from the origin nothing comes closer than D to the
    // figure, as the raw offset's loops at B and A do.
    double m = INFINITY, mk = INFINITY;
    for (Vec2 p : pts)
        if (distance(p, Vec2{0, 0}) > 4 * d) m = std::min(m, to_output(bow, p));
    for (Vec2 p : polyline_of(kept.paths[0].segments))
        if (distance(p, Vec2{0, 0}) > 4 * d) mk = std::min(mk, to_output(bow, p));
    CHECK(mk < d - 1);
    CHECK(m >= d - 2 * tol);
    // The other side: the right lobe inside, the left outside; the same holds.
    OffsetResult l = offset_chain(bow, true, {-d, tol, false});
    REQUIRE(l.paths.size() == 1);
    const auto lp = polyline_of(l.paths[0].segments);
    auto lnear = [&](Vec2 q) {
        double best = INFINITY;
        for (Vec2 p : lp) best = std::min(best, distance(p, q));
        return best;
    };
    CHECK(lnear({37, 0}) < 0.3);
    CHECK(lnear({-43, 0}) < 0.3);
    CHECK(!self_crossings_of(lp).empty());
}
