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

#include "scene_internal.hpp"

namespace splice::formats {
namespace {

using namespace scene_detail;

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

// The lecture elements' unit: the default pen, fixed on the output (px);
// marker-size (a joint square's side, 4 units) scales it.
constexpr double kUnit = kDefaultPenPx;
constexpr double kMarkerUnits = 4;                     // a joint square's side: 8 px, 6 pt
constexpr double kLabelPx = 6 * kUnit;                 // --show labels: 12 px, 9 pt
constexpr double kNoteFontPx = kDefaultSide / 32;      // the default text size at the natural size's larger side

// matplotlib's default colour cycle ("tab10"), for `palette tab10`.
const Color kTab10[] = {{0x1f / 255., 0x77 / 255., 0xb4 / 255., 1}, {0xff / 255., 0x7f / 255., 0x0e / 255., 1},
                        {0x2c / 255., 0xa0 / 255., 0x2c / 255., 1}, {0xd6 / 255., 0x27 / 255., 0x28 / 255., 1},
                        {0x94 / 255., 0x67 / 255., 0xbd / 255., 1}, {0x8c / 255., 0x56 / 255., 0x4b / 255., 1},
                        {0xe3 / 255., 0x77 / 255., 0xc2 / 255., 1}, {0x7f / 255., 0x7f / 255., 0x7f / 255., 1},
                        {0xbc / 255., 0xbd / 255., 0x22 / 255., 1}, {0x17 / 255., 0xbe / 255., 0xcf / 255., 1}};

// WCAG's relative luminance of an sRGB colour.
double luminance(const Color& c) {
    auto lin = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
    return 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
}

// The file's figure settings over the command line's.
Figure merged(const Figure& options, const Figure& file) {
    Figure f = options;
    if (file.title) f.title = file.title;
    if (file.xlabel) f.xlabel = file.xlabel;
    if (file.ylabel) f.ylabel = file.ylabel;
    if (file.legend) f.legend = file.legend;
    f.notes.insert(f.notes.end(), file.notes.begin(), file.notes.end());
    if (file.font) {
        f.font = file.font;
        f.font_where = file.font_where;
    }
    if (file.font_size) f.font_size = file.font_size;
    if (file.marker_size) f.marker_size = file.marker_size;
    if (file.label_size) f.label_size = file.label_size;
    if (file.palette) f.palette = file.palette;
    if (file.theme) f.theme = file.theme;
    return f;
}

// The colours of a light or dark figure, its texts and the curves' default colour.
SceneText scene_text(const Figure& f, const SceneOptions& o, Color& curve) {
    SceneText t;
    Theme theme = f.theme.value_or(Theme::automatic);
    t.dark = theme == Theme::dark ||
             (theme == Theme::automatic && o.background && o.background->a >= 0.5 && luminance(*o.background) < 0.4);
    if (t.dark) {
        curve = {1, 1, 1, 1};
        t.axis = t.text = {0.85, 0.85, 0.85, 1};
        t.grid = {0.3, 0.3, 0.3, 1};
        Color bg = o.background && o.background->a > 0 ? *o.background : Color{0, 0, 0, 1};
        t.legend_fill = {bg.r, bg.g, bg.b, 0.8};
        t.legend_edge = {0.5, 0.5, 0.5, 1};
    }
    t.title = f.title && !f.title->empty() ? f.title : std::nullopt;
    t.xlabel = f.xlabel && !f.xlabel->empty() ? f.xlabel : std::nullopt;
    t.ylabel = f.ylabel && !f.ylabel->empty() ? f.ylabel : std::nullopt;
    if (f.legend) t.legend = f.legend;
    else if (o.show.legend) t.legend = LegendCorner::top_right;
    t.notes = f.notes;
    if (f.font_size) t.font_px = f.font_size->px(o.dpi);
    if (f.font) t.font = *f.font;
    t.font_where = f.font_where;
    return t;
}

Subpath circle(Vec2 c, double r) {
    Subpath s;
    s.closed = true;
    std::vector<Vec2> p = circle_points(c, r);
    for (std::size_t i = 0; i < p.size(); i += 3)
        s.segments.push_back({CubicBezier{p[i], p[i + 1], p[i + 2], p[(i + 3) % p.size()]}, false});
    return s;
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
        figure_ = merged(o.figure, doc.figure);
        if (figure_.marker_size) unit_px_ = figure_.marker_size->px(o.dpi) / kMarkerUnits;
        label_px_ = figure_.label_size ? figure_.label_size->px(o.dpi) : kLabelPx;
    }

    Scene build() {
        Rect curves = doc_.bounds();
        Frame base = frame_for(curves, o_.margin);
        if (fixed_) base = pinned();
        side_ = std::max(base.width, base.height);
        // Input units per lecture unit at the default size (for the labels' room).
        unit_in_input_ = unit_px_ * side_ / kDefaultSide;
        Rect all = curves;
        Scene s;
        s.y_up = y_up_;
        s.axes = o_.show.axes;
        s.grid = o_.show.grid;
        s.texts = scene_text(figure_, o_, curve_colour_);
        text_ = &s.texts;
        if (fixed_) {
            s.frame = base;
            if (s.axes || s.grid) s.data = base;
        } else {
            overlays(all, /*measure=*/true);
            note_bounds(all);
            s.frame = frame_for(all, o_.margin);
            if (s.axes || s.grid) {
                s.data = plot_frame(all, s.frame);
                s.frame = s.data;
            }
        }
        if (!(s.axes || s.grid)) s.data = s.frame;  // the legend's corners, when there are no axes
        u_ = unit_px_;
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
            Color fallback = figure_.palette == Palette::tab10 ? kTab10[i % std::size(kTab10)] : curve_colour_;
            it.stroke = fs.stroke ? *fs.stroke : o_.style.stroke ? *o_.style.stroke : paint(fallback);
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
            if (!c.info.name.empty())
                text_->entries.push_back({c.info.name, it.stroke, it.fill, it.stroke_width, it.dash, it.pen_px, it.dash_px});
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
        const double label_em = label_px_ / unit_px_;  // the label size in lecture units
        for (std::size_t i = 0; i < p.size(); ++i) {
            double chars = 1 + std::to_string(i).size();
            bounds.add(p[i] + Vec2{3 * u + 0.65 * label_em * u * chars, up * (3 * u + 0.75 * label_em * u)});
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
            it.font_size = label_px_;
            it.pen_px = true;
            it.font = text_->font;
            it.color = text_->dark ? text_->text : kLabel;
            items_->push_back(std::move(it));
        }
    }

    // Room for the free texts (`text X Y …`) that the frame made so far
    // does not hold: such a text's anchor point and the box its text
    // covers, at the font size (or the default's at the natural size: a
    // 32nd of its smaller side), measured as
    // label_bounds is, in px at the natural size of that frame; twice, as
    // the room itself makes the frame larger. A text inside leaves the
    // frame as it was.
    void note_bounds(Rect& bounds) const {
        if (figure_.notes.empty()) return;
        for (int pass = 0; pass < 2; ++pass) {
            Frame f = frame_for(bounds, o_.margin);
            const double side = std::max(f.width, f.height);
            const double per_px = side / kDefaultSide;  // input units per px
            // The default size is a 32nd of the canvas's smaller side: of 512 px times the frame's aspect.
            const double font = figure_.font_size ? figure_.font_size->px(o_.dpi)
                                                  : kNoteFontPx * std::min(f.width, f.height) / side;
            for (const FigureNote& n : figure_.notes) {
                SceneItem it;
                anchor_text(it, n.anchor);
                const double w = text_em(n.text) * font;
                // Device-down offsets of the box's top and bottom from the point.
                const double top = it.valign == SceneItem::VAlign::top      ? 0
                                   : it.valign == SceneItem::VAlign::middle ? -0.38 * font
                                   : it.valign == SceneItem::VAlign::bottom ? -font
                                                                            : -0.76 * font;
                const double down = y_up_ ? -per_px : per_px;
                Rect box;
                box.add(n.at);
                for (double dx : {-it.align * w, (1 - it.align) * w})
                    for (double dy : {top, top + font}) box.add(n.at + Vec2{dx * per_px, dy * down});
                const bool inside = box.min.x >= f.x && box.max.x <= f.x + f.width && box.min.y >= f.y &&
                                    box.max.y <= f.y + f.height;
                if (!inside) bounds.add(box);
            }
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
    double unit_px_ = kUnit, label_px_ = kLabelPx;  // marker-size / 4 and label-size, in px
    Document* movable_;  // the same document, when its segments may be moved into the scene
    std::vector<SceneItem>* items_ = nullptr;
    Figure figure_;
    SceneText* text_ = nullptr;
    Color curve_colour_{0, 0, 0, 1};
    double u_ = 1, side_ = 1;
    bool y_up_ = false;
};

}  // namespace

Scene build_scene(const Document& doc, const SceneOptions& options) { return Builder(doc, options).build(); }
Scene build_scene(Document&& doc, const SceneOptions& options) { return Builder(doc, options, &doc).build(); }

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

}  // namespace splice::formats
