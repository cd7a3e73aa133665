// The include policy (formats/include_files.hpp) through the .pts reader,
// over a fake file system: which files an include may read, what is refused
// and how it is worded, the bound on the work of one input, and a link
// swapped in between the check and the open.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include <splice/formats/errors.hpp>
#include <splice/formats/include_files.hpp>
#include <splice/formats/pts_reader.hpp>
#include <splice/formats/svg_images.hpp>

#include "support.hpp"

namespace sf = splice::formats;

namespace {

struct Outcome {
    int status = 0;
    std::string message;
    std::size_t curves = 0;
    std::vector<std::string> deps;
};

// Reads `text` as the file `name` (in memory) with `fs` as the file system.
Outcome read(const sf::FakeFiles& fs, const std::string& name, const std::string& text,
             std::vector<std::string> include_path = {}) {
    Outcome o;
    sf::PtsOptions po;
    po.files = &fs;
    po.include_path = std::move(include_path);
    po.dependencies = &o.deps;
    sf::LineReader in(name, text);
    test::Collect c;
    try {
        sf::read_pts(in, {}, c, po);
    } catch (const sf::Error& e) {
        o.status = e.exit_code();
        o.message = e.what();
    }
    o.curves = c.curves.size();
    return o;
}

sf::FakeFiles project() {
    sf::FakeFiles fs("/work/proj");
    fs.add_file("/work/proj/figs/x.pts", "include ../common/style.pts\n0 0\n1 1\n");
    fs.add_file("/work/proj/common/style.pts", "stroke red\n");
    fs.add_file("/work/proj/figs/points.pts", "0 0\n1 2\n");
    fs.add_file("/etc/secret.txt", "root:hunter2\n");
    fs.add_file("/shared/lib.pts", "0 0\n3 3\n");
    fs.add_file("/proc/self/environ", std::string("TOKEN=x\0PATH=/bin", 17));
    fs.add_dir("/outside");
    return fs;
}

const std::string kOutside = "outside the folders splice may read for it";

}  // namespace

TEST_CASE("an include inside the input's folder or the working directory is read") {
    auto fs = project();
    // Run at the project's root: ../common is outside figs/ but inside the working directory.
    Outcome a = read(fs, "figs/x.pts", "include ../common/style.pts\n0 0\n1 1\n");
    CHECK(a.message == "");
    CHECK(a.curves == 1);
    CHECK(a.deps == std::vector<std::string>{"figs/../common/style.pts"});
    Outcome b = read(fs, "figs/y.pts", "include points.pts\n");
    CHECK(b.status == 0);
    CHECK(b.curves == 1);
}

TEST_CASE("anything else is refused at the include, naming --include-path and quoting nothing of the file") {
    auto fs = project();
    for (std::string target : {"/etc/secret.txt", "../../../etc/secret.txt", "../../etc/secret.txt"}) {
        CAPTURE(target);
        Outcome o = read(fs, "figs/x.pts", "0 0\ninclude " + target + "\n");
        CHECK(o.status == 65);
        CHECK(o.message.rfind("figs/x.pts:2:1: include \"" + target + "\": " + kOutside, 0) == 0);
        CHECK(o.message.find("--include-path") != std::string::npos);
        CHECK(o.message.find("hunter2") == std::string::npos);
        CHECK(o.deps.empty());
    }
    // A missing file outside is refused the same way: nothing tells what exists there.
    Outcome m = read(fs, "figs/x.pts", "include /outside/none.pts\n");
    CHECK(m.message.find(kOutside) != std::string::npos);
    // --include-path allows a folder.
    Outcome allowed = read(fs, "figs/x.pts", "include /shared/lib.pts\n", {"/shared"});
    CHECK(allowed.status == 0);
    CHECK(allowed.curves == 1);
    CHECK(read(fs, "figs/x.pts", "include /shared/lib.pts\n").message.find(kOutside) != std::string::npos);
}

TEST_CASE("links are resolved before the check: a link out of the folder is refused, one into it is read") {
    auto fs = project();
    fs.add_link("/work/proj/figs/evil.pts", "/etc/secret.txt");
    fs.add_link("/work/proj/figs/ok.pts", "../common/style.pts");
    fs.add_link("/work/proj/figs/up", "/etc");
    CHECK(read(fs, "figs/x.pts", "include evil.pts\n").message.find(kOutside) != std::string::npos);
    CHECK(read(fs, "figs/x.pts", "include up/secret.txt\n").message.find(kOutside) != std::string::npos);
    Outcome ok = read(fs, "figs/x.pts", "include ok.pts\n0 0\n1 1\n");
    CHECK(ok.status == 0);
}

TEST_CASE("/proc and /sys are never read, even when allowed") {
    auto fs = project();
    Outcome o = read(fs, "figs/x.pts", "include /proc/self/environ\n", {"/"});
    CHECK(o.message == "figs/x.pts:1:1: include \"/proc/self/environ\": refused: under /proc or /sys (system files are never read)");
    fs.add_file("/sys/kernel/x", "1 2\n");
    CHECK(read(fs, "figs/x.pts", "include /sys/kernel/x\n", {"/"}).message.find("under /proc or /sys") != std::string::npos);
}

TEST_CASE("a file with a NUL byte or invalid UTF-8 is refused before any of it is parsed") {
    auto fs = project();
    fs.add_file("/work/proj/figs/nul.pts", std::string("0 0\nBAD\0SECRET\n", 15));
    fs.add_file("/work/proj/figs/latin1.pts", "0 0\ncaf\xE9 SECRET\n");
    Outcome n = read(fs, "figs/x.pts", "include nul.pts\n");
    CHECK(n.message == "figs/x.pts:1:1: include \"nul.pts\": holds a NUL byte (at byte 8): not a text file, none of it is read");
    Outcome u = read(fs, "figs/x.pts", "include latin1.pts\n");
    CHECK(u.message == "figs/x.pts:1:1: include \"latin1.pts\": not valid UTF-8 (at byte 8: a truncated sequence), none of it is read");
    CHECK(n.curves == 0);
    CHECK(u.curves == 0);
}

TEST_CASE("an error inside an included file quotes no more than the offending token") {
    auto fs = project();
    fs.add_file("/work/proj/figs/bad.pts", "0 0\nfoo=bar,SECRET_ON_THE_SAME_LINE\n");
    Outcome o = read(fs, "figs/x.pts", "include bad.pts\n");
    CHECK(o.message.rfind("figs/bad.pts:2:1: unknown directive \"foo=bar\"", 0) == 0);
    CHECK(o.message.find("SECRET") == std::string::npos);
}

TEST_CASE("an include bomb is stopped at the include that crosses the bound") {
    sf::FakeFiles fs("/w");
    // Ten includes of a file that includes ten, fifteen deep: 10^15 inclusions unbounded.
    for (int level = 0; level < 15; ++level) {
        std::string text;
        for (int k = 0; k < 10; ++k) text += "include l" + std::to_string(level + 1) + ".pts\n";
        fs.add_file("/w/l" + std::to_string(level) + ".pts", text);
    }
    fs.add_file("/w/l15.pts", "0 0\n1 1\n");
    Outcome o = read(fs, "top.pts", "include l0.pts\n");
    CHECK(o.status == 65);
    CHECK(o.message.find(": include \"l") != std::string::npos);
    CHECK(o.message.find("bytes in all (the larger of 64 MiB and 10 times the input; an include bomb?)") != std::string::npos);
    // A file included twice, side by side, is fine (and recorded once).
    fs.add_file("/w/p.pts", "0 0\n1 1\n");
    Outcome twice = read(fs, "t.pts", "include p.pts\ncurve b\ninclude p.pts\n");
    CHECK(twice.status == 0);
    CHECK(twice.curves == 2);
    CHECK(twice.deps.size() == 1);
}

TEST_CASE("a link swapped in between the check and the open is refused") {
    auto fs = project();
    fs.swap_after_check("/work/proj/figs/points.pts", "/etc/secret.txt");
    Outcome o = read(fs, "figs/x.pts", "include points.pts\n");
    CHECK(o.message == "figs/x.pts:1:1: include \"points.pts\": the file changed while it was being opened (a link swapped in?)");
}

TEST_CASE("the resolver's folders: the input's, the working directory, then --include-path, links resolved") {
    auto fs = project();
    fs.add_link("/work/proj/lnk", "/shared");
    sf::IncludeResolver r(fs, "figs/x.pts", {"lnk", "/nowhere"}, 0);
    CHECK(r.folders() == std::vector<std::string>{"/work/proj/figs", "/work/proj", "/shared"});
    CHECK(r.budget() == (std::size_t{64} << 20));
    sf::IncludeResolver big(fs, "-", {}, std::size_t{100} << 20);
    CHECK(big.folders() == std::vector<std::string>{"/work/proj"});
    CHECK(big.budget() == (std::size_t{1000} << 20));
}

TEST_CASE("SVG images: inlined when allowed, a located warning (or error) when not") {
    auto fs = project();
    fs.add_file("/work/proj/figs/photo.png", std::string("\x89PNG\r\n\x1A\n", 8) + "rest");
    fs.add_file("/etc/photo.png", std::string("\x89PNG\r\n\x1A\n", 8));
    std::string svg = "<svg xmlns='http://www.w3.org/2000/svg'>\n  <image href='photo.png'/>\n"
                      "  <image href=\"/etc/photo.png\"/>\n  <image href='http://example.com/a.png'/>\n"
                      "  <image href='data:image/png;base64,AAAA'/>\n</svg>\n";
    std::vector<std::string> warnings;
    sf::SvgImageOptions o;
    o.files = &fs;
    o.warn = [&](const std::string& w) { warnings.push_back(w); };
    std::string out = sf::inline_svg_images(svg, "figs/a.svg", o);
    CHECK(out.find("<image href='data:image/png;base64,iVBORw0KGgpyZXN0'/>") != std::string::npos);
    CHECK(out.find("href=\"/etc/photo.png\"") != std::string::npos);  // left as it was; librsvg loads nothing
    REQUIRE(warnings.size() == 2);
    CHECK(warnings[0].rfind("figs/a.svg:3:16: warning: <image> \"/etc/photo.png\": not loaded: " + kOutside, 0) == 0);
    CHECK(warnings[1].rfind("figs/a.svg:4:16: warning: <image> \"http://example.com/a.png\": not loaded: splice never reads URLs", 0) == 0);
    o.strict = true;
    CHECK_THROWS_WITH_AS(sf::inline_svg_images(svg, "figs/a.svg", o),
                         doctest::Contains("figs/a.svg:3:16: <image> \"/etc/photo.png\""), sf::Error);
    // --include-path allows it.
    o.strict = false;
    o.include_path = {"/etc"};
    warnings.clear();
    out = sf::inline_svg_images(svg, "figs/a.svg", o);
    CHECK(warnings.size() == 1);
    CHECK(out.find("href=\"data:image/png;base64,iVBORw0KGgo=\"") != std::string::npos);
}
