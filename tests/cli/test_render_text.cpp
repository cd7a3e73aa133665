// render's figure texts through the real binary: titles, axis titles, the
// legend of named curves, free text, fonts and sizes, the tab10 palette and
// the dark theme (formats/src/scene.cpp lays them out, draw_scene.cpp draws
// them; how they look is golden/MANIFEST's text-* cases).
#include <doctest/doctest.h>

#include <sys/stat.h>

#include <splice/formats/files.hpp>
#include <splice/formats/graphics.hpp>

#include "support.hpp"

namespace {

namespace sf = splice::formats;

const char* const kTwo =
    "curve sine\n0 0\n1 1\n2 0\n3 -1\n4 0\n"
    "curve cosine\n0 1\n1 0\n2 -1\n3 0\n4 1\n";

sf::Image pixels(const std::string& png) { return sf::decode_png(sf::read_png_file(png, 100'000'000), png); }

// Pixels inside [x0, x1) x [y0, y1) that `pick` takes.
template <class F>
long long count(const sf::Image& im, int x0, int y0, int x1, int y1, F pick) {
    long long n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::uint8_t* p = &im.rgba[(static_cast<std::size_t>(y) * im.width + x) * 4];
            n += pick(p[0], p[1], p[2], p[3]);
        }
    return n;
}
auto inked = [](int, int, int, int a) { return a > 128; };

bool exists(const std::string& p) {
    struct stat st {};
    return stat(p.c_str(), &st) == 0;
}

bool same(const std::string& a, const std::string& b) { return test::run({"compare", a, b}).status == 0; }

}  // namespace

TEST_CASE("render: a title and axis titles take room inside the same canvas; the file's directives win over options") {
    test::TempDir dir;
    auto plain = dir.write("plain.pts", kTwo);
    auto titled = dir.write("titled.pts", std::string("title \"Waves, #1\"  # a comment\nxlabel t (s)\nylabel amplitude\n") + kTwo);
    auto a = dir.file("a.png"), b = dir.file("b.png"), c = dir.file("c.png");
    REQUIRE(test::run({"render", plain, "-o", a, "-w", "320", "-h", "240", "--show", "axes"}).status == 0);
    auto r = test::run({"render", titled, "-o", b, "-w", "320", "-h", "240", "--show", "axes"});
    REQUIRE_MESSAGE(r.status == 0, r.err);
    sf::Image pa = pixels(a), pb = pixels(b);
    CHECK(pb.width == 320);
    CHECK(pb.height == 240);
    // The title's band at the top and the y title's column at the left are
    // empty without them, inked with them.
    CHECK(count(pa, 60, 0, 260, 12, inked) == 0);
    CHECK(count(pb, 60, 0, 260, 12, inked) > 20);
    CHECK(count(pa, 0, 60, 10, 180, inked) == 0);
    CHECK(count(pb, 0, 60, 14, 180, inked) > 20);
    // At the bottom the tick labels spread along the axis; with the x title
    // they move up and only the centred title is left there.
    CHECK(count(pa, 30, 230, 130, 240, inked) > 20);
    CHECK(count(pb, 30, 230, 130, 240, inked) == 0);
    CHECK(count(pb, 140, 228, 180, 240, inked) > 10);
    // The same through options; the file's own title wins over --title.
    REQUIRE(test::run({"render", plain, "-o", c, "-w", "320", "-h", "240", "--show", "axes", "--title", "Waves, #1",
                       "--xlabel", "t (s)", "--ylabel", "amplitude"})
                .status == 0);
    CHECK(same(b, c));
    REQUIRE(test::run({"render", titled, "-o", c, "-w", "320", "-h", "240", "--show", "axes", "--title", "other"}).status == 0);
    CHECK(same(b, c));
    // A title on a picture without axes: the curves make room, the size stays.
    REQUIRE(test::run({"render", titled, "-o", c, "-w", "300"}).status == 0);
    CHECK(pixels(c).width == 300);
    CHECK(count(pixels(c), 50, 0, 250, 10, inked) > 20);
}

TEST_CASE("render: a legend of the named curves, in a corner, with the tab10 palette") {
    test::TempDir dir;
    auto two = dir.write("two.pts", kTwo);
    auto unnamed = dir.write("unnamed.pts", "0 0\n1 1\n2 0\ncurve\n0 1\n1 0\n2 1\n");
    auto a = dir.file("a.png"), b = dir.file("b.png"), c = dir.file("c.png");
    REQUIRE(test::run({"render", two, "-o", a, "-w", "320", "-h", "240", "--show", "axes", "--palette", "tab10"}).status == 0);
    REQUIRE(test::run({"render", two, "-o", b, "-w", "320", "-h", "240", "--show", "axes,legend", "--palette", "tab10"})
                .status == 0);
    CHECK_FALSE(same(a, b));
    // tab10's first two colours are the curves' (#1f77b4, #ff7f0e); black is not.
    auto near = [](int r0, int g0, int b0) {
        return [=](int r, int g, int bb, int al) { return al > 250 && std::abs(r - r0) + std::abs(g - g0) + std::abs(bb - b0) < 12; };
    };
    sf::Image pb = pixels(b);
    CHECK(count(pb, 0, 0, 320, 240, near(0x1f, 0x77, 0xb4)) > 50);
    CHECK(count(pb, 0, 0, 320, 240, near(0xff, 0x7f, 0x0e)) > 50);
    CHECK(count(pb, 0, 0, 320, 240, near(0, 0, 0)) == 0);
    // The legend sits in the top right of the plot: more ink there than without it.
    CHECK(count(pb, 200, 0, 320, 60, inked) > count(pixels(a), 200, 0, 320, 60, inked) + 100);
    // Another corner from the file; without names there is nothing to list.
    auto corner = dir.write("corner.pts", std::string("legend bottom-left\n") + kTwo);
    REQUIRE(test::run({"render", corner, "-o", c, "-w", "320", "-h", "240", "--show", "axes", "--palette", "tab10"}).status == 0);
    CHECK_FALSE(same(b, c));
    CHECK(count(pixels(c), 40, 160, 140, 215, inked) > count(pixels(a), 40, 160, 140, 215, inked) + 100);
    REQUIRE(test::run({"render", unnamed, "-o", a, "--show", "axes"}).status == 0);
    REQUIRE(test::run({"render", unnamed, "-o", b, "--show", "axes,legend"}).status == 0);
    CHECK(same(a, b));
    // Default pictures stay black.
    REQUIRE(test::run({"render", two, "-o", a, "-w", "200"}).status == 0);
    CHECK(count(pixels(a), 0, 0, 200, pixels(a).height, near(0x1f, 0x77, 0xb4)) == 0);
}

TEST_CASE("render: on a dark background axes, labels and the default curve follow it") {
    test::TempDir dir;
    auto two = dir.write("two.pts", kTwo);
    auto a = dir.file("a.png"), b = dir.file("b.png");
    auto bright = [](int r, int g, int bb, int) { return r > 150 && g > 150 && bb > 150; };
    REQUIRE(test::run({"render", two, "-o", a, "-b", "black", "--show", "axes,grid,points"}).status == 0);
    sf::Image pa = pixels(a);
    CHECK(count(pa, 0, 0, pa.width, pa.height, bright) > 500);
    // The tick labels (left of the axis) are light, not dark grey on black.
    CHECK(count(pa, 0, 0, 30, pa.height, bright) > 20);
    // --theme light keeps the light colours: the curve is black on black.
    REQUIRE(test::run({"render", two, "-o", b, "-b", "black", "--theme", "light", "-w", "200"}).status == 0);
    CHECK(count(pixels(b), 0, 0, 200, pixels(b).height, bright) == 0);
    auto dark = dir.write("dark.pts", std::string("theme dark\n") + kTwo);
    REQUIRE(test::run({"render", dark, "-o", b, "-b", "black", "-w", "200"}).status == 0);
    CHECK(count(pixels(b), 0, 0, 200, pixels(b).height, bright) > 100);
    // A light background stays as it was.
    REQUIRE(test::run({"render", two, "-o", a, "-b", "white", "-w", "200"}).status == 0);
    REQUIRE(test::run({"render", two, "-o", b, "-b", "white", "-w", "200", "--theme", "light"}).status == 0);
    CHECK(same(a, b));
}

TEST_CASE("render: free text at a point, fonts and sizes; bad ones are located errors with no output") {
    test::TempDir dir;
    auto plain = dir.write("plain.pts", kTwo);
    auto noted = dir.write("noted.pts", std::string(kTwo) + "text 2, 0 \"peak \\\"A\\\"\" north-west\n");
    auto a = dir.file("a.png"), b = dir.file("b.png");
    REQUIRE(test::run({"render", plain, "-o", a, "-w", "300"}).status == 0);
    auto r = test::run({"render", noted, "-o", b, "-w", "300"});
    REQUIRE_MESSAGE(r.status == 0, r.err);
    CHECK_FALSE(same(a, b));
    // 16px in the file is 12pt on the command line (at 96 dpi): the same picture.
    auto sized = dir.write("sized.pts", std::string("font-size 16px\ntitle T\n") + kTwo);
    REQUIRE(test::run({"render", sized, "-o", a, "-w", "300"}).status == 0);
    REQUIRE(test::run({"render", plain, "-o", b, "-w", "300", "--title", "T", "--font-size", "12pt"}).status == 0);
    CHECK(same(a, b));
    REQUIRE(test::run({"render", plain, "-o", b, "-w", "300", "--title", "T", "--font-size", "24pt"}).status == 0);
    CHECK_FALSE(same(a, b));
    // A family fontconfig knows (Latin Modern comes with TeX Live; DejaVu always is).
    REQUIRE(test::run({"render", plain, "-o", b, "-w", "300", "--title", "T", "--font-size", "12pt", "--font", "DejaVu Serif:bold"})
                .status == 0);
    CHECK_FALSE(same(a, b));
    struct Bad {
        std::string text, message;
    };
    for (const Bad& bad : std::vector<Bad>{{"font \"No Such Family 123\"\ntitle T\n", "bad.pts:1:6: font \"No Such Family 123\" is not installed"},
                                           {"font-size 10furlongs\n", "bad.pts:1:11: expected a positive size"},
                                           {"title \"unterminated\n", "bad.pts:1:7: unterminated text"},
                                           {"text 1 2 \"x\" upward\n", "bad.pts:1:14: expected an anchor"},
                                           {"text 1\n", "bad.pts:1:7: directive \"text\" needs X Y"},
                                           {"title\n", "bad.pts:1:6: directive \"title\" needs a value"},
                                           {"legend middle\n", "bad.pts:1:8: expected a corner"},
                                           {"palette viridis\n", "bad.pts:1:9: expected none or tab10"},
                                           {"theme sepia\n", "bad.pts:1:7: expected auto, light or dark"}}) {
        auto f = dir.write("bad.pts", bad.text + kTwo);
        auto out = dir.file("bad.png");
        auto e = test::run({"render", f, "-o", out});
        CHECK_MESSAGE(e.status == 65, bad.text);
        CHECK_MESSAGE(e.err.find(bad.message) != std::string::npos, e.err);
        CHECK(test::one_line_error(e));
        CHECK_FALSE(exists(out));
    }
    auto e = test::run({"render", plain, "-o", a, "--font", "No Such Family 123", "--title", "T"});
    CHECK(e.status == 64);
    CHECK(e.err.find("--font: font \"No Such Family 123\" is not installed") != std::string::npos);
    CHECK(test::run({"render", plain, "-o", a, "--font-size", "big"}).status == 64);
    CHECK(test::run({"render", std::string(SPLICE_SOURCE_DIR) + "/golden/inputs/figure.svg", "-o", a, "--title", "T"}).status == 64);
}

TEST_CASE("render: free text outside the curves is framed in, whole; a pinned frame keeps it out") {
    test::TempDir dir;
    const std::string curve = "0 0\n1 1\n2 0\n3 1\n";
    // The texts' dark grey (0.25), not the black curve.
    auto text_ink = [](int r, int g, int b, int a) { return a > 128 && r > 40 && r < 90 && std::abs(r - g) < 6 && std::abs(r - b) < 6; };
    struct Box {
        int x0, y0, x1, y1;
        long long n;
    };
    auto ink_box = [&](const std::string& png) {
        sf::Image im = pixels(png);
        Box b{im.width, im.height, -1, -1, 0};
        for (int y = 0; y < im.height; ++y)
            for (int x = 0; x < im.width; ++x) {
                const std::uint8_t* p = &im.rgba[(static_cast<std::size_t>(y) * im.width + x) * 4];
                if (!text_ink(p[0], p[1], p[2], p[3])) continue;
                b.x0 = std::min(b.x0, x), b.y0 = std::min(b.y0, y), b.x1 = std::max(b.x1, x), b.y1 = std::max(b.y1, y), ++b.n;
            }
        return std::pair{b, std::pair{im.width, im.height}};
    };
    // Far right (west: the text starts there), far left (east: it ends there), far above in y-up, below.
    for (const std::string note : {"text 10 0.5 \"far to the right\" west", "text -6 0.5 \"far left\" east",
                                   "y-up\ntext 1.5 4 \"above\" south", "text 1.5 -3 \"centred below\"",
                                   "text 1.5 -3 \"north of it\" north-east"}) {
        CAPTURE(note);
        auto pts = dir.write("n.pts", note.substr(0, note.find("text")) + curve + note.substr(note.find("text")) + "\n");
        auto png = dir.file("n.png");
        auto r = test::run({"render", pts, "-o", png});
        REQUIRE_MESSAGE(r.status == 0, r.err);
        auto [b, size] = ink_box(png);
        CHECK(b.n > 3);   // drawn, not cut off (a 6 px text on a wide picture is a few dark pixels)...
        CHECK(b.x0 > 0);  // ...and whole: clear of every edge
        CHECK(b.y0 > 0);
        CHECK(b.x1 < size.first - 1);
        CHECK(b.y1 < size.second - 1);
        // With axes the text grows the plot's data frame too (the tick labels share its colour, so compare).
        auto bare = dir.write("bare.pts", note.substr(0, note.find("text")) + curve);
        REQUIRE(test::run({"render", pts, "-o", png, "--show", "axes", "-w", "400", "-h", "300"}).status == 0);
        REQUIRE(test::run({"render", bare, "-o", dir.file("bare.png"), "--show", "axes", "-w", "400", "-h", "300"}).status == 0);
        CHECK_FALSE(same(png, dir.file("bare.png")));
    }
    // A pinned frame is the drawn region: the text outside it stays out.
    auto pinned = dir.write("p.pts", "frame -0.5 -0.5 3.5 1.5\n" + curve + "text 10 0.5 \"far to the right\" west\n");
    REQUIRE(test::run({"render", pinned, "-o", dir.file("p.png")}).status == 0);
    CHECK(ink_box(dir.file("p.png")).first.n == 0);
}

TEST_CASE("render: legend best takes the corner the curves leave empty") {
    test::TempDir dir;
    // Along the top and the right edge: the bottom-left corner is empty; along the bottom and the right: the top-left.
    const std::string top_right = "curve \"edge\"\n0 1\n1.3 1\n2.7 1\n4 1\n4 0.3\n4 -0.3\n4 -1\n",
                      bottom_right = "curve \"edge\"\n0 -1\n1.3 -1\n2.7 -1\n4 -1\n4 -0.3\n4 0.3\n4 1\n";
    for (auto [curve, empty] : {std::pair{top_right, "bottom-left"}, std::pair{bottom_right, "top-left"}}) {
        CAPTURE(empty);
        auto best = dir.write("best.pts", "basis bezier-spline\nlegend best\n" + curve);
        auto fixed = dir.write("fixed.pts", "basis bezier-spline\nlegend " + std::string(empty) + "\n" + curve);
        auto other = dir.write("other.pts", "basis bezier-spline\nlegend top-right\n" + curve);
        for (auto [pts, png] : {std::pair{best, "best.png"}, std::pair{fixed, "fixed.png"}, std::pair{other, "other.png"}}) {
            auto r = test::run({"render", pts, "-o", dir.file(png), "--show", "axes", "-w", "320", "-h", "240"});
            REQUIRE_MESSAGE(r.status == 0, r.err);
        }
        CHECK(same(dir.file("best.png"), dir.file("fixed.png")));
        CHECK_FALSE(same(dir.file("best.png"), dir.file("other.png")));
    }
    auto bad = test::run({"render", dir.write("bad.pts", "legend bestest\n0 0\n1 1\n"), "-o", dir.file("bad.png")});
    CHECK(bad.status == 65);
    CHECK(bad.err.find("bad.pts:1:8: expected a corner (top-right, top-left, bottom-right, bottom-left or best)") != std::string::npos);
}
