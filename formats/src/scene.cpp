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

// A text's width in em, for room and boxes (Cairo measures it again to
// align it): code points times DejaVu Sans's widest common letters.
double text_em(const std::string& s) {
    double n = 0;
    for (unsigned char ch : s) n += (ch & 0xC0) != 0x80;
    return 0.62 * n;
}

// A legend entry's name without one pair of quotes around it (`curve "sin x"`).
std::string shown_name(const std::string& name) {
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"') return name.substr(1, name.size() - 2);
    return name;
}

void anchor_text(SceneItem& it, TextAnchor a) {
    switch (a) {
    case TextAnchor::center: it.align = 0.5, it.valign = SceneItem::VAlign::middle; break;
    case TextAnchor::north: it.align = 0.5, it.valign = SceneItem::VAlign::top; break;
    case TextAnchor::south: it.align = 0.5, it.valign = SceneItem::VAlign::bottom; break;
    case TextAnchor::east: it.align = 1, it.valign = SceneItem::VAlign::middle; break;
    case TextAnchor::west: it.align = 0, it.valign = SceneItem::VAlign::middle; break;
    case TextAnchor::north_east: it.align = 1, it.valign = SceneItem::VAlign::top; break;
    case TextAnchor::north_west: it.align = 0, it.valign = SceneItem::VAlign::top; break;
    case TextAnchor::south_east: it.align = 1, it.valign = SceneItem::VAlign::bottom; break;
    case TextAnchor::south_west: it.align = 0, it.valign = SceneItem::VAlign::bottom; break;
    }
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
