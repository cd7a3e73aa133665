// The .pts format contract: every rule and every error class, with the
// exact FILE:LINE:COL message.
#include <doctest/doctest.h>

#include "support.hpp"

using splice::formats::Overrides;
using test::error_of;
using test::read_text;

TEST_CASE("points: spaces, tabs, commas; comments; blank lines") {
    auto c = read_text("# header\n\n0 0\n1\t2  # trailing comment\n3,4\n 5 , 6 \n");
    REQUIRE(c.size() == 1);
    CHECK(c[0].points.size() == 4);
    CHECK(c[0].points[1] == std::vector<double>{1, 2});
    CHECK(c[0].points[2] == std::vector<double>{3, 4});
    CHECK(c[0].points[3] == std::vector<double>{5, 6});
    CHECK(c[0].info.basis->name == "catmull-rom");  // the default basis
}

TEST_CASE("CRLF, a BOM, no final newline") {
    auto c = read_text("\xEF\xBB\xBF" "basis bspline\r\n0 0\r\n1 1\r\n2 0\r\n3 1");
    REQUIRE(c.size() == 1);
    CHECK(c[0].info.basis->name == "bspline");
    CHECK(c[0].points.size() == 4);
    CHECK(c[0].points[3] == std::vector<double>{3, 1});
}

TEST_CASE("number forms: .5, 5., +1e1, -.5e-1, duplicates") {
    auto c = read_text(".5 5.\n+1e1 -.5e-1\n+1e1 -.5e-1\n");
    REQUIRE(c.size() == 1);
    CHECK(c[0].points[0] == std::vector<double>{0.5, 5});
    CHECK(c[0].points[1] == std::vector<double>{10, -0.05});
    CHECK(c[0].points.size() == 3);
}

TEST_CASE("directives before the first point are file defaults; curve lines scope the rest") {
    auto c = read_text(
        "basis catmull-rom\ntension 0.8\nclosed\n"
        "0 0\n1 0\n1 1\n"
        "curve second\nbasis bspline\n0 0\n1 0\n1 1\n2 2\n"
        "curve third one\nclosed false\nends free\n0 0\n1 0\n1 1\n2 1\n");
    REQUIRE(c.size() == 3);
    CHECK(c[0].info.name.empty());
    CHECK(c[0].info.params.tension == 0.8);
    CHECK(c[0].info.params.closed);
    CHECK(c[0].segments.size() == 3);
    CHECK(c[1].info.name == "second");
    CHECK(c[1].info.basis->name == "bspline");
    CHECK(c[1].info.params.closed);  // inherited from the file defaults
    CHECK(c[1].segments.size() == 4);
    CHECK(c[2].info.name == "third one");
    CHECK(c[2].info.basis->name == "catmull-rom");
    CHECK(!c[2].info.params.closed);
    CHECK(c[2].info.params.ends == splice::Ends::free);
    CHECK(c[2].segments.size() == 1);
}

TEST_CASE("a curve line before any point declares the first curve") {
    auto c = read_text("tension 1\ncurve a\nbasis bezier\n0 0\n1 1\n2 0\ncurve b\n0 0\n5 5\n");
    REQUIRE(c.size() == 2);
    CHECK(c[0].info.name == "a");
    CHECK(c[0].info.basis->name == "bezier");
    CHECK(c[1].info.basis->name == "catmull-rom");
    CHECK(c[1].info.params.tension == 1);
}

TEST_CASE("command-line overrides beat the file") {
    Overrides o;
    o.basis = "bspline";
    o.closed = true;
    o.tension = 0.25;
    auto c = read_text("basis bezier\nclosed false\n0 0\n1 0\n1 1\n", o);
    REQUIRE(c.size() == 1);
    CHECK(c[0].info.basis->name == "bspline");
    CHECK(c[0].info.params.closed);
    CHECK(c[0].info.params.tension == 0.25);
    CHECK(c[0].segments.size() == 3);
}

TEST_CASE("directive words are case-insensitive, closed takes boolean words") {
    auto c = read_text("BASIS BSpline\nClosed yes\n0 0\n1 0\n1 1\n");
    CHECK(c[0].info.basis->name == "bspline");
    CHECK(c[0].info.params.closed);
    c = read_text("closed off\n0 0\n1 0\n");
    CHECK(!c[0].info.params.closed);
}

TEST_CASE("errors: malformed numbers name line, column and token") {
    int status = 0;
    CHECK(error_of("0 0\n1.2.3 4\n", &status) == "t.pts:2:1: expected a number, found \"1.2.3\"");
    CHECK(status == 65);
    CHECK(error_of("0 0\n1 2x\n") == "t.pts:2:3: expected a number, found \"2x\"");
    CHECK(error_of("0 0\n1 0x1p3\n") == "t.pts:2:3: expected a number, found \"0x1p3\"");
    CHECK(error_of("0 0\n1 1,5\n") ==
          "t.pts:2:5: expected 2 numbers per point, found 3 (\"5\"); a decimal comma? write 1.5, not 1,5");
    CHECK(error_of("0 0\n1 2 3\n") == "t.pts:2:5: expected 2 numbers per point, found 3 (\"3\")");  // no comma, no hint
    CHECK(error_of("0 0\n  1e400 1\n") == "t.pts:2:3: number out of range, found \"1e400\"");
    CHECK(error_of("0 0\n1 -\n") == "t.pts:2:3: expected a number, found \"-\"");
}

TEST_CASE("errors: NaN and infinity are not numbers here") {
    CHECK(error_of("0 0\nnan 1\n") == "t.pts:2:1: expected a finite number, found \"nan\"");
    CHECK(error_of("0 0\n1 inf\n") == "t.pts:2:3: expected a finite number, found \"inf\"");
    CHECK(error_of("0 0\n1 -Infinity\n") == "t.pts:2:3: expected a finite number, found \"-Infinity\"");
    CHECK(error_of("0 0\nInf 2\n") == "t.pts:2:1: expected a finite number, found \"Inf\"");
}

TEST_CASE("errors: point arity and separators") {
    CHECK(error_of("0 0\n1\n") == "t.pts:2:2: expected 2 numbers per point, found 1");
    CHECK(error_of("0 0\n1 2 3\n") == "t.pts:2:5: expected 2 numbers per point, found 3 (\"3\")");
    CHECK(error_of("0 0\n1,,2\n") == "t.pts:2:3: unexpected ','");
    CHECK(error_of("0 0\n1 2,\n") == "t.pts:2:5: expected a number after ','");
    CHECK(error_of("0 0\n,1 2\n") == "t.pts:2:1: unexpected ','");
}

TEST_CASE("errors: directives") {
    CHECK(error_of("colour red\n0 0\n") == "t.pts:1:1: unknown directive \"colour\"");
    CHECK(error_of("basis nurbz\n0 0\n").rfind("t.pts:1:7: unknown basis \"nurbz\" (expected one of: bezier, ", 0) == 0);
    CHECK(error_of("tension\n") == "t.pts:1:8: directive \"tension\" needs a value");
    CHECK(error_of("tension 0.5 0.7\n") == "t.pts:1:13: unexpected \"0.7\" after \"tension\"");
    CHECK(error_of("tension nan\n0 0\n") == "t.pts:1:9: expected a finite number, found \"nan\"");
    CHECK(error_of("ends both\n") == "t.pts:1:6: expected interpolate or free, found \"both\"");
    CHECK(error_of("closed maybe\n") == "t.pts:1:8: expected true or false, found \"maybe\"");
    CHECK(error_of("degree 2.5\n") == "t.pts:1:8: expected an integer, found \"2.5\"");
    CHECK(error_of("degree 0\n") == "t.pts:1:8: degree must be between 1 and 64, found \"0\"");
    CHECK(error_of("0 0\n1 1\ntension 2\n") ==
          "t.pts:3:1: directive \"tension\" must come before the curve's first point (start a new curve with `curve`)");
}

TEST_CASE("errors: too few points and wrong counts point at the curve") {
    int status = 0;
    CHECK(error_of("# one point\n\n  5 5\n", &status) == "t.pts:3:3: catmull-rom needs at least 2 points, got 1");
    CHECK(status == 65);
    CHECK(error_of("curve a\n0 0\n1 1\ncurve b\nbasis bezier-spline\n0 0\n1 1\n2 2\n3 3\n4 4\n") ==
          "t.pts:4:1: bezier-spline of degree 3 needs 3k+1 points (4, 7, 10, …), got 5");
    CHECK(error_of("curve empty\ncurve full\n0 0\n1 1\n") == "t.pts:1:1: curve \"empty\" has no points");
    CHECK(error_of("0 0\n1 1\ncurve trailing\n") == "t.pts:3:1: curve \"trailing\" has no points");
    CHECK(error_of("# nothing\n\n") == "t.pts: no control points");
    CHECK(error_of("") == "t.pts: no control points");
}

TEST_CASE("errors: parameters point at their directive") {
    CHECK(error_of("basis bezier\nclosed\n0 0\n1 1\n") == "t.pts:2:1: bezier cannot be closed");
    CHECK(error_of("basis bezier-spline\ndegree 5\n0 0\n1 1\n") == "t.pts:2:8: bezier-spline degree must be 1, 2 or 3, got 5");
    std::string many = "basis bezier\n";
    for (int i = 0; i < 66; ++i) many += std::to_string(i) + " " + std::to_string(i % 3) + "\n";
    CHECK(error_of(many) ==
          "t.pts:67:1: bezier: degree above 64 (more than 65 points) is not supported; use bezier-spline or bspline for "
          "long point lists");
    CHECK(error_of("tension 4\n-1.7e308 0\n0 0\n1.7e308 0\n0 1\n").find("overflow") != std::string::npos);
}

TEST_CASE("errors: a bad override is a usage error") {
    Overrides o;
    o.tension = std::nan("");
    int status = 0;
    CHECK(error_of("0 0\n1 1\n", &status, o) == "--tension: tension must be a finite number");
    CHECK(status == 64);
}

TEST_CASE("columns count code points, and long tokens are shortened in messages") {
    CHECK(error_of("0 0 # ünïcödé\n1 é\n") == "t.pts:2:3: expected a number, found \"é\"");
    CHECK(error_of("0 0\n# ünï\n\xC3\xA9\xC3\xA9 1 x\n") == "t.pts:3:1: expected a number, found \"éé\"");
    std::string longtok(100, '7');
    longtok += "x";
    std::string m = error_of("0 0\n1 " + longtok + "\n");
    CHECK(m.rfind("t.pts:2:3: expected a number, found \"7777777777", 0) == 0);
    CHECK(m.find("…\"") != std::string::npos);
    CHECK(m.size() < 100);
    CHECK(error_of("0 0\n1 \x01\x02\n") == "t.pts:2:3: expected a number, found \"\\x01\\x02\"");
}

TEST_CASE("missing input is exit 66") {
    try {
        splice::formats::LineReader in("/nonexistent/dir/x.pts");
        FAIL("no error");
    } catch (const splice::formats::Error& e) {
        CHECK(e.exit_code() == 66);
        CHECK(std::string(e.what()) == "/nonexistent/dir/x.pts: cannot open: No such file or directory");
    }
}

TEST_CASE("parse_number is exactly the reader's number grammar") {
    using splice::formats::parse_number;
    CHECK(parse_number("1") == 1.0);
    CHECK(parse_number("-0.25") == -0.25);
    CHECK(parse_number("+.5") == 0.5);
    CHECK(parse_number("5.") == 5.0);
    CHECK(parse_number("1E3") == 1000.0);
    CHECK(!parse_number(""));
    CHECK(!parse_number("+"));
    CHECK(!parse_number("++1"));
    CHECK(!parse_number("nan"));
    CHECK(!parse_number("inf"));
    CHECK(!parse_number("0x10"));
    CHECK(!parse_number("1e400"));
    CHECK(!parse_number("1,5"));
    CHECK(!parse_number("1e"));
    CHECK(!parse_number("."));
}

TEST_CASE("the directives' help (the man page's list) names the reader's own directives, in its order") {
    auto help = splice::formats::pts_directive_help();
    auto names = splice::formats::pts_directive_names();
    REQUIRE(help.size() == names.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
        CAPTURE(names[i]);
        CHECK(help[i].name == names[i]);
        CHECK(!help[i].values.empty());
        CHECK(!help[i].meaning.empty());
    }
}
