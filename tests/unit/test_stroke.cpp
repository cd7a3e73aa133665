// Long strokes drawn in tiles (formats/graphics/stroke.cpp) against the same
// scene stroked as one path, both through render_scene: the tile threshold
// set to 0 (tile every path) and to SIZE_MAX (never), the two PNGs decoded
// and compared pixel by pixel. The promise (docs/render.md, "Long strokes"):
// the same pixels, opaque or translucent, on a clear page or over
// what is already drawn, and so a translucent stroke that crosses itself
// blends once (its alpha nowhere exceeds the stroke's own).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <splice/formats/graphics.hpp>

#include "../formats/graphics/png_codec.hpp"
#include "../formats/graphics/stroke.hpp"
#include "support.hpp"

using namespace splice::formats;
namespace gm = splice::formats::graphics;

namespace {

constexpr double kSide = 100;  // user units; the canvas is kPx square unless stretched
constexpr int kPx = 300;

// A smooth random walk of n cubics (C1 joints, as a bezier-spline gives),
// crossing itself many times inside [5, 95]².
Subpath walk(int n, double step, bool closed = false) {
    Subpath sp;
    splice::Vec2 p{50, 50}, d{step, 0};
    for (int i = 0; i < n; ++i) {
        double a = test::uniform(-1.2, 1.2);
        splice::Vec2 nd{d.x * std::cos(a) - d.y * std::sin(a), d.x * std::sin(a) + d.y * std::cos(a)};
        splice::Vec2 q{p.x + nd.x, p.y + nd.y};
        if (q.x < 5 || q.x > 95) nd.x = -nd.x;
        if (q.y < 5 || q.y > 95) nd.y = -nd.y;
        q = {p.x + nd.x, p.y + nd.y};
        sp.segments.push_back({{p, {p.x + d.x / 3, p.y + d.y / 3}, {q.x - nd.x / 3, q.y - nd.y / 3}, q}, false});
        p = q;
        d = nd;
    }
    if (closed) {  // a straight line home: the last segment ends at the first one's start
        splice::Vec2 s = sp.segments.front().c.p0;
        sp.segments.push_back({splice::CubicBezier::line(p, s), true});
        sp.closed = true;
    }
    return sp;
}

Scene scene_of(std::vector<Subpath> sps, Color c, double width, bool y_up = false) {
    Scene s;
    s.frame = {0, 0, kSide, kSide};
    s.y_up = y_up;
    SceneItem it;
    it.subpaths = std::move(sps);
    it.stroke = {false, c};
    it.fill = {true, {}};
    it.stroke_width = width;
    s.items.push_back(std::move(it));
    return s;
}

RenderTarget target(int w = kPx, int h = kPx) {
    RenderTarget t;
    t.canvas.width = w;
    t.canvas.height = h;
    t.canvas.px_width = w;
    t.canvas.px_height = h;
    t.canvas.scale = w / kSide;
    t.canvas.scale_y = h / kSide;
    return t;
}

Image draw(const Scene& s, const RenderTarget& t, std::size_t threshold) {
    gm::stroke_tile_threshold() = threshold;
    gm::stroke_tile_segments() = 300;  // many tiles, also on these small pages
    std::string png = render_scene(s, t);
    gm::stroke_tile_threshold() = gm::kStrokeTileThreshold;
    gm::stroke_tile_segments() = gm::kStrokeTileThreshold;
    Image im;
    REQUIRE(png::decode(png, "render", 1 << 26, im).code == 0);
    return im;
}

struct Compared {
    DiffResult diff;
    int max_alpha_tiled = 0, max_alpha_whole = 0;
    long long painted = 0;  // pixels the whole stroke touches
};

Compared compare(const Scene& s, const RenderTarget& t) {
    Image tiled = draw(s, t, 0), whole = draw(s, t, std::numeric_limits<std::size_t>::max());
    Compared c;
    c.diff = diff_images(tiled, whole, {});
    for (std::size_t i = 3; i < whole.rgba.size(); i += 4) {
        c.max_alpha_tiled = std::max<int>(c.max_alpha_tiled, tiled.rgba[i]);
        c.max_alpha_whole = std::max<int>(c.max_alpha_whole, whole.rgba[i]);
        c.painted += whole.rgba[i] != 0;
    }
    return c;
}

// The promise: the very pixels of the single stroke (of a picture of `pixels` pixels).
void check_promise(const Compared& c, long long pixels) {
    INFO("different " << c.diff.different << ", max channel diff " << c.diff.max_channel_diff << ", painted "
                      << c.painted);
    CHECK(c.painted > pixels / 20);  // the picture is not empty: there is something to get wrong
    CHECK(identical(c.diff));
}

}  // namespace

TEST_CASE("an opaque self-crossing stroke of many segments: tiles give the single stroke's pixels within the promise") {
    Scene s = scene_of({walk(6000, 4)}, {0, 0, 0, 1}, 0.6);
    Compared c = compare(s, target());
    check_promise(c, kPx * kPx);
    CHECK(c.max_alpha_tiled == 255);
}

TEST_CASE("a translucent self-crossing stroke blends once where it overlaps itself, as the single stroke") {
    Scene s = scene_of({walk(6000, 4)}, {0.8, 0.1, 0.1, 0.5}, 0.9);
    Compared c = compare(s, target());
    check_promise(c, kPx * kPx);
    // Blending twice anywhere would give 191 (0.75); the union of the stroke is painted once.
    CHECK(c.max_alpha_whole == 128);
    CHECK(c.max_alpha_tiled == 128);
}

TEST_CASE("closed and open subpaths, lines, y-up and a stretched canvas") {
    std::vector<Subpath> sps{walk(3000, 3, true), walk(2500, 6), walk(10, 2, true)};
    SUBCASE("y-up, translucent") {
        Compared c = compare(scene_of(sps, {0, 0, 1, 0.4}, 1.2, true), target());
        check_promise(c, kPx * kPx);
        CHECK(c.max_alpha_tiled == c.max_alpha_whole);
    }
    SUBCASE("stretched: the pen stays round, the geometry is stretched") {
        Compared c = compare(scene_of(sps, {0, 0.5, 0, 1}, 0.8), target(400, 160));
        check_promise(c, 400 * 160);
    }
}

TEST_CASE("over what is drawn already: a background and a filled shape under a translucent and an opaque stroke") {
    for (Color c : {Color{0.2, 0.6, 0.9, 0.45}, Color{0.9, 0.3, 0.1, 1}}) {
        Scene s = scene_of({walk(6000, 4)}, c, 0.9);
        SceneItem under;
        Subpath box;
        box.segments = {{splice::CubicBezier::line({20, 20}, {80, 20}), true},
                        {splice::CubicBezier::line({80, 20}, {80, 80}), true},
                        {splice::CubicBezier::line({80, 80}, {20, 20}), true}};
        box.closed = true;
        under.subpaths = {box};
        under.fill = {false, {0.1, 0.8, 0.2, 0.6}};
        under.stroke = {true, {}};
        s.items.insert(s.items.begin(), under);
        RenderTarget t = target();
        t.background = {1, 1, 0.9, 0.5};
        Compared k = compare(s, t);
        check_promise(k, kPx * kPx);
    }
}

TEST_CASE("a dense knot: many segments in a few pixels still split into tiles down to the smallest") {
    Subpath sp = walk(20000, 0.4);
    Compared c = compare(scene_of({sp}, {0, 0, 0, 0.7}, 0.5), target());
    check_promise(c, kPx * kPx);
    CHECK(c.max_alpha_tiled == c.max_alpha_whole);
}

TEST_CASE("what is not tiled is drawn as before: dashes, fills, vector pages, short paths") {
    Scene s = scene_of({walk(5000, 4)}, {0, 0, 0, 1}, 0.6);
    SUBCASE("a dashed stroke") {
        s.items[0].dash = {2, 1};
        Image tiled = draw(s, target(), 0), whole = draw(s, target(), std::numeric_limits<std::size_t>::max());
        CHECK(identical(diff_images(tiled, whole, {})));
    }
    SUBCASE("a filled path") {
        s.items[0].fill = {false, {0, 0, 1, 0.2}};
        Image tiled = draw(s, target(), 0), whole = draw(s, target(), std::numeric_limits<std::size_t>::max());
        CHECK(identical(diff_images(tiled, whole, {})));
    }
    SUBCASE("below the threshold") {
        Scene short_one = scene_of({walk(gm::kStrokeTileThreshold - 1, 4)}, {0, 0, 0, 0.5}, 0.6);
        Image dflt = draw(short_one, target(), gm::kStrokeTileThreshold);
        Image whole = draw(short_one, target(), std::numeric_limits<std::size_t>::max());
        CHECK(identical(diff_images(dflt, whole, {})));
    }
    SUBCASE("an SVG page: one path, not tiles") {
        RenderTarget t = target();
        t.format = RenderFormat::svg;
        gm::stroke_tile_threshold() = 0;
        const std::string a = render_scene(s, t);
        gm::stroke_tile_threshold() = std::numeric_limits<std::size_t>::max();
        const std::string b = render_scene(s, t);
        gm::stroke_tile_threshold() = gm::kStrokeTileThreshold;
        auto no_ids = [](std::string x) {  // Cairo numbers its surfaces per process
            for (auto at = x.find("id=\"surface"); at != std::string::npos; at = x.find("id=\"surface", at + 1))
                x.erase(at, x.find('"', at + 4) - at + 1);
            return x;
        };
        CHECK(no_ids(a).size() > 1000);
        CHECK(no_ids(a) == no_ids(b));
    }
}
