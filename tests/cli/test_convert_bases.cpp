// The bases end to end through the real binary: every example of
// docs/bases.md (the files in examples/bases/) converts with every output
// format; --tolerance, --verbose, the accuracy in JSON; the circle / ellipse /
// arc generators; usage errors.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "support.hpp"

namespace {

const std::string kExamples = std::string(SPLICE_SOURCE_DIR) + "/examples/bases/";

const char* const kFiles[] = {"bezier.pts",    "interpolating.pts",    "interpolating-clamped.pts",
                              "hermite.pts",   "cardinal.pts",         "kochanek-bartels.pts",
                              "nurbs-circle.pts", "bspline-knots.pts", "rational-bezier.pts"};

// Every number after `"key": ` in a JSON text.
std::vector<double> json_numbers(const std::string& json, const std::string& key) {
    std::vector<double> v;
    std::string k = "\"" + key + "\": ";
    for (std::size_t at = json.find(k); at != std::string::npos; at = json.find(k, at + 1))
        v.push_back(std::strtod(json.c_str() + at + k.size(), nullptr));
    return v;
}

// The cubics of `--to bezier` output.
std::vector<std::vector<double>> cubics(const std::string& text) {
    std::vector<std::vector<double>> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream l(line);
        std::vector<double> c;
        double x;
        while (l >> x) c.push_back(x);
        if (c.size() == 8) out.push_back(c);
    }
    return out;
}

}  // namespace

TEST_CASE("every basis example converts with every output format") {
    for (const char* f : kFiles) {
        for (const char* to : {"svg", "path", "bezier", "json"}) {
            CAPTURE(f);
            CAPTURE(to);
            auto r = test::run({"convert", "--to", to, kExamples + f});
            CHECK(r.status == 0);
            CHECK(r.err.empty());
            CHECK(!r.out.empty());
            if (std::string(to) == "svg") CHECK(r.out.find("<path d=\"M") != std::string::npos);
            // Approximated bases carry their measured error in JSON; exact ones do not.
            bool approximated = std::string(f) == "bezier.pts" || std::string(f) == "nurbs-circle.pts" ||
                                std::string(f) == "rational-bezier.pts";
            if (std::string(to) == "json") CHECK((r.out.find("\"max_error\": ") != std::string::npos) == approximated);
        }
    }
}

TEST_CASE("--verbose prints the tolerance and the measured worst error; json carries them") {
    auto r = test::run({"convert", "--verbose", "--tolerance", "0.01", "--to", "json", kExamples + "bezier.pts"});
    REQUIRE(r.status == 0);
    CHECK(r.err.rfind("splice: curve 1 (bezier): ", 0) == 0);
    CHECK(r.err.find(" segments, tolerance 0.01, worst error ") != std::string::npos);
    auto tol = json_numbers(r.out, "tolerance"), err = json_numbers(r.out, "max_error");
    REQUIRE(tol.size() == 1);
    REQUIRE(err.size() == 1);
    CHECK(tol[0] == 0.01);
    CHECK(err[0] > 0);
    CHECK(err[0] <= 0.01);
    // Smaller tolerance, more segments, still within it.
    auto fine = test::run({"convert", "--tolerance", "1e-5", "--to", "json", kExamples + "bezier.pts"});
    REQUIRE(fine.status == 0);
    CHECK(json_numbers(fine.out, "max_error")[0] <= 1e-5);
    CHECK(cubics(test::run({"convert", "--tolerance", "1e-5", "--to", "bezier", kExamples + "bezier.pts"}).out).size() >
          cubics(test::run({"convert", "--tolerance", "0.01", "--to", "bezier", kExamples + "bezier.pts"}).out).size());
    // Exact bases: no tolerance and no error in JSON, "exact" under --verbose.
    auto e = test::run({"convert", "-v", "--to", "json", kExamples + "interpolating.pts"});
    REQUIRE(e.status == 0);
    CHECK(json_numbers(e.out, "tolerance").empty());
    CHECK(json_numbers(e.out, "max_error").empty());
    CHECK(e.err == "splice: curve 1 (interpolating): 4 segments, exact\n");
}

TEST_CASE("the default tolerance is 1e-3 of the bounding-box diagonal; the NURBS circle is four cubics") {
    auto r = test::run({"convert", "-v", "--to", "bezier", kExamples + "nurbs-circle.pts"});
    REQUIRE(r.status == 0);
    // Radius 50: diagonal 100√2, tolerance 0.141421.
    CHECK(r.err.find("tolerance 0.141421,") != std::string::npos);
    auto c = cubics(r.out);
    REQUIRE(c.size() == 4);
    double worst = 0;
    for (auto& q : c)
        for (int k = 0; k <= 200; ++k) {
            double u = k / 200.0, s = 1 - u;
            double b[4] = {s * s * s, 3 * u * s * s, 3 * u * u * s, u * u * u};
            double x = 0, y = 0;
            for (int i = 0; i < 4; ++i) x += b[i] * q[2 * i], y += b[i] * q[2 * i + 1];
            worst = std::max(worst, std::fabs(std::hypot(x, y) - 50));
        }
    CHECK(worst <= 0.141421);
    CHECK(worst / 50 == doctest::Approx(2.7253e-4).epsilon(0.01));
}

TEST_CASE("--circle, --ellipse and --arc generate curves; their radial error is reported") {
    auto r = test::run({"convert", "--circle", "10,20,5", "--to", "json"});
    REQUIRE(r.status == 0);
    CHECK(r.out.find("\"name\": \"circle\", \"basis\": \"bezier-spline\", \"closed\": true") != std::string::npos);
    auto err = json_numbers(r.out, "max_error");
    REQUIRE(err.size() == 1);
    CHECK(err[0] / 5 == doctest::Approx(2.7253e-4).epsilon(1e-4));
    auto p = test::run({"convert", "--circle", "0,0,1", "--to", "path"});
    CHECK(p.out.rfind("M1 0 C1 0.552284749830793", 0) == 0);
    CHECK(p.out.find(" Z\n") != std::string::npos);
    auto e = test::run({"convert", "--ellipse", "0,0,4,2", "--to", "bezier"});
    REQUIRE(e.status == 0);
    CHECK(cubics(e.out).size() == 4);
    auto a = test::run({"convert", "--arc", "0,0,2,0,180", "--to", "path"});
    REQUIRE(a.status == 0);
    // Two quarter arcs of radius 2: handles 2k long, k = 4/3 (√2 − 1); axis points exact.
    auto q = cubics(test::run({"convert", "--arc", "0,0,2,0,180", "--to", "bezier"}).out);
    REQUIRE(q.size() == 2);
    const double h = 2 * 4.0 / 3.0 * (std::sqrt(2.0) - 1);
    const double want[2][8] = {{2, 0, 2, h, h, 2, 0, 2}, {0, 2, -h, 2, -2, h, -2, 0}};
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 8; ++j) CHECK(q[i][j] == doctest::Approx(want[i][j]).epsilon(1e-14));
    CHECK(a.out.rfind("M2 0 C2 ", 0) == 0);
    CHECK(a.out.find(" 0 2 C") != std::string::npos);
    CHECK(a.out.substr(a.out.size() - 6) == " -2 0\n");
    auto svg = test::run({"convert", "--circle", "0,0,1"});
    CHECK(svg.status == 0);
    CHECK(svg.out.find("<svg") != std::string::npos);
}

TEST_CASE("usage errors of the new options exit 64 with one line") {
    struct Case {
        std::vector<std::string> args;
        const char* message;
    };
    const Case cases[] = {
        {{"convert", "--tolerance", "0", "-"}, "splice: --tolerance: expected a positive number, found 0\n"},
        {{"convert", "--tolerance", "abc", "-"}, "splice: --tolerance: expected a positive number, found abc\n"},
        {{"convert", "--circle", "0,0,-1"}, "splice: --circle: the radius must be positive\n"},
        {{"convert", "--arc", "0,0,1,0,0"}, "splice: --arc: the sweep end − start must be non-zero and at most 360 degrees\n"},
        {{"convert", "--circle", "0,0,1", kExamples + "bezier.pts"}, nullptr},
        {{"convert", "--circle", "1,2"}, nullptr},
    };
    for (const Case& c : cases) {
        CAPTURE(c.args.back());
        auto r = test::run(c.args, "0 0\n1 1\n");
        CHECK(r.status == 64);
        CHECK(r.out.empty());
        if (c.message) CHECK(r.err.rfind(c.message, 0) == 0);
        else CHECK(r.err.rfind("splice: ", 0) == 0);
    }
}

TEST_CASE("--ends not-a-knot and --basis interpolating through the command line") {
    auto r = test::run({"convert", "--basis", "interpolating", "--ends", "not-a-knot", "--to", "bezier"},
                       "0 0\n1 2\n3 1\n4 3\n5 0\n");
    REQUIRE(r.status == 0);
    auto c = cubics(r.out);
    REQUIRE(c.size() == 4);
    // Not-a-knot: the first two cubics are one polynomial, so the third derivative agrees at P1.
    auto d3 = [](const std::vector<double>& q, int axis) {
        return 6 * (q[6 + axis] - q[axis] + 3 * (q[2 + axis] - q[4 + axis]));
    };
    CHECK(d3(c[0], 0) == doctest::Approx(d3(c[1], 0)));
    CHECK(d3(c[0], 1) == doctest::Approx(d3(c[1], 1)));
    auto bad = test::run({"convert", "--basis", "bspline", "--ends", "natural", "--to", "path"}, "0 0\n1 1\n2 0\n3 1\n");
    CHECK(bad.status == 64);
    CHECK(bad.err == "splice: --ends: ends natural, clamped and not-a-knot are for the interpolating basis; bspline "
                     "takes interpolate or free\n");
}

TEST_CASE("a weight column on a basis without one fails at its line, with nothing written") {
    test::TempDir dir;
    std::string in = dir.write("w.pts", "basis catmull-rom\n0 0\n1 1 0.5\n2 0\n");
    auto r = test::run({"convert", in, "-o", dir.file("w.svg")});
    CHECK(r.status == 65);
    CHECK(r.err == "splice: " + in + ":3:5: expected 2 numbers per point, found 3 (\"0.5\")\n");
    CHECK(dir.list() == std::vector<std::string>{"w.pts"});
}
