// How the binary reaches the graphics libraries (docs/graphics.md), through
// the real binary and the dynamic linker's LD_DEBUG=files: Cairo and libpng
// are linked in, so a render of a curve, a compare and a convert load no
// module and never GLib, librsvg or poppler; built with their static
// archives (SPLICE_GRAPHICS_STATIC) they map no graphics library at all, and
// with static libstdc++ too (SPLICE_LEAN_START) nothing beyond libc, libm and
// libgcc_s. SVG input loads librsvg's module and PDF input poppler's, each
// found beside the binary or where SPLICE_GRAPHICS_MODULE says; a missing
// module fails with 70 naming every path tried while the rest still works,
// and --version lists the libraries linked in and each module with its own.
#include <doctest/doctest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <initializer_list>
#include <string>

#include "support.hpp"

namespace {

const std::string kSrc = SPLICE_SOURCE_DIR;
const std::string kDemo = kSrc + "/examples/demo.pts";
const std::string kSvg = kSrc + "/golden/inputs/figure.svg";
// The modules live beside the binary in the build tree.
const std::string kBin = SPLICE_BINARY;
const std::string kBuild = kBin.substr(0, kBin.rfind('/'));
constexpr bool kStatic = SPLICE_GRAPHICS_STATIC;
constexpr bool kLean = SPLICE_LEAN_START;

bool has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

// The run's stderr with the dynamic linker's list of the files it loaded.
test::Run traced(const std::vector<std::string>& args, const std::string& input = "") {
    setenv("LD_DEBUG", "files", 1);
    auto r = test::run(args, input);
    unsetenv("LD_DEBUG");
    return r;
}

// The files a traced run loaded include every one of `loaded` and none of `absent`.
void check_loads(const test::Run& r, std::initializer_list<const char*> loaded, std::initializer_list<const char*> absent) {
    for (const char* lib : loaded) CHECK_MESSAGE(has(r.err, lib), lib);
    for (const char* lib : absent) CHECK_MESSAGE(!has(r.err, lib), lib);
}

// Never a module, GLib, librsvg or poppler.
const auto kNoModule = {"libsplice-", "librsvg", "libpoppler", "libglib", "libgio", "libgobject", "libpango"};
// No graphics library: what the static archives provide.
const auto kNoGraphics = {"libcairo", "libpixman", "libX11", "libxcb", "libpng", "libdeflate", "libfreetype", "libfontconfig"};

// Lean: every library the run loaded is the C runtime's, the binary's own three.
void check_lean(const test::Run& r) {
    CHECK(has(r.err, "file=libc.so"));  // LD_DEBUG did report
    for (std::size_t at = r.err.find("file="); at != std::string::npos; at = r.err.find("file=", at + 1)) {
        std::string lib = r.err.substr(at + 5, r.err.find_first_of(" \n", at) - at - 5);
        CHECK_MESSAGE((lib == "libc.so.6" || lib == "libm.so.6" || lib == "libgcc_s.so.1"), lib);
    }
}

// The copy of the binary in `dir` run with `args` (no SPLICE_GRAPHICS_MODULE),
// its stderr in dir/err.txt; the shell's status.
int run_copy(const test::TempDir& dir, const std::string& args) {
    return test::sh("env -u SPLICE_GRAPHICS_MODULE '" + dir.path() + "/splice' " + args + " 2>'" + dir.file("err.txt") + "'");
}

}  // namespace

TEST_CASE("render of a curve calls Cairo linked in: no module, no GLib, librsvg or poppler") {
    test::TempDir dir;
    auto r = traced({"render", kDemo, "-o", dir.file("d.png")});
    REQUIRE(r.status == 0);
    check_loads(r, {}, kNoModule);
    // With labels: FreeType, never fontconfig's start-up.
    auto l = traced({"render", kDemo, "-o", dir.file("l.png"), "--show", "points,labels,axes"});
    REQUIRE(l.status == 0);
    check_loads(l, {}, kNoModule);
    check_loads(l, {}, {"libfontconfig"});
    if (kStatic) {
        check_loads(r, {}, kNoGraphics);
        check_loads(l, {}, kNoGraphics);
    } else {
        check_loads(r, {"libcairo.so"}, {});
    }
    if (kLean) {
        check_lean(r);
        check_lean(l);
    }
}

TEST_CASE("convert loads no module, GLib or librsvg; with the archives no graphics library either") {
    auto r = traced({"convert", "--to", "path"}, "0 0\n1 2\n3 1\n4 3\n");
    REQUIRE(r.status == 0);
    CHECK(has(r.err, "file=libc.so"));  // LD_DEBUG did report
    check_loads(r, {}, kNoModule);
    if (kStatic) check_loads(r, {}, kNoGraphics);
    if (kLean) check_lean(r);
}

TEST_CASE("render of an SVG loads the librsvg module, not poppler's") {
    test::TempDir dir;
    auto r = traced({"render", kSvg, "-o", dir.file("f.png")});
    REQUIRE(r.status == 0);
    check_loads(r, {"libsplice-rsvg.so", "librsvg-2.so"}, {"libsplice-poppler", "libpoppler"});
}

TEST_CASE("compare decodes with libpng linked in: no module, no Cairo's start-up beyond the binary") {
    test::TempDir dir;
    auto a = dir.file("a.png");
    REQUIRE(test::run({"render", kDemo, "-o", a}).status == 0);
    auto r = traced({"compare", a, a});
    CHECK(r.status == 0);
    check_loads(r, {}, kNoModule);
    if (kStatic) check_loads(r, {}, kNoGraphics);
    if (kLean) check_lean(r);
}

TEST_CASE("SPLICE_GRAPHICS_MODULE names the directory the modules are loaded from first") {
    test::TempDir dir;
    REQUIRE(test::sh("cp '" + kBuild + "/libsplice-rsvg.so' '" + dir.path() + "/'") == 0);
    setenv("SPLICE_GRAPHICS_MODULE", dir.path().c_str(), 1);
    auto r = traced({"render", kSvg, "-o", dir.file("d.png")});
    // A file's path means its directory (the variable once named the one module).
    setenv("SPLICE_GRAPHICS_MODULE", (dir.path() + "/libsplice-graphics.so").c_str(), 1);
    auto f = traced({"render", kSvg, "-o", dir.file("e.png")});
    unsetenv("SPLICE_GRAPHICS_MODULE");
    REQUIRE(r.status == 0);
    CHECK(has(r.err, "file=" + dir.path() + "/libsplice-rsvg.so"));
    REQUIRE(f.status == 0);
    CHECK(has(f.err, "file=" + dir.path() + "/libsplice-rsvg.so"));
}

TEST_CASE("a missing module: 70 naming every path tried, no output; curves and PNGs still work") {
    test::TempDir dir;
    // A copy of the binary alone, no module beside it.
    REQUIRE(test::sh("cp '" + kBin + "' '" + dir.path() + "/'") == 0);
    CHECK(run_copy(dir, "render '" + kDemo + "' -o '" + dir.file("d.png") + "'") == 0);
    CHECK(run_copy(dir, "compare '" + dir.file("d.png") + "' '" + dir.file("d.png") + "' > /dev/null") == 0);
    int svg = run_copy(dir, "render '" + kSvg + "' -o '" + dir.file("f.png") + "'");
    std::string err = test::slurp(dir.file("err.txt"));
    // (When the configured install directory holds the modules, the copy finds them there.)
    if (svg != 0) {
        CHECK(WEXITSTATUS(svg) == 70);
        CHECK(has(err, "cannot load the graphics module libsplice-rsvg.so (render needs it for SVG input)"));
        CHECK(has(err, "tried " + dir.path() + "/libsplice-rsvg.so ("));
        CHECK(has(err, "; " + dir.path() + "/../"));  // the installed layout, relative to the binary
        CHECK(err.find('\n') == err.size() - 1);  // one line
        CHECK(!has(test::slurp(dir.file("f.png")), "PNG"));
    }
}

TEST_CASE("--version lists the libraries linked in, each module with its own, and the made-with line") {
    auto r = test::run({"--version"});
    REQUIRE(r.status == 0);
    CHECK(has(r.out, "\ngraphics: cairo "));
    CHECK(has(r.out, ", librsvg "));
    CHECK(has(r.out, ", poppler "));
    CHECK(has(r.out, ", libpng "));
    CHECK(has(r.out, "\nlinked: cairo "));
    CHECK(has(r.out, ", FreeType "));
    CHECK(has(r.out, "\nmodule: " + kBuild + "/libsplice-rsvg.so (librsvg "));
    CHECK(has(r.out, "\nmodule: " + kBuild + "/libsplice-poppler.so (poppler "));
    CHECK(!has(r.out, "libsplice-cairo"));
    CHECK(!has(r.out, "libsplice-png"));
}

TEST_CASE("the modules bind their own symbols at load: a module lacking one fails with 70, not mid-drawing") {
    // The loader opens modules RTLD_LAZY (the libraries below them bind on first
    // call, as in any program); the modules themselves are linked with -z now.
    for (const char* m : {"libsplice-rsvg.so", "libsplice-poppler.so"}) {
        test::TempDir dir;
        REQUIRE(test::sh("readelf -d '" + kBuild + "/" + m + "' > '" + dir.file("d.txt") + "'") == 0);
        CHECK_MESSAGE(has(test::slurp(dir.file("d.txt")), "BIND_NOW"), m);
    }
    // A librsvg module built against a library that lacks a function it calls,
    // beside a copy of the binary (the loader tries beside the binary first).
    test::TempDir dir;
    const std::string src = dir.file("m.cpp");
    REQUIRE(test::sh("printf '%s\\n' 'extern \"C\" void splice_no_such_function();' "
                     "'extern \"C\" const void* splice_rsvg_v1() { splice_no_such_function(); return nullptr; }' > '" +
                     src + "'") == 0);
    REQUIRE(test::sh("c++ -shared -fPIC -Wl,-z,now -o '" + dir.file("libsplice-rsvg.so") + "' '" + src + "'") == 0);
    REQUIRE(test::sh("cp '" + kBin + "' '" + dir.path() + "/'") == 0);
    int code = run_copy(dir, "render '" + kSvg + "' -o '" + dir.file("f.png") + "'");
    std::string err = test::slurp(dir.file("err.txt"));
    // (When the configured install directory holds the modules, the copy finds them there.)
    if (code != 0) {
        CHECK(WEXITSTATUS(code) == 70);
        CHECK(has(err, "cannot load the graphics module libsplice-rsvg.so"));
        CHECK(has(err, "splice_no_such_function"));
        CHECK(err.find('\n') == err.size() - 1);  // one line
        CHECK(test::slurp(dir.file("f.png")).empty());
    }
}
