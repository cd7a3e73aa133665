// The parts of render that need no graphics library: colors, --show lists,
// canvas sizes and limits, scene framing and styles, overlay geometry, and
// the .pts style directives.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "support.hpp"

#include <splice/formats/color.hpp>
#include <splice/formats/document.hpp>
#include <splice/formats/errors.hpp>
#include <splice/formats/scene.hpp>
#include <splice/overlay.hpp>

using namespace splice;
using namespace splice::formats;

namespace {

Document doc_of(const std::string& text) {
    test::TempDir dir;
    return read_document(dir.write("t.pts", text), {});
}

int usage_status(auto&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.exit_code();
    }
    return 0;
}

}  // namespace

TEST_CASE("colors: #rgb, #rgba, #rrggbb, #rrggbbaa, CSS names, none") {
    CHECK(*parse_color("#f80") == Color{1, 136 / 255.0, 0, 1});
    CHECK(*parse_color("#FF8800") == Color{1, 136 / 255.0, 0, 1});
    CHECK(parse_color("#ff880080")->a == doctest::Approx(128 / 255.0));
    CHECK(parse_color("#f808")->a == doctest::Approx(136 / 255.0));
    CHECK(*parse_color("CornflowerBlue") == Color{100 / 255.0, 149 / 255.0, 237 / 255.0, 1});
    CHECK(*parse_color("rebeccapurple") == Color{0x66 / 255.0, 0x33 / 255.0, 0x99 / 255.0, 1});
    CHECK(*parse_color("aliceblue") == Color{240 / 255.0, 248 / 255.0, 1, 1});
    CHECK(*parse_color("yellowgreen") == Color{154 / 255.0, 205 / 255.0, 50 / 255.0, 1});
    CHECK(parse_color("transparent")->a == 0);
    CHECK_FALSE(parse_color("#12345"));
    CHECK_FALSE(parse_color("#ggg"));
    CHECK_FALSE(parse_color("blu"));
    CHECK_FALSE(parse_color(""));
    CHECK(parse_paint("none")->none);
    CHECK_FALSE(parse_paint("red")->none);
    CHECK(to_hex(*parse_color("#1f77b433")) == "#1f77b433");
    CHECK(to_hex(*parse_color("red")) == "#ff0000");
}

TEST_CASE("colors: CSS rgb() and rgba(), as rsvg-convert -b takes them") {
    CHECK(*parse_color("rgb(255, 128, 0)") == Color{1, 128 / 255.0, 0, 1});
    CHECK(*parse_color("RGB(255,128,0)") == Color{1, 128 / 255.0, 0, 1});
    CHECK(*parse_color("rgb(100% 50% 0%)") == Color{1, 0.5, 0, 1});
    CHECK(parse_color("rgba(0, 0, 255, 0.25)")->a == doctest::Approx(0.25));
    CHECK(parse_color("rgb(0 0 255 / 50%)")->a == doctest::Approx(0.5));
    CHECK(parse_color("rgba(0 0 255)")->a == 1);         // rgba is an alias: the alpha may be left out
    CHECK(parse_color("rgb(300, -5, 0)")->r == 1);       // clamped, as CSS says
    CHECK(parse_color("rgb(300, -5, 0)")->g == 0);
    CHECK_FALSE(parse_color("rgb(1, 2)"));               // three channels
    CHECK_FALSE(parse_color("rgb(1, 2, 3, 4, 5)"));
    CHECK_FALSE(parse_color("rgb(1 2 3 0.5)"));          // space-separated: '/' before the alpha
    CHECK_FALSE(parse_color("rgb(1, 2 3)"));             // commas or spaces, not both
    CHECK_FALSE(parse_color("rgb(100%, 2, 3)"));         // all numbers or all percentages
    CHECK_FALSE(parse_color("rgb(1, 2, 3,)"));
    CHECK_FALSE(parse_color("rgb(a, b, c)"));
    CHECK_FALSE(parse_color("foo(0, 100%, 50%)"));
    CHECK_FALSE(parse_color("rgb(1, 2, 3"));
}

TEST_CASE("colors: CSS hsl() and hsla(), CSS Color 4's conversion") {
    auto near = [](std::optional<Color> c, double r, double g, double b, double a = 1) {
        REQUIRE(c);
        CHECK(c->r == doctest::Approx(r));
        CHECK(c->g == doctest::Approx(g));
        CHECK(c->b == doctest::Approx(b));
        CHECK(c->a == doctest::Approx(a));
    };
    near(parse_color("hsl(0, 100%, 50%)"), 1, 0, 0);
    near(parse_color("hsl(120 100% 50%)"), 0, 1, 0);
    near(parse_color("HSL(240deg, 100%, 50%)"), 0, 0, 1);
    near(parse_color("hsl(0.5turn 100% 25%)"), 0, 0.5, 0.5);       // teal
    near(parse_color("hsl(200grad, 100%, 50%)"), 0, 1, 1);         // 180 deg
    near(parse_color("hsl(3.14159265358979rad 100% 50%)"), 0, 1, 1);
    near(parse_color("hsl(-120, 100%, 50%)"), 0, 0, 1);            // the hue turns
    near(parse_color("hsl(480, 100%, 50%)"), 0, 1, 0);
    near(parse_color("hsl(30, 100%, 50%)"), 1, 0.5, 0);            // orange
    near(parse_color("hsl(0, 0%, 50%)"), 0.5, 0.5, 0.5);           // grey: no saturation
    near(parse_color("hsl(0 150% 120%)"), 1, 1, 1);                // clamped to 100 %
    near(parse_color("hsla(120, 100%, 50%, 0.25)"), 0, 1, 0, 0.25);
    near(parse_color("hsl(120 100% 50% / 50%)"), 0, 1, 0, 0.5);
    near(parse_color("hsla(120 100% 50%)"), 0, 1, 0);               // an alias: the alpha may be left out
    CHECK_FALSE(parse_color("hsl(0, 100%)"));
    CHECK_FALSE(parse_color("hsl(0 100% 50% 0.5)"));               // '/' before the alpha
    CHECK_FALSE(parse_color("hsl(0, 100% 50%)"));                  // commas or blanks, not both
    CHECK_FALSE(parse_color("hsl(10%, 100%, 50%)"));               // a hue is no percentage
    CHECK_FALSE(parse_color("hsl(10px, 100%, 50%)"));              // nor a length
    CHECK_FALSE(parse_color("hsl(a, b, c)"));
    CHECK_FALSE(parse_color("hsl(0, 100%, 50%,)"));
}

TEST_CASE("canvas sizes follow rsvg-convert's rules") {
    SizeOptions o;
    Canvas c = plan_canvas(330.5, 170.25, o, "x");
    CHECK(c.px_width == 331);  // natural size, rounded up
    CHECK(c.px_height == 171);
    o.width = 400;  // rsvg-convert -w 400 gives 400x207
    c = plan_canvas(330.5, 170.25, o, "x");
    CHECK(c.px_width == 400);
    CHECK(c.px_height == 207);
    CHECK(c.scale == doctest::Approx(400 / 330.5));
    o.width.reset();
    o.height = 100;  // -h 100: 195x100
    c = plan_canvas(330.5, 170.25, o, "x");
    CHECK(c.px_width == 195);
    CHECK(c.px_height == 100);
    o.width = 400;  // both: stretched to exactly 400x100 (rsvg-convert -w 400 -h 100)
    c = plan_canvas(330.5, 170.25, o, "x");
    CHECK(c.px_width == 400);
    CHECK(c.px_height == 100);
    CHECK(c.scale == doctest::Approx(400 / 330.5));
    CHECK(c.scale_y == doctest::Approx(100 / 170.25));
    CHECK(c.stretched());
    o.keep_aspect = true;  // -a: fit inside: 195x100
    c = plan_canvas(330.5, 170.25, o, "x");
    CHECK(c.px_width == 195);
    CHECK(c.px_height == 100);
    CHECK_FALSE(c.stretched());
    SizeOptions z;
    z.zoom_x = z.zoom_y = 2;  // -z 2: 661x341
    c = plan_canvas(330.5, 170.25, z, "x");
    CHECK(c.px_width == 661);
    CHECK(c.px_height == 341);
    z.width = 600;  // -z 2 -w 600: the width is a maximum, clamped alone: 600x341
    c = plan_canvas(330.5, 170.25, z, "x");
    CHECK(c.px_width == 600);
    CHECK(c.px_height == 341);
    z.keep_aspect = true;  // -z 2 -w 600 -a: fitted inside keeping the ratio: 600x310
    c = plan_canvas(330.5, 170.25, z, "x");
    CHECK(c.px_width == 600);
    CHECK(c.px_height == 310);
    SizeOptions d;
    d.default_side = kDefaultSide;  // .pts: the larger side 512 px, the other as convert's SVG says
    c = plan_canvas(330.5, 170.25, d, "x");
    CHECK(c.px_width == 512);
    CHECK(c.px_height == 264);
    c = plan_canvas(6, 7, d, "x");  // lecture units: no longer 6x7 px
    CHECK(c.px_height == 512);
    CHECK(c.px_width == 439);
}

TEST_CASE("canvas limits are checked before anything is allocated") {
    SizeOptions o;
    o.width = 40000;
    try {
        plan_canvas(100, 10, o, "in.pts");
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.exit_code() == kExitData);
        CHECK(std::string(e.what()).find("32767 px per side") != std::string::npos);
    }
    SizeOptions p;
    p.width = 20000;  // 20000 x 20000 = 4e8 > 1e8
    CHECK(usage_status([&] { plan_canvas(100, 100, p, "in.pts"); }) == kExitData);
    p.raster = false;  // vector pages have no pixel count
    CHECK(plan_canvas(100, 100, p, "in.pts").px_width == 20000);
    p.raster = true;
    p.max_pixels = 100;
    p.width = 11;
    CHECK(usage_status([&] { plan_canvas(10, 10, p, "in.pts"); }) == kExitData);
    p.width = 10;
    CHECK(plan_canvas(10, 10, p, "in.pts").px_width == 10);
}

TEST_CASE("a plain scene is framed exactly like convert's SVG (frame_for)") {
    Document d = doc_of("0 0\n100 50\n200 0\n300 80\n");
    Scene s = build_scene(d, {});
    Frame f = frame_for(d.bounds());
    CHECK(s.frame.x == f.x);
    CHECK(s.frame.y == f.y);
    CHECK(s.frame.width == f.width);
    CHECK(s.frame.height == f.height);
    REQUIRE(s.items.size() == 1);
    CHECK(s.items[0].stroke_width == kDefaultPenPx);  // 1.5 pt on the output, whatever the coordinates
    CHECK(s.items[0].pen_px);
    CHECK(s.items[0].stroke.color == Color{0, 0, 0, 1});
    CHECK(s.items[0].fill.none);
    SceneOptions m;
    m.margin = 0;
    Scene s0 = build_scene(d, m);
    CHECK(s0.frame.x == d.bounds().min.x);
}

TEST_CASE("--show widens the frame to keep control points in view") {
    // A B-spline's de Boor points lie outside the curve.
    Document d = doc_of("basis bspline\n0 0\n100 200\n200 -100\n300 0\n");
    SceneOptions o;
    Scene plain = build_scene(d, o);
    o.show.points = true;
    Scene shown = build_scene(d, o);
    CHECK(shown.frame.y < plain.frame.y);
    CHECK(shown.frame.y + shown.frame.height > plain.frame.y + plain.frame.height);
    CHECK(shown.items.size() == 1 + 4);  // the curve and four dots
}

TEST_CASE("style: the file's directives win over the command line, which wins over the defaults") {
    Document d = doc_of("curve a\nstroke #ff0000\nstroke-width 3\ndash 2 1\nfill none\n0 0\n1 1\n2 0\n"
                        "curve b\n0 1\n1 2\n2 1\n");
    SceneOptions o;
    o.style.stroke = *parse_paint("blue");
    o.style.stroke_width = Length{5, LengthUnit::input};
    o.style.fill = *parse_paint("#00ff0080");
    Scene s = build_scene(d, o);
    REQUIRE(s.items.size() == 2);
    CHECK(s.items[0].stroke.color == Color{1, 0, 0, 1});
    CHECK(s.items[0].stroke_width == 3);
    CHECK(s.items[0].dash == std::vector<double>{2, 1});
    CHECK(s.items[0].fill.none);
    CHECK(s.items[1].stroke.color == Color{0, 0, 1, 1});
    CHECK(s.items[1].stroke_width == 5);
    CHECK(s.items[1].fill.color.g == 1);
}

TEST_CASE(".pts style directives: values, comments after colors, errors with positions") {
    auto c = test::read_text("stroke #1f77b4  # blue\nfill red\nstroke-width 2.5\ndash 4,2\n0 0\n1 1\n2 0\n");
    REQUIRE(c.size() == 1);
    CHECK(c[0].info.style.stroke->color == *parse_color("#1f77b4"));
    CHECK(c[0].info.style.fill->color == Color{1, 0, 0, 1});
    CHECK(c[0].info.style.stroke_width->value == 2.5);
    CHECK(c[0].info.style.stroke_width->unit == LengthUnit::input);
    REQUIRE(c[0].info.style.dash->size() == 2);
    CHECK((*c[0].info.style.dash)[0].value == 4);
    CHECK((*c[0].info.style.dash)[1].value == 2);
    auto u = test::read_text("stroke-width 1.5pt\ndash 3mm 1IN\n0 0\n1 1\n2 0\n");
    CHECK(u[0].info.style.stroke_width->px() == 2);
    CHECK((*u[0].info.style.dash)[0].unit == LengthUnit::mm);
    CHECK((*u[0].info.style.dash)[1].px() == 96);
    CHECK(test::read_text("dash none\n0 0\n1 1\n2 0\n")[0].info.style.dash->empty());
    int st = 0;
    CHECK(test::error_of("stroke blu\n0 0\n1 1\n", &st) ==
          "t.pts:1:8: expected a color (#rgb, #rrggbb, #rrggbbaa, rgb(), hsl(), a CSS name) or none, found \"blu\"");
    CHECK(st == kExitData);
    CHECK(test::error_of("stroke-width 0\n0 0\n1 1\n") == "t.pts:1:14: stroke-width must be positive, found \"0\"");
    CHECK(test::error_of("dash 0 0\n0 0\n1 1\n") ==
          "t.pts:1:6: dash lengths must not all be 0 (use `dash none` for a solid line)");
    CHECK(test::error_of("dash 1 -2\n0 0\n1 1\n") == "t.pts:1:8: dash lengths must not be negative, found \"-2\"");
    CHECK(test::error_of("fill\n0 0\n1 1\n") == "t.pts:1:5: directive \"fill\" needs a value");
    CHECK(test::error_of("0 0\nstroke red\n1 1\n").find("must come before the curve's first point") != std::string::npos);
}

TEST_CASE("overlay geometry: hull, curvature, osculating circle, de Casteljau levels") {
    auto h = convex_hull({{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}, {1, 0}, {0, 0}});
    CHECK(h.size() == 4);  // (1,1) inside, (1,0) collinear, (0,0) repeated
    CHECK(convex_hull({{1, 1}, {1, 1}}).size() == 1);
    // A quarter circle of radius 10 as a cubic: curvature ≈ 1/10 (within 1 %).
    const double k = 0.5522847498307936;
    CubicBezier q{{10, 0}, {10, 10 * k}, {10 * k, 10}, {0, 10}};
    CHECK(comb_curvature(q, 0.5) == doctest::Approx(0.1).epsilon(1e-2));
    auto c = osculating_circle(q, 0.5, 1e9);
    REQUIRE(c);
    CHECK(c->radius == doctest::Approx(10).epsilon(1e-2));
    CHECK(std::hypot(c->centre.x, c->centre.y) < 0.1);
    CHECK_FALSE(osculating_circle(CubicBezier::line({0, 0}, {1, 0}), 0.5, 1e9));
    auto lv = casteljau_levels({q.p0, q.p1, q.p2, q.p3}, 0.3);
    REQUIRE(lv.size() == 4);
    CHECK(lv[3].size() == 1);
    CHECK(lv[3][0] == q.eval(0.3));
}

TEST_CASE("plots: axes at nice ticks, the canvas's px size kept, x and y scaled separately") {
    Document d = doc_of("basis bezier-spline\n0 0\n0.5 60\n1.5 -10\n2 50\n");
    SceneOptions o;
    o.y_up = true;
    o.show.axes = o.show.grid = true;
    Scene s = build_scene(d, o);
    SizeOptions size;
    size.width = 600;
    size.height = 400;
    Canvas c = plan_canvas(s.frame.width, s.frame.height, size, "t.pts");
    REQUIRE(c.stretched());
    add_axes(s, c);
    CHECK(c.px_width == 600);
    CHECK(c.px_height == 400);
    CHECK(s.frame.width * c.scale == doctest::Approx(600));
    CHECK(s.frame.height * c.scale_y == doctest::Approx(400));
    // The data frame (5 % margin per axis) sits inside the widened frame.
    CHECK(s.data.x > s.frame.x);
    CHECK(s.data.y > s.frame.y);
    CHECK(s.data.x + s.data.width <= s.frame.x + s.frame.width);
    CHECK(s.data.y + s.data.height < s.frame.y + s.frame.height);
    std::vector<std::string> texts;
    for (const auto& it : s.items)
        if (it.kind == SceneItem::Kind::text) texts.push_back(it.text);
    auto has = [&](const std::string& t) { return std::find(texts.begin(), texts.end(), t) != texts.end(); };
    CHECK(has("0"));
    CHECK(has("50"));   // y ticks every 5 over the curve's 0..50
    CHECK(has("45"));
    CHECK(has("1.0"));  // x ticks every 0.2
    CHECK(has("0.2"));
    CHECK_FALSE(has("-0"));
    CHECK(s.has_text);
    // Without axes or grid nothing changes.
    Scene plain = build_scene(d, {});
    Canvas p = plan_canvas(plain.frame.width, plain.frame.height, size, "t.pts");
    std::size_t n = plain.items.size();
    add_axes(plain, p);
    CHECK(plain.items.size() == n);
}

namespace {

// Every item's geometry, style and text, in order: two scenes alike.
void check_same_scene(const Scene& a, const Scene& b) {
    CHECK(a.frame.x == b.frame.x);
    CHECK(a.frame.y == b.frame.y);
    CHECK(a.frame.width == b.frame.width);
    CHECK(a.frame.height == b.frame.height);
    REQUIRE(a.items.size() == b.items.size());
    for (std::size_t i = 0; i < a.items.size(); ++i) {
        const SceneItem &p = a.items[i], &q = b.items[i];
        CHECK(p.kind == q.kind);
        CHECK(p.marker == q.marker);
        CHECK(p.text == q.text);
        CHECK(p.at.x == q.at.x);
        CHECK(p.at.y == q.at.y);
        CHECK(p.stroke_width == q.stroke_width);
        CHECK(p.dash == q.dash);
        REQUIRE(p.subpaths.size() == q.subpaths.size());
        for (std::size_t k = 0; k < p.subpaths.size(); ++k) {
            CHECK(p.subpaths[k].closed == q.subpaths[k].closed);
            REQUIRE(p.subpaths[k].segments.size() == q.subpaths[k].segments.size());
            for (std::size_t j = 0; j < p.subpaths[k].segments.size(); ++j) {
                const CubicBezier &u = p.subpaths[k].segments[j].c, &v = q.subpaths[k].segments[j].c;
                CHECK((u.p0 == v.p0 && u.p1 == v.p1 && u.p2 == v.p2 && u.p3 == v.p3));
                CHECK(p.subpaths[k].segments[j].line == q.subpaths[k].segments[j].line);
            }
        }
    }
}

}  // namespace

TEST_CASE("render's lean document (no control points kept, segments moved) gives the same scene") {
    const std::string text = "basis bspline\n0 0\n100 200\n200 -100\n300 0\n350 90\n400 10\n";
    std::vector<std::pair<const char*, void (*)(ShowList&)>> shows = {
        {"nothing", [](ShowList&) {}},
        {"points", [](ShowList& s) { s.points = true; }},
        {"polygon", [](ShowList& s) { s.polygon = true; }},
        {"hull", [](ShowList& s) { s.hull = true; }},
        {"labels", [](ShowList& s) { s.labels = true; }},
        {"joints", [](ShowList& s) { s.joints = true; }},
        {"tangents", [](ShowList& s) { s.tangents = true; }},
        {"comb", [](ShowList& s) { s.comb = true; }},
        {"casteljau", [](ShowList& s) { s.casteljau = {0.5}; }},
        {"osculating", [](ShowList& s) { s.osculating = {0.3}; }},
        {"points and comb", [](ShowList& s) { s.points = s.comb = true; }},
        {"axes and grid", [](ShowList& s) { s.axes = s.grid = true; }},
    };
    for (const auto& [show, set] : shows) {
        CAPTURE(show);
        SceneOptions o;
        set(o.show);
        Document full = doc_of(text);
        Scene reference = build_scene(full, o);
        test::TempDir dir;
        LineReader in(dir.write("t.pts", text));
        Document lean = read_document(in, InputKind::pts, {}, LineReader::kDefaultMaxInput, {}, o.show.uses_control_points());
        CHECK(lean.curves.at(0).points.empty() == !o.show.uses_control_points());
        Scene moved = build_scene(std::move(lean), o);
        check_same_scene(reference, moved);
        // Moving happens only when nothing after the curves needs their segments.
        CHECK(lean.curves.at(0).subpaths.empty() == !o.show.uses_segments_after_curves());
    }
}
