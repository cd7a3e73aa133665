#include <splice/formats/figure.hpp>

namespace splice::formats {

std::optional<Length> parse_font_size(std::string_view text) {
    auto l = parse_length(text, LengthUnit::px);
    if (!l || !(l->value > 0) || !(l->px() <= 1e4)) return std::nullopt;
    return l;
}

}  // namespace splice::formats
