// Option values, drawing limits, inputs that must not be overwritten and the
// one-line error promise, through the real binary (review findings 6, 7, 9,
// 10, 11 and 13's --max-diff-ratio nan).
#include <doctest/doctest.h>

#include <cctype>
#include <string>
#include <vector>

#include "support.hpp"

namespace {

const char* const kCurve = "0 0\n10 20\n30 10\n40 30\n";
const char* const kHuge1e154 = "1e154 1e154\n-1e154 2e154\n1e154 -1e154\n3e154 1e154\n";
const char* const kTiny = "1e-160 1e-160\n-1e-160 2e-160\n1e-160 -1e-160\n3e-160 1e-160\n";
const char* const kHuge1e300 = "1e300 1e300\n-1e300 2e300\n1e300 -1e300\n3e300 1e300\n";

std::size_t lines(const std::string& s) {
    std::size_t n = 0;
    for (char c : s) n += c == '\n';
    return n;
}

bool has_nan_or_inf(const std::string& s) {
    return s.find("nan") != std::string::npos || s.find("inf") != std::string::npos;
}

}  // namespace

TEST_CASE("NaN, infinity and out-of-double values of every floating-point option exit 64 in one line") {
    test::TempDir dir;
    std::string c = dir.write("c.pts", kCurve);
    std::string png = dir.file("a.png");
    REQUIRE(test::run({"render", c, "-o", png}).status == 0);
    std::string png2 = dir.file("b.png");
    REQUIRE(test::run({"render", c, "-o", png2}).status == 0);
    // Every add_option of a double, optional<double> or vector<double>, with the
    // arguments it needs to reach it.
    struct Case {
        std::vector<std::string> args;
        std::string option;
    };
    const std::vector<Case> cases = {
        {{"convert", c, "--margin"}, "--margin"},
        {{"convert", c, "--tolerance"}, "--tolerance"},
        {{"convert", c, "--tension"}, "--tension"},
        {{"render", c, "-o", dir.file("o.png"), "--width"}, "--width"},
        {{"render", c, "-o", dir.file("o.png"), "--height"}, "--height"},
        {{"render", c, "-o", dir.file("o.png"), "--zoom"}, "--zoom"},
        {{"render", c, "-o", dir.file("o.pdf"), "--dpi"}, "--dpi"},
        {{"render", c, "-o", dir.file("o.png"), "--margin"}, "--margin"},
        {{"render", c, "-o", dir.file("o.png"), "--stroke-width"}, "--stroke-width"},
        {{"render", c, "-o", dir.file("o.png"), "--tension"}, "--tension"},
        {{"compare", png, png2, "--threshold"}, "--threshold"},
        {{"compare", png, png2, "--max-diff-ratio"}, "--max-diff-ratio"},
        {{"sample", c, "--step"}, "--step"},
        {{"sample", c, "--at"}, "--at"},
        {{"sample", c, "--function"}, "--function"},
        {{"flatten", c, "--flatness"}, "--flatness"},
        {{"flatten", c, "--flatness", "0.1", "--method", "flatness", "--epsilon"}, "--epsilon"},
        {{"distance", c, c, "--max-distance"}, "--max-distance"},
    };
    for (const Case& k : cases)
        for (const char* bad : {"nan", "-nan", "inf", "-inf", "1e400", "0x10", "abc"}) {
            std::vector<std::string> args = k.args;
            args.push_back(bad);
            CAPTURE(args[0]);
            CAPTURE(k.option);
            CAPTURE(bad);
            auto r = test::run(args);
            CHECK(r.status == 64);
            CHECK(r.out.empty());
            CHECK(lines(r.err) == 1);
            CHECK(r.err.rfind("splice: " + k.option + ": ", 0) == 0);
        }
    // Shapes: each number of the list.
    for (const char* shape : {"--circle=0,nan,1", "--ellipse=0,0,1,inf", "--arc=0,0,1,0,nan"}) {
        CAPTURE(shape);
        auto r = test::run({"convert", shape});
        CHECK(r.status == 64);
        CHECK(r.out.empty());
        CHECK(r.err.find(": expected a finite number, found ") != std::string::npos);
    }
    CHECK(dir.list().size() == 3);  // c.pts, a.png, b.png: nothing written
}

TEST_CASE("the exact words of the number checks") {
    test::TempDir dir;
    std::string c = dir.write("c.pts", kCurve);
    struct Case {
        std::vector<std::string> args;
        const char* message;
    };
    const Case cases[] = {
        {{"convert", c, "--margin", "nan"}, "splice: --margin: expected a finite number ≥ 0, found nan\n"},
        {{"convert", c, "--margin", "-5"}, "splice: --margin: expected a finite number ≥ 0, found -5\n"},
        {{"convert", c, "--margin", "1e400"}, "splice: --margin: 1e400 is too large for a double (at most 1.8e308)\n"},
        {{"render", c, "--width", "0"}, "splice: --width: expected a positive number, or a length with a unit (px, pt, mm, cm or in), found 0\n"},
        {{"render", c, "--dpi", "nan", "-o", dir.file("r.pdf")}, "splice: --dpi: expected a positive number, found nan\n"},
        {{"render", c, "--stroke-width", "nan"}, "splice: --stroke-width: expected a positive number, or a length with a unit (px, pt, mm, cm or in), found nan\n"},
        {{"render", c, "--max-pixels", "0"}, "splice: --max-pixels: expected a whole number ≥ 1, found 0\n"},
        {{"render", c, "--max-pixels", "1e3"}, "splice: --max-pixels: expected a whole number ≥ 1, found 1e3\n"},
        {{"render", c, "--max-pixels", "99999999999999999999"},
         "splice: --max-pixels: 99999999999999999999 is too large (at most 9223372036854775807)\n"},
        {{"render", c, "--max-input-size", "-1"}, "splice: --max-input-size: expected a whole number ≥ 1, found -1\n"},
        {{"compare", c, c, "--max-diff-pixels", "-1"},
         "splice: --max-diff-pixels: expected a whole number ≥ 0, found -1\n"},
        {{"compare", c, c, "--max-diff-ratio", "nan"}, "splice: --max-diff-ratio: expected a number from 0 to 1, found nan\n"},
        {{"compare", c, c, "--threshold", "1.5"}, "splice: --threshold: expected a number from 0 to 1, found 1.5\n"},
        {{"compare", c, c, "--channel-tolerance", "256"},
         "splice: --channel-tolerance: expected a whole number from 0 to 255, found 256\n"},
        {{"convert", c, "--precision", "0"}, "splice: --precision: expected a whole number from 1 to 17, found 0\n"},
        {{"golden", "check", c, "-j", "0"}, "splice: --jobs: expected a whole number from 1 to 32, found 0\n"},
        {{"distance", c, c, "--max-distance", "-1"}, "splice: --max-distance: expected a finite number ≥ 0, found -1\n"},
        {{"sample", c, "--count", "nan"}, "splice: --count: expected a whole number, found nan\n"},
    };
    for (const Case& k : cases) {
        CAPTURE(k.message);
        auto r = test::run(k.args);
        CHECK(r.status == 64);
        CHECK(r.err == k.message);
        CHECK(r.out.empty());
    }
}

TEST_CASE("golden manifest options: ranges in short numbers, NaN refused") {
    test::TempDir dir;
    dir.write("c.pts", kCurve);
    for (const char* opt : {"threshold=2", "threshold=nan", "max-diff-ratio=inf"}) {
        CAPTURE(opt);
        std::string m = dir.write("MANIFEST", std::string("curve c.pts render [") + opt + "]\n");
        auto r = test::run({"golden", "check", m, "--out", dir.file("out")});
        CHECK(r.status == 65);
        CHECK(lines(r.err) == 1);
        std::string key = std::string(opt).substr(0, std::string(opt).find('='));
        CHECK(r.err.find(": " + key + " needs a number in [0, 1], found \"") != std::string::npos);
    }
}

TEST_CASE("finite values that overflow the output end in 65 with a message, never inf or nan") {
    test::TempDir dir;
    std::string c = dir.write("c.pts", kCurve);
    auto svg = test::run({"convert", c, "--margin", "1e308"});
    CHECK(svg.status == 65);
    CHECK(svg.out.empty());
    CHECK(svg.err == "splice: --margin 1e+308: the SVG frame would be larger than the largest double (1.8e308); "
                     "choose a smaller margin\n");
    auto fine = test::run({"convert", c, "--margin", "1e307"});
    CHECK(fine.status == 0);
    CHECK(!has_nan_or_inf(fine.out));
    for (const char* width : {"", "100"}) {
        CAPTURE(width);
        std::vector<std::string> args{"render", c, "--margin", "1e308", "-o", dir.file("m.png")};
        if (*width) args.insert(args.end(), {"--width", width});
        auto r = test::run(args);
        CHECK(r.status == 65);
        CHECK(r.err == "splice: " + c + ": cannot draw: the frame around the curves is larger than the largest double "
                                        "(1.8e308); choose a smaller --margin\n");
    }
    CHECK(dir.list().size() == 1);
}

TEST_CASE("render: transforms Cairo cannot invert are refused with 65 before drawing, not 70") {
    test::TempDir dir;
    std::string c = dir.write("c.pts", kCurve);
    std::string tiny = dir.write("tiny.pts", kTiny);
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const std::string png = dir.file("x.png"), pdf = dir.file("x.pdf");
    const Case cases[] = {
        {{"render", tiny, "--width", "100", "-o", png},
         tiny + ": cannot draw: the picture would be scaled by 2.272727272727273e+161 px per unit"},
        {{"render", c, "--zoom", "1e-300", "-o", png}, c + ": cannot draw: the picture would be scaled by 1.1636363636363636e-299 px per unit"},
        {{"render", c, "--width", "1e-300", "-o", png}, c + ": cannot draw: the picture would be scaled by "},
        {{"render", c, "--zoom", "1e-300", "-o", pdf}, c + ": cannot draw: the picture would be scaled by 1.1636363636363636e-299 px per unit"},
        {{"render", c, "--dpi", "1e-300", "-o", pdf}, c + ": cannot draw: --dpi 1e-300 makes a pixel 7.2e+301 pt on the page"},
        {{"render", c, "--dpi", "1e300", "-o", pdf}, c + ": cannot draw: --dpi 1e+300 makes a pixel 7.2e-299 pt on the page"},
        {{"render", c, "--dpi", "1e300", "-o", dir.file("x.ps")}, c + ": cannot draw: --dpi 1e+300"},
        {{"render", c, "--dpi", "1e300", "-o", png},
         c + ": cannot draw: --dpi 1e+300 is more than a PNG can record (at most 109 million dpi)"},
    };
    for (const Case& k : cases) {
        CAPTURE(k.message);
        auto r = test::run(k.args);
        CHECK(r.status == 65);
        CHECK(r.err.rfind("splice: " + k.message, 0) == 0);
        CHECK(lines(r.err) == 1);
        CHECK(r.err.find("Cairo failed") == std::string::npos);
    }
    // Coordinates near 1e154 at --width 100 are still drawable: scale 2.3e-153.
    std::string h = dir.write("h.pts", kHuge1e154);
    auto ok = test::run({"render", h, "--width", "100", "-o", png});
    CHECK(ok.status == 0);
    CHECK(ok.err.empty());
    CHECK(test::slurp(png).rfind("\x89PNG", 0) == 0);
    CHECK(test::run({"render", c, "--zoom", "1e-161", "-o", png}).status == 0);  // Cairo's edge, still invertible
}

TEST_CASE("render: the too-large message gives the real size, not a clamped one") {
    test::TempDir dir;
    std::string huge = dir.write("huge.pts", kHuge1e300);
    auto r = test::run({"render", huge, "--zoom", "1e300", "-o", dir.file("x.png")});  // 512 px x 1e300
    CHECK(r.status == 65);
    CHECK(r.err == "splice: " + huge +
                       ": the picture would be 5.12e+302x3.96e+302 px, more than Cairo's limit of 32767 px per side "
                       "(use --width, --height or --zoom)\n");
    std::string c = dir.write("c.pts", kCurve);
    auto z = test::run({"render", c, "--zoom", "1e4", "-o", dir.file("x.png")});
    CHECK(z.status == 65);
    CHECK(z.err.find("the picture would be 5120000x3960000 px") != std::string::npos);  // 1e4 x 512x396 (whole px at the natural size)
}

TEST_CASE("compare --diff and golden --junit/--report never overwrite an input") {
    test::TempDir dir;
    std::string c = dir.write("c.pts", kCurve);
    std::string a = dir.file("a.png"), b = dir.file("b.png");
    REQUIRE(test::run({"render", c, "-o", a}).status == 0);
    REQUIRE(test::run({"render", c, "-o", b, "--stroke", "red"}).status == 0);
    const std::string a_bytes = test::slurp(a), b_bytes = test::slurp(b);
    REQUIRE(symlink(a.c_str(), dir.file("link.png").c_str()) == 0);
    for (const std::string& target : {a, b, dir.file("link.png")}) {
        CAPTURE(target);
        auto r = test::run({"compare", a, b, "--diff", target});
        CHECK(r.status == 64);
        // The input named too when spelled otherwise (the link is a.png).
        CHECK(r.err == "splice: " + target + ": refusing to overwrite the input file" +
                           (target == a || target == b ? std::string() : " " + a + " (the same file)") + "\n");
        CHECK(r.out.empty());
        r = test::run({"compare", a, b, "--diff", target, "--update"});
        CHECK(r.status == 64);
    }
    CHECK(test::slurp(a) == a_bytes);
    CHECK(test::slurp(b) == b_bytes);
    auto diff = test::run({"compare", a, b, "--diff", dir.file("d.png")});
    CHECK(diff.status == 1);
    CHECK(test::slurp(dir.file("d.png")).rfind("\x89PNG", 0) == 0);

    // golden: the manifest, a reference or a case input as --junit or in --report.
    std::string gdir = dir.path() + "/g";
    REQUIRE(mkdir(gdir.c_str(), 0755) == 0);
    std::string in = gdir + "/c.pts";
    std::ofstream(in) << kCurve;
    std::string manifest = gdir + "/MANIFEST";
    std::ofstream(manifest) << "curve c.pts render --width 20\n";
    REQUIRE(test::run({"render", in, "--width", "20", "-o", gdir + "/curve.png"}).status == 0);
    const std::string manifest_text = test::slurp(manifest);
    for (const std::string& target : {manifest, in, gdir + "/curve.png"}) {
        CAPTURE(target);
        auto r = test::run({"golden", "check", manifest, "--out", dir.file("out"), "--junit", target});
        CHECK(r.status == 64);
        CHECK(r.err == "splice: " + target + ": refusing to overwrite the input file\n");
    }
    CHECK(test::slurp(manifest) == manifest_text);
    CHECK(test::slurp(in) == kCurve);
    // A report whose copy of the reference would land on the reference itself.
    std::ofstream(gdir + "/curve.expected.png") << "";
    std::string odd = gdir + "/odd";
    std::ofstream(gdir + "/MANIFEST2") << "curve c.pts render --width 20\ncurve.expected curve.expected.png render\n";
    auto rep = test::run({"golden", "check", gdir + "/MANIFEST2", "--out", dir.file("out"), "--report", gdir});
    CHECK(rep.status == 64);
    CHECK(rep.err.find("refusing to overwrite the input file") != std::string::npos);
    auto ok = test::run({"golden", "check", manifest, "--out", dir.file("out"), "--junit", dir.file("j.xml")});
    CHECK(ok.status == 0);
}

TEST_CASE("every error is one line: usage hints, unknown commands, library messages") {
    auto unknown = test::run({"bogus"});
    CHECK(unknown.status == 64);
    CHECK(unknown.err == "splice: unknown command \"bogus\" (splice commands: convert, render, compare, golden, sample, "
                         "info, flatten, distance, fit, offset; see splice --help)\n");
    auto golden = test::run({"golden", "bogus"});
    CHECK(golden.status == 64);
    CHECK(golden.err == "splice: unknown command \"bogus\" (splice golden commands: check, update, list; see splice golden --help)\n");
    auto extra = test::run({"render", "--frob"});
    CHECK(extra.status == 64);
    CHECK(extra.err == "splice: unknown option --frob for splice render (see splice render --help)\n");
    auto positional = test::run({"compare", "a.png", "b.png", "c.png", "d.png"});  // CLI11's own words remain for the rest
    CHECK(positional.status == 64);
    CHECK(positional.err == "splice: The following argument was not expected: d.png (see splice compare --help)\n");
    // render takes many inputs: into one PNG they are a usage error that says what to do.
    auto several = test::run({"render", "a.pts", "b.pts", "-o", "x.png"});
    CHECK(several.status == 64);
    CHECK(several.err == "splice: several inputs need -o DIR/ (one output each) or -o FILE.pdf (one page each), not -o x.png\n");
    auto none = test::run({});
    CHECK(none.status == 64);
    CHECK(lines(none.err) == 1);
    CHECK(none.err.find("see splice --help") != std::string::npos);
    CHECK(test::run({"convert", "--help"}).status == 0);  // subcommands still found
    CHECK(test::run({"golden", "check", "--help"}).status == 0);

    // librsvg/libxml messages hold newlines; they reach the terminal as one line.
    test::TempDir dir;
    for (const char* svg : {"<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\"M0 0\n",
                            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" height=\"10\">\n<foo:bar/></svg>"}) {
        CAPTURE(svg);
        auto r = test::run({"render", dir.write("bad.svg", svg), "-o", dir.file("x.png")});
        CHECK(r.status == 65);
        CHECK(lines(r.err) == 1);
        // In splice's words, located: splice's reader (as convert) or librsvg's libxml2 (a namespace).
        const std::string at = "splice: " + dir.file("bad.svg") + ":";
        CHECK(r.err.rfind(at, 0) == 0);
        CHECK(r.err.size() > at.size());
        CHECK(std::isdigit(static_cast<unsigned char>(r.err[at.size()])));
        CHECK(r.err.find(": XML: ") != std::string::npos);
        CHECK(r.err.find("Error domain") == std::string::npos);
    }
}

TEST_CASE("a mistyped option is named with the nearest one of its command; exit 64 before any input is read") {
    test::TempDir dir;
    std::string c = dir.write("t.pts", kCurve);
    // CLI11 alone took `path` as the input and complained about t.pts.
    auto too = test::run({"convert", "--too", "path", c});
    CHECK(too.status == 64);
    CHECK(too.out.empty());
    CHECK(too.err == "splice: unknown option --too for splice convert; did you mean --to? (see splice convert --help)\n");
    CHECK(test::run({"convert", "--too=path", c}).err.find("did you mean --to?") != std::string::npos);
    CHECK(test::run({"compare", "a.png", "b.png", "--thresh", "0.1"}).err.find("did you mean --threshold?") != std::string::npos);
    CHECK(test::run({"info", c, "--jsno"}).err.find("did you mean --json?") != std::string::npos);
    CHECK(test::run({"golden", "check", "M", "--junt", "j.xml"}).err ==
          "splice: unknown option --junt for splice golden check; did you mean --junit? (see splice golden check --help)\n");
    // Nothing near: no guess.
    CHECK(test::run({"flatten", c, "--zzzzzz"}).err == "splice: unknown option --zzzzzz for splice flatten (see splice flatten --help)\n");
    // Before any command: an unknown option, not "a subcommand is required".
    auto top = test::run({"--foo"});
    CHECK(top.status == 64);
    CHECK(top.err == "splice: unknown option --foo (see splice --help)\n");
    auto early = test::run({"--to", "path", "convert", c});
    CHECK(early.status == 64);
    CHECK(early.err.find("unknown option --to; --to is an option of splice convert, ") != std::string::npos);
    CHECK(early.err.find(": put it after the command (see splice --help)\n") != std::string::npos);
    // Values that start with '-' are values: negative numbers, '-' for stdin, an option's next word.
    CHECK(test::run({"sample", "-", "--at", "-0,0.5"}, kCurve).status == 0);
    CHECK(test::run({"convert", "--tension", "-0.5", "--to", "path", c}).status == 0);
    CHECK(test::run({"convert", "-o", "-", "--to", "path", c}).status == 0);
    CHECK(test::run({"convert", "--help"}).status == 0);
    CHECK(test::run({"--version"}).status == 0);
}

TEST_CASE("output names: an extension of a format the command does not write is refused; --to against it warns") {
    test::TempDir dir;
    std::string c = dir.write("t.pts", kCurve);
    // convert writes text: a .png (or .jpg) name is a mistake, pointed at render; nothing is written.
    auto png = test::run({"convert", c, "-o", dir.file("x.png")});
    CHECK(png.status == 64);
    CHECK(png.err == "splice: " + dir.file("x.png") +
                         ": convert writes svg, path, bezier, json, css, smil or waapi, not png; to draw the curves as PNG or PDF: splice render\n");
    CHECK(test::run({"convert", c, "-o", dir.file("x.JPG")}).status == 64);
    CHECK(test::run({"convert", c, "--to", "path", "-o", dir.file("x.PDF")}).status == 64);
    CHECK(dir.list() == std::vector<std::string>{"t.pts"});
    // The extension decides without --to, whatever its case.
    CHECK(test::run({"convert", c, "-o", dir.file("x.SVG")}).status == 0);
    CHECK(test::slurp(dir.file("x.SVG")).rfind("<?xml", 0) == 0);
    CHECK(test::run({"convert", c, "-o", dir.file("x.Json")}).status == 0);
    CHECK(test::slurp(dir.file("x.Json")).rfind("{", 0) == 0);
    // --to against the extension: written as asked, with a warning.
    auto against = test::run({"convert", c, "--to", "path", "-o", dir.file("y.svg")});
    CHECK(against.status == 0);
    CHECK(against.err == "splice: warning: " + dir.file("y.svg") + ": writing path into a .svg name (that is svg)\n");
    CHECK(test::slurp(dir.file("y.svg")).rfind("M", 0) == 0);
    CHECK(test::run({"convert", c, "--to", "bezier", "-o", dir.file("y.txt")}).err.empty());
    // sample, flatten, info: the same rule over their formats; other extensions are the user's (.dat).
    auto table = test::run({"sample", c, "-o", dir.file("s.json")});
    CHECK(table.status == 0);
    CHECK(table.err == "splice: warning: " + dir.file("s.json") + ": writing text into a .json name (that is json)\n");
    CHECK(test::run({"sample", c, "--to", "csv", "-o", dir.file("s.CSV")}).err.empty());
    CHECK(test::run({"sample", c, "-o", dir.file("s.dat")}).err.empty());
    CHECK(test::run({"sample", c, "-o", dir.file("s.svg")}).status == 64);
    auto flat = test::run({"flatten", c, "--flatness", "0.5", "-o", dir.file("f.pdf")});
    CHECK(flat.status == 64);
    CHECK(flat.err.find(": flatten writes text, svg, json or info, not pdf; ") != std::string::npos);
    CHECK(test::run({"flatten", c, "--flatness", "0.5", "--to", "svg", "-o", dir.file("f.svg")}).err.empty());
    CHECK(test::run({"info", c, "-o", dir.file("i.png")}).status == 64);
    CHECK(test::run({"info", c, "--json", "-o", dir.file("i.json")}).err.empty());
    CHECK(test::run({"info", c, "-o", dir.file("i.json")}).err.find("warning: ") != std::string::npos);
}

TEST_CASE("every JSON output starts with its schema name and version") {
    test::TempDir dir;
    std::string c = dir.write("t.pts", kCurve);
    auto starts = [](const test::Run& r, const std::string& schema) {
        CAPTURE(r.out);
        CHECK(r.status == 0);
        CHECK(r.out.rfind("{\"schema\": \"" + schema + "\", ", 0) == 0);
    };
    starts(test::run({"info", c, "--json"}), "splice.info/1");
    starts(test::run({"distance", c, c, "--json"}), "splice.distance/1");
    starts(test::run({"sample", c, "--to", "json"}), "splice.sample/1");
    starts(test::run({"sample", c, "--function", "0,1", "--to", "json"}), "splice.sample/1");
    starts(test::run({"flatten", c, "--flatness", "0.5", "--to", "json"}), "splice.flatten/1");
    std::string png = dir.file("a.png");
    REQUIRE(test::run({"render", c, "-o", png}).status == 0);
    starts(test::run({"compare", png, png, "--json"}), "splice.compare/2");
}

TEST_CASE("fit and offset follow the output-name rule: SVG text is never written into a .png name") {
    test::TempDir dir;
    std::string in = dir.write("c.pts", "0 0\n1 2\n3 1\n4 3\n");
    auto fit = test::run({"fit", in, "--tolerance", "0.1", "-o", dir.file("f.png")});
    CHECK(fit.status == 64);
    CHECK(fit.err.find("fit writes svg, path, bezier, json or pts, not png") != std::string::npos);
    auto off = test::run({"offset", in, "--distance", "1", "--tolerance", "0.01", "-o", dir.file("o.png")});
    CHECK(off.status == 64);
    CHECK(off.err.find("offset writes svg, path, bezier or json, not png") != std::string::npos);
    CHECK(dir.list().size() == 1);  // the input only
    // Numbers in messages are written as splice writes them, not as printf's %f.
    auto tiny = test::run({"offset", in, "--distance", "1e6", "--tolerance", "1e-9"});
    CHECK(tiny.status == 64);
    CHECK(tiny.err.find("--tolerance 1e-09 is below 1e-12 of the coordinates and distance (1e+06)") != std::string::npos);
}

TEST_CASE("did you mean: commands, choices and .pts directives as for options (one edit-distance rule)") {
    test::TempDir dir;
    std::string c = dir.write("t.pts", kCurve);
    auto cmd = test::run({"rendr", c});
    CHECK(cmd.status == 64);
    CHECK(cmd.err == "splice: unknown command \"rendr\"; did you mean render? (splice commands: convert, render, compare, "
                     "golden, sample, info, flatten, distance, fit, offset; see splice --help)\n");
    CHECK(test::run({"golden", "chek"}).err.find("\"chek\"; did you mean check?") != std::string::npos);
    auto basis = test::run({"convert", c, "--basis", "catmul-rom"});
    CHECK(basis.status == 64);
    CHECK(basis.err.find("found catmul-rom; did you mean catmull-rom?") != std::string::npos);
    CHECK(basis.err.find("--basis: expected one of ") == 0 + std::string("splice: ").size());
    CHECK(test::run({"convert", c, "--basis", "Catmull-Rom"}).status == 0);  // any case, as before
    CHECK(test::run({"convert", c, "--to", "jsno"}).err.find("did you mean json?") != std::string::npos);
    CHECK(test::run({"render", c, "-f", "pnf", "-o", dir.file("x.png")}).err.find("did you mean png?") != std::string::npos);
    // Nothing near: the list, no guess.
    auto far = test::run({"convert", c, "--ends", "zzzzzz"});
    CHECK(far.status == 64);
    CHECK(far.err.find("did you mean") == std::string::npos);
    CHECK(far.err.find("expected one of interpolate") != std::string::npos);
    // .pts directives and bases.
    auto d = test::run({"convert", dir.write("d.pts", "strok red\n0 0\n1 1\n2 0\n3 1\n")});
    CHECK(d.status == 65);
    CHECK(d.err == "splice: " + dir.file("d.pts") + ":1:1: unknown directive \"strok\"; did you mean stroke?\n");
    auto b = test::run({"convert", dir.write("b.pts", "basis catmul-rom\n0 0\n1 1\n2 0\n3 1\n")});
    CHECK(b.status == 65);
    CHECK(b.err.find(":1:7: unknown basis \"catmul-rom\"") != std::string::npos);
    CHECK(b.err.find("; did you mean catmull-rom?\n") != std::string::npos);
    // --help still lists the choices (CLI11 described IsMember so; so does one_of).
    CHECK(test::run({"convert", "--help"}).out.find("--to TEXT:{svg,path,bezier,json,css,smil,waapi}") != std::string::npos);
}

TEST_CASE("render -h without a value is the height asking for one; -v alone points at --version") {
    test::TempDir dir;
    std::string c = dir.write("c.pts", kCurve);
    auto h = test::run({"render", c, "-h"});
    CHECK(h.status == 64);
    CHECK(h.err == "splice: -h is --height here and needs a value; help is --help or -?\n");
    auto ho = test::run({"render", c, "-h", "-o", dir.file("x.png")});
    CHECK(ho.status == 64);
    CHECK(ho.err == "splice: -h is --height here and needs a value; help is --help or -?\n");
    CHECK(test::run({"render", c, "-h", "50", "-o", dir.file("y.png")}).status == 0);
    auto v = test::run({"render", "-v"});
    CHECK(v.status == 64);
    CHECK(v.err == "splice: unknown option -v for splice render; for the version use splice --version\n");
    CHECK(test::run({"convert", c, "-v", "-o", dir.file("z.svg")}).status == 0);  // -v stays --verbose
    CHECK(dir.list().size() == 3);  // c.pts, y.png, z.svg
}
