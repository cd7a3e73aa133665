// formats/include/splice/formats/tikz.hpp: what write_tikz makes of a
// Scene's items (the CLI test cli_tikz sets whole figures with pdflatex).
#include <doctest/doctest.h>

#include <splice/formats/tikz.hpp>

namespace sf = splice::formats;

namespace {

// A 100x50 px picture of the frame (0, 0, 100, 50) at 1 px per unit, 96 dpi.
sf::RenderTarget target() {
    sf::RenderTarget t;
    t.format = sf::RenderFormat::tikz;
    t.canvas.width = 100;
    t.canvas.height = 50;
    t.canvas.px_width = 100;
    t.canvas.px_height = 50;
    return t;
}
sf::Scene scene() {
    sf::Scene s;
    s.frame = splice::Frame{0, 0, 100, 50};
    return s;
}
sf::SceneItem text(const std::string& t, double align) {
    sf::SceneItem it;
    it.kind = sf::SceneItem::Kind::text;
    it.at = {10, 40};
    it.text = t;
    it.align = align;
    it.font_size = 12;
    return it;
}

}  // namespace

TEST_CASE("tikz: points in bp, y up from the page's bottom; a line and a cubic") {
    sf::Scene s = scene();
    sf::SceneItem it;
    sf::Subpath sp;
    sp.segments.push_back({splice::CubicBezier::line({0, 0}, {100, 50}), true});
    sp.segments.push_back({splice::CubicBezier{{100, 50}, {80, 10}, {20, 10}, {0, 0}}, false});
    it.subpaths.push_back(sp);
    it.stroke = {false, {1, 0, 0, 0.5}};
    it.fill = {true, {}};
    it.stroke_width = 2;
    it.dash = {4};  // odd: repeated, as Cairo and SVG do
    s.items.push_back(it);
    std::string out = sf::write_tikz(s, target(), {});
    // (0, 0) is the top-left px: 37.5 bp up; (100, 50) px is (75, 0) bp.
    CHECK(out.find("(0,37.5) -- (75,0)\n  .. controls (60,30) and (15,30) .. (0,37.5);") != std::string::npos);
    CHECK(out.find("draw opacity=0.5,line width=1.5bp,dash pattern=on 3bp off 3bp]") != std::string::npos);
    CHECK(out.find("\\definecolor{splice0}{rgb}{1,0,0}") != std::string::npos);
    CHECK(out.find("\\useasboundingbox (0,0) rectangle (75,37.5);") != std::string::npos);
    CHECK(out.find("fill=") == std::string::npos);  // fill none
    s.y_up = true;  // y up: the frame's top edge is the page's top
    out = sf::write_tikz(s, target(), {});
    CHECK(out.find("(0,0) -- (75,37.5)") != std::string::npos);
}

TEST_CASE("tikz: text nodes at their baseline, escaped, numbers in math") {
    sf::Scene s = scene();
    s.items.push_back(text("-0.5", 1));
    s.items.push_back(text("a_b & 50% {#}", 0));
    s.items.push_back(text("mid", 0.5));
    s.items.push_back(text("third", 0.3));
    std::string out = sf::write_tikz(s, target(), {});
    CHECK(out.find("anchor=base east,") != std::string::npos);
    CHECK(out.find("at (7.5,7.5) {$-0.5$};") != std::string::npos);
    CHECK(out.find("{a\\_b \\& 50\\% \\{\\#\\}};") != std::string::npos);
    CHECK(out.find("anchor=base,") != std::string::npos);
    CHECK(out.find("\\fontsize{9bp}{10.8bp}") != std::string::npos);  // 12 px = 9 bp
    CHECK(out.find("\\hspace*{-0.3\\wd0}") != std::string::npos);   // another fraction: measured by TeX
}

TEST_CASE("tikz: a whole document, and points TeX cannot hold") {
    sf::Scene s = scene();
    std::string out = sf::write_tikz(s, target(), {true, "x.pts"});
    CHECK(out.find("\\documentclass{article}") != std::string::npos);
    CHECK(out.find("\\pdfpagewidth=75bp \\pdfpageheight=37.5bp") != std::string::npos);
    CHECK(out.find("\\end{document}") != std::string::npos);
    s.items.push_back(text("far", 0));
    s.items.back().at = {30000, 0};
    CHECK_THROWS_WITH_AS(sf::write_tikz(s, target(), {false, "x.pts"}),
                         doctest::Contains("x.pts: cannot write TikZ: a point lands 22500 bp"), sf::Error);
}

TEST_CASE("tikz: a long solid stroke is cut into paths pdflatex holds; a filled one is not") {
    sf::Scene s = scene();
    sf::SceneItem it;
    sf::Subpath sp;
    sp.closed = true;
    for (int i = 0; i < 4500; ++i)
        sp.segments.push_back({splice::CubicBezier::line({i / 50.0, 10}, {(i + 1) / 50.0, 10}), true});
    it.subpaths.push_back(sp);
    it.stroke = {false, {0, 0, 0, 1}};
    it.fill = {true, {}};
    s.items.push_back(it);
    auto count = [](const std::string& out, const std::string& what) {
        std::size_t n = 0;
        for (std::size_t at = out.find(what); at != std::string::npos; at = out.find(what, at + 1)) ++n;
        return n;
    };
    std::string out = sf::write_tikz(s, target(), {});
    CHECK(count(out, "\\path[") == 3);  // 2000 + 2000 + 500 segments
    CHECK(count(out, " -- ") == 4500);  // every segment once; each piece starts where the last ended
    CHECK(count(out, "cycle") == 0);        // cut: it ends at its start, capped
    s.items[0].fill = {false, {1, 0, 0, 1}};
    out = sf::write_tikz(s, target(), {});
    CHECK(count(out, "\\path[") == 1);
    CHECK(count(out, "-- cycle") == 1);
}

TEST_CASE("tikz: a turned text's baseline is below its point along the text's own down") {
    sf::Scene s = scene();
    sf::SceneItem it = text("y title", 0.5);
    it.valign = sf::SceneItem::VAlign::top;  // the point at the capitals' top: the baseline 0.76 em below
    it.angle = 90;                           // reading upwards: the text's down is the page's right
    s.items.push_back(it);
    std::string out = sf::write_tikz(s, target(), {});
    CHECK(out.find(",rotate=90,") != std::string::npos);
    CHECK(out.find("at (14.34,7.5) {y title};") != std::string::npos);  // (10 + 0.76·12) px · 0.75
    s.items[0].angle = 0;
    out = sf::write_tikz(s, target(), {});
    CHECK(out.find("at (7.5,0.66) {y title};") != std::string::npos);  // 37.5 − (40 + 9.12) · 0.75
}
