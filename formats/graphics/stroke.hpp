// Long strokes on raster pages, in tiles (internal; not installed).
//
// Cairo 1.16 strokes one long path in time and memory that grow faster than
// its length (1e6 cubics in one stroke: over a minute of CPU and 900 MiB
// here). Cutting the path into chunks is fast but blends twice where the
// stroke overlaps itself. Here the page is cut instead: each tile strokes just
// the segments that can reach it into a coverage mask, and the colour is
// painted once through the whole mask with Cairo's own arithmetic, so the
// pixels are those of one cairo_stroke, translucent self-overlaps included
// (stroke.cpp says why; tests/unit/test_stroke.cpp checks it).
#pragma once

#include <cairo.h>

#include <cstddef>

#include <splice/formats/scene.hpp>

namespace splice::formats::graphics {

// Strokes `it` (a plain path item: no marker, no fill, no dash) in tiles when
// the page is an image surface and the path has at least stroke_tile_threshold()
// segments; the source, line width, cap and join are set by the caller.
// `geometry` maps user units to device px (the path is built under it),
// `pen` is the matrix the stroke is made under. Returns false, having drawn
// nothing, when the item does not qualify (the caller strokes it whole).
bool stroke_in_tiles(cairo_t* cr, const SceneItem& it, const cairo_matrix_t& geometry, const cairo_matrix_t& pen);

// Paths with fewer segments are stroked whole; 0 would tile everything and
// SIZE_MAX nothing (tests compare both). The default is kStrokeTileThreshold,
// or the environment's SPLICE_STROKE_TILES (a number; "off" never tiles).
std::size_t& stroke_tile_threshold();
inline constexpr std::size_t kStrokeTileThreshold = 16384;

// Tiles are halved until each meets at most this many segments (or is 16 px
// wide): kStrokeTileThreshold by default; tests make it small to cut often.
std::size_t& stroke_tile_segments();

}  // namespace splice::formats::graphics
