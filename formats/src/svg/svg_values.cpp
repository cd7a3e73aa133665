#include "svg_internal.hpp"

#include <cmath>
#include <cstring>

namespace splice::formats::svg {

std::string_view trim(std::string_view s) {
    while (!s.empty() && PathCursor::is_wsp(s.front())) s.remove_prefix(1);
    while (!s.empty() && PathCursor::is_wsp(s.back())) s.remove_suffix(1);
    return s;
}

// A length in user units; nullopt when malformed (unit unknown, junk).
std::optional<double> parse_length(std::string_view text, Axis axis, const Viewport& vp, double font_size) {
    text = trim(text);
    PathCursor c(text);
    double v;
    if (!c.number(v)) return std::nullopt;
    std::string_view unit = text.substr(c.offset());
    double k;
    if (unit.empty() || unit == "px") k = 1;
    else if (unit == "in") k = 96;
    else if (unit == "cm") k = 96 / 2.54;
    else if (unit == "mm") k = 96 / 25.4;
    else if (unit == "pt") k = 96.0 / 72;
    else if (unit == "pc") k = 16;
    else if (unit == "em") k = font_size;
    else if (unit == "ex") k = font_size / 2;
    else if (unit == "%") {
        double ref = axis == Axis::x ? vp.w : axis == Axis::y ? vp.h : std::sqrt((vp.w * vp.w + vp.h * vp.h) / 2);
        k = ref / 100;
    } else return std::nullopt;
    double r = v * k;
    if (!std::isfinite(r)) return std::nullopt;
    return r;
}

// A transform list; nullopt when malformed (the attribute is then ignored).
std::optional<Affine> parse_transform(std::string_view text) {
    Affine m;
    PathCursor c(text);
    c.skip_wsp();
    while (!c.at_end()) {
        std::size_t b = c.offset();
        while (!c.at_end() && ((c.peek() | 0x20) >= 'a' && (c.peek() | 0x20) <= 'z')) c.advance();
        std::string_view name = text.substr(b, c.offset() - b);
        c.skip_wsp();
        if (c.at_end() || c.peek() != '(') return std::nullopt;
        c.advance();
        double a[6];
        int n = 0;
        c.skip_wsp();
        while (!c.at_end() && c.peek() != ')') {
            if (n == 6 || !c.number(a[n])) return std::nullopt;
            ++n;
            c.skip_comma_wsp();
        }
        if (c.at_end()) return std::nullopt;
        c.advance();  // ')'
        Affine t;
        if (name == "matrix" && n == 6) t = {a[0], a[1], a[2], a[3], a[4], a[5]};
        else if (name == "translate" && (n == 1 || n == 2)) t = Affine::translate(a[0], n == 2 ? a[1] : 0);
        else if (name == "scale" && (n == 1 || n == 2)) t = Affine::scale(a[0], n == 2 ? a[1] : a[0]);
        else if (name == "rotate" && n == 1) t = Affine::rotate(a[0]);
        else if (name == "rotate" && n == 3) t = Affine::rotate(a[0], a[1], a[2]);
        else if (name == "skewX" && n == 1) t = Affine::skew_x(a[0]);
        else if (name == "skewY" && n == 1) t = Affine::skew_y(a[0]);
        else return std::nullopt;
        m = m * t;
        c.skip_comma_wsp();
    }
    return m;
}

std::optional<ViewBox> parse_view_box(std::string_view text) {
    PathCursor c(text);
    double v[4];
    int n = 0;
    c.skip_wsp();
    while (n < 4 && c.number(v[n])) {
        ++n;
        c.skip_comma_wsp();
    }
    c.skip_wsp();
    bool finite = n == 4 && std::isfinite(v[0] + v[2]) && std::isfinite(v[1] + v[3]) && std::isfinite(v[2]) &&
                  std::isfinite(v[3]);
    if (finite && v[2] > 0 && v[3] > 0 && c.at_end()) return ViewBox{v[0], v[1], v[2], v[3]};
    return std::nullopt;
}

// The value of a CSS property in a style attribute ("a: b; c: d"), if set.
std::optional<std::string_view> style_property(const pugi::xml_node& e, std::string_view prop) {
    std::string_view s = e.attribute("style").value();
    while (!s.empty()) {
        std::size_t semi = s.find(';');
        std::string_view decl = s.substr(0, semi);
        std::size_t colon = decl.find(':');
        if (colon != std::string_view::npos && trim(decl.substr(0, colon)) == prop) return trim(decl.substr(colon + 1));
        if (semi == std::string_view::npos) break;
        s.remove_prefix(semi + 1);
    }
    return std::nullopt;
}

std::optional<std::string_view> property(const pugi::xml_node& e, const char* name) {
    if (auto s = style_property(e, name)) return s;
    if (auto a = e.attribute(name)) return std::string_view(a.value());
    return std::nullopt;
}

// A similarity (rotation, uniform scale, reflection, translation): its scale.
std::optional<double> similarity_scale(const Affine& m) {
    double s = std::hypot(m.a, m.b);
    double eps = 1e-12 * std::max(1.0, s);
    bool rot = std::fabs(m.a - m.d) <= eps && std::fabs(m.b + m.c) <= eps;
    bool refl = std::fabs(m.a + m.d) <= eps && std::fabs(m.b - m.c) <= eps;
    if (!(rot || refl)) return std::nullopt;
    return s;
}

Kind kind_of(std::string_view n) {
    if (n == "path" || n == "rect" || n == "circle" || n == "ellipse" || n == "line" || n == "polyline" ||
        n == "polygon")
        return Kind::shape;
    if (n == "g" || n == "a" || n == "switch") return Kind::container;
    if (n == "defs" || n == "clipPath" || n == "mask" || n == "pattern" || n == "marker" || n == "symbol" ||
        n == "linearGradient" || n == "radialGradient" || n == "filter" || n == "style" || n == "title" ||
        n == "desc" || n == "metadata" || n == "script")
        return Kind::reference;
    return Kind::other;
}

// Attributes that become the `d` of the output path, per shape.
bool is_geometry_attribute(std::string_view shape, std::string_view a) {
    if (shape == "path") return a == "d";
    if (shape == "rect") return a == "x" || a == "y" || a == "width" || a == "height" || a == "rx" || a == "ry";
    if (shape == "circle") return a == "cx" || a == "cy" || a == "r";
    if (shape == "ellipse") return a == "cx" || a == "cy" || a == "rx" || a == "ry";
    if (shape == "line") return a == "x1" || a == "y1" || a == "x2" || a == "y2";
    return a == "points";
}

bool has_url(const pugi::xml_node& e) {
    for (auto a : e.attributes()) {
        std::string_view n = a.name();
        if (n == "id" || n == "d" || n == "points" || n == "transform") continue;
        if (std::strstr(a.value(), "url(")) return true;
    }
    return false;
}

}  // namespace splice::formats::svg
