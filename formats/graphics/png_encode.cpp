// The PNG writer: filtered scanlines compressed by libdeflate, chunks written
// here; see png_codec.hpp.
#include <libdeflate.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "deflate_parts.hpp"
#include "guarded.hpp"
#include "png_codec.hpp"

namespace splice::formats::png {
namespace {

using graphics::Failure;
using graphics::guarded;

void put32(std::string& out, std::uint32_t v) {
    const char b[4] = {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                       static_cast<char>(v)};
    out.append(b, 4);
}

// Length, type, data, CRC of type and data.
void chunk(std::string& out, const char (&type)[5], const void* data, std::size_t n) {
    put32(out, static_cast<std::uint32_t>(n));
    out.append(type, 4);
    if (n) out.append(static_cast<const char*>(data), n);
    std::uint32_t crc = libdeflate_crc32(0, type, 4);
    if (n) crc = libdeflate_crc32(crc, data, n);  // (a null buffer would restart the CRC)
    put32(out, crc);
}

std::string be32(std::uint32_t v) {
    std::string s;
    put32(s, v);
    return s;
}

// The scanlines, each with its filter byte: 0 (none) at level 0, else 2 (up).
HugeBuffer filtered(const Image& im, int level) {
    const std::size_t row = static_cast<std::size_t>(im.width) * 4;
    const auto h = static_cast<std::size_t>(im.height);
    HugeBuffer raw((row + 1) * h, HugeBuffer::Scratch{});  // every byte written below
    const std::uint8_t* px = im.rgba.data();
    for (std::size_t y = 0; y < h; ++y) {
        std::uint8_t* o = raw.get() + y * (row + 1);
        const std::uint8_t* cur = px + y * row;
        if (level == 0 || y == 0) {  // the first row's "up" is "none"; say so
            o[0] = 0;
            std::memcpy(o + 1, cur, row);
            continue;
        }
        o[0] = 2;
        subtract_row(o + 1, cur, cur - row, row);
    }
    return raw;
}

void encode_impl(const Image& im, double dpi, int level, std::string& out) {
    if (im.width <= 0 || im.height <= 0 ||
        im.rgba.size() != static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height) * 4)
        throw Failure{70, "PNG writer: the image's size and its pixels disagree"};
    if (level < 0 || level > 9) throw Failure{70, "PNG writer: compression level " + std::to_string(level) + " is not 0 to 9"};
    HugeBuffer raw = filtered(im, level);
    write_filtered(im.width, im.height, raw.get(), dpi, level, out);
}

}  // namespace

// o = cur − up, bytewise mod 256, eight bytes at a time (no carry between
// lanes: the high bits are done apart).
void subtract_row(std::uint8_t* o, const std::uint8_t* cur, const std::uint8_t* up, std::size_t n) {
    constexpr std::uint64_t H = 0x8080808080808080ull;
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        std::uint64_t a, b;
        std::memcpy(&a, cur + i, 8);
        std::memcpy(&b, up + i, 8);
        std::uint64_t d = ((a | H) - (b & ~H)) ^ ((a ^ ~b) & H);
        std::memcpy(o + i, &d, 8);
    }
    for (; i < n; ++i) o[i] = static_cast<std::uint8_t>(cur[i] - up[i]);
}

void write_filtered(int width, int height, const std::uint8_t* raw, double dpi, int level, std::string& out) {
    const std::size_t raw_size = (static_cast<std::size_t>(width) * 4 + 1) * static_cast<std::size_t>(height);
    HugeBuffer idat;  // large images in two halves on two threads (deflate_parts.hpp)
    const std::size_t n = zlib_compress_parts(raw, raw_size, level, idat);

    out.clear();
    out.reserve(n + 128);
    out.append("\x89PNG\r\n\x1a\n", 8);
    std::string ihdr = be32(static_cast<std::uint32_t>(width)) + be32(static_cast<std::uint32_t>(height));
    ihdr += std::string("\x08\x06\x00\x00\x00", 5);  // 8 bits, RGBA, deflate, adaptive filtering, no interlace
    chunk(out, "IHDR", ihdr.data(), ihdr.size());
    auto ppm = static_cast<std::uint32_t>(std::lround(dpi / 0.0254));
    std::string phys = be32(ppm) + be32(ppm) + std::string(1, '\x01');  // per metre
    chunk(out, "pHYs", phys.data(), phys.size());
    // IDAT in pieces of at most 1 GiB (a chunk's length must stay below 2^31).
    constexpr std::size_t kMaxChunk = std::size_t{1} << 30;
    for (std::size_t at = 0; at < n; at += kMaxChunk) chunk(out, "IDAT", idat.get() + at, std::min(kMaxChunk, n - at));
    chunk(out, "IEND", nullptr, 0);
}

GraphicsStatus encode(const Image& image, double dpi, int compression, std::string& out) {
    return guarded([&] { encode_impl(image, dpi, compression, out); });
}

}  // namespace splice::formats::png
