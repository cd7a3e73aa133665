// Hostile outputs, through the real binary: no output replaces anything a run
// reads (inputs, included files) or another of its outputs; an output and its
// depfile are committed together or not at all; a signal in the window
// between creating a temporary and registering it leaves nothing; every
// output gets its folder; standard output full is 74 for every command; and
// the smaller promises of docs/reliability.md (a PNG with a gigabyte of
// image data too many, option ranges in plain words, compare - -).
#include <doctest/doctest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "support.hpp"

namespace {

using test::run;

const char* const kCurve = "0 0\n1 2\n3 1\n4 3\n";

bool exists(const std::string& p) {
    struct stat st;
    return ::lstat(p.c_str(), &st) == 0;
}

// A shell-quoted word.
std::string q(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

// `splice ARGS` through sh, stdout to `to`, stderr to `err`; the exit status
// (128 + N for a death by signal N).
int shell_run(const std::string& env, const std::vector<std::string>& args, const std::string& to,
              const std::string& err) {
    std::string cmd = env + " " + q(SPLICE_BINARY);
    for (const auto& a : args) cmd += " " + q(a);
    cmd += " > " + q(to) + " 2> " + q(err);
    int s = test::sh(cmd);
    return WIFEXITED(s) ? WEXITSTATUS(s) : WIFSIGNALED(s) ? 128 + WTERMSIG(s) : -1;
}

}  // namespace

// ---- no output replaces anything that was read -------------------------------------------

TEST_CASE("fit and offset -o naming a file the input includes is refused (64), the file untouched") {
    test::TempDir dir;
    std::string st = dir.write("st.pts", kCurve);
    std::string m = dir.write("m.pts", "include st.pts\n");
    for (std::vector<std::string> args :
         {std::vector<std::string>{"fit", m, "--tolerance", "0.1", "--to", "pts", "-o", st},
          std::vector<std::string>{"offset", m, "--distance", "0.1", "--tolerance", "0.01", "--to", "svg", "-o", st}}) {
        CAPTURE(args[0]);
        auto r = run(args);
        CHECK(r.status == 64);
        CHECK(test::one_line_error(r));
        CHECK(r.err.find(m + ":1:1: include \"st.pts\": is the output file (-o); refusing to overwrite an input") !=
              std::string::npos);
        CHECK(test::slurp(st) == kCurve);
    }
}

TEST_CASE("-o naming the input under another name is refused (64) with both names, before anything is written") {
    test::TempDir dir;
    std::string in = dir.write("c.pts", kCurve);
    std::string other = dir.path() + "/./c.pts";
    REQUIRE(symlink(in.c_str(), dir.file("link.pts").c_str()) == 0);
    for (const std::string& target : {other, dir.file("link.pts")}) {
        CAPTURE(target);
        auto r = run({"convert", in, "-o", target});
        CHECK(r.status == 64);
        CHECK(r.err == "splice: " + target + ": refusing to overwrite the input file " + in + " (the same file)\n");
        CHECK(test::slurp(in) == kCurve);
    }
    CHECK(test::TempDir::list_of(dir.path()).size() == 2);  // no temporary left
}

TEST_CASE("--depfile naming an included file, or a symlink to one, is refused (64), nothing written") {
    test::TempDir dir;
    std::string st = dir.write("st.pts", kCurve);
    std::string m = dir.write("m.pts", "include st.pts\n");
    REQUIRE(symlink(st.c_str(), dir.file("st.d").c_str()) == 0);
    for (const std::string& dep : {st, dir.file("st.d")}) {
        CAPTURE(dep);
        for (const char* cmd : {"convert", "render"}) {
            CAPTURE(cmd);
            std::string out = dir.file(std::string("out/o.") + (std::string(cmd) == "render" ? "png" : "svg"));
            auto r = run({cmd, m, "-o", out, "--depfile", dep});
            CHECK(r.status == 64);
            CHECK(test::one_line_error(r));
            CHECK(r.err.find("include \"st.pts\": is " + dep + ", which this run writes; refusing to overwrite an input") !=
                  std::string::npos);
            CHECK(test::slurp(st) == kCurve);
            CHECK_FALSE(exists(out));
        }
    }
    // The depfile naming the input itself.
    auto self = run({"convert", m, "-o", dir.file("o.svg"), "--depfile", m});
    CHECK(self.status == 64);
    CHECK(self.err == "splice: --depfile " + m + ": refusing to overwrite the input file\n");
    CHECK(test::slurp(m) == "include st.pts\n");
}

TEST_CASE("in a batch, --depfile naming one of the batch's outputs is refused (64) before any work") {
    test::TempDir dir;
    std::string a = dir.write("a.pts", kCurve), b = dir.write("b.pts", kCurve);
    // The output does not exist yet: the same file by its resolved path.
    for (const std::string& dep : {dir.file("out/a.png"), dir.path() + "/out/../out/a.png"}) {
        CAPTURE(dep);
        auto r = run({"render", a, b, "-o", dir.file("out/"), "--depfile", dep});
        CHECK(r.status == 64);
        CHECK(r.err == "splice: --depfile " + dep + " names " + dir.file("out/a.png") +
                           ", an output of this batch (-o " + dir.file("out/") + "); give the rules a file of their own\n");
        CHECK(test::TempDir::list_of(dir.file("out")).empty());
    }
    // It existing from an earlier run: the same file by device and inode.
    REQUIRE(run({"render", a, b, "-o", dir.file("out/")}).status == 0);
    const std::string before = test::slurp(dir.file("out/b.png"));
    auto again = run({"render", a, b, "-o", dir.file("out/"), "--depfile", dir.file("out/b.png")});
    CHECK(again.status == 64);
    CHECK(test::slurp(dir.file("out/b.png")) == before);
}

// ---- a failed depfile leaves no output make would believe --------------------------------

TEST_CASE("a depfile that cannot be written leaves no new output (73, 74), its temporaries removed") {
    test::TempDir dir;
    std::string a = dir.write("a.pts", kCurve), b = dir.write("b.pts", kCurve);
    REQUIRE(mkdir(dir.file("isdir.d").c_str(), 0755) == 0);
    dir.write("plainfile", "x");
    struct Case {
        std::string depfile;
        int status;
    };
    std::vector<Case> cases{{dir.file("isdir.d"), 73}, {dir.file("plainfile/sub.d"), 73}, {"/dev/full", 74}};
    if (geteuid() != 0) {  // root writes into a read-only folder
        REQUIRE(mkdir(dir.file("ro").c_str(), 0555) == 0);
        cases.push_back({dir.file("ro/o.d"), 73});
    }
    for (const auto& c : cases) {
        CAPTURE(c.depfile);
        for (const char* cmd : {"convert", "render"}) {
            CAPTURE(cmd);
            std::string out = dir.file(std::string("out/o.") + (std::string(cmd) == "render" ? "png" : "svg"));
            auto r = run({cmd, a, "-o", out, "--depfile", c.depfile});
            CHECK(r.status == c.status);
            CHECK(test::one_line_error(r));
            CHECK_FALSE(exists(out));
        }
        // A batch into a folder: none of its outputs.
        auto batch = run({"render", a, b, "-o", dir.file("many/"), "--depfile", c.depfile});
        CHECK(batch.status == c.status);
        CHECK(test::TempDir::list_of(dir.file("many")).empty());
        CHECK(test::TempDir::list_of(dir.file("out")).empty());
    }
    // An earlier output stays as it was (make still sees its old time).
    REQUIRE(run({"convert", a, "-o", dir.file("out/o.svg")}).status == 0);
    const std::string old = test::slurp(dir.file("out/o.svg"));
    auto full = run({"convert", a, "--precision", "2", "-o", dir.file("out/o.svg"), "--depfile", "/dev/full"});
    CHECK(full.status == 74);
    CHECK(test::slurp(dir.file("out/o.svg")) == old);
    CHECK(test::TempDir::list_of(dir.file("out")) == std::vector<std::string>{"o.svg"});
}

TEST_CASE("a name make cannot express is refused (64) before anything is written") {
    test::TempDir dir;
    std::string a = dir.write("a.pts", kCurve);
    for (const std::string& out : {dir.file("out/o\n.svg"), dir.file("out/size=2.svg"), dir.file("out/a;b.svg")}) {
        CAPTURE(out);
        auto r = run({"convert", a, "-o", out, "--depfile", dir.file("d/o.d")});
        CHECK(r.status == 64);
        CHECK(test::one_line_error(r));
        CHECK(r.err.find("a make rule cannot name") != std::string::npos);
        CHECK_FALSE(exists(out));
        CHECK_FALSE(exists(dir.file("d/o.d")));
    }
    // An included file with such a name: found while reading, still nothing in place.
    dir.write("x=1.pts", "stroke red\n");
    std::string m = dir.write("m.pts", std::string("include x=1.pts\n") + kCurve);
    auto inc = run({"convert", m, "-o", dir.file("out/m.svg"), "--depfile", dir.file("d/m.d")});
    CHECK(inc.status == 64);
    CHECK_FALSE(exists(dir.file("out/m.svg")));
    CHECK_FALSE(exists(dir.file("d/m.d")));
    CHECK(test::TempDir::list_of(dir.file("out")).empty());
}

TEST_CASE("make reads the depfile's names back: blanks, '#', ':', '$', wildcards, backslashes") {
    if (test::sh("make --version > /dev/null 2>&1") != 0) {
        FAIL("GNU make is needed to read the depfile back");
        return;
    }
    test::TempDir dir;
    // ('#' starts a .pts comment, so the output's name carries that one.)
    const std::vector<std::string> odd{"my fig.pts", "a:b.pts", "$HOME.pts", "st*r?.pts", "[x].pts",
                                       "tail\\", "back\\ slash.pts", "100%.pts"};
    std::string includes;
    for (const auto& n : odd) {
        dir.write(n, "stroke red\n");
        includes += "include " + n + "\n";
    }
    dir.write("stXrX.pts", "");  // what the wildcard would match if make expanded it
    std::string m = dir.write("m.pts", includes + kCurve);
    auto r = run({"convert", "m.pts", "-o", "out/fig #1:2%.svg", "--depfile", "out/fig.d"}, "", dir.path());
    REQUIRE(r.status == 0);
    // Times that make can compare: every prerequisite two hours old, the target one.
    dir.write("recipe.mk", "%::\n\t@:\n");  // a recipe for every target, so that -q can say "out of date"
    for (const auto& n : odd) REQUIRE(test::sh("touch -d '-2 hours' " + q(dir.file(n))) == 0);
    REQUIRE(test::sh("touch -d '-2 hours' " + q(m)) == 0);
    REQUIRE(test::sh("touch -d '-1 hour' " + q(dir.file("out/fig #1:2%.svg"))) == 0);
    std::string make = "cd " + q(dir.path()) + " && env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -q -f out/fig.d -f recipe.mk " + q("out/fig #1:2%.svg") +
                       " > /dev/null 2>&1";
    // Up to date: every name read as the file it is (a misread one would be a
    // missing file, and out of date) …
    CHECK(WEXITSTATUS(test::sh(make)) == 0);
    // … and out of date once any one of them is newer.
    for (const auto& n : odd) {
        CAPTURE(n);
        REQUIRE(test::sh("touch " + q(dir.file(n))) == 0);
        CHECK(WEXITSTATUS(test::sh(make)) == 1);
        REQUIRE(test::sh("touch -d '-2 hours' " + q(dir.file(n))) == 0);
    }
    // A deleted include: its empty rule (read as its name) keeps make from failing (2).
    REQUIRE(std::remove(dir.file("my fig.pts").c_str()) == 0);
    std::string plain = "cd " + q(dir.path()) + " && env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -q -f out/fig.d " + q("out/fig #1:2%.svg") + " > /dev/null 2>&1";
    CHECK(WEXITSTATUS(test::sh(plain)) != 2);
}

// ---- a signal never leaves a temporary ----------------------------------------------------

TEST_CASE("SIGTERM right after the temporary is created (before it could be registered) leaves nothing") {
    test::TempDir dir;
    std::string a = dir.write("a.pts", kCurve);
    REQUIRE(mkdir(dir.file("out").c_str(), 0755) == 0);
    std::string marker = dir.file("marker");
    // The preloaded mkstemp raises the signal as soon as the temporary exists.
    std::string env = "SPLICE_TEST_SIGNAL_AFTER_MKSTEMP=15:/.x.png. SPLICE_TEST_SIGNAL_MARKER=" + q(marker) +
                      " LD_PRELOAD=" + q(SPLICE_SIGNAL_SHIM) + " ASAN_OPTIONS=verify_asan_link_order=0";
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"render", a, "-o", dir.file("out/x.png")},
          std::vector<std::string>{"render", a, "-o", dir.file("out/x.png"), "--depfile", dir.file("x.d")},
          std::vector<std::string>{"convert", a, "-o", dir.file("out/x.png.svg")}}) {
        CAPTURE(args.back());
        std::remove(marker.c_str());
        int status = shell_run(env, args, dir.file("stdout"), dir.file("stderr"));
        CHECK(status == 128 + 15);                                  // died of the signal …
        CHECK(test::slurp(marker).find("/.x.png.") != std::string::npos);  // … sent in the window …
        CHECK(test::TempDir::list_of(dir.file("out")).empty());     // … and left nothing
        CHECK_FALSE(exists(dir.file("x.d")));
    }
}

// ---- every output gets its folder ----------------------------------------------------------

TEST_CASE("-o into a missing folder makes it, for every command") {
    test::TempDir dir;
    std::string a = dir.write("a.pts", kCurve);
    struct Case {
        std::vector<std::string> args;
        std::string out;
    };
    std::vector<Case> cases{{{"convert", a}, "new/sub/a.svg"},
                            {{"render", a}, "new2/a.png"},
                            {{"fit", a, "--tolerance", "0.1"}, "new3/deep/f.svg"},
                            {{"offset", a, "--distance", "0.1", "--tolerance", "0.01"}, "new4/o.svg"},
                            {{"info", a}, "new5/i.txt"},
                            {{"sample", a}, "new6/s.txt"},
                            {{"flatten", a, "--flatness", "0.1"}, "new7/f.txt"}};
    for (auto& c : cases) {
        CAPTURE(c.out);
        c.args.push_back("-o");
        c.args.push_back(dir.file(c.out));
        auto r = run(c.args);
        CHECK(r.status == 0);
        CHECK(r.err.empty());
        CHECK(exists(dir.file(c.out)));
    }
    // A folder that cannot be made: 73, one line naming it.
    dir.write("file", "x");
    auto bad = run({"convert", a, "-o", dir.file("file/sub/a.svg")});
    CHECK(bad.status == 73);
    CHECK(bad.err == "splice: " + dir.file("file") + ": cannot create directory: Not a directory\n");
}

// ---- standard output full -------------------------------------------------------------------

TEST_CASE("a full standard output is 74 for every command: results, verdicts, JSON, --help, --version") {
    test::TempDir dir;
    std::string a = dir.write("a.pts", kCurve);
    std::string png = dir.file("a.png");
    REQUIRE(run({"render", a, "-o", png, "--width", "20"}).status == 0);
    std::string g = dir.file("g");
    REQUIRE(mkdir(g.c_str(), 0755) == 0);
    std::ofstream(g + "/c.pts") << kCurve;
    std::ofstream(g + "/MANIFEST") << "curve c.pts render --width 20\n";
    REQUIRE(run({"render", g + "/c.pts", "--width", "20", "-o", g + "/curve.png"}).status == 0);
    const std::vector<std::vector<std::string>> commands{
        {"convert", a},
        {"compare", png, png},
        {"compare", png, png, "--json"},
        {"golden", "check", g + "/MANIFEST", "--out", dir.file("gout")},
        {"golden", "check", g + "/MANIFEST", "--out", dir.file("gout"), "--json"},
        {"--help"},
        {"render", "--help"},
        {"--version"},
        {"info", a},
    };
    for (const auto& args : commands) {
        CAPTURE(args);
        int status = shell_run("", args, "/dev/full", dir.file("err"));
        CHECK(status == 74);
        std::string err = test::slurp(dir.file("err"));
        // The last line says so (golden --json puts its words on stderr before it).
        std::size_t last = err.rfind('\n', err.size() >= 2 ? err.size() - 2 : 0);
        std::string line = err.substr(last == std::string::npos ? 0 : last + 1);
        CHECK(line.rfind("splice: <stdout>: write error", 0) == 0);
        // The same to a working stdout: 0.
        CHECK(shell_run("", args, "/dev/null", dir.file("err")) == 0);
    }
}

// ---- the smaller ones ------------------------------------------------------------------------

namespace {

// Deflate bits, least significant first (RFC 1951 3.1.1).
struct Bits {
    std::string bytes;
    std::uint32_t acc = 0;
    int n = 0;
    void put(std::uint32_t v, int count) {  // v's low `count` bits, in order
        acc |= v << n;
        n += count;
        while (n >= 8) {
            bytes += static_cast<char>(acc & 0xff);
            acc >>= 8;
            n -= 8;
        }
    }
    void huffman(std::uint32_t code, int len) {  // a Huffman code, most significant bit first
        for (int i = len - 1; i >= 0; --i) put((code >> i) & 1, 1);
    }
    void flush() {
        if (n > 0) bytes += static_cast<char>(acc & 0xff);
        acc = 0, n = 0;
    }
};

std::string be32(std::uint32_t v) {
    return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

std::uint32_t crc32(const std::string& s) {
    std::uint32_t c = 0xffffffffu;
    for (unsigned char b : s) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1)));
    }
    return ~c;
}

std::string chunk(const std::string& type, const std::string& data) {
    return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}

// A 1x1 RGB PNG whose one IDAT inflates to `copies` × 258 zero bytes beyond
// its 4-byte scanline: a zlib stream of one fixed-Huffman block, a literal 0
// then length-258 distance-1 copies (13 bits each), so a gigabyte of image
// data takes 6.5 MB and is written in well under a second.
std::string png_with_excess(std::uint64_t copies) {
    Bits b;
    b.put(1, 1);                  // BFINAL
    b.put(1, 2);                  // BTYPE 01: fixed Huffman codes
    b.huffman(0x30, 8);           // literal 0 (codes 0-143: 00110000 + value)
    for (int i = 0; i < 3; ++i) b.huffman(0x30, 8);  // the pixel's three bytes
    for (std::uint64_t i = 0; i < copies; ++i) {
        b.huffman(0xc5, 8);  // length 258: code 285 (280-287: 11000000 + 5)
        b.huffman(0, 5);     // distance 1: code 0
    }
    b.huffman(0, 7);  // end of block (256)
    b.flush();
    const std::uint64_t total = 4 + 258 * copies;  // all zero: Adler-32's a stays 1, b = total + 1 ... mod 65521
    std::uint32_t adler_b = static_cast<std::uint32_t>(total % 65521);
    std::string z = std::string("\x78\x01", 2) + b.bytes + be32((adler_b << 16) | 1u);
    std::string ihdr = be32(1) + be32(1) + std::string("\x08\x02\x00\x00\x00", 5);
    return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", z) + chunk("IEND", "");
}

}  // namespace

TEST_CASE("a PNG whose IDAT holds a gigabyte of image data too many is refused at once, as libpng's error") {
    test::TempDir dir;
    const std::uint64_t copies = (std::uint64_t{1} << 30) / 258 + 1;  // just over 1 GiB beyond the image
    std::string big = dir.write("big.png", png_with_excess(copies));
    std::string ok = dir.write("ok.png", png_with_excess(0));
    REQUIRE(test::slurp(big).size() < (8u << 20));
    // The same stream without the excess is a good 1x1 black PNG.
    auto same = run({"compare", ok, ok});
    REQUIRE(same.status == 0);
    for (const std::vector<std::string>& args : {std::vector<std::string>{"compare", big, ok},
                                                 std::vector<std::string>{"compare", ok, big}}) {
        CAPTURE(args);
        auto r = run(args, "", "", 60);
        CHECK(r.status == 65);
        CHECK(test::one_line_error(r));
        CHECK(r.err.find(big + ": invalid PNG: too much image data") != std::string::npos);
    }
}

TEST_CASE("option ranges are written as people write them: no 309-digit bound") {
    auto r = run({"offset", "--distance", "1", "--tolerance", "0.01", "--outline", "--miter-limit", "nan"}, kCurve);
    CHECK(r.status == 64);
    CHECK(r.err.find("expected a number ≥ 1, found nan") != std::string::npos);
    CHECK(r.err.size() < 200);
    auto help = run({"offset", "--help"});
    CHECK(help.status == 0);
    CHECK(help.out.find("0000000000") == std::string::npos);
    // A bounded range keeps its two ends.
    auto t = run({"compare", "a.png", "b.png", "--threshold", "2"});
    CHECK(t.status == 64);
    CHECK(t.err.find("expected a number from 0 to 1, found 2") != std::string::npos);
}

TEST_CASE("compare - - is a usage error (64): standard input can be read once") {
    auto r = run({"compare", "-", "-"}, "not a png");
    CHECK(r.status == 64);
    CHECK(r.err == "splice: standard input (-) is named for both images; it can be read only once: name a file for one\n");
}
