#include "svg_internal.hpp"

#include <algorithm>

#include <splice/basis.hpp>
#include <splice/circle.hpp>

namespace splice::formats::svg {

// Emits a shape's geometry in its own coordinates.
void Walker::shape(const pugi::xml_node& e, const Context& ctx, PathSink& s) {
    std::string_view n = e.name();
    if (n == "path") return path(e, s);
    if (n == "rect") return rect(e, ctx, s);
    if (n == "circle" || n == "ellipse") return ellipse(e, ctx, s, n == "circle");
    if (n == "line") {
        double x1 = length(e, "x1", Axis::x, ctx).value_or(0), y1 = length(e, "y1", Axis::y, ctx).value_or(0);
        double x2 = length(e, "x2", Axis::x, ctx).value_or(0), y2 = length(e, "y2", Axis::y, ctx).value_or(0);
        s.move_to({x1, y1});
        s.line_to({x2, y2});
        return;
    }
    poly(e, s, n == "polygon");
}

// How arcs and round shapes are cut into cubics here: pieces of at most 90°,
// and within the tolerance(s) when there are any (in this element's units).
PathOptions Walker::arc_options() const {
    PathOptions po;
    po.arc_tolerance = arc_tolerance_;
    po.arc_relative_tolerance = o_.arc_relative_tolerance;
    return po;
}

void Walker::path(const pugi::xml_node& e, PathSink& s) {
    auto a = e.attribute("d");
    if (!a) return;
    std::string_view d = a.value();
    if (auto err = parse_path(d, s, arc_options()))
        warn(e, "path data: " + err->message + "; the path is drawn up to there", column_of(d, err->offset));
}

void Walker::rect(const pugi::xml_node& e, const Context& ctx, PathSink& s) {
    double x = length(e, "x", Axis::x, ctx).value_or(0), y = length(e, "y", Axis::y, ctx).value_or(0);
    auto w = length(e, "width", Axis::x, ctx), h = length(e, "height", Axis::y, ctx);
    if (!w || !h) return;  // auto: 0, not rendered
    if (*w < 0 || *h < 0) {
        warn(e, "rect: negative width or height; not rendered");
        return;
    }
    if (*w == 0 || *h == 0) return;
    auto rx = length(e, "rx", Axis::x, ctx), ry = length(e, "ry", Axis::y, ctx);
    // SVG 2: a negative value is an error, treated as auto; auto takes the other's value.
    if (rx && *rx < 0) {
        warn(e, "rect: negative rx treated as auto");
        rx.reset();
    }
    if (ry && *ry < 0) {
        warn(e, "rect: negative ry treated as auto");
        ry.reset();
    }
    if (!rx) rx = ry;
    if (!ry) ry = rx;
    double r1 = std::min(rx.value_or(0), *w / 2), r2 = std::min(ry.value_or(0), *h / 2);
    if (r1 == 0 || r2 == 0) {
        s.move_to({x, y});
        s.line_to({x + *w, y});
        s.line_to({x + *w, y + *h});
        s.line_to({x, y + *h});
        s.close();
        return;
    }
    double kx = kQuarterCircleKappa * r1, ky = kQuarterCircleKappa * r2, x2 = x + *w, y2 = y + *h;
    s.move_to({x + r1, y});
    if (const PathOptions po = arc_options(); po.arc_tolerance > 0 || po.arc_relative_tolerance > 0) {
        // The corners as the true quarter ellipses, within the tolerance (as ellipse() does).
        auto corner = [&](Vec2 from, Vec2 to) { arc_into({from, r1, r2, 0, false, true, to}, s, po); };
        s.line_to({x2 - r1, y});
        corner({x2 - r1, y}, {x2, y + r2});
        s.line_to({x2, y2 - r2});
        corner({x2, y2 - r2}, {x2 - r1, y2});
        s.line_to({x + r1, y2});
        corner({x + r1, y2}, {x, y2 - r2});
        s.line_to({x, y + r2});
        corner({x, y + r2}, {x + r1, y});
        s.close();
        return;
    }
    s.line_to({x2 - r1, y});
    s.cubic_to({x2 - r1 + kx, y}, {x2, y + r2 - ky}, {x2, y + r2});
    s.line_to({x2, y2 - r2});
    s.cubic_to({x2, y2 - r2 + ky}, {x2 - r1 + kx, y2}, {x2 - r1, y2});
    s.line_to({x + r1, y2});
    s.cubic_to({x + r1 - kx, y2}, {x, y2 - r2 + ky}, {x, y2 - r2});
    s.line_to({x, y + r2});
    s.cubic_to({x, y + r2 - ky}, {x + r1 - kx, y}, {x + r1, y});
    s.close();
}

void Walker::ellipse(const pugi::xml_node& e, const Context& ctx, PathSink& s, bool circle) {
    double cx = length(e, "cx", Axis::x, ctx).value_or(0), cy = length(e, "cy", Axis::y, ctx).value_or(0);
    std::optional<double> rx, ry;
    if (circle) {
        rx = ry = length(e, "r", Axis::other, ctx);
    } else {
        rx = length(e, "rx", Axis::x, ctx);
        ry = length(e, "ry", Axis::y, ctx);
        // SVG 2: a negative radius is an error, treated as auto; auto takes the other radius.
        if (rx && *rx < 0 && !(ry && *ry < 0)) {
            warn(e, "ellipse: negative rx treated as auto");
            rx.reset();
        }
        if (ry && *ry < 0 && !(rx && *rx < 0)) {
            warn(e, "ellipse: negative ry treated as auto");
            ry.reset();
        }
        if (!rx) rx = ry;
        if (!ry) ry = rx;
    }
    if (!rx || !ry) return;
    if (*rx < 0 || *ry < 0) {
        warn(e, std::string(circle ? "circle: negative r" : "ellipse: negative radius") + "; not rendered");
        return;
    }
    if (*rx == 0 || *ry == 0) return;
    double a = *rx, b = *ry, ka = kQuarterCircleKappa * a, kb = kQuarterCircleKappa * b;
    // From (cx + rx, cy) with positive angles (clockwise on screen), as SVG 2 says.
    s.move_to({cx + a, cy});
    if (const PathOptions po = arc_options(); po.arc_tolerance > 0 || po.arc_relative_tolerance > 0) {
        // A tolerance asks for the true ellipse (a measurement, --max-error):
        // four quarter arcs, each in pieces within it, not 2.7e-4·r off.
        const Vec2 q[5] = {{cx + a, cy}, {cx, cy + b}, {cx - a, cy}, {cx, cy - b}, {cx + a, cy}};
        for (int i = 0; i < 4; ++i) arc_into({q[i], a, b, 0, false, true, q[i + 1]}, s, po);
        s.close();
        return;
    }
    s.cubic_to({cx + a, cy + kb}, {cx + ka, cy + b}, {cx, cy + b});
    s.cubic_to({cx - ka, cy + b}, {cx - a, cy + kb}, {cx - a, cy});
    s.cubic_to({cx - a, cy - kb}, {cx - ka, cy - b}, {cx, cy - b});
    s.cubic_to({cx + ka, cy - b}, {cx + a, cy - kb}, {cx + a, cy});
    s.close();
}

void Walker::poly(const pugi::xml_node& e, PathSink& s, bool polygon) {
    auto attr = e.attribute("points");
    std::string_view text = attr.value();
    std::vector<Vec2> pts;
    PathCursor c(text);
    c.skip_wsp();
    double v[2];
    int n = 0;
    std::optional<std::size_t> bad;
    while (!c.at_end()) {
        if (!c.number(v[n])) {
            bad = c.offset();
            break;
        }
        if (++n == 2) {
            pts.push_back({v[0], v[1]});
            n = 0;
        }
        c.skip_comma_wsp();
    }
    if (bad) warn(e, std::string(e.name()) + ": invalid points data; drawn up to there", column_of(text, *bad));
    else if (n == 1) warn(e, std::string(e.name()) + ": odd number of coordinates; the last one is ignored");
    if (pts.size() < 2) return;

    if (poly_basis(e, pts, s, polygon)) return;
    s.move_to(pts[0]);
    for (std::size_t i = 1; i < pts.size(); ++i) s.line_to(pts[i]);
    if (polygon) s.close();
}

// The points through the basis of --basis, with the other overrides applied
// as for a .pts curve (a polygon is closed unless --open, where the basis can
// close); false (nothing emitted) without --basis, or on a diagnostic.
bool Walker::poly_basis(const pugi::xml_node& e, const std::vector<Vec2>& pts, PathSink& s, bool polygon) {
    if (!o_.overrides.basis) return false;
    std::string basis;
    BasisParams params;
    params.closed = polygon;
    apply_overrides(o_.overrides, basis, params);
    const BasisSpec* spec = find_basis(basis);
    if (!spec) return false;
    params.closed = params.closed && spec->closable;
    CurveDriver driver(basis, params);
    std::string who = std::string(e.name()) + " with basis " + std::string(spec->name) + ": ";
    if (auto d = driver.check()) {
        warn(e, who + d->message + "; drawn with straight lines");
        return false;
    }
    // Convert into a buffer first so that a late diagnostic leaves nothing half-drawn.
    struct Buffer final : SegmentSink {
        std::vector<std::pair<CubicBezier, bool>> segs;
        void segment(const CubicBezier& c) override { segs.push_back({c, false}); }
        void line(Vec2 a, Vec2 b) override { segs.push_back({CubicBezier::line(a, b), true}); }
    } buf;
    driver.start(buf);
    MaybeDiagnostic d;
    for (std::size_t i = 0; i < pts.size() && !d; ++i) {
        double rec[2] = {pts[i].x, pts[i].y};
        d = driver.push(rec);
    }
    if (!d) d = driver.finish();
    if (d) {
        warn(e, who + d->message + "; drawn with straight lines");
        return false;
    }
    SegmentsToPath out(s);
    for (auto& [c, line] : buf.segs) {
        if (line) out.line(c.p0, c.p3);
        else out.segment(c);
    }
    if (out.started() && (driver.params().closed || polygon)) s.close();
    return true;
}

}  // namespace splice::formats::svg
