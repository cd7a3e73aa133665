// compare through the real binary: exit codes, the one-line verdict, --diff,
// --ignore, --update, --json, unreadable and invalid PNGs, and every PNG
// colour type decoding to the same straight RGBA.
#include <doctest/doctest.h>

#include <cstdlib>

#include "support.hpp"

namespace {

const std::string kSrc = SPLICE_SOURCE_DIR;

using test::png_size;
using test::sh;
using test::Size;

// A minimal PNG encoder (stored deflate blocks), so the decoder's colour
// conversions are checked against bytes splice did not write.
std::uint32_t crc32(const std::string& s) {
    std::uint32_t c = 0xffffffffu;
    for (unsigned char b : s) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return ~c;
}
std::string be32(std::uint32_t v) {
    return {char(v >> 24), char((v >> 16) & 0xff), char((v >> 8) & 0xff), char(v & 0xff)};
}
std::string chunk(const std::string& type, const std::string& data) {
    return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}
// `raw`: the filtered scanlines (each starting with filter byte 0).
std::string make_png(unsigned w, unsigned h, int depth, int color, const std::string& raw, bool interlace = false,
                     const std::string& extra = "") {
    std::uint32_t a = 1, b = 0;
    for (unsigned char ch : raw) a = (a + ch) % 65521, b = (b + a) % 65521;
    std::string z = "\x78\x01\x01";
    z += char(raw.size() & 0xff), z += char(raw.size() >> 8), z += char(~raw.size() & 0xff), z += char((~raw.size() >> 8) & 0xff);
    z += raw + be32((b << 16) | a);
    std::string ihdr = be32(w) + be32(h) + char(depth) + char(color) + '\0' + '\0' + char(interlace ? 1 : 0);
    return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + extra + chunk("IDAT", z) + chunk("IEND", "");
}

}  // namespace

TEST_CASE("compare: exit codes, one line, --diff, --ignore, --update, --json") {
    test::TempDir dir;
    auto a = dir.file("a.png"), b = dir.file("b.png"), c = dir.file("c.png");
    std::string fig = kSrc + "/golden/inputs/bezier-cubic.pts";
    REQUIRE(test::run({"render", fig, "-o", a, "--width", "100"}).status == 0);
    REQUIRE(test::run({"render", fig, "-o", b, "--width", "100", "--stroke", "red"}).status == 0);
    REQUIRE(test::run({"render", fig, "-o", c, "--width", "101"}).status == 0);
    auto same = test::run({"compare", a, a});
    CHECK(same.status == 0);
    auto diff = test::run({"compare", a, b, "--diff", dir.file("d.png")});
    CHECK(diff.status == 1);
    CHECK(diff.out.rfind("different: ", 0) == 0);
    CHECK(diff.out.find("max channel diff 255") != std::string::npos);
    CHECK(png_size(dir.file("d.png")).w == 100);  // the inputs' size, as pixelmatch draws it
    CHECK(test::run({"compare", a, b, "--diff", dir.file("p.png"), "--diff-layout", "panels"}).status == 1);
    CHECK(png_size(dir.file("p.png")).w == 100 * 3 + 8);  // expected | diff | actual
    CHECK(test::run({"compare", a, b, "--diff-layout", "side"}).status == 64);
    auto sizes = test::run({"compare", a, c, "--max-diff-ratio", "1"});
    CHECK(sizes.status == 1);
    CHECK(sizes.out.find("sizes differ") != std::string::npos);
    CHECK(test::run({"compare", a, b, "--ignore", "0,0,100,100"}).status == 0);
    CHECK(test::run({"compare", a, b, "--ignore", "0,0,100"}).status == 64);
    CHECK(test::run({"compare", a, b, "--max-diff-ratio", "0.9"}).status == 0);
    auto json = test::run({"compare", a, b, "--json"});
    CHECK(json.out.rfind("{\"schema\": \"splice.compare/2\", \"pass\": false, \"identical\": false", 0) == 0);
    // Unreadable and invalid PNGs.
    CHECK(test::run({"compare", dir.file("none.png"), a}).status == 66);
    CHECK(test::run({"compare", dir.write("t.png", "not a png"), a}).status == 65);
    std::string bytes = test::slurp(a);
    CHECK(test::run({"compare", dir.write("trunc.png", bytes.substr(0, bytes.size() / 2)), a}).status == 65);
    std::string bad_crc = bytes;
    bad_crc[29] ^= 0x01;  // IHDR's CRC
    auto crc = test::run({"compare", dir.write("crc.png", bad_crc), a});
    CHECK(crc.status == 65);
    CHECK(crc.err.find("invalid PNG") != std::string::npos);
    std::string huge = bytes;  // IHDR says 30000 x 30000: refused before allocation
    huge[16] = 0, huge[17] = 0, huge[18] = 0x75, huge[19] = 0x30, huge[20] = 0, huge[21] = 0, huge[22] = 0x75, huge[23] = 0x30;
    CHECK(test::run({"compare", dir.write("huge.png", huge), a}).status == 65);
    // The two decode at once, but the errors keep their order: ACTUAL's first.
    auto both = test::run({"compare", dir.file("crc.png"), dir.file("none.png")});
    CHECK(both.status == 65);
    CHECK(both.err.find("crc.png") != std::string::npos);
    auto second = test::run({"compare", a, dir.file("trunc.png")});
    CHECK(second.status == 65);
    CHECK(second.err.find("trunc.png: invalid PNG") != std::string::npos);
    // --update: creates a missing reference, overwrites a different one.
    auto ref = dir.file("ref.png");
    auto u1 = test::run({"compare", a, ref, "--update"});
    CHECK(u1.status == 0);
    CHECK(u1.out.find("created") != std::string::npos);
    CHECK(test::slurp(ref) == bytes);
    auto u2 = test::run({"compare", b, ref, "--update"});
    CHECK(u2.status == 0);
    CHECK(u2.out.find("updated") != std::string::npos);
    CHECK(test::slurp(ref) == test::slurp(b));
}

TEST_CASE("compare: pixelmatch/odiff habits: DIFF as the third argument, --diff - on stdout, JSON with its limits") {
    test::TempDir dir;
    auto a = dir.file("a.png"), b = dir.file("b.png");
    std::string fig = kSrc + "/golden/inputs/bezier-cubic.pts";
    REQUIRE(test::run({"render", fig, "-o", a, "--width", "100"}).status == 0);
    REQUIRE(test::run({"render", fig, "-o", b, "--width", "100", "--stroke", "red"}).status == 0);
    // The third positional argument is the diff image, as in `pixelmatch a b diff` and `odiff a b diff`.
    auto third = test::run({"compare", a, b, dir.file("d.png")});
    CHECK(third.status == 1);
    CHECK(third.out.rfind("different: ", 0) == 0);
    CHECK(png_size(dir.file("d.png")).w == 100);
    CHECK(test::slurp(dir.file("d.png")) == (test::run({"compare", a, b, "--diff", dir.file("e.png")}), test::slurp(dir.file("e.png"))));
    // Both spellings naming different files: a usage error before anything is read.
    auto twice = test::run({"compare", a, b, dir.file("x.png"), "--diff", dir.file("y.png")});
    CHECK(twice.status == 64);
    CHECK(twice.err.find("the diff image is named twice") != std::string::npos);
    CHECK(test::run({"compare", a, b, dir.file("x.png"), "--diff", dir.file("x.png")}).status == 1);
    // A diff name that is not PNG is refused, whatever its case; .PNG is PNG.
    auto jpg = test::run({"compare", a, b, dir.file("d.jpg")});
    CHECK(jpg.status == 64);
    CHECK(jpg.err == "splice: " + dir.file("d.jpg") + ": compare --diff writes png, not jpg\n");
    CHECK(test::run({"compare", a, b, dir.file("D.PNG")}).status == 1);
    // --diff -: only the PNG on stdout, the verdict on stderr.
    auto piped = test::run({"compare", a, b, "--diff", "-"});
    CHECK(piped.status == 1);
    CHECK(piped.out == test::slurp(dir.file("d.png")));
    CHECK(piped.err.rfind("different: ", 0) == 0);
    auto piped_json = test::run({"compare", a, b, "-", "--json", "--diff-layout", "panels"});
    CHECK(piped_json.out.rfind("\x89PNG", 0) == 0);
    CHECK(piped_json.err.rfind("{\"schema\": \"splice.compare/2\"", 0) == 0);
    // Within the limits: "pass" is true, "identical" false, and the limits used are named.
    auto within = test::run({"compare", a, b, "--json", "--max-diff-ratio", "0.5", "--threshold", "0.01",
                             "--ignore", "0,0,3,4", "--ignore-antialiasing"});
    CHECK(within.status == 0);
    CHECK(within.out.find("\"pass\": true, \"identical\": false") != std::string::npos);
    CHECK(within.out.find("\"limits\": {\"threshold\": 0.01, \"channel_tolerance\": 0, \"max_diff_pixels\": null, "
                          "\"max_diff_ratio\": 0.5, \"ignore_antialiasing\": true, \"ignore\": [[0, 0, 3, 4]]}}\n") !=
          std::string::npos);
    auto text = test::run({"compare", a, b, "--max-diff-ratio", "0.5"});
    CHECK(text.out.rfind("equal within the limits: ", 0) == 0);
    auto same = test::run({"compare", a, a, "--json"});
    CHECK(same.out.find("\"pass\": true, \"identical\": true") != std::string::npos);
}

TEST_CASE("compare: PNG colour types and interlacing decode to the same straight RGBA") {
    using namespace std::string_literals;
    test::TempDir dir;
    // Reference: RGBA 8-bit, two pixels: opaque grey 0x80, and transparent-ish red.
    auto ref = dir.write("ref.png", make_png(2, 1, 8, 6, "\0\x80\x80\x80\xff\xff\0\0\x40"s));
    auto same = [&](const std::string& name, const std::string& png) {
        auto r = test::run({"compare", dir.write(name, png), ref});
        CHECK_MESSAGE(r.status == 0, name << ": " << r.out << r.err);
    };
    // Palette with tRNS.
    same("pal.png", make_png(2, 1, 8, 3, "\0\0\x01"s, false,
                             chunk("PLTE", "\x80\x80\x80\xff\0\0"s) + chunk("tRNS", "\xff\x40"s)));
    // 16-bit RGBA (high bytes carry the value).
    same("rgba16.png", make_png(2, 1, 16, 6, "\0\x80\x00\x80\x00\x80\x00\xff\xff\xff\xff\0\0\0\0\x40\x00"s));
    // Grey + alpha, for a grey-only reference.
    auto grey = dir.write("grey-ref.png", make_png(1, 1, 8, 6, "\0\x80\x80\x80\xff"s));
    auto g = test::run({"compare", dir.write("ga.png", make_png(1, 1, 8, 4, "\0\x80\xff"s)), grey});
    CHECK(g.status == 0);
    auto g16 = test::run({"compare", dir.write("g16.png", make_png(1, 1, 16, 0, "\0\x80\x00"s)), grey});
    CHECK(g16.status == 0);
    // Adam7 interlaced 1x1: only the first pass holds the pixel.
    auto i = test::run({"compare", dir.write("inter.png", make_png(1, 1, 8, 0, "\0\x80"s, true)), grey});
    CHECK(i.status == 0);
    // A different pixel is seen as different.
    auto d = test::run({"compare", dir.write("dark.png", make_png(1, 1, 8, 0, "\0\x7f"s)), grey});
    CHECK(d.status == 1);
    CHECK(d.out.find("max channel diff 1") != std::string::npos);
}

TEST_CASE("compare checks the PNG signature before reading: /dev/zero is refused at once, not read to 1 GiB") {
    auto r = test::run({"compare", "/dev/zero", "/dev/zero"});
    CHECK(r.status == 65);
    CHECK(r.err == "splice: /dev/zero: not a PNG file (it does not start with the PNG signature)\n");
}

TEST_CASE("compare: a failure under --max-diff-pixels or --max-diff-ratio states the limit it exceeded") {
    test::TempDir dir;
    auto a = dir.file("a.png"), b = dir.file("b.png");
    std::string fig = kSrc + "/golden/inputs/bezier-cubic.pts";
    REQUIRE(test::run({"render", fig, "-o", a, "--width", "100"}).status == 0);
    REQUIRE(test::run({"render", fig, "-o", b, "--width", "100", "--stroke", "red"}).status == 0);
    auto px = test::run({"compare", a, b, "--max-diff-pixels", "10"});
    CHECK(px.status == 1);
    CHECK(px.out.rfind("different: ", 0) == 0);
    CHECK(px.out.find("%), more than the 10 allowed (max-diff-pixels), max channel diff") != std::string::npos);
    auto ratio = test::run({"compare", a, b, "--max-diff-ratio", "0.001"});
    CHECK(ratio.status == 1);
    CHECK(ratio.out.find("%), more than the 0.1% allowed (max-diff-ratio), max channel diff") != std::string::npos);
    // Within the limits, or with no limit: no such words.
    auto within = test::run({"compare", a, b, "--max-diff-pixels", "100000"});
    CHECK(within.status == 0);
    CHECK(within.out.find("allowed") == std::string::npos);
    CHECK(test::run({"compare", a, b}).out.find("allowed") == std::string::npos);
}
