// Writers: exact bytes of each format, shortest round-trip numbers, precision,
// multi-subpath paths, and the SVG header patched in after the body.
#include <doctest/doctest.h>

#include <charconv>
#include <cstring>
#include <unistd.h>

#include <splice/formats/document.hpp>
#include <splice/formats/files.hpp>
#include <splice/formats/number.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/writers.hpp>

#include "support.hpp"

using namespace splice::formats;

namespace {

std::string write_as(OutputFormat f, const std::string& pts, int precision = 0) {
    test::TempDir dir;
    std::string in = dir.write("in.pts", pts);
    std::string out = dir.file("out");
    {
        LineReader r(in);
        Output o(out, is_streamable(f));
        WriterOptions wo;
        wo.precision = precision;
        auto w = make_writer(f, o, wo);
        read_pts(r, {}, *w);
        w->finish();
        o.commit();
    }
    return test::slurp(out);
}

std::string fmt(double v, int precision = 0) {
    char buf[kMaxNumberChars];
    return std::string(buf, format_number(buf, v, precision));
}

}  // namespace

TEST_CASE("numbers: shortest round trip, -0 as 0, precision in significant digits") {
    CHECK(fmt(0.1) == "0.1");
    CHECK(fmt(1.0 / 3) == "0.3333333333333333");
    CHECK(fmt(-0.0) == "0");
    CHECK(fmt(100) == "100");
    CHECK(fmt(1e21) == "1e+21");
    CHECK(fmt(1.0 / 3, 4) == "0.3333");
    CHECK(fmt(123456.0, 3) == "1.23e+05");
    CHECK(fmt(2.5, 17) == "2.5");
    // Round trip for random doubles.
    for (int i = 0; i < 10000; ++i) {
        double v = test::uniform(-1e6, 1e6) * std::pow(10.0, test::uniform(-30, 30));
        std::string s = fmt(v);
        double back = 0;
        std::from_chars(s.data(), s.data() + s.size(), back);
        CHECK(back == v);
    }
}

TEST_CASE("bezier text: one cubic per line, a blank line between curves") {
    std::string s = write_as(OutputFormat::bezier, "basis bezier\n0 0\n3 3\n6 0\ncurve b\nbasis bezier\n0 0\n1 1\n2 2\n3 3\n");
    CHECK(s == "0 0 2 2 4 2 6 0\n\n0 0 1 1 2 2 3 3\n");  // quadratic elevated: V1 = (P0 + 2P1)/3
}

TEST_CASE("path data: one line per curve, closed curves end in Z, lines stay lines") {
    std::string s = write_as(OutputFormat::path,
                             "curve a\nbasis bezier-spline\ndegree 1\nclosed\n0 0\n4 0\n4 4\ncurve c\nbasis bezier\n0 0\n1 2\n2 0\n3 3\n");
    CHECK(s == "M0 0 L4 0 L4 4 L0 0 Z\nM0 0 C1 2 2 0 3 3\n");
}

TEST_CASE("json: curves with names, bases, closed flags and segments") {
    std::string s = write_as(OutputFormat::json, "curve \"q\"\nbasis bezier\n0 0\n1 1\n2 2\n3 3\n");
    CHECK(s == "{\"schema\": \"splice.curves/1\", \"curves\": [\n  {\"name\": \"\\\"q\\\"\", \"basis\": \"bezier\", \"closed\": false, \"segments\": [\n"
               "    [0,0,1,1,2,2,3,3]\n  ]}\n]}\n");
}

TEST_CASE("svg: a valid document framed by the tight bounds plus a 5 % margin, 512 px on its larger side, whole px") {
    std::string s = write_as(OutputFormat::svg, "curve a<b\nbasis bezier\n0 0\n0 100\n200 100\n200 0\n");
    CHECK(s.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" "
                  "width=\"512\" height=\"222\" viewBox=\"-10 -10 220 95.3906\">\n<g fill=\"none\" stroke=\"#000000\" "
                  "stroke-width=\"0.859375\" stroke-linecap=\"round\" stroke-linejoin=\"round\">",
                  0) == 0);
    CHECK(s.find("<path id=\"a&lt;b\" d=\"M0 0 C0 100 200 100 200 0\"/>\n</g>\n</svg>\n") != std::string::npos);
}

TEST_CASE("svg: a y-up file flips y about the frame's middle") {
    std::string s = write_as(OutputFormat::svg, "y-up\nbasis bezier\n0 0\n0 100\n200 100\n200 0\n");
    // viewBox -10 -10 220 95.3906 (95 grown to 222 whole px): y' = 2·(-10) + 95.3906 - y.
    CHECK(s.find("stroke-linejoin=\"round\" transform=\"matrix(1 0 0 -1 0 75.3906)\">") != std::string::npos);
}

TEST_CASE("svg of small coordinates gets a visible stroke: 1.5 pt = 2 px over the scale") {
    std::string s = write_as(OutputFormat::svg, "basis bezier\n0 0\n1 1\n");
    CHECK(s.find("stroke-width=\"0.004296875\"") != std::string::npos);  // 2 · 1.1 / 512
}

TEST_CASE("precision option writes N significant digits") {
    std::string s = write_as(OutputFormat::bezier, "basis bspline\nends free\n0 0\n1 0\n1 1\n0 1\n", 4);
    CHECK(s == "0.8333 0.1667 1 0.3333 1 0.6667 0.8333 0.8333\n");
}

TEST_CASE("multi-subpath curves write one M per subpath and Z per closed one") {
    Document doc;
    DocumentBuilder b(doc);
    splice::formats::CurveInfo info;
    info.basis = splice::find_basis("bezier");
    info.params.closed = true;
    b.begin_curve(info);
    b.line({0, 0}, {1, 0});
    b.line({1, 0}, {0, 0});
    b.next_subpath(false);
    b.segment({{5, 5}, {6, 6}, {7, 6}, {8, 5}});
    b.end_curve();
    test::TempDir dir;
    std::string out = dir.file("o.path");
    {
        Output o(out, true);
        auto w = make_writer(OutputFormat::path, o, {});
        replay(doc, *w);
        w->finish();
        o.commit();
    }
    CHECK(test::slurp(out) == "M0 0 L1 0 L0 0 Z M5 5 C6 6 7 6 8 5\n");
}

TEST_CASE("formats from names and extensions") {
    CHECK(parse_format("json") == OutputFormat::json);
    CHECK(!parse_format("png"));
    CHECK(format_for_path("a/b.svg") == OutputFormat::svg);
    CHECK(format_for_path("x.bezier") == OutputFormat::bezier);
    CHECK(format_for_path("x.txt") == OutputFormat::bezier);
    CHECK(format_for_path("x.d") == OutputFormat::path);
    CHECK(!format_for_path("x.png"));
}

TEST_CASE("Output: nothing appears before commit, the temporary goes on destruction") {
    test::TempDir dir;
    std::string target = dir.file("t.svg");
    {
        Output o(target, true);
        o.write("partial");
        CHECK(dir.list().size() == 1);  // the temporary only
        CHECK(dir.list()[0] != "t.svg");
    }
    CHECK(dir.list().empty());
    dir.write("t.svg", "old");
    {
        Output o(target, true);
        o.write("new");
    }
    CHECK(test::slurp(target) == "old");
    {
        Output o(target, true);
        o.write("new");
        o.commit();
    }
    CHECK(test::slurp(target) == "new");
    CHECK(dir.list().size() == 1);
}

TEST_CASE("Output: large streamable outputs flush through the buffer and patch still works") {
    test::TempDir dir;
    std::string target = dir.file("big");
    {
        Output o(target, false);
        o.write("HEAD");
        std::string chunk(1 << 16, 'x');
        for (int i = 0; i < 40; ++i) o.write(chunk);  // 2.5 MiB, past the 1 MiB buffer
        o.patch(0, "head");
        o.commit();
    }
    std::string s = test::slurp(target);
    CHECK(s.size() == 4 + 40 * 65536);
    CHECK(s.substr(0, 4) == "head");
}

TEST_CASE("Output refuses the input as its target (64) and a directory (73), and makes a missing folder") {
    test::TempDir dir;
    std::string in = dir.write("in.pts", "0 0\n1 1\n");
    try {
        Output o(in, true, in);
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.exit_code() == 64);
    }
    try {
        Output o(dir.path(), true);
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.exit_code() == 73);
    }
    {
        Output o(dir.file("no/such/dir/x.svg"), true);
        o.write("x");
        o.commit();
    }
    CHECK(test::slurp(dir.file("no/such/dir/x.svg")) == "x");
    dir.write("file", "");
    try {
        Output o(dir.file("file/x.svg"), true);  // its folder is a file
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.exit_code() == 73);
    }
}

TEST_CASE("CommitGroup: outputs committed together or not at all") {
    test::TempDir dir;
    {
        CommitGroup group;
        CommitGroup::Scope scope(group);
        Output a(dir.file("a.txt"), true), b(dir.file("b.txt"), true);
        a.write("a");
        b.write("b");
        a.commit();
        b.commit();
        CHECK(dir.list().size() == 2);  // two temporaries, no target yet
        for (const auto& name : dir.list()) CHECK(name[0] == '.');
    }  // never committed: both removed
    CHECK(dir.list().empty());
    {
        CommitGroup group;
        {
            CommitGroup::Scope scope(group);
            Output a(dir.file("a.txt"), true);
            a.write("a");
            a.commit();
        }
        Output outside(dir.file("c.txt"), true);  // opened with no Scope: committed by itself
        outside.write("c");
        outside.commit();
        CHECK(test::slurp(dir.file("c.txt")) == "c");
        CHECK_FALSE(file_exists(dir.file("a.txt")));
        group.commit();
    }
    CHECK(test::slurp(dir.file("a.txt")) == "a");
    CHECK(dir.list().size() == 2);
}

TEST_CASE("same_file: by device and inode, by resolved path for files not yet there") {
    test::TempDir dir;
    std::string a = dir.write("a.txt", "a");
    REQUIRE(symlink(a.c_str(), dir.file("link").c_str()) == 0);
    CHECK(splice::formats::same_file(a, dir.file("link")));
    CHECK(splice::formats::same_file(a, dir.path() + "/./a.txt"));
    CHECK(splice::formats::same_file(dir.file("new/x.png"), dir.path() + "/new/../new/x.png"));
    CHECK_FALSE(splice::formats::same_file(dir.file("new/x.png"), dir.file("new/y.png")));
    CHECK_FALSE(splice::formats::same_file(a, dir.file("new/x.png")));
    CHECK_FALSE(splice::formats::same_file("-", "-"));
}

TEST_CASE("PathDataOut: one command per call, one space between, as the SVG rewrite writes d") {
    test::TempDir dir;
    std::string out = dir.file("o.d");
    {
        Output o(out, true);
        PathDataOut d(o, 0);
        d.move_to({0, 0});
        d.move_to({1, 1});  // a lone move is written: the rewrite keeps what the data says
        d.line_to({2, 0.5});
        d.cubic_to({3, 3}, {4, 4}, {5, 0});
        d.close();
        d.close();
        d.restart();
        o.put('|');
        d.line_to({-1e-7, 1e21});
        o.commit();
    }
    CHECK(test::slurp(out) == "M0 0 M1 1 L2 0.5 C3 3 4 4 5 0 Z Z|L-1e-07 1e+21");
}
