// lib/animation: key splines are the same curve (evaluated as a browser does:
// solve x for the progress, then y), linear() stops stay within tolerance.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <splice/analysis.hpp>
#include <splice/animation.hpp>

using namespace splice;

namespace {

// A browser's reading of one keyframe interval: bisection for the spline's
// parameter at progress p, then its y (an implementation of its own, not
// lib's).
double eased(const KeySpline& s, double p) {
    auto bez = [](double a, double b, double u) {
        double v = 1 - u;
        return 3 * v * v * u * a + 3 * v * u * u * b + u * u * u;
    };
    double lo = 0, hi = 1;
    for (int i = 0; i < 200; ++i) {
        double mid = 0.5 * (lo + hi);
        (bez(s.x1, s.x2, mid) < p ? lo : hi) = mid;
    }
    return bez(s.y1, s.y2, 0.5 * (lo + hi));
}

double keyed_value(const SplineKeys& k, double t) {
    std::size_t i = 0;
    while (i + 1 < k.splines.size() && k.keys[i + 1].x <= t) ++i;
    Vec2 a = k.keys[i], b = k.keys[i + 1];
    if (!(b.x > a.x)) return b.y;
    double p = std::clamp((t - a.x) / (b.x - a.x), 0.0, 1.0);
    return a.y + (b.y - a.y) * eased(k.splines[i], p);
}

double theta(const std::vector<CubicBezier>& chain, double t) {
    FunctionCheck f = check_function_of_x(chain);
    REQUIRE(f.is_function);
    double ts[1] = {t};
    return solve_theta(chain, f, ts).samples.at(0).theta;
}

std::vector<CubicBezier> random_chain(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> dt(0.02, 0.1), dv(-30, 30), slope(-300, 300);
    std::vector<CubicBezier> out;
    double t = 0, v = 0, s = 0;
    for (int i = 0; i < n; ++i) {
        double d = dt(rng), nv = v + dv(rng), ns = slope(rng);
        out.push_back({{t, v}, {t + d / 3, v + s * d / 3}, {t + 2 * d / 3, nv - ns * d / 3}, {t + d, nv}});
        t += d, v = nv, s = ns;
    }
    return out;
}

void check_exact(const std::vector<CubicBezier>& chain, SplineBox box) {
    SplineKeysResult r = spline_keys(chain, box);
    REQUIRE(r.keys);
    const SplineKeys& k = *r.keys;
    REQUIRE(k.keys.size() == k.splines.size() + 1);
    for (const KeySpline& s : k.splines) {
        CHECK(s.x1 >= 0);
        CHECK(s.x1 <= 1);
        CHECK(s.x2 >= 0);
        CHECK(s.x2 <= 1);
        if (box == SplineBox::unit_square) {
            CHECK(s.y1 >= 0);
            CHECK(s.y1 <= 1);
            CHECK(s.y2 >= 0);
            CHECK(s.y2 <= 1);
        }
    }
    double t0 = chain.front().p0.x, t1 = chain.back().p3.x, worst = 0;
    for (int i = 0; i <= 1000; ++i) {
        double t = t0 + (t1 - t0) * i / 1000;
        worst = std::max(worst, std::fabs(keyed_value(k, t) - theta(chain, t)));
    }
    CHECK(worst < 1e-9);
}

}  // namespace

TEST_CASE("one cubic in the time box is one key spline, its controls normalised") {
    std::vector<CubicBezier> c{{{0, 0}, {0.42, 0}, {0.58, 100}, {1, 100}}};
    SplineKeysResult r = spline_keys(c, SplineBox::time);
    REQUIRE(r.keys);
    REQUIRE(r.keys->splines.size() == 1);
    CHECK(r.keys->splines[0].x1 == doctest::Approx(0.42));
    CHECK(r.keys->splines[0].y1 == 0);
    CHECK(r.keys->splines[0].x2 == doctest::Approx(0.58));
    CHECK(r.keys->splines[0].y2 == 1);
}

TEST_CASE("an overshoot stays one easing in the time box but splits at its extrema for SMIL") {
    std::vector<CubicBezier> c{{{0.5, 10}, {0.8, -40}, {1.2, 140}, {2.5, 100}}};
    REQUIRE(spline_keys(c, SplineBox::time).keys->splines.size() == 1);
    SplineKeysResult smil = spline_keys(c, SplineBox::unit_square);
    REQUIRE(smil.keys);
    CHECK(smil.keys->splines.size() >= 3);  // two extrema inside
    check_exact(c, SplineBox::unit_square);
    check_exact(c, SplineBox::time);
}

TEST_CASE("time controls outside the unit square are split until they fit") {
    std::vector<CubicBezier> c{{{0, 0}, {1.05, 30}, {0.95, 70}, {1, 100}}};
    REQUIRE(check_function_of_x(c).is_function);
    SplineKeysResult r = spline_keys(c, SplineBox::time);
    REQUIRE(r.keys);
    CHECK(r.keys->splines.size() > 1);
    check_exact(c, SplineBox::time);
    check_exact(c, SplineBox::unit_square);
}

TEST_CASE("level ends: split at the extremum, no division by zero") {
    std::vector<CubicBezier> c{{{0, 20}, {0.3, 80}, {0.7, -40}, {1, 20}}};
    check_exact(c, SplineBox::time);
    check_exact(c, SplineBox::unit_square);
    std::vector<CubicBezier> flat{{{0, 5}, {1, 5}, {2, 5}, {3, 5}}};
    check_exact(flat, SplineBox::unit_square);
}

TEST_CASE("a long chain, and the same chain backwards in x") {
    auto chain = random_chain(200, 7);
    check_exact(chain, SplineBox::time);
    check_exact(chain, SplineBox::unit_square);
    std::vector<CubicBezier> back;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) back.push_back({it->p3, it->p2, it->p1, it->p0});
    SplineKeysResult r = spline_keys(back, SplineBox::time);
    REQUIRE(r.keys);
    CHECK(r.keys->keys.front().x == chain.front().p0.x);
    CHECK(r.keys->keys.back().x == chain.back().p3.x);
}

TEST_CASE("linear() stops: within tolerance, measured independently, fewer when looser") {
    auto chain = random_chain(50, 3);
    std::size_t last = 0;
    for (double tol : {1.0, 0.1, 0.01}) {
        LinearStops s = linear_stops(chain, tol);
        REQUIRE(s.stops.size() >= 2);
        CHECK(s.max_error <= tol);
        CHECK(s.stops.front().t == chain.front().p0.x);
        CHECK(s.stops.back().t == chain.back().p3.x);
        // An independent check: θ at 20,000 times against the interpolated stops.
        double t0 = chain.front().p0.x, t1 = chain.back().p3.x, worst = 0;
        std::size_t j = 0;
        for (int i = 0; i <= 20000; ++i) {
            double t = t0 + (t1 - t0) * i / 20000;
            while (j + 2 < s.stops.size() && s.stops[j + 1].t < t) ++j;
            const LinearStop &a = s.stops[j], &b = s.stops[j + 1];
            double line = a.value + (b.value - a.value) * (t - a.t) / (b.t - a.t);
            worst = std::max(worst, std::fabs(line - theta(chain, t)));
        }
        CHECK(worst <= tol * (1 + 1e-6));
        CHECK(s.stops.size() > last);
        last = s.stops.size();
    }
}

TEST_CASE("linear() keeps a corner of θ as a stop") {
    std::vector<CubicBezier> c{{{0, 0}, {1, 10}, {2, 20}, {3, 30}}, {{3, 30}, {4, 20}, {5, 10}, {6, 0}}};
    LinearStops s = linear_stops(c, 0.01);
    REQUIRE(s.stops.size() == 3);
    CHECK(s.stops[1].t == doctest::Approx(3));
    CHECK(s.stops[1].value == doctest::Approx(30));
}
