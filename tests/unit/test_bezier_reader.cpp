// The Bézier text reader and its detection.
#include <doctest/doctest.h>

#include <splice/formats/bezier_reader.hpp>
#include <splice/formats/document.hpp>

#include "support.hpp"

using namespace splice::formats;

TEST_CASE("detection: the first data line has exactly 8 numbers") {
    CHECK(looks_like_bezier("0 0 1 1 2 2 3 3\n"));
    CHECK(looks_like_bezier("# made by splice\n\n\xEF\xBB\xBF 0,0,1,1,2,2,3,3"));
    CHECK(looks_like_bezier("\xEF\xBB\xBF" "0 0 1 1 2 2 3 3\n"));
    CHECK_FALSE(looks_like_bezier("0 0\n1 1\n"));
    CHECK_FALSE(looks_like_bezier("basis bezier\n0 0 1 1 2 2 3 3\n"));
    CHECK_FALSE(looks_like_bezier("0 0 1 1 2 2 3\n"));
    CHECK_FALSE(looks_like_bezier("0 0 1 1 2 2 3 3 4\n"));
    CHECK_FALSE(looks_like_bezier("0 0 1 1 2 2 3 nan\n"));
    CHECK_FALSE(looks_like_bezier(""));
}

TEST_CASE("read_document: subpaths, closed loops and curves from Bézier text") {
    test::TempDir dir;
    std::string p = dir.write("a.bezier",
                              "0 0 1 1 2 1 3 0\n3 0 4 -1 5 -1 6 0\n9 9 9 9 9 9 9 9\n\n"
                              "0 0 1 0 1 1 0 1\n0 1 -1 1 -1 0 0 0\n");
    Document d = read_document(p, {});
    REQUIRE(d.curves.size() == 2);
    REQUIRE(d.curves[0].subpaths.size() == 2);  // the third segment does not start at (6, 0)
    CHECK(d.curves[0].subpaths[0].segments.size() == 2);
    CHECK_FALSE(d.curves[0].subpaths[0].closed);
    CHECK(d.curves[1].subpaths[0].closed);       // ends where it starts
    CHECK(d.curves[1].info.basis->name == "bezier-spline");
    CHECK(d.curves[0].subpaths[0].segments[1].c.p1 == splice::Vec2{4, -1});
    CHECK(d.curves[0].points.size() == 7 + 4);  // 3·2 + 1 for the first subpath, 3·1 + 1 for the second
    CHECK(d.curves[0].points[3] == std::vector<double>{3, 0});
}
