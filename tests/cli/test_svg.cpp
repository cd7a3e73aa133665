// splice convert on SVG input, end to end through the real binary.
#include <doctest/doctest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <regex>
#include <string>

#include "support.hpp"

namespace {

const std::string kDoc =
    "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\">\n"
    "  <!-- a comment -->\n"
    "  <g id=\"grp\" transform=\"translate(10 0)\" style=\"fill:green\">\n"
    "    <rect id=\"r1\" x=\"0\" y=\"0\" width=\"10\" height=\"10\" class=\"k\"/>\n"
    "    <circle id=\"c1\" cx=\"50\" cy=\"50\" r=\"5\" fill=\"red\"/>\n"
    "    <text x=\"1\" y=\"2\">a &amp; b</text>\n"
    "  </g>\n"
    "  <path id=\"p\" d=\"m0 0 h10 v10 z m20 0 a5 5 0 0 1 10 0 q5 5 10 0 t10 0 s5 5 10 0\"/>\n"
    "</svg>\n";

// Every d attribute in an SVG text uses only absolute M, L, C, Z.
bool only_mlcz(const std::string& svg) {
    std::regex d(" d=\"([^\"]*)\"");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), d); it != std::sregex_iterator(); ++it) {
        std::string v = (*it)[1];
        for (char c : v)
            if (std::isalpha(static_cast<unsigned char>(c)) && c != 'M' && c != 'L' && c != 'C' && c != 'Z' && c != 'e')
                return false;
    }
    return true;
}

}  // namespace

TEST_CASE("svg → svg: structure, ids and styles kept; shapes become M/L/C/Z paths; transforms applied") {
    test::TempDir dir;
    std::string in = dir.write("in.svg", kDoc), out = dir.file("out.svg");
    auto r = test::run({"convert", in, "-o", out});
    CHECK(r.status == 0);
    CHECK(r.err.empty());
    std::string s = test::slurp(out);
    CHECK(s.find("<g id=\"grp\" style=\"fill:green\">") != std::string::npos);  // transform baked away
    CHECK(s.find("<path id=\"r1\" class=\"k\" d=\"M10 0 L20 0 L20 10 L10 10 Z\"/>") != std::string::npos);
    CHECK(s.find("<path id=\"c1\" fill=\"red\" d=\"M65 50 C") != std::string::npos);
    CHECK(s.find("<!-- a comment -->") != std::string::npos);
    CHECK(s.find("<text x=\"1\" y=\"2\" transform=\"matrix(1 0 0 1 10 0)\">a &amp; b</text>") != std::string::npos);
    CHECK(s.find("<rect") == std::string::npos);
    CHECK(s.find("<circle") == std::string::npos);
    CHECK(only_mlcz(s));
    CHECK(s.find("d=\"M0 0 L10 0 L10 10 Z M20 0 C") != std::string::npos);
}

TEST_CASE("--keep-transforms keeps the attributes and local coordinates") {
    test::TempDir dir;
    std::string in = dir.write("in.svg", kDoc), out = dir.file("out.svg");
    auto r = test::run({"convert", "--keep-transforms", in, "-o", out});
    CHECK(r.status == 0);
    std::string s = test::slurp(out);
    CHECK(s.find("<g id=\"grp\" transform=\"translate(10 0)\" style=\"fill:green\">") != std::string::npos);
    CHECK(s.find("d=\"M0 0 L10 0 L10 10 L0 10 Z\"") != std::string::npos);
}

TEST_CASE("SVG on stdin is sniffed; --to path|bezier|json emit geometry only") {
    auto p = test::run({"convert", "--to", "path"}, kDoc);
    CHECK(p.status == 0);
    CHECK(p.out.rfind("M10 0 L20 0 L20 10 L10 10 L10 0 Z\n", 0) == 0);
    // The multi-subpath path: both subpaths, the first closed.
    CHECK(p.out.find("M0 0 L10 0 L10 10 L0 0 Z M20 0 C") != std::string::npos);
    auto j = test::run({"convert", "--to", "json", "-"}, kDoc);
    CHECK(j.status == 0);
    CHECK(j.out.find("\"name\": \"r1\"") != std::string::npos);
    CHECK(j.out.find("\"name\": \"p\"") != std::string::npos);
    auto b = test::run({"convert", "--to", "bezier"}, kDoc);
    CHECK(b.status == 0);
    CHECK(b.out.rfind("10 0 ", 0) == 0);
}

TEST_CASE("warnings on stderr, --strict makes them errors with no output") {
    test::TempDir dir;
    std::string in = dir.write("bad.svg", "<svg xmlns='http://www.w3.org/2000/svg'>\n<path d='M0 0 L5 5 X'/>\n</svg>");
    std::string out = dir.file("out.svg");
    auto r = test::run({"convert", in, "-o", out});
    CHECK(r.status == 0);
    CHECK(r.err == "splice: " + in + ":2:11: warning: path data: expected a path command or a number, found \"X\"; "
                   "the path is drawn up to there\n");
    CHECK(test::slurp(out).find("d=\"M0 0 L5 5\"") != std::string::npos);
    std::string out2 = dir.file("strict.svg");
    auto s = test::run({"convert", "--strict", in, "-o", out2});
    CHECK(s.status == 65);
    CHECK(s.err == "splice: " + in + ":2:11: path data: expected a path command or a number, found \"X\"; "
                   "the path is drawn up to there\n");
    CHECK(!std::ifstream(out2).good());
    auto x = test::run({"convert", "--to", "path"}, "<svg><path d='M0 0'></svg>");
    CHECK(x.status == 65);
    CHECK(x.err.rfind("splice: <stdin>:1:", 0) == 0);
    CHECK(x.out.empty());
}

TEST_CASE("--basis on SVG input turns polyline points into that spline") {
    std::string svg = "<svg xmlns='http://www.w3.org/2000/svg'><polyline points='0 0 10 10 20 0 30 10'/></svg>";
    auto r = test::run({"convert", "--basis", "catmull-rom", "--to", "path"}, svg);
    CHECK(r.status == 0);
    CHECK(r.out.rfind("M0 0 C", 0) == 0);
    CHECK(r.out.find(" L") == std::string::npos);
    auto plain = test::run({"convert", "--to", "path"}, svg);
    CHECK(plain.out == "M0 0 L10 10 L20 0 L30 10\n");
}

TEST_CASE("a 100 MB d attribute converts in bounded time and memory") {
    test::TempDir dir;
    std::string path = dir.file("big.svg");
    {
        std::ofstream f(path, std::ios::binary);
        f << "<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\"M0 0";
        std::string chunk;
        for (int i = 0; i < 1000; ++i) chunk += " l1.25-2.5 c1 2 3 4 5 6 q1 1 2 0";
        std::size_t n = 0;
        while (n < 100u << 20) {
            f << chunk;
            n += chunk.size();
        }
        f << "\"/></svg>\n";
    }
    for (std::string to : {"path", "svg"}) {
        std::string out = dir.file("out." + to);
        pid_t pid = fork();
        if (pid == 0) {
            if (std::FILE* null = std::fopen("/dev/null", "w")) dup2(fileno(null), 2);
            // Past the default 64 MiB input limit, so it is raised here.
            execl(SPLICE_BINARY, SPLICE_BINARY, "convert", path.c_str(), "--to", to.c_str(), "-o", out.c_str(),
                  "--max-input-size", "200000000", (char*)nullptr);
            _exit(127);
        }
        int st = 0;
        rusage ru{};
        wait4(pid, &st, 0, &ru);
        REQUIRE(WIFEXITED(st));
        CHECK(WEXITSTATUS(st) == 0);
        // Linear memory: the input once plus small buffers (no per-segment storage of the whole path).
        long max_mib = ru.ru_maxrss / 1024;
        MESSAGE("--to " << to << ": peak RSS " << max_mib << " MiB for a 100 MiB d attribute");
        CHECK(max_mib < 200);
        std::ifstream o(out, std::ios::binary | std::ios::ate);
        CHECK(o.tellg() > (100 << 20));
        std::remove(out.c_str());
    }
}

TEST_CASE("splice convert does not load librsvg or GLib") {
    std::FILE* p = popen(("ldd '" + std::string(SPLICE_BINARY) + "' 2>&1").c_str(), "r");
    REQUIRE(p);
    std::string out;
    char buf[4096];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
    CHECK(out.find("libc.so") != std::string::npos);  // the check sees the real dependency list (pugixml and libstdc++ are linked in)
    CHECK(out.find("librsvg") == std::string::npos);
    CHECK(out.find("libglib") == std::string::npos);
    CHECK(out.find("libgobject") == std::string::npos);
}

TEST_CASE("a <style> sheet selecting shapes by element name is copied, with a warning") {
    std::string svg = "<svg xmlns='http://www.w3.org/2000/svg'>\n<style>.k, #circle, path { fill: red }\n"
                      "rect { fill: blue }</style><rect width='1' height='1'/></svg>";
    auto r = test::run({"convert"}, svg);
    CHECK(r.status == 0);
    CHECK(r.err == "splice: <stdin>:2:1: warning: CSS selector \"rect\" in <style> no longer matches: the shapes are "
                   "written as <path>\n");
    CHECK(r.out.find("rect { fill: blue }</style>") != std::string::npos);
    auto quiet = test::run({"convert"}, "<svg xmlns='http://www.w3.org/2000/svg'><style>.rect, #circle, path "
                                        "{ fill: red }</style></svg>");
    CHECK(quiet.err.empty());
}

TEST_CASE("--tolerance splits arcs further; the default is 90° pieces") {
    std::string svg = "<svg xmlns='http://www.w3.org/2000/svg'><path d='M0 0 A100 100 0 0 1 200 0'/></svg>";
    auto count = [](const std::string& s) { return std::count(s.begin(), s.end(), 'C'); };
    auto plain = test::run({"convert", "--to", "path"}, svg);
    auto fine = test::run({"convert", "--to", "path", "--tolerance", "0.001"}, svg);
    CHECK(plain.status == 0);
    CHECK(fine.status == 0);
    CHECK(count(plain.out) == 2);  // 180° in two quarter pieces: error 2.7e-4 · 100 = 0.027
    CHECK(count(fine.out) == 4);   // 45° pieces: 0.027 / 64 ≈ 4.3e-4 ≤ 0.001
    // In output units: under scale(10) the same tolerance needs finer pieces.
    std::string scaled = "<svg xmlns='http://www.w3.org/2000/svg'><path transform='scale(10)' "
                         "d='M0 0 A100 100 0 0 1 200 0'/></svg>";
    auto s = test::run({"convert", "--to", "path", "--tolerance", "0.001"}, scaled);
    CHECK(count(s.out) == 8);
}
