// `splice convert` end to end through the real binary: stdin/stdout, every
// option, exit statuses, one-line errors, atomic output and the input kept.
#include <doctest/doctest.h>

#include <csignal>
#include <sys/stat.h>
#include <thread>

#include "support.hpp"

using test::run;

namespace {
const std::string kCurve = "0 0\n10 20\n30 10\n40 30\n";

bool one_line_error(const std::string& err) {
    return err.rfind("splice: ", 0) == 0 && err.find('\n') == err.size() - 1;
}
}  // namespace

TEST_CASE("stdin to stdout, with and without '-'") {
    auto a = run({"convert", "--to", "path"}, kCurve);
    CHECK(a.status == 0);
    CHECK(a.err.empty());
    CHECK(a.out.rfind("M0 0 C", 0) == 0);
    auto b = run({"convert", "-", "-o", "-", "--to", "path"}, kCurve);
    CHECK(b.out == a.out);
}

TEST_CASE("svg by default, a document with one path") {
    auto r = run({"convert"}, kCurve);
    CHECK(r.status == 0);
    CHECK(r.out.rfind("<?xml", 0) == 0);
    CHECK(r.out.find("<path d=\"M0 0 C") != std::string::npos);
    CHECK(r.out.find("</svg>\n") == r.out.size() - 7);
}

TEST_CASE("--to from the output's extension; explicit --to wins") {
    test::TempDir dir;
    std::string in = dir.write("c.pts", kCurve);
    CHECK(run({"convert", in, "-o", dir.file("c.json")}).status == 0);
    CHECK(test::slurp(dir.file("c.json")).rfind("{\"schema\": \"splice.curves/1\", \"curves\": [", 0) == 0);
    CHECK(run({"convert", in, "-o", dir.file("c.bezier")}).status == 0);
    CHECK(test::slurp(dir.file("c.bezier")).rfind("0 0 ", 0) == 0);
    CHECK(run({"convert", in, "-o", dir.file("c.svg")}).status == 0);
    CHECK(test::slurp(dir.file("c.svg")).rfind("<?xml", 0) == 0);
    CHECK(run({"convert", in, "-o", dir.file("c.out"), "--to", "path"}).status == 0);
    CHECK(test::slurp(dir.file("c.out")).rfind("M0 0", 0) == 0);
    CHECK(run({"convert", in, "-o", dir.file("c.unknown")}).status == 0);
    CHECK(test::slurp(dir.file("c.unknown")).rfind("<?xml", 0) == 0);
}

TEST_CASE("basis, tension, closed, open, ends, precision, margin options") {
    auto bs = run({"convert", "--to", "bezier", "--basis", "bspline"}, kCurve);
    CHECK(bs.status == 0);
    CHECK(std::count(bs.out.begin(), bs.out.end(), '\n') == 5);  // 4 points, ends repeated twice: 5 segments
    auto upper = run({"convert", "--to", "bezier", "--basis", "BSPLINE"}, kCurve);
    CHECK(upper.out == bs.out);
    auto closed = run({"convert", "--to", "path", "--closed"}, kCurve);
    CHECK(closed.out.find(" Z\n") != std::string::npos);
    auto open = run({"convert", "--to", "path", "--open"}, "closed\n" + kCurve);
    CHECK(open.out.find('Z') == std::string::npos);
    auto free = run({"convert", "--to", "bezier", "--ends", "free"}, kCurve);
    CHECK(std::count(free.out.begin(), free.out.end(), '\n') == 1);
    auto t0 = run({"convert", "--to", "bezier", "--ends", "free", "--tension", "0"}, kCurve);
    CHECK(t0.out == "10 20 10 20 30 10 30 10\n");
    auto p3 = run({"convert", "--to", "bezier", "--ends", "free", "--precision", "3"}, kCurve);
    CHECK(p3.out == "10 20 15 21.7 25 8.33 30 10\n");
    auto m = run({"convert", "--margin", "0"}, kCurve);
    CHECK(m.out.find("viewBox=\"0 0 40 30\"") != std::string::npos);
}

TEST_CASE("--help teaches with examples; --version") {
    auto h = run({"convert", "--help"});
    CHECK(h.status == 0);
    CHECK(h.out.find("Examples:") != std::string::npos);
    CHECK(h.out.find("catmull-rom") != std::string::npos);
    auto top = run({"--help"});
    CHECK(top.status == 0);
    CHECK(top.out.find("convert") != std::string::npos);
    auto v = run({"--version"});
    CHECK(v.status == 0);
    CHECK(v.out.find("splice") != std::string::npos);
}

TEST_CASE("usage errors are exit 64 with one line") {
    for (auto args : std::vector<std::vector<std::string>>{
             {"convert", "--to", "png"}, {"convert", "--bogus"}, {"convert", "--precision", "0"},
             {"convert", "--basis", "nurbz"}, {"frobnicate"}, {}, {"convert", "--closed", "--open"},
             {"convert", "--tension", "abc"}}) {
        auto r = run(args, kCurve);
        CAPTURE(args.size() ? args.back() : std::string("(none)"));
        CHECK(r.status == 64);
        CHECK(r.out.empty());
        CHECK(r.err.rfind("splice: ", 0) == 0);
    }
}

TEST_CASE("bad data is exit 65, names file, line and column, writes nothing") {
    auto r = run({"convert"}, "0 0\n1 2x\n");
    CHECK(r.status == 65);
    CHECK(r.out.empty());
    CHECK(r.err == "splice: <stdin>:2:3: expected a number, found \"2x\"\n");
    test::TempDir dir;
    std::string in = dir.write("bad.pts", "basis catmull-rom\n0 0\n1.2.3 4\n");
    auto f = run({"convert", in, "-o", dir.file("out.svg")});
    CHECK(f.status == 65);
    CHECK(f.err == "splice: " + in + ":3:1: expected a number, found \"1.2.3\"\n");
    CHECK(dir.list() == std::vector<std::string>{"bad.pts"});  // no output, no temporary
}

TEST_CASE("a failed run leaves an existing output untouched") {
    test::TempDir dir;
    std::string in = dir.write("bad.pts", "0 0\nnan 1\n");
    std::string out = dir.write("keep.svg", "precious");
    auto r = run({"convert", in, "-o", out});
    CHECK(r.status == 65);
    CHECK(test::slurp(out) == "precious");
    CHECK(dir.list().size() == 2);
}

TEST_CASE("missing input 66, uncreatable output 73, output naming the input 64, a missing folder made") {
    auto r = run({"convert", "/nonexistent/x.pts"});
    CHECK(r.status == 66);
    CHECK(r.err == "splice: /nonexistent/x.pts: cannot open: No such file or directory\n");
    test::TempDir dir;
    std::string in = dir.write("c.pts", kCurve);
    auto made = run({"convert", in, "-o", dir.file("no/such/dir/x.svg")});
    CHECK(made.status == 0);
    CHECK(test::slurp(dir.file("no/such/dir/x.svg")).find("<svg") != std::string::npos);
    dir.write("file", "");
    auto o = run({"convert", in, "-o", dir.file("file/x.svg")});  // its folder is a file
    CHECK(o.status == 73);
    CHECK(one_line_error(o.err));
    auto same = run({"convert", in, "-o", in});
    CHECK(same.status == 64);
    CHECK(same.err == "splice: " + in + ": refusing to overwrite the input file\n");
    CHECK(test::slurp(in) == kCurve);
    auto d = run({"convert", dir.path()});
    CHECK(d.status == 66);
}

TEST_CASE("output mode honours the umask") {
    test::TempDir dir;
    std::string in = dir.write("c.pts", kCurve);
    mode_t old = umask(027);
    auto r = run({"convert", in, "-o", dir.file("m.svg")});
    umask(old);
    CHECK(r.status == 0);
    struct stat st {};
    REQUIRE(stat(dir.file("m.svg").c_str(), &st) == 0);
    CHECK((st.st_mode & 0777) == 0640);
}

TEST_CASE("SIGTERM mid-run removes the temporary and leaves no output") {
    test::TempDir dir;
    std::string out = dir.file("o.svg");
    int in_pipe[2];
    REQUIRE(pipe(in_pipe) == 0);
    pid_t pid = fork();
    if (pid == 0) {
        dup2(in_pipe[0], 0);
        close(in_pipe[1]);
        execl(SPLICE_BINARY, SPLICE_BINARY, "convert", "-", "-o", out.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    close(in_pipe[0]);
    std::string some = "0 0\n1 1\n2 0\n";
    REQUIRE(write(in_pipe[1], some.data(), some.size()) == static_cast<ssize_t>(some.size()));
    // Wait until the temporary exists (the output is open), then stop the run.
    for (int i = 0; i < 500 && dir.list().empty(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    CHECK(dir.list().size() == 1);
    kill(pid, SIGTERM);
    int st = 0;
    waitpid(pid, &st, 0);
    close(in_pipe[1]);
    CHECK(WIFSIGNALED(st));
    CHECK(dir.list().empty());
}

TEST_CASE("the bundled demo converts") {
    test::TempDir dir;
    auto r = run({"convert", std::string(SPLICE_SOURCE_DIR) + "/examples/demo.pts", "-o", dir.file("demo.svg")});
    CHECK(r.status == 0);
    std::string svg = test::slurp(dir.file("demo.svg"));
    CHECK(std::count(svg.begin(), svg.end(), 'C') == 11);  // 12 points, ends repeated: 11 segments
}

TEST_CASE("streams a long input; stdout past the hold buffer still completes") {
    std::string pts;
    for (int i = 0; i < 200000; ++i) pts += std::to_string(i) + " " + std::to_string(i % 7) + "\n";
    auto r = run({"convert", "--to", "bezier"}, pts);
    CHECK(r.status == 0);
    CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 199999);
}

TEST_CASE("-o naming a device or FIFO writes to it directly and never replaces it") {
    auto r = run({"convert", "-o", "/dev/null"}, kCurve);
    CHECK(r.status == 0);
    struct stat st {};
    REQUIRE(stat("/dev/null", &st) == 0);
    CHECK(S_ISCHR(st.st_mode));
    auto s = run({"convert", "--to", "path", "-o", "/dev/stdout"}, kCurve);
    CHECK(s.status == 0);
    CHECK(s.out.rfind("M0 0 C", 0) == 0);
}

TEST_CASE("-o through a symbolic link replaces the file it names, keeps the link") {
    test::TempDir dir;
    std::string real = dir.write("real.svg", "old");
    std::string link = dir.file("link.svg");
    REQUIRE(symlink(real.c_str(), link.c_str()) == 0);
    auto r = run({"convert", "-o", link}, kCurve);
    CHECK(r.status == 0);
    struct stat st {};
    REQUIRE(lstat(link.c_str(), &st) == 0);
    CHECK(S_ISLNK(st.st_mode));
    CHECK(test::slurp(real).rfind("<?xml", 0) == 0);
}

TEST_CASE("curve names that are not valid UTF-8 still give valid SVG and JSON") {
    auto svg = run({"convert"}, "curve caf\xe9 \xed\xa0\x80 \xc0\xaf\n0 0\n1 1\n");
    CHECK(svg.status == 0);
    CHECK(svg.out.find("id=\"caf\xEF\xBF\xBD \xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD \xEF\xBF\xBD\xEF\xBF\xBD\"") !=
          std::string::npos);
    auto json = run({"convert", "--to", "json"}, "curve caf\xe9\n0 0\n1 1\n");
    CHECK(json.out.find("\"name\": \"caf\xEF\xBF\xBD\"") != std::string::npos);
    auto ok = run({"convert", "--to", "json"}, "curve café ünï 日本\n0 0\n1 1\n");
    CHECK(ok.out.find("\"name\": \"café ünï 日本\"") != std::string::npos);
}

TEST_CASE("curves spanning more than the double range are an overflow error, never inf in a frame") {
    auto r = run({"convert", "--circle", "0,0,1e308"});
    CHECK(r.status == 65);
    CHECK(r.out.empty());
    CHECK(r.err == "splice: <stdout>: arithmetic overflow: the curves span more than the double range, so no SVG "
                   "frame (viewBox) can hold them\n");
    auto path = run({"convert", "--circle", "0,0,1e308", "--to", "path"});
    CHECK(path.status == 0);  // path data has no frame: the coordinates themselves are finite
    CHECK(path.out.find("inf") == std::string::npos);
}

TEST_CASE("output extensions are matched without regard to case, as input extensions are") {
    test::TempDir dir;
    std::string in = dir.write("c.pts", "0 0\n10 20\n30 10\n40 30\n");
    auto r = test::run({"convert", in, "-o", dir.file("UP.JSON")});
    CHECK(r.status == 0);
    CHECK(test::slurp(dir.file("UP.JSON")).rfind("{", 0) == 0);
    CHECK(test::run({"convert", in, "-o", dir.file("Curve.Path")}).status == 0);
    CHECK(test::slurp(dir.file("Curve.Path")).rfind("M0 0", 0) == 0);
}
