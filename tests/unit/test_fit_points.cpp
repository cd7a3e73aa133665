// fit_points: the Hausdorff guarantee on random and adversarial data, measured
// independently of the fit's own certificate; corners, seams, continuity.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>

#include <cmath>
#include <numbers>
#include <vector>

#include <splice/analysis.hpp>
#include <splice/distance.hpp>
#include <splice/fit_points.hpp>

#include "support.hpp"

using namespace splice;

namespace {

constexpr double kPi = std::numbers::pi;

// Every point within tol of the curve (nearest point over all segments) and
// every point of the curve within tol of the polyline (distance.hpp's
// directed distance, and 33 samples a segment against every edge).
void check_guarantee(const std::vector<Vec2>& pts, const FitData& f, double tol, bool closed) {
    REQUIRE(f.met);
    REQUIRE(!f.segments.empty());
    const double slack = tol * (1 + 1e-9);
    double worst_points = 0;
    for (Vec2 p : pts) {
        double best = HUGE_VAL;
        for (const auto& c : f.segments) best = std::min(best, nearest_point(c, p).distance);
        worst_points = std::max(worst_points, best);
    }
    CHECK(worst_points <= slack);
    std::vector<CubicBezier> poly;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) poly.push_back(CubicBezier::line(pts[i], pts[i + 1]));
    if (closed && pts.size() > 2) poly.push_back(CubicBezier::line(pts.back(), pts.front()));
    if (poly.empty()) poly.push_back(CubicBezier::line(pts[0], pts[0]));
    CHECK(directed_distance(f.segments, poly).distance <= slack);
    double worst_curve = 0;
    for (const auto& c : f.segments)
        for (int k = 0; k <= 32; ++k) {
            Vec2 x = c.eval(k / 32.0);
            double best = HUGE_VAL;
            for (const auto& e : poly) best = std::min(best, distance_to_segment(x, e.p0, e.p3));
            worst_curve = std::max(worst_curve, best);
        }
    CHECK(worst_curve <= slack);
    // The reported error is a measure, not above the tolerance.
    CHECK(f.max_error <= slack);
    // Joints shared exactly; the seam closes exactly.
    for (std::size_t i = 1; i < f.segments.size(); ++i) CHECK(f.segments[i - 1].p3 == f.segments[i].p0);
    if (f.closed) CHECK(f.segments.back().p3 == f.segments.front().p0);
    // Each segment's sources: input points in order, together all of them, and
    // the segment within tol of the polyline through its own (what fit of an
    // SVG path measures each segment against).
    REQUIRE(f.sources.size() == f.segments.size());
    std::vector<bool> covered(pts.size(), false);
    for (std::size_t i = 0; i < f.segments.size(); ++i) {
        const auto [first, count] = f.sources[i];
        CAPTURE(i);
        CAPTURE(first);
        CAPTURE(count);
        REQUIRE(first < pts.size());
        REQUIRE(count >= 1);
        REQUIRE(count <= pts.size() + 1);
        if (!f.closed) REQUIRE(first + count <= pts.size());
        std::vector<CubicBezier> own;
        for (std::size_t k = 0; k < count; ++k) {
            covered[(first + k) % pts.size()] = true;
            if (k + 1 < count) own.push_back(CubicBezier::line(pts[(first + k) % pts.size()], pts[(first + k + 1) % pts.size()]));
        }
        if (own.empty()) own.push_back(CubicBezier::line(pts[first], pts[first]));
        CHECK(directed_distance(std::span(&f.segments[i], 1), own).distance <= slack);
    }
    CHECK(std::count(covered.begin(), covered.end(), false) == 0);
}

FitData fit(const std::vector<Vec2>& pts, double tol, FitContinuity k = FitContinuity::g1, bool closed = false,
            double corner = 60) {
    FitDataOptions o;
    o.tolerance = tol;
    o.continuity = k;
    o.closed = closed;
    o.corner_degrees = corner;
    REQUIRE(!check_fit_input(pts, o));
    return fit_points(pts, o);
}

std::vector<Vec2> circle(int n, double r, Vec2 c = {0, 0}, double noise = 0) {
    std::vector<Vec2> p;
    for (int i = 0; i < n; ++i) {
        double a = 2 * kPi * i / n;
        p.push_back({c.x + r * std::cos(a) + noise * test::uniform(-1, 1), c.y + r * std::sin(a) + noise * test::uniform(-1, 1)});
    }
    return p;
}

std::vector<Vec2> walk(int n, double step) {
    std::vector<Vec2> p{{0, 0}};
    double a = test::uniform(0, 2 * kPi), w = 0;
    for (int i = 1; i < n; ++i) {
        w = 0.8 * w + 0.1 * test::uniform(-1, 1);
        a += w;
        p.push_back(p.back() + Vec2{step * std::cos(a), step * std::sin(a)});
    }
    return p;
}

// Smooth joints (all but the corners) meet `c`.
void check_continuity(const FitData& f, Continuity c) {
    auto joints = classify_joints(f.segments, f.closed, ContinuityTolerance{1e-9, 1e-7, 1e-7, 1e-6});
    for (const auto& j : joints) {
        bool corner = std::find(f.corners.begin(), f.corners.end(), j.next) != f.corners.end();
        if (corner) continue;
        INFO("joint " << j.index << " → " << j.next << ": " << j.joint.label() << ", angle " << j.joint.angle);
        CHECK(meets(j.joint, c));
    }
}

// C2 in the spline's parameter: with h the knot span of each segment,
// a'(1)/h_a = b'(0)/h_b and a''(1)/h_a² = b''(0)/h_b² (corners, triple knots, skipped).
void check_c2_in_knots(const FitData& f) {
    if (f.knots.empty()) return check_continuity(f, Continuity::C2);
    std::vector<double> h;
    for (std::size_t i = 3; i + 4 < f.knots.size(); ++i)
        if (f.knots[i + 1] > f.knots[i]) h.push_back(f.knots[i + 1] - f.knots[i]);
    REQUIRE(h.size() == f.segments.size());
    for (std::size_t i = 1; i < f.segments.size(); ++i) {
        if (std::find(f.corners.begin(), f.corners.end(), i) != f.corners.end()) continue;
        const auto &a = f.segments[i - 1], &b = f.segments[i];
        Vec2 d1 = a.derivative(1) / h[i - 1] - b.derivative(0) / h[i];
        Vec2 d2 = a.second_derivative(1) / (h[i - 1] * h[i - 1]) - b.second_derivative(0) / (h[i] * h[i]);
        double s1 = length(a.derivative(1) / h[i - 1]), s2 = length(a.second_derivative(1) / (h[i - 1] * h[i - 1]));
        INFO("joint " << i);
        CHECK(length(d1) <= 1e-7 * std::max(s1, 1e-300));
        CHECK(length(d2) <= 1e-6 * std::max({s2, s1, 1e-300}));
    }
}

}  // namespace

TEST_CASE("random smooth walks: the guarantee for every continuity") {
    for (int trial = 0; trial < 6; ++trial) {
        auto pts = walk(300, 1.0);
        for (double tol : {0.05, 0.5}) {
            for (auto k : {FitContinuity::g1, FitContinuity::c1, FitContinuity::c2}) {
                INFO("trial " << trial << " tol " << tol << " continuity " << static_cast<int>(k));
                auto f = fit(pts, tol, k);
                check_guarantee(pts, f, tol, false);
                if (k == FitContinuity::c2) check_c2_in_knots(f);
                else check_continuity(f, k == FitContinuity::g1 ? Continuity::G1 : Continuity::C2);
            }
        }
    }
}

TEST_CASE("a circle: closed, few segments, a smooth seam") {
    auto pts = circle(400, 100);
    auto f = fit(pts, 0.1, FitContinuity::g1, true);
    check_guarantee(pts, f, 0.1, true);
    CHECK(f.closed);
    CHECK(f.corners.empty());
    CHECK(f.segments.size() <= 6);
    check_continuity(f, Continuity::G1);
    auto seam = classify_joint(f.segments.back(), f.segments.front(), ContinuityTolerance{1e-9, 1e-7, 1e-7, 1e-6});
    CHECK(seam.g1);
    for (auto k : {FitContinuity::c1, FitContinuity::c2}) {
        auto g = fit(pts, 0.1, k, true);
        check_guarantee(pts, g, 0.1, true);
        check_continuity(g, Continuity::C2);  // closed: uniform knots, C2 as segments either way
    }
}

TEST_CASE("noisy data: the guarantee holds and noise below the tolerance makes no corner") {
    auto pts = circle(500, 50, {3, 4}, 0.05);
    auto f = fit(pts, 0.2, FitContinuity::g1, true);
    check_guarantee(pts, f, 0.2, true);
    CHECK(f.corners.empty());
    auto wave = walk(400, 0.5);
    for (auto& p : wave) p += Vec2{test::uniform(-0.3, 0.3), test::uniform(-0.3, 0.3)};
    for (double tol : {0.1, 0.4, 1.0}) check_guarantee(wave, fit(wave, tol), tol, false);
}

TEST_CASE("dense noisy samples (spacing about the noise, noise a quarter of the tolerance) make no corner") {
    // A spiral of radius 1 to 4: 200 samples over two turns, Gaussian noise sigma = 0.02, tolerance 0.08.
    // Measured over one window, a displaced sample turns past 60 degrees; over two it does not.
    std::normal_distribution<double> noise(0, 0.02);
    std::vector<Vec2> pts;
    for (int i = 0; i < 200; ++i) {
        double t = i / 199.0 * 4 * std::numbers::pi, r = 1 + 0.25 * t;
        pts.push_back(Vec2{r * std::cos(t) + noise(test::rng()), r * std::sin(t) + noise(test::rng())});
    }
    auto f = fit(pts, 0.08);
    check_guarantee(pts, f, 0.08, false);
    CHECK(f.corners.empty());
}

TEST_CASE("a spiral and a loop (self-intersecting) fit within the tolerance") {
    std::vector<Vec2> spiral, loop;
    for (int i = 0; i < 1000; ++i) {
        double t = 6 * kPi * i / 1000;
        spiral.push_back({t * std::cos(t), t * std::sin(t)});
    }
    for (int i = 0; i < 600; ++i) {  // a lemniscate: crosses itself at the origin
        double t = 2 * kPi * i / 600, s = std::sin(t), c = std::cos(t);
        loop.push_back({10 * c / (1 + s * s), 10 * s * c / (1 + s * s)});
    }
    for (double tol : {0.01, 0.1}) {
        check_guarantee(spiral, fit(spiral, tol), tol, false);
        check_guarantee(loop, fit(loop, tol, FitContinuity::g1, true), tol, true);
    }
}

TEST_CASE("corners: a square's corners stay corners, --corner 180 smooths them") {
    std::vector<Vec2> sq;
    const Vec2 corners[4] = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    for (int e = 0; e < 4; ++e)
        for (int i = 0; i < 20; ++i) sq.push_back(lerp(corners[e], corners[(e + 1) % 4], i / 20.0));
    auto f = fit(sq, 0.05, FitContinuity::g1, true);
    check_guarantee(sq, f, 0.05, true);
    CHECK(f.segments.size() == 4);
    CHECK(f.corners.size() == 4);
    for (const auto& j : classify_joints(f.segments, true)) CHECK(j.joint.angle == doctest::Approx(kPi / 2).epsilon(1e-9));
    // A cusp (a turn of 180°) is a corner too: there and back.
    std::vector<Vec2> cusp;
    for (int i = 0; i <= 20; ++i) cusp.push_back({i * 0.5, 0.1 * std::sin(i * 0.3)});
    for (int i = 19; i >= 0; --i) cusp.push_back({i * 0.5, 1 + 0.1 * std::sin(i * 0.3)});
    cusp[21].y = 0.05;  // the turn happens over a short stretch
    auto c = fit(cusp, 0.02);
    check_guarantee(cusp, c, 0.02, false);
    // A 170° turn kept as a corner only below --corner 170.
    std::vector<Vec2> vee;
    for (int i = 0; i <= 50; ++i) vee.push_back({i * 0.2, 0});
    for (int i = 1; i <= 50; ++i) vee.push_back({10 - i * 0.2 * std::cos(10 * kPi / 180), i * 0.2 * std::sin(10 * kPi / 180)});
    CHECK(fit(vee, 0.01).corners.size() == 1);
    auto smooth = fit(vee, 0.01, FitContinuity::g1, false, 180);
    CHECK(smooth.corners.empty());
    check_guarantee(vee, smooth, 0.01, false);
    check_continuity(smooth, Continuity::G1);
}

TEST_CASE("degenerate inputs: one point, two points, repeated and collinear points") {
    auto one = fit({{3, 4}}, 0.1);
    REQUIRE(one.segments.size() == 1);
    CHECK(one.segments[0].p0 == Vec2{3, 4});
    CHECK(one.segments[0].p3 == Vec2{3, 4});
    std::vector<Vec2> two{{0, 0}, {5, 5}};
    auto t = fit(two, 0.1);
    check_guarantee(two, t, 0.1, false);
    CHECK(t.segments.size() == 1);
    std::vector<Vec2> same(50, Vec2{1, 1});
    auto s = fit(same, 0.1, FitContinuity::g1, true);
    REQUIRE(s.segments.size() == 1);
    CHECK(s.segments[0].p0 == Vec2{1, 1});
    std::vector<Vec2> rep;
    for (int i = 0; i < 30; ++i) rep.insert(rep.end(), 3, Vec2{static_cast<double>(i), std::sin(i * 0.2)});
    for (auto k : {FitContinuity::g1, FitContinuity::c1, FitContinuity::c2}) {
        INFO("repeated, continuity " << static_cast<int>(k));
        check_guarantee(rep, fit(rep, 0.01, k), 0.01, false);
    }
    std::vector<Vec2> line;
    for (int i = 0; i < 100; ++i) line.push_back({i * 0.37, i * 0.74});
    auto l = fit(line, 1e-6);
    check_guarantee(line, l, 1e-6, false);
    CHECK(l.segments.size() == 1);
    // Collinear but going back and forth along the line.
    std::vector<Vec2> back{{0, 0}, {1, 0}, {2, 0}, {1, 0}, {0.5, 0}, {3, 0}};
    for (auto k : {FitContinuity::g1, FitContinuity::c1, FitContinuity::c2}) {
        INFO("back and forth, continuity " << static_cast<int>(k));
        check_guarantee(back, fit(back, 0.01, k), 0.01, false);
    }
}

TEST_CASE("huge and tiny scales: the same fit, scaled") {
    auto base = walk(200, 1.0);
    auto f0 = fit(base, 0.1);
    for (double s : {1e12, 1e-12, 1e300, 1e-300}) {
        std::vector<Vec2> pts;
        for (Vec2 p : base) pts.push_back(s * p);
        auto f = fit(pts, 0.1 * s);
        INFO("scale " << s);
        check_guarantee(pts, f, 0.1 * s, false);
        CHECK(f.segments.size() == doctest::Approx(static_cast<double>(f0.segments.size())).epsilon(0.2));
    }
}

TEST_CASE("non-finite points and tolerances are refused, located") {
    FitDataOptions o;
    o.tolerance = 0.1;
    std::vector<Vec2> p{{0, 0}, {1, std::nan("")}, {2, 0}};
    auto d = check_fit_input(p, o);
    REQUIRE(d);
    CHECK(d->field == "point");
    CHECK(d->index == 1);
    p[1] = {HUGE_VAL, 0};
    CHECK(check_fit_input(p, o)->index == 1);
    const std::vector<Vec2> origin{{0, 0}};
    o.tolerance = 0;
    CHECK(check_fit_input(origin, o)->field == "tolerance");
    o.tolerance = std::nan("");
    CHECK(check_fit_input(origin, o)->field == "tolerance");
    o.tolerance = 1;
    CHECK(check_fit_input(std::vector<Vec2>{}, o));
}

TEST_CASE("C2 spline form: the control points and knots give the same pieces") {
    auto pts = walk(200, 1.0);
    auto f = fit(pts, 0.2, FitContinuity::c2);
    REQUIRE(!f.control.empty());
    CHECK(f.knots.size() == f.control.size() + 4);
    CHECK(f.control.front() == pts.front());
    CHECK(f.control.back() == pts.back());
    auto g = fit(circle(100, 10), 0.05, FitContinuity::c2, true);
    CHECK(g.knots.empty());  // closed: uniform periodic
    CHECK(g.control.size() == g.segments.size());
}

TEST_CASE("measure_fit agrees with the fit's own measure") {
    auto pts = walk(300, 1.0);
    auto f = fit(pts, 0.3);
    auto e = measure_fit(f.segments, pts, false);
    CHECK(e.worst() <= 0.3 * (1 + 1e-9));
    CHECK(e.worst() == doctest::Approx(f.max_error).epsilon(0.05));
}

TEST_CASE("fit_points reports its progress: done ≤ total, never back, ending at total (n points; 2n for c2)") {
    const auto pts = walk(3000, 0.5);
    for (FitContinuity k : {FitContinuity::g1, FitContinuity::c2}) {
        CAPTURE(static_cast<int>(k));
        FitDataOptions o;
        o.tolerance = 0.05;
        o.continuity = k;
        std::vector<std::pair<std::size_t, std::size_t>> seen;
        FitData f = fit_points(pts, o, [&](std::size_t done, std::size_t total) { seen.emplace_back(done, total); });
        REQUIRE(f.met);
        REQUIRE(seen.size() >= 3);  // reported along the way, not only at the end
        const std::size_t total = pts.size() * (k == FitContinuity::g1 ? 1 : 2);
        for (std::size_t i = 0; i < seen.size(); ++i) {
            CHECK(seen[i].second == total);
            CHECK(seen[i].first <= seen[i].second);
            if (i > 0) CHECK(seen[i].first >= seen[i - 1].first);
        }
        CHECK(seen.back().first == total);
        // The same fit as without a callback.
        FitData plain = fit_points(pts, o);
        CHECK(plain.segments.size() == f.segments.size());
    }
}
