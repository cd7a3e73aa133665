// PNG through libdeflate (writing) and libpng (reading); see png_codec.hpp.
#include "png_codec.hpp"
#include "guarded.hpp"
#include "deflate_parts.hpp"

#include <libdeflate.h>
#include <png.h>

#include <sys/mman.h>

#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <csetjmp>
#include <cstring>
#include <memory>
#include <new>
#include <vector>

namespace splice::formats::png {

// Uninitialised bytes (zero-filling 64 MiB first costs more than compressing
// them), in 2 MiB pages where the kernel offers them on request: a 4096²
// image then takes 32 page faults instead of 16,000.
Buffer big_buffer(std::size_t n) {
    constexpr std::size_t kHuge = std::size_t{2} << 20;
    const std::size_t rounded = (n + kHuge - 1) / kHuge * kHuge;
    void* p = std::aligned_alloc(kHuge, rounded);
    if (!p) throw std::bad_alloc();
    madvise(p, rounded, MADV_HUGEPAGE);  // advice only: nothing to check
    return Buffer(static_cast<std::uint8_t*>(p));
}

namespace {

using graphics_module::Failure;
using graphics_module::guarded;

// ------------------------------------------------------------- writing ----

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

// o = cur − up, bytewise mod 256, eight bytes at a time (no carry between
// lanes: the high bits are done apart).
}  // namespace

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

namespace {

// The scanlines, each with its filter byte: 0 (none) at level 0, else 2 (up).
Buffer filtered(const Image& im, int level) {
    const std::size_t row = static_cast<std::size_t>(im.width) * 4;
    const auto h = static_cast<std::size_t>(im.height);
    Buffer raw = big_buffer((row + 1) * h);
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
    Buffer raw = filtered(im, level);
    write_filtered(im.width, im.height, raw.get(), dpi, level, out);
}

}  // namespace

void write_filtered(int width, int height, const std::uint8_t* raw, double dpi, int level, std::string& out) {
    const std::size_t raw_size = (static_cast<std::size_t>(width) * 4 + 1) * static_cast<std::size_t>(height);
    Buffer idat;  // large images in two halves on two threads (deflate_parts.hpp)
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

namespace {

// ------------------------------------------------------------- reading ----

[[noreturn]] void png_error_cb(png_structp png, png_const_charp msg) {
    auto* text = static_cast<std::string*>(png_get_error_ptr(png));
    if (text) *text = msg;
    png_longjmp(png, 1);
}
void png_warning_cb(png_structp, png_const_charp) {}

struct PngReadState {
    const std::string* data;
    std::size_t at;
};

void png_read_cb(png_structp png, png_bytep out, png_size_t n) {
    auto* st = static_cast<PngReadState*>(png_get_io_ptr(png));
    if (st->data->size() - st->at < n) png_error(png, "the file ends early (truncated PNG)");
    std::memcpy(out, st->data->data() + st->at, n);
    st->at += n;
}

// libpng, not libspng, behind the fast path: on 4096² images libspng decoded
// no faster (both inflate with zlib; bench/png_bench), so the reader of every
// file the fast path leaves stayed the one the fuzzer and the hostile files
// have been run against.
void decode_impl(const std::string& data, const std::string& name, long long max_pixels, Image& im, bool fast) {
    static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (data.size() < 8 || std::memcmp(data.data(), kSignature, 8) != 0)
        throw Failure{65, name + ": not a PNG file (bad signature)"};
    // The header's size first, in plain words, before the decoder sees it.
    if (data.size() >= 24 && data.compare(12, 4, "IHDR") == 0) {
        auto be = [&](std::size_t at) {
            const auto* b = reinterpret_cast<const unsigned char*>(data.data() + at);
            return (static_cast<unsigned long long>(b[0]) << 24) | (b[1] << 16) | (b[2] << 8) | b[3];
        };
        unsigned long long w = be(16), h = be(20);
        std::string size = std::to_string(w) + "x" + std::to_string(h);
        if (w == 0 || h == 0) throw Failure{65, name + ": invalid PNG: the image is " + size + " pixels"};
        if (w > static_cast<unsigned long long>(kMaxSide) || h > static_cast<unsigned long long>(kMaxSide))
            throw Failure{65, name + ": the image is " + size + " pixels, more than " + std::to_string(kMaxSide) +
                                  " per side; nothing was decoded"};
        if (w * h > static_cast<unsigned long long>(max_pixels))
            graphics_module::fail(65, Setting::max_pixels, std::to_string(max_pixels),
                                  {name + ": the image is " + size + " pixels, more than the limit of " +
                                       std::to_string(max_pixels) + " (",
                                   Setting::max_pixels, "); nothing was decoded"});
    }
    // Every chunk's length against the bytes left, before libpng sees one: it
    // allocates a chunk's buffer (up to 2 GiB) before reading finds the file
    // shorter (one 90-byte file made it allocate and zero 256 MiB, 3.5 s).
    for (std::size_t at = 8; data.size() - at >= 8;) {
        const auto* b = reinterpret_cast<const unsigned char*>(data.data() + at);
        const std::size_t len = (std::size_t{b[0]} << 24) | (std::size_t{b[1]} << 16) | (std::size_t{b[2]} << 8) | b[3];
        if (len > 0x7fffffff) break;  // libpng refuses that length itself, before allocating
        if (data.size() - at - 8 < len + 4) throw Failure{65, name + ": invalid PNG: the file ends early (truncated PNG)"};
        if (data.compare(at + 4, 4, "IEND") == 0) break;  // libpng reads no further
        at += 12 + len;
    }
    if (fast && decode_common(data, im)) return;
    std::string err;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &err, png_error_cb, png_warning_cb);
    if (!png) throw Failure{70, "libpng: cannot create a reader"};
    png_infop info = png_create_info_struct(png);
    PngReadState st{&data, 0};
    std::vector<png_bytep> rows;
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        throw Failure{65, name + ": invalid PNG: " + err};
    }
    if (!info) png_error(png, "cannot create info");
    png_set_read_fn(png, &st, png_read_cb);
    png_set_crc_action(png, PNG_CRC_ERROR_QUIT, PNG_CRC_ERROR_QUIT);
    png_set_user_limits(png, kMaxSide, kMaxSide);
    png_set_chunk_malloc_max(png, kChunkLimit);
    png_read_info(png, info);
    png_uint_32 w = 0, h = 0;
    int depth = 0, color = 0, interlace = 0;
    png_get_IHDR(png, info, &w, &h, &depth, &color, &interlace, nullptr, nullptr);
    if (static_cast<long long>(w) * static_cast<long long>(h) > max_pixels) {
        png_destroy_read_struct(&png, &info, nullptr);
        throw Failure{65, name + ": PNG of " + std::to_string(w) + "x" + std::to_string(h) +
                              " px is larger than the limit of " + std::to_string(max_pixels) + " px"};
    }
    // Everything to 8-bit straight RGBA.
    if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
    if (depth == 16) png_set_strip_16(png);
    if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
    png_set_filler(png, 0xff, PNG_FILLER_AFTER);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    if (png_get_rowbytes(png, info) != static_cast<png_size_t>(w) * 4) png_error(png, "unexpected row layout");
    im.width = static_cast<int>(w);
    im.height = static_cast<int>(h);
    allocate_pixels(im, static_cast<std::size_t>(w) * h * 4, 0);
    rows.resize(h);
    for (png_uint_32 y = 0; y < h; ++y) rows[y] = im.rgba.data() + static_cast<std::size_t>(y) * w * 4;
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
}

}  // namespace

GraphicsStatus encode(const Image& image, double dpi, int compression, std::string& out) {
    return guarded([&] { encode_impl(image, dpi, compression, out); });
}

GraphicsStatus decode(const std::string& data, const std::string& name, long long max_pixels, Image& image) {
    GraphicsStatus st = guarded([&] { decode_impl(data, name, max_pixels, image, true); });
    if (st.code != 0) image = Image{};
    return st;
}

GraphicsStatus decode_with_libpng(const std::string& data, const std::string& name, long long max_pixels, Image& image) {
    GraphicsStatus st = guarded([&] { decode_impl(data, name, max_pixels, image, false); });
    if (st.code != 0) image = Image{};
    return st;
}

std::string versions() { return std::string("libpng ") + png_get_libpng_ver(nullptr) + ", libdeflate " LIBDEFLATE_VERSION_STRING; }

}  // namespace splice::formats::png
