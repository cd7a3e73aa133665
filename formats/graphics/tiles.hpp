// PNG output: every PNG that Cairo draws (scenes, SVG, PDF pages) is drawn
// here and written by png_encode.cpp (internal; not installed).
//
// Drawn in horizontal bands where that is exact (SVG), else on one surface.
//
// A 4096² render through one Cairo surface streams 64 MiB through memory
// several times (the surface, every full-canvas group librsvg pushes for an
// `opacity`, the un-premultiplied copy, the filtered rows). Drawn band by band
// instead, each band's surfaces stay in cache, each band is un-premultiplied
// and PNG-filtered as soon as it is drawn, and the bands are shared by up to
// two threads.
//
// Exactness: a band is the whole picture drawn on a surface of kBandRows rows
// under a translation by a whole number of pixels; Cairo rasterises in
// fixed point on pixel-aligned grids, so the pixels are those of one big
// surface (tests/unit/test_tiles.cpp compares banded and unbanded renders
// byte for byte: figures with group opacity, dashes, markers, clips, masks
// and text), except where svg_needs_one_surface says. The last
// band is as tall as the rows left, so no surface reaches past the picture's
// edges. The PNG's bytes depend only on the pixels, the band height
// and the level, never on the threads: the first row of each band is filtered
// "none" (the row above belongs to another band), the others "up".
#pragma once

#include <cairo.h>

#include <cstdint>
#include <functional>
#include <string>

#include <splice/formats/graphics.hpp>

namespace splice::formats::graphics {

// What a band cannot draw exactly: filter effects read the pixels around each
// pixel, which a band lacks; Cairo fits the transformation of a gradient,
// pattern or image to each drawing's extents, which a band cuts (measured:
// ±1 on 0.1–0.3 % of the pixels of a figure with a linear gradient); text may
// come in colour glyphs (images again) and shares Cairo 1.16's font caches
// between threads (crashes reported under concurrent rendering). An SVG that
// mentions "filter", "gradient", "pattern", "image" or "text" anywhere (any
// case) is drawn on one surface, as before (its rows then converted and
// compressed by halves on two threads).
bool svg_needs_one_surface(const std::string& svg);

// Rows per band of a width × height picture (the same on every machine).
int band_rows(int width, int height);

// Draws the whole picture on `cr`, whose matrix already moves the band's
// first row to the surface's top. Throws Failure on error.
using BandPainter = std::function<void(cairo_t* cr)>;
// Called once in each worker thread (its own librsvg handle, say).
using PainterFactory = std::function<BandPainter(int worker)>;

// The PNG of a width × height picture, `rows` rows per band (≥ height: one
// surface), drawn by `workers` threads (≥ 1). The error of the first failing
// band (in band order) is rethrown.
void render_png_banded(int width, int height, int rows, int workers, const PainterFactory& painter, double dpi,
                       int level, std::string& out);

// The PNG of the whole target (its px size, dpi and compression) drawn on one
// surface of Cairo's own: the background, then `paint` (scenes, PDF pages).
// Scanlines filtered as render_png_banded's one band, and written by the same
// writer (png::write_filtered).
void render_png(const RenderTarget& t, const BandPainter& paint, std::string& out);

// How many threads render_png_banded should use on this machine for a
// picture of `bands` bands: at most 2, at most the cores.
int band_workers(int bands);

// Premultiplied native-endian ARGB32 → straight RGBA, n pixels, rounding to
// nearest (what image_of has always done).
void unpremultiply(const std::uint32_t* in, std::uint8_t* out, std::size_t n);

}  // namespace splice::formats::graphics
