// Catmull-Rom through the points read from stdin ("x y" per line), as cubic
// Bézier segments, one per line: "x0 y0 x1 y1 x2 y2 x3 y3", numbers in their
// shortest exact form. The same as `splice convert --to bezier`, through the
// library: splice::curves converts, splice::formats formats the numbers.
#include <cstdio>
#include <iostream>
#include <string>

#include <splice/basis.hpp>
#include <splice/cubic_bezier.hpp>
#include <splice/formats/number.hpp>

namespace {

class Print : public splice::SegmentSink {
public:
    void segment(const splice::CubicBezier& c) override {
        std::string line;
        for (splice::Vec2 p : {c.p0, c.p1, c.p2, c.p3}) {
            for (double v : {p.x, p.y}) {
                char buf[splice::formats::kMaxNumberChars];
                if (!line.empty()) line += ' ';
                line.append(buf, splice::formats::format_number(buf, v));
            }
        }
        std::puts(line.c_str());
    }
};

int fail(const splice::Diagnostic& d) {
    std::fprintf(stderr, "catmull_rom: %s\n", d.message.c_str());
    return 65;
}

}  // namespace

int main() {
    const splice::BasisSpec* spec = splice::find_basis("catmull-rom");
    splice::BasisParams params;  // tension 0.5, the ends interpolated
    if (auto d = splice::validate(*spec, params)) return fail(*d);
    Print sink;
    auto converter = splice::make_converter(*spec, params, sink);
    double xy[2];
    while (std::cin >> xy[0] >> xy[1])
        if (auto d = converter->push(xy)) return fail(*d);
    if (!std::cin.eof()) {
        std::fprintf(stderr, "catmull_rom: stdin: expected numbers, two per point\n");
        return 65;
    }
    if (auto d = converter->finish()) return fail(*d);
}
