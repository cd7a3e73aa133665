#include <splice/formats/figure.hpp>

#include <splice/ascii.hpp>
#include <splice/formats/pts_reader.hpp>

namespace splice::formats {

double TextSize::px(double dpi) const {
    switch (unit) {
    case Unit::px: return value;
    case Unit::pt: return value * dpi / 72;
    case Unit::mm: return value * dpi / 25.4;
    case Unit::cm: return value * dpi / 2.54;
    case Unit::in: return value * dpi;
    }
    return value;
}

std::optional<TextSize> parse_text_size(std::string_view text) {
    static constexpr Choice<TextSize::Unit> units[] = {{"px", TextSize::Unit::px}, {"pt", TextSize::Unit::pt},
                                                       {"mm", TextSize::Unit::mm}, {"cm", TextSize::Unit::cm},
                                                       {"in", TextSize::Unit::in}};
    TextSize s;
    std::string_view number = text;
    if (text.size() > 2) {
        if (auto u = parse_choice(units, text.substr(text.size() - 2), true)) {
            s.unit = *u;
            number = text.substr(0, text.size() - 2);
        }
    }
    auto v = parse_number(number);
    if (!v || !(*v > 0) || *v > 1e4) return std::nullopt;
    s.value = *v;
    return s;
}

}  // namespace splice::formats
