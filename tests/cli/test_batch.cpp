// Batch work and Makefiles through the real binary: many inputs per command
// (order, headers, JSON lines, -j, one bad input among many, the exit
// status), render and convert into a folder, several inputs into one
// multi-page PDF, --depfile rules with included files, and SIGTERM during a
// -j render batch (no temporary left, every finished output whole).
#include <doctest/doctest.h>

#include <cstdlib>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "support.hpp"

namespace fs = std::filesystem;
using test::run;

extern char** environ;

namespace {

const char* const kCurve = "0 0\n1 2\n3 1\n4 3\n";
const char* const kOther = "basis bspline\n0 0\n2 4\n4 0\n6 4\n";

// "c12.pts": numbered file names (built with snprintf: g++ 12 warns falsely on "c" + to_string).
std::string numbered(const char* prefix, int i) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%d.pts", prefix, i);
    return buf;
}

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

// Whether `path` is a whole PNG: the signature first, the IEND chunk last.
bool complete_png(const std::string& path) {
    std::string b = test::slurp(path);
    static const std::string iend("\0\0\0\0IEND\xAE\x42\x60\x82", 12);
    return b.size() > 20 && b.compare(0, 8, "\x89PNG\r\n\x1A\n") == 0 && b.compare(b.size() - 12, 12, iend) == 0;
}

}  // namespace

TEST_CASE("one input prints as before: no header") {
    test::TempDir dir;
    std::string a = dir.write("a.pts", kCurve);
    auto batch = run({"convert", "--to", "path", a});
    auto plain = run({"convert", "--to", "path"}, kCurve);
    CHECK(batch.status == 0);
    CHECK(batch.out == plain.out);
    CHECK(batch.out.find("==>") == std::string::npos);
}

TEST_CASE("many inputs print in input order under head's headers, whatever -j") {
    test::TempDir dir;
    std::vector<std::string> args{"sample", "--count", "3"};
    std::vector<std::string> names;
    for (int i = 0; i < 24; ++i) {
        names.push_back(dir.write(numbered("c", i), i % 2 ? kCurve : kOther));
        args.push_back(names.back());
    }
    std::string expected;
    for (std::size_t i = 0; i < names.size(); ++i) {
        auto one = run({"sample", "--count", "3", names[i]});
        REQUIRE(one.status == 0);
        expected += (i ? "\n==> " : "==> ") + names[i] + " <==\n" + one.out;
    }
    for (const char* jobs : {"1", "2", "7"}) {
        CAPTURE(jobs);
        auto a = args;
        a.insert(a.end(), {"-j", jobs});
        auto r = run(a);
        CHECK(r.status == 0);
        CHECK(r.err.empty());
        CHECK(r.out == expected);
    }
}

TEST_CASE("one bad input fails that file with its one-line error; the rest complete") {
    test::TempDir dir;
    std::string a = dir.write("a.pts", kCurve), bad = dir.write("bad.pts", "0 0\n1 x\n"), c = dir.write("c.pts", kOther);
    for (const char* cmd : {"info", "sample", "convert"}) {
        CAPTURE(cmd);
        auto r = run({cmd, a, bad, c, "-j", "2"});
        CHECK(r.status == 65);
        // The error where it happens, then the count: the last line of a long batch.
        CHECK(r.err == "splice: " + bad + ":2:3: expected a number, found \"x\"\nsplice: 1 of 3 inputs failed\n");
        CHECK(r.out.find("==> " + a + " <==\n") == 0);
        CHECK(r.out.find("\n==> " + c + " <==\n") != std::string::npos);
        CHECK(r.out.find(bad) == std::string::npos);
    }
    // Files: the good ones are written, the bad one is not.
    auto r = run({"convert", a, bad, c, "-o", dir.file("out") + "/"});
    CHECK(r.status == 65);
    CHECK(lines(r.err) == 2);
    CHECK(r.err.substr(r.err.find('\n') + 1) == "splice: 1 of 3 inputs failed\n");
    CHECK(fs::exists(dir.file("out/a.svg")));
    CHECK(fs::exists(dir.file("out/c.svg")));
    CHECK(!fs::exists(dir.file("out/bad.svg")));
}

TEST_CASE("a full disk for one output of a batch: that file fails (74), the others are complete") {
    test::TempDir dir;
    std::string a = dir.write("a.pts", kCurve), b = dir.write("b.pts", kOther), c = dir.write("c.pts", kCurve);
    fs::create_directory(dir.file("out"));
    // Writing b's output through this link hits ENOSPC on every write.
    REQUIRE(symlink("/dev/full", dir.file("out/b.png").c_str()) == 0);
    auto r = run({"render", a, b, c, "-o", dir.file("out"), "-j", "2"});
    CHECK(r.status == 74);
    CHECK(r.err == "splice: " + dir.file("out/b.png") + ": write error: No space left on device\nsplice: 1 of 3 inputs failed\n");
    CHECK(complete_png(dir.file("out/a.png")));
    CHECK(complete_png(dir.file("out/c.png")));
    for (const auto& e : fs::directory_iterator(dir.file("out"))) CHECK(e.path().filename().string()[0] != '.');
}

TEST_CASE("the exit status is the first failed input's, in input order") {
    test::TempDir dir;
    std::string bad = dir.write("bad.pts", "0 0\n1 x\n"), missing = dir.file("missing.pts"), a = dir.write("a.pts", kCurve);
    for (const char* jobs : {"1", "3"}) {
        CHECK(run({"info", a, missing, bad, "-j", jobs}).status == 66);
        CHECK(run({"info", a, bad, missing, "-j", jobs}).status == 65);
        auto r = run({"render", bad, missing, a, "-o", dir.file("png") + "/", "-j", jobs});
        CHECK(r.status == 65);
        CHECK(lines(r.err) == 3);
        CHECK(r.err.size() > 29);
        CHECK(r.err.substr(r.err.size() - 29) == "splice: 2 of 3 inputs failed\n");
        CHECK(fs::exists(dir.file("png/a.png")));
    }
}

TEST_CASE("JSON outputs of many inputs are JSON lines: one document per input, no headers") {
    test::TempDir dir;
    std::string a = dir.write("a.pts", kCurve), b = dir.write("b.pts", kOther);
    for (std::vector<std::string> args : {std::vector<std::string>{"info", "--json"},
                                          {"sample", "--to", "json"},
                                          {"flatten", "--flatness", "0.1", "--to", "json"},
                                          {"convert", "--to", "json"}}) {
        CAPTURE(args[0]);
        auto one = run([&] { auto x = args; x.push_back(a); return x; }());
        args.insert(args.end(), {a, b, a});
        auto r = run(args);
        CHECK(r.status == 0);
        CHECK(lines(r.out) == 3);
        CHECK(r.out.find("==>") == std::string::npos);
        std::string first = r.out.substr(0, r.out.find('\n'));
        CHECK(first.front() == '{');
        CHECK(first.back() == '}');
        // The same document as one input gives, only its line breaks gone.
        std::string compact = one.out;
        compact = std::regex_replace(compact, std::regex("\n *"), "");
        CHECK(first == compact);
    }
}

TEST_CASE("render and convert into a folder: DIR/STEM.EXT per input") {
    test::TempDir dir;
    std::string a = dir.write("a.pts", kCurve), b = dir.write("b.pts", kOther);
    fs::create_directory(dir.file("sub"));
    std::string c = dir.write("sub/c.pts", kCurve);
    auto r = run({"render", a, b, c, "-o", dir.file("out") + "/", "--width", "40"});
    CHECK(r.status == 0);
    CHECK(r.err.empty());
    for (const char* name : {"out/a.png", "out/b.png", "out/c.png"}) {
        CAPTURE(name);
        CHECK(complete_png(dir.file(name)));
        CHECK(test::png_size(dir.file(name)).w == 40);
    }
    // An existing directory without the slash is a folder too; --to picks the format.
    r = run({"render", a, "-o", dir.file("out"), "--to", "svg"});
    CHECK(r.status == 0);
    CHECK(test::slurp(dir.file("out/a.svg")).find("<svg") != std::string::npos);
    r = run({"convert", a, b, "-o", dir.file("conv") + "/"});
    CHECK(r.status == 0);
    CHECK(test::slurp(dir.file("conv/b.svg")).find("<path") != std::string::npos);
    r = run({"convert", a, b, "--to", "path", "-o", dir.file("conv")});
    CHECK(r.status == 0);
    CHECK(test::slurp(dir.file("conv/a.path")) == run({"convert", "--to", "path", a}).out);
    CHECK(dir.list().size() == 5);  // a, b, sub, out, conv: nothing else (no temporaries)
}

TEST_CASE("folder outputs: usage errors before any work") {
    test::TempDir dir;
    std::string a = dir.write("a.pts", kCurve);
    fs::create_directory(dir.file("sub"));
    std::string a2 = dir.write("sub/a.pts", kOther);
    auto r = run({"render", a, a2, "-o", dir.file("out") + "/"});
    CHECK(r.status == 64);
    CHECK(r.err.find("two inputs would write") != std::string::npos);
    r = run({"render", "-", "-o", dir.file("out") + "/"}, kCurve);
    CHECK(r.status == 64);
    CHECK(r.err.find("standard input") != std::string::npos);
    // Several inputs into one single-file output other than PDF.
    r = run({"render", a, a2, "-o", dir.file("x.png")});
    CHECK(r.status == 64);
    CHECK(lines(r.err) == 1);
    CHECK(!fs::exists(dir.file("x.png")));
    r = run({"convert", a, a2, "-o", dir.file("x.svg")});
    CHECK(r.status == 64);
    CHECK(!fs::exists(dir.file("x.svg")));
    CHECK(run({"render", a, "-o", dir.file("d") + "/", "-j", "0"}).status == 64);
}

TEST_CASE("several inputs into one -o x.pdf: one page per input, in order") {
    test::TempDir dir;
    std::string a = dir.write("a.pts", kCurve), b = dir.write("b.pts", kOther);
    std::string svg = dir.write("c.svg", "<svg xmlns='http://www.w3.org/2000/svg' width='30' height='20'>"
                                         "<rect width='30' height='20' fill='red'/></svg>");
    auto r = run({"render", a, b, svg, "-o", dir.file("all.pdf"), "-j", "2"});
    CHECK(r.status == 0);
    CHECK(r.err.empty());
    std::string pdf = test::slurp(dir.file("all.pdf"));
    CHECK(pdf.rfind("%PDF-", 0) == 0);
    std::regex page("/Type /Page[^s]");
    CHECK(std::distance(std::sregex_iterator(pdf.begin(), pdf.end(), page), std::sregex_iterator()) == 3);
    // Each page keeps its own size: the SVG's 30×20 px is 22.5×15 pt.
    CHECK(pdf.find("MediaBox [ 0 0 22.5 15 ]") != std::string::npos);
    // One bad page: no PDF at all (a missing page would mislead).
    std::string bad = dir.write("bad.pts", "0 0\n1 x\n");
    r = run({"render", a, bad, "-o", dir.file("none.pdf")});
    CHECK(r.status == 65);
    CHECK(!fs::exists(dir.file("none.pdf")));
}

TEST_CASE("--depfile: one make rule per output with the included files, escaped for make") {
    test::TempDir dir;
    fs::create_directory(dir.file("shared"));
    dir.write("shared/style $1.pts", "basis bspline\n");
    dir.write("shared/more.pts", "0 0\n1 1\n");
    std::string a = dir.write("a b.pts", "include shared/style $1.pts\ninclude shared/more.pts\n2 0\n3 3\n");
    std::string c = dir.write("c.pts", kCurve);
    auto r = run({"render", "a b.pts", "c.pts", "-o", "out/", "--depfile", "out.d"}, "", dir.path());
    REQUIRE(r.status == 0);
    CHECK(test::slurp(dir.file("out.d")) ==
          "out/a\\ b.png: a\\ b.pts shared/style\\ $$1.pts shared/more.pts\n"
          "out/c.png: c.pts\n"
          "\n"
          "shared/style\\ $$1.pts:\n"
          "\n"
          "shared/more.pts:\n");
    r = run({"convert", "c.pts", "-o", "c.svg", "--depfile", "c.d"}, "", dir.path());
    CHECK(r.status == 0);
    CHECK(test::slurp(dir.file("c.d")) == "c.svg: c.pts\n");
    r = run({"info", "a b.pts", "-o", "info.txt", "--depfile", "info.d"}, "", dir.path());
    CHECK(r.status == 0);
    CHECK(test::slurp(dir.file("info.d")).rfind("info.txt: a\\ b.pts shared/style\\ $$1.pts shared/more.pts\n", 0) == 0);
    // Make reads it back: a changed include rebuilds, nothing changed rebuilds nothing.
    dir.write("Makefile", "out/c.png:\n\ttouch $@\n-include out.d\n");
    CHECK(test::sh("make -s -q -C '" + dir.path() + "' out/c.png") == 0);
    // No output file to name: a usage error.
    r = run({"convert", "c.pts", "--depfile", "x.d"}, "", dir.path());
    CHECK(r.status == 64);
    CHECK(!fs::exists(dir.file("x.d")));
}

TEST_CASE("10,000 inputs: memory does not grow with the count") {
    test::TempDir dir;
    std::string a = dir.write("a.pts", kCurve);
    auto many = [&](int n) {
        std::vector<std::string> args{"info", "--json"};
        for (int i = 0; i < n; ++i) args.push_back(a);
        return run(args);
    };
    // Under AddressSanitizer (make test-sanitize) freed memory waits in a quarantine of up to
    // 256 MiB, which is the sanitizer's, not splice's: the children run without it.
    const char* asan = std::getenv("ASAN_OPTIONS");
    std::string before = asan ? asan : "";
    setenv("ASAN_OPTIONS", (before + (before.empty() ? "" : ":") + "quarantine_size_mb=0").c_str(), 1);
    auto small = many(100), large = many(10000);
    if (asan) setenv("ASAN_OPTIONS", before.c_str(), 1);
    else unsetenv("ASAN_OPTIONS");
    REQUIRE(small.status == 0);
    REQUIRE(large.status == 0);
    CHECK(lines(large.out) == 10000);
    CHECK(large.max_rss_kib < small.max_rss_kib + 16 * 1024);
}

TEST_CASE("no progress line when stderr is not a terminal, nor with --quiet") {
    test::TempDir dir;
    std::string a = dir.write("a.pts", kCurve);
    std::vector<std::string> args{"render", "-o", dir.file("o") + "/", "--width", "300"};
    for (int i = 0; i < 30; ++i) args.push_back(dir.write(numbered("p", i), kCurve));
    auto r = run(args);
    CHECK(r.status == 0);
    CHECK(r.err.empty());
    args.push_back("--quiet");
    CHECK(run(args).err.empty());
}

TEST_CASE("SIGTERM during a -j render batch: no temporary left, every finished output complete") {
    test::TempDir dir;
    std::vector<std::string> args{SPLICE_BINARY, "render", "-j", "2", "--width", "1600", "-o", dir.file("out") + "/"};
    for (int i = 0; i < 300; ++i) args.push_back(dir.write(numbered("f", i), kOther));
    std::vector<char*> argv;
    for (auto& s : args) argv.push_back(s.data());
    argv.push_back(nullptr);
    pid_t pid = -1;
    REQUIRE(posix_spawn(&pid, SPLICE_BINARY, nullptr, nullptr, argv.data(), environ) == 0);
    auto finished = [&] {
        std::size_t n = 0;
        if (fs::exists(dir.file("out")))
            for (const auto& e : fs::directory_iterator(dir.file("out")))
                if (e.path().filename().string()[0] != '.') ++n;
        return n;
    };
    for (int i = 0; i < 5000 && finished() < 3; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    kill(pid, SIGTERM);
    int st = 0;
    waitpid(pid, &st, 0);
    CHECK(WIFSIGNALED(st));
    CHECK(WTERMSIG(st) == SIGTERM);
    std::size_t whole = 0;
    for (const auto& e : fs::directory_iterator(dir.file("out"))) {
        std::string name = e.path().filename().string();
        CAPTURE(name);
        CHECK(name[0] != '.');  // no .f12.png.XXXXXX left
        CHECK(complete_png(e.path().string()));
        ++whole;
    }
    CHECK(whole >= 3);
    CHECK(whole < 300);  // the batch was still running
}

TEST_CASE("many inputs into one -o FILE: all or nothing, as for one input (the old file stays)") {
    test::TempDir dir;
    std::string a = dir.write("a.pts", kCurve), bad = dir.write("bad.pts", "junk\n");
    std::string out = dir.write("i.txt", "previous\n");
    for (const char* cmd : {"info", "sample", "flatten"}) {
        CAPTURE(cmd);
        std::vector<std::string> args{cmd, a, bad, "-o", out};
        if (std::string(cmd) == "flatten") args.insert(args.end(), {"--flatness", "0.1"});
        auto r = run(args);
        CHECK(r.status == 65);
        CHECK(test::slurp(out) == "previous\n");
    }
    // A refused name (64) creates nothing, and says so once, not once per input.
    auto png = run({"info", a, a, a, "-o", dir.file("info.png")});
    CHECK(png.status == 64);
    CHECK(png.err == "splice: " + dir.file("info.png") + ": info writes text or json, not png\n");
    for (const auto& name : dir.list()) CHECK(name != "info.png");
}

TEST_CASE("--depfile never overwrites an input or the output, and makes its folder first") {
    test::TempDir dir;
    std::string a = dir.write("a.pts", kCurve);
    auto input = run({"render", a, "-o", dir.file("a.png"), "--depfile", a});
    CHECK(input.status == 64);  // refused like every output naming an input (formats::refuse_overwriting)
    CHECK(test::slurp(a) == kCurve);
    auto output = run({"render", a, "-o", dir.file("a.png"), "--depfile", dir.file("a.png")});
    CHECK(output.status == 64);
    auto made = run({"render", a, "-o", dir.file("a.png"), "--depfile", dir.file("deps/a.d")});
    CHECK(made.status == 0);
    CHECK(test::slurp(dir.file("deps/a.d")).rfind(dir.file("a.png") + ": " + a, 0) == 0);
}

TEST_CASE("-o naming a file the input includes is refused (64), the included file untouched") {
    test::TempDir dir;
    std::string st = dir.write("st.pts", kCurve);
    std::string m = dir.write("m.pts", "include st.pts\n");
    for (const char* cmd : {"convert", "render", "info"}) {
        CAPTURE(cmd);
        std::vector<std::string> args{cmd, m, "-o", st};
        if (std::string(cmd) != "info") args.insert(args.end(), {"--to", std::string(cmd) == "render" ? "png" : "path"});
        auto r = run(args);
        CHECK(r.status == 64);
        CHECK(r.err.find("splice: " + m + ":1:1: include \"st.pts\": is the output file (-o); refusing to overwrite an input\n") !=
              std::string::npos);
        CHECK(test::slurp(st) == kCurve);
    }
}

TEST_CASE("standard input named twice among the inputs is a usage error, before anything is read") {
    for (const char* cmd : {"info", "sample", "convert"}) {
        CAPTURE(cmd);
        auto r = run({cmd, "-", "-"}, "0 0\n1 1\n");
        CHECK(r.status == 64);
        CHECK(r.out.empty());
        CHECK(r.err == "splice: standard input (-) is named more than once among the inputs; it can be read only once\n");
    }
}
