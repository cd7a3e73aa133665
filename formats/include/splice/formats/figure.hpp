// Figure: what a .pts file says about the whole picture rather than a curve
// (`title`, `xlabel`, `ylabel`, `legend`, `text`, `font`, `font-size`,
// `marker-size`, `label-size`, `palette`, `theme`), as plain data. The .pts reader hands it to its
// CurveHandler once, after the last curve (CurveHandler::figure); render's
// build_scene lays it out (scene.hpp); convert's SVG does not draw it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <string_view>

#include <splice/choices.hpp>
#include <splice/formats/length.hpp>
#include <splice/vec2.hpp>

namespace splice::formats {

// A font size (font-size, label-size) or a marker size (marker-size): a
// positive length (length.hpp) up to 10000 px, a bare number px ("12pt",
// "3.5mm", "16px", "16"); nullopt for anything else.
std::optional<Length> parse_font_size(std::string_view text);

// Where a text's anchor point is on the text (TikZ's anchor names): `west`
// starts the text at the point, `north-east` puts its top right corner there.
enum class TextAnchor { center, north, south, east, west, north_east, north_west, south_east, south_west };
inline constexpr Choice<TextAnchor> kTextAnchorChoices[] = {
    {"center", TextAnchor::center},         {"north", TextAnchor::north},
    {"south", TextAnchor::south},           {"east", TextAnchor::east},
    {"west", TextAnchor::west},             {"north-east", TextAnchor::north_east},
    {"north-west", TextAnchor::north_west}, {"south-east", TextAnchor::south_east},
    {"south-west", TextAnchor::south_west}};

// best: the corner whose box covers the fewest samples of what is drawn
// (matplotlib's loc="best"), the first of top-right, top-left, bottom-left,
// bottom-right on a tie.
enum class LegendCorner { top_right, top_left, bottom_right, bottom_left, best };
inline constexpr Choice<LegendCorner> kLegendCornerChoices[] = {{"top-right", LegendCorner::top_right},
                                                                {"top-left", LegendCorner::top_left},
                                                                {"bottom-right", LegendCorner::bottom_right},
                                                                {"bottom-left", LegendCorner::bottom_left},
                                                                {"best", LegendCorner::best}};

// automatic: dark when the background (-b) is opaque enough and dark (relative luminance below 0.4).
enum class Theme { automatic, light, dark };
inline constexpr Choice<Theme> kThemeChoices[] = {{"auto", Theme::automatic}, {"light", Theme::light}, {"dark", Theme::dark}};

// Named colour cycles: `palette tab10` (matplotlib's default cycle), `palette none`.
enum class Palette { none, tab10 };
inline constexpr Choice<Palette> kPaletteChoices[] = {{"none", Palette::none}, {"tab10", Palette::tab10}};

struct FigureNote {  // `text X Y "…" [ANCHOR]`
    Vec2 at;
    std::string text;
    TextAnchor anchor = TextAnchor::center;
};

struct Figure {
    std::optional<std::string> title, xlabel, ylabel;  // "" (written `title ""`) clears an option's
    std::optional<LegendCorner> legend;                // set: draw the legend of the named curves there
    std::vector<FigureNote> notes;
    std::optional<std::string> font;                   // a fontconfig name ("Latin Modern Roman", "DejaVu Sans:bold")
    std::string font_where;                            // "FILE:LINE:COL" of the `font` directive, for its errors
    std::optional<Length> font_size;
    // --show's lecture elements: marker-size is a joint square's side (the
    // control-point dots, handles and construction lines scale with it;
    // default 6 pt, 8 px), label-size the font size of --show labels
    // (default 9 pt, 12 px).
    std::optional<Length> marker_size, label_size;
    std::optional<Palette> palette;                    // the i-th curve without a stroke takes the cycle's i-th colour
    std::optional<Theme> theme;
};

}  // namespace splice::formats
