#include "svg_internal.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

#include <splice/formats/errors.hpp>
#include <splice/formats/number.hpp>
#include <splice/formats/text.hpp>
#include <splice/formats/writers.hpp>

namespace splice::formats::svg {

void Walker::document(Output& out) {
    out_ = &out;
    if (!o_.keep_transforms) mark_use_ancestors();
    if (o_.max_error > 0) short_prepare();
    if (!short_) out.write("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    for (auto n : doc_.children()) {
        if (n.type() == pugi::node_element) {
            Context ctx;
            ctx.vp = viewport_of(n, ctx);
            ctx.font_size = font_size_of(n, ctx.font_size, ctx.vp);
            write_element(n, ctx, true);
        } else if (!short_) {
            write_node(n);
        }
    }
    if (!short_) out.put('\n');
}

// Ancestors of elements a <use> refers to: their transforms must stay
// attributes, because the <use> draws its target without them.
void Walker::mark_use_ancestors() {
    for_each_element([&](const pugi::xml_node& e) {
        if (std::string_view(e.name()) != "use") return;
        std::string_view h = use_href(e);
        if (h.empty() || h.front() != '#') return;
        for (pugi::xml_node a = by_id(h.substr(1)).parent(); a && a != root_; a = a.parent())
            no_bake_.insert(a.internal_object());
    });
}

void Walker::write_attr(std::string_view name, std::string_view value) {
    out_->put(' ');
    out_->write(name);
    out_->write("=\"");
    out_->write(xml_escape_verbatim(value, XmlPlace::attribute));
    out_->put('"');
}

void Walker::write_number(double v) {
    char* p = out_->reserve(kMaxNumberChars);
    out_->advance(format_number(p, v, o_.precision));
}

void Walker::write_matrix(const Affine& m) {
    double v[6] = {m.a, m.b, m.c, m.d, m.e, m.f};
    if (short_ && m.b == 0 && m.c == 0) {
        // The same matrix, shorter: translate(e f) or scale(a d), the second number dropped when it may be.
        bool move = m.a == 1 && m.d == 1, scale = m.e == 0 && m.f == 0;
        if (move || scale) {
            out_->write(move ? " transform=\"translate(" : " transform=\"scale(");
            double x = move ? m.e : m.a, y = move ? m.f : m.d;
            write_number(x);
            if (move ? y != 0 : y != x) {
                out_->put(' ');
                write_number(y);
            }
            out_->write(")\"");
            return;
        }
    }
    out_->write(" transform=\"matrix(");
    for (int i = 0; i < 6; ++i) {
        if (i) out_->put(' ');
        write_number(v[i]);
    }
    out_->write(")\"");
}

void Walker::write_node(const pugi::xml_node& n) {
    switch (n.type()) {
    case pugi::node_pcdata: out_->write(xml_escape_verbatim(n.value(), XmlPlace::text)); break;
    case pugi::node_cdata:
        out_->write("<![CDATA[");
        out_->write(n.value());
        out_->write("]]>");
        break;
    case pugi::node_comment:
        if (short_) break;
        out_->write("<!--");
        out_->write(n.value());
        out_->write("-->");
        break;
    case pugi::node_pi:
        if (short_) break;
        out_->write("<?");
        out_->write(n.name());
        if (*n.value()) {
            out_->put(' ');
            out_->write(n.value());
        }
        out_->write("?>");
        break;
    default: break;
    }
}

// CSS in <style> is copied as it is; selectors by a shape's element name
// stop matching once the shape is a <path>. Say so (once per sheet).
void Walker::check_style_sheet(const pugi::xml_node& style) {
    std::string css;
    for (auto c : style.children())
        if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) css += c.value();
    int depth = 0;
    for (std::size_t i = 0; i < css.size(); ++i) {
        char ch = css[i];
        if (ch == '{') ++depth;
        else if (ch == '}') depth = std::max(0, depth - 1);
        if (depth > 0 || !std::isalpha(static_cast<unsigned char>(ch))) continue;
        std::size_t j = i;
        while (j < css.size() && (std::isalnum(static_cast<unsigned char>(css[j])) || css[j] == '-' || css[j] == '_')) ++j;
        std::string_view word(css.data() + i, j - i);
        char before = i > 0 ? css[i - 1] : ' ';
        bool type_selector = before != '.' && before != '#' && before != ':' && before != '-' && before != '[' &&
                             before != '@' && before != '_';
        if (type_selector && kind_of(word) == Kind::shape && word != "path") {
            warn(style, "CSS selector " + quote(word) + " in <style> no longer matches: the shapes are written as <path>");
            return;
        }
        i = j - 1;
    }
}

// Writes an element and its subtree. `ctx.ctm` is what the element's
// coordinates must still be mapped by (the transforms of baked ancestors).
void Walker::write_element(const pugi::xml_node& e, Context ctx, bool root) {
    if (++ctx.depth > kMaxDepth) throw Error(kExitData, file_ + ": elements nested deeper than 1024 levels");
    if (short_ && !root && short_drops_element(e)) return;
    std::string_view name = e.name();
    if (name == "style") check_style_sheet(e);
    Context cc = ctx;
    Rewrite r = plan(e, ctx, root, cc);
    r.parent_nondefault = ctx.nondefault;
    if (short_) short_inherit(e, cc);
    if (short_ && name == "g" && !root &&
        (short_group(e, r, ctx, cc) || (!hoist_in_.count(e.internal_object()) && bare_group(e, r, ctx.nondefault)))) {
        write_children(e, r.kind, cc);
        return;
    }
    // Short document: a shape's path, or its own element when that is shorter.
    std::string d;
    MinifyReport path_report;
    std::optional<ShapeElement> element;
    if (short_ && r.kind == Kind::shape) {
        Affine m = r.bake ? cc.ctm : Affine{};
        double drawn = r.bake || r.keep ? 1 : r.total.max_scale();
        // Drawn where it is, and by each <use> that draws it, larger still (not with
        // --keep-transforms: TOL is then in the shape's own units).
        if (!r.keep) drawn *= scale_above(e, ctx);
        Vec2 reach;
        d = min_shape_data(e, cc, m, drawn, path_report, &reach);
        element = short_shape_element(e, cc, m, o_.max_error / std::max(drawn, 1e-300));
        // Under CSS, selectors may name the element: it stays whenever it can.
        if (element && (keep_defaults_ || element_size(*element) <= path_size(d, r.unmark))) take_element(r, *element);
        // A transform written for the shape: its numbers the shortest that keep every
        // point drawn (the stroke's outline too) within what the budget leaves, when
        // nothing else is drawn in its coordinates (markers, paint servers, clips) and no
        // <use> draws it (under its own transform too).
        if (!r.bake && !r.keep && !r.root && !r.total.is_identity() && !has_url(e) &&
            !use_tree_.count(e.internal_object()) && !cc.markers[0] &&
            !cc.markers[1] && !cc.markers[2] && (!cc.stroked || cc.stroke_width)) {
            double pen = cc.stroked ? std::fabs(*cc.stroke_width) / 2 : 0;
            double moved = r.as_element ? element->bound : path_report.distance;
            r.written = short_matrix(r.total, {reach.x + pen + moved, reach.y + pen + moved}, moved,
                                     o_.max_error / std::max(ctx.scale, 1e-300));
        }
        // Baked, a turned ellipse or rect is a path; with its own transform kept as the
        // input wrote it (exact), it may stay the shorter element.
        if (r.bake && !keep_defaults_) unbake_if_shorter(e, ctx, cc, r, d, element, path_report, drawn);
        if (r.as_element) add_to_report(element_report(e, *element), drawn);
        else add_to_report(path_report, drawn);
        // A path of moves alone draws nothing (without markers, or children that animate it).
        if (!r.as_element && path_report.paths == 0 && !kept_id(e) && !e.first_child() && !keep_defaults_ && !cc.markers[0] &&
            !cc.markers[1] && !cc.markers[2])
            return;
    }
    if (r.wrap) {
        out_->write("<g");
        write_matrix(ctx.ctm);
        out_->put('>');
    }
    write_start_tag(e, r);
    if (short_ && r.kind == Kind::shape) {
        if (r.as_element) {
            out_->write(element->attrs);
        } else {
            out_->write(" d=\"");
            out_->write(d);
            out_->put('"');
        }
        cc.ctm = Affine{};
    } else if (r.kind == Kind::shape) {
        // Unbaked, the transform written scales the coordinates as drawn.
        write_shape_data(e, cc, r.bake ? cc.ctm : Affine{}, r.bake || r.keep ? 1 : r.total.max_scale());
        // Children of a shape are not rendered: copy them untouched.
        cc.ctm = Affine{};
    }
    // Short document: an element whose children are all left out is closed at once.
    if (!e.first_child() || (short_ && !cc.verbatim && !draws_children(e))) {
        out_->write("/>");
    } else {
        out_->put('>');
        write_children(e, r.kind, cc);
        out_->write("</");
        out_->write(r.kind == Kind::shape ? (r.as_element ? std::string_view(r.element_name) : "path") : name);
        out_->put('>');
    }
    if (r.wrap) out_->write("</g>");
}

// How much a nested <svg>'s viewBox scales its content, at most (either axis,
// whatever preserveAspectRatio says).
double Walker::nested_scale(const pugi::xml_node& svg, const Context& ctx) {
    auto vb = parse_view_box(svg.attribute("viewBox").value());
    if (!vb) return 1;
    bool quiet = quiet_;
    quiet_ = true;
    double w = length(svg, "width", Axis::x, ctx).value_or(ctx.vp.w), h = length(svg, "height", Axis::y, ctx).value_or(ctx.vp.h);
    quiet_ = quiet;
    return std::max(w / vb->w, h / vb->h);
}

// Decides how `e` is written; sets up its children's context in `cc`.
Rewrite Walker::plan(const pugi::xml_node& e, const Context& ctx, bool root, Context& cc) {
    std::string_view name = e.name();
    Rewrite r;
    r.root = root;
    r.kind = root ? Kind::other : kind_of(name);
    r.keep = o_.keep_transforms;
    r.total = ctx.ctm * (r.keep ? Affine{} : own_transform(e));
    // Baked: the element's transform (and its ancestors') go into the coordinates.
    r.bake = !r.keep && !root && (r.kind == Kind::shape || r.kind == Kind::container) && !has_url(e) &&
             !no_bake_.count(e.internal_object());
    cc.font_size = font_size_of(e, ctx.font_size, ctx.vp);
    inherit_stroke(e, cc);
    // The scale the children's written coordinates are drawn at: this element's
    // written transform (when not baked), a nested viewport's, a <use>'s.
    if (!root) {
        double own = r.bake ? 1 : r.total.max_scale();
        if (name == "svg") own *= nested_scale(e, ctx);
        cc.scale = ctx.scale * own;
        cc.use_scale = ctx.use_scale * own;
        if (auto u = use_scale_.find(e.internal_object()); u != use_scale_.end())
            cc.use_scale = std::max(cc.use_scale, u->second * std::max(1.0, own));
    }
    if (r.bake && r.kind == Kind::shape && cc.stroked) plan_stroke(e, cc, r);
    if (r.bake) {
        cc.ctm = r.total;
    } else {
        cc.ctm = Affine{};
        if (name == "svg" && !root) {
            r.wrap = !ctx.ctm.is_identity();
            cc.vp = viewport_of(e, ctx);
        }
    }
    r.unmark = r.kind == Kind::shape && (name == "rect" || name == "circle" || name == "ellipse") &&
               (cc.markers[0] || cc.markers[1] || cc.markers[2]);
    return r;
}

// A stroke is drawn in the shape's own coordinates: bake only transforms
// that keep its look (rigid motions; uniform scales also scale the width).
void Walker::plan_stroke(const pugi::xml_node& e, const Context& cc, Rewrite& r) {
    auto s = similarity_scale(r.total);
    if (!s) r.bake = false;
    else if (std::fabs(*s - 1) > 1e-12) {
        if (cc.dashed || !cc.stroke_width || style_property(e, "stroke-width")) r.bake = false;
        else r.new_stroke_width = *cc.stroke_width * *s;
    }
}

// "<name attributes…" with the geometry attributes of a shape left out and
// the transform as planned.
void Walker::write_start_tag(const pugi::xml_node& e, const Rewrite& r) {
    std::string_view name = e.name();
    bool shape = r.kind == Kind::shape;
    out_->put('<');
    out_->write(shape ? (r.as_element ? std::string_view(r.element_name) : "path") : name);
    const bool unmark = r.unmark && !r.as_element;  // a kept element takes no markers anyway
    if (unmark) out_->write(kUnmark);
    for (auto a : e.attributes()) {
        std::string_view an = a.name();
        if (shape && is_geometry_attribute(name, an)) continue;
        if (r.new_stroke_width && an == "stroke-width") continue;
        if (unmark && (an == "marker-start" || an == "marker-mid" || an == "marker-end")) continue;
        if (an == "transform" && !r.keep && !r.root) continue;  // baked, or rewritten below as the total
        if (name == "svg" && write_viewport_attr(e, r, an, a.value())) continue;
        if (!short_) write_attr(an, a.value());
        else if (!short_drops_attribute(e, a, r.parent_nondefault) && !hoisted_out(e, an))
            write_attr(an, short_value(e, an, a.value()));
    }
    if (auto in = hoist_in_.find(e.internal_object()); short_ && in != hoist_in_.end())
        for (const auto& [an, v] : in->second)
            if (!(r.new_stroke_width && an == "stroke-width")) write_attr(an, v);
    bool as_is = r.keep || r.bake || r.wrap;
    if (!r.transform_text.empty()) write_attr("transform", r.transform_text);
    else if (!as_is && !r.root && !r.total.is_identity() && r.kind != Kind::reference) write_matrix(r.written.value_or(r.total));
    if (!as_is && r.kind == Kind::reference && e.attribute("transform")) {
        // Not in the rendered tree at this point: its own transform applies where it is used.
        write_attr("transform", e.attribute("transform").value());
    }
    if (r.new_stroke_width) {
        if (!std::isfinite(*r.new_stroke_width)) overflow(e);
        out_->write(" stroke-width=\"");
        write_number(*r.new_stroke_width);
        out_->put('"');
    }
}

// A width or height an <svg> may carry: a length ≥ 0 (units, %) or auto.
bool valid_size(std::string_view value, Axis axis) {
    if (trim(value) == "auto") return true;
    auto v = parse_length(value, axis, Viewport{}, 16);
    return v && *v >= 0;
}

// width, height and viewBox of an <svg>: what is written must be a number.
// An invalid width or height is dropped; an invalid viewBox of the root is
// recomputed from the geometry's bounds (of a nested <svg>, dropped); each
// with a located warning. A root that loses its width or height and has no
// viewBox gets one from the geometry, so the output still has a size.
// True when the attribute is handled here.
bool Walker::write_viewport_attr(const pugi::xml_node& e, const Rewrite& r, std::string_view name,
                                 std::string_view value) {
    bool has_box = e.attribute("viewBox");
    if (name == "width" || name == "height") {
        if (valid_size(value, name == "width" ? Axis::x : Axis::y)) return false;
        warn(e, std::string(name) + "=" + quote(value) + " is not a valid length: dropped (" +
                    (has_box ? "the viewBox governs" : r.root ? "a viewBox from the geometry's bounds frames it"
                                                              : "100% applies") +
                    ")");
        if (r.root && !has_box && !box_written_) write_view_box(geometry_bounds());
        return true;
    }
    if (name != "viewBox" || parse_view_box(value)) return false;
    std::optional<ViewBox> vb = r.root ? geometry_bounds() : std::nullopt;
    warn(e, "viewBox=" + quote(value) + " is not four finite numbers with a positive width and height: " +
                (vb ? "recomputed from the bounds of the geometry" : "dropped"));
    write_view_box(vb);
    return true;
}

void Walker::write_view_box(const std::optional<ViewBox>& vb) {
    if (!vb) return;
    box_written_ = true;
    out_->write(" viewBox=\"");
    double v[4] = {vb->x, vb->y, vb->w, vb->h};
    for (int i = 0; i < 4; ++i) {
        if (i) out_->put(' ');
        write_number(v[i]);
    }
    out_->put('"');
}

// The bounds of everything the document draws, in the root's user units
// (a geometry pass over the same tree, quiet), or nullopt when it draws
// nothing. A side of zero length becomes as long as the other (or 1).
std::optional<ViewBox> Walker::geometry_bounds() {
    BoundsHandler bounds;
    quiet_ = true;
    long long index = curve_index_, expansions = expansions_;
    geometry(bounds);
    quiet_ = false;
    curve_index_ = index;
    expansions_ = expansions;
    handler_ = nullptr;
    const Rect& b = bounds.bounds();
    if (b.empty || !std::isfinite(b.width()) || !std::isfinite(b.height())) return std::nullopt;
    double w = b.width(), h = b.height();
    double side = std::max(std::max(w, h), 1.0);
    ViewBox vb{b.min.x, b.min.y, w > 0 ? w : side, h > 0 ? h : side};
    if (w == 0) vb.x -= vb.w / 2;
    if (h == 0) vb.y -= vb.h / 2;
    return vb;
}

// The shape's geometry mapped by m into `sink`, checked finite, arcs within
// --tolerance in the coordinates they end up in.
void Walker::stream_shape(const pugi::xml_node& e, const Context& cc, const Affine& m, PathSink& sink) {
    FiniteSink fs(sink, [&] { overflow(e); });
    arc_tolerance_ = o_.tolerance > 0 ? o_.tolerance / std::max(m.max_scale(), 1e-300) : 0;
    if (m.is_identity()) {
        shape(e, cc, fs);
    } else {
        TransformSink ts(fs, m);
        shape(e, cc, ts);
    }
}

// ` d="…"`: the shape's geometry mapped by m.
void Walker::write_shape_data(const pugi::xml_node& e, const Context& cc, const Affine& m, double drawn_scale) {
    out_->write(" d=\"");
    if (o_.max_error > 0) {
        MinifyReport report;
        out_->write(min_shape_data(e, cc, m, drawn_scale, report));
        add_to_report(report, drawn_scale);
    } else {
        PathDataOut exact(*out_, o_.precision);
        stream_shape(e, cc, m, exact);
    }
    out_->put('"');
}

// The shape's `d` through MinPathOut, and what it proved in `report`.
std::string Walker::min_shape_data(const pugi::xml_node& e, const Context& cc, const Affine& m, double drawn_scale,
                                   MinifyReport& report, Vec2* reach) {
    MinPathOut min(o_.max_error / std::max(drawn_scale, 1e-300), o_.measure_max_error);
    // Whether anything but moves reaches the path, and how far from the origin
    // its points are (per axis; the curves lie within their control points).
    struct Count final : PathSink {
        PathSink& next;
        bool drawn = false;
        Vec2 reach{0, 0};
        explicit Count(PathSink& n) : next(n) {}
        void at(Vec2 p) { reach = {std::fmax(reach.x, std::fabs(p.x)), std::fmax(reach.y, std::fabs(p.y))}; }
        void move_to(Vec2 p) override { at(p), next.move_to(p); }
        void line_to(Vec2 p) override { drawn = true, at(p), next.line_to(p); }
        void cubic_to(Vec2 a, Vec2 b, Vec2 p) override { drawn = true, at(a), at(b), at(p), next.cubic_to(a, b, p); }
        void close() override { drawn = true, next.close(); }
        bool keeps_arcs() const override { return next.keeps_arcs(); }
        void arc_to(const ArcParams& arc, std::span<const CubicBezier> pieces) override {
            drawn = drawn || !pieces.empty();
            for (const CubicBezier& q : pieces) at(q.p0), at(q.p1), at(q.p2), at(q.p3);
            next.arc_to(arc, pieces);
        }
        void approximated(std::size_t n, double error) override { next.approximated(n, error); }
    } count(min);
    // A vertex inside a straight run (the next line goes on in the same direction,
    // exactly) is no corner: one line for both. A Z right after its M closes a
    // subpath of no length: with butt caps (or no stroke) it draws nothing. A move
    // that nothing draws from (another move follows, or the end) is left out, but
    // for one. Not under markers: they mark those vertices.
    struct Straight final : PathSink {
        PathSink& next;
        bool pending = false, moved = false, any = false, butt = true;
        Vec2 start, cur, end;  // the subpath's start; the pending line's start and end
        explicit Straight(PathSink& n) : next(n) {}
        void flush() {
            if (moved) next.move_to(start), moved = false, any = true;
            if (pending) next.line_to(end), cur = end, pending = false;
        }
        void finish() {
            if (pending) next.line_to(end), pending = false;
            if (moved && !any) next.move_to(start);  // moves alone: the last one stays
        }
        void move_to(Vec2 p) override {
            if (pending) next.line_to(end), pending = false;  // a move before it: forwarded already
            start = cur = p, moved = true;
        }
        void line_to(Vec2 p) override {
            if (moved) flush();
            if (pending) {
                Vec2 u{end.x - cur.x, end.y - cur.y}, v{p.x - end.x, p.y - end.y};
                if (u.x * v.y - u.y * v.x == 0 && u.x * v.x + u.y * v.y > 0) return void(end = p);
                flush();
            }
            pending = true, end = p;
        }
        void cubic_to(Vec2 a, Vec2 b, Vec2 p) override { flush(), next.cubic_to(a, b, p), cur = p; }
        void close() override {
            if (moved && butt) return;  // nothing since the move: a subpath of no length
            flush(), next.close(), cur = start;
        }
        bool keeps_arcs() const override { return next.keeps_arcs(); }
        void arc_to(const ArcParams& arc, std::span<const CubicBezier> pieces) override {
            flush(), next.arc_to(arc, pieces);
            cur = pieces.empty() ? arc.p1 : pieces.back().p3;
        }
    } straight(count);
    straight.butt = !cc.stroked || !cc.capped;
    bool marked = cc.markers[0] || cc.markers[1] || cc.markers[2];
    stream_shape(e, cc, m, marked ? static_cast<PathSink&>(count) : straight);
    straight.finish();
    if (reach) *reach = count.reach;
    std::string text = min.minify(shape_name(e));
    report = min.report();
    if (!count.drawn) report.paths = 0;  // moves alone: nothing drawn
    return text;
}

// The shape's id, else its element and place, for the -v report.
std::string Walker::shape_name(const pugi::xml_node& e) const {
    std::string name = e.attribute("id").value();
    if (name.empty()) {
        auto [line, col] = line_col(offset_of(e));
        name = "<" + std::string(e.name()) + "> at " + std::to_string(line) + ":" + std::to_string(col);
    }
    return name;
}

// Adds one shape's proof (in its own units, drawn at most drawn_scale) to the run's report.
void Walker::add_to_report(const MinifyReport& m1, double drawn_scale) {
    MinifyReport* r = o_.minify_report;
    if (!r) return;
    double drawn = m1.distance * drawn_scale;  // in the root's units (at most)
    if (r->paths == 0 || drawn > r->distance) r->distance = drawn, r->where = m1.where, r->path = m1.path;
    if (m1.hausdorff >= 0) r->hausdorff = std::max(r->hausdorff, m1.hausdorff * drawn_scale);
    r->paths += m1.paths;
    r->exact += m1.exact;
}

void Walker::write_children(const pugi::xml_node& e, Kind k, const Context& cc) {
    // A title's or description's text is read with its ends trimmed (accessible
    // names, tooltips): the short document leaves its leading and trailing
    // whitespace out, not under xml:space="preserve".
    std::string_view en = e.name();
    bool trim_ends = short_ && (en == "title" || en == "desc");
    for (pugi::xml_node a = e; trim_ends && a; a = a.parent())
        if (auto sp = a.attribute("xml:space")) {
            trim_ends = std::string_view(sp.value()) != "preserve";
            break;
        }
    for (auto c : e.children()) {
        if (short_ && !cc.verbatim && c.type() == pugi::node_pcdata && trim(c.value()).empty()) continue;
        if (trim_ends && c.type() == pugi::node_pcdata && (c == e.first_child() || c == e.last_child())) {
            std::string_view t = c.value();
            if (c == e.first_child()) t.remove_prefix(std::min(t.size(), t.find_first_not_of(" \t\r\n")));
            if (c == e.last_child()) t = t.substr(0, t.find_last_not_of(" \t\r\n") + 1);
            out_->write(xml_escape_verbatim(t, XmlPlace::text));
            continue;
        }
        if (c.type() == pugi::node_element) {
            Context child = cc;
            if (k == Kind::reference || k == Kind::shape) child.ctm = Affine{};
            write_element(c, child);
        } else {
            write_node(c);
        }
    }
}

}  // namespace splice::formats::svg
