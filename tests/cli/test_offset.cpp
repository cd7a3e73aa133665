// splice offset through the real binary: formats, the measured error against
// `splice distance`, the sign, outlines, option checks and one-line errors.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "support.hpp"

namespace {

const std::string kLine = "basis bezier\n0 0\n10 0\n";
const std::string kCurve = "basis catmull-rom\n0 60\n30 10\n70 50\n100 0\n140 40\n160 90\n";

bool all_finite(const std::string& bezier) {
    for (const auto& r : test::rows(bezier))
        for (double v : r)
            if (!std::isfinite(v)) return false;
    return bezier.find("nan") == std::string::npos && bezier.find("inf") == std::string::npos;
}

}  // namespace

TEST_CASE("offset: left of travel when y is up, every output format") {
    auto r = test::run({"offset", "--distance", "2", "--tolerance", "0.01", "--to", "bezier"}, kLine);
    REQUIRE(r.status == 0);
    auto c = test::rows(r.out);
    REQUIRE(c.size() == 1);
    CHECK(c[0][1] == 2);
    CHECK(c[0][7] == 2);
    for (const char* to : {"svg", "path", "json"}) {
        auto t = test::run({"offset", "--distance", "-2", "--tolerance", "0.01", "--to", to}, kLine);
        CHECK(t.status == 0);
        CHECK_FALSE(t.out.empty());
    }
    auto j = test::run({"offset", "--distance", "2", "--tolerance", "0.01", "--to", "json"}, kCurve);
    CHECK(j.out.find("\"tolerance\"") != std::string::npos);
    CHECK(j.out.find("\"max_error\"") != std::string::npos);
}

TEST_CASE("offset: -v reports the measured error, within TOL, as splice distance measures it") {
    test::TempDir tmp;
    std::string dir = tmp.path();
    tmp.write("c.pts", kCurve);
    auto fine = test::run({"offset", dir + "/c.pts", "--distance", "6", "--tolerance", "1e-6", "--to", "bezier",
                           "-o", dir + "/fine.bezier"});
    REQUIRE(fine.status == 0);
    for (const char* tol : {"0.1", "0.01", "0.001"}) {
        auto r = test::run({"offset", dir + "/c.pts", "--distance", "6", "--tolerance", tol, "--to", "bezier", "-v",
                            "-o", dir + "/o.bezier"});
        REQUIRE(r.status == 0);
        CHECK(r.err.find("worst error") != std::string::npos);
        auto d = test::run({"distance", dir + "/o.bezier", dir + "/fine.bezier", "--max-distance",
                            std::to_string(std::stod(tol) + 1e-6)});
        CAPTURE(tol);
        CAPTURE(d.out);
        CHECK(d.status == 0);
    }
}

TEST_CASE("offset: loops removed unless --keep-loops, never NaN") {
    // A tight turn offset inwards by more than its curvature radius.
    std::string tight = "basis bezier\n0 0\n120 0\n-40 60\n80 60\n";
    auto trimmed = test::run({"offset", "--distance", "15", "--tolerance", "0.01", "--to", "bezier"}, tight);
    auto kept = test::run({"offset", "--distance", "15", "--tolerance", "0.01", "--to", "bezier", "--keep-loops"}, tight);
    REQUIRE(trimmed.status == 0);
    REQUIRE(kept.status == 0);
    CHECK(test::rows(trimmed.out).size() < test::rows(kept.out).size());
    CHECK(all_finite(trimmed.out));
    CHECK(all_finite(kept.out));
    // Cusps, repeated points, a single point, huge and tiny coordinates (distance and
    // tolerance scaled with them).
    struct In {
        std::string text;
        double scale;
    };
    for (const In& in : {In{"basis bezier\n0 0\n1 1\n0 1\n1 0\n", 1}, In{"basis bezier\n0 0\n0 0\n0 0\n5 5\n", 1},
                         In{"basis bezier\n3 3\n3 3\n3 3\n3 3\n", 1},
                         In{"basis bezier\n0 0\n3e150 0\n3e150 1e150\n0 1e150\n", 1e150},
                         In{"basis bezier\n0 0\n3e-150 0\n3e-150 1e-150\n0 1e-150\n", 1e-150}}) {
        for (double d : {0.5, -3.0, 0.0}) {
            std::string ds = std::to_string(d * in.scale), tol = std::to_string(0.01 * in.scale);
            if (in.scale != 1) {
                std::ostringstream a, b;
                a << d * in.scale;
                b << 0.01 * in.scale;
                ds = a.str(), tol = b.str();
            }
            auto r = test::run({"offset", "--distance", ds, "--tolerance", tol, "--to", "bezier"}, in.text, "", 60);
            CAPTURE(in.text);
            CAPTURE(ds);
            CHECK(r.status == 0);
            CHECK(all_finite(r.out));
            if (d == 0) continue;
            auto o = test::run({"offset", "--distance", ds, "--tolerance", tol, "--outline", "--cap", "round", "--to", "bezier"},
                               in.text, "", 60);
            CHECK(o.status == 0);
            CHECK(all_finite(o.out));
        }
    }
    // A tolerance finer than doubles resolve at that scale is refused.
    auto fine = test::run({"offset", "--distance", "1", "--tolerance", "0.01"}, "basis bezier\n0 0\n3e150 0\n3e150 1e150\n0 1e150\n");
    CHECK(fine.status == 64);
    CHECK(test::one_line_error(fine));
}

TEST_CASE("offset --outline: closed loops, filled in its SVG") {
    auto r = test::run({"offset", "--distance", "1", "--tolerance", "0.001", "--outline", "--to", "bezier"}, kLine);
    REQUIRE(r.status == 0);
    auto c = test::rows(r.out);
    REQUIRE(c.size() == 4);  // butt caps: a 10 × 2 rectangle
    CHECK(c.back()[6] == c.front()[0]);
    CHECK(c.back()[7] == c.front()[1]);
    auto closed = test::run({"offset", "--distance", "2", "--tolerance", "0.01", "--outline", "--closed", "--to", "path"},
                            kCurve);
    REQUIRE(closed.status == 0);
    CHECK(std::count(closed.out.begin(), closed.out.end(), 'M') == 2);  // two loops
    CHECK(std::count(closed.out.begin(), closed.out.end(), 'Z') == 2);
    auto svg = test::run({"offset", "--distance", "2", "--tolerance", "0.01", "--outline"}, kCurve);
    CHECK(svg.out.find("fill=\"#000000\"") != std::string::npos);
    CHECK(svg.out.find("stroke=\"none\"") != std::string::npos);
}

TEST_CASE("offset: usage and data errors are one line with a sysexits status") {
    auto no_tol = test::run({"offset", "--distance", "2"}, kLine);
    CHECK(no_tol.status == 64);
    CHECK(test::one_line_error(no_tol));
    auto join = test::run({"offset", "--distance", "2", "--tolerance", "0.1", "--join", "round"}, kLine);
    CHECK(join.status == 64);
    CHECK(test::one_line_error(join));
    auto keep = test::run({"offset", "--distance", "2", "--tolerance", "0.1", "--outline", "--keep-loops"}, kLine);
    CHECK(keep.status == 64);
    auto dash = test::run({"offset", "--distance", "2", "--tolerance", "0.1", "--outline", "--dash", "0,0"}, kLine);
    CHECK(dash.status == 64);
    CHECK(test::one_line_error(dash));
    auto nan = test::run({"offset", "--distance", "nan", "--tolerance", "0.1"}, kLine);
    CHECK(nan.status != 0);
    auto missing = test::run({"offset", "/nonexistent/c.pts", "--distance", "2", "--tolerance", "0.1"});
    CHECK(missing.status == 66);
    CHECK(test::one_line_error(missing));
    auto bad = test::run({"offset", "--distance", "2", "--tolerance", "0.1"}, "basis bezier\n0 0\n1 x\n");
    CHECK(bad.status == 65);
    CHECK(test::one_line_error(bad));
}
