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

}  // namespace splice::formats
