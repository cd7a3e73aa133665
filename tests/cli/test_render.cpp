// render through the real binary: sizes, equality with rsvg-convert,
// limits, determinism, atomic output (what each command loads:
// test_graphics_modules.cpp; compare and golden: test_compare.cpp, test_golden.cpp).
#include <doctest/doctest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>

#include "support.hpp"

namespace {

const std::string kSrc = SPLICE_SOURCE_DIR;
const std::string kDemo = kSrc + "/examples/demo.pts";

using test::png_size;
using test::sh;
using test::Size;

}  // namespace

TEST_CASE("render: size rules, and the same pixels as rsvg-convert on convert's SVG") {
    test::TempDir dir;
    auto png = dir.file("d.png"), svg = dir.file("d.svg"), ref = dir.file("ref.png");
    // At the natural size the default pen (1.5 pt) is the same in both.
    REQUIRE(test::run({"render", kDemo, "-o", png}).status == 0);
    REQUIRE(test::run({"convert", kDemo, "-o", svg}).status == 0);
    REQUIRE(sh("rsvg-convert '" + svg + "' -o '" + ref + "'") == 0);
    auto natural = test::run({"compare", png, ref});
    CHECK(natural.status == 0);
    CHECK(natural.out.rfind("equal: 0 pixels differ", 0) == 0);
    // At another size render keeps the pen 1.5 pt on the output while an SVG
    // viewer scales the SVG's with the picture; a pen in input units scales in
    // both, so there the pixels are the same at any size.
    std::string pen = dir.write("pen.pts", "stroke-width 2.5\n" + test::slurp(kDemo));
    REQUIRE(test::run({"render", pen, "-o", png, "--width", "400"}).status == 0);
    Size s = png_size(png);
    CHECK(s.w == 400);
    REQUIRE(test::run({"convert", pen, "-o", svg}).status == 0);
    REQUIRE(sh("rsvg-convert -w 400 '" + svg + "' -o '" + ref + "'") == 0);
    CHECK(png_size(ref).h == s.h);
    auto r = test::run({"compare", png, ref});
    CHECK(r.status == 0);
    CHECK(r.out.rfind("equal: 0 pixels differ", 0) == 0);
    REQUIRE(test::run({"convert", kDemo, "-o", svg}).status == 0);
    // --height alone keeps the aspect ratio; both stretch to exactly W x H
    // (rsvg-convert without -a), with -a they fit inside; all as rsvg-convert
    // sizes convert's SVG (its width and height: the larger side 512 px).
    for (std::vector<std::string> opt : {std::vector<std::string>{"--height", "100"},
                                         {"--height", "100", "--width", "100"},
                                         {"-h", "100", "-w", "100", "-a"},
                                         {"--zoom", "2", "--width", "300"},
                                         {"-z", "0.5"},
                                         {}}) {
        std::vector<std::string> args{"render", kDemo, "-o", png};
        args.insert(args.end(), opt.begin(), opt.end());
        REQUIRE(test::run(args).status == 0);
        std::string ropt;
        for (const auto& a : opt) ropt += a + " ";
        REQUIRE(sh("rsvg-convert " + ropt + "'" + svg + "' -o '" + ref + "'") == 0);
        CHECK_MESSAGE(png_size(png).w == png_size(ref).w, ropt);
        CHECK_MESSAGE(png_size(png).h == png_size(ref).h, ropt);
    }
    REQUIRE(test::run({"render", kDemo, "-o", png}).status == 0);
    CHECK(png_size(png).w == 512);  // the default: the larger side 512 px
    REQUIRE(test::run({"render", kDemo, "-o", png, "--height", "100", "--width", "100"}).status == 0);
    CHECK(png_size(png).w == 100);
    CHECK(png_size(png).h == 100);
    CHECK(test::run({"render", kDemo, "-o", png, "--zoom", "2", "--x-zoom", "3"}).status == 64);
}

TEST_CASE("render: SVG input goes through librsvg and matches rsvg-convert") {
    test::TempDir dir;
    std::string fig = kSrc + "/golden/inputs/figure.svg";
    auto ours = dir.file("a.png"), theirs = dir.file("b.png");
    for (std::vector<std::string> opt : {std::vector<std::string>{"--width", "300"}, {"--zoom", "1.5"}, {"--height", "77"}}) {
        std::vector<std::string> args{"render", fig, "-o", ours};
        args.insert(args.end(), opt.begin(), opt.end());
        REQUIRE(test::run(args).status == 0);
        std::string ropt = opt[0] == "--width" ? "-w " : opt[0] == "--zoom" ? "-z " : "-h ";
        REQUIRE(sh("rsvg-convert " + ropt + opt[1] + " '" + fig + "' -o '" + theirs + "'") == 0);
        auto r = test::run({"compare", ours, theirs});
        CHECK_MESSAGE(r.status == 0, opt[0] << ": " << r.out);
    }
    REQUIRE(test::run({"render", fig, "-o", ours, "--background", "white"}).status == 0);
    REQUIRE(sh("rsvg-convert -b white '" + fig + "' -o '" + theirs + "'") == 0);
    CHECK(test::run({"compare", ours, theirs}).status == 0);
    auto bad = test::run({"render", fig, "-o", ours, "--show", "points"});
    CHECK(bad.status == 64);
    auto junk = test::run({"render", dir.write("x.svg", "<svg><rect"), "-o", ours});
    CHECK(junk.status == 65);
}

TEST_CASE("render: limits are refused before allocation, with exit 65 and no output") {
    test::TempDir dir;
    auto out = dir.file("big.png");
    auto r = test::run({"render", kDemo, "-o", out, "--width", "40000"});
    CHECK(r.status == 65);
    CHECK(r.err.find("32767 px per side") != std::string::npos);
    r = test::run({"render", kDemo, "-o", out, "--width", "20000"});  // 20000 x ~11000
    CHECK(r.status == 65);
    CHECK(r.err.find("--max-pixels") != std::string::npos);
    r = test::run({"render", kDemo, "-o", out, "--max-pixels", "1000"});
    CHECK(r.status == 65);
    CHECK(dir.list().empty());
}

TEST_CASE("render: bad options and data; nothing is left behind") {
    test::TempDir dir;
    auto out = dir.file("o.png");
    CHECK(test::run({"render", kDemo, "-o", out, "--stroke", "blu"}).status == 64);
    CHECK(test::run({"render", kDemo, "-o", out, "--show", "pionts"}).status == 64);
    CHECK(test::run({"render", kDemo, "-o", out, "--dash", "0,0"}).status == 64);
    auto r = test::run({"render", dir.write("s.pts", "stroke #12\n0 0\n1 1\n"), "-o", out});
    CHECK(r.status == 65);
    CHECK(r.err.find("s.pts:1:8: expected a color") != std::string::npos);
    CHECK(test::run({"render", dir.file("missing.pts"), "-o", out}).status == 66);
    auto in = dir.write("in.pts", "0 0\n1 1\n2 0\n");
    CHECK(test::run({"render", in, "--to", "png", "-o", in}).status == 64);  // never overwrites its input
    auto list = dir.list();
    CHECK(list.size() == 2);  // s.pts and in.pts only
}

TEST_CASE("render: output is deterministic; PDF/PS dates only from SOURCE_DATE_EPOCH") {
    test::TempDir dir;
    std::string fig = kSrc + "/golden/inputs/bezier-cubic.pts";
    for (std::string ext : {"png", "pdf", "ps", "eps", "svg"}) {
        auto a = dir.file("a." + ext), b = dir.file("b." + ext);
        REQUIRE(test::run({"render", fig, "-o", a, "--show", "points,labels"}).status == 0);
        REQUIRE(test::run({"render", fig, "-o", b, "--show", "points,labels"}).status == 0);
        CHECK_MESSAGE(test::slurp(a) == test::slurp(b), ext);
        CHECK(test::slurp(a).size() > 100);
    }
    CHECK(test::slurp(dir.file("a.pdf")).rfind("%PDF-", 0) == 0);
    CHECK(test::slurp(dir.file("a.ps")).rfind("%!PS-Adobe", 0) == 0);
    CHECK(test::slurp(dir.file("a.eps")).find("EPSF") != std::string::npos);
    CHECK(test::slurp(dir.file("a.ps")).find("CreationDate") == std::string::npos);
    CHECK(test::slurp(dir.file("a.pdf")).find("CreationDate") == std::string::npos);
    setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
    auto pdf = dir.file("e.pdf"), ps = dir.file("e.ps");
    auto r1 = test::run({"render", fig, "-o", pdf});
    auto r2 = test::run({"render", fig, "-o", ps});
    unsetenv("SOURCE_DATE_EPOCH");
    REQUIRE(r1.status == 0);
    REQUIRE(r2.status == 0);
    CHECK(test::slurp(pdf).find("/CreationDate (20231114221320Z)") != std::string::npos);
    CHECK(test::slurp(ps).find("%%CreationDate: Tue Nov 14 22:13:20 2023") != std::string::npos);
}

TEST_CASE("render speaks of a broken SVG as convert does: FILE:LINE:COL for XML, the same path-data warning") {
    test::TempDir dir;
    auto bad = dir.write("bad.svg", "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>\n<rect/>\n</sv>\n");
    auto r = test::run({"render", bad, "-o", dir.file("x.png")});
    CHECK(r.status == 65);
    auto c = test::run({"convert", bad, "-o", dir.file("x.svg")});
    CHECK(c.status == 65);
    CHECK(r.err == c.err);
    CHECK(r.err.rfind("splice: " + bad + ":3:", 0) == 0);
    CHECK(r.err.find("Error domain") == std::string::npos);
    auto path = dir.write("path.svg", "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>\n"
                                      "<path d='M 1 1 L 5 5 L 9 x 3' stroke='black'/>\n</svg>\n");
    auto rp = test::run({"render", path, "-o", dir.file("p.png")});
    CHECK(rp.status == 0);
    auto cp = test::run({"convert", path, "-o", dir.file("p.svg")});
    CHECK(cp.status == 0);
    CHECK(rp.err == cp.err);
    CHECK(rp.err.rfind("splice: " + path + ":2:", 0) == 0);
    CHECK(rp.err.find("warning") != std::string::npos);
    CHECK(dir.list().size() == 4);  // bad.svg, path.svg, p.png, p.svg: nothing for the broken one
}

TEST_CASE("stroke rgb(255, 0, 0) in a .pts draws as --stroke 'rgb(255, 0, 0)' does") {
    test::TempDir dir;
    const std::string points = "0 0\n10 20\n30 10\n40 30\n";
    auto a = dir.write("a.pts", "stroke rgb(255,0,0)\nfill rgba(0, 0, 255, 0.5)\n" + points);
    auto b = dir.write("b.pts", points);
    REQUIRE(test::run({"render", a, "-o", dir.file("a.png")}).status == 0);
    REQUIRE(test::run({"render", b, "--stroke", "rgb(255,0,0)", "--fill", "rgba(0, 0, 255, 0.5)", "-o", dir.file("b.png")})
                .status == 0);
    REQUIRE(test::run({"render", b, "-o", dir.file("black.png")}).status == 0);
    CHECK(test::run({"compare", dir.file("a.png"), dir.file("b.png")}).status == 0);
    CHECK(test::run({"compare", dir.file("a.png"), dir.file("black.png")}).status == 1);
    auto open = test::run({"render", dir.write("o.pts", "stroke rgb(255, 0\n" + points), "-o", dir.file("o.png")});
    CHECK(open.status == 65);
    CHECK(open.err == "splice: " + dir.file("o.pts") + ":1:11: expected ')' to close \"rgb(\"\n");
    // Points keep their one comma.
    REQUIRE(test::run({"convert", dir.write("p.pts", "0,0\n10,20\n30,10\n40,30\n"), "--to", "path"}).status == 0);
}

TEST_CASE("hsl() colours: in a .pts, on the command line and as -b, the same colour as rgb()") {
    test::TempDir dir;
    const std::string points = "0 0\n10 20\n30 10\n40 30\n";
    auto h = dir.write("h.pts", "stroke hsl(0, 100%, 50%)\nfill hsla(240deg 100% 50% / 0.5)\n" + points);
    auto b = dir.write("b.pts", points);
    REQUIRE(test::run({"render", h, "-b", "hsl(120 100% 25%)", "-o", dir.file("h.png")}).status == 0);
    REQUIRE(test::run({"render", b, "--stroke", "hsl(0,100%,50%)", "--fill", "hsla(240, 100%, 50%, 50%)", "-b",
                       "hsl(0.3333333333turn 100% 25%)", "-o", dir.file("o.png")})
                .status == 0);
    REQUIRE(test::run({"render", b, "--stroke", "rgb(255,0,0)", "--fill", "rgba(0, 0, 255, 0.5)", "-b", "rgb(0 127.5 0)",
                       "-o", dir.file("r.png")})
                .status == 0);
    CHECK(test::run({"compare", dir.file("h.png"), dir.file("r.png")}).status == 0);
    CHECK(test::run({"compare", dir.file("o.png"), dir.file("r.png")}).status == 0);
    // convert writes the colour into its SVG as hex.
    auto svg = test::run({"convert", h});
    CHECK(svg.out.find("stroke=\"#ff0000\"") != std::string::npos);
    auto bad = test::run({"render", dir.write("bad.pts", "stroke hsl(10%, 100%, 50%)\n" + points), "-o", dir.file("bad.png")});
    CHECK(bad.status == 65);
    CHECK(bad.err.rfind("splice: " + dir.file("bad.pts") + ":1:8: expected a color", 0) == 0);
    CHECK_FALSE(std::ifstream(dir.file("bad.png")).good());
    auto opt = test::run({"render", b, "--stroke", "hsl(0, 100%)", "-o", dir.file("bad.png")});
    CHECK(opt.status == 64);
    CHECK(opt.err.find("--stroke") != std::string::npos);
}

TEST_CASE("render to a terminal refuses to write PNG or PDF bytes there (64), and says to use -o") {
    test::TempDir dir;
    std::string bin = SPLICE_BINARY;
    std::string err = dir.file("err.txt");
    // script(1) runs the command with a terminal for its standard output.
    auto on_terminal = [&](const std::string& args) {
        int st = test::sh("script -qec \"'" + bin + "' render '" + kDemo + "' " + args + " 2> '" + err +
                          "'\" /dev/null > /dev/null");
        return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    };
    CHECK(on_terminal("") == 64);
    CHECK(test::slurp(err) == "splice: standard output is a terminal: name a file with -o (-o picture.png) or pipe the "
                              "PNG to a program\n");
    CHECK(on_terminal("-f pdf") == 64);
    CHECK(test::slurp(err).find("-o picture.pdf") != std::string::npos);
    // SVG is text a terminal may show; -o and a pipe are as before.
    CHECK(on_terminal("-f svg") == 0);
    CHECK(on_terminal("-o '" + dir.file("t.png") + "'") == 0);
    CHECK(test::slurp(dir.file("t.png")).rfind("\x89PNG", 0) == 0);
    auto piped = test::run({"render", kDemo});
    CHECK(piped.status == 0);
    CHECK(piped.out.rfind("\x89PNG", 0) == 0);
}
