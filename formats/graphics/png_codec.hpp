// The PNG encoder (png_encode.cpp) and decoder (png_decode.cpp) (internal;
// not installed). The encoder is also compiled into the graphics modules
// (modules.hpp), which write PNG through tiles.cpp; the decoder is
// splice::formats' alone (decode_png).
//
// Encoder: straight 8-bit RGBA, filter "up" on every row at every level but
// 0 (one pass, no per-row search; on rendered images as small as libpng's
// adaptive filters), the rows compressed by libdeflate at the given level (in two
// halves on two threads from 8 MiB on: deflate_parts.hpp) (0 stored, 1 … 9 smallest; bench/png_bench compares it with
// libspng's and libpng's writers), chunks written here
// (IHDR, pHYs from dpi, IDAT, IEND; no time stamp, no text): the same bytes
// for the same pixels on every run.
//
// Decoder: defensively — the signature, then the header's size against
// kMaxSide and max_pixels before any pixel memory; then decode_common (8-bit
// RGB/RGBA, not interlaced: libdeflate in one piece, ≈ 15× faster than zlib
// on a 4096² figure), and for every other file, or anything decode_common
// is not sure of, libpng: every chunk's CRC (critical and ancillary), chunk
// allocations ≤ 64 MiB, everything to straight 8-bit RGBA (palette, grey,
// 16-bit, tRNS, interlaced), the chunks after the image read to IEND; its
// verdict and message are the reader's.
//
// Both report failure as a GraphicsStatus (65 bad data, 70 internal) and
// throw nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <splice/formats/graphics.hpp>

#include "../src/huge_pages.hpp"
#include "guarded.hpp"

namespace splice::formats::png {

GraphicsStatus encode(const Image& image, double dpi, int compression, std::string& out);
GraphicsStatus decode(const std::string& data, const std::string& name, long long max_pixels, Image& image);
// decode without the fast path: libpng alone (tests compare the two).
GraphicsStatus decode_with_libpng(const std::string& data, const std::string& name, long long max_pixels, Image& image);

// The fast path (png_decode.cpp): true with `image` decoded when `data` (a
// PNG whose signature and header size were checked) is a file it can vouch
// for — libpng would accept it and decode the same pixels; false, `image`
// untouched, for everything else. Throws only bad_alloc.
bool decode_common(const std::string& data, Image& image);

// libpng's limit on one chunk's allocation, and the fast path's on an
// ancillary chunk (a larger one is an error for libpng).
inline constexpr std::size_t kChunkLimit = std::size_t{64} << 20;
// "libpng 1.6.39, libdeflate 1.14" (libpng's run-time version; libdeflate
// has none but its header's)
std::string versions();

// For writers that filter rows themselves (tiles.cpp renders and filters band
// by band; encode filters an Image):
// o = cur − up bytewise (PNG filter "up" of one row of n bytes).
void subtract_row(std::uint8_t* o, const std::uint8_t* cur, const std::uint8_t* up, std::size_t n);
// The PNG of `raw`: height scanlines of 1 + width·4 bytes, each its filter
// byte (0 none or 2 up) then the filtered straight RGBA; compressed by
// libdeflate at `level` as encode does. Throws graphics::Failure.
void write_filtered(int width, int height, const std::uint8_t* raw, double dpi, int level, std::string& out);

}  // namespace splice::formats::png
