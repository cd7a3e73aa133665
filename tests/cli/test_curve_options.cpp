// The curve options (cmd/curve_options): every command that reads curves
// takes the same --basis, --tension, --closed/--open, --ends and --tolerance,
// with the same choices, and they override the file.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "support.hpp"

namespace {
const std::string kPts = "basis catmull-rom\nends free\n0 0\n10 20\n30 10\n40 30\n";
}

TEST_CASE("every curve-reading command accepts every curve option and every end rule") {
    test::TempDir dir;
    std::string in = dir.write("c.pts", kPts);
    const std::vector<std::vector<std::string>> commands = {
        {"convert", in}, {"render", in, "-o", dir.file("o.png")}, {"sample", in}, {"info", in},
        {"flatten", in, "--flatness", "0.5"}, {"distance", in, in, "--max-distance", "1e9"}};
    for (const auto& cmd : commands) {
        for (const std::vector<std::string>& extra :
             {std::vector<std::string>{"--basis", "bspline"}, {"--tension", "0.3"}, {"--closed"}, {"--open"},
              {"--ends", "interpolate"}, {"--tolerance", "0.01"}}) {
            std::vector<std::string> args = cmd;
            args.insert(args.end(), extra.begin(), extra.end());
            CAPTURE(args[0]);
            CAPTURE(extra[0]);
            auto r = test::run(args);
            CHECK(r.status == 0);
            CHECK(r.err.empty());
        }
        for (const std::string ends : {"natural", "not-a-knot"}) {  // (clamped needs tangent directives)
            std::vector<std::string> args = cmd;
            args.insert(args.end(), {"--basis", "interpolating", "--ends", ends});
            CAPTURE(args[0]);
            CAPTURE(ends);
            CHECK(test::run(args).status == 0);
        }
        std::vector<std::string> bad = cmd;
        bad.insert(bad.end(), {"--ends", "sideways"});
        CHECK(test::run(bad).status == 64);
        std::vector<std::string> both = cmd;
        both.insert(both.end(), {"--closed", "--open"});
        CHECK(test::run(both).status == 64);
    }
}

TEST_CASE("the command line overrides the file's directives, in every command") {
    // The file says free ends; --ends interpolate makes the curve reach its end points.
    auto free = test::run({"info", "-"}, kPts);
    auto interp = test::run({"info", "--ends", "interpolate", "-"}, kPts);
    REQUIRE(free.status == 0);
    REQUIRE(interp.status == 0);
    CHECK(free.out != interp.out);
    auto conv = test::run({"convert", "--to", "bezier", "--ends", "interpolate", "-"}, kPts);
    CHECK(conv.out.rfind("0 0 ", 0) == 0);
    auto smp = test::run({"sample", "--count", "2", "--ends", "interpolate", "-"}, kPts);
    CHECK(smp.out.rfind("0 0\n", 0) == 0);
}

TEST_CASE("--help lists exactly the choices the code has") {
    for (const char* cmd : {"convert", "render", "sample", "info", "flatten", "distance"}) {
        auto h = test::run({cmd, "--help"});
        CAPTURE(cmd);
        CHECK(h.out.find("{interpolate,free,natural,clamped,not-a-knot}") != std::string::npos);
        CHECK(h.out.find("--tolerance") != std::string::npos);
    }
    CHECK(test::run({"flatten", "--help"}).out.find("{optimal,subdivide,flatness}") != std::string::npos);
    CHECK(test::run({"render", "--help"}).out.find("{png,pdf,ps,eps,svg,tikz}") != std::string::npos);
    CHECK(test::run({"convert", "--help"}).out.find("{svg,path,bezier,json,css,smil,waapi}") != std::string::npos);
}

TEST_CASE("distance: --tolerance alone is refused, so an old `--tolerance D` limit cannot pass silently") {
    test::TempDir dir;
    std::string in = dir.write("c.pts", kPts);
    auto alone = test::run({"distance", in, in, "--tolerance", "0.1"});
    CHECK(alone.status == 64);
    CHECK(alone.err.find("--max-distance") != std::string::npos);
    CHECK(alone.err.find('\n') == alone.err.size() - 1);
    CHECK(test::run({"distance", in, in, "--tolerance", "0.1", "--max-distance", "0.5"}).status == 0);
}
