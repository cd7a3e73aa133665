// A Makefile written for rsvg-convert keeps working with `splice render`
// substituted: the same command lines (-w, -h, -z, -x/-y, -a, -b, -f, -o,
// -d/-p, stdin/stdout) give the same image sizes, and for SVG input the same
// pixels. Also render's own rsvg-convert habits: -h is the height, -? is
// help, output extensions, rgb() colours, --unlimited, the y-up directive and
// plots (--show axes,grid).
#include <doctest/doctest.h>

#include <fstream>

#include "support.hpp"

namespace {

const std::string kSrc = SPLICE_SOURCE_DIR;

// Every line runs with $(RSVG) = rsvg-convert, then = splice render.
const char* const kMakefile =
    "RSVG ?= rsvg-convert\n"
    "all:\n"
    "\t$(RSVG) -w 300 fig.svg -o w.png\n"
    "\t$(RSVG) -h 80 fig.svg -o h.png\n"
    "\t$(RSVG) -w 300 -h 100 fig.svg -o wh.png\n"
    "\t$(RSVG) -w 300 -h 100 -a fig.svg -o wha.png\n"
    "\t$(RSVG) -a -w 90 -h 300 -o awh.png fig.svg\n"
    "\t$(RSVG) -z 1.5 -b white fig.svg -o zb.png\n"
    "\t$(RSVG) -z 2 -w 250 fig.svg -o zw.png\n"
    "\t$(RSVG) -z 2 -w 250 -h 90 -a fig.svg -o zwha.png\n"
    "\t$(RSVG) -x 2 -y 0.5 fig.svg -o xy.png\n"
    "\t$(RSVG) --width=120 --background-color='rgba(0,0,255,0.25)' fig.svg -o rgba.png\n"
    "\t$(RSVG) -b 'rgb(255 128 0)' -h 50 fig.svg -o rgb.png\n"
    "\t$(RSVG) -d 192 -p 48 mm.svg -o dpi.png\n"
    "\t$(RSVG) -f png -h 60 fig.svg > stdout.png\n"
    "\t$(RSVG) -w 70 < fig.svg > stdin.png\n"
    "\t$(RSVG) -f pdf -w 200 fig.svg -o fig.pdf\n"
    "\t$(RSVG) -w 200 demo.svg -o demo.png\n"
    "\t$(RSVG) -z 0.5 demo.svg -o demo-z.png\n";

const char* const kOutputs[] = {"w.png",   "h.png",   "wh.png",  "wha.png",    "awh.png",   "zb.png",
                                "zw.png",  "zwha.png", "xy.png", "rgba.png",   "rgb.png",   "dpi.png",
                                "stdout.png", "stdin.png", "demo.png", "demo-z.png"};

}  // namespace

TEST_CASE("a Makefile for rsvg-convert gives the same images with splice render substituted") {
    test::TempDir theirs, ours;
    const std::string fig = kSrc + "/golden/inputs/figure.svg";
    const std::string mm =
        "<svg xmlns='http://www.w3.org/2000/svg' width='20mm' height='10mm' viewBox='0 0 20 10'>"
        "<circle cx='10' cy='5' r='4' fill='teal'/></svg>\n";
    const std::string splice = std::string(SPLICE_BINARY);
    for (test::TempDir* d : {&theirs, &ours}) {
        d->write("Makefile", kMakefile);
        d->write("fig.svg", test::slurp(fig));
        d->write("mm.svg", mm);
        // A .pts figure through convert: its SVG says the same size render draws.
        REQUIRE(test::run({"convert", kSrc + "/examples/demo.pts", "-o", d->file("demo.svg")}).status == 0);
    }
    REQUIRE(test::sh("make -s -C '" + theirs.file("") + "' RSVG=rsvg-convert") == 0);
    REQUIRE(test::sh("make -s -C '" + ours.file("") + "' RSVG='" + splice + " render'") == 0);
    for (const char* name : kOutputs) {
        CAPTURE(name);
        test::Size a = test::png_size(theirs.file(name)), b = test::png_size(ours.file(name));
        CHECK(a.w == b.w);
        CHECK(a.h == b.h);
        auto r = test::run({"compare", theirs.file(name), ours.file(name)});
        CHECK_MESSAGE(r.status == 0, r.out);
    }
    // PDF pages: the same size (poppler draws both back at 96 dpi).
    auto a = theirs.file("a.png"), b = ours.file("b.png");
    REQUIRE(test::run({"render", theirs.file("fig.pdf"), "-o", a}).status == 0);
    REQUIRE(test::run({"render", ours.file("fig.pdf"), "-o", b}).status == 0);
    CHECK(test::png_size(a).w == test::png_size(b).w);
    CHECK(test::png_size(a).h == test::png_size(b).h);
    CHECK(test::slurp(ours.file("fig.pdf")).rfind("%PDF-", 0) == 0);
}

TEST_CASE("render: -h is the height, -? and --help are help") {
    test::TempDir dir;
    auto png = dir.file("h.png");
    auto r = test::run({"render", kSrc + "/examples/demo.pts", "-h", "100", "-o", png});
    REQUIRE(r.status == 0);
    CHECK(test::png_size(png).h == 100);
    auto help = test::run({"render", "-?"});
    CHECK(help.status == 0);
    CHECK(help.out.find("--keep-aspect-ratio") != std::string::npos);
    CHECK(test::run({"render", "--help"}).out == help.out);
}

TEST_CASE("render: output extensions, any case; --to against the extension warns") {
    test::TempDir dir;
    const std::string demo = kSrc + "/examples/demo.pts";
    auto jpg = test::run({"render", demo, "-o", dir.file("x.jpg")});
    CHECK(jpg.status == 64);
    CHECK(jpg.err.find(".jpg") != std::string::npos);
    CHECK(jpg.err.find("png, pdf, ps, eps, svg or tikz") != std::string::npos);
    CHECK(dir.list().empty());
    REQUIRE(test::run({"render", demo, "-o", dir.file("x.PDF")}).status == 0);
    CHECK(test::slurp(dir.file("x.PDF")).rfind("%PDF-", 0) == 0);
    auto w = test::run({"render", demo, "--to", "png", "-o", dir.file("x.svg")});
    REQUIRE(w.status == 0);
    CHECK(w.err.find("warning") != std::string::npos);
    CHECK(w.err == "splice: warning: " + dir.file("x.svg") + ": writing png into a .svg name (that is svg)\n");
    CHECK(test::slurp(dir.file("x.svg")).rfind("\x89PNG", 0) == 0);
    REQUIRE(test::run({"render", demo, "-f", "PDF", "-o", dir.file("y.pdf")}).status == 0);  // -f: any case
    CHECK(test::slurp(dir.file("y.pdf")).rfind("%PDF-", 0) == 0);
    CHECK(test::run({"render", demo, "-b", "rgb(1, 2)", "-o", dir.file("z.png")}).status == 64);
}

TEST_CASE("render --unlimited reads an SVG with an attribute over libxml2's 10 MB limit") {
    test::TempDir dir;
    std::string v;
    while (v.size() < 10'500'000) v += "ab01 cd23 ";
    auto big = dir.write("big.svg", "<svg xmlns='http://www.w3.org/2000/svg' width='40' height='20'><g class='" + v +
                                        "'><path d='M0 0 L40 20' stroke='black'/></g></svg>\n");
    auto png = dir.file("big.png");
    auto refused = test::run({"render", big, "-o", png});
    CHECK(refused.status == 65);
    CHECK(dir.list().size() == 1);
    auto ok = test::run({"render", big, "--unlimited", "-o", png});
    CHECK(ok.status == 0);
    CHECK(test::png_size(png).w == 40);
    CHECK(test::run({"render", big, "-u", "--max-input-size", "10", "-o", png}).status == 64);  // one or the other
}

TEST_CASE("the y-up directive flips render and convert like --y-up") {
    test::TempDir dir;
    auto up = dir.write("up.pts", "y-up\n0 0\n10 20\n30 10\n40 30\n");
    auto plain = dir.write("plain.pts", "0 0\n10 20\n30 10\n40 30\n");
    auto a = dir.file("a.png"), b = dir.file("b.png"), c = dir.file("c.png"), svg = dir.file("up.svg");
    REQUIRE(test::run({"render", up, "-o", a, "-w", "200"}).status == 0);
    REQUIRE(test::run({"render", plain, "--y-up", "-o", b, "-w", "200"}).status == 0);
    CHECK(test::slurp(a) == test::slurp(b));
    REQUIRE(test::run({"render", plain, "-o", c, "-w", "200"}).status == 0);
    CHECK(test::slurp(a) != test::slurp(c));
    REQUIRE(test::run({"convert", up, "-o", svg}).status == 0);
    CHECK(test::slurp(svg).find("transform=\"matrix(1 0 0 -1 0 ") != std::string::npos);
    // convert's SVG against render at the natural size, where the default pen
    // (1.5 pt on the output) is the same in both.
    REQUIRE(test::run({"render", up, "-o", a}).status == 0);
    REQUIRE(test::sh("rsvg-convert '" + svg + "' -o '" + c + "'") == 0);
    CHECK(test::run({"compare", a, c}).status == 0);
    auto late = test::run({"render", dir.write("late.pts", "curve a\ny-up\n0 0\n1 1\n"), "-o", c});
    CHECK(late.status == 65);
    CHECK(late.err.find("late.pts:2:1: y-up is the whole figure's orientation") != std::string::npos);
}

TEST_CASE("plots: --show axes,grid with -w and -h scale x and y separately") {
    test::TempDir dir;
    // θ(t) over t in [0, 2] with values up to 60.
    auto th = dir.write("theta.pts", "y-up\nbasis bezier-spline\n0 0\n0.5 60\n1.5 -10\n2 50\n");
    auto png = dir.file("p.png"), plain = dir.file("q.png");
    REQUIRE(test::run({"render", th, "-w", "600", "-h", "400", "--show", "axes,grid", "-o", png}).status == 0);
    CHECK(test::png_size(png).w == 600);
    CHECK(test::png_size(png).h == 400);
    REQUIRE(test::run({"render", th, "-w", "600", "-h", "400", "-o", plain}).status == 0);
    CHECK(test::run({"compare", png, plain}).status != 0);  // the axes are drawn
    REQUIRE(test::run({"render", th, "--show", "axes", "-o", png}).status == 0);
    CHECK(test::png_size(png).w == 512);  // a plot's default: 512 x 384
    CHECK(test::png_size(png).h == 384);
    CHECK(test::run({"render", th, "--show", "axis", "-o", png}).status == 64);
}

TEST_CASE("rsvg-convert's -i, -s and page options: the same PNG pixels and PDF boxes as rsvg-convert") {
    // Each line runs with rsvg-convert and with splice render; the PNGs must
    // have the same size and pixels, the PDFs the same MediaBox.
    const char* const makefile =
        "RSVG ?= rsvg-convert\n"
        "all:\n"
        "\t$(RSVG) -i c ids.svg -o id.png\n"
        "\t$(RSVG) --export-id '#r' -w 100 ids.svg -o idw.png\n"
        "\t$(RSVG) -i g -z 2 -b white ids.svg -o idg.png\n"
        "\t$(RSVG) -s style.css ids.svg -o css.png\n"
        "\t$(RSVG) --stylesheet=style.css -i c ids.svg -o cssid.png\n"
        "\t$(RSVG) --page-width 300 --page-height 200 --left 10 --top 20 -b white ids.svg -o page.png\n"
        "\t$(RSVG) --page-width 3in --page-height 2in --left 1cm ids.svg -o pagein.png\n"
        "\t$(RSVG) --page-width 100.4 --page-height 50.6 -w 100 ids.svg -o pagefrac.png\n"
        "\t$(RSVG) -i c --page-width 300 --page-height 200 --left 5 --top 7 ids.svg -o idpage.png\n"
        "\t$(RSVG) -d 192 -p 48 --page-width 1in --page-height 1in --left 0.1in ids.svg -o pagedpi.png\n"
        "\t$(RSVG) -f pdf -i c ids.svg -o id.pdf\n"
        "\t$(RSVG) -f pdf --page-width 210mm --page-height 297mm --left 1cm --top 2cm ids.svg -o a4.pdf\n"
        "\t$(RSVG) -f pdf -i r --page-width 4in --page-height 3in ids.svg -o idpage.pdf\n";
    const char* const pngs[] = {"id.png",     "idw.png",       "idg.png",     "css.png",      "cssid.png",
                                "page.png",   "pagein.png",    "pagefrac.png", "idpage.png",  "pagedpi.png"};
    const char* const pdfs[] = {"id.pdf", "a4.pdf", "idpage.pdf"};
    const std::string svg =
        "<svg xmlns='http://www.w3.org/2000/svg' width='200' height='100' viewBox='0 0 200 100'>\n"
        "<rect id='r' x='20' y='10' width='50' height='30' fill='red'/>\n"
        "<g id='g' transform='translate(5 5)'><circle id='c' class='k' cx='150' cy='60' r='20' fill='blue' "
        "stroke='black' stroke-width='4'/><path d='M 100 80 L 120 90' stroke='green' stroke-width='3'/></g>\n"
        "</svg>\n";
    const std::string css = ".k { fill: orange; } rect { fill: purple; stroke: teal; stroke-width: 6px; }\n";
    test::TempDir theirs, ours;
    for (test::TempDir* d : {&theirs, &ours}) {
        d->write("Makefile", makefile);
        d->write("ids.svg", svg);
        d->write("style.css", css);
    }
    REQUIRE(test::sh("make -s -C '" + theirs.file("") + "' RSVG=rsvg-convert") == 0);
    REQUIRE(test::sh("make -s -C '" + ours.file("") + "' RSVG='" + std::string(SPLICE_BINARY) + " render'") == 0);
    for (const char* name : pngs) {
        CAPTURE(name);
        test::Size a = test::png_size(theirs.file(name)), b = test::png_size(ours.file(name));
        CHECK(a.w == b.w);
        CHECK(a.h == b.h);
        auto r = test::run({"compare", theirs.file(name), ours.file(name)});
        CHECK_MESSAGE(r.status == 0, r.out);
    }
    // The stylesheet did change the picture (else css.png proves nothing).
    CHECK(test::run({"compare", ours.file("css.png"), ours.file("page.png")}).status == 1);
    auto media_box = [](const std::string& pdf) {
        auto at = pdf.find("/MediaBox");
        return at == std::string::npos ? std::string("none") : pdf.substr(at, pdf.find(']', at) - at + 1);
    };
    for (const char* name : pdfs) {
        CAPTURE(name);
        std::string a = media_box(test::slurp(theirs.file(name))), b = media_box(test::slurp(ours.file(name)));
        CHECK(a != "none");
        CHECK(a == b);
    }
}

TEST_CASE("rsvg-convert's options: their errors") {
    test::TempDir dir;
    auto svg = dir.write("s.svg", "<svg xmlns='http://www.w3.org/2000/svg' width='20' height='10'>"
                                  "<rect id='r' width='5' height='5'/></svg>\n");
    auto png = dir.file("o.png");
    auto missing = test::run({"render", svg, "-i", "nope", "-o", png});
    CHECK(missing.status == 65);
    CHECK(missing.err == "splice: " + svg + ": no element with id \"nope\" (--export-id)\n");
    auto half = test::run({"render", svg, "--page-width", "30", "-o", png});
    CHECK(half.status == 64);
    CHECK(half.err == "splice: --page-width and --page-height go together (as in rsvg-convert): give both\n");
    auto unit = test::run({"render", svg, "--page-width", "10%", "--page-height", "5", "-o", png});
    CHECK(unit.status == 64);
    CHECK(unit.err.find("expected a length (a number, or with px, in, cm, mm, pt or pc), found 10%") != std::string::npos);
    auto huge = test::run({"render", svg, "--page-width", "1e6", "--page-height", "10", "-o", png});
    CHECK(huge.status == 64);
    CHECK(huge.err.find("32767") != std::string::npos);
    auto css = test::run({"render", svg, "-s", dir.file("none.css"), "-o", png});
    CHECK(css.status == 66);
    CHECK(css.err.find(dir.file("none.css")) != std::string::npos);
    auto pts = test::run({"render", kSrc + "/examples/demo.pts", "-i", "r", "-o", png});
    CHECK(pts.status == 64);
    CHECK(pts.err.find("--export-id applies to SVG input, not to control points") != std::string::npos);
    auto lone = test::run({"render", svg, "--left", "5", "-o", png});
    CHECK(lone.status == 0);
    CHECK(lone.err == "splice: warning: --left and --top place the picture on a page: without --page-width and "
                      "--page-height they do nothing (as in rsvg-convert)\n");
    CHECK(dir.list().size() == 2);  // s.svg and o.png (from the last run) only
}
