// SVG reader: shapes, lengths, transforms, warnings and errors, through the
// real reader on small documents.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <splice/formats/errors.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/svg_reader.hpp>
#include <splice/formats/writers.hpp>

#include "support.hpp"

using namespace splice;
using namespace splice::formats;

namespace {

struct Result {
    test::Collect c;
    std::vector<int> subpath_breaks;  // per curve, how many next_subpath calls
    std::vector<std::string> warnings;
};

struct Collect2 : test::Collect {
    std::vector<std::vector<bool>> closed;  // per curve: closed flag of each subpath
    void begin_curve(const CurveInfo& info) override {
        test::Collect::begin_curve(info);
        closed.push_back({info.params.closed});
    }
    void next_subpath(bool c) override { closed.back().push_back(c); }
};

std::string wrap(const std::string& body) {
    return "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 200 100\">\n" + body + "\n</svg>\n";
}

struct Read {
    Collect2 c;
    std::vector<std::string> warnings;
};

Read read(const std::string& svg, SvgOptions o = {}) {
    test::TempDir dir;
    std::string path = dir.write("t.svg", svg);
    Read r;
    o.warn = [&](const std::string& w) {
        std::string m = w;
        if (m.rfind(path, 0) == 0) m = "t.svg" + m.substr(path.size());
        r.warnings.push_back(m);
    };
    LineReader in(path);
    read_svg(in, o, r.c);
    return r;
}

std::string error_of(const std::string& svg, SvgOptions o = {}, int* status = nullptr) {
    test::TempDir dir;
    std::string path = dir.write("t.svg", svg);
    try {
        o.warn = [](const std::string&) {};
        LineReader in(path);
        Collect2 c;
        read_svg(in, o, c);
    } catch (const Error& e) {
        if (status) *status = e.exit_code();
        std::string m = e.what();
        if (m.rfind(path, 0) == 0) m = "t.svg" + m.substr(path.size());
        return m;
    }
    return "(no error)";
}

bool near(Vec2 a, Vec2 b, double tol = 1e-9) { return std::fabs(a.x - b.x) <= tol && std::fabs(a.y - b.y) <= tol; }

}  // namespace

TEST_CASE("rect: corners, rx/ry auto and clamping") {
    auto r = read(wrap("<rect id='a' x='10' y='20' width='30' height='40'/>"));
    REQUIRE(r.c.curves.size() == 1);
    auto& cv = r.c.curves[0];
    CHECK(cv.info.name == "a");
    REQUIRE(cv.segments.size() == 4);
    CHECK(cv.segments[0].p0 == Vec2{10, 20});
    CHECK(cv.segments[1].p0 == Vec2{40, 20});
    CHECK(cv.segments[2].p0 == Vec2{40, 60});
    CHECK(cv.segments[3].p3 == Vec2{10, 20});
    CHECK(r.c.closed[0] == std::vector<bool>{true});

    // rx alone: ry = rx (50), then each is clamped on its own (SVG 2; librsvg agrees).
    auto s = read(wrap("<rect width='20' height='100' rx='50'/>"));
    auto& sv = s.c.curves[0];
    REQUIRE(sv.segments.size() >= 8);
    CHECK(sv.segments[0].p0 == Vec2{10, 0});   // rx clamped to 10
    Vec2 end_first_corner = sv.segments[2].p0;  // after the top line (zero length) and the corner
    CHECK(near(end_first_corner, {20, 50}));    // rx clamped to 10, ry = 50
    // No width: not rendered, no warning; negative: warning.
    CHECK(read(wrap("<rect height='10'/>")).c.curves.empty());
    auto n = read(wrap("<rect width='-1' height='10'/>"));
    CHECK(n.c.curves.empty());
    REQUIRE(n.warnings.size() == 1);
    CHECK(n.warnings[0] == "t.svg:2:1: warning: rect: negative width or height; not rendered");
}

TEST_CASE("circle, ellipse, line, polyline, polygon") {
    auto r = read(wrap("<circle cx='50' cy='50' r='10'/><ellipse cx='0' cy='0' rx='4' ry='2'/>"
                       "<line x1='1' y1='2' x2='3' y2='4'/><polyline points='0,0 1,1 2,0'/>"
                       "<polygon points='0 0 10 0 10 10'/>"));
    REQUIRE(r.c.curves.size() == 5);
    auto& c = r.c.curves[0];
    REQUIRE(c.segments.size() == 4);
    CHECK(c.segments[0].p0 == Vec2{60, 50});
    CHECK(c.segments[0].p3 == Vec2{50, 60});  // positive angle first (clockwise on screen)
    for (auto& q : c.segments)
        for (int k = 0; k <= 10; ++k) CHECK(std::fabs(distance(q.eval(k / 10.0), {50, 50}) - 10) < 10 * 2.8e-4);
    CHECK(r.c.curves[1].segments[0].p0 == Vec2{4, 0});
    CHECK(r.c.curves[1].segments[0].p3 == Vec2{0, 2});
    CHECK(r.c.curves[2].segments.size() == 1);
    CHECK(r.c.curves[2].is_line[0]);
    CHECK(r.c.closed[3] == std::vector<bool>{false});
    CHECK(r.c.curves[3].segments.size() == 2);
    CHECK(r.c.closed[4] == std::vector<bool>{true});
    REQUIRE(r.c.curves[4].segments.size() == 3);  // the closing line is a segment
    CHECK(r.c.curves[4].segments[2].p3 == Vec2{0, 0});
}

TEST_CASE("lengths: units, percentages of the viewport, em") {
    auto r = read(wrap("<g font-size='10'><rect x='1in' y='50%' width='2em' height='10%'/></g>"));
    REQUIRE(r.c.curves.size() == 1);
    auto& s = r.c.curves[0].segments;
    CHECK(s[0].p0 == Vec2{96, 50});
    CHECK(s[0].p3 == Vec2{116, 50});
    CHECK(s[1].p3 == Vec2{116, 60});
    auto bad = read(wrap("<rect x='3furlongs' width='1' height='1'/>"));
    REQUIRE(bad.warnings.size() == 1);
    CHECK(bad.warnings[0] == "t.svg:2:1: warning: invalid length \"3furlongs\" in 'x' ignored");
    CHECK(bad.c.curves[0].segments[0].p0 == Vec2{0, 0});
}

TEST_CASE("transforms: every function, nested groups composed in order") {
    auto r = read(wrap("<g transform='translate(10 20)'><g transform='scale(2)'>"
                       "<line x1='1' y1='1' x2='2' y2='1' transform='rotate(90)'/></g></g>"));
    auto& s = r.c.curves[0].segments[0];
    CHECK(near(s.p0, {10 - 2, 20 + 2}));  // rotate first: (1,1) → (-1,1); scale → (-2,2); translate
    CHECK(near(s.p3, {10 - 2, 20 + 4}));
    auto m = read(wrap("<line x1='1' y1='0' x2='0' y2='0' transform='matrix(1 2 3 4 5 6)'/>"));
    CHECK(m.c.curves[0].segments[0].p0 == Vec2{6, 8});
    auto rc = read(wrap("<line x1='20' y1='10' x2='0' y2='0' transform='rotate(90, 10, 10)'/>"));
    CHECK(near(rc.c.curves[0].segments[0].p0, {10, 20}));
    auto sk = read(wrap("<line x1='0' y1='10' x2='0' y2='0' transform='skewX(45) skewY(0)'/>"));
    CHECK(near(sk.c.curves[0].segments[0].p0, {10, 10}));
    auto sc = read(wrap("<line x1='1' y1='1' x2='0' y2='0' transform=' scale( 2 , 3 ) translate(1)'/>"));
    CHECK(sc.c.curves[0].segments[0].p0 == Vec2{4, 3});
    auto bad = read(wrap("<line x1='1' y1='1' x2='0' y2='0' transform='rotate(1 2)'/>"));
    CHECK(bad.c.curves[0].segments[0].p0 == Vec2{1, 1});
    REQUIRE(bad.warnings.size() == 1);
    CHECK(bad.warnings[0] == "t.svg:2:1: warning: invalid transform \"rotate(1 2)\" ignored");
}

TEST_CASE("paths: several subpaths, warnings with the element's line and the column inside d") {
    auto r = read(wrap("<path id='p' d='M0 0 L1 0 L1 1 Z M5 5 L6 6'/>\n  <path d='M0 0 L10 10 L20'/>"));
    REQUIRE(r.c.curves.size() == 2);
    CHECK(r.c.closed[0] == std::vector<bool>{true, false});
    CHECK(r.c.curves[0].segments.size() == 4);  // 3 + the explicit closing line... (L1 1 → 0 0)
    CHECK(r.c.curves[1].segments.size() == 1);
    REQUIRE(r.warnings.size() == 1);
    CHECK(r.warnings[0] ==
          "t.svg:3:16: warning: path data: expected a number (argument 2 of 2 of 'L'), found the end of the data; "
          "the path is drawn up to there");
    int status = 0;
    SvgOptions strict;
    strict.strict = true;
    CHECK(error_of(wrap("<path d='M0 0 L10 10 L20'/>"), strict, &status) ==
          "t.svg:2:16: path data: expected a number (argument 2 of 2 of 'L'), found the end of the data; "
          "the path is drawn up to there");
    CHECK(status == 65);
}

TEST_CASE("polyline/polygon through a basis (--basis)") {
    SvgOptions o;
    o.overrides.basis = "catmull-rom";
    auto r = read(wrap("<polyline points='0 0 10 10 20 0 30 10'/><polygon points='0 0 10 0 10 10 0 10'/>"), o);
    REQUIRE(r.c.curves.size() == 2);
    auto& open = r.c.curves[0].segments;
    REQUIRE(open.size() == 3);  // through every point
    CHECK(open[0].p0 == Vec2{0, 0});
    CHECK(open[1].p0 == Vec2{10, 10});
    CHECK(open[2].p3 == Vec2{30, 10});
    CHECK(!r.c.curves[0].is_line[0]);
    auto& loop = r.c.curves[1].segments;
    CHECK(loop.size() == 4);  // closed: as many segments as points
    CHECK(r.c.closed[1] == std::vector<bool>{true});
    CHECK(loop.back().p3 == loop.front().p0);
}

TEST_CASE("polyline through a basis: --tolerance applies as it does for .pts") {
    // Six points through `bezier`: one curve of degree 5, fitted by cubics
    // within the tolerance, so a finer tolerance takes more cubics.
    const std::string points = "0 0 10 40 20 -30 30 50 40 -20 50 10";
    const std::string pts_text = "0 0\n10 40\n20 -30\n30 50\n40 -20\n50 10\n";
    std::vector<std::size_t> counts;
    for (double tol : {1.0, 1e-4}) {
        SvgOptions o;
        o.overrides.basis = "bezier";
        o.overrides.tolerance = tol;
        auto r = read(wrap("<polyline points='" + points + "'/>"), o);
        REQUIRE(r.c.curves.size() == 1);
        CHECK(r.warnings.empty());
        auto pts = test::read_text(pts_text, o.overrides);
        REQUIRE(pts.size() == 1);
        const auto& svg_segs = r.c.curves[0].segments;
        REQUIRE(svg_segs.size() == pts[0].segments.size());
        for (std::size_t i = 0; i < svg_segs.size(); ++i) {
            CHECK(svg_segs[i].p0 == pts[0].segments[i].p0);
            CHECK(svg_segs[i].p1 == pts[0].segments[i].p1);
            CHECK(svg_segs[i].p3 == pts[0].segments[i].p3);
        }
        counts.push_back(svg_segs.size());
    }
    CHECK(counts[1] > counts[0]);
}

TEST_CASE("a path's subpaths: one pass, each closed flag known at its end") {
    auto r = read(wrap("<path id='p' d='M0 0 L10 0 L10 10 Z M20 0 L30 0 M40 0 M50 0 L60 0 L60 10 z L0 0'/>"));
    REQUIRE(r.c.curves.size() == 1);
    CHECK(r.c.closed[0] == std::vector<bool>{true, false, true, false});
    CHECK(r.c.curves[0].info.params.closed);
    CHECK(r.warnings.empty());
    // A warning is given once: the data is read once.
    auto bad = read(wrap("<path d='M0 0 L10 0 Z L5 5 x'/>"));
    CHECK(bad.warnings.size() == 1);
    CHECK(bad.c.closed[0] == std::vector<bool>{true, false});
}

TEST_CASE("a path's subpaths into a writer that takes the closed flag at the end (streamed)") {
    test::TempDir dir;
    std::string in = dir.write("t.svg", wrap("<path d='M0 0 L10 0 L10 10 Z M20 0 L30 0 M40 0 M50 0 L60 0 L60 10 z L0 0'/>"));
    std::string out = dir.file("o.path");
    {
        LineReader r(in);
        Output o(out, true);
        auto w = make_writer(OutputFormat::path, o, {});
        REQUIRE(w->closes_late());
        read_svg(r, {}, *w);
        w->finish();
        o.commit();
    }
    CHECK(test::slurp(out) == "M0 0 L10 0 L10 10 L0 0 Z M20 0 L30 0 M50 0 L60 0 L60 10 L50 0 Z M50 0 L0 0\n");
}

TEST_CASE("XML: locations after multi-line entity expansions are the input's own") {
    // Each &g; brings three newlines: the parser sees the </svg> six lines lower,
    // the message must name line 7 of the file as written.
    std::string svg = "<!DOCTYPE svg [<!ENTITY g '<g>\n\n\n</g>'>\n"
                      "<!ENTITY bad '<a></b>'>]>\n"
                      "<svg xmlns='http://www.w3.org/2000/svg'>&g;&g;\n"
                      " <path d='M0 0'></svg>\n";
    int status = 0;
    std::string e = error_of(svg, {}, &status);
    CHECK(status == 65);
    CHECK(e.find("XML: Start-end tags mismatch") != std::string::npos);
    CHECK(e.substr(0, e.find(": XML")) == "t.svg:7:" + std::to_string(std::string(" <path d='M0 0'></").size() + 1));
    // An error inside an expansion is reported at the reference that brought it in.
    std::string inner = "<!DOCTYPE svg [<!ENTITY g '<g>\n\n</g>'>\n<!ENTITY bad '<a></b>'>]>\n"
                        "<svg xmlns='http://www.w3.org/2000/svg'>&g;\n  &bad;</svg>\n";
    CHECK(error_of(inner, {}, &status).rfind("t.svg:6:3: XML: Start-end tags mismatch", 0) == 0);
    // Warnings too: the path after two expansions is on line 6.
    std::string warned = "<!DOCTYPE svg [<!ENTITY g '<g>\n\n\n</g>'>]>\n"
                         "<svg xmlns='http://www.w3.org/2000/svg'>&g;&g;\n <path d='M0 0 Q'/></svg>\n";
    auto r = read(warned);
    REQUIRE(r.warnings.size() == 1);
    CHECK(r.warnings[0].rfind("t.svg:6:", 0) == 0);
}

TEST_CASE("XML: errors located, internal entities expanded, not SVG") {
    int status = 0;
    CHECK(error_of("<svg>\n  <rect></svg>", {}, &status).rfind("t.svg:2:", 0) == 0);
    CHECK(status == 65);
    CHECK(error_of("<html/>", {}, &status) == "t.svg: not an SVG document (the root element is <html>)");
    // Internal entities are expanded as XML says (as librsvg reads them);
    // an external one is declared but never fetched (and not referenced here).
    std::string svg = "<?xml version='1.0'?>\n<!DOCTYPE svg [<!ENTITY e SYSTEM 'file:///etc/passwd'>"
                      "<!ENTITY d 'M0 0 L5 5'>]>\n<svg xmlns='http://www.w3.org/2000/svg'><path d='&d;'/>"
                      "<path d='M0 0&#x20;L1&#32;1'/></svg>";
    auto r = read(svg);
    REQUIRE(r.c.curves.size() == 2);
    CHECK(r.c.curves[0].segments[0].p3 == Vec2{5, 5});  // &d; expanded
    CHECK(r.c.curves[1].segments[0].p3 == Vec2{1, 1});  // numeric references too
    CHECK(r.warnings.empty());
    // Referenced, the external entity is an error in an attribute value (XML forbids it there).
    std::string ext = "<!DOCTYPE svg [<!ENTITY e SYSTEM 'file:///etc/passwd'>]>\n<svg><path id='&e;'/></svg>";
    CHECK(error_of(ext, {}, &status) ==
          "t.svg:2:16: &e; is an external entity, which XML does not allow in an attribute value (splice loads no "
          "external entities)");
    CHECK(status == 65);
    // In content it is left out with a warning; with --strict that is an error.
    std::string text = "<!DOCTYPE svg [<!ENTITY e SYSTEM 'file:///etc/passwd'>]>\n<svg><text>&e;</text></svg>";
    auto t = read(text);
    REQUIRE(t.warnings.size() == 1);
    CHECK(t.warnings[0].rfind("t.svg:2:12: warning: entity &e; is external", 0) == 0);
    SvgOptions strict;
    strict.strict = true;
    CHECK(error_of(text, strict).rfind("t.svg:2:12: entity &e; is external", 0) == 0);
}

TEST_CASE("use: the target drawn under the use's transform and x/y; cycles and missing targets warned") {
    auto r = read(wrap("<defs><line id='l' x1='0' y1='0' x2='1' y2='0'/></defs>"
                       "<g transform='translate(100 0)'><line id='m' x1='0' y1='0' x2='2' y2='0'/></g>"
                       "<use href='#l' x='5' y='6' transform='scale(2)'/><use xlink:href='#m' y='10'/>"
                       "<g id='loop'><use href='#loop'/></g><use href='#nowhere'/>"));
    REQUIRE(r.c.curves.size() == 3);  // l via use, m itself, m via use (defs content alone is not drawn)
    CHECK(r.c.curves[0].segments[0].p0 == Vec2{100, 0});
    CHECK(r.c.curves[1].segments[0].p0 == Vec2{10, 12});  // scale(2) · translate(5 6)
    CHECK(r.c.curves[1].segments[0].p3 == Vec2{12, 12});
    CHECK(r.c.curves[2].segments[0].p0 == Vec2{0, 10});  // without the group's translate
    REQUIRE(r.warnings.size() == 2);
    CHECK(r.warnings[0].find("<use> reference \"#loop\" refers to itself") != std::string::npos);
    CHECK(r.warnings[1].find("<use> reference \"#nowhere\" not found") != std::string::npos);
}

TEST_CASE("malformed shapes: each problem with its message") {
    auto w = [](const std::string& body) { return read(wrap(body)).warnings; };
    CHECK(w("<circle r='-5'/>") == std::vector<std::string>{"t.svg:2:1: warning: circle: negative r; not rendered"});
    CHECK(w("<ellipse rx='-5' ry='-5'/>") ==
          std::vector<std::string>{"t.svg:2:1: warning: ellipse: negative radius; not rendered"});
    CHECK(w("<ellipse rx='-5' ry='3'/>") ==
          std::vector<std::string>{"t.svg:2:1: warning: ellipse: negative rx treated as auto"});
    CHECK(w("<rect width='5' height='5' ry='-1'/>") ==
          std::vector<std::string>{"t.svg:2:1: warning: rect: negative ry treated as auto"});
    CHECK(w("<polyline points='1 2 3 x 5'/>") ==
          std::vector<std::string>{"t.svg:2:7: warning: polyline: invalid points data; drawn up to there"});  // column inside points
    CHECK(w("<polygon points='1 2 3 4 5'/>") ==
          std::vector<std::string>{"t.svg:2:1: warning: polygon: odd number of coordinates; the last one is ignored"});
    CHECK(w("<path d='M 1 2 L 3'/>").size() == 1);
    CHECK(w("<line x2='1e999' y2='1'/>") ==
          std::vector<std::string>{"t.svg:2:1: warning: invalid length \"1e999\" in 'x2' ignored"});
    // Not an error: missing attributes simply draw nothing.
    CHECK(w("<circle/><rect/><polygon/><path/>").empty());
}

// A large document's handler runs on a second thread (SvgOptions::threaded_from):
// the same calls in the same order, warnings in their place among them, and
// a handler's exception thrown again with nothing after it, as on one thread.
namespace {

struct Log final : CurveHandler {
    std::vector<std::string>& log;
    bool late;
    long long fail_at;  // throw at this segment (0: never)
    long long n = 0;
    Log(std::vector<std::string>& l, bool late_, long long fail) : log(l), late(late_), fail_at(fail) {}
    static std::string pt(Vec2 p) {
        char b[64];
        std::snprintf(b, sizeof b, " %a %a", p.x, p.y);
        return b;
    }
    void begin_curve(const CurveInfo& i) override {
        log.push_back("begin " + i.name + (i.params.closed ? " closed" : "") + " " + std::to_string(i.index));
    }
    void segment(const CubicBezier& c) override {
        if (++n == fail_at) throw Error(kExitIo, "t.path: write error: No space left on device");
        log.push_back("C" + pt(c.p0) + pt(c.p1) + pt(c.p2) + pt(c.p3));
    }
    void line(Vec2 a, Vec2 b) override { log.push_back("L" + pt(a) + pt(b)); }
    void next_subpath(bool c) override { log.push_back(c ? "next closed" : "next"); }
    void subpath_closed(bool c) override { log.push_back(c ? "was closed" : "was open"); }
    bool closes_late() const override { return late; }
    void end_curve() override { log.push_back("end"); }
};

// The log of reading `svg` (calls, warnings, then the error if any).
std::vector<std::string> logged(const std::string& path, std::size_t threaded_from, bool late, long long fail_at,
                                bool strict = false) {
    std::vector<std::string> log;
    SvgOptions o;
    o.strict = strict;
    o.threaded_from = threaded_from;
    o.warn = [&](const std::string& w) { log.push_back("warning " + w); };
    Log h(log, late, fail_at);
    try {
        LineReader in(path);
        read_svg(in, o, h);
    } catch (const Error& e) {
        log.push_back("error " + std::to_string(e.exit_code()) + " " + e.what());
    }
    return log;
}

}  // namespace

TEST_CASE("read_svg's handler on a second thread: the same calls, warnings and errors as on one") {
    std::string body;
    for (int i = 0; i < 3000; ++i) {
        body += "<path id='p" + std::to_string(i) + "' d='M" + std::to_string(i) + " 1 c1.5 2 3 4 5 6 s1 2 3 4";
        if (i % 3 == 0) body += "z m1 1 l2 2";
        if (i >= 1500 && i % 7 == 0) body += " L";  // bad data: a warning, drawn up to there
        body += "'/>\n";
        if (i >= 1500 && i % 11 == 0) body += "<rect width='-1' height='2'/>\n";  // a warning from the walker
        if (i % 13 == 0) body += "<g transform='rotate(30) scale(2)'><circle r='3'/><polygon points='0 0 1 1 2 0'/></g>\n";
    }
    test::TempDir dir;
    std::string path = dir.write("t.svg", wrap(body));
    for (bool late : {true, false}) {
        CAPTURE(late);
        auto one = logged(path, SIZE_MAX, late, 0);
        CHECK(one.size() > 3 * 4096);  // several batches
        CHECK(logged(path, 0, late, 0) == one);
        for (long long fail : {1LL, 4000LL, 4097LL, 9000LL, 1000000LL}) {
            CAPTURE(fail);
            auto seq = logged(path, SIZE_MAX, late, fail);
            CHECK(logged(path, 0, late, fail) == seq);
        }
        // --strict: the walker's own error, after what the handler got before it.
        auto strict = logged(path, SIZE_MAX, late, 0, true);
        CHECK(strict.back().find("error 65") == 0);
        CHECK(logged(path, 0, late, 0, true) == strict);
    }
}
