#include <splice/formats/shapes.hpp>

#include <algorithm>
#include <cmath>

#include <splice/circle.hpp>
#include <splice/formats/errors.hpp>

namespace splice::formats {
namespace {

struct Collect final : SegmentSink {
    std::vector<CubicBezier> cubics;
    void segment(const CubicBezier& c) override { cubics.push_back(c); }
};

}  // namespace

void write_shape(const Shape& s, const std::string& option, CurveHandler& h) {
    const std::vector<double>& v = s.values;
    for (double x : v)
        if (!std::isfinite(x)) throw Error(kExitUsage, option + ": values must be finite numbers");
    std::vector<Vec2> points;
    Vec2 c{v.at(0), v.at(1)};
    double rx = v.at(2), ry = s.kind == Shape::ellipse ? v.at(3) : v.at(2);
    if (!(rx > 0) || !(ry > 0)) throw Error(kExitUsage, option + ": the radius must be positive");
    bool closed = s.kind != Shape::arc;
    switch (s.kind) {
    case Shape::circle: points = circle_points(c, rx); break;
    case Shape::ellipse: points = ellipse_points(c, rx, ry); break;
    case Shape::arc: {
        double sweep = v.at(4) - v.at(3);
        if (sweep == 0 || std::fabs(sweep) > 360)
            throw Error(kExitUsage, option + ": the sweep end − start must be non-zero and at most 360 degrees");
        points = arc_points(c, rx, v.at(3), v.at(4));
        break;
    }
    }
    const BasisSpec* spec = find_basis("bezier-spline");
    CurveInfo info;
    info.name = s.kind == Shape::circle ? "circle" : s.kind == Shape::ellipse ? "ellipse" : "arc";
    info.basis = spec;
    info.params.closed = closed;
    Collect cubics;
    auto conv = make_converter(*spec, info.params, cubics);
    for (Vec2 p : points) {
        double r[2] = {p.x, p.y};
        if (conv->push(r)) throw Error(kExitUsage, option + ": the values are too large");
    }
    if (conv->finish()) throw Error(kExitUsage, option + ": the values are too large");
    h.begin_curve(info);
    for (Vec2 p : points) {
        double r[2] = {p.x, p.y};
        h.control_point(r);
    }
    for (const CubicBezier& q : cubics.cubics) h.segment(q);
    Accuracy a;
    a.tolerance = kQuarterCircleRadialError * std::max(rx, ry);
    a.max_error = max_radial_deviation(cubics.cubics, c, rx, ry);
    a.fitted = static_cast<long long>(cubics.cubics.size());
    h.accuracy(a);
    h.end_curve();
}

}  // namespace splice::formats
