// The PNG reader (see png_codec.hpp): libpng behind a fast path.
//
// The fast path: 8-bit RGB and RGBA, not
// interlaced — what renderers write — inflated in one piece by libdeflate and
// unfiltered in place. It only ever says yes or "ask libpng": every file it
// is not sure of, and every error, goes to libpng, which gives today's
// verdict and message. What it accepts, libpng accepts with the same pixels:
//   - IHDR first (its CRC right), then only IDAT, IEND and the ancillary
//     chunks that cannot change the pixels under our transforms (no tRNS,
//     no PLTE, no APNG chunks), each of them no larger than libpng allows
//     (64 MiB for ancillary chunks, its image-size bound for an IDAT);
//   - every chunk's CRC up to IEND (libpng checks them all: PNG_CRC_ERROR_QUIT);
//   - the IDAT chunks in one run, an IEND of length 0;
//   - a zlib header with the 32 KiB window (a smaller declared window makes
//     zlib refuse distances that libdeflate would follow), a stream that
//     fills the scanlines exactly, ends where the IDAT data ends and whose
//     Adler-32 is right, and that zlib would decode too (walk_deflate by
//     zlib's rules: libdeflate follows a few streams zlib refuses); every row's filter
//     type 0 to 4.
#include <libdeflate.h>
#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <string_view>
#include <utility>
#include <vector>

#include "guarded.hpp"
#include "inflate_walk.hpp"
#include "png_codec.hpp"

namespace splice::formats::png {
namespace {

using u8 = std::uint8_t;

std::uint32_t be32(const u8* b) {
    return (std::uint32_t{b[0]} << 24) | (std::uint32_t{b[1]} << 16) | (std::uint32_t{b[2]} << 8) | b[3];
}

// Ancillary chunks whose content libpng reads for information only (or
// refuses as a warning): none of them changes a pixel of straight 8-bit
// RGB(A) without gamma or background transforms.
bool harmless(std::string_view type) {
    for (std::string_view t : {"pHYs", "tEXt", "zTXt", "iTXt", "tIME", "gAMA", "cHRM", "sRGB", "iCCP", "sBIT", "bKGD"})
        if (type == t) return true;
    return false;
}

// libpng's bound on one IDAT chunk (png_check_chunk_length, 1.6.39): the
// filtered image plus zlib's worst-case overhead, or its chunk allocation
// limit (64 MiB: kChunkLimit, set below) when that is larger.
std::uint64_t idat_limit(std::uint64_t w, std::uint64_t h, unsigned channels) {
    constexpr std::uint64_t kMax31 = 0x7fffffff;
    std::uint64_t row = w * channels + 1;
    std::uint64_t limit = h > 0xffffffffull / row ? kMax31 : h * row;
    const std::uint64_t factor = row > 32566 ? 32566 : row;
    limit += 6 + 5 * (limit / factor + 1);
    limit = limit < kMax31 ? limit : kMax31;
    return limit > kChunkLimit ? limit : kChunkLimit;
}

// Bytewise a + b mod 256, eight lanes at a time (no carry between lanes).
std::uint64_t add8(std::uint64_t a, std::uint64_t b) {
    constexpr std::uint64_t H = 0x8080808080808080ull;
    return ((a & ~H) + (b & ~H)) ^ ((a ^ b) & H);
}

int paeth(int a, int b, int c) {
    int p = a + b - c;
    int pa = p > a ? p - a : a - p, pb = p > b ? p - b : b - p, pc = p > c ? p - c : c - p;
    return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

// One scanline: out[i] = in[i] + predictor, with `up` the row above (already
// unfiltered) and bpp bytes per pixel. `in` may lie ahead of `out` in the
// same buffer (it is read before out is written, byte by byte forward).
bool unfilter(int type, const u8* in, u8* out, const u8* up, std::size_t n, std::size_t bpp) {
    std::size_t i = 0;
    switch (type) {
        case 0:
            std::memmove(out, in, n);
            return true;
        case 1:
            for (; i < bpp; ++i) out[i] = in[i];
            if (bpp == 4) {  // a pixel at a time: the four lanes of one word
                std::uint32_t left;
                std::memcpy(&left, out, 4);
                for (; i + 4 <= n; i += 4) {
                    std::uint32_t v;
                    std::memcpy(&v, in + i, 4);
                    left = static_cast<std::uint32_t>(add8(v, left));
                    std::memcpy(out + i, &left, 4);
                }
            }
            for (; i < n; ++i) out[i] = static_cast<u8>(in[i] + out[i - bpp]);
            return true;
        case 2:
            for (; i + 8 <= n; i += 8) {
                std::uint64_t a, b;
                std::memcpy(&a, in + i, 8);
                std::memcpy(&b, up + i, 8);
                a = add8(a, b);
                std::memcpy(out + i, &a, 8);
            }
            for (; i < n; ++i) out[i] = static_cast<u8>(in[i] + up[i]);
            return true;
        case 3:
            for (; i < bpp; ++i) out[i] = static_cast<u8>(in[i] + (up[i] >> 1));
            for (; i < n; ++i) out[i] = static_cast<u8>(in[i] + ((out[i - bpp] + up[i]) >> 1));
            return true;
        case 4:
            for (; i < bpp; ++i) out[i] = static_cast<u8>(in[i] + up[i]);  // paeth(0, b, 0) = b
            for (; i < n; ++i) out[i] = static_cast<u8>(in[i] + paeth(out[i - bpp], up[i], up[i - bpp]));
            return true;
        default:
            return false;
    }
}

struct DecompressorDeleter {
    void operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }
};

// What the header and the chunks up to IEND say, when the fast path can take the file.
struct Layout {
    std::uint32_t w = 0, h = 0;
    unsigned channels = 0;
    std::string joined;          // the IDAT data when it comes in several chunks
    const u8* z = nullptr;       // the zlib stream: in the file (one chunk) or in `joined`
    std::size_t z_size = 0;
};

// IHDR (8-bit RGB or RGBA, not interlaced, its CRC right), then the chunks up
// to IEND: every CRC right, the IDAT chunks in one run, only harmless
// ancillary chunks; false for anything else.
bool read_layout(const std::string& data, Layout& l) {
    const auto* b = reinterpret_cast<const u8*>(data.data());
    const std::size_t n = data.size();
    // Signature (the caller checked it), IHDR of 13 bytes and its CRC.
    if (n < 8 + 12 + 13 || be32(b + 8) != 13 || std::memcmp(b + 12, "IHDR", 4) != 0) return false;
    if (libdeflate_crc32(0, b + 12, 4 + 13) != be32(b + 12 + 4 + 13)) return false;
    l.w = be32(b + 16), l.h = be32(b + 20);
    const u8 depth = b[24], color = b[25];
    if (l.w == 0 || l.h == 0 || l.w > static_cast<std::uint32_t>(kMaxSide) || l.h > static_cast<std::uint32_t>(kMaxSide))
        return false;
    if (depth != 8 || (color != 2 && color != 6) || b[26] != 0 || b[27] != 0 || b[28] != 0) return false;
    l.channels = color == 6 ? 4 : 3;

    const u8* single = nullptr;  // the IDAT data when there is one chunk (no copy)
    std::size_t idat_chunks = 0;
    bool idat_done = false, ended = false;
    const std::uint64_t max_idat = idat_limit(l.w, l.h, l.channels);
    std::size_t at = 8 + 12 + 13;
    while (!ended) {
        if (n - at < 12) return false;
        const std::uint32_t len = be32(b + at);
        if (len > 0x7fffffff || n - at - 12 < len) return false;
        std::string_view type(data.data() + at + 4, 4);
        if (libdeflate_crc32(0, b + at + 4, 4 + std::size_t{len}) != be32(b + at + 8 + len)) return false;
        const u8* body = b + at + 8;
        if (type == "IDAT") {
            if (idat_done || len > max_idat) return false;
            if (idat_chunks == 1) l.joined.assign(reinterpret_cast<const char*>(single), l.z_size);
            if (idat_chunks >= 1) l.joined.append(reinterpret_cast<const char*>(body), len);
            else single = body;
            l.z_size += len;
            ++idat_chunks;
        } else if (type == "IEND") {
            if (len != 0 || idat_chunks == 0) return false;
            ended = true;
        } else if (harmless(type) && len <= kChunkLimit) {
            idat_done = idat_chunks > 0;
        } else {
            return false;
        }
        at += 12 + std::size_t{len};
    }
    l.z = idat_chunks == 1 ? single : reinterpret_cast<const u8*>(l.joined.data());
    // zlib header: deflate with the 32 KiB window (libdeflate checks the rest).
    return l.z_size >= 2 && l.z[0] == 0x78;
}

// The scanlines at raw (inflated), unfiltered into straight RGBA at px.
bool unfilter_rows(const Layout& l, const u8* raw, u8* px) {
    const std::size_t w = l.w, h = l.h, row = w * l.channels;
    std::unique_ptr<u8[]> zeros(new u8[row]());
    if (l.channels == 4) {
        for (std::size_t y = 0; y < h; ++y) {
            const u8* in = raw + y * (row + 1);
            u8* dst = px + y * row;
            if (!unfilter(in[0], in + 1, dst, y ? dst - row : zeros.get(), row, 4)) return false;
        }
        return true;
    }
    std::unique_ptr<u8[]> rows(new u8[2 * row]);
    u8 *cur = rows.get(), *prev = zeros.get();
    for (std::size_t y = 0; y < h; ++y) {
        const u8* in = raw + y * (row + 1);
        if (!unfilter(in[0], in + 1, cur, prev, row, 3)) return false;
        u8* dst = px + y * w * 4;
        for (std::size_t x = 0; x < w; ++x) {
            dst[4 * x] = cur[3 * x], dst[4 * x + 1] = cur[3 * x + 1], dst[4 * x + 2] = cur[3 * x + 2];
            dst[4 * x + 3] = 0xff;
        }
        prev = cur;
        cur = cur == rows.get() ? rows.get() + row : rows.get();
    }
    return true;
}

}  // namespace

bool decode_common(const std::string& data, Image& im) {
    Layout l;
    if (!read_layout(data, l)) return false;
    // Inflate where the pixels go: RGBA's scanlines at the start of a buffer
    // h bytes longer than the image (unfiltered forward in place, each row
    // moves left by its filter bytes); RGB's at the end of the image's
    // buffer (expanded forward to RGBA, never over a byte not yet read).
    const std::size_t row = std::size_t{l.w} * l.channels, filtered = (row + 1) * l.h;
    const std::size_t pixels = std::size_t{l.w} * l.h * 4;
    const std::size_t offset = l.channels == 4 ? 0 : pixels - filtered;
    Image out;
    allocate_pixels(out, l.channels == 4 ? filtered : pixels, 0);
    std::unique_ptr<libdeflate_decompressor, DecompressorDeleter> inflater(libdeflate_alloc_decompressor());
    if (!inflater) throw std::bad_alloc();
    std::size_t used = 0, produced = 0;
    u8* raw = out.rgba.data() + offset;
    if (libdeflate_zlib_decompress_ex(inflater.get(), l.z, l.z_size, raw, filtered, &used, &produced) !=
            LIBDEFLATE_SUCCESS ||
        used != l.z_size || produced != filtered)
        return false;
    // libdeflate follows a few streams that zlib, libpng's inflater, refuses:
    // the deflate data (without zlib's framing) walked by zlib's rules.
    if (!walk_deflate(l.z + 2, l.z_size - 6, Codes::as_zlib).ok) return false;
    if (!unfilter_rows(l, raw, out.rgba.data())) return false;
    out.rgba.resize(pixels);
    out.width = static_cast<int>(l.w);
    out.height = static_cast<int>(l.h);
    im = std::move(out);
    return true;
}

namespace {

using graphics::Failure;

// ------------------------------------------------------- libpng reader ----

[[noreturn]] void png_error_cb(png_structp png, png_const_charp msg) {
    auto* text = static_cast<std::string*>(png_get_error_ptr(png));
    if (text) *text = msg;
    png_longjmp(png, 1);
}
void png_warning_cb(png_structp, png_const_charp) {}

// Compressed image data libpng may still read once the last row has begun:
// that row's own data (at most its filtered bytes, 8 a pixel and the filter
// byte, stored blocks adding a little), the end of the deflate stream and
// its Adler-32, and what its 8 KiB reads fetch ahead. More is data beyond
// the image, which libpng, finishing the last row, would inflate to the end
// in 1 KiB steps only to warn "Too much image data" (a gigabyte of zeros
// compresses into a megabyte: 20 s and more); it is refused instead, as
// that message's error.
constexpr std::size_t kIdatSlackAfterRows = 16u << 10;

struct PngReadState {
    const std::string* data;
    std::size_t at;
    std::vector<std::pair<std::size_t, std::size_t>> idat;  // [begin, end) of each IDAT chunk's data
    bool rows_done = false;  // the last row has begun
    std::size_t idat_after_rows = 0, slack = 0;
};

void png_read_cb(png_structp png, png_bytep out, png_size_t n) {
    auto* st = static_cast<PngReadState*>(png_get_io_ptr(png));
    if (st->data->size() - st->at < n) png_error(png, "the file ends early (truncated PNG)");
    if (st->rows_done)
        for (const auto& [begin, end] : st->idat)
            if (st->at < end && st->at + n > begin) {
                st->idat_after_rows += std::min(end, st->at + n) - std::max(begin, st->at);
                if (st->idat_after_rows > st->slack)
                    png_error(png, "too much image data (the compressed data goes on past the image's last row)");
            }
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
            graphics::fail(65, Setting::max_pixels, std::to_string(max_pixels),
                           {name + ": the image is " + size + " pixels, more than the limit of " +
                                std::to_string(max_pixels) + " (",
                            Setting::max_pixels, "); nothing was decoded"});
    }
    // Every chunk's length against the bytes left, before libpng sees one: it
    // allocates a chunk's buffer (up to 2 GiB) before reading finds the file
    // shorter (one 90-byte file made it allocate and zero 256 MiB, 3.5 s).
    PngReadState st{&data, 0, {}};
    for (std::size_t at = 8; data.size() - at >= 8;) {
        const auto* b = reinterpret_cast<const unsigned char*>(data.data() + at);
        const std::size_t len = (std::size_t{b[0]} << 24) | (std::size_t{b[1]} << 16) | (std::size_t{b[2]} << 8) | b[3];
        if (len > 0x7fffffff) break;  // libpng refuses that length itself, before allocating
        if (data.size() - at - 8 < len + 4) throw Failure{65, name + ": invalid PNG: the file ends early (truncated PNG)"};
        if (data.compare(at + 4, 4, "IEND") == 0) break;  // libpng reads no further
        if (data.compare(at + 4, 4, "IDAT") == 0) st.idat.emplace_back(at + 8, at + 8 + len);
        at += 12 + len;
    }
    if (fast && decode_common(data, im)) return;
    std::string err;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &err, png_error_cb, png_warning_cb);
    if (!png) throw Failure{70, "libpng: cannot create a reader"};
    png_infop info = png_create_info_struct(png);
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
    // png_read_image's loop, with the end of the image data marked: libpng
    // finishes the stream inside the read of the last row that has data.
    // Not interlaced: that row. Adam7: the last pass with pixels is marked
    // as it begins (its filtered bytes are its slack), since libpng skips
    // the rows and passes without pixels itself.
    const int passes = png_set_interlace_handling(png);
    int last_pass = passes - 1;
    std::size_t last_pass_bytes = std::size_t{w} * 8 + 1;  // one row
    if (passes > 1) {
        static const unsigned kAdam7[7][4] = {{0, 0, 8, 8}, {0, 4, 8, 8}, {4, 0, 8, 4}, {0, 2, 4, 4},
                                              {2, 0, 4, 2}, {0, 1, 2, 2}, {1, 0, 2, 1}};  // y0, x0, dy, dx
        for (int p = 6; p >= 0; --p)
            if (w > kAdam7[p][1] && h > kAdam7[p][0]) {
                last_pass = p;
                std::size_t pass_rows = (h - kAdam7[p][0] + kAdam7[p][2] - 1) / kAdam7[p][2];
                std::size_t pass_cols = (w - kAdam7[p][1] + kAdam7[p][3] - 1) / kAdam7[p][3];
                last_pass_bytes = pass_rows * (pass_cols * 8 + 1);
                break;
            }
    }
    for (int pass = 0; pass < passes; ++pass)
        for (png_uint_32 y = 0; y < h; ++y) {
            if (pass == last_pass && (passes > 1 ? y == 0 : y + 1 == h)) {
                st.rows_done = true;
                st.slack = kIdatSlackAfterRows + 2 * last_pass_bytes;
            }
            png_read_row(png, rows[y], nullptr);
        }
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
}

}  // namespace

GraphicsStatus decode(const std::string& data, const std::string& name, long long max_pixels, Image& image) {
    GraphicsStatus st = graphics::guarded([&] { decode_impl(data, name, max_pixels, image, true); });
    if (st.code != 0) image = Image{};
    return st;
}

GraphicsStatus decode_with_libpng(const std::string& data, const std::string& name, long long max_pixels, Image& image) {
    GraphicsStatus st = graphics::guarded([&] { decode_impl(data, name, max_pixels, image, false); });
    if (st.code != 0) image = Image{};
    return st;
}

std::string versions() { return std::string("libpng ") + png_get_libpng_ver(nullptr) + ", libdeflate " LIBDEFLATE_VERSION_STRING; }

}  // namespace splice::formats::png
