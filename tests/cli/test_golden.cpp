// golden through the real binary: check, failure lines, the HTML report,
// JUnit, xfail, shards and update, on a manifest of its own.
#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>

#include "support.hpp"

namespace {

const std::string kSrc = SPLICE_SOURCE_DIR;

using test::png_size;
using test::sh;
using test::Size;

std::size_t count_of(const std::string& s, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
    return n;
}

// Runs with GITHUB_ACTIONS set to `value` (or unset), as a CI job would.
test::Run run_in_actions(const std::vector<std::string>& args, const char* value) {
    const char* old = std::getenv("GITHUB_ACTIONS");
    std::string saved = old ? old : "";
    if (value) setenv("GITHUB_ACTIONS", value, 1);
    else unsetenv("GITHUB_ACTIONS");
    auto r = test::run(args);
    if (old) setenv("GITHUB_ACTIONS", saved.c_str(), 1);
    else unsetenv("GITHUB_ACTIONS");
    return r;
}

}  // namespace

TEST_CASE("golden: check, failure lines, report, JUnit, xfail, shards, update") {
    test::TempDir dir;
    std::string inputs = kSrc + "/golden/inputs";
    dir.write("MANIFEST", "# a user's suite\n"
                          "one   " + inputs + "/bezier-cubic.pts render --width 60\n"
                          "two   " + inputs + "/bspline.pts      render --width 60 --stroke #c00\n"
                          // convert's SVG and the .pts agree at the natural size (the default pen is 1.5 pt there in both)
                          "three " + inputs + "/catmull.pts      convert | render  [expect=four channel-tolerance=2]\n"
                          "four  " + inputs + "/catmull.pts      render\n");
    auto m = dir.file("MANIFEST"), out = dir.file("out");
    auto first = test::run({"golden", "check", m, "--out", out});
    CHECK(first.status == 1);  // no references yet
    CHECK(first.out.find("no reference image") != std::string::npos);
    auto up = test::run({"golden", "update", m, "--out", out});
    CHECK(up.status == 0);
    CHECK(up.out.find("CREATED " + dir.file("one.png")) != std::string::npos);
    CHECK(up.out.find("CREATED " + dir.file("three.png")) == std::string::npos);  // expect= cases are never updated
    auto ok = test::run({"golden", "check", m, "--out", out, "-j", "2", "--junit", dir.file("j.xml"), "--report", dir.file("rep")});
    CHECK(ok.status == 0);
    CHECK(ok.out.find("4 cases, 4 passed, 0 failed") != std::string::npos);
    // A changed reference fails, names the diff image and the command to see it.
    std::string one = test::slurp(dir.file("one.png"));
    sh("cp '" + dir.file("two.png") + "' '" + dir.file("one.png") + "'");
    auto bad = test::run({"golden", "check", m, "--out", out, "--junit", dir.file("j.xml"), "--report", dir.file("rep")});
    CHECK(bad.status == 1);
    CHECK(bad.out.find("FAIL one: different") != std::string::npos);
    CHECK(bad.out.find("splice compare " + out + "/one.png " + dir.file("one.png") + " --diff " + out + "/one.diff.png") !=
          std::string::npos);
    CHECK(png_size(out + "/one.diff.png").w > 0);
    CHECK(test::slurp(dir.file("j.xml")).find("<testcase classname=\"golden\" name=\"one\"") != std::string::npos);
    CHECK(test::slurp(dir.file("j.xml")).find("failures=\"1\"") != std::string::npos);
    CHECK(test::slurp(dir.file("rep/index.html")).find("one.diff.png") != std::string::npos);
    // A known bug: the reference (one.png, now two's picture) is right, today's
    // output is wrong and saved as one.xfail.png: XFAIL passes; once the output
    // matches the reference while the xfail image is still there, XPASS fails.
    dir.write("one.xfail.png", one);
    auto xf = test::run({"golden", "check", m, "--out", out, "--case", "one"});
    CHECK(xf.status == 0);
    CHECK(xf.out.find("1 xfail") != std::string::npos);
    dir.write("one.png", one);
    auto xp = test::run({"golden", "check", m, "--out", out, "--case", "one"});
    CHECK(xp.status == 1);
    CHECK(xp.out.find("XPASS one") != std::string::npos);
    sh("rm '" + dir.file("one.xfail.png") + "'");
    // Shards partition the cases.
    int total = 0;
    for (std::string k : {"1/3", "2/3", "3/3"}) {
        auto s = test::run({"golden", "check", m, "--out", out, "--shard", k});
        CHECK(s.status == 0);
        auto at = s.out.find("golden: ");
        REQUIRE(at != std::string::npos);
        total += std::atoi(s.out.c_str() + at + 8);
    }
    CHECK(total == 4);
    CHECK(test::run({"golden", "check", m, "--shard", "4/3"}).status == 64);
    CHECK(test::run({"golden", "check", m, "--case", "nope"}).status == 64);
    // update rewrites what changed, and says so.
    sh("cp '" + dir.file("two.png") + "' '" + dir.file("four.png") + "'");
    auto up2 = test::run({"golden", "update", m, "--out", out});
    CHECK(up2.out.find("UPDATED " + dir.file("four.png")) != std::string::npos);
    CHECK(up2.out.find("UPDATED " + dir.file("one.png")) == std::string::npos);
    // Malformed manifests: located errors.
    dir.write("BAD", "x  in.pts  render [threshold=2]\n");
    auto bm = test::run({"golden", "check", dir.file("BAD")});
    CHECK(bm.status == 65);
    CHECK(bm.err.find("BAD:1:19: threshold needs a number") != std::string::npos);
}

TEST_CASE("golden in CI: missing report folders are made, made-with, ::error annotations, list, --json") {
    test::TempDir dir;
    std::string inputs = kSrc + "/golden/inputs";
    dir.write("MANIFEST", "# a user's suite\n"
                          "#   NAME INPUT COMMAND\n"
                          "\n"
                          "one   " + inputs + "/bezier-cubic.pts render --width 60\n"
                          "two   " + inputs + "/bspline.pts      render --width 60   [expect=one]\n"
                          "three " + inputs + "/catmull.pts      render --width 60\n");
    auto m = dir.file("MANIFEST"), out = dir.file("out");
    // list: one line per case for make, the expect= case naming the reference it compares with.
    auto list = test::run({"golden", "list", m});
    CHECK(list.status == 0);
    CHECK(list.out == "one: " + inputs + "/bezier-cubic.pts -> " + dir.file("one.png") + "\n" +
                          "two: " + inputs + "/bspline.pts -> " + dir.file("one.png") + "\n" +
                          "three: " + inputs + "/catmull.pts -> " + dir.file("three.png") + "\n");
    CHECK(test::run({"golden", "list", m, "--case", "three"}).out == "three: " + inputs + "/catmull.pts -> " + dir.file("three.png") + "\n");
    auto lj = test::run({"golden", "list", m, "--json"});
    CHECK(lj.out.rfind("{\"schema\": \"splice.golden-list/1\", \"manifest\": \"" + m + "\", \"cases\": [", 0) == 0);
    CHECK(lj.out.find("{\"name\": \"two\", \"line\": 5, \"inputs\": [\"" + inputs + "/bspline.pts\"], \"reference\": \"" +
                      dir.file("one.png") + "\", \"expect\": \"one\", \"stages\": [[\"render\", \"--width\", \"60\"]]}") !=
          std::string::npos);
    // update records the library versions under the opening comments; a second update keeps one line.
    auto up = test::run({"golden", "update", m, "--out", out});
    CHECK(up.status == 1);  // two compares a bspline with one's bezier: a failure, not a reference
    std::string text = test::slurp(m);
    auto tag = text.find("# made-with: cairo ");
    REQUIRE(tag != std::string::npos);
    CHECK(text.rfind("# a user's suite\n#   NAME INPUT COMMAND\n# made-with: ", 0) == 0);
    CHECK(up.out.find("made-with: cairo ") != std::string::npos);
    CHECK(text.find("\none   " + inputs) != std::string::npos);  // the cases untouched
    CHECK(test::run({"golden", "update", m, "--out", out}).status == 1);
    CHECK(count_of(test::slurp(m), "made-with:") == 1);
    CHECK(test::run({"golden", "check", m, "--out", out, "--case", "one"}).out.find("note: the references were made with") ==
          std::string::npos);
    // A made-with line of other versions is replaced in place when a reference is rewritten.
    std::string other = test::slurp(m);
    other.replace(tag, other.find('\n', tag) - tag, "  # made-with: cairo 0.1");
    dir.write("MANIFEST", other);
    sh("cp '" + dir.file("three.png") + "' '" + dir.file("one.png") + "'");
    auto up2 = test::run({"golden", "update", m, "--out", out, "--case", "one"});
    CHECK(up2.out.find("note: the references were made with cairo 0.1") != std::string::npos);
    CHECK(up2.out.find("UPDATED " + dir.file("one.png")) != std::string::npos);
    CHECK(test::slurp(m).find("\n  # made-with: cairo 1") != std::string::npos);
    CHECK(count_of(test::slurp(m), "made-with:") == 1);
    // --junit and --report into folders that do not exist yet: made, and the result is the run's.
    auto ci = run_in_actions({"golden", "check", m, "--out", out, "--junit", dir.file("a/b/golden.xml"), "--report",
                              dir.file("c/d/report")},
                             "true");
    CHECK(ci.status == 1);
    CHECK(test::slurp(dir.file("a/b/golden.xml")).find("failures=\"1\"") != std::string::npos);
    CHECK(test::slurp(dir.file("c/d/report/index.html")).find("two") != std::string::npos);
    // One annotation per failed case, on its manifest line (6 now: made-with went in as line 3); none outside Actions.
    CHECK(count_of(ci.err, "::error ") == 1);
    CHECK(ci.err.find("::error file=" + m + ",line=6,title=golden two::FAIL two: different") != std::string::npos);
    CHECK(ci.err.find("%0Adiff image: " + out + "/two.diff.png") != std::string::npos);
    CHECK(run_in_actions({"golden", "check", m, "--out", out}, nullptr).err.find("::error") == std::string::npos);
    // A folder that cannot be made: 73 before any case runs.
    dir.write("file", "");
    auto blocked = test::run({"golden", "check", m, "--out", out, "--junit", dir.file("file/j.xml")});
    CHECK(blocked.status == 73);
    CHECK(blocked.out.find("golden: ") == std::string::npos);
    // --json: one document on stdout, in manifest order, with each comparison; the lines on stderr.
    auto j = test::run({"golden", "check", m, "--out", out, "--json"});
    CHECK(j.status == 1);
    CHECK(j.out.rfind("{\"schema\": \"splice.golden/1\", \"manifest\": \"" + m + "\", \"mode\": \"check\"", 0) == 0);
    auto one = j.out.find("{\"name\": \"one\", \"line\": 5, \"status\": \"PASS\"");
    auto two = j.out.find("{\"name\": \"two\", \"line\": 6, \"status\": \"FAIL\"");
    auto three = j.out.find("{\"name\": \"three\", \"line\": 7, \"status\": \"PASS\"");
    CHECK(one < two);
    CHECK(two < three);
    CHECK(three != std::string::npos);
    CHECK(j.out.find("\"diff\": \"" + out + "/two.diff.png\"") != std::string::npos);
    CHECK(j.out.find("\"compare\": {\"schema\": \"splice.compare/2\", \"pass\": false") != std::string::npos);
    CHECK(j.out.find("\"summary\": {\"cases\": 3, \"passed\": 2, \"failed\": 1, \"xfail\": 0") != std::string::npos);
    CHECK(j.out.find("FAIL two") == std::string::npos);
    CHECK(j.err.find("FAIL two: different") != std::string::npos);
    CHECK(j.err.find("golden: 3 cases, 2 passed, 1 failed") != std::string::npos);
}

TEST_CASE("golden: a failure prints the command that accepts it; update --case accepts those cases only") {
    test::TempDir dir;
    std::string inputs = kSrc + "/golden/inputs";
    REQUIRE(sh("mkdir -p '" + dir.file("my suite") + "'") == 0);
    std::string m = dir.file("my suite/MANIFEST"), out = dir.file("out");
    std::ofstream(m) << "one   " + inputs + "/bezier-cubic.pts render --width 60\n"
                        "two   " + inputs + "/bspline.pts      render --width 60\n"
                        "three " + inputs + "/catmull.pts      render --width 60\n"
                        "four  " + inputs + "/catmull.pts      render --width 60 [expect=one]\n";
    auto missing = test::run({"golden", "check", m, "--out", out, "--case", "one"});
    CHECK(missing.status == 1);
    const std::string quoted = "'" + m + "'";  // a blank in the path: one shell word
    CHECK(missing.out.find("no reference image " + dir.file("my suite/one.png")) != std::string::npos);
    CHECK(missing.out.find("accept:     splice golden update " + quoted + " --case one\n") != std::string::npos);
    REQUIRE(test::run({"golden", "update", m, "--out", out}).status == 1);  // four compares catmull with one's bezier
    std::string three = test::slurp(dir.file("my suite/three.png"));
    sh("cp '" + dir.file("my suite/three.png") + "' '" + dir.file("my suite/one.png") + "'");
    sh("cp '" + dir.file("my suite/three.png") + "' '" + dir.file("my suite/two.png") + "'");
    auto bad = test::run({"golden", "check", m, "--out", out, "--junit", dir.file("j.xml"), "--report", dir.file("rep"), "--json"});
    CHECK(bad.status == 1);
    CHECK(bad.err.find("FAIL one: different") != std::string::npos);
    CHECK(bad.err.find("accept:     splice golden update " + quoted + " --case one\n") != std::string::npos);
    CHECK(bad.err.find("accept:     splice golden update " + quoted + " --case two\n") != std::string::npos);
    CHECK(bad.err.find("--case four") == std::string::npos);  // expect= cases are never updated: nothing to accept
    CHECK(bad.out.find("\"accept\": \"splice golden update " + quoted + " --case one\"") != std::string::npos);
    CHECK(bad.out.find("\"name\": \"four\"") != std::string::npos);
    CHECK(count_of(bad.out, "\"accept\": null") == 2);  // three passed, four has none
    std::string junit = test::slurp(dir.file("j.xml"));
    CHECK(junit.find("(accept: splice golden update " + quoted + " --case one)\"") != std::string::npos);
    CHECK(junit.find("\naccept: splice golden update " + quoted + " --case two</failure>") != std::string::npos);
    CHECK(test::slurp(dir.file("rep/index.html")).find("accept: <code>splice golden update " + quoted + " --case one</code>") !=
          std::string::npos);
    // The printed command, run by a shell as it is, accepts that case and no other.
    auto at = bad.err.find("accept:     splice golden update " + quoted + " --case one") + 12;
    std::string command = bad.err.substr(at, bad.err.find('\n', at) - at);
    command.replace(0, 6, SPLICE_BINARY);
    CHECK(sh(command + " --out '" + out + "' > '" + dir.file("accept.log") + "'") == 0);
    CHECK(test::slurp(dir.file("accept.log")).find("UPDATED " + dir.file("my suite/one.png")) != std::string::npos);
    CHECK(test::slurp(dir.file("my suite/one.png")) != three);
    CHECK(test::slurp(dir.file("my suite/two.png")) == three);  // not accepted yet
    // --case is repeatable.
    auto both = test::run({"golden", "update", m, "--out", out, "--case", "two", "--case", "one"});
    CHECK(both.status == 0);
    CHECK(both.out.find("UPDATED " + dir.file("my suite/two.png")) != std::string::npos);
    CHECK(both.out.find("golden: 2 cases, 1 passed, 0 failed, 0 created, 1 updated") != std::string::npos);
    CHECK(test::run({"golden", "check", m, "--out", out, "--case", "one", "--case", "two", "--case", "three"}).status == 0);
}

TEST_CASE("golden: a case can compare a PNG that another program made (NAME IMAGE.png)") {
    test::TempDir dir;
    std::string inputs = kSrc + "/golden/inputs";
    REQUIRE(sh("mkdir -p '" + dir.file("shots") + "'") == 0);
    auto shoot = [&](const std::string& input) {  // the other program: here splice render
        REQUIRE(test::run({"render", inputs + "/" + input, "--width", "60", "-o", dir.file("shots/fig.png")}).status == 0);
    };
    shoot("bezier-cubic.pts");
    auto m = dir.write("MANIFEST", "# pictures made elsewhere\n"
                                   "fig    shots/fig.png\n"
                                   "strict shots/fig.png   [max-diff-pixels=0 channel-tolerance=1]\n");
    auto out = dir.file("out");
    CHECK(test::run({"golden", "list", m}).out ==
          "fig: " + dir.file("shots/fig.png") + " -> " + dir.file("fig.png") + "\nstrict: " + dir.file("shots/fig.png") + " -> " +
              dir.file("strict.png") + "\n");
    auto up = test::run({"golden", "update", m, "--out", out});
    CHECK(up.status == 0);
    CHECK(up.out.find("CREATED " + dir.file("fig.png")) != std::string::npos);
    CHECK(test::slurp(dir.file("fig.png")) == test::slurp(dir.file("shots/fig.png")));  // the PNG itself, copied
    CHECK(test::run({"golden", "check", m, "--out", out}).status == 0);
    // The program's picture changes: a failure like any other, with its diff, report and accept command.
    shoot("bspline.pts");
    auto bad = test::run({"golden", "check", m, "--out", out, "--report", dir.file("rep")});
    CHECK(bad.status == 1);
    CHECK(bad.out.find("FAIL fig: different") != std::string::npos);
    CHECK(bad.out.find("reproduce:  splice compare " + dir.file("shots/fig.png") + " " + dir.file("fig.png") + " --diff " + out +
                       "/fig.diff.png") != std::string::npos);
    CHECK(bad.out.find("accept:     splice golden update " + m + " --case fig\n") != std::string::npos);
    CHECK(png_size(out + "/fig.diff.png").w == 60);
    CHECK(test::slurp(dir.file("rep/fig.actual.png")) == test::slurp(dir.file("shots/fig.png")));
    CHECK(test::TempDir::list_of(out) == std::vector<std::string>{"fig.diff.png", "strict.diff.png"});  // nothing else written
    auto acc = test::run({"golden", "update", m, "--out", out, "--case", "fig"});
    CHECK(acc.out.find("UPDATED " + dir.file("fig.png")) != std::string::npos);
    CHECK(test::slurp(dir.file("fig.png")) == test::slurp(dir.file("shots/fig.png")));
    // The picture missing: the case fails and says so.
    sh("rm '" + dir.file("shots/fig.png") + "'");
    auto gone = test::run({"golden", "check", m, "--out", out, "--case", "fig"});
    CHECK(gone.status == 1);
    CHECK(gone.out.find("FAIL fig: no image " + dir.file("shots/fig.png")) != std::string::npos);
    // A two-word line whose input is no PNG, or an image that is its own reference: located errors.
    dir.write("BAD", "fig  in.pts\n");
    auto bm = test::run({"golden", "check", dir.file("BAD")});
    CHECK(bm.status == 65);
    CHECK(bm.err.find("BAD:1:6: a case without a command compares a PNG file made elsewhere") != std::string::npos);
    dir.write("SELF", "fig  fig.png\n");
    auto self = test::run({"golden", "update", dir.file("SELF"), "--out", out});
    CHECK(self.status == 65);
    CHECK(self.err.find("SELF:1:1: case \"fig\": its image " + dir.file("fig.png") + " is its own reference") != std::string::npos);
}

TEST_CASE("golden: nothing a run writes may land on the manifest, a reference or an input") {
    test::TempDir dir;
    std::string inputs = kSrc + "/golden/inputs";
    auto m = dir.write("MANIFEST", "one " + inputs + "/bezier-cubic.pts render --width 60\n"
                                   "two " + inputs + "/bspline.pts      render --width 60\n");
    REQUIRE(test::run({"golden", "update", m, "--out", dir.file("out")}).status == 0);
    // A reference that no longer matches, and --out at the manifest's folder: the
    // stage would write over the reference and pass. Refused before any case (64).
    sh("cp '" + dir.file("two.png") + "' '" + dir.file("one.png") + "'");
    std::string before = test::slurp(dir.file("one.png"));
    for (const std::string& folder : {dir.path(), dir.path() + "/", dir.path() + "/./", dir.file("out/..")}) {
        auto r = test::run({"golden", "check", m, "--out", folder});
        CHECK(r.status == 64);
        CHECK(r.err.find("would overwrite " + dir.file("one.png") + ", which the suite reads; give --out a folder of its own") !=
              std::string::npos);
        CHECK(r.out.find("golden: ") == std::string::npos);
    }
    REQUIRE(symlink(dir.path().c_str(), dir.file("link").c_str()) == 0);
    CHECK(test::run({"golden", "check", m, "--out", dir.file("link")}).status == 64);
    CHECK(test::slurp(dir.file("one.png")) == before);
    // A missing reference is protected too (the stage would create it, then match it).
    sh("rm '" + dir.file("two.png") + "'");
    CHECK(test::run({"golden", "check", m, "--out", dir.path(), "--case", "two"}).status == 64);
    CHECK(!std::ifstream(dir.file("two.png")).good());
    // A stage's --depfile on the manifest or a reference: a located error before any case.
    dir.write("DEP", "one " + inputs + "/bezier-cubic.pts render --width 60\n"
                     "two " + inputs + "/bspline.pts render --width 60 --depfile " + dir.file("DEP") + "\n");
    auto dep = test::run({"golden", "check", dir.file("DEP"), "--out", dir.file("out")});
    CHECK(dep.status == 65);
    CHECK(dep.err.find("DEP:2:1: case \"two\": --depfile " + dir.file("DEP") + " would overwrite " + dir.file("DEP")) !=
          std::string::npos);
    CHECK(dep.out.find("golden: ") == std::string::npos);
    dir.write("DEP2", "one " + inputs + "/bezier-cubic.pts render --width 60 --depfile=one.png\n");
    auto dep2 = test::run({"golden", "check", dir.file("DEP2"), "--out", dir.file("out")}, "", dir.path());
    CHECK(dep2.status == 65);
    CHECK(dep2.err.find("would overwrite " + dir.file("one.png")) != std::string::npos);
    // golden's own --depfile, like --junit: 64, as every refusal to overwrite an input.
    auto own = test::run({"golden", "check", m, "--out", dir.file("out"), "--depfile", dir.file("one.png")});
    CHECK(own.status == 64);
    CHECK(own.err == "splice: " + dir.file("one.png") + ": refusing to overwrite the input file\n");
    // Where the reference does not exist yet too (refuse_overwriting saw existing files only).
    sh("rm -f '" + dir.file("two.png") + "'");
    CHECK(test::run({"golden", "check", m, "--out", dir.file("out"), "--junit", dir.file("two.png")}).status == 64);
    CHECK(!std::ifstream(dir.file("two.png")).good());
    CHECK(test::slurp(dir.file("one.png")) == before);
}

TEST_CASE("golden list names the files a case includes; golden --depfile writes make rules") {
    test::TempDir dir;
    dir.write("style.pts", "basis bezier\n");
    dir.write("a.pts", "include style.pts\n0 0\n10 20\n30 20\n40 0\n");
    auto m = dir.write("MANIFEST", "a a.pts render --width 40\nb shot.png\n");
    auto list = test::run({"golden", "list", m});
    CHECK(list.status == 0);
    CHECK(list.out == "a: " + dir.file("a.pts") + " " + dir.file("style.pts") + " -> " + dir.file("a.png") + "\nb: " +
                          dir.file("shot.png") + " -> " + dir.file("b.png") + "\n");
    CHECK(test::run({"golden", "list", m, "--json"}).out.find("\"inputs\": [\"" + dir.file("a.pts") + "\", \"" +
                                                              dir.file("style.pts") + "\"]") != std::string::npos);
    auto out = dir.file("out");
    auto r = test::run({"golden", "update", m, "--out", out, "--case", "a", "--depfile", dir.file("deps/golden.d")});
    CHECK(r.status == 0);
    CHECK(test::slurp(dir.file("deps/golden.d")) == out + "/a.png: " + m + " " + dir.file("a.pts") + " " + dir.file("a.png") +
                                                        " " + dir.file("style.pts") + "\n\n" + dir.file("style.pts") + ":\n");
}

TEST_CASE("golden: long case names are refused where they stand; a stage that cannot start says why; stdout errors are 74") {
    test::TempDir dir;
    std::string inputs = kSrc + "/golden/inputs";
    auto huge = dir.write("HUGE", "ok " + inputs + "/bezier-cubic.pts render --width 40\n" + std::string(1 << 20, 'a') + " " +
                                      inputs + "/bezier-cubic.pts render --width 40\n");
    auto h = test::run({"golden", "check", huge, "--out", dir.file("out")});
    CHECK(h.status == 65);
    CHECK(h.err.find("HUGE:2:1: case names are at most 200 bytes (file names are made of them), found 1048576") !=
          std::string::npos);
    std::string longest(200, 'b');
    auto m = dir.write("MANIFEST", longest + " " + inputs + "/bezier-cubic.pts render --width 40\n");
    CHECK(test::run({"golden", "update", m, "--out", dir.file("out")}).status == 0);
    CHECK(test::run({"golden", "check", m, "--out", dir.file("out"), "--report", dir.file("rep")}).status == 0);
    // The stage's log cannot be opened (a folder stands there): the reason, not "exit -1".
    REQUIRE(sh("mkdir -p '" + dir.file("out2/" + longest + ".stage1.log") + "'") == 0);
    auto cannot = test::run({"golden", "check", m, "--out", dir.file("out2")});
    CHECK(cannot.status == 1);
    CHECK(cannot.out.find("stage 1 failed (not run): ") != std::string::npos);
    CHECK(cannot.out.find("could not start " + std::string(SPLICE_BINARY)) != std::string::npos);
    CHECK(cannot.out.find("Is a directory") != std::string::npos);
    // A full standard output: 74, for the lines and for --json.
    for (const char* json : {"", " --json"}) {
        std::string cmd = std::string(SPLICE_BINARY) + " golden check '" + m + "' --out '" + dir.file("out") + "'" + json +
                          " > /dev/full 2> '" + dir.file("err") + "'";
        int st = sh(cmd);
        CHECK(WIFEXITED(st));
        CHECK(WEXITSTATUS(st) == 74);
        CHECK(test::slurp(dir.file("err")).find("<stdout>: write error: No space left on device") != std::string::npos);
    }
}

TEST_CASE("golden: a case's input may include what sits beside the manifest, run from anywhere") {
    test::TempDir dir, elsewhere;
    sh("mkdir -p '" + dir.file("sub") + "'");
    dir.write("style.pts", "stroke-width 3\n");
    dir.write("sub/a.pts", "include ../style.pts\n0 0\n10 5\n20 0\n");
    dir.write("MANIFEST", "a  sub/a.pts  render --width 40\n");
    // ../style.pts is outside the input's folder (sub/) and the working directory: the manifest's folder allows it.
    auto up = test::run({"golden", "update", dir.file("MANIFEST"), "--out", elsewhere.file("out")}, "", elsewhere.path());
    CHECK(up.status == 0);
    CHECK(up.out.find("CREATED " + dir.file("a.png")) != std::string::npos);
    // Outside the manifest's folder too, it is refused as anywhere else.
    dir.write("sub/b.pts", "include " + elsewhere.write("far.pts", "stroke red\n") + "\n0 0\n1 1\n");
    dir.write("MANIFEST", "b  sub/b.pts  render --width 40\n");
    auto far = test::run({"golden", "update", dir.file("MANIFEST"), "--out", elsewhere.file("out2")}, "", dir.path());
    CHECK(far.status != 0);
    std::string said = far.out + far.err + test::slurp(elsewhere.file("out2/b.stage1.log"));
    CHECK(said.find("--include-path DIR") != std::string::npos);
}

TEST_CASE("golden list sees the includes a stage's own --include-path and the manifest's folder allow") {
    test::TempDir dir, shared, elsewhere;  // run from `elsewhere`: neither folder is the working directory
    sh("mkdir -p '" + dir.file("sub") + "'");
    auto far = shared.write("far.pts", "stroke-width 3\n");
    dir.write("near.pts", "stroke red\n");
    dir.write("sub/a.pts", "include " + far + "\n0 0\n10 5\n20 0\n");
    dir.write("sub/b.pts", "include " + far + "\n0 0\n10 5\n20 0\n");
    dir.write("sub/c.pts", "include ../near.pts\n0 0\n10 5\n20 0\n");
    auto m = dir.write("MANIFEST", "a sub/a.pts render --include-path " + shared.path() + " --width 40\n"
                                   "b sub/b.pts render --include-path=" + shared.path() + " --width 40\n"
                                   "c sub/c.pts render --width 40\n");
    // What the stages read (they run: the includes are allowed there) is what the list names.
    auto up = test::run({"golden", "update", m, "--out", dir.file("out")}, "", elsewhere.path());
    CHECK(up.status == 0);
    auto list = test::run({"golden", "list", m}, "", elsewhere.path());
    CHECK(list.status == 0);
    CHECK(list.out == "a: " + dir.file("sub/a.pts") + " " + far + " -> " + dir.file("a.png") + "\n" +
                          "b: " + dir.file("sub/b.pts") + " " + far + " -> " + dir.file("b.png") + "\n" +
                          "c: " + dir.file("sub/c.pts") + " " + dir.file("sub/../near.pts") + " -> " + dir.file("c.png") + "\n");
}
