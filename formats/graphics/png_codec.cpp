// PNG through libdeflate (writing) and libspng (reading); see png_codec.hpp.
#include "png_codec.hpp"

#include <libdeflate.h>
#include <spng.h>

#include <sys/mman.h>

#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>

namespace splice::formats::png {
namespace {

struct Failure {
    int code;
    std::string message;
};

template <class F>
GraphicsStatus guarded(F&& f) {
    try {
        f();
        return {};
    } catch (const Failure& e) {
        return {e.code, e.message};
    } catch (const std::bad_alloc&) {
        return {70, "out of memory"};
    } catch (const std::exception& e) {
        return {70, std::string("internal error: ") + e.what()};
    }
}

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

// Uninitialised bytes (zero-filling 64 MiB first costs more than compressing
// them), in 2 MiB pages where the kernel offers them on request: a 4096²
// image then takes 32 page faults instead of 16,000.
struct FreeDeleter {
    void operator()(std::uint8_t* p) const { std::free(p); }
};
using Buffer = std::unique_ptr<std::uint8_t[], FreeDeleter>;

Buffer big_buffer(std::size_t n) {
    constexpr std::size_t kHuge = std::size_t{2} << 20;
    const std::size_t rounded = (n + kHuge - 1) / kHuge * kHuge;
    void* p = std::aligned_alloc(kHuge, rounded);
    if (!p) throw std::bad_alloc();
    madvise(p, rounded, MADV_HUGEPAGE);  // advice only: nothing to check
    return Buffer(static_cast<std::uint8_t*>(p));
}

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

// The scanlines, each with its filter byte: 0 (none) at level 0, else 2 (up).
Buffer filtered(const Image& im, int level, std::size_t& size) {
    const std::size_t row = static_cast<std::size_t>(im.width) * 4;
    const auto h = static_cast<std::size_t>(im.height);
    size = (row + 1) * h;
    Buffer raw = big_buffer(size);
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

struct CompressorDeleter {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

void encode_impl(const Image& im, double dpi, int level, std::string& out) {
    if (im.width <= 0 || im.height <= 0 ||
        im.rgba.size() != static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height) * 4)
        throw Failure{70, "PNG writer: the image's size and its pixels disagree"};
    if (level < 0 || level > 9) throw Failure{70, "PNG writer: compression level " + std::to_string(level) + " is not 0 to 9"};
    std::size_t raw_size = 0;
    Buffer raw = filtered(im, level, raw_size);
    std::unique_ptr<libdeflate_compressor, CompressorDeleter> z(libdeflate_alloc_compressor(level));
    if (!z) throw std::bad_alloc();
    const std::size_t bound = libdeflate_zlib_compress_bound(z.get(), raw_size);
    Buffer idat = big_buffer(bound);  // pages never written are never touched
    std::size_t n = libdeflate_zlib_compress(z.get(), raw.get(), raw_size, idat.get(), bound);
    if (n == 0) throw Failure{70, "PNG writer: libdeflate could not compress the image"};
    raw.reset();

    out.clear();
    out.reserve(n + 128);
    out.append("\x89PNG\r\n\x1a\n", 8);
    std::string ihdr = be32(static_cast<std::uint32_t>(im.width)) + be32(static_cast<std::uint32_t>(im.height));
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

// ------------------------------------------------------------- reading ----

struct ContextDeleter {
    void operator()(spng_ctx* c) const { spng_ctx_free(c); }
};

void decode_impl(const std::string& data, const std::string& name, long long max_pixels, Image& im) {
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
            throw Failure{65, name + ": the image is " + size + " pixels, more than the limit of " +
                                  std::to_string(max_pixels) + " (--max-pixels); nothing was decoded"};
    }
    std::unique_ptr<spng_ctx, ContextDeleter> ctx(spng_ctx_new(0));
    if (!ctx) throw std::bad_alloc();
    spng_ctx* c = ctx.get();
    auto check = [&](int r) {
        if (r == SPNG_EMEM) throw std::bad_alloc();
        if (r != 0) throw Failure{65, name + ": invalid PNG: " + spng_strerror(r)};
    };
    check(spng_set_crc_action(c, SPNG_CRC_ERROR, SPNG_CRC_ERROR));
    check(spng_set_image_limits(c, static_cast<std::uint32_t>(kMaxSide), static_cast<std::uint32_t>(kMaxSide)));
    check(spng_set_chunk_limits(c, std::size_t{64} << 20, std::size_t{64} << 20));
    check(spng_set_png_buffer(c, data.data(), data.size()));
    spng_ihdr ihdr{};
    check(spng_get_ihdr(c, &ihdr));
    if (static_cast<long long>(ihdr.width) * static_cast<long long>(ihdr.height) > max_pixels)
        throw Failure{65, name + ": PNG of " + std::to_string(ihdr.width) + "x" + std::to_string(ihdr.height) +
                              " px is larger than the limit of " + std::to_string(max_pixels) + " px"};
    std::size_t size = 0;
    check(spng_decoded_image_size(c, SPNG_FMT_RGBA8, &size));
    if (size != static_cast<std::size_t>(ihdr.width) * ihdr.height * 4) throw Failure{65, name + ": invalid PNG: unexpected row layout"};
    im.rgba.assign(size, 0);
    check(spng_decode_image(c, im.rgba.data(), size, SPNG_FMT_RGBA8, SPNG_DECODE_TRNS));
    check(spng_decode_chunks(c));  // to IEND: the CRCs of what follows the image
    // libspng stops at IEND's type; its CRC must be there too (a file cut
    // inside it is truncated, as libpng said).
    static const char kIend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', '\xae', '\x42', '\x60', '\x82'};
    auto at = data.rfind(std::string(kIend, 8));
    if (at == std::string::npos || data.compare(at, 12, kIend, 12) != 0)
        throw Failure{65, name + ": invalid PNG: the file ends early (truncated PNG)"};
    im.width = static_cast<int>(ihdr.width);
    im.height = static_cast<int>(ihdr.height);
}

}  // namespace

GraphicsStatus encode(const Image& image, double dpi, int compression, std::string& out) {
    return guarded([&] { encode_impl(image, dpi, compression, out); });
}

GraphicsStatus decode(const std::string& data, const std::string& name, long long max_pixels, Image& image) {
    GraphicsStatus st = guarded([&] { decode_impl(data, name, max_pixels, image); });
    if (st.code != 0) image = Image{};
    return st;
}

std::string versions() { return std::string("libspng ") + spng_version_string() + ", libdeflate " LIBDEFLATE_VERSION_STRING; }

}  // namespace splice::formats::png
