// The plot layout (add_axes in scene.hpp): nice ticks, tick labels, grid,
// axis titles, the figure title and the legend, laid out in px on the canvas.
#include <splice/formats/scene.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <splice/formats/number.hpp>

#include "scene_internal.hpp"

namespace splice::formats {

using namespace scene_detail;

namespace {

constexpr double kDigitWidth = 0.64;  // DejaVu Sans digits, '.' and '-' are at most this many em wide

// Nice ticks: a step of 1, 2 or 5 x 10^k giving about `count` intervals
// over [lo, hi], and the multiples of it inside.
struct Ticks {
    double step = 1;
    std::vector<double> at;
    int decimals = 0;
};
Ticks nice_ticks(double lo, double hi, double count) {
    Ticks t;
    double raw = (hi - lo) / std::max(count, 1.0);
    if (!(raw > 0) || !std::isfinite(raw)) return t;
    double mag = std::pow(10, std::floor(std::log10(raw)));
    double f = raw / mag;
    t.step = (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
    t.decimals = std::max(0, -static_cast<int>(std::floor(std::log10(t.step) + 1e-9)));
    for (double k = std::ceil(lo / t.step - 1e-9); k * t.step <= hi + 1e-9 * t.step && t.at.size() < 1000; ++k)
        t.at.push_back(k * t.step == 0 ? 0 : k * t.step);
    return t;
}

std::string tick_label(double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", std::min(decimals, 20), v);
    std::string s = buf;
    if (s.find_first_not_of("-0.") == std::string::npos) s = "0";  // no "-0"
    return s;
}

double text_width(const std::string& s, double font) { return static_cast<double>(s.size()) * kDigitWidth * font; }

}  // namespace

namespace {

Subpath box(double x0, double y0, double x1, double y1) { return polyline({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, true); }

}  // namespace

void add_axes(Scene& sc, Canvas& c) {
    const SceneText& tx_ = sc.texts;
    const bool titles = tx_.title || tx_.xlabel || tx_.ylabel;
    if (!sc.axes && !sc.grid && !tx_.any()) return;
    const Frame d = sc.data;
    const double W = c.width, H = c.height;
    // Sizes in px, from the canvas: text about a 32nd of its smaller side (or font-size).
    const double font = tx_.font_px ? *tx_.font_px : std::clamp(std::min(W, H) / 32, 6.0, 28.0), tick = 0.4 * font,
                 gap = 0.3 * font, pad = 0.5 * font, title_font = 1.2 * font;
    const bool plot = sc.axes || sc.grid;
    Ticks tx, ty;
    if (plot) tx = nice_ticks(d.x, d.x + d.width, W / (7 * font)), ty = nice_ticks(d.y, d.y + d.height, H / (3.5 * font));
    double wide_y = 0, wide_x = 0;
    std::vector<std::string> lx, ly;
    for (double v : tx.at) lx.push_back(tick_label(v, tx.decimals)), wide_x = std::max(wide_x, text_width(lx.back(), font));
    for (double v : ty.at) ly.push_back(tick_label(v, ty.decimals)), wide_y = std::max(wide_y, text_width(ly.back(), font));
    // Room: left for the y labels and title, below for the x labels and
    // title, above for the title, half a label beyond the ends where the
    // first and last labels are centred. Without axes or titles (a legend,
    // free texts) the frame stays.
    const double y_labels = sc.axes ? wide_y + gap + tick : 0, x_labels = sc.axes ? font + gap + tick : 0;
    const double ylabel_at = y_labels + gap + 0.24 * font;       // the y title's baseline, left of the axis
    const double xlabel_at = x_labels + gap + 0.76 * font;       // the x title's baseline, below it
    const double title_at = (sc.axes ? 0.5 * font : 0) + gap + 0.24 * title_font;  // the title's baseline, above the data
    double left = (plot ? pad : 0) + y_labels + (tx_.ylabel ? gap + font : 0);
    double bottom = (plot ? pad : 0) + x_labels + (tx_.xlabel ? gap + font : 0);
    double right = sc.axes ? std::max(pad, 0.5 * wide_x) : plot ? pad : 0;
    double top = sc.axes ? std::max(pad, 0.5 * font) : plot ? pad : 0;
    if (tx_.title) top = title_at + 0.76 * title_font + (plot ? pad : gap);
    if (titles && !plot) left += tx_.ylabel ? gap : 0, bottom += tx_.xlabel ? gap : 0;
    double sx = c.scale, sy = c.scale_y;
    if (plot || titles) {
        sx = (W - left - right) / d.width, sy = (H - top - bottom) / d.height;
        if (!(sx > 0 && sy > 0)) return;  // too small a picture for axes: draw the curves only
        if (!c.stretched()) {
            double k = std::min(sx, sy);
            left += 0.5 * (W - left - right - d.width * k);
            top += 0.5 * (H - top - bottom - d.height * k);
            sx = sy = k;
        }
        c.scale = sx;
        c.scale_y = sy;
        Frame& f = sc.frame;
        f.x = d.x - left / sx;
        f.width = W / sx;
        f.height = H / sy;
        // The data's top edge lands `top` px below the canvas's: device y is
        // (y - frame.y)·sy, or (frame.y + height - y)·sy with y up.
        f.y = sc.y_up ? d.y + d.height + top / sy - f.height : d.y - top / sy;
    }
    Frame& f = sc.frame;
    // Grid lines, axes and ticks are 1 px wide on pixel centres: Cairo then
    // draws each as one row of opaque pixels, as poppler does a thin line of
    // the PDF (two half-covered rows would differ from poppler's one).
    auto snap_x = [&](double v) { return f.x + (std::floor((v - f.x) * sx) + 0.5) / sx; };
    auto snap_y = [&](double v) {
        double dev = sc.y_up ? (f.y + f.height - v) * sy : (v - f.y) * sy, at = std::floor(dev) + 0.5;
        return sc.y_up ? f.y + f.height - at / sy : f.y + at / sy;
    };
    const double base = snap_y(sc.y_up ? d.y : d.y + d.height);  // the bottom axis, in curve units
    const double left_x = snap_x(d.x);
    const double roof = sc.y_up ? d.y + d.height : d.y;  // the data's top edge
    std::vector<SceneItem> under, over;
    // Sizes here are px (pen_px).
    auto text = [&](std::vector<SceneItem>& into, Vec2 at, const std::string& s, double size, double dx, double dy,
                    double align, Color colour) -> SceneItem& {
        SceneItem it;
        it.kind = SceneItem::Kind::text;
        it.at = at;
        it.dx = dx;
        it.dy = dy;
        it.align = align;
        it.text = s;
        it.font_size = size;
        it.font = tx_.font;
        it.pen_px = true;
        it.color = colour;
        into.push_back(std::move(it));
        sc.has_text = true;
        return into.back();
    };
    if (sc.grid) {
        std::vector<Subpath> lines;
        for (double v : tx.at) lines.push_back(polyline({{snap_x(v), d.y}, {snap_x(v), d.y + d.height}}, false));
        for (double v : ty.at) lines.push_back(polyline({{d.x, snap_y(v)}, {d.x + d.width, snap_y(v)}}, false));
        under.push_back(stroked(std::move(lines), tx_.grid, 1.0));
    }
    if (sc.axes) {
        under.push_back(stroked({polyline({{left_x, d.y}, {left_x, d.y + d.height}}, false),
                                 polyline({{d.x, base}, {d.x + d.width, base}}, false)},
                                tx_.axis, 1.0));
        for (std::size_t i = 0; i < tx.at.size(); ++i) {
            SceneItem t = stroked({polyline({{0, 0}, {0, tick}}, false)}, tx_.axis, 1.0);
            t.marker = true;
            t.at = {snap_x(tx.at[i]), base};
            under.push_back(std::move(t));
            text(under, {snap_x(tx.at[i]), base}, lx[i], font, 0, tick + gap + 0.76 * font, 0.5, tx_.axis);
        }
        for (std::size_t i = 0; i < ty.at.size(); ++i) {
            SceneItem t = stroked({polyline({{0, 0}, {-tick, 0}}, false)}, tx_.axis, 1.0);
            t.marker = true;
            t.at = {left_x, snap_y(ty.at[i])};
            under.push_back(std::move(t));
            text(under, {left_x, snap_y(ty.at[i])}, ly[i], font, -(tick + gap), 0.36 * font, 1, tx_.axis);
        }
    }
    const double k = pen_scale(c, f.width, f.height);  // px per unit of a curve's pen in input units
    const double mid_x = d.x + 0.5 * d.width, mid_y = d.y + 0.5 * d.height;
    if (tx_.title) text(over, {mid_x, roof}, *tx_.title, title_font, 0, -title_at, 0.5, tx_.text);
    if (tx_.xlabel) text(over, {mid_x, base}, *tx_.xlabel, font, 0, xlabel_at, 0.5, tx_.text);
    if (tx_.ylabel) text(over, {d.x, mid_y}, *tx_.ylabel, font, -ylabel_at, 0, 0.5, tx_.text).angle = 90;
    for (const FigureNote& n : tx_.notes) anchor_text(text(over, n.at, n.text, font, 0, 0, 0, tx_.text), n.anchor);
    if (tx_.legend && !tx_.entries.empty()) {
        // A box inside the data's corner: a 2-em sample of each curve's pen (or
        // a patch of its fill), its name after it, one line of 1.4 em each.
        const double inset = 0.5 * font, in = 0.5 * font, line = 1.4 * font, sample = 2 * font;
        double names = 0;
        for (const auto& e : tx_.entries) names = std::max(names, text_em(shown_name(e.name)) * font);
        const double bw = in + sample + 0.5 * font + names + in, bh = 2 * in + line * static_cast<double>(tx_.entries.size()) - 0.4 * font;
        auto dev = [&](Vec2 v) {  // a curve point on the canvas, px
            return Vec2{(v.x - f.x) * sx, sc.y_up ? (f.y + f.height - v.y) * sy : (v.y - f.y) * sy};
        };
        struct Placed {
            Vec2 corner;
            double x0, y0;  // the box's top left, px from the corner
        };
        auto place = [&](LegendCorner where) {
            const bool right_side = where == LegendCorner::top_right || where == LegendCorner::bottom_right;
            const bool top_side = where == LegendCorner::top_right || where == LegendCorner::top_left;
            return Placed{{right_side ? d.x + d.width : d.x, top_side ? roof : base},
                          right_side ? -inset - bw : inset,
                          top_side ? inset : -inset - bh};
        };
        LegendCorner where = *tx_.legend;
        if (where == LegendCorner::best) {
            // The corner whose box covers the fewest of 17 samples per piece of
            // every path drawn so far (curves and --show's lines; not markers).
            long long fewest = -1;
            for (LegendCorner corner : {LegendCorner::top_right, LegendCorner::top_left, LegendCorner::bottom_left,
                                   LegendCorner::bottom_right}) {
                const Placed p = place(corner);
                const Vec2 o = dev(p.corner) + Vec2{p.x0, p.y0};
                long long n = 0;
                for (const SceneItem& it : sc.items) {
                    if (it.kind != SceneItem::Kind::path || it.marker) continue;
                    for (const Subpath& sp : it.subpaths)
                        for (const Segment& seg : sp.segments)
                            for (int i = 0; i <= 16; ++i) {
                                const Vec2 q = dev(seg.c.eval(i / 16.0));
                                n += q.x >= o.x && q.x <= o.x + bw && q.y >= o.y && q.y <= o.y + bh;
                            }
                }
                if (fewest < 0 || n < fewest) fewest = n, where = corner;
            }
        }
        const Placed placed = place(where);
        const Vec2 corner = placed.corner;
        const double x0 = placed.x0, y0 = placed.y0;  // px from the corner
        SceneItem frame_box = stroked({box(x0, y0, x0 + bw, y0 + bh)}, tx_.legend_edge, 1.0);
        frame_box.fill = paint(tx_.legend_fill);
        frame_box.marker = true;
        frame_box.at = corner;
        over.push_back(std::move(frame_box));
        double y = y0 + in + 0.5 * font;  // the middle of the first line
        for (const auto& e : tx_.entries) {
            const double sx0 = x0 + in, sx1 = sx0 + sample;
            const double width = e.pen_px ? e.stroke_width : e.stroke_width * k;  // the curve's pen in px
            const double w = std::min(width, 0.3 * font);
            std::vector<double> dash;
            for (double v : e.dash) dash.push_back((e.dash_px ? v : v * k) * w / std::max(width, 1e-300));
            SceneItem m = stroked({}, {}, w, dash);
            if (!e.fill.none) m.subpaths.push_back(box(sx0, y - 0.4 * font, sx1, y + 0.4 * font));
            else m.subpaths.push_back(polyline({{sx0, y}, {sx1, y}}, false));
            m.fill = e.fill;
            m.stroke = e.stroke;
            m.marker = true;
            m.at = corner;
            over.push_back(std::move(m));
            text(over, corner, shown_name(e.name), font, sx1 + 0.5 * font, y + 0.36 * font, 0, tx_.text);
            y += line;
        }
    }
    sc.items.insert(sc.items.begin(), std::make_move_iterator(under.begin()), std::make_move_iterator(under.end()));
    sc.items.insert(sc.items.end(), std::make_move_iterator(over.begin()), std::make_move_iterator(over.end()));
}

}  // namespace splice::formats
