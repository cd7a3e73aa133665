#include <splice/formats/scene.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>

#include <splice/circle.hpp>
#include <splice/formats/errors.hpp>
#include <splice/formats/number.hpp>
#include <splice/formats/pts_reader.hpp>
#include <splice/overlay.hpp>

namespace splice::formats {
namespace {

// Colors of the lecture elements (a muted palette that stays readable in print).
const Color kGrey{0.53, 0.53, 0.53, 1};
const Color kHullFill{0.39, 0.58, 0.93, 0.15};
const Color kHullLine{0.39, 0.58, 0.93, 1};
const Color kPoint{0.84, 0.15, 0.16, 1};
const Color kJoint{0.12, 0.47, 0.71, 1};
const Color kTangent{0.17, 0.63, 0.17, 1};
const Color kComb{1.0, 0.50, 0.05, 1};
const Color kOsculating{0.58, 0.40, 0.74, 1};
const Color kLabel{0.2, 0.2, 0.2, 1};
const Color kWhite{1, 1, 1, 1};
const Color kLevels[] = {{0.53, 0.53, 0.53, 1}, {0.12, 0.47, 0.71, 1}, {0.17, 0.63, 0.17, 1},
                         {0.58, 0.40, 0.74, 1}, {1.0, 0.50, 0.05, 1}, {0.55, 0.34, 0.29, 1}};

constexpr double kLabelSize = 6;  // label font size in lecture units (12 px: 9 pt)
// The lecture elements' unit: the default pen, fixed on the output (px).
constexpr double kUnit = kDefaultPenPx;

Paint paint(Color c) { return Paint{false, c}; }
const Paint kNone{true, {}};

Subpath polyline(const std::vector<Vec2>& p, bool closed) {
    Subpath s;
    s.closed = closed && p.size() > 2;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) s.segments.push_back({CubicBezier::line(p[i], p[i + 1]), true});
    if (s.closed) s.segments.push_back({CubicBezier::line(p.back(), p.front()), true});
    return s;
}

Subpath circle(Vec2 c, double r) {
    Subpath s;
    s.closed = true;
    std::vector<Vec2> p = circle_points(c, r);
    for (std::size_t i = 0; i < p.size(); i += 3)
        s.segments.push_back({CubicBezier{p[i], p[i + 1], p[i + 2], p[(i + 3) % p.size()]}, false});
    return s;
}

SceneItem stroked(std::vector<Subpath> sp, Color c, double width, std::vector<double> dash = {}) {
    SceneItem it;
    it.subpaths = std::move(sp);
    it.stroke = paint(c);
    it.fill = kNone;
    it.stroke_width = width;
    it.dash = std::move(dash);
    it.pen_px = it.dash_px = true;
    return it;
}

SceneItem dot(Vec2 p, double r, Color fill, Color ring, double ring_width) {
    SceneItem it;
    it.marker = true;
    it.at = p;
    it.subpaths.push_back(circle({0, 0}, r));
    it.fill = paint(fill);
    it.stroke = ring_width > 0 ? paint(ring) : kNone;
    it.stroke_width = ring_width;
    it.pen_px = true;
    return it;
}

std::vector<Vec2> points_of(const CurveRecord& c) {
    std::vector<Vec2> p;
    for (const auto& r : c.points)
        if (r.size() >= 2) p.push_back({r[0], r[1]});
    return p;
}

// The Bézier control polygon a construction runs on: a `bezier` curve's own
// points (true degree), else each cubic piece.
std::vector<std::vector<Vec2>> construction_polygons(const CurveRecord& c) {
    std::vector<std::vector<Vec2>> out;
    if (c.info.basis && c.info.basis->name == "bezier") {
        out.push_back(points_of(c));
        return out;
    }
    for (const auto& sp : c.subpaths)
        for (const auto& s : sp.segments) out.push_back({s.c.p0, s.c.p1, s.c.p2, s.c.p3});
    return out;
}

void add_rect(Rect& r, const Subpath& s) {
    for (const auto& seg : s.segments) r.add(seg.line ? control_bounds(seg.c) : tight_bounds(seg.c));
}

class Builder {
public:
    Builder(const Document& doc, const SceneOptions& o, Document* movable = nullptr)
        : doc_(doc), o_(o), movable_(o.show.uses_segments_after_curves() ? nullptr : movable) {
        // The command line, else the file, else up in a plot.
        std::optional<bool> file_y_up;
        for (const auto& c : doc.curves)
            if (c.info.style.y_up) file_y_up = c.info.style.y_up;  // one figure-wide setting, on every curve
        y_up_ = o.y_up.value_or(file_y_up.value_or(o.show.axes || o.show.grid));
        fixed_ = o.frame;
        for (const auto& c : doc.curves)
            if (!fixed_ && c.info.style.frame) fixed_ = c.info.style.frame;
    }

    Scene build() {
        Rect curves = doc_.bounds();
        Frame base = frame_for(curves, o_.margin);
        if (fixed_) base = pinned();
        side_ = std::max(base.width, base.height);
        // Input units per lecture unit at the default size (for the labels' room).
        unit_in_input_ = kUnit * side_ / kDefaultSide;
        Rect all = curves;
        Scene s;
        s.y_up = y_up_;
        s.axes = o_.show.axes;
        s.grid = o_.show.grid;
        if (fixed_) {
            s.frame = base;
            if (s.axes || s.grid) s.data = base;
        } else {
            overlays(all, /*measure=*/true);
            s.frame = frame_for(all, o_.margin);
            if (s.axes || s.grid) {
                s.data = plot_frame(all, s.frame);
                s.frame = s.data;
            }
        }
        u_ = kUnit;
        items_ = &s.items;
        underlays();
        curves_items();
        overlays(all, false);
        s.has_text = o_.show.labels;
        return s;
    }

private:
    // Elements drawn under the curves: hull, control polygon.
    void underlays() {
        for (const auto& c : doc_.curves) {
            auto p = points_of(c);
            if (o_.show.hull) {
                auto h = convex_hull(p);
                if (h.size() >= 2) {
                    SceneItem it = stroked({polyline(h, true)}, kHullLine, 0.5 * u_);
                    it.fill = paint(kHullFill);
                    items_->push_back(std::move(it));
                }
            }
            if (o_.show.polygon && p.size() >= 2)
                items_->push_back(stroked({polyline(p, c.info.params.closed)}, kGrey, 0.6 * u_, {3 * u_, 2 * u_}));
        }
    }

    void curves_items() {
        for (std::size_t i = 0; i < doc_.curves.size(); ++i) {
            const CurveRecord& c = doc_.curves[i];
            SceneItem it;
            if (movable_) it.subpaths = std::move(movable_->curves[i].subpaths);
            else it.subpaths = c.subpaths;
            const CurveStyle& fs = c.info.style;
            it.stroke = fs.stroke ? *fs.stroke : o_.style.stroke ? *o_.style.stroke : paint({0, 0, 0, 1});
            it.fill = fs.fill ? *fs.fill : o_.style.fill ? *o_.style.fill : kNone;
            Length w = fs.stroke_width ? *fs.stroke_width
                       : o_.style.stroke_width ? *o_.style.stroke_width
                                               : Length{kDefaultPenPt, LengthUnit::pt};
            it.stroke_width = w.px();
            it.pen_px = w.on_output();
            const std::vector<Length>* dash = fs.dash ? &*fs.dash : o_.style.dash ? &*o_.style.dash : nullptr;
            if (dash) {
                for (const Length& l : *dash) it.dash.push_back(l.px());
                it.dash_px = !dash->empty() && dash->front().on_output();
            }
            items_->push_back(std::move(it));
        }
    }

    // With measure, only grows `bounds` by what the elements reach; else draws.
    void overlays(Rect& bounds, bool measure) {
        const ShowList& sh = o_.show;
        for (const auto& c : doc_.curves) {
            auto p = points_of(c);
            if (measure && (sh.points || sh.polygon || sh.hull || sh.labels))
                for (Vec2 q : p) bounds.add(q);
            if (measure && sh.labels) label_bounds(p, bounds);
            if (sh.comb) comb(c, bounds, measure);
            for (double u : sh.osculating) osculating(c, u, bounds, measure);
            if (sh.tangents) tangents(c, bounds, measure);
            for (double u : sh.casteljau) casteljau(c, u, bounds, measure);
            if (!measure && sh.joints) joints(c);
            if (!measure && sh.points)
                for (Vec2 q : p) items_->push_back(dot(q, 2.2 * u_, kPoint, kWhite, 0.5 * u_));
            if (!measure && sh.labels) labels(c, p);
        }
    }

    void comb(const CurveRecord& c, Rect& bounds, bool measure) {
        constexpr int kSamples = 24;
        double kmax = 0;
        for (const auto& sp : c.subpaths)
            for (const auto& s : sp.segments)
                for (int i = 0; i <= kSamples; ++i) kmax = std::max(kmax, std::fabs(comb_curvature(s.c, i / double(kSamples))));
        if (kmax == 0) return;
        // Teeth point away from the centre of curvature; the longest is 15 % of the picture.
        double scale = 0.15 * side_ / kmax;
        std::vector<Subpath> teeth;
        for (const auto& sp : c.subpaths)
            for (const auto& s : sp.segments) {
                std::vector<Vec2> tips;
                for (int i = 0; i <= kSamples; ++i) {
                    double u = i / double(kSamples);
                    auto n = unit_normal(s.c, u);
                    if (!n) continue;
                    Vec2 q = s.c.eval(u), tip = q - (comb_curvature(s.c, u) * scale) * *n;
                    if (measure) bounds.add(tip);
                    tips.push_back(tip);
                    teeth.push_back(polyline({q, tip}, false));
                }
                if (!measure && tips.size() >= 2)
                    items_->push_back(stroked({polyline(tips, false)}, kComb, 0.8 * u_));
            }
        if (!measure) items_->push_back(stroked(std::move(teeth), kComb, 0.4 * u_));
    }

    void osculating(const CurveRecord& c, double u, Rect& bounds, bool measure) {
        for (const auto& sp : c.subpaths)
            for (const auto& s : sp.segments) {
                auto circ = osculating_circle(s.c, u, 4 * side_);
                Vec2 q = s.c.eval(u);
                if (!circ) continue;
                Subpath ring = circle(circ->centre, circ->radius);
                if (measure) {
                    if (circ->radius <= side_) add_rect(bounds, ring);
                    continue;
                }
                items_->push_back(stroked({ring}, kOsculating, 0.8 * u_));
                items_->push_back(stroked({polyline({q, circ->centre}, false)}, kOsculating, 0.5 * u_, {2 * u_, 1.5 * u_}));
                items_->push_back(dot(circ->centre, 1.5 * u_, kOsculating, kWhite, 0));
                items_->push_back(dot(q, 2 * u_, kOsculating, kWhite, 0.5 * u_));
            }
    }

    // The Bézier handles: V0→V1 and V3→V2 of every piece, dots at V1 and V2.
    void tangents(const CurveRecord& c, Rect& bounds, bool measure) {
        for (const auto& sp : c.subpaths)
            for (const auto& s : sp.segments) {
                if (s.line) continue;
                if (measure) {
                    bounds.add(s.c.p1);
                    bounds.add(s.c.p2);
                    continue;
                }
                items_->push_back(stroked({polyline({s.c.p0, s.c.p1}, false), polyline({s.c.p3, s.c.p2}, false)}, kTangent,
                                          0.8 * u_));
                items_->push_back(dot(s.c.p1, 1.6 * u_, kTangent, kWhite, 0));
                items_->push_back(dot(s.c.p2, 1.6 * u_, kTangent, kWhite, 0));
            }
    }

    void casteljau(const CurveRecord& c, double u, Rect& bounds, bool measure) {
        for (const auto& poly : construction_polygons(c)) {
            auto levels = casteljau_levels(poly, u);
            for (std::size_t r = 0; r < levels.size(); ++r) {
                const auto& lv = levels[r];
                if (measure) {
                    for (Vec2 q : lv) bounds.add(q);
                    continue;
                }
                Color col = kLevels[r % (sizeof kLevels / sizeof kLevels[0])];
                if (r + 1 == levels.size()) {
                    items_->push_back(dot(lv[0], 2.6 * u_, kPoint, kWhite, 0.6 * u_));
                    continue;
                }
                if (lv.size() >= 2) items_->push_back(stroked({polyline(lv, false)}, col, 0.7 * u_));
                for (Vec2 q : lv) items_->push_back(dot(q, 1.6 * u_, col, kWhite, 0));
            }
        }
    }

    void joints(const CurveRecord& c) {
        for (const auto& sp : c.subpaths) {
            if (sp.segments.empty()) continue;
            std::vector<Vec2> j{sp.segments.front().c.p0};
            for (const auto& s : sp.segments) j.push_back(s.c.p3);
            if (sp.closed) j.pop_back();  // the seam is the start point
            for (Vec2 q : j) {
                double h = 2 * u_;
                SceneItem it = stroked({polyline({Vec2{-h, -h}, Vec2{h, -h}, Vec2{h, h}, Vec2{-h, h}}, true)}, kJoint,
                                       0.6 * u_);  // px, as every lecture size
                it.marker = true;
                it.at = q;
                it.fill = paint(kWhite);
                items_->push_back(std::move(it));
            }
        }
    }

    // Room for the labels: DejaVu Sans digits and capitals are at most about
    // 0.65 em wide and 0.75 em tall; the unit is the frame's stroke width,
    // which depends on the bounds, so use the curves-only frame's (close to
    // the final one; the margin absorbs the rest).
    void label_bounds(const std::vector<Vec2>& p, Rect& bounds) const {
        double u = unit_in_input_;
        double up = y_up_ ? 1 : -1;
        for (std::size_t i = 0; i < p.size(); ++i) {
            double chars = 1 + std::to_string(i).size();
            bounds.add(p[i] + Vec2{3 * u + 0.65 * kLabelSize * u * chars, up * (3 * u + 0.75 * kLabelSize * u)});
        }
    }

    void labels(const CurveRecord& c, const std::vector<Vec2>& p) {
        // Bézier control points are V in the notes; points of other bases are P.
        bool bezier = c.info.basis && (c.info.basis->name == "bezier" || c.info.basis->name == "bezier-spline");
        for (std::size_t i = 0; i < p.size(); ++i) {
            SceneItem it;
            it.kind = SceneItem::Kind::text;
            it.at = p[i];
            it.dx = 3 * u_;
            it.dy = -3 * u_;
            it.text.assign(1, bezier ? 'V' : 'P');
            it.text += std::to_string(i);
            it.font_size = kLabelSize * u_;
            it.pen_px = true;
            it.color = kLabel;
            items_->push_back(std::move(it));
        }
    }

    // A plot's frame: a margin per axis (5 % of each side, or --margin), so
    // a function over [0, 2] with values up to 60 fills a stretched canvas.
    Frame plot_frame(const Rect& r, const Frame& uniform) const {
        if (r.empty || !(r.width() > 0 && r.height() > 0)) return uniform;
        Frame f = uniform;
        double mx = o_.margin ? *o_.margin : 0.05 * r.width(), my = o_.margin ? *o_.margin : 0.05 * r.height();
        f.x = r.min.x - mx;
        f.y = r.min.y - my;
        f.width = r.width() + 2 * mx;
        f.height = r.height() + 2 * my;
        return f;
    }

    // The pinned frame (`frame`, --frame) as a Frame.
    Frame pinned() const {
        Frame f;
        f.x = fixed_->x0;
        f.y = fixed_->y0;
        f.width = fixed_->x1 - fixed_->x0;
        f.height = fixed_->y1 - fixed_->y0;
        return f;
    }

    const Document& doc_;
    const SceneOptions& o_;
    std::optional<CurveStyle::Region> fixed_;
    double unit_in_input_ = 1;
    Document* movable_;  // the same document, when its segments may be moved into the scene
    std::vector<SceneItem>* items_ = nullptr;
    double u_ = 1, side_ = 1;
    bool y_up_ = false;
};

}  // namespace

Scene build_scene(const Document& doc, const SceneOptions& options) { return Builder(doc, options).build(); }
Scene build_scene(Document&& doc, const SceneOptions& options) { return Builder(doc, options, &doc).build(); }

namespace {

const Color kAxis{0.25, 0.25, 0.25, 1};
const Color kGrid{0.85, 0.85, 0.85, 1};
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

void add_axes(Scene& sc, Canvas& c) {
    if (!sc.axes && !sc.grid) return;
    const Frame d = sc.data;
    const double W = c.width, H = c.height;
    // Sizes in px, from the canvas: text about a 32nd of its smaller side.
    const double font = std::clamp(std::min(W, H) / 32, 6.0, 28.0), tick = 0.4 * font, gap = 0.3 * font,
                 pad = 0.5 * font;
    Ticks tx = nice_ticks(d.x, d.x + d.width, W / (7 * font)), ty = nice_ticks(d.y, d.y + d.height, H / (3.5 * font));
    double wide_y = 0, wide_x = 0;
    std::vector<std::string> lx, ly;
    for (double v : tx.at) lx.push_back(tick_label(v, tx.decimals)), wide_x = std::max(wide_x, text_width(lx.back(), font));
    for (double v : ty.at) ly.push_back(tick_label(v, ty.decimals)), wide_y = std::max(wide_y, text_width(ly.back(), font));
    // Room: left for the y labels, below for the x labels, half a label
    // beyond the ends where the first and last labels are centred.
    double left = sc.axes ? pad + wide_y + gap + tick : pad, bottom = sc.axes ? pad + font + gap + tick : pad;
    double right = sc.axes ? std::max(pad, 0.5 * wide_x) : pad, top = sc.axes ? std::max(pad, 0.5 * font) : pad;
    double sx = (W - left - right) / d.width, sy = (H - top - bottom) / d.height;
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
    std::vector<SceneItem> under;
    if (sc.grid) {
        std::vector<Subpath> lines;
        for (double v : tx.at) lines.push_back(polyline({{snap_x(v), d.y}, {snap_x(v), d.y + d.height}}, false));
        for (double v : ty.at) lines.push_back(polyline({{d.x, snap_y(v)}, {d.x + d.width, snap_y(v)}}, false));
        under.push_back(stroked(std::move(lines), kGrid, 1.0));
    }
    if (sc.axes) {
        under.push_back(stroked({polyline({{left_x, d.y}, {left_x, d.y + d.height}}, false),
                                 polyline({{d.x, base}, {d.x + d.width, base}}, false)},
                                kAxis, 1.0));
        auto label = [&](Vec2 at, const std::string& text, double dx, double dy, double align) {
            SceneItem it;
            it.kind = SceneItem::Kind::text;
            it.at = at;
            it.dx = dx;
            it.dy = dy;
            it.align = align;
            it.text = text;
            it.font_size = font;
            it.pen_px = true;
            it.color = kAxis;
            under.push_back(std::move(it));
        };
        for (std::size_t i = 0; i < tx.at.size(); ++i) {
            SceneItem t = stroked({polyline({{0, 0}, {0, tick}}, false)}, kAxis, 1.0);
            t.marker = true;
            t.at = {snap_x(tx.at[i]), base};
            under.push_back(std::move(t));
            label({snap_x(tx.at[i]), base}, lx[i], 0, tick + gap + 0.76 * font, 0.5);
        }
        for (std::size_t i = 0; i < ty.at.size(); ++i) {
            SceneItem t = stroked({polyline({{0, 0}, {-tick, 0}}, false)}, kAxis, 1.0);
            t.marker = true;
            t.at = {left_x, snap_y(ty.at[i])};
            under.push_back(std::move(t));
            label({left_x, snap_y(ty.at[i])}, ly[i], -(tick + gap), 0.36 * font, 1);
        }
        sc.has_text = true;
    }
    sc.items.insert(sc.items.begin(), std::make_move_iterator(under.begin()), std::make_move_iterator(under.end()));
}

void resolve_lengths(Scene& sc, const Canvas& c) {
    const double k = pen_scale(c, sc.frame.width, sc.frame.height);
    for (SceneItem& it : sc.items) {
        if (!it.pen_px) {
            it.stroke_width *= k;
            it.font_size *= k;
            it.dx *= k;
            it.dy *= k;
            if (it.marker)
                for (Subpath& sp : it.subpaths)
                    for (Segment& seg : sp.segments)
                        for (Vec2* q : {&seg.c.p0, &seg.c.p1, &seg.c.p2, &seg.c.p3}) *q = *q * k;
            it.pen_px = true;
        }
        if (!it.dash_px) {
            for (double& d : it.dash) d *= k;
            it.dash_px = true;
        }
    }
}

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
        NaturalView v = natural_view(Frame{0, 0, nw, nh, 1}, *o.default_side);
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
