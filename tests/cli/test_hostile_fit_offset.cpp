// fit, offset and flatten finish, or say why (issue 21): a tolerance below
// what doubles resolve at the input's size is refused at once (64) naming the
// smallest that works, by one rule for the three commands; a dash pattern that
// would cut millions of dashes is refused the same way; subnormal points fit;
// no option's help or message prints a 300-digit bound. Inputs in tests/hostile/fit/.
#include <doctest/doctest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "support.hpp"

namespace fs = std::filesystem;
using test::run;

namespace {

std::string hostile(const char* name) { return (fs::path(SPLICE_SOURCE_DIR) / "tests/hostile/fit" / name).string(); }

// Refused before any work: 64, one line, nothing written.
void check_refused(const test::Run& r, const std::string& out, const std::string& words) {
    CAPTURE(r.err);
    CHECK(!r.signaled);
    CHECK(r.status == 64);
    CHECK(test::one_line_error(r));
    CHECK(r.err.find(words) != std::string::npos);
    CHECK(!fs::exists(out));
}

}  // namespace

TEST_CASE("a tolerance too fine for doubles is refused at once by fit, offset and flatten, naming the smallest that works") {
    test::TempDir d;
    const std::string out = d.file("o.svg");
    // fit of an arc at 1e-15 ran out of memory after 9 s (the flattening at a
    // twentieth of it); the arc spans 0..100, so 1e-12 of that is the floor.
    auto fit = run({"fit", hostile("arc.svg"), "--tolerance", "1e-15", "-o", out}, "", "", 20);
    check_refused(fit, out, "--tolerance 1e-15 is below 1e-12 of the coordinates (100)");
    CHECK(fit.err.find("the smallest that works is 1e-10") != std::string::npos);
    auto pts = run({"fit", "--tolerance", "1e-13", "-o", out}, "0 0\n30 40\n100 7\n", "", 20);
    check_refused(pts, out, "the smallest that works is 1e-10");
    auto off = run({"offset", hostile("arc.svg"), "--distance", "1000", "--tolerance", "1e-12", "-o", out}, "", "", 20);
    check_refused(off, out, "below 1e-12 of the coordinates and distance (1000)");
    CHECK(off.err.find("the smallest that works is 1e-09") != std::string::npos);
    auto flat = run({"flatten", hostile("arc.svg"), "--flatness", "1e-14", "-o", d.file("f.txt")}, "", "", 20);
    check_refused(flat, d.file("f.txt"), "--flatness 1e-14 is below 1e-12 of the coordinates (100)");
    // At the floor the commands run.
    CHECK(run({"fit", "--tolerance", "1e-10", "-o", out}, "0 0\n30 40\n100 7\n", "", 20).status == 0);
    CHECK(run({"flatten", hostile("arc.svg"), "--flatness", "1e-10", "-o", d.file("f.txt")}, "", "", 20).status == 0);
}

TEST_CASE("offset: a dash pattern that would cut more than a million dashes is refused with the limit") {
    test::TempDir d;
    const std::string out = d.file("o.svg");
    // The arc is 157 long: a 1e-9 dash would be 7.9e10 dashes (it ran past 20 s and 1 GiB).
    auto r = run({"offset", hostile("arc.svg"), "--distance", "1", "--tolerance", "0.01", "--outline", "--dash", "1e-9", "-o",
                  out},
                 "", "", 20);
    check_refused(r, out, "more than 1000000");
    CHECK(r.err.find("dashes") != std::string::npos);
    CHECK(r.err.find("a pattern summing to at least") != std::string::npos);
    // Without --outline the dashes are offset one by one: the same limit.
    check_refused(run({"offset", hostile("arc.svg"), "--distance", "1", "--tolerance", "0.01", "--dash", "1e-6,1e-6", "-o", out},
                      "", "", 20),
                  out, "more than 1000000");
    // An ordinary pattern is cut.
    CHECK(run({"offset", hostile("arc.svg"), "--distance", "1", "--tolerance", "0.01", "--outline", "--dash", "2,1", "-o", out},
              "", "", 20)
              .status == 0);
}

TEST_CASE("fit of subnormal points fits them (the unit scale 2^1070 overflowed to infinity)") {
    auto r = run({"fit", hostile("subnormal.txt"), "--tolerance", "1e-300", "--to", "bezier", "-v"}, "", "", 20);
    CAPTURE(r.err);
    REQUIRE(r.status == 0);
    CHECK(!r.out.empty());
    CHECK(r.out.find("nan") == std::string::npos);
    CHECK(r.out.find("inf") == std::string::npos);
    CHECK(r.err.find("could not fit") == std::string::npos);
    // At a tolerance at their own scale too.
    CHECK(run({"fit", hostile("subnormal.txt"), "--tolerance", "1e-311", "--to", "bezier"}, "", "", 20).status == 0);
}

TEST_CASE("offset --miter-limit: no 300-digit bound in --help or in the refusal of nan") {
    auto help = run({"offset", "--help"});
    CHECK(help.status == 0);
    CHECK(!std::regex_search(help.out, std::regex("[0-9]{20}")));
    auto nan = run({"offset", hostile("arc.svg"), "--distance", "1", "--tolerance", "0.01", "--outline", "--miter-limit", "nan"});
    CAPTURE(nan.err);
    CHECK(nan.status == 64);
    CHECK(test::one_line_error(nan));
    CHECK(nan.err.find("expected a number ≥ 1, found nan") != std::string::npos);
    CHECK(!std::regex_search(nan.err, std::regex("[0-9]{20}")));
    CHECK(run({"offset", hostile("arc.svg"), "--distance", "1", "--tolerance", "0.01", "--outline", "--miter-limit", "0.5"})
              .status == 64);
}

TEST_CASE("fit of a path refuses a tolerance that would flatten it into too many points, naming the smallest that works") {
    test::TempDir d;
    const std::string out = d.file("o.svg");
    // An arc of 100 at 1e-10 (above the floor) is 3.5e6 points when flattened
    // at 5 % of it: minutes of fitting before. Refused at once, 64.
    auto r = run({"fit", hostile("arc.svg"), "--tolerance", "1e-10", "-o", out}, "", "", 20);
    check_refused(r, out, "--tolerance 1e-10 would flatten the input into 3.5e+06 points");
    CHECK(r.err.find("arc.svg: path 1: ") != std::string::npos);
    std::smatch m;
    REQUIRE(std::regex_search(r.err, m, std::regex("the smallest that works is ([0-9.e+-]+)")));
    const double enough = std::stod(m[1].str());
    CHECK(enough > 1e-10);
    CHECK(enough < 1e-7);
    // The tolerance it names is accepted and the fit meets it.
    auto ok = run({"fit", hostile("arc.svg"), "--tolerance", m[1].str(), "-v", "-o", out}, "", "", 60);
    CAPTURE(ok.err);
    CHECK(ok.status == 0);
    CHECK(ok.err.find("segments, worst measured distance") != std::string::npos);
}
