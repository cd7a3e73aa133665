// The basis table, checked row by row against independent evaluations
// written here (the notes' polynomial forms), and for the continuity each row
// promises, measured on the emitted segments.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <splice/basis.hpp>
#include <splice/bezier.hpp>

#include "support.hpp"
#include "unit/bases_support.hpp"

using namespace splice;

namespace {

struct Sink : SegmentSink {
    std::vector<CubicBezier> segs;
    void segment(const CubicBezier& c) override { segs.push_back(c); }
};

std::vector<Vec2> random_points(int n) {
    std::vector<Vec2> p;
    for (int i = 0; i < n; ++i) p.push_back({test::uniform(-50, 50), test::uniform(-50, 50)});
    return p;
}

std::vector<CubicBezier> convert(std::string_view basis, const std::vector<Vec2>& pts, BasisParams params,
                                 MaybeDiagnostic* error = nullptr) {
    const BasisSpec* spec = find_basis(basis);
    REQUIRE(spec);
    Sink sink;
    if (auto d = validate(*spec, params)) {
        if (error) *error = d;
        return {};
    }
    auto conv = make_converter(*spec, params, sink);
    for (Vec2 p : pts) {
        double r[2] = {p.x, p.y};
        if (auto d = conv->push(r)) {
            if (error) *error = d;
            return {};
        }
    }
    if (auto d = conv->finish()) {
        if (error) *error = d;
        return {};
    }
    return sink.segs;
}

// The notes' sequence for a window basis: ends repeated, or wrapped when closed.
std::vector<std::array<Vec2, 4>> windows(const std::vector<Vec2>& p, int repeats, bool closed) {
    std::vector<std::array<Vec2, 4>> w;
    int n = static_cast<int>(p.size());
    if (closed) {
        for (int i = 0; i < n; ++i)
            w.push_back({p[(i - 1 + n) % n], p[i], p[(i + 1) % n], p[(i + 2) % n]});
        return w;
    }
    std::vector<Vec2> s;
    for (int i = 0; i < repeats; ++i) s.push_back(p.front());
    s.insert(s.end(), p.begin(), p.end());
    for (int i = 0; i < repeats; ++i) s.push_back(p.back());
    for (size_t i = 0; i + 4 <= s.size(); ++i) w.push_back({s[i], s[i + 1], s[i + 2], s[i + 3]});
    return w;
}

// Catmull-Rom with tension τ as a Hermite curve from P1 to P2 with tangents
// τ(P2 − P0) and τ(P3 − P1).
Vec2 catmull_rom_direct(const std::array<Vec2, 4>& P, double tau, double u) {
    double u2 = u * u, u3 = u2 * u;
    double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
    return h00 * P[1] + h10 * (tau * (P[2] - P[0])) + h01 * P[2] + h11 * (tau * (P[3] - P[1]));
}

// The uniform cubic B-spline basis functions.
Vec2 bspline_direct(const std::array<Vec2, 4>& B, double u) {
    double u2 = u * u, u3 = u2 * u, s = 1 - u;
    return (s * s * s * B[0] + (3 * u3 - 6 * u2 + 4) * B[1] + (-3 * u3 + 3 * u2 + 3 * u + 1) * B[2] + u3 * B[3]) / 6.0;
}

double scale_of(const std::vector<CubicBezier>& segs) {
    double s = 1;
    for (auto& c : segs) s = std::max({s, std::fabs(c.p0.x), std::fabs(c.p0.y), std::fabs(c.p1.x), std::fabs(c.p1.y)});
    return s;
}

// Joints bit-identical; derivatives up to `order` equal within a relative tolerance.
void check_joints(const std::vector<CubicBezier>& segs, int order, bool closed) {
    REQUIRE(!segs.empty());
    double tol = 1e-11 * scale_of(segs) * 36;
    size_t n = segs.size();
    size_t joints = closed ? n : n - 1;
    for (size_t i = 0; i < joints; ++i) {
        const CubicBezier& a = segs[i];
        const CubicBezier& b = segs[(i + 1) % n];
        CAPTURE(i);
        CHECK(a.p3 == b.p0);
        if (order >= 1) {
            CHECK(distance(a.derivative(1), b.derivative(0)) <= tol);
        }
        if (order >= 2) {
            CHECK(distance(a.second_derivative(1), b.second_derivative(0)) <= tol);
        }
    }
}

}  // namespace

TEST_CASE("every row of the table has a name, a summary and a converter") {
    CHECK(bases().size() >= 4);
    for (const BasisSpec& b : bases()) {
        CHECK(!b.name.empty());
        CHECK(!b.summary.empty());
        CHECK((b.matrix != nullptr || b.make != nullptr));
        CHECK(find_basis(b.name) == &b);
    }
    CHECK(find_basis("Catmull-Rom") == find_basis("catmull-rom"));
    CHECK(find_basis("nope") == nullptr);
}

TEST_CASE("window matrices are those of the notes") {
    // M_Catmull-Rom at τ = 1/2: rows (0 1 0 0), (−1/6 1 1/6 0), (0 1/6 1 −1/6), (0 0 1 0).
    WindowMatrix cr = find_basis("catmull-rom")->matrix(BasisParams{});
    const double notes_cr[4][4] = {{0, 1, 0, 0}, {-1.0 / 6, 1, 1.0 / 6, 0}, {0, 1.0 / 6, 1, -1.0 / 6}, {0, 0, 1, 0}};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) CHECK(cr.n[r][c] / cr.denominator == doctest::Approx(notes_cr[r][c]));
    WindowMatrix bs = find_basis("bspline")->matrix(BasisParams{});
    const double notes_bs[4][4] = {{1.0 / 6, 2.0 / 3, 1.0 / 6, 0}, {0, 2.0 / 3, 1.0 / 3, 0}, {0, 1.0 / 3, 2.0 / 3, 0},
                                   {0, 1.0 / 6, 2.0 / 3, 1.0 / 6}};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) CHECK(bs.n[r][c] / bs.denominator == doctest::Approx(notes_bs[r][c]));
    // Affine rows sum to the denominator.
    for (const WindowMatrix& m : {cr, bs})
        for (int r = 0; r < 4; ++r) {
            double sum = 0;
            for (int c = 0; c < m.size; ++c) sum += m.n[r][c];
            CHECK(sum == m.denominator);
        }
}

TEST_CASE("catmull-rom against the Hermite form, every tension, open and closed") {
    for (double tau : {0.0, 0.5, 1.0, 1.5, -0.3}) {
        for (bool closed : {false, true}) {
            for (Ends ends : {Ends::interpolate, Ends::free}) {
                CAPTURE(tau);
                CAPTURE(closed);
                auto pts = random_points(9);
                BasisParams p;
                p.tension = tau;
                p.closed = closed;
                p.ends = ends;
                auto segs = convert("catmull-rom", pts, p);
                auto w = windows(pts, ends == Ends::interpolate ? 1 : 0, closed);
                REQUIRE(segs.size() == w.size());
                CHECK(segs.size() == (closed ? 9u : ends == Ends::interpolate ? 8u : 6u));
                for (size_t i = 0; i < segs.size(); ++i)
                    for (int k = 0; k <= 16; ++k) {
                        double u = k / 16.0;
                        CHECK(distance(segs[i].eval(u), catmull_rom_direct(w[i], tau, u)) <= 1e-11);
                    }
                check_joints(segs, 1, closed);
                // Interpolating: each segment starts exactly on its point.
                for (size_t i = 0; i < segs.size(); ++i) CHECK(segs[i].p0 == w[i][1]);
                if (!closed && ends == Ends::interpolate) {
                    CHECK(segs.front().p0 == pts.front());
                    CHECK(segs.back().p3 == pts.back());
                }
            }
        }
    }
}

TEST_CASE("bspline against the B-spline basis functions, C2 everywhere including the seam") {
    for (bool closed : {false, true}) {
        for (Ends ends : {Ends::interpolate, Ends::free}) {
            CAPTURE(closed);
            auto pts = random_points(10);
            BasisParams p;
            p.closed = closed;
            p.ends = ends;
            auto segs = convert("bspline", pts, p);
            auto w = windows(pts, ends == Ends::interpolate ? 2 : 0, closed);
            REQUIRE(segs.size() == w.size());
            CHECK(segs.size() == (closed ? 10u : ends == Ends::interpolate ? 11u : 7u));
            for (size_t i = 0; i < segs.size(); ++i)
                for (int k = 0; k <= 16; ++k) {
                    double u = k / 16.0;
                    CHECK(distance(segs[i].eval(u), bspline_direct(w[i], u)) <= 1e-11);
                }
            check_joints(segs, 2, closed);
            if (!closed && ends == Ends::interpolate) {
                CHECK(segs.front().p0 == pts.front());  // exact: the end point repeated twice
                CHECK(segs.back().p3 == pts.back());
            }
        }
    }
}

TEST_CASE("bezier-spline pieces are the Bézier curves of their points, joints shared") {
    for (int degree = 1; degree <= 3; ++degree) {
        for (bool closed : {false, true}) {
            CAPTURE(degree);
            CAPTURE(closed);
            int pieces = 4;
            auto pts = random_points(closed ? degree * pieces : degree * pieces + 1);
            BasisParams p;
            p.degree = degree;
            p.closed = closed;
            auto segs = convert("bezier-spline", pts, p);
            REQUIRE(segs.size() == static_cast<size_t>(pieces));
            int n = static_cast<int>(pts.size());
            for (int i = 0; i < pieces; ++i) {
                Bezier b;
                for (int j = 0; j <= degree; ++j) b.points.push_back(pts[(i * degree + j) % n]);
                for (int k = 0; k <= 16; ++k) {
                    double u = k / 16.0;
                    CHECK(distance(segs[i].eval(u), b.eval_bernstein(u)) <= 1e-11);
                }
                CHECK(segs[i].p0 == b.points.front());
                CHECK(segs[i].p3 == b.points.back());
            }
            check_joints(segs, 0, closed);
        }
    }
}

TEST_CASE("bezier: one curve of degree 1 to 3") {
    for (int n = 2; n <= 4; ++n) {
        auto pts = random_points(n);
        auto segs = convert("bezier", pts, BasisParams{});
        REQUIRE(segs.size() == 1);
        Bezier b{pts};
        for (int k = 0; k <= 16; ++k) CHECK(distance(segs[0].eval(k / 16.0), b.eval_bernstein(k / 16.0)) <= 1e-11);
        CHECK(segs[0].p0 == pts.front());
        CHECK(segs[0].p3 == pts.back());
    }
}

TEST_CASE("a streamed conversion equals a wrapped one regardless of point count") {
    // Open curves stream through a 4-point ring; check long inputs too.
    auto pts = random_points(1000);
    auto segs = convert("catmull-rom", pts, BasisParams{});
    CHECK(segs.size() == 999);
    auto w = windows(pts, 1, false);
    for (size_t i = 0; i < segs.size(); i += 37) CHECK(distance(segs[i].eval(0.5), catmull_rom_direct(w[i], 0.5, 0.5)) < 1e-11);
}

TEST_CASE("too few points, wrong counts and bad parameters are diagnostics") {
    MaybeDiagnostic d;
    convert("catmull-rom", random_points(1), BasisParams{}, &d);
    REQUIRE(d);
    CHECK(d->message == "catmull-rom needs at least 2 points, got 1");
    d.reset();
    BasisParams free;
    free.ends = Ends::free;
    convert("bspline", random_points(3), free, &d);
    REQUIRE(d);
    CHECK(d->message == "bspline needs at least 4 points, got 3");
    d.reset();
    convert("bezier-spline", random_points(6), BasisParams{}, &d);
    REQUIRE(d);
    CHECK(d->message == "bezier-spline of degree 3 needs 3k+1 points (4, 7, 10, …), got 6");
    d.reset();
    BasisParams closed;
    closed.closed = true;
    convert("bezier-spline", random_points(7), closed, &d);
    REQUIRE(d);
    CHECK(d->message == "bezier-spline (closed) of degree 3 needs 3k points (3, 6, 9, …), got 7");
    d.reset();
    convert("catmull-rom", random_points(2), closed, &d);
    REQUIRE(d);
    CHECK(d->message == "catmull-rom (closed) needs at least 3 points, got 2");
    d.reset();
    // bezier takes any degree up to 64; the 66th point is the first too many.
    convert("bezier", random_points(66), BasisParams{}, &d);
    REQUIRE(d);
    CHECK(d->field == "point");
    CHECK(d->index == 65);
    d.reset();
    convert("bezier", random_points(3), closed, &d);
    REQUIRE(d);
    CHECK(d->field == "closed");
    d.reset();
    BasisParams nan;
    nan.tension = std::nan("");
    convert("catmull-rom", random_points(4), nan, &d);
    REQUIRE(d);
    CHECK(d->field == "tension");
    d.reset();
    BasisParams deg;
    deg.degree = 4;
    convert("bezier-spline", random_points(5), deg, &d);
    REQUIRE(d);
    CHECK(d->field == "degree");
}

TEST_CASE("overflow on huge but finite coordinates is reported, never emitted") {
    // V1 = P1 + τ/3 (P2 − P0) = 0 + 4/3 · 3.4e308: beyond the double range.
    MaybeDiagnostic d;
    BasisParams p;
    p.tension = 4;
    std::vector<Vec2> pts = {{-1.7e308, 0}, {0, 0}, {1.7e308, 0}, {0, 1}};
    auto segs = convert("catmull-rom", pts, p, &d);
    REQUIRE(d);
    CHECK(d->message.find("overflow") != std::string::npos);
    CHECK(d->field == "point");
}

TEST_CASE("points near the double range convert when the curve itself is representable") {
    // The numerators (4·B1 …) overflow, the results do not: the rows are
    // recomputed at a power-of-two scale, which is exact, so the output is
    // bit for bit the conversion of the scaled-down points, scaled back up.
    std::vector<Vec2> pts = {{0, 0}, {1.7e308, 0}, {-1.7e308, 0}, {1.7e308, 1}, {0, 0}};
    MaybeDiagnostic d;
    auto segs = convert("bspline", pts, BasisParams{}, &d);
    REQUIRE(!d);
    std::vector<Vec2> small;
    for (Vec2 q : pts) small.push_back({std::ldexp(q.x, -64), std::ldexp(q.y, -64)});
    auto ref = convert("bspline", small, BasisParams{});
    REQUIRE(segs.size() == ref.size());
    for (size_t i = 0; i < segs.size(); ++i)
        for (auto [a, b] : {std::pair{segs[i].p0, ref[i].p0}, {segs[i].p1, ref[i].p1}, {segs[i].p2, ref[i].p2},
                            {segs[i].p3, ref[i].p3}}) {
            CHECK(a.x == std::ldexp(b.x, 64));
            CHECK(a.y == std::ldexp(b.y, 64));
        }
    BasisParams line;
    line.degree = 1;
    auto l = convert("bezier-spline", {{1e308, 1e308}, {-1e308, -1e308}}, line, &d);
    REQUIRE(!d);
    CHECK(l.size() == 1);
}

// Validation of every basis, through the record-level runner of
// unit/bases_support.hpp (random_points is this file's, the same distribution).
using test::bases::Record;
using test::bases::records;
using test::bases::run;

TEST_CASE("validation: knots, weights, degrees and counts are diagnostics with field and index") {
    MaybeDiagnostic d;
    auto P = records(random_points(5));
    BasisParams bp;
    bp.knots = {0, 0, 0, 0, 1, 0.5, 2, 2, 2};
    run("nurbs", P, bp, &d);
    REQUIRE(d);
    CHECK(d->field == "knots");
    CHECK(d->index == 5);
    CHECK(d->message == "knots must be non-decreasing, found 0.5 after 1");
    d.reset();
    bp.knots = {0, 0, 0, 0, 1, 2, 2, 2};
    run("nurbs", P, bp, &d);
    REQUIRE(d);
    CHECK(d->field == "knots");
    CHECK(d->index == -1);
    CHECK(d->message == "nurbs of degree 3 with 5 points needs 9 knots (points + degree + 1), got 8");
    d.reset();
    bp.knots = {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2};  // interior multiplicity 4 > p
    run("nurbs", records(random_points(8)), bp, &d);
    REQUIRE(d);
    CHECK(d->field == "knots");
    CHECK(d->index == 7);
    d.reset();
    BasisParams deg;
    deg.degree = 5;
    run("nurbs", P, deg, &d);
    REQUIRE(d);
    CHECK(d->field == "degree");
    CHECK(d->message == "nurbs of degree 5 needs at least 6 points (degree + 1), got 5");
    d.reset();
    deg.degree = 0;
    run("bspline", P, deg, &d);
    REQUIRE(d);
    CHECK(d->field == "degree");
    d.reset();
    deg.degree = 65;
    run("nurbs", P, deg, &d);
    REQUIRE(d);
    CHECK(d->field == "degree");
    for (double w : {0.0, -2.0}) {
        d.reset();
        std::vector<Record> R = {{0, 0, 1}, {1, 1, 1}, {2, 0, w}, {3, 1, 1}};
        run("nurbs", R, BasisParams{}, &d);
        REQUIRE(d);
        CHECK(d->field == "weight");
        CHECK(d->index == 2);
        d.reset();
        run("rational-bezier", R, BasisParams{}, &d);
        REQUIRE(d);
        CHECK(d->field == "weight");
    }
    d.reset();
    BasisParams cl;
    cl.ends = Ends::clamped;
    run("interpolating", P, cl, &d);
    REQUIRE(d);
    CHECK(d->field == "ends");
    d.reset();
    BasisParams nat;
    nat.ends = Ends::natural;
    run("bspline", P, nat, &d);
    REQUIRE(d);
    CHECK(d->field == "ends");
    d.reset();
    BasisParams al;
    al.alpha = 1.5;
    run("catmull-rom", P, al, &d);
    REQUIRE(d);
    CHECK(d->field == "alpha");
    d.reset();
    BasisParams tiny;
    tiny.tolerance = 1e-30;
    run("bezier", records(random_points(6)), tiny, &d);
    REQUIRE(d);
    CHECK(d->field == "tolerance");
}
