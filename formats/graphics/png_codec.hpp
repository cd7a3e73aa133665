// PNG encoder and decoder of the graphics module (internal; not installed).
//
// Encoder: straight 8-bit RGBA, filter "up" on every row at every level but
// 0 (one pass, no per-row search; on rendered images as small as libpng's
// adaptive filters), the rows compressed in one piece by libdeflate at the
// given level (0 stored, 1 … 9 smallest; bench/png_bench compares it with
// libspng's and libpng's writers), chunks written here
// (IHDR, pHYs from dpi, IDAT, IEND; no time stamp, no text): the same bytes
// for the same pixels on every run.
//
// Decoder: libpng (libspng decoded no faster: both inflate with zlib),
// defensively — the signature, then the header's size against kMaxSide and
// max_pixels before any pixel memory, every chunk's CRC (critical and
// ancillary), chunk allocations ≤ 64 MiB, everything to straight 8-bit RGBA
// (palette, grey, 16-bit, tRNS, interlaced), the chunks after the image read
// to IEND.
//
// Both report failure as a GraphicsStatus (65 bad data, 70 internal) and
// throw nothing.
#pragma once

#include <string>

#include <splice/formats/graphics.hpp>

namespace splice::formats::png {

GraphicsStatus encode(const Image& image, double dpi, int compression, std::string& out);
GraphicsStatus decode(const std::string& data, const std::string& name, long long max_pixels, Image& image);
// "libpng 1.6.39, libdeflate 1.14"
std::string versions();

}  // namespace splice::formats::png
