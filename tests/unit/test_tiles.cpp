// PNG output drawn in bands (formats/graphics/tiles.cpp), linked in: the
// pixels of a banded render (any band height, any number of threads) are
// byte for byte those of one Cairo surface un-premultiplied as image_of always
// did; the PNG's bytes do not depend on the threads; the first failing band's
// error is the one reported; the SVGs a band cannot draw exactly are sent to
// one surface.
#include <doctest/doctest.h>

#include <cairo.h>
#include <librsvg/rsvg.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "../formats/graphics/guarded.hpp"
#include "../formats/graphics/png_codec.hpp"
#include "../formats/graphics/tiles.hpp"
#include "support.hpp"

using namespace splice::formats;
namespace gm = splice::formats::graphics;

namespace {

// Everything librsvg draws but gradients, patterns, images and filters (text
// too, though render_svg sends it to one surface): a group with opacity (a surface of the target's size), dashes,
// markers, a clip path, a mask, translucent strokes, transforms, curves.
const char* const kFigure = R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="400" height="300" viewBox="0 0 400 300">
<defs><marker id="arrow" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="8" markerHeight="8" orient="auto-start-reverse"><path d="M0 0L10 5L0 10z" fill="#222"/></marker>
<clipPath id="c"><circle cx="300" cy="80" r="50"/></clipPath>
<mask id="m"><rect x="0" y="150" width="200" height="150" fill="white" fill-opacity="0.6"/></mask></defs>
<rect width="400" height="300" fill="white"/>
<text x="200" y="30" font-family="sans-serif" font-size="18" text-anchor="middle">Figure 3: <tspan font-style="italic">B-splines</tspan></text>
<line x1="20" y1="290" x2="20" y2="10" stroke="#ccc" stroke-dasharray="4 3"/>
<path d="M20 250 C 80 40, 140 40, 200 250 S 320 40, 380 250" stroke="#1f77b4" stroke-width="2.5" fill="none" marker-end="url(#arrow)" marker-start="url(#arrow)"/>
<polygon points="330,200 360,260 300,260" fill="#9467bd" opacity="0.7"/>
<g transform="translate(100 200) scale(0.8) rotate(17)" stroke="#1f77b4" fill="none">
<circle r="10" stroke-opacity="0.9"/><circle r="20" stroke-opacity="0.6"/><circle r="30" stroke-opacity="0.3"/></g>
<g clip-path="url(#c)"><rect x="240" y="20" width="120" height="120" fill="#ff7f0e" fill-opacity="0.8" stroke="#333"/></g>
<g mask="url(#m)"><ellipse cx="100" cy="220" rx="90" ry="40" fill="#2ca02c"/></g>
<circle cx="203.7" cy="151.3" r="4.5" fill="#ff7f0e" stroke="#333" stroke-width="0.8" fill-opacity="0.8"/>
</svg>)svg";

std::shared_ptr<RsvgHandle> load(const std::string& svg) {
    GError* e = nullptr;
    RsvgHandle* h = rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &e);
    REQUIRE_MESSAGE(h != nullptr, (e ? e->message : "?"));
    return std::shared_ptr<RsvgHandle>(h, g_object_unref);
}

void draw(RsvgHandle* h, cairo_t* cr, int w, int ht) {
    double sw = 0, sh = 0;
    REQUIRE(rsvg_handle_get_intrinsic_size_in_pixels(h, &sw, &sh));
    cairo_scale(cr, w / sw, ht / sh);
    RsvgRectangle viewport{0, 0, sw, sh};
    REQUIRE(rsvg_handle_render_document(h, cr, &viewport, nullptr));
}

// Today's way: one surface, then (c·255 + a/2) / a per channel.
std::vector<std::uint8_t> one_surface(const std::string& svg, int w, int ht) {
    auto h = load(svg);
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, ht);
    cairo_t* cr = cairo_create(s);
    draw(h.get(), cr, w, ht);
    cairo_destroy(cr);
    cairo_surface_flush(s);
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * ht * 4);
    const unsigned char* data = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    for (int y = 0; y < ht; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint32_t p = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride)[x];
            unsigned a = p >> 24;
            std::uint8_t* o = &rgba[(static_cast<std::size_t>(y) * w + x) * 4];
            for (int k = 0; k < 3; ++k) {
                unsigned c = (p >> (16 - 8 * k)) & 0xff;
                o[k] = a == 0 ? 0 : static_cast<std::uint8_t>(std::min(255u, (c * 255 + a / 2) / a));
            }
            o[3] = static_cast<std::uint8_t>(a);
        }
    cairo_surface_destroy(s);
    return rgba;
}

std::string banded(const std::string& svg, int w, int ht, int rows, int workers, int level = 2) {
    std::string png;
    GraphicsStatus st = gm::guarded([&] {
        gm::render_png_banded(
            w, ht, rows, workers,
            [&](int) -> gm::BandPainter {
                auto h = load(svg);  // each worker its own handle
                return [h, w, ht](cairo_t* cr) { draw(h.get(), cr, w, ht); };
            },
            96, level, png);
    });
    REQUIRE_MESSAGE(st.code == 0, st.message);
    return png;
}

std::vector<std::uint8_t> pixels_of(const std::string& png) {
    Image im;
    GraphicsStatus st = png::decode(png, "banded.png", 1LL << 30, im);
    REQUIRE_MESSAGE(st.code == 0, st.message);
    return im.rgba;
}

}  // namespace

TEST_CASE("un-premultiplying by reciprocals equals the division, for every alpha and channel") {
    std::vector<std::uint32_t> in;
    for (unsigned a = 0; a < 256; ++a)
        for (unsigned c = 0; c < 256; ++c) in.push_back(a << 24 | c << 16 | (255 - c) << 8 | (c * 7 & 0xff));
    std::vector<std::uint8_t> out(in.size() * 4);
    gm::unpremultiply(in.data(), out.data(), in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
        const unsigned a = in[i] >> 24;
        for (int k = 0; k < 3; ++k) {
            const unsigned c = (in[i] >> (16 - 8 * k)) & 0xff;
            const unsigned want = a == 0 ? 0 : std::min(255u, (c * 255 + a / 2) / a);
            REQUIRE(out[i * 4 + k] == want);
        }
        REQUIRE(out[i * 4 + 3] == a);
    }
}

TEST_CASE("a banded render has the pixels of one surface, at any band height and thread count") {
    struct Case {
        int w, h, rows, workers;
    };
    for (Case c : {Case{400, 300, 300, 1}, Case{400, 300, 64, 2}, Case{503, 411, 37, 3}, Case{1201, 901, 1, 2},
                   Case{800, 600, 150, 2}, Case{2000, 1500, gm::band_rows(2000, 1500), 2}}) {
        CAPTURE(c.w);
        CAPTURE(c.rows);
        CAPTURE(c.workers);
        if (c.rows == 1 && c.h > 200) c.h = 200;  // a band per row: every row boundary, kept short
        const auto want = one_surface(kFigure, c.w, c.h);
        const auto got = pixels_of(banded(kFigure, c.w, c.h, c.rows, c.workers));
        REQUIRE(got.size() == want.size());
        const auto diff = std::mismatch(got.begin(), got.end(), want.begin());
        CHECK_MESSAGE(diff.first == got.end(), "first difference at byte " << (diff.first - got.begin()));
    }
}

TEST_CASE("one surface turned into scanlines in place, by halves on two threads, has the same pixels") {
    struct Case {
        int w, h;
    };
    // 7 × 1000: the top half would reach past row mid, so one thread does it all.
    for (Case c : {Case{400, 300}, Case{401, 301}, Case{7, 1000}, Case{1, 1}, Case{3, 2}, Case{2, 3}}) {
        CAPTURE(c.w);
        CAPTURE(c.h);
        const auto want = one_surface(kFigure, c.w, c.h);
        for (int level : {0, 2, 9}) CHECK(pixels_of(banded(kFigure, c.w, c.h, c.h, 2, level)) == want);
    }
}

TEST_CASE("a big render is cut into several bands") {
    CHECK(gm::band_rows(4096, 4096) == 1024);
    CHECK(gm::band_rows(400, 300) == 300);  // small: one surface
}

TEST_CASE("the PNG's bytes do not depend on the threads") {
    const std::string one = banded(kFigure, 640, 480, 50, 1);
    for (int workers : {2, 3, 8}) CHECK(banded(kFigure, 640, 480, 50, workers) == one);
    CHECK(banded(kFigure, 640, 480, 50, 2, 0) == banded(kFigure, 640, 480, 50, 1, 0));  // stored, every row "none"
    CHECK(pixels_of(banded(kFigure, 640, 480, 50, 2, 0)) == pixels_of(one));
}

TEST_CASE("the gradient figure on one surface has today's pixels") {
    const std::string svg = test::slurp(std::string(SPLICE_SOURCE_DIR) + "/golden/inputs/figure.svg");
    REQUIRE(gm::svg_needs_one_surface(svg));
    const auto want = one_surface(svg, 720, 540);
    CHECK(pixels_of(banded(svg, 720, 540, 540, 1)) == want);
}

TEST_CASE("SVGs a band cannot draw exactly go to one surface") {
    CHECK_FALSE(gm::svg_needs_one_surface("<svg><path d='M0 0L9 9' opacity='0.5' stroke-dasharray='2'/></svg>"));
    for (const char* s : {"<linearGradient id='g'/>", "<radialGradient/>", "<pattern/>", "<image href='a.png'/>",
                          "<g style='FILTER: url(#f)'/>", "<feImage/>", "<text>a</text>", "<svg:TEXT/>"})
        CHECK(gm::svg_needs_one_surface(std::string("<svg>") + s + "</svg>"));
}

TEST_CASE("the first failing band's error is reported, whatever the threads") {
    for (int workers : {1, 2, 4}) {
        std::string png;
        GraphicsStatus st = gm::guarded([&] {
            gm::render_png_banded(
                100, 100, 10, workers,
                [](int) -> gm::BandPainter {
                    return [](cairo_t* cr) {
                        cairo_matrix_t m;
                        cairo_get_matrix(cr, &m);
                        const int band = static_cast<int>(-m.y0) / 10;
                        if (band >= 3) gm::fail(65, "band " + std::to_string(band));
                    };
                },
                96, 2, png);
        });
        CHECK(st.code == 65);
        CHECK(st.message == "band 3");
        CHECK(png.empty());
    }
}
