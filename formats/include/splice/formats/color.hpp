// Colors for rendering: the spellings `splice render` and the .pts style
// directives accept.
//
//   #rgb  #rgba  #rrggbb  #rrggbbaa   (hex digits, either case)
//   a CSS named color (CSS Color 4: "red", "cornflowerblue", "rebeccapurple",
//   "transparent"; case-insensitive)
//   rgb(255, 128, 0)  rgb(100% 50% 0%)  rgba(255, 0, 0, 0.5)  rgb(255 0 0 / 50%)
//   (CSS Color 4, as rsvg-convert -b takes them; out-of-range values clamp)
//   none  (only where the caller allows it: no paint at all)
// Components are straight (not premultiplied) in [0, 1].
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace splice::formats {

struct Color {
    double r = 0, g = 0, b = 0, a = 1;
    friend bool operator==(const Color&, const Color&) = default;
};

// nullopt when the text is not a color (and for "none": see parse_paint).
std::optional<Color> parse_color(std::string_view text);

// A paint is a color or "none" (alpha 0 → none). nullopt when neither.
struct Paint {
    bool none = false;
    Color color;
};
std::optional<Paint> parse_paint(std::string_view text);

// "#rrggbbaa" (or "#rrggbb" when opaque): how colors are written back.
std::string to_hex(const Color& c);

// The shortest spelling of an opaque colour whose components are whole
// bytes: "#rgb", "#rrggbb" or a CSS name shorter than both ("red", "tan");
// nullopt when `text` is not such a colour (translucent, between bytes,
// "currentColor", a url, none).
std::optional<std::string> shortest_color(std::string_view text);

}  // namespace splice::formats
