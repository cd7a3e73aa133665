// Fit (fit_curve.hpp) through the bases it serves: a Bézier of any degree, a
// rational Bézier and NURBS pieces become cubics within the tolerance,
// measured against the Bernstein sum and Cox–de Boor evaluation written here
// (two-sided distance on dense samples), the default tolerance, and how the
// segment count grows as the tolerance shrinks.
#include <doctest/doctest.h>

#include <functional>
#include <string>
#include <vector>

#include <splice/bezier.hpp>
#include <splice/fit_curve.hpp>
#include <splice/rational.hpp>

#include "unit/bases_support.hpp"

using namespace splice;
using namespace test::bases;

namespace {

Vec2 bernstein_sum(const std::vector<Vec2>& V, double u) {
    int n = static_cast<int>(V.size()) - 1;
    Vec2 s{};
    for (int i = 0; i <= n; ++i) s += binomial(n, i) * std::pow(u, i) * std::pow(1 - u, n - i) * V[i];
    return s;
}

Vec2 rational_bernstein(const std::vector<Vec2>& V, const std::vector<double>& w, double u) {
    int n = static_cast<int>(V.size()) - 1;
    Vec2 s{};
    double d = 0;
    for (int i = 0; i <= n; ++i) {
        double b = binomial(n, i) * std::pow(u, i) * std::pow(1 - u, n - i) * w[i];
        s += b * V[i];
        d += b;
    }
    return s / d;
}

}  // namespace

TEST_CASE("bezier of any degree: exact to 3, then within the tolerance of the Bernstein sum") {
    for (int n : {2, 3, 4, 5, 7, 10, 16, 25}) {
        CAPTURE(n);
        auto V = random_points(n);
        for (double tol : {1e-1, 1e-3}) {
            BasisParams p;
            p.tolerance = tol;
            Out o = run("bezier", records(V), p);
            REQUIRE(!o.segs.empty());
            check_joints_shared(o.segs, false);
            CHECK(o.segs.front().p0 == V.front());
            CHECK(o.segs.back().p3 == V.back());
            if (n <= 4) {
                CHECK(o.segs.size() == 1);
                CHECK(!o.acc);
                for (int k = 0; k <= 32; ++k) CHECK(distance(o.segs[0].eval(k / 32.0), bernstein_sum(V, k / 32.0)) < 1e-11);
                continue;
            }
            REQUIRE(o.acc);
            CHECK(o.acc->tolerance == tol);
            CHECK(o.acc->max_error <= tol);
            double d = two_sided(o.segs, [&](double u) { return bernstein_sum(V, u); });
            CHECK(d <= tol);
        }
    }
}

TEST_CASE("the default tolerance is 1e-3 of the curve's bounding-box diagonal") {
    std::vector<Vec2> V = {{0, 0}, {30, 80}, {60, -40}, {90, 80}, {120, 0}};
    Out o = run("bezier", records(V), BasisParams{});
    REQUIRE(o.acc);
    Rect box;
    for (auto& c : o.segs) box.add(tight_bounds(c));
    double diag = std::hypot(box.width(), box.height());
    CHECK(o.acc->tolerance == doctest::Approx(1e-3 * diag).epsilon(1e-3));
    CHECK(o.acc->max_error <= o.acc->tolerance);
}

TEST_CASE("random NURBS, rational Bézier and high-degree Bézier meet the tolerance; counts grow as tol^(-1/4)") {
    struct Kind {
        const char* name;
        int degree;
        bool rational;
    };
    const Kind kinds[] = {{"nurbs", 2, true}, {"nurbs", 3, true}, {"nurbs", 5, false}, {"nurbs", 6, true},
                          {"rational-bezier", 4, true}, {"bezier", 9, false}};
    for (const Kind& kd : kinds) {
        for (int trial = 0; trial < 2; ++trial) {
            const std::string kind = kd.name;
            CAPTURE(kind);
            CAPTURE(kd.degree);
            int n = std::string(kd.name) == "nurbs" ? 10 : kd.degree + 1;
            auto P = random_points(n);
            std::vector<double> w(n, 1.0);
            if (kd.rational)
                for (double& x : w) x = test::uniform(0.2, 3.0);
            std::vector<Record> recs;
            for (int i = 0; i < n; ++i) recs.push_back({P[i].x, P[i].y, w[i]});
            if (std::string(kd.name) == "bezier")
                for (auto& r : recs) r.pop_back();
            std::vector<double> U;
            std::function<Vec2(double)> exact;
            if (std::string(kd.name) == "nurbs") {
                U = random_knots(n, kd.degree, true, 2);
                exact = nurbs_on_unit(P, w, U, kd.degree);
            } else {
                exact = [=](double u) { return rational_bernstein(P, w, u); };
            }
            long long counts[3];
            double tols[3] = {1e-2, 1e-4, 1e-6};
            for (int t = 0; t < 3; ++t) {
                BasisParams bp;
                bp.degree = kd.degree;
                bp.knots = U;
                bp.tolerance = tols[t] * 100;  // the points span about 100 units: relative 1e-2, 1e-4, 1e-6
                Out o = run(kd.name, recs, bp);
                REQUIRE(o.acc);
                CHECK(o.acc->max_error <= bp.tolerance);
                check_joints_shared(o.segs, false);
                double d = two_sided(o.segs, exact);
                CHECK(d <= bp.tolerance * 1.0001);
                counts[t] = static_cast<long long>(o.segs.size());
            }
            MESSAGE(kind << " degree " << kd.degree << ": segments at 1e-2, 1e-4, 1e-6 × size: " << counts[0] << ", "
                            << counts[1] << ", " << counts[2]);
            // ×10^(1/2) ≈ 3.2 per two decades for a fourth-order fit; an exponential
            // or quadratic rule would multiply by 100 or more.
            for (int t = 0; t < 2; ++t) {
                double ratio = static_cast<double>(counts[t + 1]) / static_cast<double>(counts[t]);
                CHECK(ratio <= 8.0);
                CHECK(ratio >= 1.0);
            }
            CHECK(static_cast<double>(counts[2]) / static_cast<double>(counts[0]) <= 40.0);
        }
    }
}

TEST_CASE("fit_cubics reports its progress in thousandths of the parameter range, ending at 1000") {
    RationalBezier f{{{0, 0}, {30, 80}, {60, -40}, {90, 70}, {120, 0}, {150, 30}}, {1, 2, 0.5, 1, 3, 1}};
    std::vector<std::pair<std::size_t, std::size_t>> seen;
    std::vector<CubicBezier> out, plain;
    FitResult r = fit_cubics(f, 1e-4, out, [&](std::size_t done, std::size_t total) { seen.emplace_back(done, total); });
    REQUIRE(r.met);
    REQUIRE(r.count > 3);
    CHECK(seen.size() == static_cast<std::size_t>(r.count));  // once per cubic
    for (std::size_t i = 0; i < seen.size(); ++i) {
        CHECK(seen[i].second == 1000);
        if (i > 0) CHECK(seen[i].first >= seen[i - 1].first);
    }
    CHECK(seen.back().first == 1000);
    CHECK(fit_cubics(f, 1e-4, plain).count == r.count);
}
