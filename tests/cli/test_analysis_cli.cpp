// sample, info, flatten, distance through the real binary: output, exit codes, one-line errors.
#include <doctest/doctest.h>

#include <cmath>
#include <sstream>

#include "support.hpp"

namespace {

// A straight cubic whose speed is far from uniform: x(u) = 3u(1-u)² + 6u²(1-u) + 10u³.
const std::string kUneven = "basis bezier\n0 0\n1 0\n2 0\n10 0\n";
const std::string kTwoPieces = "basis bezier-spline\n0 0\n1 2\n2 2\n3 1\n4 0\n5 1\n6 3\n";

}  // namespace

TEST_CASE("sample --by parameter and --by arclength") {
    auto p = test::run({"sample", "--count", "3"}, kUneven);
    REQUIRE(p.status == 0);
    auto r = test::rows(p.out);
    REQUIRE(r.size() == 3);
    CHECK(r[1][0] == doctest::Approx(2.375));  // (3·1 + 3·2 + 10)/8
    auto a = test::run({"sample", "--count", "5", "--by", "arclength", "--columns", "x,s"}, kUneven);
    REQUIRE(a.status == 0);
    r = test::rows(a.out);
    REQUIRE(r.size() == 5);
    for (int i = 0; i < 5; ++i) {
        CHECK(std::fabs(r[i][0] - 2.5 * i) < 1e-9);
        CHECK(std::fabs(r[i][1] - 2.5 * i) < 1e-9);
    }
}

TEST_CASE("sample columns, csv and json") {
    auto c = test::run({"sample", "--at", "0,0.5", "--columns", "u,dx,dy,k", "--to", "csv"}, kTwoPieces);
    REQUIRE(c.status == 0);
    CHECK(c.out.rfind("curve,u,dx,dy,k\n1,0,", 0) == 0);
    // dQ/dt with t the chain parameter: 2 segments, Q'(0) = 3(V1 - V0) = (3, 6), doubled.
    CHECK(c.out.find("1,0,6,12,") != std::string::npos);
    auto j = test::run({"sample", "--count", "2", "--to", "json"}, kTwoPieces);
    REQUIRE(j.status == 0);
    CHECK(j.out == "{\"schema\": \"splice.sample/1\", \"columns\": [\"x\", \"y\"], \"curves\": [\n  {\"name\": \"\", \"rows\": [\n    [0,0],\n    [6,3]\n  ]}\n]}\n");
}

TEST_CASE("sample --function: theta(t) and the non-function error") {
    auto f = test::run({"sample", "--function", "0,3,6"}, kTwoPieces);
    REQUIRE(f.status == 0);
    CHECK(f.out == "0 0\n3 1\n6 3\n");
    // Segment 2 runs back in x (4 → 2 → 5 → 6 keeps x turning back after 4).
    auto bad = test::run({"sample", "--function", "1"}, "basis bezier-spline\n0 0\n1 1\n2 1\n3 0\n5 1\n2 2\n6 3\n");
    CHECK(bad.status == 65);
    CHECK(test::one_line_error(bad));
    CHECK(bad.err.find("segment 2") != std::string::npos);
    auto range = test::run({"sample", "--function", "7"}, kTwoPieces);
    CHECK(range.status == 64);
    CHECK(test::one_line_error(range));
}

TEST_CASE("sample usage errors") {
    CHECK(test::run({"sample", "--at", "0.5,2"}, kUneven).status == 64);
    CHECK(test::run({"sample", "--count", "3", "--step", "0.1"}, kUneven).status == 64);
    CHECK(test::run({"sample", "--count", "1"}, kUneven).status == 64);
    CHECK(test::run({"sample", "--columns", "x,q"}, kUneven).status == 64);
    auto missing = test::run({"sample", "/nonexistent/x.pts"});
    CHECK(missing.status == 66);
    CHECK(test::one_line_error(missing));
}

TEST_CASE("info: text table and JSON") {
    auto t = test::run({"info"}, kTwoPieces);
    REQUIRE(t.status == 0);
    CHECK(t.out.find("basis            bezier-spline") != std::string::npos);
    CHECK(t.out.find("segments         2") != std::string::npos);
    CHECK(t.out.find("function of x    yes (x increasing)") != std::string::npos);
    CHECK(t.out.find("1|2       C1 ") != std::string::npos);  // both sides leave (3,1) with velocity (3,-3)
    auto j = test::run({"info", "--json"}, "basis bspline\nclosed\n0 0\n10 0\n10 10\n0 10\n");
    REQUIRE(j.status == 0);
    CHECK(j.out.find("\"closed\": true") != std::string::npos);
    CHECK(j.out.find("\"class\": \"C2\"") != std::string::npos);
    CHECK(j.out.find("\"segments\": [3, 0]") != std::string::npos);  // the closing joint
    CHECK(j.out.find("\"is_function\": false") != std::string::npos);
}

TEST_CASE("flatten: text, svg, info and errors") {
    test::TempDir dir;
    std::string in = dir.write("c.pts", "10 80\n40 20\n90 30\n120 90\n170 100\n200 40\n");
    auto t = test::run({"flatten", in, "--flatness", "0.5"});
    REQUIRE(t.status == 0);
    auto r = test::rows(t.out);
    CHECK(r.size() > 5);
    CHECK(r.front() == std::vector<double>{10, 80});
    CHECK(r.back() == std::vector<double>{200, 40});
    for (const char* m : {"optimal", "subdivide", "flatness"}) {
        auto i = test::run({"flatten", in, "--flatness", "0.05", "--method", m, "--to", "info"});
        REQUIRE(i.status == 0);
        // "worst measured deviation D, tolerance 0.05"
        auto at = i.out.find("deviation ");
        REQUIRE(at != std::string::npos);
        CHECK(std::stod(i.out.substr(at + 10)) <= 0.05);
    }
    auto s = test::run({"flatten", in, "--flatness", "1", "--to", "svg", "-o", dir.file("o.svg")});
    REQUIRE(s.status == 0);
    CHECK(test::slurp(dir.file("o.svg")).find("<polyline points=\"10,80 ") != std::string::npos);
    CHECK(test::run({"flatten", in}).status == 64);  // --flatness is required
    auto zero = test::run({"flatten", in, "--flatness", "0"});
    CHECK(zero.status == 64);
    CHECK(test::one_line_error(zero));
    auto v = test::run({"flatten", in, "--flatness", "0.1", "-v"});
    CHECK(v.err.find("worst measured deviation") != std::string::npos);
}

TEST_CASE("distance: a curve against its own Bézier text, and a moved copy") {
    test::TempDir dir;
    std::string pts = dir.write("c.pts", "curve one\n10 80\n40 20\n90 30\n120 90\ncurve two\n0 0\n5 5\n10 0\n15 5\n");
    auto conv = test::run({"convert", "--to", "bezier", pts});
    REQUIRE(conv.status == 0);
    std::string bez = dir.write("c.bezier", conv.out);
    auto same = test::run({"distance", pts, bez, "--max-distance", "1e-9"});
    CHECK(same.status == 0);
    CHECK(same.out.find("within tolerance") != std::string::npos);
    CHECK(same.out.find("curve 2 (two / ) ") != std::string::npos);
    // Move the second curve up by 0.02: every y + 0.02.
    std::string moved;
    {
        std::istringstream in(conv.out);
        std::string line;
        int curve = 0;
        while (std::getline(in, line)) {
            if (line.empty()) { ++curve; moved += "\n"; continue; }
            std::istringstream ls(line);
            double v[8];
            for (double& x : v) ls >> x;
            for (int i = 0; i < 8; ++i) {
                char buf[64];
                std::snprintf(buf, sizeof buf, "%.17g", v[i] + (curve == 1 && i % 2 ? 0.02 : 0.0));
                moved += buf;
                moved += i < 7 ? " " : "\n";
            }
        }
    }
    std::string mv = dir.write("m.bezier", moved);
    auto far = test::run({"distance", bez, mv, "--max-distance", "0.01"});
    CHECK(far.status == 1);
    auto d = test::run({"distance", bez, mv, "--json"});
    REQUIRE(d.status == 0);
    auto at = d.out.find("\"distance\": ");
    REQUIRE(at != std::string::npos);
    CHECK(std::fabs(std::stod(d.out.substr(at + 12)) - 0.02) < 1e-9);
    CHECK(test::run({"distance", bez, mv, "--max-distance", "0.03"}).status == 0);
    auto missing = test::run({"distance", bez, dir.file("none.pts")});
    CHECK(missing.status == 66);
    CHECK(test::one_line_error(missing));
}

TEST_CASE("Bézier text input: errors are located") {
    test::TempDir dir;
    std::string bad = dir.write("b.bezier", "0 0 1 1 2 2 3 3\n0 0 1 1 2 x 3 3\n");
    auto r = test::run({"info", bad});
    CHECK(r.status == 65);
    CHECK(r.err == "splice: " + bad + ":2:11: expected a number, found \"x\"\n");
    std::string short_line = dir.write("s.bezier", "0 0 1 1 2 2 3 3\n\n0 0 1 1 2 2\n");
    auto s = test::run({"info", short_line});
    CHECK(s.status == 65);
    CHECK(s.err.find(":3:12: expected 8 numbers") != std::string::npos);
    // Blank lines separate curves; the reader keeps them apart.
    std::string two = dir.write("t.bezier", "0 0 1 1 2 2 3 3\n\n5 5 6 6 7 7 8 8\n");
    auto t = test::run({"info", two});
    REQUIRE(t.status == 0);
    CHECK(t.out.find("curve 2") != std::string::npos);
}

TEST_CASE("every analysis command's --help has an example") {
    for (const char* c : {"sample", "info", "flatten", "distance"}) {
        auto h = test::run({c, "--help"});
        CHECK(h.status == 0);
        CHECK(h.out.find("Example") != std::string::npos);
        CHECK(h.out.find(std::string("splice ") + c) != std::string::npos);
    }
}

namespace {

// "label VALUE" → VALUE, from the line of `text` that starts with the label (after spaces).
double value_after(const std::string& text, const std::string& label) {
    auto at = text.find(label);
    if (at == std::string::npos) return std::nan("");
    return std::stod(text.substr(at + label.size()));
}

std::string scaled_points(const char* exponent) {
    std::string e = exponent;
    return "1" + e + " 1" + e + "\n-1" + e + " 2" + e + "\n1" + e + " -1" + e + "\n3" + e + " 1" + e + "\n";
}

}  // namespace

// Regression, review 2026-12-12 finding 1: info and sample never finished on
// coordinates around 1e154 (or 1e-160); a measure that truly overflows is exit 65.
TEST_CASE("info and sample finish at every scale, with the unit results scaled") {
    test::TempDir dir;
    auto unit = test::run({"info", dir.write("u.pts", scaled_points(""))}, "", "", 20);
    REQUIRE(unit.status == 0);
    const double len = value_after(unit.out, "arc length");
    auto unit_rows = test::rows(test::run({"sample", dir.file("u.pts"), "--by", "arclength", "--count", "5", "--columns", "x,y,s,k"}).out);
    REQUIRE(unit_rows.size() == 5);
    for (const char* e : {"e154", "e200", "e-160", "e-300"}) {
        CAPTURE(e);
        const double s = std::stod(std::string("1") + e);
        std::string in = dir.write("h.pts", scaled_points(e));
        auto info = test::run({"info", in}, "", "", 20);
        REQUIRE(info.status == 0);
        CHECK(std::fabs(value_after(info.out, "arc length") / (s * len) - 1) < 1e-7);
        CHECK(info.out.find("unbounded") == std::string::npos);
        auto smp = test::run({"sample", in, "--by", "arclength", "--count", "5", "--columns", "x,y,s,k"}, "", "", 20);
        REQUIRE(smp.status == 0);
        auto r = test::rows(smp.out);
        REQUIRE(r.size() == 5);
        for (std::size_t i = 1; i < 5; ++i) {
            CHECK(std::fabs(r[i][2] / (s * unit_rows[i][2]) - 1) < 1e-12);  // s
            CHECK(std::fabs(r[i][0] - s * unit_rows[i][0]) < 1e-9 * s);      // x
            CHECK(std::fabs(r[i][3] * s / unit_rows[i][3] - 1) < 1e-9);      // curvature, degree -1
        }
    }
    // Finite control points whose arc length is above the double range: a clear error, no output.
    std::string huge = dir.write("huge.pts", "basis bezier-spline\n-1.7e308 0\n-0.6e308 0\n0.6e308 0\n1.7e308 0\n");
    auto over = test::run({"info", huge}, "", "", 20);
    CHECK(over.status == 65);
    CHECK(test::one_line_error(over));
    CHECK(over.err.find("arc length is beyond the double range") != std::string::npos);
    auto col = test::run({"sample", huge, "--columns", "x,y,s"}, "", "", 20);
    CHECK(col.status == 65);
    CHECK(test::one_line_error(col));
}

// Regression, review 2026-12-12 finding 3: at 1e-160 flatten gave 24 segments
// (lower bound 53.4) measured 1.68e-161 off with --flatness 1e-163, and exit 0.
TEST_CASE("flatten keeps its guarantee on tiny and huge coordinates") {
    test::TempDir dir;
    for (auto [e, tol] : {std::pair{"e-160", "1e-163"}, std::pair{"e154", "1e151"}, std::pair{"", "1e-3"}}) {
        CAPTURE(e);
        std::string in = dir.write("h.pts", scaled_points(e));
        for (const char* m : {"optimal", "subdivide", "flatness"}) {
            CAPTURE(m);
            auto i = test::run({"flatten", in, "--flatness", tol, "--method", m, "--to", "info"}, "", "", 20);
            REQUIRE(i.status == 0);
            // "curve 1: N segments (lower bound B), worst measured deviation D, tolerance T"
            double n = value_after(i.out, "curve 1: "), bound = value_after(i.out, "lower bound ");
            CHECK(value_after(i.out, "deviation ") <= std::stod(tol));
            CHECK(n >= std::floor(bound));
            CHECK(bound == doctest::Approx(53.3732).epsilon(1e-5));
        }
    }
}

// A measurement reads an SVG arc as the arc: a quarter circle of radius 100
// against the standard cubic of it (kappa 0.5522847498), which is 2.7253e-4·r
// off the circle, is measured that far, not ~0 as through render's 90° pieces
// (which are that same cubic); --tolerance still sets the pieces' limit.
TEST_CASE("distance: SVG arcs are measured as true arcs by default") {
    test::TempDir dir;
    auto svg = [&](const char* name, const char* d) {
        return dir.write(name, std::string("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 200 200\"><path d=\"") + d +
                                   "\"/></svg>");
    };
    std::string arc = svg("arc.svg", "M100 0A100 100 0 0 1 0 100");
    std::string cubic = svg("cubic.svg", "M100 0C100 55.22847498307936 55.22847498307936 100 0 100");
    auto d = test::run({"distance", arc, cubic, "--json"});
    REQUIRE(d.status == 0);
    CHECK(std::fabs(value_after(d.out, "\"distance\": ") - 2.7253e-2) < 1e-5);
    CHECK(test::run({"distance", arc, cubic, "--max-distance", "0.027"}).status == 1);
    // The same arc written with packed flags and as two halves: the same curve.
    std::string halves = svg("halves.svg", "M100 0A100 100 0 0170.71067811865476 70.71067811865476 100 100 0 010 100");
    auto h = test::run({"distance", arc, halves, "--max-distance", "1e-6"});
    CHECK(h.status == 0);
    CHECK(value_after(h.out, "distance ") < 1e-6);
    // --tolerance 1: 90° pieces again, the arc is its standard cubic.
    auto coarse = test::run({"distance", arc, cubic, "--tolerance", "1", "--max-distance", "1e-9"});
    CHECK(coarse.status == 0);
    CHECK(value_after(coarse.out, "distance ") < 1e-9);
}

// The round shapes are arcs too: a <circle>, an <ellipse> and a rounded
// <rect> against the same outlines written with A are the same curves (they
// were 2.7253e-4·r apart: the shapes were read as four standard cubics, the
// arcs as the true arcs), and the circle is the standard cubics' 2.7e-4·r off.
TEST_CASE("distance: circles, ellipses and rounded rects are measured as true arcs") {
    test::TempDir dir;
    auto svg = [&](const char* name, const std::string& body) {
        return dir.write(name, "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 200 200\">" + body + "</svg>");
    };
    std::string shapes = svg("shapes.svg", "<circle cx=\"100\" cy=\"100\" r=\"80\"/><ellipse cx=\"50\" cy=\"60\" rx=\"40\" ry=\"20\"/>"
                                           "<rect x=\"10\" y=\"10\" width=\"50\" height=\"40\" rx=\"10\" ry=\"5\"/>");
    std::string arcs = svg("arcs.svg", "<path d=\"M180 100A80 80 0 0 1 20 100A80 80 0 0 1 180 100Z\"/>"
                                       "<path d=\"M90 60A40 20 0 0 1 10 60A40 20 0 0 1 90 60Z\"/>"
                                       "<path d=\"M20 10H50A10 5 0 0 1 60 15V45A10 5 0 0 1 50 50H20A10 5 0 0 1 10 45V15A10 5 0 0 1 20 10Z\"/>");
    auto d = test::run({"distance", shapes, arcs, "--max-distance", "1e-9"});
    CHECK(d.status == 0);
    CHECK(value_after(d.out, "distance ") < 1e-9);
    // The standard four cubics of the radius-80 circle: 80 × 2.7253e-4 off.
    const double k = 80 * 0.5522847498307936;
    auto num = [](double v) { return std::to_string(v); };
    std::string quads = svg("quads.svg", "<path d=\"M180 100C180 " + num(100 + k) + " " + num(100 + k) + " 180 100 180C" + num(100 - k) +
                                             " 180 20 " + num(100 + k) + " 20 100C20 " + num(100 - k) + " " + num(100 - k) + " 20 100 20C" +
                                             num(100 + k) + " 20 180 " + num(100 - k) + " 180 100Z\"/>");
    std::string circle = svg("circle.svg", "<circle cx=\"100\" cy=\"100\" r=\"80\"/>");
    auto q = test::run({"distance", circle, quads, "--json"});
    REQUIRE(q.status == 0);
    CHECK(std::fabs(value_after(q.out, "\"distance\": ") - 80 * 2.7253e-4) < 1e-4);
}

// Regression, review 2026-12-12 finding 2: the cusp curve was 1.64 from itself.
TEST_CASE("distance: a cusp curve against itself and against a nudged copy") {
    test::TempDir dir;
    std::string cusp = dir.write("cusp.pts", "basis bezier\n0 0\n10 10\n0 10\n10 0\n");
    std::string nudged = dir.write("nudged.pts", "basis bezier\n0 0\n10 10\n0 10\n10.000001 0\n");
    auto self = test::run({"distance", cusp, cusp, "--max-distance", "1e-9"});
    CHECK(self.status == 0);
    CHECK(value_after(self.out, "distance ") < 1e-9);
    auto moved = test::run({"distance", cusp, nudged, "--json"});
    REQUIRE(moved.status == 0);
    CHECK(std::fabs(value_after(moved.out, "\"distance\": ") - 1e-6) < 1e-8);
    std::string big = dir.write("big.pts", "basis bezier\n0 0\n10e160 10e160\n0 10e160\n10e160 0\n");
    auto bself = test::run({"distance", big, big, "--json"});
    REQUIRE(bself.status == 0);
    CHECK(value_after(bself.out, "\"distance\": ") < 1e-12 * 1e161);
    std::string a = dir.write("a.pts", "basis bezier\n-1e308 -1e308\n-1e308 -1e308\n");
    std::string b = dir.write("b.pts", "basis bezier\n1e308 1e308\n1e308 1e308\n");
    auto over = test::run({"distance", a, b});
    CHECK(over.status == 65);
    CHECK(test::one_line_error(over));
}

TEST_CASE("flatten --to svg frames a figure as convert does: 512 px, the viewBox, a y-up flip") {
    // A polyline (degree 1) has the same bounds as curve and as polyline, so the headers must agree exactly.
    for (const std::string orientation : {"", "y-up\n"}) {
        std::string pts = orientation + "basis bezier-spline\ndegree 1\n0 0\n4 3\n6 -1\n";
        auto flat = test::run({"flatten", "--flatness", "0.1", "--to", "svg", "-"}, pts);
        auto conv = test::run({"convert", "-"}, pts);
        REQUIRE(flat.status == 0);
        REQUIRE(conv.status == 0);
        auto header = [](const std::string& svg) {  // the <svg …> and <g …> lines, trailing padding dropped
            std::size_t a = svg.find("<svg"), b = svg.find('>', svg.find("<g", a));
            return svg.substr(a, b + 1 - a);
        };
        CAPTURE(orientation);
        CHECK(header(flat.out) == header(conv.out));
        CHECK(header(flat.out).find("width=\"512\"") != std::string::npos);
        CHECK((header(flat.out).find("matrix(1 0 0 -1") != std::string::npos) == !orientation.empty());
    }
}

// Issue 22: a file written with 3 decimals has a tiny kink at every joint;
// optimal chords pass them (the exact check decides) instead of stopping at
// each, while a true corner stays a vertex.
TEST_CASE("flatten --method optimal crosses the kinks rounding leaves, keeps real corners") {
    test::TempDir dir;
    // A C1 chain of 2000 cubics (Catmull-Rom handles) along a smooth random
    // walk, written as Bézier text with 3 decimals.
    std::mt19937_64 rng(7);
    std::normal_distribution<double> turn(0.0, 0.35);
    std::uniform_real_distribution<double> step(3, 9);
    std::vector<splice::Vec2> p;
    splice::Vec2 at{500, 500};
    double heading = 0;
    for (int i = 0; i < 2003; ++i) {
        p.push_back(at);
        heading += turn(rng);
        at = at + step(rng) * splice::Vec2{std::cos(heading), std::sin(heading)};
    }
    std::string text;
    char line[256];
    for (std::size_t i = 1; i + 2 < p.size(); ++i) {
        splice::Vec2 a = p[i], b = p[i] + (p[i + 1] - p[i - 1]) / 6.0, c = p[i + 1] - (p[i + 2] - p[i]) / 6.0, d = p[i + 1];
        std::snprintf(line, sizeof line, "%.3f %.3f %.3f %.3f %.3f %.3f %.3f %.3f\n", a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y);
        text += line;
    }
    std::string in = dir.write("rounded.bezier", text);
    auto info = [&](const char* method) {
        auto r = test::run({"flatten", in, "--flatness", "0.1", "--method", method, "--to", "info"});
        REQUIRE(r.status == 0);
        // "curve 1: N segments (lower bound B), worst measured deviation D, tolerance 0.1, …"
        auto colon = r.out.find(": ");
        REQUIRE(colon != std::string::npos);
        double segments = std::stod(r.out.substr(colon + 2));
        auto b = r.out.find("lower bound ");
        auto d = r.out.find("deviation ");
        REQUIRE(b != std::string::npos);
        REQUIRE(d != std::string::npos);
        CHECK(std::stod(r.out.substr(d + 10)) <= 0.1);
        return segments / std::stod(r.out.substr(b + 12));
    };
    double optimal = info("optimal");
    CHECK(optimal <= 1.10);
    CHECK(info("subdivide") > optimal);

    // Two straight lines meeting at 30 degrees: the corner is a vertex.
    std::string corner = dir.write("corner.bezier", "0 0 10 0 20 0 30 0\n30 0 38.66 5 47.32 10 55.98 15\n");
    auto r = test::run({"flatten", corner, "--flatness", "0.1"});
    REQUIRE(r.status == 0);
    auto rows = test::rows(r.out);
    bool has = false;
    for (const auto& v : rows) has = has || (v.size() == 2 && v[0] == 30 && v[1] == 0);
    CHECK(has);
}

// The corner rule's edge (README: a turn above TOL/ℓ, ℓ the longer chord of the
// two cubics, clamped to [1e-6, 0.1] rad, is a corner): two straight cubics of
// length ℓ turning by θ. Just below the limit one chord passes the joint (it is
// ℓ·sin(θ/2) ≈ TOL/2 from it at most); just above it, the joint is a vertex.
TEST_CASE("flatten --method optimal: a turn just above TOL/l is a vertex, just below it is crossed") {
    test::TempDir dir;
    auto segments = [&](double l, double theta) {
        const double c = std::cos(theta), s = std::sin(theta);
        char text[512];
        std::snprintf(text, sizeof text, "0 0 %.17g 0 %.17g 0 %.17g 0\n%.17g 0 %.17g %.17g %.17g %.17g %.17g %.17g\n", l / 3,
                      2 * l / 3, l, l, l + c * l / 3, s * l / 3, l + 2 * c * l / 3, 2 * s * l / 3, l + c * l, s * l);
        std::string in = dir.write("turn.bezier", text);
        auto r = test::run({"flatten", in, "--flatness", "0.1", "--method", "optimal", "--to", "info"});
        REQUIRE(r.status == 0);
        CHECK(std::stod(r.out.substr(r.out.find("deviation ") + 10)) <= 0.1);
        return std::stoi(r.out.substr(r.out.find(": ") + 2));
    };
    // ℓ = 10: the limit is TOL/ℓ = 0.01 rad
    CHECK(segments(10, 0.0099) == 1);
    CHECK(segments(10, 0.0101) == 2);
    // ℓ = 0.5: TOL/ℓ = 0.2 is clamped to 0.1 rad
    CHECK(segments(0.5, 0.099) == 1);
    CHECK(segments(0.5, 0.101) == 2);
}

// Issue 22 part 3: flatten writes each vertex on the coarsest decimal grid
// that moves it by at most 1% of TOL (here 0.001 at TOL 0.1: at most 3
// decimals), and aims at TOL minus that move, so that the polyline written is
// still within TOL: `splice distance` measures it against the curve (as a
// degree-1 spline); --precision 17 writes the vertices as computed.
TEST_CASE("flatten writes short vertices that stay within TOL") {
    test::TempDir dir;
    std::string in = dir.write("c.pts", "10 80\n40 20\n90 30\n120 90\n170 100\n200 40\n230 60.5\n");
    auto decimals = [](const std::string& text) {  // the most digits after a point in any number
        std::size_t most = 0, run = 0;
        bool frac = false;
        for (char ch : text) {
            if (ch == '.') frac = true, run = 0;
            else if (frac && ch >= '0' && ch <= '9') most = std::max(most, ++run);
            else frac = false;
        }
        return most;
    };
    for (const std::string m : {"optimal", "subdivide", "flatness"}) {
        CAPTURE(m);
        auto t = test::run({"flatten", in, "--flatness", "0.1", "--method", m});
        REQUIRE(t.status == 0);
        CHECK(decimals(t.out) <= 3);
        CHECK(decimals(t.out) >= 1);
        auto r = test::rows(t.out);
        REQUIRE(r.size() > 10);
        CHECK(r.front() == std::vector<double>{10, 80});
        CHECK(r.back() == std::vector<double>{230, 60.5});
        std::string poly = dir.write("p.pts", "basis bezier-spline\ndegree 1\n" + t.out);
        auto d = test::run({"distance", in, poly, "--max-distance", "0.1"});
        CHECK(d.status == 0);
        if (m == "optimal") CHECK(value_after(d.out, "distance ") > 0.09);  // its chords use TOL, not a safe fraction
        auto info = test::run({"flatten", in, "--flatness", "0.1", "--method", m, "--to", "info"});
        REQUIRE(info.status == 0);
        CHECK(value_after(info.out, "deviation ") <= 0.1);
        auto exact = test::run({"flatten", in, "--flatness", "0.1", "--method", m, "--precision", "17"});
        REQUIRE(exact.status == 0);
        CHECK(decimals(exact.out) > 6);
    }
    // TOL 0.025: grid_error(10^-3) = 7.1e-4 is over 1% of it, so 4 decimals.
    auto fine = test::run({"flatten", in, "--flatness", "0.025"});
    REQUIRE(fine.status == 0);
    CHECK(decimals(fine.out) == 4);
}
