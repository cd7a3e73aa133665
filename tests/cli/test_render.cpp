// render, compare and golden through the real binary: sizes, equality with
// rsvg-convert, limits, determinism, atomic output, exit codes, and that
// `convert` never loads the graphics module.
#include <doctest/doctest.h>

#include <cstdlib>

#include "support.hpp"

namespace {

const std::string kSrc = SPLICE_SOURCE_DIR;
const std::string kDemo = kSrc + "/examples/demo.pts";

struct Size {
    unsigned w = 0, h = 0;
};

// Width and height from a PNG's IHDR (the test does not trust splice's reader).
Size png_size(const std::string& path) {
    std::string d = test::slurp(path);
    if (d.size() < 24 || d.compare(1, 3, "PNG") != 0) return {};
    auto be = [&](std::size_t i) {
        return (unsigned(static_cast<unsigned char>(d[i])) << 24) | (unsigned(static_cast<unsigned char>(d[i + 1])) << 16) |
               (unsigned(static_cast<unsigned char>(d[i + 2])) << 8) | unsigned(static_cast<unsigned char>(d[i + 3]));
    };
    return {be(16), be(20)};
}

int sh(const std::string& cmd) { return std::system(cmd.c_str()); }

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

TEST_CASE("render: size rules, and the same pixels as rsvg-convert on convert's SVG") {
    test::TempDir dir;
    auto png = dir.file("d.png"), svg = dir.file("d.svg"), ref = dir.file("ref.png");
    REQUIRE(test::run({"render", kDemo, "-o", png, "--width", "400"}).status == 0);
    Size s = png_size(png);
    CHECK(s.w == 400);
    REQUIRE(test::run({"convert", kDemo, "-o", svg}).status == 0);
    REQUIRE(sh("rsvg-convert -w 400 '" + svg + "' -o '" + ref + "'") == 0);
    CHECK(png_size(ref).h == s.h);
    auto r = test::run({"compare", png, ref});
    CHECK(r.status == 0);
    CHECK(r.out.rfind("equal: 0 pixels differ", 0) == 0);
    // --height alone keeps the aspect ratio; both fit inside.
    REQUIRE(test::run({"render", kDemo, "-o", png, "--height", "100"}).status == 0);
    CHECK(png_size(png).h == 100);
    REQUIRE(test::run({"render", kDemo, "-o", png, "--height", "100", "--width", "100"}).status == 0);
    CHECK(png_size(png).w == 100);
    CHECK(png_size(png).h < 100);
    CHECK(test::run({"render", kDemo, "-o", png, "--zoom", "2", "--width", "3"}).status == 64);
}

TEST_CASE("render: SVG input goes through librsvg and matches rsvg-convert") {
    test::TempDir dir;
    std::string fig = kSrc + "/golden/inputs/figure.svg";
    auto ours = dir.file("a.png"), theirs = dir.file("b.png");
    for (std::vector<std::string> opt : {std::vector<std::string>{"--width", "300"}, {"--zoom", "1.5"}, {"--height", "77"}}) {
        std::vector<std::string> args{"render", fig, "-o", ours};
        args.insert(args.end(), opt.begin(), opt.end());
        REQUIRE(test::run(args).status == 0);
        std::string ropt = opt[0] == "--width" ? "-w " : opt[0] == "--zoom" ? "-z " : "-h ";
        REQUIRE(sh("rsvg-convert " + ropt + opt[1] + " '" + fig + "' -o '" + theirs + "'") == 0);
        auto r = test::run({"compare", ours, theirs});
        CHECK_MESSAGE(r.status == 0, opt[0] << ": " << r.out);
    }
    REQUIRE(test::run({"render", fig, "-o", ours, "--background", "white"}).status == 0);
    REQUIRE(sh("rsvg-convert -b white '" + fig + "' -o '" + theirs + "'") == 0);
    CHECK(test::run({"compare", ours, theirs}).status == 0);
    auto bad = test::run({"render", fig, "-o", ours, "--show", "points"});
    CHECK(bad.status == 64);
    auto junk = test::run({"render", dir.write("x.svg", "<svg><rect"), "-o", ours});
    CHECK(junk.status == 65);
}

TEST_CASE("render: limits are refused before allocation, with exit 65 and no output") {
    test::TempDir dir;
    auto out = dir.file("big.png");
    auto r = test::run({"render", kDemo, "-o", out, "--width", "40000"});
    CHECK(r.status == 65);
    CHECK(r.err.find("32767 px per side") != std::string::npos);
    r = test::run({"render", kDemo, "-o", out, "--width", "20000"});  // 20000 x ~11000
    CHECK(r.status == 65);
    CHECK(r.err.find("--max-pixels") != std::string::npos);
    r = test::run({"render", kDemo, "-o", out, "--max-pixels", "1000"});
    CHECK(r.status == 65);
    CHECK(dir.list().empty());
}

TEST_CASE("render: bad options and data; nothing is left behind") {
    test::TempDir dir;
    auto out = dir.file("o.png");
    CHECK(test::run({"render", kDemo, "-o", out, "--stroke", "blu"}).status == 64);
    CHECK(test::run({"render", kDemo, "-o", out, "--show", "pionts"}).status == 64);
    CHECK(test::run({"render", kDemo, "-o", out, "--dash", "0,0"}).status == 64);
    auto r = test::run({"render", dir.write("s.pts", "stroke #12\n0 0\n1 1\n"), "-o", out});
    CHECK(r.status == 65);
    CHECK(r.err.find("s.pts:1:8: expected a color") != std::string::npos);
    CHECK(test::run({"render", dir.file("missing.pts"), "-o", out}).status == 66);
    auto in = dir.write("in.pts", "0 0\n1 1\n2 0\n");
    CHECK(test::run({"render", in, "-o", in}).status == 73);  // never overwrites its input
    auto list = dir.list();
    CHECK(list.size() == 2);  // s.pts and in.pts only
}

TEST_CASE("render: output is deterministic; PDF/PS dates only from SOURCE_DATE_EPOCH") {
    test::TempDir dir;
    std::string fig = kSrc + "/golden/inputs/bezier-cubic.pts";
    for (std::string ext : {"png", "pdf", "ps", "eps", "svg"}) {
        auto a = dir.file("a." + ext), b = dir.file("b." + ext);
        REQUIRE(test::run({"render", fig, "-o", a, "--show", "points,labels"}).status == 0);
        REQUIRE(test::run({"render", fig, "-o", b, "--show", "points,labels"}).status == 0);
        CHECK_MESSAGE(test::slurp(a) == test::slurp(b), ext);
        CHECK(test::slurp(a).size() > 100);
    }
    CHECK(test::slurp(dir.file("a.pdf")).rfind("%PDF-", 0) == 0);
    CHECK(test::slurp(dir.file("a.ps")).rfind("%!PS-Adobe", 0) == 0);
    CHECK(test::slurp(dir.file("a.eps")).find("EPSF") != std::string::npos);
    CHECK(test::slurp(dir.file("a.ps")).find("CreationDate") == std::string::npos);
    CHECK(test::slurp(dir.file("a.pdf")).find("CreationDate") == std::string::npos);
    setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
    auto pdf = dir.file("e.pdf"), ps = dir.file("e.ps");
    auto r1 = test::run({"render", fig, "-o", pdf});
    auto r2 = test::run({"render", fig, "-o", ps});
    unsetenv("SOURCE_DATE_EPOCH");
    REQUIRE(r1.status == 0);
    REQUIRE(r2.status == 0);
    CHECK(test::slurp(pdf).find("/CreationDate (20231114221320Z)") != std::string::npos);
    CHECK(test::slurp(ps).find("%%CreationDate: Tue Nov 14 22:13:20 2023") != std::string::npos);
}

TEST_CASE("convert never loads the graphics module, Cairo, GLib or fontconfig") {
    setenv("LD_DEBUG", "files", 1);
    auto r = test::run({"convert", "--to", "path"}, "0 0\n1 2\n3 1\n4 3\n");
    auto g = test::run({"render", kDemo, "-o", "/dev/null"});
    unsetenv("LD_DEBUG");
    REQUIRE(r.status == 0);
    CHECK(r.err.find("file=libstdc++") != std::string::npos);  // LD_DEBUG did report
    for (const char* lib : {"libsplice-graphics", "libcairo", "libglib", "libfontconfig", "librsvg", "libpng"})
        CHECK_MESSAGE(r.err.find(lib) == std::string::npos, lib);
    CHECK(g.err.find("libsplice-graphics") != std::string::npos);  // render does
}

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
    CHECK(png_size(dir.file("d.png")).w == 100 * 3 + 8);
    auto sizes = test::run({"compare", a, c, "--max-diff-ratio", "1"});
    CHECK(sizes.status == 1);
    CHECK(sizes.out.find("sizes differ") != std::string::npos);
    CHECK(test::run({"compare", a, b, "--ignore", "0,0,100,100"}).status == 0);
    CHECK(test::run({"compare", a, b, "--ignore", "0,0,100"}).status == 64);
    CHECK(test::run({"compare", a, b, "--max-diff-ratio", "0.9"}).status == 0);
    auto json = test::run({"compare", a, b, "--json"});
    CHECK(json.out.rfind("{\"equal\": false", 0) == 0);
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

TEST_CASE("golden: check, failure lines, report, JUnit, xfail, shards, update") {
    test::TempDir dir;
    std::string inputs = kSrc + "/golden/inputs";
    dir.write("MANIFEST", "# a user's suite\n"
                          "one   " + inputs + "/bezier-cubic.pts render --width 60\n"
                          "two   " + inputs + "/bspline.pts      render --width 60 --stroke #c00\n"
                          "three " + inputs + "/catmull.pts      convert | render --width 60  [expect=four channel-tolerance=2]\n"
                          "four  " + inputs + "/catmull.pts      render --width 60\n");
    auto m = dir.file("MANIFEST"), out = dir.file("out");
    auto first = test::run({"golden", "check", m, "--out", out});
    CHECK(first.status == 1);  // no references yet
    CHECK(first.out.find("no reference image") != std::string::npos);
    auto up = test::run({"golden", "update", m, "--out", out});
    CHECK(up.status == 0);
    CHECK(up.out.find("CREATED " + dir.file("one.png")) != std::string::npos);
    CHECK(up.out.find("CREATED " + dir.file("three.png")) == std::string::npos);  // expect= cases are never updated
    auto ok = test::run({"golden", "check", m, "--out", out, "-j", "2", "--junit", dir.file("j.xml"), "--report", dir.file("rep")});
    CHECK(ok.status == 0);
    CHECK(ok.out.find("4 cases, 4 passed, 0 failed") != std::string::npos);
    // A changed reference fails, names the diff image and the command to see it.
    std::string one = test::slurp(dir.file("one.png"));
    sh("cp '" + dir.file("two.png") + "' '" + dir.file("one.png") + "'");
    auto bad = test::run({"golden", "check", m, "--out", out, "--junit", dir.file("j.xml"), "--report", dir.file("rep")});
    CHECK(bad.status == 1);
    CHECK(bad.out.find("FAIL one: different") != std::string::npos);
    CHECK(bad.out.find("splice compare " + out + "/one.png " + dir.file("one.png") + " --diff " + out + "/one.diff.png") !=
          std::string::npos);
    CHECK(png_size(out + "/one.diff.png").w > 0);
    CHECK(test::slurp(dir.file("j.xml")).find("<testcase classname=\"golden\" name=\"one\"") != std::string::npos);
    CHECK(test::slurp(dir.file("j.xml")).find("failures=\"1\"") != std::string::npos);
    CHECK(test::slurp(dir.file("rep/index.html")).find("one.diff.png") != std::string::npos);
    // A known bug: the reference (one.png, now two's picture) is right, today's
    // output is wrong and saved as one.xfail.png: XFAIL passes; once the output
    // matches the reference while the xfail image is still there, XPASS fails.
    dir.write("one.xfail.png", one);
    auto xf = test::run({"golden", "check", m, "--out", out, "--case", "one"});
    CHECK(xf.status == 0);
    CHECK(xf.out.find("1 xfail") != std::string::npos);
    dir.write("one.png", one);
    auto xp = test::run({"golden", "check", m, "--out", out, "--case", "one"});
    CHECK(xp.status == 1);
    CHECK(xp.out.find("XPASS one") != std::string::npos);
    sh("rm '" + dir.file("one.xfail.png") + "'");
    // Shards partition the cases.
    int total = 0;
    for (std::string k : {"1/3", "2/3", "3/3"}) {
        auto s = test::run({"golden", "check", m, "--out", out, "--shard", k});
        CHECK(s.status == 0);
        auto at = s.out.find("golden: ");
        REQUIRE(at != std::string::npos);
        total += std::atoi(s.out.c_str() + at + 8);
    }
    CHECK(total == 4);
    CHECK(test::run({"golden", "check", m, "--shard", "4/3"}).status == 64);
    CHECK(test::run({"golden", "check", m, "--case", "nope"}).status == 64);
    // update rewrites what changed, and says so.
    sh("cp '" + dir.file("two.png") + "' '" + dir.file("four.png") + "'");
    auto up2 = test::run({"golden", "update", m, "--out", out});
    CHECK(up2.out.find("UPDATED " + dir.file("four.png")) != std::string::npos);
    CHECK(up2.out.find("UPDATED " + dir.file("one.png")) == std::string::npos);
    // Malformed manifests: located errors.
    dir.write("BAD", "x  in.pts  render [threshold=2]\n");
    auto bm = test::run({"golden", "check", dir.file("BAD")});
    CHECK(bm.status == 65);
    CHECK(bm.err.find("BAD:1:19: threshold needs a number") != std::string::npos);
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
