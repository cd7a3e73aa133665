#include <splice/formats/length.hpp>

#include <splice/ascii.hpp>
#include <splice/formats/pts_reader.hpp>

namespace splice::formats {

double Length::px(double px_per_inch) const {
    switch (unit) {
    case LengthUnit::input: return value;
    case LengthUnit::px: return value;
    case LengthUnit::pt: return value * px_per_inch / 72;
    case LengthUnit::mm: return value * px_per_inch / 25.4;
    case LengthUnit::cm: return value * px_per_inch / 2.54;
    case LengthUnit::in: return value * px_per_inch;
    }
    return value;
}

std::optional<Length> parse_length(std::string_view text, LengthUnit bare) {
    struct Suffix {
        std::string_view name;
        LengthUnit unit;
    };
    static constexpr Suffix units[] = {{"px", LengthUnit::px}, {"pt", LengthUnit::pt}, {"mm", LengthUnit::mm},
                                       {"cm", LengthUnit::cm}, {"in", LengthUnit::in}};
    Length l{0, bare};
    std::string_view number = text;
    if (text.size() > 2) {
        std::string_view tail = text.substr(text.size() - 2);
        for (const Suffix& s : units)
            if (ascii_iequals(tail, s.name)) {
                number = text.substr(0, text.size() - 2);
                l.unit = s.unit;
                break;
            }
    }
    auto v = parse_number(number);
    if (!v) return std::nullopt;
    l.value = *v;
    return l;
}

}  // namespace splice::formats
