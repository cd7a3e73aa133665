// The picture's size (scene.hpp): convert's natural view in whole pixels and
// the canvas rsvg-convert's size rules give, with their limits. Split from
// scene.cpp, which builds and lays out what is drawn on it.
#include <splice/formats/scene.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include <splice/formats/errors.hpp>
#include <splice/formats/number.hpp>

namespace splice::formats {

namespace {
// A size as a whole number ("440000"), or with 3 digits when it is too
// large to be one ("4.4e+300").
std::string size_text(double v) {
    char buf[kMaxNumberChars];
    return std::string(buf, format_number(buf, v, std::fabs(v) < 1e15 ? 0 : 3));
}
}  // namespace

namespace {
struct Size2 {
    double w, h;
};
Size2 fit_inside(Size2 a, double w, double h) {
    double k = std::min(w / a.w, h / a.h);
    return {a.w * k, a.h * k};
}
// rsvg-convert's final size (2.54, rsvg-convert.rs ResizeStrategy).
Size2 final_size(Size2 n, const SizeOptions& o) {
    bool zoom = o.zoom_x != 1 || o.zoom_y != 1;
    if (!o.width && !o.height) return {n.w * o.zoom_x, n.h * o.zoom_y};
    if (!zoom) {
        if (o.width && o.height) return o.keep_aspect ? fit_inside(n, *o.width, *o.height) : Size2{*o.width, *o.height};
        if (o.width) return {*o.width, n.h * *o.width / n.w};
        return {n.w * *o.height / n.h, *o.height};
    }
    Size2 z{n.w * o.zoom_x, n.h * o.zoom_y};
    double mw = o.width.value_or(HUGE_VAL), mh = o.height.value_or(HUGE_VAL);
    if (!(z.w > mw || z.h > mh)) return z;
    if (o.keep_aspect) return fit_inside(z, mw, mh);
    return {o.width.value_or(z.w), o.height.value_or(z.h)};
}
}  // namespace


namespace {
// v to the nearest multiple of 10^e, read back from its decimal digits (so it
// prints as those digits).
double round_to_decimal(double v, int e) {
    char buf[64];
    double q = std::round(v / std::pow(10.0, e));
    if (!std::isfinite(q) || std::fabs(q) > 1e15) return v;
    std::snprintf(buf, sizeof buf, "%.0fe%d", q, e);
    double r = std::strtod(buf, nullptr);
    return std::isfinite(r) ? r : v;
}
// Whole px, rounding up, forgiving the 7-digit rounding of a natural view (at most 1e-3 px).
double whole_px(double v) { return std::max(1.0, std::ceil(v - 1e-3)); }
}  // namespace

NaturalView natural_view(const Frame& f, double side) {
    NaturalView v;
    v.frame = f;
    if (!f.is_finite() || !(f.width > 0) || !(f.height > 0)) {
        v.width = v.height = side;
        return v;
    }
    const bool wide = f.width >= f.height;
    const double big = wide ? f.width : f.height;
    int e = static_cast<int>(std::floor(std::log10(big))) - 6;
    Frame g = f;
    if (wide) {
        v.width = side;
        v.height = whole_px(f.height * (side / f.width));
        double h = v.height * (f.width / side);
        g.height = h;
    } else {
        v.height = side;
        v.width = whole_px(f.width * (side / f.height));
        double w = v.width * (f.height / side);
        g.width = w;
    }
    Frame r = g;
    r.x = round_to_decimal(g.x, e);
    r.y = round_to_decimal(g.y, e);
    r.width = round_to_decimal(g.width, e);
    r.height = round_to_decimal(g.height, e);
    if (r.is_finite() && r.width > 0 && r.height > 0) g = r;
    v.frame = g;
    v.scale = wide ? side / g.width : side / g.height;
    return v;
}

Canvas plan_canvas(double nw, double nh, const SizeOptions& o, const std::string& name) {
    Canvas c;
    Size2 n{nw, nh};
    if (o.default_side) {  // the larger side exactly, the other as convert's SVG computes it
        NaturalView v = natural_view(Frame{0, 0, nw, nh}, *o.default_side);
        n = Size2{v.width, v.height};
    }
    Size2 f = final_size(n, o);
    c.width = f.w;
    c.height = f.h;
    c.scale = f.w / nw;
    c.scale_y = f.h / nh;
    // Uniform: exactly (a natural view's rounded frame is within 1e-6 of its whole-px size).
    if (std::fabs(c.scale - c.scale_y) <= (o.default_side ? 1e-6 : 1e-12) * c.scale) c.scale_y = c.scale;
    double s = std::max(c.scale, c.scale_y);
    // Whole pixels round up (as rsvg-convert), forgiving the last bits of a
    // division (400 / 330.5 * 330.5 is 400).
    auto whole = [](double v) { return std::ceil(v - 1e-9 * std::max(1.0, v)); };
    double pw = std::max(whole(c.width), 1.0);
    double ph = std::max(whole(c.height), 1.0);
    if (!std::isfinite(nw) || !std::isfinite(nh))
        throw SettingError(kExitData, Setting::margin, "",
                           {name + ": cannot draw: the frame around the curves is larger than the largest double "
                                   "(1.8e308); choose a smaller ",
                            Setting::margin});
    if (!std::isfinite(c.scale) || !std::isfinite(c.scale_y) || !std::isfinite(pw) || !std::isfinite(ph))
        throw SettingError(kExitData, Setting::size, size_text(s),
                           {name + ": cannot draw: the picture's size overflows at " + size_text(s) +
                                " px per unit (choose another ",
                            Setting::size, ")"});
    std::string size = size_text(pw) + "x" + size_text(ph);
    if (!(pw <= kMaxSide && ph <= kMaxSide))
        throw SettingError(kExitData, Setting::size, size,
                           {name + ": the picture would be " + size + " px, more than Cairo's limit of 32767 px per side (use ",
                            Setting::size, ")"});
    if (o.raster && pw * ph > static_cast<double>(o.max_pixels))
        throw SettingError(kExitData, Setting::max_pixels, std::to_string(o.max_pixels),
                           {name + ": the picture would be " + size + " = " + size_text(pw * ph) + " px, more than ",
                            Setting::max_pixels, " " + std::to_string(o.max_pixels)});
    c.px_width = static_cast<int>(pw);
    c.px_height = static_cast<int>(ph);
    return c;
}

}  // namespace splice::formats
