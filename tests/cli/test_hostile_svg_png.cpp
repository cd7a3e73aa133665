// Hostile SVG and PNG inputs through the real binary: entity
// bombs, external entities and references, XInclude, <use> cycles, deep
// nesting, huge attribute counts, PNG bombs, bad CRCs and odd headers. For
// each: no crash or hang, exit 0 / 1 / 65 as promised, one "splice: " line
// per error, no file content from outside leaking into the output, memory
// bounded.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "support.hpp"

namespace fs = std::filesystem;
using test::run;

namespace {

fs::path hostile(const char* sub) { return fs::path(SPLICE_SOURCE_DIR) / "tests/hostile" / sub; }

void check_error_shape(const test::Run& r) {
    CHECK(!r.signaled);
    CHECK(r.err.find("terminate called") == std::string::npos);
    CHECK(r.err.find("AddressSanitizer") == std::string::npos);
    if (r.status != 0 && r.status != 1) {
        // Warnings may come first; the last line is the error.
        CHECK(r.err.rfind("splice: ") != std::string::npos);
        CHECK(!r.err.empty());
        CHECK(r.err.back() == '\n');
    }
}

}  // namespace

TEST_CASE("every hostile SVG converts or fails cleanly, in every output format") {
    int files = 0;
    for (const auto& e : fs::directory_iterator(hostile("svg"))) {
        ++files;
        for (const char* to : {"svg", "path", "json"}) {
            test::TempDir tmp;
            std::string out = tmp.file("out");
            auto r = run({"convert", e.path().string(), "--to", to, "-o", out}, "", "", 30);
            CAPTURE(e.path().filename().string());
            CAPTURE(to);
            CAPTURE(r.err);
            check_error_shape(r);
            CHECK((r.status == 0 || r.status == 65));
            if (r.status == 0) {
                std::string s = test::slurp(out);
                CHECK(s.find("root:") == std::string::npos);  // nothing of /etc/passwd
                CHECK(s.size() < 4u << 20);                    // no entity expansion
                CHECK(s.find("nan") == std::string::npos);
            } else {
                CHECK(tmp.list().empty());
            }
        }
    }
    CHECK(files >= 12);
}

TEST_CASE("hostile SVGs: the expected decisions") {
    auto conv = [](const char* name) { return run({"convert", hostile("svg").append(name).string(), "--to", "path"}, "", "", 30); };
    auto deep = conv("deep-nesting.svg");
    CHECK(deep.status == 65);
    CHECK(deep.err.find("nested deeper than 1024") != std::string::npos);
    CHECK(conv("many-attributes.svg").status == 0);
    CHECK(conv("external-dtd.svg").status == 0);  // the DTD is never fetched
    CHECK(conv("script.svg").status == 0);        // <script> is not run, the circle converts
    CHECK(conv("not-xml.svg").status == 65);
    CHECK(conv("empty.svg").status == 65);
    CHECK(conv("truncated.svg").status == 65);
    // Entities are expanded within a bound, as librsvg would: the bomb is refused.
    auto laughs = conv("billion-laughs.svg");
    CHECK(laughs.status == 65);
    CHECK(laughs.err.find("billion-laughs.svg:12:13: entity &g; would grow the document past 1048576 bytes") !=
          std::string::npos);
    CHECK(laughs.out.empty());
    for (const char* name : {"transform-overflow.svg", "relative-overflow.svg"}) {
        auto o = conv(name);
        CAPTURE(name);
        CHECK(o.status == 65);
        CHECK(o.err.find(":1:") != std::string::npos);
        CHECK(o.err.find("arithmetic overflow: <path> has coordinates beyond the double range") != std::string::npos);
        CHECK(o.out.empty());
    }
    auto cycle = conv("use-cycle.svg");
    CHECK(cycle.status == 0);
    CHECK(cycle.err.find("refers to itself") != std::string::npos);
}

TEST_CASE("non-finite or invalid width, height and viewBox never reach SVG output") {
    auto conv = [](const char* name, std::vector<std::string> extra = {}) {
        std::vector<std::string> args{"convert", hostile("svg").append(name).string()};
        args.insert(args.end(), extra.begin(), extra.end());
        return run(args, "", "", 30);
    };
    auto no_bad_numbers = [](const std::string& s) {
        for (const char* bad : {"NaN", "nan", "inf", "1e999", "-10", "-5", "furlongs"})
            CHECK_MESSAGE(s.find(bad) == std::string::npos, bad);
    };
    auto nan = conv("root-size-nan.svg");
    CHECK(nan.status == 0);
    no_bad_numbers(nan.out);
    CHECK(nan.out.find("viewBox=\"0 0 10 10\"") != std::string::npos);  // from the path's bounds
    CHECK(nan.out.find(" width=") == std::string::npos);
    CHECK(nan.out.find(" height=") == std::string::npos);
    CHECK(nan.err.find("root-size-nan.svg:1:1: warning: width=\"NaN\" is not a valid length") != std::string::npos);
    CHECK(nan.err.find("warning: height=\"inf\"") != std::string::npos);
    CHECK(nan.err.find("warning: viewBox=\"0 0 1e999 10\"") != std::string::npos);

    auto negative = conv("root-size-negative.svg");
    CHECK(negative.status == 0);
    no_bad_numbers(negative.out);
    CHECK(negative.out.find("viewBox=\"2 -2 10 10\"") != std::string::npos);  // a flat line gets a square frame

    auto unframed = conv("root-size-no-viewbox.svg");  // no viewBox to govern: one from the geometry
    CHECK(unframed.status == 0);
    no_bad_numbers(unframed.out);
    CHECK(unframed.out.find("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"1 2 10 10\" height=\"10\">") !=
          std::string::npos);
    CHECK(unframed.err.find("a viewBox from the geometry's bounds frames it") != std::string::npos);

    auto nested = conv("nested-size-nan.svg");
    CHECK(nested.status == 0);
    no_bad_numbers(nested.out);
    CHECK(nested.out.find("viewBox=\"0 0 100 100\"") != std::string::npos);  // the valid root one is kept
    CHECK(nested.err.find("dropped") != std::string::npos);

    for (const char* name : {"root-size-nan.svg", "root-size-negative.svg", "root-size-no-viewbox.svg", "nested-size-nan.svg"}) {
        test::TempDir tmp;
        auto strict = run({"convert", hostile("svg").append(name).string(), "--strict", "-o", tmp.file("o.svg")}, "", "", 30);
        CAPTURE(name);
        CHECK(strict.status == 65);
        CHECK(tmp.list().empty());
    }
}

TEST_CASE("SVG input over --max-input-size is refused before parsing") {
    std::string big = "<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\"M0 0";
    while (big.size() < 3u << 20) big += " L1 1 2 2 3 3 4 4";
    big += "\"/></svg>";
    test::TempDir tmp;
    std::string in = tmp.write("big.svg", big);
    auto r = run({"convert", in, "--to", "path", "--max-input-size", "1000000"}, "", "", 30);
    CHECK(r.status == 65);
    CHECK(r.err.find("--max-input-size") != std::string::npos);
    auto ok = run({"convert", in, "--to", "path", "-o", tmp.file("o.path")}, "", "", 30);
    CHECK(ok.status == 0);
    auto stdin_r = run({"convert", "--to", "path", "--max-input-size", "1000000"}, big, "", 30);
    CHECK(stdin_r.status == 65);
    CHECK(stdin_r.err.find("<stdin>") != std::string::npos);
}

TEST_CASE("more than a million elements are refused") {
    std::string many = "<svg xmlns=\"http://www.w3.org/2000/svg\">";
    many.reserve(12u << 20);
    for (int i = 0; i < 1000001; ++i) many += "<g/>";
    many += "</svg>";
    auto r = run({"convert", "--to", "path"}, many, "", 60);
    CHECK(r.status == 65);
    CHECK(r.err.find("elements") != std::string::npos);
}

TEST_CASE("every hostile SVG renders through librsvg or fails cleanly") {
    for (const auto& e : fs::directory_iterator(hostile("svg"))) {
        test::TempDir tmp;
        auto r = run({"render", e.path().string(), "--width", "64", "-o", tmp.file("o.png")}, "", "", 60);
        CAPTURE(e.path().filename().string());
        CAPTURE(r.err);
        check_error_shape(r);
        CHECK((r.status == 0 || r.status == 65));
        if (r.status != 0) CHECK(tmp.list().empty());
    }
}

TEST_CASE("hostile PNGs: compare fails cleanly and allocates nothing for huge headers") {
    for (const auto& e : fs::directory_iterator(hostile("png"))) {
        auto r = run({"compare", e.path().string(), e.path().string()}, "", "", 30);
        std::string name = e.path().filename().string();
        CAPTURE(name);
        CAPTURE(r.err);
        check_error_shape(r);
        CHECK(r.max_rss_kib < 200 * 1024);
        CHECK(r.out.find("inf") == std::string::npos);
        if (name == "huge-dimensions.png" || name == "absurd-width.png")
            CHECK(r.err.find("per side; nothing was decoded") != std::string::npos);
        if (name == "one-pixel.png" || name == "palette.png") CHECK(r.status == 0);
        else if (name == "too-much-data.png") CHECK((r.status == 0 || r.status == 65));
        else CHECK(r.status == 65);
    }
    auto sizes = run({"compare", hostile("png").append("one-pixel.png").string(), hostile("png").append("palette.png").string()});
    CHECK(sizes.status == 1);  // different sizes are a difference, not an error
}

// One reading of entities and broken XML in every command, from a
// file and from stdin: exit 65, one located line naming the input, nothing left.
TEST_CASE("entity bombs, entity loops and invalid UTF-8 are refused alike by convert and render, file or stdin") {
    struct Case {
        const char* file;
        const char* where;  // LINE:COL
        const char* message;
    };
    const Case cases[] = {
        {"billion-laughs.svg", "12:13", "entity &g; would grow the document past"},
        {"entity-quadratic.svg", "7:54", "entity &a; would grow the document past"},
        {"entity-wide.svg", "117:9", "entity &w; would grow the document past"},
        {"entity-loop.svg", "9:9", "entity &a; refers to itself"},
        {"entity-empty-nesting.svg", "15:9", "entity &a8; would take the expansion past 1048576 entity references"},
        {"entity-deep-chain.svg", "106:14", "entities nested deeper than 40 levels (in &e60;)"},
        {"invalid-utf8-attribute.svg", "3:16", "invalid UTF-8 (byte 0xC3: a truncated sequence)"},
        {"invalid-utf8-text.svg", "4:18", "invalid UTF-8 (byte 0xC0: an overlong encoding)"},
        {"undefined-entity.svg", "4:10", "undefined entity &nbsp;"},
        {"parameter-entity.svg", "4:1", "a parameter-entity reference in the internal subset"},
        {"external-entity.svg", "4:14", "&xxe; is an external entity"},
        {"encoding-windows-1252.svg", "1:31", "encoding \"windows-1252\" is not read"},
        {"encoding-utf16.svg", "1:1", "UTF-16 or UTF-32 text"},
    };
    for (const auto& c : cases) {
        std::string path = hostile("svg").append(c.file).string();
        std::string bytes = test::slurp(path);
        for (const char* cmd : {"convert", "render"}) {
            for (bool from_stdin : {false, true}) {
                // UTF-16 bytes on stdin are not sniffed as SVG (the pts reader refuses them, 65).
                if (from_stdin && std::string(c.file) == "encoding-utf16.svg") continue;
                test::TempDir tmp;
                std::string out = tmp.file(std::string(cmd) == "render" ? "o.png" : "o.svg");
                std::vector<std::string> args = {cmd};
                if (!from_stdin) args.push_back(path);
                args.insert(args.end(), {"-o", out});
                auto r = run(args, from_stdin ? bytes : "", "", 60);
                CAPTURE(c.file);
                CAPTURE(cmd);
                CAPTURE(from_stdin);
                CAPTURE(r.err);
                check_error_shape(r);
                CHECK(r.status == 65);
                std::string name = from_stdin ? "<stdin>" : path;
                CHECK(r.err.rfind("splice: " + name + ":" + c.where + ": ", 0) == 0);
                CHECK(r.err.find(c.message) != std::string::npos);
                CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
                CHECK(r.max_rss_kib < 200 * 1024);
                CHECK(tmp.list().empty());
            }
        }
    }
}

// 2,000 references to one external entity: left out, one warning (at the
// first), for convert and render alike.
TEST_CASE("an external entity referenced many times is warned about once") {
    std::string path = hostile("svg").append("entity-external-many.svg").string();
    for (const char* cmd : {"convert", "render"}) {
        test::TempDir tmp;
        auto r = run({cmd, path, "-o", tmp.file(std::string(cmd) == "render" ? "o.png" : "o.svg")}, "", "", 30);
        CAPTURE(cmd);
        CAPTURE(r.err);
        check_error_shape(r);
        CHECK(r.status == 0);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        CHECK(r.err.rfind("splice: " + path + ":7:1: warning: entity &x; is external", 0) == 0);
    }
}

TEST_CASE("a small entity in a path's d draws in render and converts in convert (one reading)") {
    std::string path = hostile("svg").append("entity-in-d.svg").string();
    auto c = run({"convert", path, "--to", "path"}, "", "", 30);
    CHECK(c.status == 0);
    CHECK(c.err.empty());
    CHECK(c.out.find("M10 10 L90 90 L90 10 L10 10 Z") != std::string::npos);
    test::TempDir tmp;
    auto r = run({"render", path, "-o", tmp.file("a.png")}, "", "", 30);
    CHECK(r.status == 0);
    // The same picture as the path written out without the entity.
    std::string plain = tmp.write("plain.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"100\">"
                                               "<path d=\"M10 10 L90 90 L90 10 Z\" fill=\"none\" stroke=\"black\"/></svg>");
    auto q = run({"render", plain, "-o", tmp.file("b.png")}, "", "", 30);
    CHECK(q.status == 0);
    CHECK(run({"compare", tmp.file("a.png"), tmp.file("b.png")}).status == 0);
}
