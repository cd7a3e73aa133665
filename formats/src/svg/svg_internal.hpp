// What the SVG reader's files share (private to formats/src). The reader in
// the order a document goes through it:
//   svg_reader.cpp    read_svg / convert_svg: the entry points
//   svg_document.cpp  parsing the XML, limits, locations and warnings,
//                     per-element properties (viewport, font size, stroke)
//   svg_values.cpp    attribute values: lengths, transform lists, viewBox,
//                     style properties
//   svg_geometry.cpp  geometry mode: the tree walk, transforms, <use>, nested <svg>
//   svg_shapes.cpp    path, rect, circle, ellipse, line, polyline, polygon as M/L/C/Z
//   svg_sinks.cpp     PathSink adapters: transform, overflow check, into a CurveHandler
//   svg_rewrite.cpp   document mode: the SVG written again with shapes as <path>
//   svg_short.cpp     document mode under --max-error: what the short document drops
// Before them, xml_prepare.cpp prepares the bytes (xml_prepare.hpp) and
// line_index.hpp turns offsets into the lines and columns of messages.
#pragma once

#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include <pugixml.hpp>

#include "../handler_thread.hpp"
#include "../line_index.hpp"

#include <splice/affine.hpp>
#include <splice/formats/xml_prepare.hpp>
#include <splice/formats/path_data.hpp>
#include <splice/formats/svg_reader.hpp>

namespace splice::formats::svg {

// Limits in line with librsvg's and usvg's: nesting depth, element count.
constexpr int kMaxDepth = 1024;
constexpr long long kMaxElements = 1000000;
constexpr long long kMaxUseExpansions = 1000000;

// ---- values (svg_values.cpp) ----

std::string_view trim(std::string_view s);

enum class Axis { x, y, other };

struct Viewport {
    double w = 100, h = 100;
};

// A length in user units; nullopt when malformed (unit unknown, junk).
std::optional<double> parse_length(std::string_view text, Axis axis, const Viewport& vp, double font_size);
// A transform list; nullopt when malformed (the attribute is then ignored).
std::optional<Affine> parse_transform(std::string_view text);

struct ViewBox {
    double x = 0, y = 0, w = 0, h = 0;
};
// "min-x min-y width height"; nullopt unless four numbers with width, height > 0.
std::optional<ViewBox> parse_view_box(std::string_view text);

// The value of a CSS property in a style attribute ("a: b; c: d"), if set.
std::optional<std::string_view> style_property(const pugi::xml_node& e, std::string_view prop);
// The style property, else the presentation attribute.
std::optional<std::string_view> property(const pugi::xml_node& e, const char* name);
// A similarity (rotation, uniform scale, reflection, translation): its scale.
std::optional<double> similarity_scale(const Affine& m);

enum class Kind { shape, container, reference, other };
Kind kind_of(std::string_view element);
// Attributes that become the `d` of the output path, per shape.
bool is_geometry_attribute(std::string_view shape, std::string_view attribute);
// Whether an attribute other than id, d, points, transform refers to a url().
bool has_url(const pugi::xml_node& e);

// ---- sinks (svg_sinks.cpp) ----

// Applies an affine transform on the way to another sink.
class TransformSink final : public PathSink {
public:
    TransformSink(PathSink& next, const Affine& m) : next_(next), m_(m) {}
    void move_to(Vec2 p) override { next_.move_to(m_.apply(p)); }
    void line_to(Vec2 p) override { next_.line_to(m_.apply(p)); }
    void cubic_to(Vec2 a, Vec2 b, Vec2 p) override { next_.cubic_to(m_.apply(a), m_.apply(b), m_.apply(p)); }
    void close() override { next_.close(); }
    // An arc through a similarity (a rotation, a uniform scale, a mirror) is
    // an arc: its radii scaled, its axis turned, its sweep mirrored. Other
    // transforms send the reader's cubics instead.
    bool keeps_arcs() const override {
        return next_.keeps_arcs() && ((m_.a == m_.d && m_.b == -m_.c) || (m_.a == -m_.d && m_.b == m_.c)) && m_.determinant() != 0;
    }
    void arc_to(const ArcParams& arc, std::span<const CubicBezier> pieces) override {
        const bool mirror = m_.determinant() < 0;
        const double k = std::hypot(m_.a, m_.b), turn = std::atan2(m_.b, m_.a) * (180 / std::numbers::pi);
        ArcParams t{m_.apply(arc.p0), arc.rx * k, arc.ry * k, (mirror ? -arc.x_axis_rotation : arc.x_axis_rotation) + turn,
                    arc.large_arc, mirror ? !arc.sweep : arc.sweep, m_.apply(arc.p1)};
        std::vector<CubicBezier> moved;
        moved.reserve(pieces.size());
        for (const CubicBezier& c : pieces) moved.push_back(m_.apply(c));
        next_.arc_to(t, moved);
    }
    void approximated(std::size_t count, double error) override { next_.approximated(count, error * m_.max_scale()); }

private:
    PathSink& next_;
    Affine m_;
};

// Passes coordinates on only while they are finite: relative path data and
// transforms can overflow the double range with finite input
// (`M1e308 0 l1e308 0`, `scale(1e300)`); `overflow` then raises the error.
class FiniteSink final : public PathSink {
public:
    FiniteSink(PathSink& next, std::function<void()> overflow) : next_(next), overflow_(std::move(overflow)) {}
    void move_to(Vec2 p) override { next_.move_to(check(p)); }
    void line_to(Vec2 p) override { next_.line_to(check(p)); }
    void cubic_to(Vec2 a, Vec2 b, Vec2 p) override { next_.cubic_to(check(a), check(b), check(p)); }
    void close() override { next_.close(); }
    bool keeps_arcs() const override { return next_.keeps_arcs(); }
    void arc_to(const ArcParams& arc, std::span<const CubicBezier> pieces) override {
        for (const CubicBezier& c : pieces) check(c.p1), check(c.p2), check(c.p3);
        next_.arc_to(arc, pieces);
    }
    void approximated(std::size_t count, double error) override { next_.approximated(count, error); }

private:
    Vec2 check(Vec2 p);
    PathSink& next_;
    std::function<void()> overflow_;
};

// Streams one shape's subpaths into a CurveHandler in one pass, each point
// through `m` (the shape's transform) and checked as FiniteSink does (one
// sink, not three: a virtual call per command instead of three). A subpath
// says whether it is closed only when it ends (Z, the next M, the end of the
// data): a handler that closes_late() is told then; for any other, the
// segments of the current subpath are held until it ends.
class CurveSink final : public PathSink {
public:
    CurveSink(CurveHandler& h, CurveInfo info, const Affine& m, std::function<void()> overflow)
        : h_(h), info_(std::move(info)), m_(m), overflow_(std::move(overflow)), late_(h.closes_late()) {}
    void move_to(Vec2 p) override;
    void line_to(Vec2 p) override;
    void cubic_to(Vec2 a, Vec2 b, Vec2 p) override;
    void close() override;
    // After the last command: ends the last subpath and the curve.
    void finish();

private:
    Vec2 map(Vec2 p) {
        Vec2 q = m_.apply(p);
        if (!std::isfinite(q.x) || !std::isfinite(q.y)) overflow_();
        return q;
    }
    void to(Vec2 p);  // a line to p, already mapped
    void add(const CubicBezier& c, bool line);
    void start_subpath(bool closed);
    void end_subpath(bool closed);
    CurveHandler& h_;
    CurveInfo info_;
    Affine m_;
    std::function<void()> overflow_;
    std::vector<std::pair<CubicBezier, bool>> held_;  // the current subpath: segment, is a line
    Vec2 start_{}, cur_{};
    bool late_;                 // the handler closes_late()
    bool begun_ = false;        // begin_curve was called
    bool in_subpath_ = false;   // the current subpath has segments
};

// Basis output (SegmentSink) into a PathSink.
class SegmentsToPath final : public SegmentSink {
public:
    explicit SegmentsToPath(PathSink& s) : s_(s) {}
    void segment(const CubicBezier& c) override;
    void line(Vec2 a, Vec2 b) override;
    bool started() const { return started_; }

private:
    void start(Vec2 p);
    PathSink& s_;
    bool started_ = false;
};

// ---- the walker ----

struct Context {
    Affine ctm;        // from this element's parent coordinates to the output's
    Viewport vp;
    double font_size = 16;  // librsvg's and browsers' default, 12pt
    int depth = 0;
    // Inherited stroke properties, to decide whether a transform can be baked
    // without changing how the stroke looks.
    bool stroked = false;
    std::optional<double> stroke_width = 1.0;  // nullopt: not a plain length
    bool dashed = false;
    bool capped = false;  // stroke-linecap round or square: a subpath of length 0 draws a dot
    // Inherited marker properties (start, mid, end) other than none.
    bool markers[3] = {false, false, false};
    // The short document (--max-error, svg_short.cpp): inherited properties
    // whose value is not the initial one (a bit per property), and whether
    // whitespace and text are content here.
    unsigned nondefault = 0;
    bool verbatim = false;
    // How much the coordinates written here are scaled where drawn, at most: by
    // the transforms written above (not baked), nested viewports, and (use_scale,
    // 0 outside what a <use> draws) the <use>s that draw them.
    double scale = 1, use_scale = 0;
};

// What a rect, circle or ellipse written as a <path> carries: its element took no markers.
inline constexpr const char* kUnmark = " marker-start=\"none\" marker-mid=\"none\" marker-end=\"none\"";

// How one element is written: what its transform becomes (svg_rewrite.cpp).
struct Rewrite {
    Kind kind = Kind::other;
    bool root = false;
    bool keep = false;    // --keep-transforms: transform attributes as they are
    bool bake = false;    // the transforms go into the coordinates
    bool wrap = false;    // a nested <svg> in a <g> with the ancestors' transforms
    bool unmark = false;  // a rect, circle or ellipse that markers reach: written as a <path>, it blocks them
    bool as_element = false;         // short document: a shape kept as its own element
    std::string element_name;        // … by this name
    unsigned parent_nondefault = 0;  // short document: the parent's Context::nondefault
    Affine total;         // ancestors' and own transform
    std::optional<Affine> written;  // short document: what is written for it, within the budget
    std::string_view transform_text;  // short document: its own transform kept as written (not baked)
    std::optional<double> new_stroke_width;
};

// One parsed document, walked for its geometry (read_svg) or written again
// (convert_svg).
class Walker {
public:
    // `prepared`: also keep a copy of the prepared bytes (prepare_xml's)
    // before pugixml parses them in place.
    Walker(LineReader& in, const SvgOptions& o, std::string* prepared = nullptr);
    void geometry(CurveHandler& h);  // svg_geometry.cpp
    void document(Output& out);      // svg_rewrite.cpp

private:
    // svg_document.cpp: structure, locations, warnings, per-element properties.
    void check_structure() const;
    std::pair<long long, long long> line_col(std::size_t offset) const;
    std::size_t offset_of(const pugi::xml_node& e) const;
    [[noreturn]] void overflow(const pugi::xml_node& e) const;
    void warn(const pugi::xml_node& e, std::string_view message, std::optional<long long> column = std::nullopt);
    void say(const std::string& located_warning) const;
    Viewport viewport_of(const pugi::xml_node& svg, const Context& ctx);
    double font_size_of(const pugi::xml_node& e, double parent, const Viewport& vp);
    void inherit_stroke(const pugi::xml_node& e, Context& cc);
    Affine own_transform(const pugi::xml_node& e);
    std::optional<double> length(const pugi::xml_node& e, const char* name, Axis axis, const Context& ctx);
    pugi::xml_node by_id(std::string_view id);
    // A <use>'s reference as written: href, else xlink:href (SVG 1.1).
    static std::string_view use_href(const pugi::xml_node& u) {
        std::string_view h = u.attribute("href").value();
        return h.empty() ? std::string_view(u.attribute("xlink:href").value()) : h;
    }
    // Every element in document order, without recursion.
    template <class F>
    void for_each_element(F&& f) {
        pugi::xml_node n = root_;
        while (n) {
            if (n.type() == pugi::node_element) f(n);
            if (n.first_child()) {
                n = n.first_child();
                continue;
            }
            while (n && !n.next_sibling() && n != root_) n = n.parent();
            if (!n || n == root_) break;
            n = n.next_sibling();
        }
    }

    // svg_shapes.cpp: a shape's geometry in its own coordinates.
    void shape(const pugi::xml_node& e, const Context& ctx, PathSink& s);
    PathOptions arc_options() const;
    void path(const pugi::xml_node& e, PathSink& s);
    void rect(const pugi::xml_node& e, const Context& ctx, PathSink& s);
    void ellipse(const pugi::xml_node& e, const Context& ctx, PathSink& s, bool circle);
    void poly(const pugi::xml_node& e, PathSink& s, bool polygon);
    bool poly_basis(const pugi::xml_node& e, const std::vector<Vec2>& pts, PathSink& s, bool polygon);

    // svg_geometry.cpp: geometry mode.
    bool displayed(const pugi::xml_node& e);
    void walk_geometry(const pugi::xml_node& e, const Context& ctx);
    void visit_geometry(const pugi::xml_node& c, Context ctx);
    void shape_geometry(const pugi::xml_node& c, const Context& cc);
    void use_geometry(const pugi::xml_node& u, const Context& ctx, Context cc);
    Affine nested_viewport(const pugi::xml_node& e, const Context& ctx);

    // svg_rewrite.cpp: document mode.
    void mark_use_ancestors();
    void write_attr(std::string_view name, std::string_view value);
    void write_number(double v);
    void write_matrix(const Affine& m);
    void write_node(const pugi::xml_node& n);
    void check_style_sheet(const pugi::xml_node& style);
    void write_element(const pugi::xml_node& e, Context ctx, bool root = false);
    Rewrite plan(const pugi::xml_node& e, const Context& ctx, bool root, Context& cc);
    void plan_stroke(const pugi::xml_node& e, const Context& cc, Rewrite& r);
    void write_start_tag(const pugi::xml_node& e, const Rewrite& r);
    bool write_viewport_attr(const pugi::xml_node& e, const Rewrite& r, std::string_view name, std::string_view value);
    std::optional<ViewBox> geometry_bounds();
    void write_view_box(const std::optional<ViewBox>& vb);
    void stream_shape(const pugi::xml_node& e, const Context& cc, const Affine& m, PathSink& sink);
    void write_shape_data(const pugi::xml_node& e, const Context& cc, const Affine& m, double drawn_scale);
    void write_children(const pugi::xml_node& e, Kind k, const Context& cc);
    std::string min_shape_data(const pugi::xml_node& e, const Context& cc, const Affine& m, double drawn_scale,
                               MinifyReport& report, Vec2* reach = nullptr);
    void add_to_report(const MinifyReport& m1, double drawn_scale);
    std::string shape_name(const pugi::xml_node& e) const;
    bool bare_group(const pugi::xml_node& e, const Rewrite& r, unsigned parent) const;

    // svg_short.cpp: the short document (--max-error).
    struct ShapeElement {
        std::string name;   // the element written: an ellipse with one radius becomes a circle
        std::string attrs;  // the geometry attributes, each with its leading space
        double bound = 0;   // how far any point of the outline moved, at most
        Vec2 where;
    };
    // Bytes a shape takes written as its element, or as a <path> of d (blocking
    // inherited markers when unmark).
    static std::size_t element_size(const ShapeElement& el) { return el.name.size() + el.attrs.size(); }
    static std::size_t path_size(const std::string& d, bool unmark) {
        return 4 + 5 + d.size() + (unmark ? std::string_view(kUnmark).size() : 0);
    }
    // The shape is written as `el`: what the start tag needs.
    static void take_element(Rewrite& r, const ShapeElement& el) {
        r.as_element = true;
        r.element_name = el.name;
    }
    MinifyReport element_report(const pugi::xml_node& e, const ShapeElement& el) const {
        MinifyReport m;
        m.distance = el.bound;
        m.where = el.where;
        m.path = shape_name(e);
        m.paths = 1;
        return m;
    }
    void short_prepare();
    bool kept_id(const pugi::xml_node& e) const;
    bool short_drops_element(const pugi::xml_node& e);
    bool has_kept_id_within(const pugi::xml_node& e);
    bool draws_children(const pugi::xml_node& e);
    void short_inherit(const pugi::xml_node& e, Context& cc);
    bool short_drops_attribute(const pugi::xml_node& e, const pugi::xml_attribute& a, unsigned parent) const;
    std::string short_value(const pugi::xml_node& e, std::string_view name, std::string_view value) const;
    Affine short_matrix(const Affine& m, Vec2 reach, double moved, double tol) const;
    using Attrs = std::vector<std::pair<std::string, std::string>>;
    Attrs short_attrs(const pugi::xml_node& e, unsigned parent) const;
    bool hoisted_out(const pugi::xml_node& e, std::string_view name) const;
    bool short_group(const pugi::xml_node& g, const Rewrite& r, const Context& ctx, const Context& cc);
    void unbake_if_shorter(const pugi::xml_node& e, const Context& ctx, Context& cc, Rewrite& r, std::string& d,
                           std::optional<ShapeElement>& element, MinifyReport& path_report, double& drawn);
    std::optional<ShapeElement> short_shape_element(const pugi::xml_node& e, const Context& cc, const Affine& m,
                                                    double tol);

    const SvgOptions& o_;
    std::string file_;
    std::string text_;
    XmlSourceMap source_map_;  // prepared offsets to the input's (entities expanded)
    LineIndex lines_;          // of the input: source_map_.source after expansion, else text_
    pugi::xml_document doc_;
    pugi::xml_node root_;
    CurveHandler* handler_ = nullptr;
    HandlerThread* thread_ = nullptr;  // geometry of a large document: the handler's thread
    Output* out_ = nullptr;
    long long curve_index_ = 0;
    bool quiet_ = false;        // warnings off (a second pass over the same tree)
    bool box_written_ = false;  // the root's viewBox, computed, is written
    double arc_tolerance_ = 0;
    // <use> expansion (geometry) and its effect on baking (document).
    std::unordered_map<std::string_view, pugi::xml_node> ids_;
    bool ids_built_ = false;
    std::vector<pugi::xml_node> active_uses_;
    long long expansions_ = 0;
    bool in_use_ = false;
    std::unordered_set<const void*> no_bake_;
    // The short document (svg_short.cpp).
    bool short_ = false;
    bool keep_ids_ = false;       // a <style>, <script>, animation or handler may find any id
    bool keep_defaults_ = false;  // a <style> may set what an attribute overrides
    bool scripted_ = false;       // a <script> or handler may find elements by their names
    // Inherited attributes moved between a group and its children: written on an
    // element besides its own (in), or not written there (out).
    std::unordered_map<const void*, Attrs> hoist_in_;
    std::unordered_map<const void*, double> use_scale_;  // a <use>'s target: the largest scale a <use> draws it at
    // How much more than its parent's units e is drawn at, at most: by the
    // transforms written above, nested viewports, and each <use> drawing it.
    double scale_above(const pugi::xml_node& e, const Context& ctx) const {
        auto u = use_scale_.find(e.internal_object());
        return std::max({ctx.scale, ctx.use_scale, u != use_scale_.end() ? u->second : 0.0});
    }
    double nested_scale(const pugi::xml_node& svg, const Context& ctx);
    std::unordered_map<const void*, std::vector<std::string>> hoist_out_;
    std::unordered_set<std::string_view> referenced_, editor_prefixes_, used_prefixes_;
    std::unordered_set<const void*> use_tree_;  // drawn by a <use>: inherits from it
    std::unordered_map<const void*, bool> draws_memo_;
};

}  // namespace splice::formats::svg
