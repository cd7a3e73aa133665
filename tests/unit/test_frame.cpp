// Framing shared by the SVG writer and the renderer.
#include <doctest/doctest.h>

#include <cmath>

#include <splice/frame.hpp>

using namespace splice;

namespace {
Rect box(double x0, double y0, double x1, double y1) {
    Rect r;
    r.add(Vec2{x0, y0});
    r.add(Vec2{x1, y1});
    return r;
}
}  // namespace

TEST_CASE("default margin is 5 % of the larger side; explicit margins are kept") {
    Frame f = frame_for(box(0, 0, 200, 100));
    CHECK(f.x == -10);
    CHECK(f.y == -10);
    CHECK(f.width == 220);
    CHECK(f.height == 120);
    Frame g = frame_for(box(0, 0, 200, 100), 0.0);
    CHECK(g.width == 200);
    CHECK(g.height == 100);
}

TEST_CASE("degenerate bounds: a point, a horizontal line") {
    Frame p = frame_for(box(5, 5, 5, 5));
    CHECK(p.x == 4);
    CHECK(p.width == 2);
    Frame l = frame_for(box(0, 3, 10, 3));
    CHECK(l.height == doctest::Approx(1.0));
    Frame z = frame_for(box(5, 5, 5, 5), 0.0);
    CHECK(z.width == 1);  // never a zero-size picture
}

TEST_CASE("frames of a few subnormals are finite and not empty") {
    for (double s : {1e-300, 1e-310, 5e-324, 1e-10, 7.0, 99.0}) {
        Frame f = frame_for(box(0, 0, s, s));
        CAPTURE(s);
        CHECK(f.is_finite());
        CHECK(f.width > 0);
        CHECK(f.height > 0);
    }
}
