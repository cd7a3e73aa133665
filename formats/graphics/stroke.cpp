// Long strokes in tiles; see stroke.hpp for why.
//
// Why the pixels are the single stroke's: a tile's path holds every segment
// whose stroke (control-point box grown by the pen's radius and 2 px) reaches
// the tile, in the path's order and joined as in the whole path, built with
// the same calls under the same matrix, so the edges Cairo makes over the
// tile are the same fixed-point edges. Where the tile's path breaks (segments
// that cannot reach it left out) its caps lie wholly outside the tile. The
// tile's path is stroked unclipped onto a scratch A8 surface of the page's
// size (a clip would cut edges at the tile's border, and Cairo's rasteriser
// would round the cut edges differently), and only the tile's own pixels are
// kept: the coverage of the whole stroke, tile by tile. The colour is then
// painted through that coverage with the arithmetic Cairo's compositor uses
// for a stroke (paint_through), so each pixel is written once, as one
// cairo_stroke writes it. tests/unit/test_stroke.cpp compares both ways.
#include "stroke.hpp"

#include "guarded.hpp"
#include "surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace splice::formats::graphics {

namespace {

// A segment's reach on the page, and a tile, in whole px: [x0, x1) × [y0, y1).
struct Box {
    std::int32_t x0, y0, x1, y1;
};

bool meets(const Box& a, const Box& b) { return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1; }

std::int32_t to_px(double v) {
    constexpr double kFar = 1 << 30;  // far outside any page; also where NaN goes
    if (!(v > -kFar)) return -(1 << 30);
    if (!(v < kFar)) return 1 << 30;
    return static_cast<std::int32_t>(std::floor(v));
}

// Tiles stop splitting at this side in px (or at stroke_tile_segments()).
constexpr std::int32_t kLeafSide = 16;

using Runs = std::vector<std::pair<std::size_t, std::size_t>>;

struct Tiler {
    const SceneItem& it;
    const cairo_matrix_t& geometry;
    const cairo_matrix_t& pen;
    std::vector<std::size_t> first;  // first[s]: global index of subpath s's first segment; first.back() = total
    std::vector<Box> reach;
    cairo_surface_t* scratch = nullptr;  // A8, the page's size: one tile's stroke at a time, else clear
    cairo_t* scratch_cr = nullptr;
    cairo_surface_t* mask = nullptr;  // A8: the whole stroke's coverage, tile by tile
    std::int32_t page_w = 0, page_h = 0;

    // Subpath s's segments [a, b] (local, inclusive), continuing the current
    // point when `go_on`.
    void emit_run(cairo_t* c, std::size_t s, std::size_t a, std::size_t b, bool go_on) const {
        const auto& segs = it.subpaths[s].segments;
        if (!go_on) cairo_move_to(c, segs[a].c.p0.x, segs[a].c.p0.y);
        for (std::size_t j = a; j <= b; ++j) {
            const auto& g = segs[j];
            if (g.line) cairo_line_to(c, g.c.p3.x, g.c.p3.y);
            else cairo_curve_to(c, g.c.p1.x, g.c.p1.y, g.c.p2.x, g.c.p2.y, g.c.p3.x, g.c.p3.y);
        }
    }

    // One subpath's runs (local, inclusive, ascending) as the whole path has
    // them: all of a closed subpath closes it; a closed subpath's run through
    // its last segment goes on into the run from its first.
    void emit_subpath(cairo_t* c, std::size_t s, const Runs& runs) const {
        const auto& sp = it.subpaths[s];
        const std::size_t n = sp.segments.size();
        if (sp.closed && runs.size() == 1 && runs[0].first == 0 && runs[0].second == n - 1) {
            emit_run(c, s, 0, n - 1, false);
            cairo_close_path(c);
            return;
        }
        const bool wrap = sp.closed && runs.size() > 1 && runs.front().first == 0 && runs.back().second == n - 1;
        for (std::size_t r = wrap ? 1 : 0; r < runs.size(); ++r) emit_run(c, s, runs[r].first, runs[r].second, false);
        if (wrap) emit_run(c, s, runs.front().first, runs.front().second, true);
    }

    // The tile's path, stroked whole (no clip) onto the scratch; the tile's
    // own pixels are copied into the mask, and what the stroke touched is
    // cleared again.
    void draw(const Box& t, const std::vector<std::uint32_t>& ids) {
        cairo_t* sc = scratch_cr;
        cairo_set_matrix(sc, &geometry);
        cairo_new_path(sc);
        Runs runs;
        Box touched = t;
        std::size_t s = 0;
        for (std::size_t k = 0; k < ids.size();) {
            while (first[s + 1] <= ids[k]) ++s;
            runs.clear();
            for (; k < ids.size() && ids[k] < first[s + 1]; ++k) {
                const Box& r = reach[ids[k]];
                touched = {std::min(touched.x0, r.x0), std::min(touched.y0, r.y0), std::max(touched.x1, r.x1),
                           std::max(touched.y1, r.y1)};
                std::size_t j = ids[k] - first[s];
                if (!runs.empty() && runs.back().second + 1 == j) runs.back().second = j;
                else runs.emplace_back(j, j);
            }
            emit_subpath(sc, s, runs);
        }
        cairo_set_matrix(sc, &pen);
        cairo_stroke(sc);
        cairo_surface_flush(scratch);
        unsigned char* from = cairo_image_surface_get_data(scratch);
        unsigned char* to = cairo_image_surface_get_data(mask);
        const std::size_t fs = cairo_image_surface_get_stride(scratch), ts = cairo_image_surface_get_stride(mask);
        for (std::int32_t y = t.y0; y < t.y1; ++y)
            std::memcpy(to + y * ts + t.x0, from + y * fs + t.x0, static_cast<std::size_t>(t.x1 - t.x0));
        touched = {std::max(touched.x0, 0), std::max(touched.y0, 0), std::min(touched.x1, page_w),
                   std::min(touched.y1, page_h)};
        for (std::int32_t y = touched.y0; y < touched.y1; ++y)
            std::memset(from + y * fs + touched.x0, 0, static_cast<std::size_t>(touched.x1 - touched.x0));
        cairo_surface_mark_dirty(scratch);
    }

    // Splits t in halves along its longer side until a tile has few segments.
    void tile(const Box& t, const std::vector<std::uint32_t>& ids) {
        if (ids.empty()) return;
        const std::int32_t w = t.x1 - t.x0, h = t.y1 - t.y0;
        if (ids.size() <= stroke_tile_segments() || std::max(w, h) <= kLeafSide) {
            draw(t, ids);
            return;
        }
        Box a = t, b = t;
        if (w >= h) a.x1 = b.x0 = t.x0 + w / 2;
        else a.y1 = b.y0 = t.y0 + h / 2;
        for (const Box& half : {a, b}) {
            std::vector<std::uint32_t> in;
            for (std::uint32_t i : ids)
                if (meets(reach[i], half)) in.push_back(i);
            tile(half, in);
        }
    }
};

// The premultiplied ARGB32 word Cairo paints for `c` where it covers a pixel
// whole, asked of Cairo itself (it rounds the colour through 16-bit shorts).
std::uint32_t source_pixel(const Color& c) {
    Surface one(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1));
    Context cr(cairo_create(one.get()));
    cairo_set_operator(cr.get(), CAIRO_OPERATOR_SOURCE);
    cairo_set_source_rgba(cr.get(), c.r, c.g, c.b, c.a);
    cairo_paint(cr.get());
    cairo_surface_flush(one.get());
    if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS) fail(70, "Cairo failed: no memory for a long stroke");
    std::uint32_t p = 0;
    std::memcpy(&p, cairo_image_surface_get_data(one.get()), sizeof p);
    return p;
}

// x·a/255 per 8-bit channel, rounded as Cairo's span fills round (half =
// 0x7f) or as pixman does (half = 0x80).
template <unsigned kHalf>
std::uint32_t times(std::uint32_t x, unsigned a) {
    std::uint32_t out = 0;
    for (int sh = 0; sh < 32; sh += 8) {
        unsigned t = ((x >> sh) & 0xff) * a + kHalf;
        out |= (((t + (t >> 8)) >> 8) & 0xff) << sh;
    }
    return out;
}

// x + y per channel, saturated.
std::uint32_t plus(std::uint32_t x, std::uint32_t y) {
    std::uint32_t out = 0;
    for (int sh = 0; sh < 32; sh += 8) out |= std::min(((x >> sh) & 0xff) + ((y >> sh) & 0xff), 255u) << sh;
    return out;
}

// The colour painted OVER the page through the coverage, with the arithmetic
// of Cairo 1.16's image compositor for a solid stroke (cairo-image-compositor.c),
// so the pixels are the ones one cairo_stroke writes from the same coverage:
// an opaque colour, or any colour on a clear page, goes through the in-place
// span fill (a whole pixel stores the colour, a partial one the blend
// src·a + dst·(1 − a) with Cairo's own rounding); a translucent one on a page
// already drawn on through pixman's OVER of the colour IN the coverage
// (rounded as pixman rounds).
void paint_through(cairo_surface_t* page, cairo_surface_t* mask, std::uint32_t src) {
    cairo_surface_flush(page);
    cairo_surface_flush(mask);
    unsigned char* to = cairo_image_surface_get_data(page);
    const unsigned char* cover = cairo_image_surface_get_data(mask);
    const std::size_t ts = cairo_image_surface_get_stride(page), cs = cairo_image_surface_get_stride(mask);
    const int w = cairo_image_surface_get_width(page), h = cairo_image_surface_get_height(page);
    // Cairo also takes the span fill while the page is still clear (nothing
    // drawn on it yet, its is_clear): all-zero pixels tell.
    bool clear = true;
    for (int y = 0; y < h && clear; ++y) {
        const auto* row = reinterpret_cast<const std::uint32_t*>(to + y * ts);
        clear = std::all_of(row, row + w, [](std::uint32_t p) { return p == 0; });
    }
    const bool span_fill = (src >> 24) == 0xff || clear;
    for (int y = 0; y < h; ++y) {
        auto* d = reinterpret_cast<std::uint32_t*>(to + y * ts);
        const unsigned char* m = cover + y * cs;
        for (int x = 0; x < w; ++x) {
            const unsigned a = m[x];
            if (a == 0) continue;
            if (span_fill) {
                d[x] = a == 0xff ? src : plus(times<0x7f>(src, a), times<0x7f>(d[x], 255 - a));
            } else {
                const std::uint32_t s = a == 0xff ? src : times<0x80>(src, a);
                d[x] = plus(s, times<0x80>(d[x], 255 - (s >> 24)));
            }
        }
    }
    cairo_surface_mark_dirty(page);
}

std::size_t threshold_from_environment() {
    const char* v = std::getenv("SPLICE_STROKE_TILES");
    if (!v || !*v) return kStrokeTileThreshold;
    if (std::strcmp(v, "off") == 0) return std::numeric_limits<std::size_t>::max();
    char* end = nullptr;
    unsigned long long n = std::strtoull(v, &end, 10);
    return *end == 0 ? static_cast<std::size_t>(n) : kStrokeTileThreshold;
}

}  // namespace

std::size_t& stroke_tile_segments() {
    static std::size_t n = kStrokeTileThreshold;
    return n;
}

std::size_t& stroke_tile_threshold() {
    static std::size_t t = threshold_from_environment();
    return t;
}

bool stroke_in_tiles(cairo_t* cr, const SceneItem& it, const cairo_matrix_t& geometry, const cairo_matrix_t& pen) {
    if (it.kind != SceneItem::Kind::path || it.marker || !it.fill.none || it.stroke.none || !(it.stroke_width > 0) ||
        !it.dash.empty() || cairo_get_operator(cr) != CAIRO_OPERATOR_OVER)
        return false;
    cairo_surface_t* page = cairo_get_target(cr);
    if (cairo_surface_get_type(page) != CAIRO_SURFACE_TYPE_IMAGE ||
        cairo_image_surface_get_format(page) != CAIRO_FORMAT_ARGB32)
        return false;
    std::size_t total = 0;
    for (const auto& sp : it.subpaths) total += sp.segments.size();
    if (total < stroke_tile_threshold() || total >= std::numeric_limits<std::uint32_t>::max()) return false;
    const std::int32_t w = cairo_image_surface_get_width(page), h = cairo_image_surface_get_height(page);

    Tiler tl{it, geometry, pen, {}, {}};
    tl.first.reserve(it.subpaths.size() + 1);
    tl.reach.reserve(total);
    // The pen's reach in px: half the width times the matrix's largest stretch
    // (bounded by the sum of its entries), and 2 px for rounding and anti-aliasing.
    const double stretch = std::abs(pen.xx) + std::abs(pen.xy) + std::abs(pen.yx) + std::abs(pen.yy);
    const double grow = it.stroke_width / 2 * stretch + 2;
    for (const auto& sp : it.subpaths) {
        tl.first.push_back(tl.reach.size());
        for (const auto& g : sp.segments) {
            double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
            for (const auto& p : {g.c.p0, g.c.p1, g.c.p2, g.c.p3}) {
                double x = p.x, y = p.y;
                cairo_matrix_transform_point(&geometry, &x, &y);
                lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x);
                lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
            }
            tl.reach.push_back({to_px(lo_x - grow), to_px(lo_y - grow), to_px(hi_x + grow) + 1, to_px(hi_y + grow) + 1});
        }
    }
    tl.first.push_back(tl.reach.size());

    Surface scratch(cairo_image_surface_create(CAIRO_FORMAT_A8, w, h));
    Surface mask(cairo_image_surface_create(CAIRO_FORMAT_A8, w, h));
    Context sc(cairo_create(scratch.get()));
    if (cairo_surface_status(scratch.get()) || cairo_surface_status(mask.get()) || cairo_status(sc.get()))
        fail(70, "Cairo failed: no memory for a long stroke's coverage");
    // The pen as the page's: the caller's cap, join, tolerance and anti-aliasing.
    cairo_set_line_cap(sc.get(), cairo_get_line_cap(cr));
    cairo_set_line_join(sc.get(), cairo_get_line_join(cr));
    cairo_set_miter_limit(sc.get(), cairo_get_miter_limit(cr));
    cairo_set_tolerance(sc.get(), cairo_get_tolerance(cr));
    cairo_set_antialias(sc.get(), cairo_get_antialias(cr));
    cairo_set_line_width(sc.get(), it.stroke_width);
    tl.scratch = scratch.get();
    tl.scratch_cr = sc.get();
    tl.mask = mask.get();
    tl.page_w = w;
    tl.page_h = h;
    const Box whole{0, 0, w, h};
    std::vector<std::uint32_t> ids;
    ids.reserve(total);
    for (std::uint32_t i = 0; i < total; ++i)
        if (meets(tl.reach[i], whole)) ids.push_back(i);
    tl.tile(whole, ids);
    if (cairo_status(sc.get()) != CAIRO_STATUS_SUCCESS)
        fail(70, std::string("Cairo failed (drawing a long stroke): ") + cairo_status_to_string(cairo_status(sc.get())));
    cairo_surface_mark_dirty(mask.get());
    paint_through(page, mask.get(), source_pixel(it.stroke.color));
    return true;
}

}  // namespace splice::formats::graphics
