#include <splice/formats/color.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <splice/ascii.hpp>

namespace splice::formats {
namespace {

struct Named {
    const char* name;
    std::uint32_t rgb;
};

// CSS Color Module Level 4, §6.1 named colors (sorted, for binary search).
constexpr Named kNamed[] = {
    {"aliceblue", 0xf0f8ff}, {"antiquewhite", 0xfaebd7}, {"aqua", 0x00ffff}, {"aquamarine", 0x7fffd4},
    {"azure", 0xf0ffff}, {"beige", 0xf5f5dc}, {"bisque", 0xffe4c4}, {"black", 0x000000},
    {"blanchedalmond", 0xffebcd}, {"blue", 0x0000ff}, {"blueviolet", 0x8a2be2}, {"brown", 0xa52a2a},
    {"burlywood", 0xdeb887}, {"cadetblue", 0x5f9ea0}, {"chartreuse", 0x7fff00}, {"chocolate", 0xd2691e},
    {"coral", 0xff7f50}, {"cornflowerblue", 0x6495ed}, {"cornsilk", 0xfff8dc}, {"crimson", 0xdc143c},
    {"cyan", 0x00ffff}, {"darkblue", 0x00008b}, {"darkcyan", 0x008b8b}, {"darkgoldenrod", 0xb8860b},
    {"darkgray", 0xa9a9a9}, {"darkgreen", 0x006400}, {"darkgrey", 0xa9a9a9}, {"darkkhaki", 0xbdb76b},
    {"darkmagenta", 0x8b008b}, {"darkolivegreen", 0x556b2f}, {"darkorange", 0xff8c00}, {"darkorchid", 0x9932cc},
    {"darkred", 0x8b0000}, {"darksalmon", 0xe9967a}, {"darkseagreen", 0x8fbc8f}, {"darkslateblue", 0x483d8b},
    {"darkslategray", 0x2f4f4f}, {"darkslategrey", 0x2f4f4f}, {"darkturquoise", 0x00ced1}, {"darkviolet", 0x9400d3},
    {"deeppink", 0xff1493}, {"deepskyblue", 0x00bfff}, {"dimgray", 0x696969}, {"dimgrey", 0x696969},
    {"dodgerblue", 0x1e90ff}, {"firebrick", 0xb22222}, {"floralwhite", 0xfffaf0}, {"forestgreen", 0x228b22},
    {"fuchsia", 0xff00ff}, {"gainsboro", 0xdcdcdc}, {"ghostwhite", 0xf8f8ff}, {"gold", 0xffd700},
    {"goldenrod", 0xdaa520}, {"gray", 0x808080}, {"green", 0x008000}, {"greenyellow", 0xadff2f},
    {"grey", 0x808080}, {"honeydew", 0xf0fff0}, {"hotpink", 0xff69b4}, {"indianred", 0xcd5c5c},
    {"indigo", 0x4b0082}, {"ivory", 0xfffff0}, {"khaki", 0xf0e68c}, {"lavender", 0xe6e6fa},
    {"lavenderblush", 0xfff0f5}, {"lawngreen", 0x7cfc00}, {"lemonchiffon", 0xfffacd}, {"lightblue", 0xadd8e6},
    {"lightcoral", 0xf08080}, {"lightcyan", 0xe0ffff}, {"lightgoldenrodyellow", 0xfafad2}, {"lightgray", 0xd3d3d3},
    {"lightgreen", 0x90ee90}, {"lightgrey", 0xd3d3d3}, {"lightpink", 0xffb6c1}, {"lightsalmon", 0xffa07a},
    {"lightseagreen", 0x20b2aa}, {"lightskyblue", 0x87cefa}, {"lightslategray", 0x778899}, {"lightslategrey", 0x778899},
    {"lightsteelblue", 0xb0c4de}, {"lightyellow", 0xffffe0}, {"lime", 0x00ff00}, {"limegreen", 0x32cd32},
    {"linen", 0xfaf0e6}, {"magenta", 0xff00ff}, {"maroon", 0x800000}, {"mediumaquamarine", 0x66cdaa},
    {"mediumblue", 0x0000cd}, {"mediumorchid", 0xba55d3}, {"mediumpurple", 0x9370db}, {"mediumseagreen", 0x3cb371},
    {"mediumslateblue", 0x7b68ee}, {"mediumspringgreen", 0x00fa9a}, {"mediumturquoise", 0x48d1cc},
    {"mediumvioletred", 0xc71585}, {"midnightblue", 0x191970}, {"mintcream", 0xf5fffa}, {"mistyrose", 0xffe4e1},
    {"moccasin", 0xffe4b5}, {"navajowhite", 0xffdead}, {"navy", 0x000080}, {"oldlace", 0xfdf5e6},
    {"olive", 0x808000}, {"olivedrab", 0x6b8e23}, {"orange", 0xffa500}, {"orangered", 0xff4500},
    {"orchid", 0xda70d6}, {"palegoldenrod", 0xeee8aa}, {"palegreen", 0x98fb98}, {"paleturquoise", 0xafeeee},
    {"palevioletred", 0xdb7093}, {"papayawhip", 0xffefd5}, {"peachpuff", 0xffdab9}, {"peru", 0xcd853f},
    {"pink", 0xffc0cb}, {"plum", 0xdda0dd}, {"powderblue", 0xb0e0e6}, {"purple", 0x800080},
    {"rebeccapurple", 0x663399}, {"red", 0xff0000}, {"rosybrown", 0xbc8f8f}, {"royalblue", 0x4169e1},
    {"saddlebrown", 0x8b4513}, {"salmon", 0xfa8072}, {"sandybrown", 0xf4a460}, {"seagreen", 0x2e8b57},
    {"seashell", 0xfff5ee}, {"sienna", 0xa0522d}, {"silver", 0xc0c0c0}, {"skyblue", 0x87ceeb},
    {"slateblue", 0x6a5acd}, {"slategray", 0x708090}, {"slategrey", 0x708090}, {"snow", 0xfffafa},
    {"springgreen", 0x00ff7f}, {"steelblue", 0x4682b4}, {"tan", 0xd2b48c}, {"teal", 0x008080},
    {"thistle", 0xd8bfd8}, {"tomato", 0xff6347}, {"turquoise", 0x40e0d0}, {"violet", 0xee82ee},
    {"wheat", 0xf5deb3}, {"white", 0xffffff}, {"whitesmoke", 0xf5f5f5}, {"yellow", 0xffff00},
    {"yellowgreen", 0x9acd32},
};

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

Color from_rgb(std::uint32_t rgb) {
    return {((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0, (rgb & 0xff) / 255.0, 1};
}

std::optional<Color> parse_hex(std::string_view h) {
    int d[8];
    for (std::size_t i = 0; i < h.size(); ++i)
        if ((d[i] = hex_digit(h[i])) < 0) return std::nullopt;
    if (h.size() == 3 || h.size() == 4) {
        // #rgb: each digit doubled (#f80 = #ff8800).
        Color c{d[0] * 17 / 255.0, d[1] * 17 / 255.0, d[2] * 17 / 255.0, 1};
        if (h.size() == 4) c.a = d[3] * 17 / 255.0;
        return c;
    }
    if (h.size() == 6 || h.size() == 8) {
        Color c{(d[0] * 16 + d[1]) / 255.0, (d[2] * 16 + d[3]) / 255.0, (d[4] * 16 + d[5]) / 255.0, 1};
        if (h.size() == 8) c.a = (d[6] * 16 + d[7]) / 255.0;
        return c;
    }
    return std::nullopt;
}

bool is_blank(char c) { return c == ' ' || c == '\t'; }

// One CSS number, optionally a percentage: "255", "12.5", "50%", ".5".
// `percent` receives whether it had a '%'. Moves `s` past it.
std::optional<double> css_number(std::string_view& s, bool& percent) {
    std::size_t i = 0;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t digits = 0;
    while (i < s.size() && ((s[i] >= '0' && s[i] <= '9') || s[i] == '.')) ++i, ++digits;
    if (digits == 0) return std::nullopt;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        std::size_t j = i + 1;
        if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
        if (j < s.size() && s[j] >= '0' && s[j] <= '9') {
            i = j;
            while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
        }
    }
    std::string token(s.substr(0, i));
    char* end = nullptr;
    double v = std::strtod(token.c_str(), &end);
    if (end != token.c_str() + token.size() || !std::isfinite(v)) return std::nullopt;
    percent = i < s.size() && s[i] == '%';
    s.remove_prefix(i + (percent ? 1 : 0));
    return v;
}

void skip_blanks(std::string_view& s) {
    while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
}

// The arguments of a CSS colour function, 3 or 4 of them: separated by
// commas ("255, 0, 0, 0.5"), or by blanks with a slash before the fourth
// ("255 0 0 / 50%"). nullopt for any other arrangement.
std::optional<std::vector<std::string_view>> css_arguments(std::string_view args) {
    std::vector<std::string_view> out;
    bool commas = false, slash = false;
    skip_blanks(args);
    while (!args.empty()) {
        if (out.size() == 4) return std::nullopt;
        std::size_t i = 0;
        while (i < args.size() && !is_blank(args[i]) && args[i] != ',' && args[i] != '/') ++i;
        if (i == 0) return std::nullopt;
        out.push_back(args.substr(0, i));
        args.remove_prefix(i);
        skip_blanks(args);
        if (args.empty()) break;
        char sep = args.front();
        if (sep == ',') {
            if (out.size() == 1) commas = true;
            else if (!commas) return std::nullopt;
            if (out.size() == 4) return std::nullopt;
            args.remove_prefix(1);
        } else if (sep == '/') {
            if (commas || out.size() != 3) return std::nullopt;
            slash = true;
            args.remove_prefix(1);
        } else if (commas || out.size() == 3) {
            return std::nullopt;  // blank-separated needs '/' before the alpha
        }
        skip_blanks(args);
        if (args.empty()) return std::nullopt;  // a trailing separator
    }
    if (out.size() < 3 || (slash && out.size() != 4)) return std::nullopt;
    return out;
}

// One whole argument as a CSS number (css_number), nothing after it.
std::optional<double> css_argument(std::string_view a, bool& percent) {
    auto v = css_number(a, percent);
    if (!v || !a.empty()) return std::nullopt;
    return v;
}

// An alpha: 0-1 or a percentage, clamped.
std::optional<double> css_alpha(std::string_view a) {
    bool percent = false;
    auto v = css_argument(a, percent);
    if (!v) return std::nullopt;
    return std::clamp(percent ? *v / 100 : *v, 0.0, 1.0);
}

// CSS Color 4 rgb()/rgba() (the names are aliases): three channels, all
// numbers (0-255) or all percentages, then an optional alpha (0-1 or a
// percentage); separated by commas ("rgb(255, 0, 0, 0.5)") or by spaces
// with a slash before the alpha ("rgb(255 0 0 / 50%)"). Out-of-range values
// are clamped, as CSS says.
std::optional<Color> parse_rgb_function(std::string_view args) {
    auto a = css_arguments(args);
    if (!a) return std::nullopt;
    double v[4] = {0, 0, 0, 1};
    bool first_percent = false;
    for (std::size_t n = 0; n < 3; ++n) {
        bool percent = false;
        auto x = css_argument((*a)[n], percent);
        if (!x) return std::nullopt;
        if (n == 0) first_percent = percent;
        else if (percent != first_percent) return std::nullopt;
        v[n] = std::clamp(percent ? *x / 100 : *x / 255, 0.0, 1.0);
    }
    if (a->size() == 4) {
        auto alpha = css_alpha((*a)[3]);
        if (!alpha) return std::nullopt;
        v[3] = *alpha;
    }
    return Color{v[0], v[1], v[2], v[3]};
}

// CSS Color 4 hsl()/hsla() (aliases): a hue (a number of degrees, or an
// angle in deg, rad, grad or turn), saturation and lightness as percentages
// (or bare numbers on the same 0-100 scale), an optional alpha; the same
// separators as rgb(). Saturation and lightness are clamped to 0-100 %, the
// hue taken modulo 360°; converted to sRGB by CSS Color 4's hslToRgb.
std::optional<Color> parse_hsl_function(std::string_view args) {
    auto a = css_arguments(args);
    if (!a) return std::nullopt;
    std::string_view h = (*a)[0];
    double per_unit = 1;  // degrees per unit of the hue
    for (auto [unit, k] : {std::pair<std::string_view, double>{"deg", 1}, {"grad", 0.9}, {"rad", 180 / std::numbers::pi}, {"turn", 360}})
        if (h.size() > unit.size() && ascii_iequals(h.substr(h.size() - unit.size()), unit)) {
            h.remove_suffix(unit.size());
            per_unit = k;
            break;
        }
    bool percent = false;
    auto hue = css_argument(h, percent);
    if (!hue || percent) return std::nullopt;
    double sl[2];
    for (std::size_t n = 1; n < 3; ++n) {
        auto x = css_argument((*a)[n], percent);
        if (!x) return std::nullopt;
        sl[n - 1] = std::clamp(*x / 100, 0.0, 1.0);
    }
    double deg = std::fmod(*hue * per_unit, 360.0);
    if (deg < 0) deg += 360;
    if (!std::isfinite(deg)) return std::nullopt;
    auto f = [&](double n) {
        double k = std::fmod(n + deg / 30, 12.0);
        double amount = sl[0] * std::min(sl[1], 1 - sl[1]);
        return sl[1] - amount * std::max(-1.0, std::min({k - 3, 9 - k, 1.0}));
    };
    Color c{f(0), f(8), f(4), 1};
    if (a->size() == 4) {
        auto alpha = css_alpha((*a)[3]);
        if (!alpha) return std::nullopt;
        c.a = *alpha;
    }
    return c;
}

}  // namespace

std::optional<Color> parse_color(std::string_view text) {
    if (text.empty()) return std::nullopt;
    if (text[0] == '#') return parse_hex(text.substr(1));
    if (text.back() == ')') {
        std::string head = ascii_lower(text.substr(0, std::min<std::size_t>(text.find('('), text.size())));
        std::string_view args = text.substr(head.size() + 1, text.size() - head.size() - 2);
        if (head == "rgb" || head == "rgba") return parse_rgb_function(args);
        if (head == "hsl" || head == "hsla") return parse_hsl_function(args);
        return std::nullopt;
    }
    std::string name = ascii_lower(text);
    if (name == "transparent") return Color{0, 0, 0, 0};
    std::size_t lo = 0, hi = sizeof kNamed / sizeof kNamed[0];
    while (lo < hi) {
        std::size_t mid = (lo + hi) / 2;
        int c = name.compare(kNamed[mid].name);
        if (c == 0) return from_rgb(kNamed[mid].rgb);
        if (c < 0) hi = mid;
        else lo = mid + 1;
    }
    return std::nullopt;
}

std::optional<Paint> parse_paint(std::string_view text) {
    if (ascii_lower(text) == "none") return Paint{true, {}};
    auto c = parse_color(text);
    if (!c) return std::nullopt;
    return Paint{c->a == 0, *c};
}

std::string to_hex(const Color& c) {
    auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
    const char* digits = "0123456789abcdef";
    std::string s = "#";
    for (double v : {c.r, c.g, c.b, c.a}) {
        int b = byte(v);
        s += digits[b >> 4];
        s += digits[b & 15];
    }
    if (s.substr(7) == "ff") s.resize(7);
    return s;
}

std::optional<std::string> shortest_color(std::string_view text) {
    auto c = parse_color(text);
    if (!c || c->a != 1) return std::nullopt;
    std::uint32_t rgb = 0;
    for (double v : {c->r, c->g, c->b}) {
        double b = v * 255;
        if (std::fabs(b - std::round(b)) > 1e-9) return std::nullopt;
        rgb = rgb << 8 | static_cast<std::uint32_t>(std::lround(b));
    }
    std::string best = to_hex(*c);
    if (best[1] == best[2] && best[3] == best[4] && best[5] == best[6]) best = {'#', best[1], best[3], best[5]};
    for (const Named& n : kNamed)
        if (n.rgb == rgb && std::string_view(n.name).size() < best.size()) best = n.name;
    return best;
}

}  // namespace splice::formats
