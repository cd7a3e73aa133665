// libFuzzer target: the SVG reader, both ways (geometry, and the document
// rewritten). Invariants: no crash or hang; failures are formats::Error with
// a one-line message and exit status 65; geometry is finite.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <splice/formats/errors.hpp>
#include <splice/formats/input.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/svg_reader.hpp>

namespace {

class Checker final : public splice::formats::CurveHandler {
public:
    void begin_curve(const splice::formats::CurveInfo&) override {}
    void segment(const splice::CubicBezier& c) override {
        for (splice::Vec2 p : {c.p0, c.p1, c.p2, c.p3})
            if (!std::isfinite(p.x) || !std::isfinite(p.y)) std::abort();
    }
    void end_curve() override {}
};

void check_error(const splice::formats::Error& e) {
    std::string m = e.what();
    if (m.empty() || m.find('\n') != std::string::npos) std::abort();
    if (e.exit_code() != splice::formats::kExitData) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    splice::formats::SvgOptions o;
    o.warn = [](const std::string& w) {
        if (w.find('\n') != std::string::npos) std::abort();
    };
    try {
        splice::formats::LineReader in("fuzz.svg", text);
        Checker c;
        splice::formats::read_svg(in, o, c);
    } catch (const splice::formats::Error& e) {
        check_error(e);
    }
    try {
        splice::formats::LineReader in("fuzz.svg", text);
        splice::formats::Output out("/dev/null", false);
        splice::formats::convert_svg(in, o, out);
    } catch (const splice::formats::Error& e) {
        check_error(e);
    }
    return 0;
}
