// The graphics module's PNG codec (formats/graphics/png_codec.cpp), linked in
// directly: encode → decode gives the same pixels at every level; the reader
// expands every colour type and depth (checked against pixels computed here,
// from PNGs assembled here chunk by chunk), reads Adam7 and APNG's default
// image, and refuses bad CRCs, truncation and oversized headers before
// allocating. The hostile files and the fuzz corpus: cli_hostile_svg_png,
// fuzz_replay_png. The fast path (png_decode.cpp) against libpng alone: the
// same verdict, message and pixels on every PNG of the repository, on RGB
// and RGBA with every filter type, and on every byte flip and truncation of
// a small file.
#include <doctest/doctest.h>

#include <libdeflate.h>

#include <sys/resource.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../formats/graphics/png_codec.hpp"
#include "support.hpp"

using namespace splice::formats;

namespace {

Image random_image(int w, int h, bool opaque, bool light) {
    Image im;
    im.width = w;
    im.height = h;
    im.rgba.resize(static_cast<std::size_t>(w) * h * 4);
    for (std::size_t i = 0; i < im.rgba.size(); ++i) {
        int v = static_cast<int>(test::uniform(0, 256));
        if (light && test::uniform(0, 1) < 0.95) v = 255;  // mostly white, like a rendered figure
        im.rgba[i] = static_cast<std::uint8_t>(std::min(v, 255));
        if (opaque && i % 4 == 3) im.rgba[i] = 255;
    }
    return im;
}

void be32(std::string& s, std::uint32_t v) {
    for (int sh = 24; sh >= 0; sh -= 8) s.push_back(static_cast<char>((v >> sh) & 0xff));
}

void chunk(std::string& png, const std::string& type, const std::string& data, bool break_crc = false) {
    be32(png, static_cast<std::uint32_t>(data.size()));
    std::string td = type + data;
    png += td;
    std::uint32_t crc = libdeflate_crc32(0, td.data(), td.size());
    be32(png, break_crc ? crc ^ 1 : crc);
}

std::string zlib(const std::string& raw) {
    libdeflate_compressor* c = libdeflate_alloc_compressor(6);
    std::string out(libdeflate_zlib_compress_bound(c, raw.size()), '\0');
    out.resize(libdeflate_zlib_compress(c, raw.data(), raw.size(), out.data(), out.size()));
    libdeflate_free_compressor(c);
    return out;
}

std::string ihdr(std::uint32_t w, std::uint32_t h, int depth, int color, int interlace = 0) {
    std::string d;
    be32(d, w);
    be32(d, h);
    d += static_cast<char>(depth);
    d += static_cast<char>(color);
    d += '\0';
    d += '\0';
    d += static_cast<char>(interlace);
    return d;
}

const std::string kSig = "\x89PNG\r\n\x1a\n";

// A PNG from raw (unfiltered) scanlines: each row gets filter byte 0.
std::string assemble(const std::string& header, const std::vector<std::string>& rows, const std::string& extra = "",
                     const std::string& after = "") {
    std::string raw;
    for (const auto& r : rows) raw += '\0' + r;
    std::string png = kSig;
    chunk(png, "IHDR", header);
    png += extra;
    chunk(png, "IDAT", zlib(raw));
    png += after;
    chunk(png, "IEND", "");
    return png;
}

Image decode_ok(const std::string& png) {
    Image im;
    GraphicsStatus st = png::decode(png, "t.png", 1'000'000, im);
    CAPTURE(st.message);
    REQUIRE(st.code == 0);
    return im;
}

int decode_status(const std::string& png, std::string* message = nullptr) {
    Image im;
    GraphicsStatus st = png::decode(png, "t.png", 1'000'000, im);
    if (message) *message = st.message;
    if (st.code != 0) CHECK(im.rgba.empty());
    return st.code;
}

std::vector<std::uint8_t> px(std::initializer_list<int> v) { return {v.begin(), v.end()}; }

}  // namespace

TEST_CASE("encode then decode gives the same pixels at every level, and the level trades size") {
    std::size_t size0 = 0, size1 = 0, size9 = 0;
    for (int level = 0; level <= 9; ++level) {
        for (auto [w, h] : {std::pair{1, 1}, std::pair{3, 200}, std::pair{257, 33}}) {
            for (bool opaque : {false, true}) {
                Image im = random_image(w, h, opaque, false);
                std::string bytes;
                REQUIRE(png::encode(im, 96, level, bytes).code == 0);
                Image back = decode_ok(bytes);
                CHECK(back.width == w);
                CHECK(back.height == h);
                CHECK(back.rgba == im.rgba);
            }
        }
        Image light = random_image(300, 300, true, true);
        std::string bytes;
        REQUIRE(png::encode(light, 96, level, bytes).code == 0);
        CHECK(decode_ok(bytes).rgba == light.rgba);
        if (level == 0) size0 = bytes.size();
        if (level == 1) size1 = bytes.size();
        if (level == 9) size9 = bytes.size();
    }
    CHECK(size0 > 300u * 300 * 4);  // stored: every byte plus the framing
    CHECK(size1 < size0 / 2);
    CHECK(size9 <= size1);
    Image bad;
    bad.width = 2;
    bad.height = 2;
    bad.rgba.resize(3);
    std::string out;
    CHECK(png::encode(bad, 96, 1, out).code == 70);
    CHECK(png::encode(random_image(2, 2, true, false), 96, 10, out).code == 70);
}

TEST_CASE("the encoder writes pHYs from the dpi and the same bytes every time") {
    Image im = random_image(16, 16, false, false);
    std::string a, b;
    REQUIRE(png::encode(im, 300, 1, a).code == 0);
    REQUIRE(png::encode(im, 300, 1, b).code == 0);
    CHECK(a == b);
    auto at = a.find("pHYs");
    REQUIRE(at != std::string::npos);
    const auto* p = reinterpret_cast<const unsigned char*>(a.data() + at + 4);
    std::uint32_t ppm = (std::uint32_t{p[0]} << 24) | (p[1] << 16) | (p[2] << 8) | p[3];
    CHECK(ppm == 11811);  // 300 / 0.0254
    CHECK(p[8] == 1);
}

TEST_CASE("the reader expands grey, grey+alpha, RGB, palette, 16-bit, low depths and tRNS to RGBA") {
    // grey 8: 2 pixels
    CHECK(decode_ok(assemble(ihdr(2, 1, 8, 0), {std::string("\x10\xf0", 2)})).rgba == px({16, 16, 16, 255, 240, 240, 240, 255}));
    // grey 1-bit: 1 0 1 1 0 (5 px) packed MSB first
    CHECK(decode_ok(assemble(ihdr(5, 1, 1, 0), {std::string("\xb0", 1)})).rgba ==
          px({255, 255, 255, 255, 0, 0, 0, 255, 255, 255, 255, 255, 255, 255, 255, 255, 0, 0, 0, 255}));
    // grey + alpha 8
    CHECK(decode_ok(assemble(ihdr(1, 1, 8, 4), {std::string("\x40\x80", 2)})).rgba == px({64, 64, 64, 128}));
    // RGB 8
    CHECK(decode_ok(assemble(ihdr(1, 1, 8, 2), {std::string("\x01\x02\x03", 3)})).rgba == px({1, 2, 3, 255}));
    // RGBA 16: the high bytes
    CHECK(decode_ok(assemble(ihdr(1, 1, 16, 6), {std::string("\x12\x34\x56\x78\x9a\xbc\xde\xf0", 8)})).rgba ==
          px({0x12, 0x56, 0x9a, 0xde}));
    // grey 16
    CHECK(decode_ok(assemble(ihdr(1, 1, 16, 0), {std::string("\xab\xcd", 2)})).rgba == px({0xab, 0xab, 0xab, 255}));
    // palette 2-bit with tRNS: indices 0 1 2 3
    std::string plte;
    chunk(plte, "PLTE", std::string("\xff\x00\x00\x00\xff\x00\x00\x00\xff\x10\x20\x30", 12));
    chunk(plte, "tRNS", std::string("\x00\x80", 2));
    CHECK(decode_ok(assemble(ihdr(4, 1, 2, 3), {std::string("\x1b", 1)}, plte)).rgba ==
          px({255, 0, 0, 0, 0, 255, 0, 128, 0, 0, 255, 255, 16, 32, 48, 255}));
    // RGB with tRNS: the keyed colour becomes transparent
    std::string key;
    chunk(key, "tRNS", std::string("\x00\x01\x00\x02\x00\x03", 6));
    CHECK(decode_ok(assemble(ihdr(2, 1, 8, 2), {std::string("\x01\x02\x03\x01\x02\x04", 6)}, key)).rgba ==
          px({1, 2, 3, 0, 1, 2, 4, 255}));
}

TEST_CASE("the reader reads Adam7-interlaced images and APNG's default image") {
    // 9 × 9 RGBA, Adam7: pass p holds the pixels at (x0 + i·dx, y0 + j·dy).
    const int w = 9, h = 9;
    Image im = random_image(w, h, false, false);
    const int x0[] = {0, 4, 0, 2, 0, 1, 0}, y0[] = {0, 0, 4, 0, 2, 0, 1}, dx[] = {8, 8, 4, 4, 2, 2, 1},
              dy[] = {8, 8, 8, 4, 4, 2, 2};
    std::string raw;
    for (int p = 0; p < 7; ++p) {
        if (x0[p] >= w || y0[p] >= h) continue;
        for (int y = y0[p]; y < h; y += dy[p]) {
            raw += '\0';
            for (int x = x0[p]; x < w; x += dx[p])
                raw.append(reinterpret_cast<const char*>(im.rgba.data()) + (static_cast<std::size_t>(y) * w + x) * 4, 4);
        }
    }
    std::string png = kSig;
    chunk(png, "IHDR", ihdr(w, h, 8, 6, 1));
    chunk(png, "IDAT", zlib(raw));
    chunk(png, "IEND", "");
    CHECK(decode_ok(png).rgba == im.rgba);

    // APNG: acTL and fcTL before the default image, a second frame in fdAT after it.
    Image first = random_image(3, 2, true, false), second = random_image(3, 2, true, false);
    auto rows = [](const Image& i) {
        std::vector<std::string> r;
        for (int y = 0; y < i.height; ++y) r.emplace_back(reinterpret_cast<const char*>(i.rgba.data()) + y * 12, 12);
        return r;
    };
    std::string actl, fctl0, fctl1, fdat;
    std::string a;
    be32(a, 2);
    be32(a, 0);
    chunk(actl, "acTL", a);
    auto fc = [&](std::uint32_t seq) {
        std::string d;
        be32(d, seq);
        be32(d, 3);
        be32(d, 2);
        be32(d, 0);
        be32(d, 0);
        d += std::string("\x00\x01\x00\x0a\x00\x00", 6);
        return d;
    };
    chunk(fctl0, "fcTL", fc(0));
    chunk(fctl1, "fcTL", fc(1));
    std::string raw2;
    for (const auto& r : rows(second)) raw2 += '\0' + r;
    std::string fd;
    be32(fd, 2);
    chunk(fdat, "fdAT", fd + zlib(raw2));
    CHECK(decode_ok(assemble(ihdr(3, 2, 8, 6), rows(first), actl + fctl0, fctl1 + fdat)).rgba == first.rgba);
}

TEST_CASE("the reader refuses bad CRCs, truncation, trailing garbage in chunks and oversized headers") {
    const std::string good = assemble(ihdr(2, 2, 8, 2), {std::string(6, '\x7f'), std::string(6, '\x01')});
    decode_ok(good);
    // A flipped CRC in IHDR, in IDAT, and in an ancillary chunk after the image.
    std::string bad_ihdr = kSig;
    chunk(bad_ihdr, "IHDR", ihdr(2, 2, 8, 2), true);
    CHECK(decode_status(bad_ihdr + good.substr(33)) == 65);
    std::string anc;
    chunk(anc, "tEXt", std::string("k\0v", 3), true);
    CHECK(decode_status(assemble(ihdr(2, 2, 8, 2), {std::string(6, '\x7f'), std::string(6, '\x01')}, "", anc)) == 65);
    std::string before;
    chunk(before, "tEXt", std::string("k\0v", 3), true);
    CHECK(decode_status(assemble(ihdr(2, 2, 8, 2), {std::string(6, '\x7f'), std::string(6, '\x01')}, before)) == 65);
    // Every truncation fails cleanly (no IEND: an error too).
    for (std::size_t n = 0; n < good.size(); ++n) {
        CAPTURE(n);
        CHECK(decode_status(good.substr(0, n)) == 65);
    }
    // Sizes: refused from the header alone, with the limits in the message.
    std::string msg;
    std::string huge = kSig;
    chunk(huge, "IHDR", ihdr(40000, 1, 8, 2));
    CHECK(decode_status(huge, &msg) == 65);
    CHECK(msg.find("per side; nothing was decoded") != std::string::npos);
    std::string big = kSig;
    chunk(big, "IHDR", ihdr(2000, 2000, 8, 2));
    CHECK(decode_status(big, &msg) == 65);
    CHECK(msg == "t.png: the image is 2000x2000 pixels, more than the limit of 1000000 (max_pixels); nothing was decoded");
    // The limit is named as data, so that the CLI can say --max-pixels.
    Image im;
    GraphicsStatus st = png::decode(big, "t.png", 1'000'000, im);
    REQUIRE(st.setting);
    CHECK(st.setting->setting == splice::formats::Setting::max_pixels);
    CHECK(st.setting->value == "1000000");
    splice::formats::SettingError e(st.code, st.message, *st.setting);
    CHECK(e.worded([](splice::formats::Setting) -> std::string_view { return "--max-pixels"; }) ==
          "t.png: the image is 2000x2000 pixels, more than the limit of 1000000 (--max-pixels); nothing was decoded");
    CHECK(decode_status("GIF89a") == 65);
}

namespace {

// decode (fast path first) and decode_with_libpng agree: status, message, pixels.
bool same_as_libpng(const std::string& png, long long max_pixels = 1'000'000) {
    Image fast, slow;
    GraphicsStatus a = png::decode(png, "t.png", max_pixels, fast);
    GraphicsStatus b = png::decode_with_libpng(png, "t.png", max_pixels, slow);
    CHECK(a.code == b.code);
    CHECK(a.message == b.message);
    CHECK(fast.width == slow.width);
    CHECK(fast.height == slow.height);
    CHECK(fast.rgba == slow.rgba);
    return a.code == b.code && a.message == b.message && fast.width == slow.width && fast.rgba == slow.rgba;
}

bool takes_fast_path(const std::string& png) {
    Image im;
    return png::decode_common(png, im);
}

// An 8-bit RGB (color 2) or RGBA (6) PNG of random pixels, each row with a
// random filter type (the bytes after it are any bytes: every one is valid
// filtered data), its IDAT cut in `pieces`, ancillary chunks around it.
std::string random_filtered(int w, int h, int color, int pieces) {
    const int channels = color == 6 ? 4 : 3;
    std::string raw;
    for (int y = 0; y < h; ++y) {
        raw += static_cast<char>(static_cast<int>(test::uniform(0, 5)) % 5);
        for (int i = 0; i < w * channels; ++i) raw += static_cast<char>(static_cast<int>(test::uniform(0, 256)) & 0xff);
    }
    std::string z = zlib(raw), png = kSig;
    chunk(png, "IHDR", ihdr(w, h, 8, color));
    chunk(png, "tEXt", std::string("Software\0test", 13));
    chunk(png, "pHYs", std::string("\0\0\x0e\xc4\0\0\x0e\xc4\x01", 9));
    const std::size_t step = z.size() / pieces + 1;
    for (std::size_t at = 0; at < z.size(); at += step) chunk(png, "IDAT", z.substr(at, step));
    chunk(png, "tIME", std::string("\x07\xea\x0c\x11\x14\x00\x00", 7));
    chunk(png, "IEND", "");
    return png;
}

// The CRC of the chunk holding byte `at` recomputed (a mutation inside a
// chunk then reaches the decoder instead of stopping at the CRC).
void fix_crc(std::string& png, std::size_t at) {
    std::size_t c = 8;
    while (c + 12 <= png.size()) {
        const auto* b = reinterpret_cast<const unsigned char*>(png.data() + c);
        std::size_t len = (std::size_t{b[0]} << 24) | (b[1] << 16) | (b[2] << 8) | b[3];
        if (c + 12 + len > png.size()) return;
        if (at >= c + 4 && at < c + 8 + len) {
            std::uint32_t crc = libdeflate_crc32(0, png.data() + c + 4, 4 + len);
            std::string v;
            be32(v, crc);
            png.replace(c + 8 + len, 4, v);
            return;
        }
        c += 12 + len;
    }
}

}  // namespace

TEST_CASE("the fast path decodes every PNG of the repository as libpng does") {
    namespace fs = std::filesystem;
    const fs::path root = SPLICE_SOURCE_DIR;
    int files = 0, fast = 0;
    for (const char* dir : {"golden", "examples", "tests"})
        for (const auto& e : fs::recursive_directory_iterator(root / dir)) {
            if (!e.is_regular_file()) continue;
            bool corpus = e.path().parent_path() == root / "tests/fuzz/corpus/png";
            if (e.path().extension() != ".png" && !corpus) continue;
            CAPTURE(e.path().string());
            std::string bytes = test::slurp(e.path().string());
            CHECK(same_as_libpng(bytes, 100'000'000));
            ++files;
            fast += takes_fast_path(bytes);
        }
    CHECK(files >= 60);
    CHECK(fast >= 40);  // the golden images and figures are 8-bit RGBA: the fast path's
}

TEST_CASE("the fast path unfilters RGB and RGBA with every filter type as libpng does") {
    for (int color : {2, 6})
        for (auto [w, h] : {std::pair{1, 1}, std::pair{1, 7}, std::pair{5, 3}, std::pair{33, 17}, std::pair{300, 40}})
            for (int pieces : {1, 3}) {
                CAPTURE(color);
                CAPTURE(w);
                CAPTURE(h);
                std::string png = random_filtered(w, h, color, pieces);
                CHECK(takes_fast_path(png));
                CHECK(same_as_libpng(png));
            }
    // What it leaves to libpng: tRNS, an unknown chunk, a smaller zlib
    // window, a bad filter type.
    std::string good = random_filtered(4, 3, 2, 1);
    std::string trns;
    chunk(trns, "tRNS", std::string("\x00\x01\x00\x02\x00\x03", 6));
    std::string keyed = good.substr(0, 33) + trns + good.substr(33);
    CHECK_FALSE(takes_fast_path(keyed));
    CHECK(same_as_libpng(keyed));
    std::string unknown;
    chunk(unknown, "prVt", "x");
    CHECK_FALSE(takes_fast_path(good.substr(0, 33) + unknown + good.substr(33)));
    CHECK(same_as_libpng(good.substr(0, 33) + unknown + good.substr(33)));
    std::string raw = '\0' + std::string(12, '\x40') + '\0' + std::string(12, '\x41');
    std::string z = zlib(raw);
    z[0] = 0x18;  // a 512-byte window; FCHECK made right again
    z[1] = static_cast<char>((z[1] & 0xe0) | (31 - ((0x18 << 8) | (z[1] & 0xe0)) % 31) % 31);
    std::string small = kSig;
    chunk(small, "IHDR", ihdr(4, 2, 8, 2));
    chunk(small, "IDAT", z);
    chunk(small, "IEND", "");
    CHECK_FALSE(takes_fast_path(small));
    CHECK(same_as_libpng(small));
    std::string five = kSig;
    chunk(five, "IHDR", ihdr(4, 2, 8, 2));
    chunk(five, "IDAT", zlib('\x05' + std::string(12, '\x40') + '\0' + std::string(12, '\x41')));
    chunk(five, "IEND", "");
    CHECK_FALSE(takes_fast_path(five));
    std::string msg;
    CHECK(decode_status(five, &msg) == 65);
    CHECK(msg.find("t.png: invalid PNG") == 0);
    CHECK(same_as_libpng(five));
}

TEST_CASE("the fast path agrees with libpng on every byte flip and truncation of a small file") {
    for (int color : {2, 6}) {
        const std::string good = random_filtered(3, 2, color, 2);
        REQUIRE(takes_fast_path(good));
        for (std::size_t n = 0; n < good.size(); ++n) {
            CAPTURE(n);
            REQUIRE(same_as_libpng(good.substr(0, n)));
        }
        for (std::size_t at = 8; at < good.size(); ++at)
            for (int flip : {0x01, 0x10, 0x80, 0xff})
                for (bool crc : {false, true}) {
                    CAPTURE(at);
                    CAPTURE(flip);
                    CAPTURE(crc);
                    std::string bad = good;
                    bad[at] = static_cast<char>(bad[at] ^ flip);
                    if (crc) fix_crc(bad, at);
                    REQUIRE(same_as_libpng(bad));
                }
    }
}

TEST_CASE("a chunk longer than the file is refused before anything is allocated for it") {
    // A tEXt declaring 2 GiB in a 90-byte file: libpng allocated the chunk
    // (and 256 MiB took 3.5 s) before reading found the end of the file.
    // Here with 512 MiB of address space to spare: allocating would fail.
    std::string good = random_filtered(3, 2, 6, 1), msg;
    good.replace(33, 4, std::string("\x7f\xff\xff\xf0", 4));
    long pages = 0;
    std::ifstream("/proc/self/statm") >> pages;
    rlimit old{};
    REQUIRE(getrlimit(RLIMIT_AS, &old) == 0);
    rlimit tight = old;
    tight.rlim_cur = static_cast<rlim_t>(pages) * static_cast<rlim_t>(sysconf(_SC_PAGESIZE)) + (rlim_t{512} << 20);
    if (old.rlim_cur != RLIM_INFINITY && old.rlim_cur < tight.rlim_cur) tight.rlim_cur = old.rlim_cur;
    REQUIRE(setrlimit(RLIMIT_AS, &tight) == 0);
    int status = decode_status(good, &msg);
    setrlimit(RLIMIT_AS, &old);
    CHECK(status == 65);
    CHECK(msg == "t.png: invalid PNG: the file ends early (truncated PNG)");
}

TEST_CASE("the fast path leaves to libpng a deflate stream zlib refuses but libdeflate follows") {
    // One fixed-Huffman block: the filter byte 0, two literals 0x40, then a
    // match of length symbol 285 (258 bytes) at distance 1: a 65-pixel RGBA
    // row of 0x40. Length symbol 286 is reserved; libdeflate reads it as 258
    // too, zlib refuses it ("invalid literal/length code").
    auto png_with_length_symbol = [](int sym) {
        std::string z = "\x78\x01";
        std::uint64_t buf = 0;
        int n = 0;
        auto put = [&](std::uint32_t v, int bits) {
            buf |= std::uint64_t{v} << n;
            n += bits;
            while (n >= 8) z += static_cast<char>(buf & 0xff), buf >>= 8, n -= 8;
        };
        auto code = [&](std::uint32_t c, int len) {  // Huffman codes go most significant bit first
            for (int i = len - 1; i >= 0; --i) put((c >> i) & 1, 1);
        };
        put(1, 1);  // BFINAL
        put(1, 2);  // fixed Huffman
        code(0x30 + 0, 8);
        code(0x30 + 0x40, 8);
        code(0x30 + 0x40, 8);
        code(0xc0 + (sym - 280), 8);
        code(0, 5);        // distance symbol 0: distance 1
        code(0, 7);        // end of block (256)
        put(0, 7);         // to a byte boundary
        std::string raw = '\0' + std::string(260, '\x40');
        std::uint32_t adler = libdeflate_adler32(1, raw.data(), raw.size());
        be32(z, adler);
        std::string png = kSig;
        chunk(png, "IHDR", ihdr(65, 1, 8, 6));
        chunk(png, "IDAT", z);
        chunk(png, "IEND", "");
        return png;
    };
    const std::string valid = png_with_length_symbol(285), reserved = png_with_length_symbol(286);
    CHECK(takes_fast_path(valid));
    CHECK(decode_ok(valid).rgba == std::vector<std::uint8_t>(260, 0x40));
    CHECK_FALSE(takes_fast_path(reserved));
    std::string msg;
    CHECK(decode_status(reserved, &msg) == 65);  // libpng's verdict
    CHECK(same_as_libpng(reserved));
}
