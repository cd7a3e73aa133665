// sample, info, flatten, distance through the real binary: output, exit codes, one-line errors.
#include <doctest/doctest.h>

#include <cmath>
#include <sstream>

#include "support.hpp"

namespace {

std::vector<std::vector<double>> rows(const std::string& text) {
    std::vector<std::vector<double>> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::istringstream ls(line);
        std::vector<double> r;
        double v;
        while (ls >> v) r.push_back(v);
        out.push_back(r);
    }
    return out;
}

bool one_line_error(const test::Run& r) {
    return r.out.empty() && r.err.rfind("splice: ", 0) == 0 && r.err.find('\n') == r.err.size() - 1;
}

// A straight cubic whose speed is far from uniform: x(u) = 3u(1-u)² + 6u²(1-u) + 10u³.
const std::string kUneven = "basis bezier\n0 0\n1 0\n2 0\n10 0\n";
const std::string kTwoPieces = "basis bezier-spline\n0 0\n1 2\n2 2\n3 1\n4 0\n5 1\n6 3\n";

}  // namespace

TEST_CASE("sample --by parameter and --by arclength") {
    auto p = test::run({"sample", "--count", "3"}, kUneven);
    REQUIRE(p.status == 0);
    auto r = rows(p.out);
    REQUIRE(r.size() == 3);
    CHECK(r[1][0] == doctest::Approx(2.375));  // (3·1 + 3·2 + 10)/8
    auto a = test::run({"sample", "--count", "5", "--by", "arclength", "--columns", "x,s"}, kUneven);
    REQUIRE(a.status == 0);
    r = rows(a.out);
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
    CHECK(j.out == "{\"columns\": [\"x\", \"y\"], \"curves\": [\n  {\"name\": \"\", \"rows\": [\n    [0,0],\n    [6,3]\n  ]}\n]}\n");
}

TEST_CASE("sample --function: theta(t) and the non-function error") {
    auto f = test::run({"sample", "--function", "0,3,6"}, kTwoPieces);
    REQUIRE(f.status == 0);
    CHECK(f.out == "0 0\n3 1\n6 3\n");
    // Segment 2 runs back in x (4 → 2 → 5 → 6 keeps x turning back after 4).
    auto bad = test::run({"sample", "--function", "1"}, "basis bezier-spline\n0 0\n1 1\n2 1\n3 0\n5 1\n2 2\n6 3\n");
    CHECK(bad.status == 65);
    CHECK(one_line_error(bad));
    CHECK(bad.err.find("segment 2") != std::string::npos);
    auto range = test::run({"sample", "--function", "7"}, kTwoPieces);
    CHECK(range.status == 64);
    CHECK(one_line_error(range));
}

TEST_CASE("sample usage errors") {
    CHECK(test::run({"sample", "--at", "0.5,2"}, kUneven).status == 64);
    CHECK(test::run({"sample", "--count", "3", "--step", "0.1"}, kUneven).status == 64);
    CHECK(test::run({"sample", "--count", "1"}, kUneven).status == 64);
    CHECK(test::run({"sample", "--columns", "x,q"}, kUneven).status == 64);
    auto missing = test::run({"sample", "/nonexistent/x.pts"});
    CHECK(missing.status == 66);
    CHECK(one_line_error(missing));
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
    auto t = test::run({"flatten", in, "--tolerance", "0.5"});
    REQUIRE(t.status == 0);
    auto r = rows(t.out);
    CHECK(r.size() > 5);
    CHECK(r.front() == std::vector<double>{10, 80});
    CHECK(r.back() == std::vector<double>{200, 40});
    for (const char* m : {"optimal", "subdivide", "flatness"}) {
        auto i = test::run({"flatten", in, "--tolerance", "0.05", "--method", m, "--to", "info"});
        REQUIRE(i.status == 0);
        // "worst measured deviation D, tolerance 0.05"
        auto at = i.out.find("deviation ");
        REQUIRE(at != std::string::npos);
        CHECK(std::stod(i.out.substr(at + 10)) <= 0.05);
    }
    auto s = test::run({"flatten", in, "--tolerance", "1", "--to", "svg", "-o", dir.file("o.svg")});
    REQUIRE(s.status == 0);
    CHECK(test::slurp(dir.file("o.svg")).find("<polyline points=\"10,80 ") != std::string::npos);
    CHECK(test::run({"flatten", in}).status == 64);  // --tolerance is required
    auto zero = test::run({"flatten", in, "--tolerance", "0"});
    CHECK(zero.status == 64);
    CHECK(one_line_error(zero));
    auto v = test::run({"flatten", in, "--tolerance", "0.1", "-v"});
    CHECK(v.err.find("worst measured deviation") != std::string::npos);
}

TEST_CASE("distance: a curve against its own Bézier text, and a moved copy") {
    test::TempDir dir;
    std::string pts = dir.write("c.pts", "curve one\n10 80\n40 20\n90 30\n120 90\ncurve two\n0 0\n5 5\n10 0\n15 5\n");
    auto conv = test::run({"convert", "--to", "bezier", pts});
    REQUIRE(conv.status == 0);
    std::string bez = dir.write("c.bezier", conv.out);
    auto same = test::run({"distance", pts, bez, "--tolerance", "1e-9"});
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
    auto far = test::run({"distance", bez, mv, "--tolerance", "0.01"});
    CHECK(far.status == 1);
    auto d = test::run({"distance", bez, mv, "--json"});
    REQUIRE(d.status == 0);
    auto at = d.out.find("\"distance\": ");
    REQUIRE(at != std::string::npos);
    CHECK(std::fabs(std::stod(d.out.substr(at + 12)) - 0.02) < 1e-9);
    CHECK(test::run({"distance", bez, mv, "--tolerance", "0.03"}).status == 0);
    auto missing = test::run({"distance", bez, dir.file("none.pts")});
    CHECK(missing.status == 66);
    CHECK(one_line_error(missing));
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
