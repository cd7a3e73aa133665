// The README's promise for `splice fit`, "noise smaller than TOL makes no
// corner", through the real binary: smooth curves sampled with Gaussian noise
// of σ = TOL/5 and TOL/3 (the generator below, fixed seeds) fit with every
// joint G1 (no C0 joint, so no reversal); real corners (a square's, a
// glyph's) stay corners under the same noise.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <random>
#include <sstream>
#include <vector>

#include "support.hpp"

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 2;

struct P {
    double x, y;
};

// Gaussian noise from mt19937 (its sequence is fixed by the standard) by
// Box–Muller, so that the samples are the same with every library.
class Noise {
public:
    Noise(std::uint32_t seed, double sigma) : g_(seed), sigma_(sigma) {}
    double next() {
        double u1 = (static_cast<double>(g_()) + 1) / 4294967297.0, u2 = static_cast<double>(g_()) / 4294967296.0;
        return sigma_ * std::sqrt(-2 * std::log(u1)) * std::cos(2 * kPi * u2);
    }

private:
    std::mt19937 g_;
    double sigma_;
};

// n samples of f over t in [0, 1) (open: [0, 1]), each moved by noise in x and y.
std::string samples(const std::function<P(double)>& f, int n, double sigma, std::uint32_t seed, bool closed = false) {
    Noise noise(seed, sigma);
    std::ostringstream s;
    s.precision(17);
    for (int i = 0; i < n; ++i) {
        P p = f(closed ? i / double(n) : i / double(n - 1));
        s << p.x + noise.next() << ' ' << p.y + noise.next() << '\n';
    }
    return s.str();
}

// The smooth curves: a wave, a looping stroke (a prolate cycloid, seven
// loops), a spiral, a circle.
P wave(double t) { return {1000 * t, 60 * std::sin(6 * kPi * t)}; }
P loops(double t) {
    double a = 14 * kPi * t;
    return {40 * a - 90 * std::sin(a), -90 * std::cos(a)};
}
P spiral(double t) {
    double a = 6 * kPi * t, r = 40 + 60 * t;
    return {r * std::cos(a), r * std::sin(a)};
}
P circle(double t) { return {150 * std::cos(2 * kPi * t), 150 * std::sin(2 * kPi * t)}; }
// A square of side 200, walked along its edges.
P square(double t) {
    double s = 4 * t;
    int e = std::min(3, static_cast<int>(s));
    double f = s - e;
    const P c[5] = {{0, 0}, {200, 0}, {200, 200}, {0, 200}, {0, 0}};
    return {c[e].x + f * (c[e + 1].x - c[e].x), c[e].y + f * (c[e + 1].y - c[e].y)};
}

struct Seg {
    P p[4];
};

// The fitted cubics of `fit --to bezier` (four points per line: "x y x y x y x y").
std::vector<Seg> cubics(const std::string& text) {
    std::vector<Seg> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        std::istringstream l(line);
        Seg s;
        int k = 0;
        while (k < 4 && (l >> s.p[k].x >> s.p[k].y)) ++k;
        if (k == 4) out.push_back(s);
    }
    return out;
}

double angle(P a, P b) {
    return std::fabs(std::atan2(a.x * b.y - a.y * b.x, a.x * b.x + a.y * b.y));
}
P sub(P a, P b) { return {a.x - b.x, a.y - b.y}; }
P out_tangent(const Seg& s) {
    for (int k = 2; k >= 0; --k)
        if (s.p[3].x != s.p[k].x || s.p[3].y != s.p[k].y) return sub(s.p[3], s.p[k]);
    return {1, 0};
}
P in_tangent(const Seg& s) {
    for (int k = 1; k <= 3; ++k)
        if (s.p[k].x != s.p[0].x || s.p[k].y != s.p[0].y) return sub(s.p[k], s.p[0]);
    return {1, 0};
}

// The turn at each joint of the fit (the seam too when closed), radians.
std::vector<double> joint_turns(const std::vector<Seg>& f, bool closed) {
    std::vector<double> t;
    for (std::size_t i = 1; i < f.size(); ++i) t.push_back(angle(out_tangent(f[i - 1]), in_tangent(f[i])));
    if (closed && f.size() > 1) t.push_back(angle(out_tangent(f.back()), in_tangent(f.front())));
    return t;
}

std::vector<Seg> fit(const std::string& pts, bool closed, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args{"fit", "--tolerance", "2", "--to", "bezier", "--precision", "17"};
    if (closed) args.push_back("--closed");
    args.insert(args.end(), extra.begin(), extra.end());
    auto r = test::run(args, pts);
    CAPTURE(r.err);
    REQUIRE(r.status == 0);
    return cubics(r.out);
}

// No C0 joint: every joint's tangents agree (within what 17 digits print).
void check_smooth(const std::vector<Seg>& f, bool closed) {
    REQUIRE(!f.empty());
    int c0 = 0;
    double worst = 0;
    for (double t : joint_turns(f, closed)) {
        worst = std::max(worst, t);
        c0 += t > 1e-6;
    }
    CAPTURE(f.size());
    CAPTURE(worst);
    CHECK(c0 == 0);
    CHECK(worst < kPi / 2);  // no reversal (implied)
}

int sharp_joints(const std::vector<Seg>& f, bool closed) {
    int n = 0;
    for (double t : joint_turns(f, closed)) n += t > kPi / 4;
    return n;
}

}  // namespace

TEST_CASE("fit: noise of σ = TOL/5 and TOL/3 on smooth curves makes no corner and no reversal") {
    for (double sigma : {kTol / 5, kTol / 3}) {
        CAPTURE(sigma);
        for (std::uint32_t seed : {1u, 2u, 3u}) {
            CAPTURE(seed);
            INFO("wave");
            check_smooth(fit(samples(wave, 500, sigma, seed), false), false);
            INFO("looping stroke");
            check_smooth(fit(samples(loops, 1500, sigma, seed), false), false);
            INFO("spiral");
            check_smooth(fit(samples(spiral, 800, sigma, seed), false), false);
            INFO("circle");
            check_smooth(fit(samples(circle, 400, sigma, seed, true), true, {"--closed"}), true);
        }
    }
}

TEST_CASE("fit: real corners stay corners under the same noise") {
    for (double sigma : {0.0, kTol / 5, kTol / 3}) {
        CAPTURE(sigma);
        // A square's four corners (the seam is one of them).
        auto sq = fit(samples(square, 400, sigma, 7, true), true);
        CHECK(sharp_joints(sq, true) == 4);
    }
    // A glyph: the outline of a "D" (a stem and a bowl meeting at two
    // corners) as an SVG path; its corners stay corners, its bowl stays smooth.
    test::TempDir d;
    std::string svg = d.write("d.svg",
                              "<svg xmlns='http://www.w3.org/2000/svg'>"
                              "<path d='M 0 0 L 0 300 C 220 300 220 0 0 0 Z'/></svg>");
    auto r = test::run({"fit", svg, "--tolerance", "2", "--to", "bezier", "--precision", "17"});
    REQUIRE(r.status == 0);
    auto glyph = cubics(r.out);
    CHECK(sharp_joints(glyph, true) == 2);
}
