#include <splice/formats/svg_reader.hpp>

#include <memory>
#include <string_view>

#include "svg_internal.hpp"

namespace splice::formats {

void read_svg(LineReader& in, const SvgOptions& options, CurveHandler& handler) {
    auto w = std::make_unique<svg::Walker>(in, options);
    w->geometry(handler);
}

void convert_svg(LineReader& in, const SvgOptions& options, Output& out) {
    auto w = std::make_unique<svg::Walker>(in, options);
    w->document(out);
}

namespace {

// Takes the geometry and drops it: check_svg wants the reading's warnings.
class Discard : public CurveHandler {
public:
    void begin_curve(const CurveInfo&) override {}
    void end_curve() override {}
    void segment(const CubicBezier&) override {}
};

}  // namespace

std::string check_svg(LineReader& in, const SvgOptions& options) {
    std::string prepared;
    auto w = std::make_unique<svg::Walker>(in, options, &prepared);
    Discard discard;
    w->geometry(discard);
    return prepared;
}

}  // namespace splice::formats
