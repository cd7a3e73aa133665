// Length: a size with a unit, for pens, dash lengths, marker and label sizes
// and the picture's printed size, in `.pts` directives and on the command
// line alike (one parser, parse_length, used everywhere).
//
// Units: px, pt, mm, cm, in are output units, at 96 px per inch (CSS's and
// rsvg-convert's): 1 in = 96 px = 72 pt = 2.54 cm = 25.4 mm. A bare number
// keeps the meaning its place gave it before units existed: input units for
// widths and dashes (LengthUnit::input, scaled with the curves), px for -w/-h.
// A PNG pixel is 1 px; a PDF/PS/EPS page is px·72/96 pt (at --dpi 96), so
// `stroke-width 1pt` is 1 pt on paper.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace splice::formats {

enum class LengthUnit { input, px, pt, mm, cm, in };

constexpr double kPxPerInch = 96;

struct Length {
    double value = 0;
    LengthUnit unit = LengthUnit::input;
    // An output length (px, pt, mm, cm, in), fixed on the page whatever the coordinates.
    bool on_output() const { return unit != LengthUnit::input; }
    // In px at `px_per_inch` (96 unless a --dpi applies, as rsvg-convert's -w/-h);
    // an input length's value as it is.
    double px(double px_per_inch = kPxPerInch) const;
    // In user (input) units, at `px_per_unit` output px per input unit.
    double user(double px_per_unit) const { return on_output() ? px() / px_per_unit : value; }
};

// "2", "1.5pt", "0.3 mm" is not one token: the unit follows the number
// directly ("0.3mm"); units in any case. A bare number is `bare`. Numbers are
// .pts numbers (parse_number: finite decimals). nullopt for anything else.
std::optional<Length> parse_length(std::string_view text, LengthUnit bare = LengthUnit::input);

// "px, pt, mm, cm or in": what messages list.
constexpr std::string_view kLengthUnits = "px, pt, mm, cm or in";

// The default pen: matplotlib's 1.5 pt, whatever the coordinates.
constexpr double kDefaultPenPt = 1.5;
constexpr double kDefaultPenPx = kDefaultPenPt * kPxPerInch / 72;  // 2 px

}  // namespace splice::formats
