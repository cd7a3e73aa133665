// Arc length, sampling, curvature, continuity and θ(t) against closed forms.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include <splice/analysis.hpp>
#include <splice/bezier.hpp>

#include "support.hpp"

using namespace splice;

namespace {

// The parabola y = x² over [x0, x1] as a quadratic Bézier (exactly), elevated to a cubic.
CubicBezier parabola(double x0, double x1) {
    Vec2 a{x0, x0 * x0}, b{x1, x1 * x1};
    Vec2 m{0.5 * (x0 + x1), x0 * x1};  // intersection of the end tangents
    return Bezier{{a, m, b}}.to_cubic();
}

// ∫ √(1 + 4x²) dx = x/2 √(1+4x²) + asinh(2x)/4.
double parabola_length(double x0, double x1) {
    auto F = [](double x) { return 0.5 * x * std::sqrt(1 + 4 * x * x) + 0.25 * std::asinh(2 * x); };
    return F(x1) - F(x0);
}

// A circle of radius r from n cubics with the standard k = 4/3 tan(θ/4) handles.
std::vector<CubicBezier> circle(double r, int n, Vec2 c = {0, 0}) {
    std::vector<CubicBezier> out;
    double th = 2 * M_PI / n, k = 4.0 / 3.0 * std::tan(th / 4);
    for (int i = 0; i < n; ++i) {
        double a0 = i * th, a1 = (i + 1) * th;
        Vec2 p0 = c + r * Vec2{std::cos(a0), std::sin(a0)}, p3 = c + r * Vec2{std::cos(a1), std::sin(a1)};
        if (i == n - 1) p3 = out.front().p0;
        Vec2 t0{-std::sin(a0), std::cos(a0)}, t1{-std::sin(a1), std::cos(a1)};
        out.push_back({p0, p0 + r * k * t0, p3 - r * k * t1, p3});
    }
    return out;
}

}  // namespace

TEST_CASE("arc length of straight lines as cubics is the distance") {
    for (int i = 0; i < 50; ++i) {
        Vec2 a{test::uniform(-100, 100), test::uniform(-100, 100)}, b{test::uniform(-100, 100), test::uniform(-100, 100)};
        // Uniform speed (controls at 1/3, 2/3) and a non-uniform one (controls at 0.1, 0.95) trace the same segment.
        CubicBezier even = CubicBezier::line(a, b);
        CubicBezier uneven{a, lerp(a, b, 0.1), lerp(a, b, 0.95), b};
        double d = distance(a, b);
        CHECK(std::fabs(arc_length(even) - d) <= 1e-13 * d);
        CHECK(std::fabs(arc_length(uneven) - d) <= 1e-12 * d);
    }
}

TEST_CASE("arc length of parabola pieces matches the closed form to 1e-12") {
    const double ranges[][2] = {{0, 1}, {-1, 1}, {0.25, 3}, {-2, 0.5}, {-10, 10}, {1e-3, 2e-3}};
    for (auto& r : ranges) {
        CubicBezier c = parabola(r[0], r[1]);
        double exact = parabola_length(r[0], r[1]);
        CAPTURE(r[0]);
        CAPTURE(r[1]);
        CHECK(std::fabs(arc_length(c) - exact) <= 1e-12 * exact);
        // A sub-range [u0, u1] maps to x linearly on a quadratic: x = x0 + u (x1 - x0).
        double xm = r[0] + 0.3 * (r[1] - r[0]), xn = r[0] + 0.8 * (r[1] - r[0]);
        double part = parabola_length(xm, xn);
        CHECK(std::fabs(arc_length(c, 0.3, 0.8) - part) <= 1e-12 * part);
    }
}

TEST_CASE("arc length of random smooth cubics against a composite reference, 1e-12 relative") {
    // Reference: 4000 pieces × 8-point Gauss–Legendre in long double, each piece tiny next to the
    // scale of the speed's variation (no cusp: the control polygon is kept convex-ish and regular).
    const long double x8[4] = {0.1834346424956498049394761423601839806668L, 0.5255324099163289858177390491892463490420L,
                               0.7966664774136267395915539364758304368372L, 0.9602898564975362316835608685694729904282L};
    const long double w8[4] = {0.3626837833783619829651504492771956121941L, 0.3137066458778872873379622019866013132603L,
                               0.2223810344533744705443559944262408844301L, 0.1012285362903762591525313543099621901154L};
    for (int trial = 0; trial < 20; ++trial) {
        Vec2 p0{0, 0}, p1{test::uniform(1, 3), test::uniform(-1, 1)}, p2{test::uniform(4, 6), test::uniform(-2, 2)},
            p3{test::uniform(7, 9), test::uniform(-1, 1)};
        CubicBezier c{p0, p1, p2, p3};
        long double ref = 0;
        const int pieces = 4000;
        for (int k = 0; k < pieces; ++k) {
            long double a = static_cast<long double>(k) / pieces, h = 1.0L / pieces, m = a + h / 2;
            for (int i = 0; i < 4; ++i)
                for (int sgn : {-1, 1}) {
                    long double u = m + sgn * x8[i] * h / 2, s = 1 - u;
                    long double dx = 3 * (s * s * (p1.x - p0.x) + 2 * u * s * (p2.x - p1.x) + u * u * (p3.x - p2.x));
                    long double dy = 3 * (s * s * (p1.y - p0.y) + 2 * u * s * (p2.y - p1.y) + u * u * (p3.y - p2.y));
                    ref += w8[i] * h / 2 * std::sqrt(dx * dx + dy * dy);
                }
        }
        CAPTURE(trial);
        CHECK(std::fabs(static_cast<long double>(arc_length(c)) - ref) <= 1e-12L * ref);
    }
}

TEST_CASE("the notes' C1 pieces ((1-u)², 0) and (0, u²) have length 1") {
    // ((1-u)², 0): V0 = (1,0), V1 = (1/3,0)·… written as the exact quadratic (1,0),(0,0),(0,0) elevated.
    CubicBezier v = Bezier{{{1, 0}, {0, 0}, {0, 0}}}.to_cubic();
    CubicBezier w = Bezier{{{0, 0}, {0, 0}, {0, 1}}}.to_cubic();
    CHECK(std::fabs(arc_length(v) - 1) <= 1e-12);  // speed vanishes at u = 1: the adaptive rule still converges
    CHECK(std::fabs(arc_length(w) - 1) <= 1e-12);
    Joint j = classify_joint(v, w);
    CHECK(j.c0);
    CHECK(j.c1);       // both derivatives are zero at the joint
    CHECK_FALSE(j.g1); // but the direction of motion turns by 90°
}

TEST_CASE("a circle from many cubics: length 2πr within the construction's error") {
    const double r = 10;
    for (int n : {4, 8, 16, 64}) {
        auto c = circle(r, n);
        ArcLengthTable t(c);
        // The standard construction's radial error is ≈ r·(θ/4)^6·(4/27)·…; its length error is of the same
        // order: bound it by the measured maximum radial deviation (both signs) times 2π.
        double dev = 0;
        for (const auto& s : c)
            for (int i = 0; i <= 100; ++i) dev = std::max(dev, std::fabs(length(s.eval(i / 100.0)) - r));
        CAPTURE(n);
        CHECK(std::fabs(t.total() - 2 * M_PI * r) <= 2 * M_PI * dev + 1e-12 * r);
        if (n == 4) CHECK(dev / r < 3e-4);  // the notes: 4 cubics within 0.02 % of a circle (0.027 % here)
    }
}

TEST_CASE("curvature of a circle approximation is 1/r") {
    const double r = 25;
    auto c = circle(r, 64, {3, -4});
    double worst = 0;
    for (const auto& s : c)
        for (int i = 0; i <= 20; ++i) worst = std::max(worst, std::fabs(curvature(s, i / 20.0) * r - 1));
    CHECK(worst < 1e-6);
    // Counter-clockwise: positive (turning left). Reversed: negative.
    CubicBezier rev{c[0].p3, c[0].p2, c[0].p1, c[0].p0};
    CHECK(curvature(c[0], 0.5) > 0);
    CHECK(curvature(rev, 0.5) < 0);
    CurvatureExtreme m = max_curvature(c);
    CHECK(std::fabs(std::fabs(m.kappa) * r - 1) < 1e-6);
}

TEST_CASE("inverse arc length and equal spacing to 1e-9 relative") {
    auto c = circle(7, 5);
    c.push_back({c.back().p3, {20, 5}, {-3, 40}, {30, 30}});
    c.push_back(parabola(-2, 3));
    c.back() = {c[c.size() - 2].p3, c.back().p1, c.back().p2, c.back().p3};
    ArcLengthTable table(c);
    SampleSpec spec;
    spec.by = SampleBy::arclength;
    spec.count = 101;
    SampleValues v = sample_values(spec, table.total());
    REQUIRE_FALSE(v.problem);
    auto samples = sample_chain(c, spec, v.values, table);
    REQUIRE(samples.size() == 101);
    double step = table.total() / 100;
    double worst = 0;
    for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
        // Measure the spacing independently: arc length between the two positions, from scratch.
        const Sample &a = samples[i], &b = samples[i + 1];
        double len;
        if (a.pos.segment == b.pos.segment) len = arc_length(c[a.pos.segment], a.pos.u, b.pos.u);
        else {
            len = arc_length(c[a.pos.segment], a.pos.u, 1) + arc_length(c[b.pos.segment], 0, b.pos.u);
            for (std::size_t k = a.pos.segment + 1; k < b.pos.segment; ++k) len += arc_length(c[k]);
        }
        worst = std::max(worst, std::fabs(len - step) / step);
    }
    CHECK(worst <= 1e-9);
    CHECK(samples.front().point == c.front().p0);
    CHECK(samples.back().point == c.back().p3);
}

TEST_CASE("parameter sampling: segment k covers [k/S, (k+1)/S]") {
    ChainPosition p = at_parameter(4, 0.375);
    CHECK(p.segment == 1);
    CHECK(p.u == doctest::Approx(0.5));
    CHECK(at_parameter(4, 1).segment == 3);
    CHECK(at_parameter(4, 1).u == 1);
    SampleSpec spec;
    spec.step = 0.25;
    SampleValues v = sample_values(spec, 10);
    CHECK(v.values == std::vector<double>{0, 0.25, 0.5, 0.75, 1});
    spec = {};
    spec.at = {0.5, 2};
    v = sample_values(spec, 10);
    REQUIRE(v.problem);
    CHECK(v.problem->index == 1);
    spec = {};
    spec.count = 1;
    CHECK(sample_values(spec, 1).problem);
}

TEST_CASE("continuity classes on constructed joints") {
    CubicBezier a{{0, 0}, {1, 0}, {2, 1}, {3, 1}};
    Vec2 d1 = a.derivative(1), d2 = a.second_derivative(1);
    // b(0) = a(1); b'(0) = 3(W1 - W0); b''(0) = 6(W0 - 2W1 + W2).
    auto make = [&](Vec2 db, Vec2 ddb, Vec2 end) {
        Vec2 w0 = a.p3, w1 = w0 + db / 3.0;
        Vec2 w2 = ddb / 6.0 - w0 + 2.0 * w1;
        return CubicBezier{w0, w1, w2, end};
    };
    Vec2 end{6, -1};

    SUBCASE("C0 only: a corner") {
        Joint j = classify_joint(a, make({1, 2}, {0, 0}, end));
        CHECK(j.label() == "C0");
        CHECK(j.angle > 0.1);
    }
    SUBCASE("G1 but not C1: same direction, twice the speed") {
        Joint j = classify_joint(a, make(2.0 * d1, d2, end));
        CHECK(j.label() == "G1");
        CHECK(j.g1);
        CHECK_FALSE(j.c1);
    }
    SUBCASE("C1 but not G2") {
        Joint j = classify_joint(a, make(d1, d2 + Vec2{0, 5}, end));
        CHECK(j.label() == "C1");
    }
    SUBCASE("C2") {
        Joint j = classify_joint(a, make(d1, d2, end));
        CHECK(j.label() == "C2");
        CHECK(j.g2);
    }
    SUBCASE("G2 but not C2: second derivative changed along the tangent") {
        // κ = d1 × d2 / |d1|³ is unchanged when d2 gains a multiple of d1.
        Joint j = classify_joint(a, make(d1, d2 + 0.7 * d1, end));
        CHECK(j.label() == "C1 G2");
        CHECK_FALSE(j.c2);
        CHECK(j.g2);
    }
    SUBCASE("G2, neither C1 nor C2: speed doubled, curvature kept") {
        // b' = 2 d1, b'' = 4 d2 keeps κ: (2d1 × 4d2)/(8|d1|³).
        Joint j = classify_joint(a, make(2.0 * d1, 4.0 * d2, end));
        CHECK(j.label() == "G2");
        CHECK(std::fabs(j.kappa_a - j.kappa_b) < 1e-12);
    }
    SUBCASE("a gap is not a joint") {
        CubicBezier b = make(d1, d2, end);
        b.p0 = b.p0 + Vec2{0, 1e-3};
        CHECK(classify_joint(a, b).label() == "none");
    }
}

TEST_CASE("θ(t): values at known times") {
    // θ = x² on a parabola piece: t = x, θ(t) = t².
    std::vector<CubicBezier> c{parabola(0, 1), parabola(1, 2)};
    FunctionCheck f = check_function_of_x(c);
    REQUIRE(f.is_function);
    CHECK(f.direction == 1);
    std::vector<double> ts{0, 0.25, 0.5, 1, 1.5, 2};
    ThetaValues v = solve_theta(c, f, ts);
    REQUIRE_FALSE(v.problem);
    for (std::size_t i = 0; i < ts.size(); ++i) CHECK(std::fabs(v.samples[i].theta - ts[i] * ts[i]) < 1e-12);
    // Out of range names the value.
    std::vector<double> bad{1, 2.5};
    ThetaValues w = solve_theta(c, f, bad);
    REQUIRE(w.problem);
    CHECK(w.problem->index == 1);
    // Decreasing x is a function too.
    std::vector<CubicBezier> back{{{3, 0}, {2, 1}, {1, 1}, {0, 2}}};
    FunctionCheck g = check_function_of_x(back);
    CHECK(g.is_function);
    CHECK(g.direction == -1);
    std::vector<double> mid{1.5};
    CHECK(solve_theta(back, g, mid).samples[0].theta == doctest::Approx(back[0].eval(0.5).y));
}

TEST_CASE("θ(t): a curve that turns back in x is not a function, named by its first such segment") {
    std::vector<CubicBezier> c{
        CubicBezier::line({0, 0}, {1, 1}),
        {{1, 1}, {2, 2}, {3, 2}, {4, 1}},         // x increasing
        {{4, 1}, {6, 0}, {3, -1}, {5, -2}},       // x goes 4 → 6-ish → back toward 3 → 5: turns back
        {{5, -2}, {4, -3}, {3, -3}, {2, -4}},     // decreasing too, but later
        CubicBezier::line({2, -4}, {9, 0}),
    };
    FunctionCheck f = check_function_of_x(c);
    CHECK_FALSE(f.is_function);
    CHECK(f.segment == 2);
    CHECK(f.u > 0);
    CHECK(f.u < 1);
    CHECK(c[2].derivative(f.u + 1e-6).x < 0);  // dx/du has just turned negative
    CHECK(f.reason.find("segment 3") != std::string::npos);
}

namespace {

CubicBezier times(const CubicBezier& c, double s) { return {s * c.p0, s * c.p1, s * c.p2, s * c.p3}; }
CubicBezier times_pow2(const CubicBezier& c, int k) {
    auto f = [k](Vec2 p) { return Vec2{std::ldexp(p.x, k), std::ldexp(p.y, k)}; };
    return {f(c.p0), f(c.p1), f(c.p2), f(c.p3)};
}

}  // namespace

// Regression, review 2026-12-12 finding 1: `splice info` on the points
// "1e154 1e154 / -1e154 2e154 / 1e154 -1e154 / 3e154 1e154" never finished:
// |Q'|² overflowed, the quadrature got NaN and recursed ~2^50 times. At 1e-160
// the squares underflowed (wrong lengths, or the same hang with tolerance 0).
TEST_CASE("arc length, its inverse, speed and curvature are homogeneous at every scale") {
    const CubicBezier unit{{1, 1}, {-1, 2}, {1, -1}, {3, 1}};
    const double len = arc_length(unit), u_third = inverse_arc_length(unit, len / 3, len);
    const double kappa = curvature(unit, 0.3), v = speed(unit, 0.3);
    const CurvatureExtreme kmax = max_curvature(std::vector<CubicBezier>{unit});
    for (double s : {1e-300, 1e-200, 1e-170, 1e-160, 1e-100, 1e100, 1e154, 1e160, 1e200, 1e300}) {
        CAPTURE(s);
        const CubicBezier c = times(unit, s);
        double l = arc_length(c);
        CHECK(std::fabs(l / (s * len) - 1) < 1e-11);
        CHECK(std::fabs(arc_length(c, 0.25, 0.75) / (s * arc_length(unit, 0.25, 0.75)) - 1) < 1e-11);
        CHECK(std::fabs(inverse_arc_length(c, l / 3, l) - u_third) < 1e-9);
        CHECK(std::fabs(speed(c, 0.3) / (s * v) - 1) < 1e-12);
        CHECK(std::fabs(curvature(c, 0.3) * s / kappa - 1) < 1e-12);
        std::vector<CubicBezier> chain{c, times(CubicBezier{{3, 1}, {4, 2}, {5, 0}, {6, 1}}, s)};
        ArcLengthTable table(chain);
        CHECK(std::isfinite(table.total()));
        CHECK(std::fabs(table.at(table.locate(0.5 * table.total())) / (0.5 * table.total()) - 1) < 1e-9);
        CurvatureExtreme m = max_curvature(std::vector<CubicBezier>{c});
        CHECK(std::fabs(m.kappa * s / kmax.kappa - 1) < 1e-9);
        CHECK(std::fabs(m.pos.u - kmax.pos.u) < 1e-6);
    }
    // A power-of-two scale changes no rounding: the same bits, scaled.
    for (int k : {-1000, -560, -530, 520, 600, 1000}) {
        CAPTURE(k);
        const CubicBezier c = times_pow2(unit, k);
        CHECK(arc_length(c) == std::ldexp(len, k));
        CHECK(curvature(c, 0.3) == std::ldexp(kappa, -k));
        CHECK(inverse_arc_length(c, std::ldexp(len / 3, k), std::ldexp(len, k)) == u_third);
    }
}

TEST_CASE("a length beyond the double range is +infinity, at once, and sampling by it is refused") {
    const CubicBezier big{{-1.7e308, 0}, {-0.6e308, 0}, {0.6e308, 0}, {1.7e308, 0}};  // finite control points
    CHECK(std::isinf(arc_length(big)));
    std::vector<CubicBezier> chain{big, {{1.7e308, 0}, {1e308, 0}, {0.5e308, 0}, {0, 0}}};
    ArcLengthTable table(chain);
    CHECK(std::isinf(table.total()));  // +inf, not NaN (the compensated sum used to make inf - inf)
    CHECK(table.total() > 0);
    SampleSpec spec;
    spec.by = SampleBy::arclength;
    spec.count = 3;
    SampleValues v = sample_values(spec, table.total());
    REQUIRE(v.problem);
    CHECK(v.problem->field == "length");
    // By parameter the positions are still fine.
    spec.by = SampleBy::parameter;
    CHECK_FALSE(sample_values(spec, table.total()).problem);
}
