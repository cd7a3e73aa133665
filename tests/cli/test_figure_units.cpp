// Figures for papers, through the real binary: pens and sizes with units
// (length.hpp), the default pen fixed on the output, `frame`/--frame,
// `size`, whole-pixel SVG sizes, y up with axes, the PDF round trip of a plot.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "support.hpp"

namespace {

const std::string kSrc = SPLICE_SOURCE_DIR;

using test::png_size;
using test::sh;

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// `splice compare A B` says they are pixel-identical.
bool identical(const std::string& a, const std::string& b) {
    auto r = test::run({"compare", a, b});
    return r.status == 0 && r.out.rfind("equal: 0 pixels differ", 0) == 0;
}

// A figure's points scaled by k, with an optional header of directives.
std::string scaled(double k, const std::string& header = "") {
    const double p[][2] = {{0, 0}, {1, 3}, {2.5, 1}, {4, 3.2}, {6, 0.5}};
    std::ostringstream s;
    s.precision(17);
    s << header;
    for (auto& q : p) s << q[0] * k << ' ' << q[1] * k << '\n';
    return s.str();
}

// "Page size: 226.77 x 141.73 pts" → {226.77, 141.73}.
std::pair<double, double> pdf_page(const std::string& pdf) {
    FILE* f = popen(("pdfinfo '" + pdf + "' 2>/dev/null").c_str(), "r");
    std::pair<double, double> wh{0, 0};
    if (!f) return wh;
    char line[512];
    while (fgets(line, sizeof line, f))
        if (std::sscanf(line, "Page size: %lf x %lf", &wh.first, &wh.second) == 2) break;
    pclose(f);
    return wh;
}

}  // namespace

TEST_CASE("the default pen is 1.5 pt whatever the coordinates: a figure scaled by 1e-3, 1, 1e3 renders the same") {
    test::TempDir dir;
    std::string png[3];
    const double k[] = {1e-3, 1, 1e3};
    for (int i = 0; i < 3; ++i) {
        std::string pts = dir.file("s" + std::to_string(i) + ".pts");
        write(pts, scaled(k[i]));
        png[i] = dir.file("s" + std::to_string(i) + ".png");
        REQUIRE(test::run({"render", pts, "-o", png[i]}).status == 0);
        // The lecture elements too are sized on the output.
        std::string shown = dir.file("p" + std::to_string(i) + ".png");
        REQUIRE(test::run({"render", pts, "-o", shown, "--show", "points,polygon,joints"}).status == 0);
        if (i > 0) CHECK_MESSAGE(identical(shown, dir.file("p0.png")), k[i]);
    }
    CHECK(identical(png[0], png[1]));
    CHECK(identical(png[2], png[1]));
    // The default is exactly 1.5pt = 2px.
    std::string pts = dir.file("s1.pts"), explicit_pen = dir.file("e.png");
    REQUIRE(test::run({"render", pts, "-o", explicit_pen, "--stroke-width", "1.5pt"}).status == 0);
    CHECK(identical(explicit_pen, png[1]));
    REQUIRE(test::run({"render", pts, "-o", explicit_pen, "--stroke-width", "2px"}).status == 0);
    CHECK(identical(explicit_pen, png[1]));
    REQUIRE(test::run({"render", pts, "-o", explicit_pen, "--stroke-width", "3pt"}).status == 0);
    CHECK_FALSE(identical(explicit_pen, png[1]));
}

TEST_CASE("widths and dashes take px, pt, mm, cm, in; a bare number is input units") {
    test::TempDir dir;
    // A frame 512 units wide: 1 input unit is 1 px at the default size.
    const std::string head = "frame 0 0 512 256\n";
    auto render = [&](const std::string& name, const std::string& style) {
        std::string pts = dir.file(name + ".pts"), png = dir.file(name + ".png");
        write(pts, head + style + "20 20\n200 200\n480 40\n");
        auto r = test::run({"render", pts, "-o", png});
        REQUIRE_MESSAGE(r.status == 0, r.err);
        return png;
    };
    std::string a = render("in", "stroke-width 0.1in\ndash 0.2in 0.1in\n");
    CHECK(identical(a, render("pt", "stroke-width 7.2pt\ndash 14.4pt 7.2pt\n")));
    CHECK(identical(a, render("mm", "stroke-width 2.54mm\ndash 5.08mm 2.54mm\n")));
    CHECK(identical(a, render("cm", "stroke-width 0.254cm\ndash 0.508cm 0.254cm\n")));
    CHECK(identical(a, render("px", "stroke-width 9.6px\ndash 19.2px 9.6px\n")));
    CHECK(identical(a, render("bare", "stroke-width 9.6\ndash 19.2 9.6\n")));
    CHECK_FALSE(identical(a, render("thin", "stroke-width 9.6\ndash 19.2 9.6\nstroke-width 4pt\n")));
    // The command line takes the same lengths.
    std::string pts = dir.file("plain.pts"), png = dir.file("opt.png");
    write(pts, head + "20 20\n200 200\n480 40\n");
    REQUIRE(test::run({"render", pts, "-o", png, "--stroke-width", "7.2pt", "--dash", "0.2in,0.1in"}).status == 0);
    CHECK(identical(a, png));
    // Bad lengths: one line, located.
    write(pts, "stroke-width 2furlong\n0 0\n1 1\n");
    auto r = test::run({"render", pts, "-o", png});
    CHECK(r.status == 65);
    CHECK(r.err.find(":1:14: expected a number, or a length with a unit (px, pt, mm, cm or in), found \"2furlong\"") !=
          std::string::npos);
    write(pts, "dash 2pt 3\n0 0\n1 1\n");
    r = test::run({"render", pts, "-o", png});
    CHECK(r.status == 65);
    CHECK(r.err.find(":1:10: dash lengths are all in input units or all with a unit") != std::string::npos);
    r = test::run({"render", dir.file("plain.pts"), "-o", png, "--stroke-width", "2furlong"});
    CHECK(r.status == 64);
    CHECK(test::one_line_error(r));
}

TEST_CASE("convert's SVG draws pens with units as render does") {
    test::TempDir dir;
    std::string pts = dir.file("u.pts"), svg = dir.file("u.svg"), png = dir.file("u.png"), ref = dir.file("ref.png");
    for (std::string style : {"", "stroke-width 3pt\ndash 4mm 1mm\n", "stroke-width 0.2\n"}) {
        write(pts, style + scaled(7));
        REQUIRE(test::run({"render", pts, "-o", png}).status == 0);
        auto c = test::run({"convert", pts, "-o", svg});
        REQUIRE_MESSAGE(c.status == 0, c.err);
        REQUIRE(sh("rsvg-convert '" + svg + "' -o '" + ref + "'") == 0);
        auto r = test::run({"compare", png, ref, "--max-diff-pixels", "0", "--threshold", "0.02"});
        CHECK_MESSAGE(r.status == 0, style, r.out, r.err);
    }
}

TEST_CASE("-w/-h take lengths as rsvg-convert does, and `size W H` sets the page") {
    test::TempDir dir;
    std::string pts = dir.file("f.pts"), svg = dir.file("f.svg"), png = dir.file("f.png"), ref = dir.file("r.png");
    write(pts, scaled(1));
    REQUIRE(test::run({"convert", pts, "-o", svg}).status == 0);
    for (std::vector<std::string> opt : {std::vector<std::string>{"-w", "8cm"}, {"-w", "3in"}, {"-h", "200pt"}, {"-w", "96px"},
                                         {"-w", "50mm", "-h", "1in"}, {"-w", "2in", "--dpi-x", "150"}}) {
        std::vector<std::string> args{"render", pts, "-o", png};
        args.insert(args.end(), opt.begin(), opt.end());
        auto r = test::run(args);
        REQUIRE_MESSAGE(r.status == 0, r.err);
        std::string ropt;
        for (const auto& a : opt) ropt += a + " ";
        REQUIRE(sh("rsvg-convert " + ropt + "'" + svg + "' -o '" + ref + "'") == 0);
        CHECK_MESSAGE(png_size(png).w == png_size(ref).w, ropt);
        CHECK_MESSAGE(png_size(png).h == png_size(ref).h, ropt);
    }
    REQUIRE(test::run({"render", pts, "-o", png, "-w", "3in"}).status == 0);
    CHECK(png_size(png).w == 288);
    // The PDF page is exactly the size asked for: 8 cm = 226.77 pt.
    std::string pdf = dir.file("f.pdf");
    REQUIRE(test::run({"render", pts, "-o", pdf, "-w", "8cm", "-h", "5cm"}).status == 0);
    auto [w, h] = pdf_page(pdf);
    CHECK(std::fabs(w - 8 / 2.54 * 72) < 0.01);
    CHECK(std::fabs(h - 5 / 2.54 * 72) < 0.01);
    // The same from the file; the command line wins over it.
    write(pts, "size 8cm 5cm\n" + scaled(1));
    REQUIRE(test::run({"render", pts, "-o", pdf}).status == 0);
    std::tie(w, h) = pdf_page(pdf);
    CHECK(std::fabs(w - 226.77) < 0.01);
    CHECK(std::fabs(h - 141.73) < 0.01);
    REQUIRE(test::run({"render", pts, "-o", pdf, "--to", "eps"}).status == 0);
    REQUIRE(test::run({"render", pts, "-o", png, "-w", "100"}).status == 0);
    CHECK(png_size(png).w == 100);
    REQUIRE(test::run({"render", pts, "-o", png}).status == 0);
    CHECK(png_size(png).w == 303);  // 302.36 px, rounded up as rsvg-convert does
    CHECK(png_size(png).h == 189);
    // convert writes the size as given.
    auto c = test::run({"convert", pts});
    REQUIRE(c.status == 0);
    CHECK(c.out.find("width=\"8cm\" height=\"5cm\"") != std::string::npos);
    // Bad values.
    auto r = test::run({"render", pts, "-o", png, "-w", "8 cm"});
    CHECK(r.status == 64);
    CHECK(r.err.find("expected a positive number, or a length with a unit (px, pt, mm, cm or in), found 8 cm") !=
          std::string::npos);
    write(pts, "size 8cm\n0 0\n1 1\n");
    r = test::run({"render", pts, "-o", png});
    CHECK(r.status == 65);
    CHECK(r.err.find("directive \"size\" needs 2 values") != std::string::npos);
    write(pts, "size -8cm 2cm\n0 0\n1 1\n");
    r = test::run({"render", pts, "-o", png});
    CHECK(r.status == 65);
    CHECK(r.err.find(":1:6: size: expected a positive length") != std::string::npos);
}

TEST_CASE("a fixed frame: moving a point changes neither the size nor anything but the curve") {
    test::TempDir dir;
    std::string a = dir.file("a.pts"), b = dir.file("b.pts"), pa = dir.file("a.png"), pb = dir.file("b.png");
    write(a, "frame 0 0 10 5\n0 0\n4 3\n8 1\n");
    write(b, "frame 0 0 10 5\n0 0\n4 3.1\n8 1\n");
    for (std::string show : {"", "axes,grid", "points,labels"}) {
        std::vector<std::string> extra;
        if (!show.empty()) extra = {"--show", show};
        auto ra = test::run([&] { std::vector<std::string> v{"render", a, "-o", pa}; v.insert(v.end(), extra.begin(), extra.end()); return v; }());
        auto rb = test::run([&] { std::vector<std::string> v{"render", b, "-o", pb}; v.insert(v.end(), extra.begin(), extra.end()); return v; }());
        REQUIRE_MESSAGE(ra.status == 0, ra.err);
        REQUIRE(rb.status == 0);
        CHECK_MESSAGE(png_size(pa).w == png_size(pb).w, show);
        CHECK_MESSAGE(png_size(pa).h == png_size(pb).h, show);
        auto r = test::run({"compare", pa, pb});
        CHECK_MESSAGE(r.status == 1, show);  // the curve moved
    }
    REQUIRE(test::run({"render", a, "-o", pa}).status == 0);
    CHECK(png_size(pa).w == 512);
    CHECK(png_size(pa).h == 256);
    // --frame is the same, over the file's; convert's viewBox is the frame.
    std::string plain = dir.file("p.pts");
    write(plain, "0 0\n4 3\n8 1\n");
    REQUIRE(test::run({"render", plain, "-o", pb, "--frame", "0,0,10,5"}).status == 0);
    CHECK(identical(pa, pb));
    auto c = test::run({"convert", plain, "--frame", "0,0,10,5"});
    REQUIRE(c.status == 0);
    CHECK(c.out.find("width=\"512\" height=\"256\" viewBox=\"0 0 10 5\"") != std::string::npos);
    auto r = test::run({"render", plain, "-o", pb, "--frame", "0,0,-1,5"});
    CHECK(r.status == 64);
    CHECK(r.err.find("--frame: expected X0,Y0,X1,Y1 with X0 < X1 and Y0 < Y1") != std::string::npos);
    write(plain, "frame 0 0 1\n0 0\n1 1\n");
    r = test::run({"render", plain, "-o", pb});
    CHECK(r.status == 65);
    CHECK(r.err.find("directive \"frame\" needs 4 values") != std::string::npos);
    write(plain, "frame 0 0 1 -1\n0 0\n1 1\n");
    r = test::run({"render", plain, "-o", pb});
    CHECK(r.err.find(":1:13: frame: Y1 must be greater than Y0") != std::string::npos);
    write(plain, "curve a\nframe 0 0 1 1\n0 0\n1 1\n");
    r = test::run({"render", plain, "-o", pb});
    CHECK(r.err.find(":2:1: frame is the whole figure's") != std::string::npos);
}

TEST_CASE("convert writes whole-pixel sizes and a viewBox without binary noise; render frames the same") {
    test::TempDir dir;
    for (std::string name : {"continuity", "closed-loops"}) {
        std::string pts = kSrc + "/examples/figures/" + name + ".pts";
        std::string svg = dir.file(name + ".svg"), png = dir.file(name + ".png"), ref = dir.file(name + "-r.png");
        auto c = test::run({"convert", pts, "-o", svg});
        REQUIRE_MESSAGE(c.status == 0, c.err);
        std::string text = test::slurp(svg);
        double w = 0, h = 0;
        auto at = text.find("width=\"");
        REQUIRE(at != std::string::npos);
        REQUIRE(std::sscanf(text.c_str() + at, "width=\"%lf\" height=\"%lf\"", &w, &h) == 2);
        CHECK(w == std::floor(w));
        CHECK(h == std::floor(h));
        auto vb = text.find("viewBox=\"");
        std::string box = text.substr(vb, text.find('"', vb + 9) - vb);
        CHECK_MESSAGE(box.find("0000000") == std::string::npos, box);
        CHECK_MESSAGE(box.find("9999999") == std::string::npos, box);
        REQUIRE(test::run({"render", pts, "-o", png}).status == 0);
        CHECK(png_size(png).w == static_cast<int>(w));
        CHECK(png_size(png).h == static_cast<int>(h));
        REQUIRE(sh("rsvg-convert '" + svg + "' -o '" + ref + "'") == 0);
        // 21 (continuity) and 11 (closed-loops) edge pixels differ, by a few levels of alpha:
        // render strokes in px (the pen is a length on the output), librsvg strokes the SVG's
        // 0.027-unit pen under its 74x scale, and Cairo's stroker tessellates the two slightly
        // differently. The same SVG with its coordinates in px (viewBox 0 0 W H, stroke-width 2)
        // drawn by rsvg-convert is pixel-identical to render's PNG (measured; the note of issue 20).
        auto r = test::run({"compare", png, ref, "--max-diff-pixels", "32", "--threshold", "0.02"});
        CHECK_MESSAGE(r.status == 0, name, r.out);
    }
    // The viewBox of -0.3-ish numbers reads -0.3 (0.05 * 6 is 0.30000000000000004).
    auto c = test::run({"convert", "-"}, "0 0\n6 4\n");
    REQUIRE(c.status == 0);
    CHECK(c.out.find("viewBox=\"-0.3 ") != std::string::npos);
}

TEST_CASE("axes point up unless the file says y-up false; convert --y-up as render --y-up") {
    test::TempDir dir;
    std::string pts = dir.file("f.pts"), up = dir.file("up.png"), deflt = dir.file("d.png"), down = dir.file("down.png");
    write(pts, scaled(1));
    REQUIRE(test::run({"render", pts, "-o", deflt, "--show", "axes"}).status == 0);
    REQUIRE(test::run({"render", pts, "-o", up, "--show", "axes", "--y-up"}).status == 0);
    CHECK(identical(deflt, up));
    REQUIRE(test::run({"render", pts, "-o", down, "--show", "axes", "--y-up=false"}).status == 0);
    CHECK_FALSE(identical(deflt, down));
    write(pts, "y-up false\n" + scaled(1));
    REQUIRE(test::run({"render", pts, "-o", up, "--show", "axes"}).status == 0);
    CHECK(identical(down, up));
    // Without axes y points down, as before.
    std::string plain = dir.file("p.pts"), a = dir.file("a.png"), b = dir.file("b.png");
    write(plain, scaled(1));
    REQUIRE(test::run({"render", plain, "-o", a}).status == 0);
    REQUIRE(test::run({"render", plain, "-o", b, "--y-up"}).status == 0);
    CHECK_FALSE(identical(a, b));
    // convert --y-up: its SVG, drawn by rsvg-convert, is render --y-up's PNG.
    std::string svg = dir.file("p.svg"), ref = dir.file("r.png");
    auto c = test::run({"convert", plain, "--y-up", "-o", svg});
    REQUIRE_MESSAGE(c.status == 0, c.err);
    REQUIRE(sh("rsvg-convert '" + svg + "' -o '" + ref + "'") == 0);
    auto r = test::run({"compare", b, ref, "--max-diff-pixels", "0", "--threshold", "0.02"});
    CHECK_MESSAGE(r.status == 0, r.out);
    write(plain, "y-up\n" + scaled(1));
    c = test::run({"convert", plain, "--y-up=false"});
    REQUIRE(c.status == 0);
    CHECK(c.out.find("matrix(1 0 0 -1") == std::string::npos);
    c = test::run({"convert", plain});
    CHECK(c.out.find("matrix(1 0 0 -1") != std::string::npos);
    // One flag for both commands (output_options' add_y_up_flag): the last one given wins, a bad value is refused.
    c = test::run({"convert", plain, "--y-up", "--y-up=false"});
    CHECK(c.out.find("matrix(1 0 0 -1") == std::string::npos);
    write(plain, scaled(1));
    c = test::run({"convert", plain, "--y-up=no", "--y-up"});
    CHECK(c.out.find("matrix(1 0 0 -1") != std::string::npos);
    REQUIRE(test::run({"render", plain, "-o", a, "--y-up=false", "--y-up=yes"}).status == 0);
    CHECK(identical(a, b));
    for (const char* cmd : {"render", "convert"}) {
        auto bad = test::run({cmd, plain, "--y-up=maybe", "-o", dir.file("bad.out")});
        CHECK(bad.status == 64);
        CHECK(bad.err.find("--y-up") != std::string::npos);
        CHECK_FALSE(std::ifstream(dir.file("bad.out")).good());
    }
}

TEST_CASE("the README's PDF round trip holds on plots: grid and ticks on whole pixels") {
    test::TempDir dir;
    std::string pts = dir.file("plot.pts"), png = dir.file("plot.png"), pdf = dir.file("plot.pdf"), back = dir.file("back.png");
    write(pts, scaled(10));
    REQUIRE(test::run({"render", pts, "-w", "600", "-h", "400", "--show", "axes,grid", "-o", png}).status == 0);
    REQUIRE(test::run({"render", pts, "-w", "600", "-h", "400", "--show", "axes,grid", "-o", pdf}).status == 0);
    REQUIRE(test::run({"render", pdf, "-o", back}).status == 0);
    CHECK(png_size(back).w == 600);
    CHECK(png_size(back).h == 400);
    // Text and the curve's antialiasing differ a little between Cairo and poppler; the lines do not.
    auto r = test::run({"compare", png, back, "--threshold", "0.1", "--max-diff-pixels", "2400"});
    CHECK_MESSAGE(r.status == 0, r.out);
}

TEST_CASE("marker-size and label-size take a unit, as directives and as options; the picture stays scale-free") {
    test::TempDir dir;
    const std::string show = "points,polygon,joints,labels";
    std::string pts = dir.file("f.pts");
    auto render = [&](const std::string& text, const std::string& png, std::vector<std::string> extra = {}) {
        write(pts, text);
        std::vector<std::string> args{"render", pts, "-o", dir.file(png), "--show", show};
        args.insert(args.end(), extra.begin(), extra.end());
        auto r = test::run(args);
        REQUIRE_MESSAGE(r.status == 0, r.err);
        return dir.file(png);
    };
    const std::string d = render(scaled(1), "d.png");
    // The defaults are 6 pt markers and 9 pt labels.
    CHECK(identical(d, render(scaled(1), "d2.png", {"--marker-size", "6pt", "--label-size", "12px"})));
    CHECK(identical(d, render("marker-size 8\nlabel-size 9pt\n" + scaled(1), "d3.png")));  // a bare number is px
    // Each changes the picture; a unit means the same in the file and as an option.
    const std::string m = render("marker-size 12pt\n" + scaled(1), "m.png");
    CHECK_FALSE(identical(d, m));
    CHECK(identical(m, render(scaled(1), "m2.png", {"--marker-size", "16px"})));
    CHECK(identical(m, render(scaled(1), "m3.png", {"--marker-size", "0.1666666666666667in"})));
    const std::string l = render("label-size 4mm\n" + scaled(1), "l.png");
    CHECK_FALSE(identical(d, l));
    CHECK_FALSE(identical(m, l));
    CHECK(identical(l, render(scaled(1), "l2.png", {"--label-size", "0.4cm"})));
    // The file wins over the option, as for font-size.
    CHECK(identical(m, render("marker-size 12pt\n" + scaled(1), "m4.png", {"--marker-size", "3pt"})));
    // Scale invariance with both sizes set: ×1e-3, ×1, ×1e3 give the same pixels.
    const std::string head = "marker-size 3mm\nlabel-size 14pt\n";
    const std::string s0 = render(head + scaled(1e-3), "s0.png"), s1 = render(head + scaled(1), "s1.png"),
                      s2 = render(head + scaled(1e3), "s2.png");
    CHECK(identical(s0, s1));
    CHECK(identical(s2, s1));
    CHECK_FALSE(identical(s1, d));
    // Bad values: located in the file (65), named on the command line (64); no picture.
    for (auto [text, said] : {std::pair<std::string, std::string>{"marker-size 3furlongs\n", ":1:13: expected a positive size"},
                              {"label-size -2pt\n", ":1:12: expected a positive size"},
                              {"marker-size 0\n", ":1:13: expected a positive size"},
                              {"label-size\n", ":1:11: directive \"label-size\" needs a value"},
                              {"0 0\n1 1\nmarker-size 2pt 3pt\n", ":3:17: unexpected \"3pt\""}}) {
        write(pts, text + scaled(1));
        auto r = test::run({"render", pts, "-o", dir.file("bad.png"), "--show", show});
        CHECK(r.status == 65);
        CHECK_MESSAGE(r.err.rfind("splice: " + pts + said, 0) == 0, r.err);
        CHECK(test::one_line_error(r));
        CHECK_FALSE(std::ifstream(dir.file("bad.png")).good());
    }
    write(pts, scaled(1));
    for (const char* option : {"--marker-size", "--label-size"})
        for (const char* value : {"12furlongs", "0", "-1pt", "1e9pt"}) {
            auto r = test::run({"render", pts, "-o", dir.file("bad.png"), option, value});
            CHECK(r.status == 64);
            CHECK_MESSAGE(r.err.find(std::string(option) + ": expected a positive size") != std::string::npos, r.err);
            CHECK_FALSE(std::ifstream(dir.file("bad.png")).good());
        }
}
