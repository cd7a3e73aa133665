// splice fit through the real binary: inputs, outputs, the --to pts round
// trip, the guarantee against an SVG path, located errors, atomic output.
#include <doctest/doctest.h>

#include <cmath>
#include <sstream>
#include <tuple>

#include "support.hpp"

namespace {

// A smooth wave with a little deterministic jitter, x y per line.
std::string wave(int n, double jitter = 0.05) {
    std::ostringstream s;
    s.precision(17);
    for (int i = 0; i < n; ++i) {
        double t = i * 0.05;
        s << t * 10 << ' ' << 20 * std::sin(t) + jitter * std::sin(i * 12.9898) << '\n';
    }
    return s.str();
}

std::string ring(int n) {
    std::ostringstream s;
    s.precision(17);
    for (int i = 0; i < n; ++i) {
        double a = 2 * 3.141592653589793 * i / n;
        s << 50 * std::cos(a) << ' ' << 50 * std::sin(a) << '\n';
    }
    return s.str();
}

}  // namespace

TEST_CASE("fit: points in, few cubics out, -v reports segments and the worst distance") {
    auto r = test::run({"fit", "--tolerance", "0.2", "--to", "bezier", "-v"}, wave(200));
    REQUIRE(r.status == 0);
    CHECK(r.err.find("segments, worst measured distance") != std::string::npos);
    std::size_t lines = 0;
    std::istringstream in(r.out);
    for (std::string l; std::getline(in, l);) lines += !l.empty();
    CHECK(lines >= 1);
    CHECK(lines <= 12);
    // The guarantee, checked by `splice distance` (the fit's points-side is
    // part of the full Hausdorff distance between the fit and the polyline only
    // one way, so this checks the curve against the points as a dense polyline).
    test::TempDir d;
    std::string pts = d.write("w.txt", wave(200));
    std::string poly = d.write("w.pts", "basis bspline\ndegree 1\n" + wave(200));
    REQUIRE(test::run({"fit", pts, "--tolerance", "0.2", "--to", "bezier", "-o", d.file("w.bezier")}).status == 0);
    auto dist = test::run({"distance", d.file("w.bezier"), poly, "--max-distance", "0.2"});
    CHECK(dist.status == 0);
}

TEST_CASE("fit --to json has tolerance and max_error; --json too") {
    for (auto args : {std::vector<std::string>{"fit", "--tolerance", "0.5", "--to", "json"},
                      std::vector<std::string>{"fit", "--tolerance", "0.5", "--json"}}) {
        auto r = test::run(args, wave(100));
        REQUIRE(r.status == 0);
        CHECK(r.out.find("\"tolerance\": 0.5") != std::string::npos);
        CHECK(r.out.find("\"max_error\": ") != std::string::npos);
    }
}

TEST_CASE("fit --to pts: convert of the file gives the same curve") {
    test::TempDir d;
    std::string open = d.write("open.txt", wave(300, 0.3));
    std::string loop = d.write("loop.txt", ring(120));
    for (std::string k : {"g1", "c1", "c2"}) {
        for (bool closed : {false, true}) {
            INFO("continuity " << k << (closed ? " closed" : " open"));
            std::vector<std::string> base{"fit", closed ? loop : open, "--tolerance", "0.1", "--continuity", k};
            if (closed) base.push_back("--closed");
            auto direct = base, via = base;
            direct.insert(direct.end(), {"--to", "bezier"});
            via.insert(via.end(), {"--to", "pts", "-o", d.file("fit.pts")});
            auto a = test::run(direct);
            REQUIRE(a.status == 0);
            REQUIRE(test::run(via).status == 0);
            std::string text = test::slurp(d.file("fit.pts"));
            CHECK(text.find(k == "c2" ? "basis bspline" : "basis bezier-spline") != std::string::npos);
            if (k == "c2" && !closed) CHECK(text.find("knots") != std::string::npos);
            if (closed) CHECK(text.find("closed") != std::string::npos);
            auto b = test::run({"convert", d.file("fit.pts"), "--to", "bezier"});
            REQUIRE(b.status == 0);
            CHECK(a.out == b.out);
            // The output extension picks pts too.
            auto c = base;
            c.insert(c.end(), {"-o", d.file("again.pts")});
            REQUIRE(test::run(c).status == 0);
            CHECK(test::slurp(d.file("again.pts")) == text);
        }
    }
}

TEST_CASE("fit: closed input is closed (Z), from --closed or a closed .pts curve") {
    auto a = test::run({"fit", "--tolerance", "0.05", "--closed", "--to", "path"}, ring(100));
    REQUIRE(a.status == 0);
    CHECK(a.out.find('Z') != std::string::npos);
    auto b = test::run({"fit", "--tolerance", "0.05", "--to", "path"}, "closed\n" + ring(100));
    REQUIRE(b.status == 0);
    CHECK(b.out == a.out);
    // Each .pts curve on its own; the basis is not applied (two points suit no cubic basis).
    auto c = test::run({"fit", "--tolerance", "0.1", "--to", "path"},
                       "basis bspline\ncurve a\n0 0\n10 0\ncurve b\n5 5\n");
    REQUIRE(c.status == 0);
    CHECK(std::count(c.out.begin(), c.out.end(), '\n') == 2);
}

TEST_CASE("fit: --corner decides what stays a corner") {
    std::string vee = "0 0\n5 0\n10 0\n12 4\n14 8\n";  // a 63° turn
    auto sharp = test::run({"fit", "--tolerance", "0.01", "--to", "bezier"}, vee);
    REQUIRE(sharp.status == 0);
    CHECK(std::count(sharp.out.begin(), sharp.out.end(), '\n') == 2);  // two lines meeting at the corner
    auto smooth = test::run({"fit", "--tolerance", "0.01", "--corner", "180", "--to", "bezier"}, vee);
    REQUIRE(smooth.status == 0);
    CHECK(smooth.out != sharp.out);  // a G1 joint there: the turn rounded within 0.01
}

TEST_CASE("fit: an SVG path simplified within the tolerance of the original path") {
    test::TempDir d;
    std::string svg = d.write("in.svg",
                              "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 200 200'>"
                              "<path id='p' d='M10 10 L100 10 A50 50 0 0 1 100 110 C60 150 20 80 10 10 Z M150 150 Q180 120 190 190'/>"
                              "<circle id='c' cx='150' cy='50' r='30'/></svg>");
    for (std::string tol : {"0.5", "0.05"}) {
        auto r = test::run({"fit", svg, "--tolerance", tol, "--to", "bezier", "-o", d.file("fit.bezier")});
        REQUIRE(r.status == 0);
        // distance reads the arc as cubics within --tolerance (its default, 2.7e-4 × r, is coarser than TOL)
        auto m = test::run({"distance", svg, d.file("fit.bezier"), "--max-distance", tol, "--tolerance", "1e-7"});
        INFO(m.out);
        CHECK(m.status == 0);
    }
    auto p = test::run({"fit", svg, "--tolerance", "0.1", "--to", "path"});
    REQUIRE(p.status == 0);
    CHECK(std::count(p.out.begin(), p.out.end(), '\n') == 2);  // one line per shape
    CHECK(std::count(p.out.begin(), p.out.end(), 'M') == 3);   // the path keeps its two subpaths
}

TEST_CASE("fit: a path with cubics so short that the flattening's chords span them") {
    // The path is measured against the fit piece by piece; a short cubic holds
    // no flattened point of its own, and must be measured all the same (it was
    // once "worst measured inf"). golden/inputs/figure.svg is the docs' example.
    test::TempDir d;
    std::string svg = d.write("short.svg",
                              "<svg xmlns='http://www.w3.org/2000/svg'><path d='M0 0 C30 40 60 40 90 0 "
                              "C90.001 0 90.002 0.001 90.003 0 C120 -40 150 -40 180 0 C150 60 30 60 0 0 Z'/></svg>");
    const std::string figure = std::string(SPLICE_SOURCE_DIR) + "/golden/inputs/figure.svg";
    for (auto [in, tol, k] : {std::tuple{svg, "0.5", "g1"}, std::tuple{svg, "0.05", "c2"}, std::tuple{figure, "0.1", "g1"},
                              std::tuple{figure, "0.01", "c2"}}) {
        CAPTURE(in);
        CAPTURE(tol);
        auto r = test::run({"fit", in, "--tolerance", tol, "--continuity", k, "--to", "bezier", "-o", d.file("fit.bezier")});
        CAPTURE(r.err);
        REQUIRE(r.status == 0);
        auto m = test::run({"distance", in, d.file("fit.bezier"), "--max-distance", tol, "--tolerance", "1e-7"});
        INFO(m.out);
        CHECK(m.status == 0);
    }
}

TEST_CASE("fit: degenerate and extreme inputs") {
    auto one = test::run({"fit", "--tolerance", "1", "--to", "bezier"}, "3 4\n");
    REQUIRE(one.status == 0);
    CHECK(one.out == "3 4 3 4 3 4 3 4\n");
    auto same = test::run({"fit", "--tolerance", "1", "--to", "bezier"}, "3 4\n3 4\n3 4\n");
    CHECK(same.out == one.out);
    auto huge = test::run({"fit", "--tolerance", "1e10", "-v", "--to", "path"}, "0 0\n1e12 1e12\n2e12 0\n3e12 1e12\n");
    CHECK(huge.status == 0);
    auto tiny = test::run({"fit", "--tolerance", "1e-14", "-v", "--to", "path"}, "0 0\n1e-12 1e-12\n2e-12 0\n3e-12 1e-12\n");
    CHECK(tiny.status == 0);
}

TEST_CASE("fit: bad input is one located line, no output file") {
    test::TempDir d;
    std::string bad = d.write("bad.txt", "0 0\n1 nan\n2 2\n");
    auto r = test::run({"fit", bad, "--tolerance", "1", "-o", d.file("out.svg")});
    CHECK(r.status == 65);
    CHECK(test::one_line_error(r));
    CHECK(r.err.find("bad.txt:2:3") != std::string::npos);
    CHECK(d.list() == std::vector<std::string>{"bad.txt"});
    auto inf = test::run({"fit", "--tolerance", "1"}, "0 0\ninf 1\n");
    CHECK(inf.status == 65);
    CHECK(inf.err.find("<stdin>:2:1") != std::string::npos);
    auto none = test::run({"fit", "--tolerance", "1"}, "# nothing\n");
    CHECK(none.status == 65);
    CHECK(test::one_line_error(none));
    CHECK(test::run({"fit"}, "0 0\n").status == 64);
    CHECK(test::run({"fit", "--tolerance", "0"}, "0 0\n").status == 64);
    CHECK(test::run({"fit", "--tolerance", "-1"}, "0 0\n").status == 64);
    CHECK(test::run({"fit", "--tolerance", "1", "--continuity", "g3"}, "0 0\n").status == 64);
    CHECK(test::run({"fit", "--tolerance", "1", "--corner", "200"}, "0 0\n").status == 64);
    CHECK(test::run({"fit", d.file("missing.txt"), "--tolerance", "1"}).status == 66);
}
