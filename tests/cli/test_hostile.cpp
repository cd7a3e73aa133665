// Hostile input through the real binary: every file in tests/hostile/pts/,
// random bytes, and generated large inputs. For each, the promises: no crash
// or hang, exit 0 or 65, one "splice: " line on failure and nothing written,
// no NaN or infinity in any output, memory that does not grow with the input.
#include <doctest/doctest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "support.hpp"

namespace fs = std::filesystem;
using test::run;

namespace {

void check_promises(const test::Run& r, const std::string& out_path, const std::string& label) {
    CAPTURE(label);
    CAPTURE(r.err);
    CHECK(!r.signaled);
    CHECK((r.status == 0 || r.status == 65));
    CHECK(r.err.find("terminate called") == std::string::npos);
    if (r.status == 0) {
        CHECK(r.err.empty());
        std::string out = test::slurp(out_path);
        CHECK(out.find("nan") == std::string::npos);
        CHECK(out.find("inf") == std::string::npos);
    } else {
        CHECK(r.err.rfind("splice: ", 0) == 0);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        CHECK(r.err.size() < 400);
        CHECK(!fs::exists(out_path));
    }
}

}  // namespace

TEST_CASE("every hostile .pts file keeps the promises, in every output format") {
    fs::path dir = fs::path(SPLICE_SOURCE_DIR) / "tests/hostile/pts";
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        ++files;
        for (const char* to : {"svg", "path", "bezier", "json"}) {
            test::TempDir tmp;
            std::string out = tmp.file("out");
            auto r = run({"convert", e.path().string(), "--to", to, "-o", out}, "", "", 30);
            check_promises(r, out, e.path().filename().string() + " --to " + to);
            if (r.status != 0) CHECK(tmp.list().empty());  // no temporary left behind
        }
    }
    CHECK(files >= 20);
}

TEST_CASE("every hostile .pts file keeps the promises through the analysis commands too") {
    // Found by a random probe: curves spanning 300 decades made the arc-length
    // quadrature recurse as a tree (sample --by arclength hung).
    fs::path dir = fs::path(SPLICE_SOURCE_DIR) / "tests/hostile/pts";
    for (const auto& e : fs::directory_iterator(dir)) {
        for (std::vector<std::string> args : {std::vector<std::string>{"sample", "--count", "7", "--by", "arclength",
                                                                       "--columns", "x,y,u,s,dx,dy,k"},
                                              {"info", "--json"},
                                              {"flatten", "--flatness", "0.5"}}) {
            args.push_back(e.path().string());
            auto r = run(args, "", "", 30);
            CAPTURE(e.path().filename().string());
            CAPTURE(args[0]);
            CAPTURE(r.err);
            CHECK(!r.signaled);
            // flatten refuses a tolerance too fine for the curves' size as a usage error (64).
            CHECK((r.status == 0 || r.status == 65 || (r.status == 64 && args[0] == "flatten")));
            CHECK(r.out.find("nan") == std::string::npos);
            // Messages never print a computed inf or nan (quoting the offending token is fine).
            bool quotes_token = r.err.find("found \"") != std::string::npos;
            CHECK((quotes_token || r.err.find("inf") == std::string::npos));
            CHECK((quotes_token || r.err.find("nan") == std::string::npos));
            if (r.status != 0) CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        }
    }
}

TEST_CASE("expected outcomes of some hostile files") {
    fs::path dir = fs::path(SPLICE_SOURCE_DIR) / "tests/hostile/pts";
    auto status_of = [&](const char* name) { return run({"convert", (dir / name).string(), "--to", "path"}, "", "", 30); };
    CHECK(status_of("odd-but-valid.pts").status == 0);
    CHECK(status_of("bom-crlf-no-newline.pts").status == 0);
    CHECK(status_of("long-comment.pts").status == 0);
    CHECK(status_of("duplicates.pts").status == 0);
    CHECK(status_of("subnormals.pts").status == 0);
    CHECK(status_of("nan.pts").err.find("expected a finite number, found \"nan\"") != std::string::npos);
    CHECK(status_of("hex-float.pts").err.find(":1:1: expected a number, found \"0x1p3\"") != std::string::npos);
    CHECK(status_of("huge-tension.pts").err.find("overflow") != std::string::npos);
    CHECK(status_of("huge-coordinates.pts").status == 0);  // ±1e308: every control point is representable
    CHECK(status_of("long-number.pts").err.find("number out of range") != std::string::npos);
    CHECK(status_of("degree-overflow.pts").err.find("expected an integer") != std::string::npos);
}

TEST_CASE("random bytes on stdin never crash or hang") {
    for (int i = 0; i < 150; ++i) {
        std::string bytes;
        int n = static_cast<int>(test::uniform(0, 400));
        // Mostly characters of the format, some arbitrary bytes.
        const std::string alphabet = "0123456789.-+eE ,\t\n\r#abcdefghijklmnopqrstuvwxyz";
        for (int k = 0; k < n; ++k) {
            if (test::uniform(0, 1) < 0.9) bytes += alphabet[static_cast<size_t>(test::uniform(0, alphabet.size() - 0.01))];
            else bytes += static_cast<char>(static_cast<int>(test::uniform(0, 255.99)));
        }
        auto r = run({"convert", "--to", "bezier"}, bytes, "", 30);
        CAPTURE(i);
        CHECK(!r.signaled);
        CHECK((r.status == 0 || r.status == 65));
        if (r.status != 0) {
            CHECK(r.out.empty());
            CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        }
        CHECK(r.out.find("nan") == std::string::npos);
    }
}

TEST_CASE("memory does not grow with a streamed input") {
    auto points = [](int n) {
        std::string s;
        s.reserve(static_cast<size_t>(n) * 16);
        for (int i = 0; i < n; ++i) s += std::to_string(i % 1000) + "." + std::to_string(i % 7) + " " + std::to_string(i % 113) + "\n";
        return s;
    };
    test::TempDir dir;
    std::string small = dir.write("small.pts", points(100000));
    std::string large = dir.write("large.pts", points(2000000));
    auto a = run({"convert", small, "--to", "path", "-o", dir.file("a.path")}, "", "", 60);
    auto b = run({"convert", large, "--to", "path", "-o", dir.file("b.path")}, "", "", 60);
    CHECK(a.status == 0);
    CHECK(b.status == 0);
    MESSAGE("peak RSS: 1e5 points " << a.max_rss_kib << " KiB, 2e6 points " << b.max_rss_kib << " KiB");
    CHECK(b.max_rss_kib < a.max_rss_kib + 4096);  // 20× the input, at most 4 MiB more
}

TEST_CASE("a line longer than the 64 MiB limit is refused with a message") {
    std::string huge = "0 0\n# " + std::string((64u << 20) + 10, 'x') + "\n1 1\n";
    auto r = run({"convert", "--to", "path"}, huge, "", 60);
    CHECK(r.status == 65);
    CHECK(r.err == "splice: <stdin>:2:1: line longer than 64 MiB\n");
    CHECK(r.out.empty());
}

// ---- include: every refusal is a located error, never a hang ----

namespace {

// Runs convert and the analysis commands on `file` (from `cwd`): the same one
// line from each, exit 65, nothing on stdout.
std::string include_error(const std::string& file, const std::string& cwd = "", const std::string& stdin_text = "",
                          const std::vector<std::string>& more = {}) {
    std::string first;
    for (std::vector<std::string> args : {std::vector<std::string>{"convert", "--to", "path"}, {"info"}, {"sample"}}) {
        args.insert(args.end(), more.begin(), more.end());
        args.push_back(file);
        auto r = run(args, stdin_text, cwd, 30);
        CAPTURE(args[0]);
        CAPTURE(r.err);
        CHECK(!r.signaled);
        CHECK(r.status == 65);
        CHECK(r.out.empty());
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        if (first.empty()) first = r.err;
        CHECK(r.err == first);
    }
    return first;
}

}  // namespace

TEST_CASE("include: the hostile files are refused at the include line") {
    fs::path dir = fs::path(SPLICE_SOURCE_DIR) / "tests/hostile/pts";
    auto at = [&](const std::string& name, const std::string& where, const std::vector<std::string>& more = {}) {
        std::string path = (dir / name).string();
        std::string err = include_error(path, "", "", more);
        CAPTURE(name);
        CHECK(err.rfind("splice: " + path + ":" + where + ": include", 0) == 0);
        return err;
    };
    CHECK(at("include-missing.pts", "2:1").find("\"no-such-file.pts\": cannot open: No such file") != std::string::npos);
    CHECK(at("include-self.pts", "3:3").find("include cycle") != std::string::npos);
    CHECK(at("include-directory.pts", "1:1").find("is a directory") != std::string::npos);
    // A device is refused even in an allowed folder (outside one, the policy refuses it first).
    CHECK(at("include-device.pts", "1:1", {"--include-path", "/dev"}).find("not a regular file") != std::string::npos);
    CHECK(at("include-device.pts", "1:1").find("outside the folders") != std::string::npos);
    // The include policy: nothing outside the input's folder and the working
    // directory, nothing under /proc, no NUL byte, no invalid UTF-8; no byte
    // of the other file in the message.
    for (const char* name : {"include-absolute.pts", "include-escape.pts"}) {
        std::string err = at(name, std::string(name) == "include-absolute.pts" ? "1:1" : "2:1");
        CHECK(err.find("outside the folders splice may read for it (the input's folder and the working directory); "
                       "allow its folder with --include-path DIR") != std::string::npos);
        CHECK(err.find("root:") == std::string::npos);
    }
    CHECK(at("include-proc.pts", "1:1", {"--include-path", "/"}).find("refused: under /proc or /sys") != std::string::npos);
    CHECK(at("include-proc.pts", "1:1").find("PATH=") == std::string::npos);
    CHECK(at("include-nul.pts", "1:1") == "splice: " + (dir / "include-nul.pts").string() +
                                               ":1:1: include \"nul-bytes.pts\": holds a NUL byte (at byte 5): not a "
                                               "text file, none of it is read\n");
    CHECK(at("include-invalid-utf8.pts", "1:1").find("not valid UTF-8 (at byte 5: a byte that never occurs in UTF-8)") !=
          std::string::npos);
    // a includes b, whose include of a closes the cycle.
    std::string cycle = include_error((dir / "include-cycle-a.pts").string());
    CHECK(cycle.rfind("splice: " + (dir / "include-cycle-b.pts").string() + ":2:1: include \"include-cycle-a.pts\": include cycle", 0) == 0);
    CHECK(cycle.find("(included from " + (dir / "include-cycle-a.pts").string() + ":1)") != std::string::npos);
    // An error inside an included file is located there, and says where it was included.
    std::string inner = include_error((dir / "include-bad-outer.pts").string());
    CHECK(inner.rfind("splice: " + (dir / "include-bad-inner.pts").string() + ":3:3: ", 0) == 0);
    CHECK(inner.find("(included from " + (dir / "include-bad-outer.pts").string() + ":2)") != std::string::npos);
}

TEST_CASE("include: FIFOs, symbolic link loops and deep chains are refused, never a hang") {
    test::TempDir tmp;
    std::string fifo = tmp.file("pipe.pts");
    REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);  // opening it would block until a writer came
    tmp.write("fifo.pts", "include pipe.pts\n0 0\n1 1\n");
    CHECK(include_error(tmp.file("fifo.pts")) ==
          "splice: " + tmp.file("fifo.pts") + ":1:1: include \"pipe.pts\": not a regular file (a device, FIFO or socket)\n");

    REQUIRE(symlink("loop-b.pts", tmp.file("loop-a.pts").c_str()) == 0);
    REQUIRE(symlink("loop-a.pts", tmp.file("loop-b.pts").c_str()) == 0);
    tmp.write("loop.pts", "0 0\ninclude loop-a.pts\n1 1\n");
    CHECK(include_error(tmp.file("loop.pts")) ==
          "splice: " + tmp.file("loop.pts") + ":2:1: include \"loop-a.pts\": symbolic link loop\n");

    // A chain of distinct files deeper than 16: refused at the 17th include.
    auto d = [](int i) {
        std::string name = "d";
        name += std::to_string(i);
        name += ".pts";
        return name;
    };
    for (int i = 0; i < 20; ++i) tmp.write(d(i), "include " + d(i + 1) + "\n");
    tmp.write("d20.pts", "0 0\n1 1\n");
    std::string deep = include_error(tmp.file("d0.pts"));
    CHECK(deep.rfind("splice: " + tmp.file("d16.pts") + ":1:1: include nested deeper than 16 files", 0) == 0);
    // 16 levels are fine.
    CHECK(run({"convert", "--to", "path", tmp.file("d4.pts")}).status == 0);

    // The same file included twice, not nested, is no cycle.
    tmp.write("twice.pts", "include d20.pts\ncurve second\ninclude d20.pts\n");
    CHECK(run({"convert", "--to", "path", tmp.file("twice.pts")}).status == 0);
}

TEST_CASE("include from standard input is relative to the current directory") {
    test::TempDir tmp;
    fs::create_directory(tmp.file("sub"));
    tmp.write("sub/points.pts", "0 0\n1 2\n3 1\n4 3\n");
    auto r = run({"convert", "--to", "path", "-"}, "basis bspline\ninclude sub/points.pts\n", tmp.path());
    CHECK(r.status == 0);
    CHECK(r.out == run({"convert", "--to", "path", "--basis", "bspline", tmp.file("sub/points.pts")}).out);
    std::string err = include_error("-", tmp.path(), "include points.pts\n");
    CHECK(err == "splice: <stdin>:1:1: include \"points.pts\": cannot open: No such file or directory\n");
}

TEST_CASE("include is refused when the reader options forbid it (the pts fuzz target's setting)") {
    test::TempDir tmp;
    std::string inner = tmp.write("inner.pts", "0 0\n1 1\n");
    std::string text = "include " + inner + "\n";
    splice::formats::PtsOptions no_files;
    no_files.includes = false;
    splice::formats::LineReader in("fuzz.pts", text);
    test::Collect c;
    int status = 0;
    std::string message;
    try {
        splice::formats::read_pts(in, {}, c, no_files);
    } catch (const splice::formats::Error& e) {
        status = e.exit_code();
        message = e.what();
    }
    CHECK(status == 65);
    CHECK(message == "fuzz.pts:1:1: include is not allowed here");
    // Allowed, the same text reads the file, and the dependency is recorded.
    std::vector<std::string> deps;
    splice::formats::PtsOptions files;
    files.dependencies = &deps;
    files.include_path = {tmp.path()};  // the in-memory input's folder is the working directory, not tmp
    splice::formats::LineReader again("fuzz.pts", text);
    test::Collect d;
    splice::formats::read_pts(again, {}, d, files);
    CHECK(d.curves.size() == 1);
    CHECK(deps == std::vector<std::string>{inner});
}

// ---- include: the policy through the real binary ----

namespace {

// A project: figs/x.pts, common/style.pts beside figs/, outside/secret.pts
// elsewhere, the commands run from `cwd`.
struct Project {
    test::TempDir tmp;
    Project() {
        fs::create_directories(tmp.file("proj/figs"));
        fs::create_directories(tmp.file("proj/common"));
        fs::create_directories(tmp.file("outside"));
        tmp.write("proj/common/style.pts", "stroke red\nstroke-width 2\n");
        tmp.write("outside/secret.pts", "hunter2:SECRET line\n");
        tmp.write("outside/points.pts", "0 0\n1 2\n3 1\n");
    }
    std::string figs() const { return tmp.file("proj/figs"); }
};

}  // namespace

TEST_CASE("include: a figure's ../common/style.pts works run from the project's root, not from elsewhere") {
    Project p;
    p.tmp.write("proj/figs/x.pts", "include ../common/style.pts\n0 0\n1 2\n3 1\n");
    auto ok = run({"convert", "figs/x.pts", "--to", "svg"}, "", p.tmp.file("proj"));
    CHECK(ok.status == 0);
    CHECK(ok.err.empty());
    CHECK(ok.out.find("stroke=\"#ff0000\"") != std::string::npos);
    // From figs/ itself, ../common is outside both allowed folders: the migration is --include-path.
    std::string err = include_error("x.pts", p.figs());
    CHECK(err == "splice: x.pts:1:1: include \"../common/style.pts\": outside the folders splice may read for it (the "
                 "input's folder and the working directory); allow its folder with --include-path DIR\n");
    CHECK(run({"convert", "--include-path", "../common", "x.pts"}, "", p.figs()).status == 0);
}

TEST_CASE("include: absolute paths, ../ and links out of the folder are refused; --include-path allows them on every command") {
    Project p;
    std::string outside = p.tmp.file("outside");
    p.tmp.write("proj/figs/abs.pts", "include " + outside + "/secret.pts\n");
    p.tmp.write("proj/figs/up.pts", "include ../../outside/secret.pts\n");
    REQUIRE(symlink((outside + "/secret.pts").c_str(), p.tmp.file("proj/figs/link.pts").c_str()) == 0);
    p.tmp.write("proj/figs/via-link.pts", "0 0\ninclude link.pts\n");
    REQUIRE(symlink(outside.c_str(), p.tmp.file("proj/figs/dir").c_str()) == 0);
    p.tmp.write("proj/figs/via-dir.pts", "include dir/secret.pts\n");
    for (const char* name : {"abs.pts", "up.pts", "via-link.pts", "via-dir.pts"}) {
        CAPTURE(name);
        std::string err = include_error(p.tmp.file(std::string("proj/figs/") + name), p.figs());
        CHECK(err.find(": include \"") != std::string::npos);
        CHECK(err.find("--include-path DIR") != std::string::npos);
        CHECK(err.find("hunter2") == std::string::npos);
        CHECK(err.find("SECRET") == std::string::npos);
    }
    // Allowed, the same file is read (and its bad line is then quoted, as any input's).
    auto allowed = run({"convert", "--include-path", outside, p.tmp.file("proj/figs/via-link.pts")}, "", p.figs());
    CHECK(allowed.status == 65);
    CHECK(allowed.err.find("link.pts:1:1: unknown directive \"hunter2:SECRET\" (included from") != std::string::npos);
    // Every command that reads .pts takes --include-path.
    p.tmp.write("proj/figs/pts.pts", "include " + outside + "/points.pts\n");
    std::string in = p.tmp.file("proj/figs/pts.pts");
    std::string png = p.tmp.file("o.png");
    for (std::vector<std::string> args :
         {std::vector<std::string>{"convert", in}, {"render", in, "-o", png}, {"info", in}, {"sample", in},
          {"flatten", in, "--flatness", "0.1"}, {"fit", in, "--tolerance", "0.1"}, {"offset", in, "--distance", "0.1", "--tolerance", "0.01"},
          {"distance", in, in}}) {
        CAPTURE(args[0]);
        auto refused = run(args, "", p.figs());
        CHECK(refused.status == 65);
        CHECK(refused.err.find("--include-path DIR") != std::string::npos);
        args.insert(args.begin() + 1, {"--include-path", outside});
        auto r = run(args, "", p.figs());
        CHECK(r.err == "");
        CHECK(r.status == 0);
    }
    // A folder that does not exist is a usage error.
    CHECK(run({"convert", "--include-path", p.tmp.file("none"), in}).status == 64);
}

TEST_CASE("include: an include bomb fails at once at the include that crosses the bound") {
    test::TempDir tmp;
    // Ten includes of a file that includes ten, fifteen levels deep: 10^15 inclusions.
    for (int level = 0; level < 15; ++level) {
        std::string text;
        for (int k = 0; k < 10; ++k) text += "include l" + std::to_string(level + 1) + ".pts\n";
        tmp.write("l" + std::to_string(level) + ".pts", text);
    }
    tmp.write("l15.pts", "0 0\n1 1\n");
    auto r = run({"convert", "--to", "path", tmp.file("l0.pts")}, "", "", 20);
    CHECK(!r.signaled);
    CHECK(r.status == 65);
    CHECK(r.out.empty());
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.find(".pts:") != std::string::npos);
    CHECK(r.err.find(": include \"l") != std::string::npos);
    CHECK(r.err.find("bytes in all (the larger of 64 MiB and 10 times the input; an include bomb?)") != std::string::npos);
}

TEST_CASE("include: a batch allows each input its own folder") {
    Project p;
    fs::create_directories(p.tmp.file("b"));
    p.tmp.write("proj/figs/a.pts", "include style.pts\n0 0\n1 1\n");
    p.tmp.write("proj/figs/style.pts", "stroke blue\n");
    p.tmp.write("b/c.pts", "include style.pts\n0 0\n1 1\n");
    p.tmp.write("b/style.pts", "stroke green\n");
    test::TempDir elsewhere;
    auto r = run({"convert", p.tmp.file("proj/figs/a.pts"), p.tmp.file("b/c.pts"), "-o", elsewhere.path() + "/"}, "",
                 elsewhere.path());
    CHECK(r.err == "");
    CHECK(r.status == 0);
    CHECK(test::slurp(elsewhere.file("c.svg")).find("#008000") != std::string::npos);
}

// ---- SVG: linked images under the same policy ----

TEST_CASE("SVG <image>: a linked file beside the SVG is drawn, as rsvg-convert draws it; others warn") {
    test::TempDir tmp;
    fs::create_directories(tmp.file("svg"));
    fs::create_directories(tmp.file("outside"));
    // The picture to link: a PNG that splice makes.
    tmp.write("dot.pts", "stroke-width 8\n0 0\n10 10\n");
    REQUIRE(run({"render", tmp.file("dot.pts"), "-o", tmp.file("svg/photo.png"), "-w", "16"}).status == 0);
    REQUIRE(fs::copy_file(tmp.file("svg/photo.png"), tmp.file("outside/photo.png")));
    const std::string head = "<svg xmlns='http://www.w3.org/2000/svg' width='32' height='32'>\n";
    tmp.write("svg/linked.svg", head + "<image href='photo.png' width='16' height='16'/>\n</svg>\n");
    tmp.write("svg/none.svg", head + "</svg>\n");
    test::TempDir cwd;  // the SVG's folder allows it, not the working directory
    auto linked = run({"render", tmp.file("svg/linked.svg"), "-o", tmp.file("linked.png")}, "", cwd.path());
    CHECK(linked.err == "");
    CHECK(linked.status == 0);
    REQUIRE(run({"render", tmp.file("svg/none.svg"), "-o", tmp.file("none.png")}).status == 0);
    CHECK(test::slurp(tmp.file("linked.png")) != test::slurp(tmp.file("none.png")));

    tmp.write("svg/out.svg", head + "<image href='../outside/photo.png' width='16' height='16'/>\n"
                                    "<image xlink:href='http://example.com/p.png' xmlns:xlink='http://www.w3.org/1999/xlink'/>\n</svg>\n");
    auto warned = run({"render", tmp.file("svg/out.svg"), "-o", tmp.file("out.png")}, "", cwd.path());
    CHECK(warned.status == 0);
    CHECK(warned.err.find("splice: " + tmp.file("svg/out.svg") + ":2:14: warning: <image> \"../outside/photo.png\": not loaded: "
                          "outside the folders splice may read for it") != std::string::npos);
    CHECK(warned.err.find(":3:20: warning: <image> \"http://example.com/p.png\": not loaded: splice never reads URLs") !=
          std::string::npos);
    CHECK(test::slurp(tmp.file("out.png")) == test::slurp(tmp.file("none.png")));
    // --strict makes it an error, and nothing is written.
    auto strict = run({"render", "--strict", tmp.file("svg/out.svg"), "-o", tmp.file("strict.png")}, "", cwd.path());
    CHECK(strict.status == 65);
    CHECK(strict.err.rfind("splice: " + tmp.file("svg/out.svg") + ":2:14: <image> \"../outside/photo.png\"", 0) == 0);
    CHECK(!fs::exists(tmp.file("strict.png")));
    // --include-path allows the folder: the picture is then the linked one's.
    auto allowed = run({"render", "--include-path", tmp.file("outside"), tmp.file("svg/out.svg"), "-o", tmp.file("allowed.png")},
                       "", cwd.path());
    CHECK(allowed.status == 0);
    CHECK(allowed.err.find("photo.png") == std::string::npos);
    CHECK(test::slurp(tmp.file("allowed.png")) == test::slurp(tmp.file("linked.png")));
    // A missing file and one that is no image: warnings too.
    tmp.write("svg/bad.svg", head + "<image href='gone.png'/>\n<image href='dot.txt'/>\n</svg>\n");
    tmp.write("svg/dot.txt", "not an image\n");
    auto bad = run({"render", tmp.file("svg/bad.svg"), "-o", tmp.file("bad.png")}, "", cwd.path());
    CHECK(bad.status == 0);
    CHECK(bad.err.find(":2:14: warning: <image> \"gone.png\": not loaded: cannot open: No such file or directory") != std::string::npos);
    CHECK(bad.err.find(":3:14: warning: <image> \"dot.txt\": not loaded: not a PNG, JPEG, GIF, WebP or SVG image") != std::string::npos);
}
