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

constexpr const char* kUnmark = " marker-start=\"none\" marker-mid=\"none\" marker-end=\"none\"";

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
        std::string_view h = e.attribute("href").value();
        if (h.empty()) h = e.attribute("xlink:href").value();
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

// How one element is written: what its transform becomes.
struct Rewrite {
    Kind kind = Kind::other;
    bool root = false;
    bool keep = false;    // --keep-transforms: transform attributes as they are
    bool bake = false;    // the transforms go into the coordinates
    bool wrap = false;    // a nested <svg> in a <g> with the ancestors' transforms
    bool unmark = false;  // a rect, circle or ellipse as a <path> blocks inherited markers
    bool as_element = false;         // short document: a shape kept as its own element
    unsigned parent_nondefault = 0;  // short document: the parent's Context::nondefault
    Affine total;         // ancestors' and own transform
    std::optional<double> new_stroke_width;
};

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
    if (short_ && name == "g" && !root && bare_group(e, r, ctx.nondefault)) {
        write_children(e, r.kind, cc);
        return;
    }
    // Short document: a shape's path, or its own element when that is shorter.
    std::string d;
    MinifyReport path_report, element_report;
    std::optional<ShapeElement> element;
    if (short_ && r.kind == Kind::shape) {
        Affine m = r.bake ? cc.ctm : Affine{};
        double drawn = r.bake || r.keep ? 1 : r.total.max_scale();
        d = min_shape_data(e, cc, m, drawn, path_report);
        element = short_shape_element(e, cc, m, o_.max_error / std::max(drawn, 1e-300));
        std::size_t unmark = r.unmark ? std::strlen(kUnmark) : 0;
        // Under CSS, selectors may name the element: it stays whenever it can.
        if (element && (keep_defaults_ || name.size() + element->attrs.size() <= 4 + 5 + d.size() + unmark)) {
            r.as_element = true;
            r.unmark = false;
            element_report.distance = element->bound;
            element_report.where = element->where;
            element_report.path = shape_name(e);
            element_report.paths = 1;
        }
        if (r.as_element) add_to_report(element_report, drawn);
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
    if (!e.first_child()) {
        out_->write("/>");
    } else {
        out_->put('>');
        write_children(e, r.kind, cc);
        out_->write("</");
        out_->write(r.kind == Kind::shape && !r.as_element ? "path" : name);
        out_->put('>');
    }
    if (r.wrap) out_->write("</g>");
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
    out_->write(shape && !r.as_element ? "path" : name);
    if (r.unmark) out_->write(kUnmark);
    for (auto a : e.attributes()) {
        std::string_view an = a.name();
        if (shape && is_geometry_attribute(name, an)) continue;
        if (r.new_stroke_width && an == "stroke-width") continue;
        if (r.unmark && (an == "marker-start" || an == "marker-mid" || an == "marker-end")) continue;
        if (an == "transform" && !r.keep && !r.root) continue;  // baked, or rewritten below as the total
        if (name == "svg" && write_viewport_attr(e, r, an, a.value())) continue;
        if (!short_) write_attr(an, a.value());
        else if (!short_drops_attribute(e, a, r.parent_nondefault)) write_attr(an, short_value(e, an, a.value()));
    }
    bool as_is = r.keep || r.bake || r.wrap;
    if (!as_is && !r.root && !r.total.is_identity() && r.kind != Kind::reference) write_matrix(r.total);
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
                                   MinifyReport& report) {
    MinPathOut min(o_.max_error / std::max(drawn_scale, 1e-300), o_.measure_max_error);
    // Whether anything but moves reaches the path.
    struct Count final : PathSink {
        PathSink& next;
        bool drawn = false;
        explicit Count(PathSink& n) : next(n) {}
        void move_to(Vec2 p) override { next.move_to(p); }
        void line_to(Vec2 p) override { drawn = true, next.line_to(p); }
        void cubic_to(Vec2 a, Vec2 b, Vec2 p) override { drawn = true, next.cubic_to(a, b, p); }
        void close() override { drawn = true, next.close(); }
        bool keeps_arcs() const override { return next.keeps_arcs(); }
        void arc_to(const ArcParams& arc, std::span<const CubicBezier> pieces) override {
            drawn = drawn || !pieces.empty();
            next.arc_to(arc, pieces);
        }
        void approximated(std::size_t n, double error) override { next.approximated(n, error); }
    } count(min);
    stream_shape(e, cc, m, count);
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

// A <g> that the short document leaves out, its children in its place: no
// attribute left, no transform written, nothing that counts its children
// (<switch>, <clipPath>, CSS selectors).
bool Walker::bare_group(const pugi::xml_node& e, const Rewrite& r, unsigned parent) const {
    if (keep_defaults_ || r.wrap) return false;
    std::string_view up = e.parent().name();
    if (up == "switch" || up == "clipPath") return false;
    if (!(r.keep || r.bake) && !r.total.is_identity()) return false;
    for (auto a : e.attributes()) {
        std::string_view an = a.name();
        if (an == "transform" && !r.keep) continue;
        if (!short_drops_attribute(e, a, parent)) return false;
    }
    return true;
}

void Walker::write_children(const pugi::xml_node& e, Kind k, const Context& cc) {
    for (auto c : e.children()) {
        if (short_ && !cc.verbatim && c.type() == pugi::node_pcdata && trim(c.value()).empty()) continue;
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
