// The input sniffer through the binary: `convert -` and `render -` read every
// kind on stdin the same way (an SVG starting with <!DOCTYPE svg> once
// converted but `render -` read it as .pts and failed with exit 65).
#include <doctest/doctest.h>

#include <string>

#include "support.hpp"

namespace {

const std::string kBom = "\xEF\xBB\xBF";
const std::string kSvg =
    "<svg xmlns='http://www.w3.org/2000/svg' width='20' height='10'><path d='M0 0 L20 10'/></svg>\n";
const std::string kPts = "0 0\n10 20\n30 10\n40 30\n";
const std::string kBezier = "0 0 10 20 30 10 40 30\n";

// The variants of an input: as is, after a BOM, after blanks, both.
std::string prefixed(int variant, const std::string& body) {
    switch (variant) {
        case 1: return kBom + body;
        case 2: return "\n  \n\t" + body;
        case 3: return kBom + "\r\n  " + body;
        default: return body;
    }
}

}  // namespace

TEST_CASE("SVG on stdin: convert and render agree, with any prologue") {
    for (const std::string& doc : {kSvg, "<?xml version='1.0'?>\n" + kSvg, "<!DOCTYPE svg>\n" + kSvg,
                                   "<!-- comment -->\n" + kSvg, "<?xml version='1.0'?>\n<!DOCTYPE svg>\n<!-- c -->\n" + kSvg}) {
        for (int v = 0; v < 4; ++v) {
            std::string in = prefixed(v, doc);
            CAPTURE(in);
            auto c = test::run({"convert", "--to", "path", "-"}, in);
            CHECK(c.status == 0);
            CHECK(c.out == "M0 0 L20 10\n");
            auto r = test::run({"render", "-", "--width", "40"}, in);
            if (doc.rfind("<?xml", 0) == 0 && v >= 2) {
                // Read as SVG: librsvg holds to XML, where a declaration must come first.
                CHECK(r.status == 65);
                CHECK(r.err.rfind("splice: <stdin>:", 0) == 0);  // located, in splice's words
                CHECK(r.err.find(": XML: XML declaration allowed only at the start") != std::string::npos);
                continue;
            }
            CHECK(r.status == 0);
            CHECK(r.err.empty());
            CHECK(r.out.rfind("\x89PNG", 0) == 0);
        }
    }
}

TEST_CASE(".pts and Bézier text on stdin: convert and render read both") {
    for (const std::string& body : {kPts, "# comment\n" + kPts, "basis bezier\n" + kPts, kBezier, "# comment\n" + kBezier}) {
        for (int v = 0; v < 4; ++v) {
            std::string in = prefixed(v, body);
            CAPTURE(in);
            auto c = test::run({"convert", "--to", "bezier", "-"}, in);
            CHECK(c.status == 0);
            CHECK(c.out.rfind("0 0 ", 0) == 0);
            auto r = test::run({"render", "-", "--width", "40"}, in);
            CHECK(r.status == 0);
            CHECK(r.out.rfind("\x89PNG", 0) == 0);
        }
    }
    // Bézier text is read as cubics, not as a 4-point .pts curve.
    auto j = test::run({"convert", "--to", "bezier", "-"}, kBezier);
    CHECK(j.out == kBezier);
}

TEST_CASE("PDF and PNG on stdin: render draws the PDF; convert and render refuse PNG (exit 65)") {
    auto pdf = test::run({"render", "-", "--to", "pdf"}, kPts);
    REQUIRE(pdf.status == 0);
    REQUIRE(pdf.out.rfind("%PDF-", 0) == 0);
    auto drawn = test::run({"render", "-", "--width", "40"}, pdf.out);
    CHECK(drawn.status == 0);
    CHECK(drawn.out.rfind("\x89PNG", 0) == 0);
    auto conv = test::run({"convert", "-"}, pdf.out);
    CHECK(conv.status == 65);
    CHECK(conv.err == "splice: <stdin>: PDF input holds no curves (curves come from .pts, Bézier text or SVG)\n");
    for (const char* cmd : {"convert", "render", "info"}) {
        auto png = test::run({cmd, "-"}, drawn.out);
        CAPTURE(cmd);
        CHECK(png.status == 65);
        CHECK(png.err == "splice: <stdin>: PNG input holds no curves (curves come from .pts, Bézier text or SVG)\n");
    }
}

TEST_CASE("UTF-16 and UTF-32 text is refused the same way from a file, a .pts and stdin (65, at 1:1)") {
    auto wide = [](const std::string& ascii, bool big_endian, bool bom) {
        std::string w = bom ? (big_endian ? std::string("\xFE\xFF") : std::string("\xFF\xFE")) : std::string();
        for (char c : ascii) {
            if (big_endian) w += '\0';
            w += c;
            if (!big_endian) w += '\0';
        }
        return w;
    };
    const std::string kMessage = "1:1: UTF-16 or UTF-32 text; splice reads UTF-8 (convert it with iconv -t UTF-8)";
    test::TempDir dir;
    for (const std::string& body : {kSvg, kPts}) {
        for (bool be : {false, true}) {
            for (bool bom : {false, true}) {
                if (body == kPts && !bom) continue;  // "0\0 \0" without a BOM: NUL bytes are caught as .pts errors
                std::string in = wide(body, be, bom);
                CAPTURE(body);
                CAPTURE(be);
                CAPTURE(bom);
                for (const char* cmd : {"convert", "render", "info"}) {
                    auto r = test::run({cmd, "-"}, in);
                    CHECK(r.status == 65);
                    CHECK(r.out.empty());
                    CHECK(r.err == "splice: <stdin>:" + kMessage + "\n");
                }
                std::string file = dir.write(body == kSvg ? "wide.svg" : "wide.pts", in);
                auto f = test::run({"convert", file, "-o", dir.file("out.svg")});
                CHECK(f.status == 65);
                CHECK(f.err == "splice: " + file + ":" + kMessage + "\n");
                for (const std::string& name : dir.list()) CHECK(name.rfind("wide.", 0) == 0);  // no output, no temporary
            }
        }
    }
    std::string utf32 = std::string("\0\0\xFE\xFF", 4) + std::string("\0\0\0<", 4);
    auto r = test::run({"convert", "-"}, utf32);
    CHECK(r.status == 65);
    CHECK(r.err == "splice: <stdin>:" + kMessage + "\n");
}
