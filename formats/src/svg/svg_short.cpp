// The short document of `convert --max-error` for SVG input: what the
// rewrite (svg_rewrite.cpp) leaves out and how it shortens values. Only what
// cannot change the rendering is dropped: comments, processing instructions,
// whitespace between elements (never inside text, title, desc, style,
// script, foreignObject, other namespaces or xml:space="preserve"),
// <metadata>, editors' namespaces (Inkscape, Sodipodi, Illustrator,
// Sketch), unused namespace declarations, ids nothing refers to, useless
// <defs> children, empty groups, attribute-less groups, attributes equal
// to their initial value when nothing inherited overrides it. Colours take
// their shortest spelling; circle, ellipse and rect stay elements when that
// is shorter than their path, with numbers shortened within the tolerance.
#include "svg_internal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include <splice/ascii.hpp>
#include <splice/formats/color.hpp>
#include <splice/formats/min_path.hpp>
#include <splice/formats/text.hpp>

namespace splice::formats::svg {
namespace {

// Namespaces whose elements and attributes only editors read.
constexpr std::string_view kEditorNamespaces[] = {
    "http://www.inkscape.org/namespaces/inkscape",
    "http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd",
    "http://inkscape.sourceforge.net/DTD/sodipodi-0.dtd",
    "http://www.bohemiancoding.com/sketch/ns",
    "http://ns.adobe.com/AdobeIllustrator/10.0/",
    "http://ns.adobe.com/AdobeSVGViewerExtensions/3.0/",
    "http://ns.adobe.com/Extensibility/1.0/",
    "http://ns.adobe.com/Flows/1.0/",
    "http://ns.adobe.com/Graphs/1.0/",
    "http://ns.adobe.com/ImageReplacement/1.0/",
    "http://ns.adobe.com/SaveForWeb/1.0/",
    "http://ns.adobe.com/Variables/1.0/",
    "http://ns.adobe.com/XPath/1.0/",
    "http://ns.adobe.com/GenericCustomNamespace/1.0/",
};

enum class Value { color, number, keyword };
struct Initial {
    const char* name;
    Value kind;
    const char* value;
    bool inherited;  // its bit in Context::nondefault is its index here
};
// Presentation properties and their initial values (SVG 2, CSS).
constexpr Initial kInitial[] = {
    {"fill", Value::color, "black", true},
    {"fill-opacity", Value::number, "1", true},
    {"fill-rule", Value::keyword, "nonzero", true},
    {"clip-rule", Value::keyword, "nonzero", true},
    {"stroke", Value::keyword, "none", true},
    {"stroke-width", Value::number, "1", true},
    {"stroke-opacity", Value::number, "1", true},
    {"stroke-linecap", Value::keyword, "butt", true},
    {"stroke-linejoin", Value::keyword, "miter", true},
    {"stroke-miterlimit", Value::number, "4", true},
    {"stroke-dasharray", Value::keyword, "none", true},
    {"stroke-dashoffset", Value::number, "0", true},
    {"marker-start", Value::keyword, "none", true},
    {"marker-mid", Value::keyword, "none", true},
    {"marker-end", Value::keyword, "none", true},
    {"visibility", Value::keyword, "visible", true},
    {"opacity", Value::number, "1", false},
    {"display", Value::keyword, "inline", false},
    {"stop-opacity", Value::number, "1", false},
    {"flood-opacity", Value::number, "1", false},
};
constexpr int kMarkerBit = 12;  // marker-start; mid and end follow

const Initial* initial_of(std::string_view name, int& index) {
    for (int i = 0; i < static_cast<int>(std::size(kInitial)); ++i)
        if (name == kInitial[i].name) return index = i, &kInitial[i];
    return nullptr;
}

// A plain number (a "px" suffix allowed): its value, else nullopt.
std::optional<double> plain_number(std::string_view text) {
    text = trim(text);
    if (text.size() > 2 && text.substr(text.size() - 2) == "px") text.remove_suffix(2);
    PathCursor c(text);
    double v;
    if (!c.number(v) || !c.at_end() || !std::isfinite(v)) return std::nullopt;
    return v;
}

bool is_initial(const Initial& p, std::string_view value) {
    value = trim(value);
    switch (p.kind) {
    case Value::color: {
        auto c = parse_color(value);
        return c && *c == Color{0, 0, 0, 1};
    }
    case Value::number: {
        auto v = plain_number(value);
        return v && *v == std::strtod(p.value, nullptr);
    }
    case Value::keyword: return ascii_iequals(value, p.value);
    }
    return false;
}

bool is_animation(std::string_view n) {
    return n == "animate" || n == "set" || n == "animateTransform" || n == "animateMotion" || n == "animateColor" ||
           n == "discard";
}

bool is_color_property(std::string_view n) {
    return n == "fill" || n == "stroke" || n == "stop-color" || n == "flood-color" || n == "lighting-color" ||
           n == "color";
}

bool is_number_property(std::string_view n) {
    return n == "opacity" || n == "fill-opacity" || n == "stroke-opacity" || n == "stop-opacity" ||
           n == "flood-opacity" || n == "stroke-width" || n == "stroke-miterlimit";
}

std::string_view prefix_of(std::string_view name) {
    std::size_t colon = name.find(':');
    return colon == std::string_view::npos ? std::string_view{} : name.substr(0, colon);
}

// Where whitespace and text are content: never touched.
bool verbatim_element(std::string_view n) {
    return n == "text" || n == "tspan" || n == "textPath" || n == "tref" || n == "title" || n == "desc" ||
           n == "style" || n == "script" || n == "foreignObject" || n.find(':') != std::string_view::npos;
}

// Children of <defs> that draw nothing unless referred to by id.
bool needs_reference(std::string_view n) {
    return n == "linearGradient" || n == "radialGradient" || n == "pattern" || n == "clipPath" || n == "mask" ||
           n == "marker" || n == "symbol" || n == "filter" || n == "g" || n == "path" || n == "rect" ||
           n == "circle" || n == "ellipse" || n == "line" || n == "polyline" || n == "polygon" || n == "use" ||
           n == "image" || n == "text";
}

bool is_wsp(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

bool blank(const char* s) {
    for (; *s; ++s)
        if (!is_wsp(*s)) return false;
    return true;
}

// "#name" of an href, else empty.
std::string_view fragment(std::string_view v) {
    v = trim(v);
    return v.size() > 1 && v.front() == '#' ? v.substr(1) : std::string_view{};
}

}  // namespace

void Walker::short_prepare() {
    short_ = true;
    std::vector<std::pair<pugi::xml_node, pugi::xml_node>> uses;  // (use, target)
    for_each_element([&](const pugi::xml_node& e) {
        std::string_view name = e.name();
        if (name == "style") keep_ids_ = keep_defaults_ = true;
        if (name == "script" || is_animation(name)) keep_ids_ = true;
        if (name == "script") scripted_ = true;
        for (auto a : e.attributes()) {
            std::string_view an = a.name(), v = a.value();
            if (an.substr(0, 2) == "on") keep_ids_ = scripted_ = true;  // event handlers: scripts find elements by id
            if (an.substr(0, 6) == "xmlns:" &&
                std::find(std::begin(kEditorNamespaces), std::end(kEditorNamespaces), trim(v)) !=
                    std::end(kEditorNamespaces))
                editor_prefixes_.insert(an.substr(6));
            if (an == "href" || (an.size() > 5 && an.substr(an.size() - 5) == ":href"))
                if (auto f = fragment(v); !f.empty()) referenced_.insert(f);
            if (an.substr(0, 5) == "aria-") {  // id lists (labelledby, describedby, …)
                std::size_t i = 0;
                while (i < v.size()) {
                    while (i < v.size() && is_wsp(v[i])) ++i;
                    std::size_t j = i;
                    while (j < v.size() && !is_wsp(v[j])) ++j;
                    if (j > i) referenced_.insert(v.substr(i, j - i));
                    i = j;
                }
            }
            for (std::size_t at = v.find("url("); at != std::string_view::npos; at = v.find("url(", at + 4)) {
                std::string_view rest = v.substr(at + 4);
                std::size_t close = rest.find(')');
                std::string_view inside = trim(rest.substr(0, close));
                if (!inside.empty() && (inside.front() == '\'' || inside.front() == '"')) {
                    inside.remove_prefix(1);
                    if (!inside.empty() && (inside.back() == '\'' || inside.back() == '"')) inside.remove_suffix(1);
                }
                if (auto f = fragment(inside); !f.empty()) referenced_.insert(f);
            }
        }
        if (name == "use") {
            if (auto f = fragment(use_href(e)); !f.empty())
                if (pugi::xml_node t = by_id(f)) {
                    uses.push_back({e, t});
                    // What a <use> draws inherits from the <use>, not from its own ancestors.
                    use_tree_.insert(t.internal_object());
                    for (pugi::xml_node d = t.first_child(); d && d != t;) {
                        use_tree_.insert(d.internal_object());
                        if (d.first_child()) d = d.first_child();
                        else {
                            while (d != t && !d.next_sibling()) d = d.parent();
                            if (d != t) d = d.next_sibling();
                        }
                    }
                }
        }
    });
    // The largest scale each <use> target is drawn at: every transform and nested
    // viewport above the <use> (and above a <use> drawing that one), each counted
    // at least 1, the target's own ancestors not at all (`uses`: every <use>
    // and its target, from the pass above).
    bool quiet = quiet_;
    quiet_ = true;
    Context top;
    top.vp = viewport_of(root_, top);
    for (int pass = 0; pass < 4; ++pass)  // a <use> in a target is drawn at that target's scales too
        for (auto [u, t] : uses) {
            double s = 1;
            for (pugi::xml_node a = u; a && a != root_; a = a.parent()) {
                s *= std::max(1.0, own_transform(a).max_scale());
                if (std::string_view(a.name()) == "svg") s *= std::max(1.0, nested_scale(a, top));
                if (auto it = use_scale_.find(a.internal_object()); it != use_scale_.end()) s *= std::max(1.0, it->second);
            }
            double& v = use_scale_[t.internal_object()];
            v = std::max(v, std::isfinite(s) ? s : 1e300);
        }
    quiet_ = quiet;
    // Prefixes still used by what is written.
    std::vector<pugi::xml_node> stack{root_};
    while (!stack.empty()) {
        pugi::xml_node e = stack.back();
        stack.pop_back();
        if (e != root_ && short_drops_element(e)) continue;
        used_prefixes_.insert(prefix_of(e.name()));
        for (auto a : e.attributes()) {
            std::string_view an = a.name();
            if (an.substr(0, 6) != "xmlns:") used_prefixes_.insert(prefix_of(an));
        }
        for (auto c : e.children())
            if (c.type() == pugi::node_element) stack.push_back(c);
    }
}

bool Walker::kept_id(const pugi::xml_node& e) const {
    std::string_view id = e.attribute("id").value();
    return !id.empty() && (keep_ids_ || referenced_.count(id));
}

// An element left out with its subtree.
bool Walker::short_drops_element(const pugi::xml_node& e) {
    std::string_view name = e.name();
    if (name == "metadata") return true;
    if (std::string_view p = prefix_of(name); !p.empty() && editor_prefixes_.count(p)) return true;
    pugi::xml_node parent = e.parent();
    if (parent && std::string_view(parent.name()) == "defs" && needs_reference(name) && !has_kept_id_within(e))
        return true;
    // A shape's children are not drawn: only animations and its title and description mean something.
    if (parent && kind_of(parent.name()) == Kind::shape && !is_animation(name) && name != "title" && name != "desc" &&
        !has_kept_id_within(e))
        return true;
    // An empty group or <defs> (a group with a filter may draw a flood).
    if ((name == "g" || name == "defs") && !kept_id(e) && !e.attribute("filter") && !style_property(e, "filter") &&
        !draws_children(e))
        return true;
    return false;
}

bool Walker::has_kept_id_within(const pugi::xml_node& e) {
    if (kept_id(e)) return true;
    for (auto c : e.children())
        if (c.type() == pugi::node_element && has_kept_id_within(c)) return true;
    return false;
}

// Whether anything of e's content is written: an element not dropped, or text.
bool Walker::draws_children(const pugi::xml_node& e) {
    auto [it, fresh] = draws_memo_.try_emplace(e.internal_object(), false);
    if (!fresh) return it->second;
    bool any = false;
    for (auto c : e.children()) {
        if (c.type() == pugi::node_element) any = !short_drops_element(c);
        else if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) any = !blank(c.value());
        if (any) break;
    }
    draws_memo_[e.internal_object()] = any;
    return any;
}

// The inherited properties' state for e's children, and whether e's
// content is verbatim.
void Walker::short_inherit(const pugi::xml_node& e, Context& cc) {
    for (int i = 0; i < static_cast<int>(std::size(kInitial)); ++i) {
        if (!kInitial[i].inherited) continue;
        auto v = property(e, kInitial[i].name);
        if (!v || trim(*v) == "inherit") continue;
        if (is_initial(kInitial[i], *v)) cc.nondefault &= ~(1u << i);
        else cc.nondefault |= 1u << i;
    }
    if (auto v = style_property(e, "marker"); v && trim(*v) != "inherit")
        for (int i = kMarkerBit; i < kMarkerBit + 3; ++i) {
            if (ascii_iequals(trim(*v), "none")) cc.nondefault &= ~(1u << i);
            else cc.nondefault |= 1u << i;
        }
    std::string_view space = e.attribute("xml:space").value();
    if (verbatim_element(e.name()) || space == "preserve") cc.verbatim = true;
}

// Whether attribute `a` of e is left out; `parent` is the parent's state.
bool Walker::short_drops_attribute(const pugi::xml_node& e, const pugi::xml_attribute& a, unsigned parent) const {
    std::string_view an = a.name(), v = a.value();
    if (an.substr(0, 6) == "xmlns:") {
        std::string_view p = an.substr(6);
        return editor_prefixes_.count(p) || !used_prefixes_.count(p);
    }
    if (std::string_view p = prefix_of(an); !p.empty() && editor_prefixes_.count(p)) return true;
    if (an == "id") return !kept_id(e);
    if (e == root_ && an == "version") return true;
    std::string_view name = e.name();
    if (keep_defaults_ || is_animation(name) || use_tree_.count(e.internal_object()) || style_property(e, an))
        return false;
    // Geometry on a group means nothing (SVG 2: x, y, width and height are
    // properties of svg, rect, image, foreignObject and use only; a child's
    // "inherit" takes a group's initial value, 0).
    if (name == "g" && (an == "x" || an == "y" || an == "width" || an == "height")) return true;
    int index = 0;
    const Initial* p = initial_of(an, index);
    return p && is_initial(*p, v) && !(p->inherited && (parent >> index & 1u));
}

// The shortest equivalent spelling of an attribute's value.
std::string Walker::short_value(const pugi::xml_node& e, std::string_view an, std::string_view v) const {
    if (is_animation(e.name())) return std::string(v);
    if (is_color_property(an))
        if (auto c = shortest_color(trim(v)); c && c->size() < v.size()) return *c;
    if (is_number_property(an))
        if (auto x = plain_number(v); x && trim(v).back() != 'x') {
            std::string s = shortest_decimal_in(*x, *x, *x);
            if (std::strtod(s.c_str(), nullptr) == *x && s.size() < v.size()) return s;
        }
    return std::string(v);
}

// The shortest numbers for matrix m written on a shape whose points (its
// stroke's outline too) lie within `reach` of the origin per axis and whose
// own data moved them by at most `moved` (its units): every point drawn then
// stays within `tol` (in the units m maps into) of where the exact m maps it.
// m itself when nothing shorter fits.
Affine Walker::short_matrix(const Affine& m, Vec2 reach, double moved, double tol) const {
    double slack = tol - m.max_scale() * moved;
    if (!(slack > 0)) return m;
    // A point's move: |Δa·x + Δc·y + Δe| across, |Δb·x + Δd·y + Δf| down;
    // each term gets a third of each axis's share of the slack.
    double t = 0.999 * slack / (3 * std::sqrt(2.0));
    auto near = [&](double v, double reach_v) {
        double w = reach_v > 0 ? t / reach_v : t;
        return std::strtod(shortest_decimal_in(v - w, v + w, v).c_str(), nullptr);
    };
    Affine w{near(m.a, reach.x), near(m.b, reach.x), near(m.c, reach.y), near(m.d, reach.y), near(m.e, 1), near(m.f, 1)};
    double across = std::fabs(w.a - m.a) * reach.x + std::fabs(w.c - m.c) * reach.y + std::fabs(w.e - m.e);
    double down = std::fabs(w.b - m.b) * reach.x + std::fabs(w.d - m.d) * reach.y + std::fabs(w.f - m.f);
    if (!(std::hypot(across, down) + w.max_scale() * moved <= tol) || !(w.determinant() * m.determinant() > 0)) return m;
    return w;
}

// A circle, ellipse or rect as its own element, its numbers the shortest
// that keep every point of its outline within `tol` of the exact one once
// mapped by `m` (identity or a positive axis-aligned scale with a
// translation); nullopt when it must be a path (units, percentages, auto,
// invalid values, another transform).
std::optional<Walker::ShapeElement> Walker::short_shape_element(const pugi::xml_node& e, const Context& cc,
                                                                const Affine& m, double tol) {
    std::string_view name = e.name();
    if (!(m.b == 0 && m.c == 0 && m.a > 0 && m.d > 0)) return std::nullopt;
    // A length with units or a percentage is written as it is (untransformed only).
    std::unordered_map<std::string_view, std::string_view> verbatim;
    bool failed = false;
    auto get = [&](const char* attr, bool required) -> std::optional<double> {
        auto a = e.attribute(attr);
        if (!a) return required ? std::nullopt : std::optional<double>(0.0);
        if (auto v = plain_number(a.value())) return v;
        Axis axis = attr[0] == 'r' && attr[1] == 0 ? Axis::other
                    : (attr[0] == 'x' || attr[0] == 'w' || std::string_view(attr) == "cx" || std::string_view(attr) == "rx")
                        ? Axis::x
                        : Axis::y;
        auto v = length(e, attr, axis, cc);
        if (!v || !m.is_identity()) return failed = true, std::nullopt;
        verbatim[attr] = trim(a.value());
        return v;
    };
    ShapeElement out;
    auto write = [&](const char* attr, const std::string& text) {
        if (auto it = verbatim.find(attr); it != verbatim.end()) {
            out.attrs += ' ';
            out.attrs += attr;
            out.attrs += "=\"";
            out.attrs += xml_escape_verbatim(it->second, XmlPlace::attribute);
            out.attrs += '"';
            return;
        }
        if (text == "0") return;  // the initial value of every attribute written here
        out.attrs += ' ';
        out.attrs += attr;
        out.attrs += "=\"";
        out.attrs += text;
        out.attrs += '"';
    };
    // The shortest text in [lo, hi] and its value (a verbatim attribute: its exact value).
    auto pick = [&](const char* attr, double v, double lo, double hi, double& got) {
        if (verbatim.count(attr)) return got = v, std::string();
        std::string s = shortest_decimal_in(lo, hi, v);
        got = std::strtod(s.c_str(), nullptr);
        return s;
    };
    auto exact = [&](const char* attr, double v, double& got) { return pick(attr, v, v, v, got); };
    if (name == "circle" || name == "ellipse") {
        // The radii as a reader resolves them (SVG 2): for an ellipse a missing
        // or negative radius is auto, the other's value (both: nothing drawn).
        auto cx = get("cx", false), cy = get("cy", false);
        std::optional<double> rx, ry;
        bool auto_x = false, auto_y = false;
        if (name == "circle") {
            if (m.a != m.d) return std::nullopt;
            rx = ry = get("r", true);
        } else {
            rx = e.attribute("rx") ? get("rx", true) : std::nullopt;
            ry = e.attribute("ry") ? get("ry", true) : std::nullopt;
            auto_x = !rx || (*rx < 0 && !(ry && *ry < 0));
            auto_y = !ry || (*ry < 0 && !(rx && *rx < 0));
            if (auto_x) rx = auto_y ? std::nullopt : ry;
            if (auto_y) ry = auto_x ? std::nullopt : rx;
        }
        if (failed || !cx || !cy || !rx || !ry || !(*rx > 0) || !(*ry > 0)) return std::nullopt;
        double X = m.a * *cx + m.e, Y = m.d * *cy + m.f, A = m.a * *rx, B = m.d * *ry, x, y, a, b;
        // One radius for both axes: a <circle> (never shorter as an ellipse), unless the
        // element's name may matter (CSS, scripts, an id something refers to, animations
        // of its attributes) or the radius is a percentage (of the width for rx, of the
        // diagonal for r).
        const char* rsrc = name == "circle" ? "r" : auto_x ? "ry" : "rx";
        auto vr = verbatim.find(rsrc);
        bool percent = vr != verbatim.end() && vr->second.find('%') != std::string_view::npos;
        bool as_circle = name == "circle" ||
                         (A == B && !percent && !keep_defaults_ && !scripted_ && !kept_id(e) && !draws_children(e));
        if (as_circle) {
            if (vr != verbatim.end() && rsrc != std::string_view("r")) verbatim["r"] = vr->second;
            double bc = 0.35 * tol, br = 0.5 * tol;
            std::string tx = pick("cx", X, X - bc, X + bc, x), ty = pick("cy", Y, Y - bc, Y + bc, y);
            std::string tr = pick("r", A, std::max(A - br, A / 2), A + br, a);
            out.bound = std::hypot(x - X, y - Y) + std::fabs(a - A);
            out.name = "circle";
            write("cx", tx), write("cy", ty), write("r", tr);
        } else {
            double q = 0.999 * tol / (2 * std::sqrt(2.0));
            std::string tx = pick("cx", X, X - q, X + q, x), ty = pick("cy", Y, Y - q, Y + q, y);
            std::string ta = pick("rx", A, std::max(A - q, A / 2), A + q, a);
            std::string tb = pick("ry", B, std::max(B - q, B / 2), B + q, b);
            // An auto radius the input relies on stays auto when it resolves to the same
            // value (left out: it follows the one written); else both are written.
            bool one = (auto_x || auto_y) && A == B;
            if (one && auto_x) a = b;
            if (one && auto_y) b = a;
            out.bound = std::hypot(std::fabs(x - X) + std::fabs(a - A), std::fabs(y - Y) + std::fabs(b - B));
            out.name = "ellipse";
            write("cx", tx), write("cy", ty);
            if (!(one && auto_x)) write("rx", ta);
            if (!(one && auto_y)) write("ry", tb);
        }
        out.where = {X + A, Y};
    } else if (name == "rect") {
        auto x0 = get("x", false), y0 = get("y", false), w0 = get("width", true), h0 = get("height", true);
        if (failed || !x0 || !y0 || !w0 || !h0 || !(*w0 > 0) || !(*h0 > 0)) return std::nullopt;
        double X = m.a * *x0 + m.e, Y = m.d * *y0 + m.f, W = m.a * *w0, H = m.d * *h0, x, y, w, h;
        // The corners' radii as a reader resolves them (SVG 2): a negative one is
        // auto, auto takes the other's value, each at most half its side.
        auto plain = [&](const char* attr) {
            auto a = e.attribute(attr);
            return !a || plain_number(a.value()).has_value();
        };
        std::optional<double> rx, ry;  // the input's, >= 0, in its own units
        bool plain_radii = plain("rx") && plain("ry");
        if (plain_radii) {
            if (auto a = e.attribute("rx"); a && *plain_number(a.value()) >= 0) rx = *plain_number(a.value());
            if (auto a = e.attribute("ry"); a && *plain_number(a.value()) >= 0) ry = *plain_number(a.value());
        }
        auto resolve = [](std::optional<double> u, std::optional<double> v, double w2, double h2) {
            if (!u) u = v;
            if (!v) v = u;
            return std::pair{std::min(u.value_or(0), w2), std::min(v.value_or(0), h2)};
        };
        // Resolved where the input has them, then mapped: the radii drawn.
        auto [l1, l2] = resolve(rx, ry, *w0 / 2, *h0 / 2);
        double r1 = m.a * l1, r2 = m.d * l2;
        if (rx) rx = m.a * *rx;
        if (ry) ry = m.d * *ry;
        bool square = plain_radii && (r1 == 0 || r2 == 0);
        if (!square && (e.attribute("rx") || e.attribute("ry"))) {
            // Rounded corners: the numbers stay exact.
            std::string tx = exact("x", X, x), ty = exact("y", Y, y), tw = exact("width", W, w),
                        th = exact("height", H, h);
            write("x", tx), write("y", ty), write("width", tw), write("height", th);
            if (!(x == X && y == Y && w == W && h == H)) return std::nullopt;
            out.bound = 0;
            double r;
            if (plain_radii) {
                // The shortest of the radii that resolve the same: each written or left
                // auto, as resolved or as the input has it.
                std::optional<double> options[] = {std::nullopt, r1, r2, rx, ry};
                std::string best;
                bool found = false;
                for (auto& u : options)
                    for (auto& v : options) {
                        if ((!u && !v) || resolve(u, v, W / 2, H / 2) != std::pair{r1, r2}) continue;
                        std::string t;
                        if (u) t += " rx=\"" + exact("rx", *u, r) + '"';
                        if (v) t += " ry=\"" + exact("ry", *v, r) + '"';
                        if (!found || t.size() < best.size()) best = t, found = true;
                    }
                out.attrs += best;
            } else {
                auto urx = get("rx", false), ury = get("ry", false);
                if (failed || !urx || !ury || *urx < 0 || *ury < 0) return std::nullopt;
                if (e.attribute("rx")) write("rx", exact("rx", m.a * *urx, r));
                if (e.attribute("ry")) write("ry", exact("ry", m.d * *ury, r));
            }
        } else {
            double q = 0.999 * tol / std::sqrt(2.0);
            std::string tx = pick("x", X, X - q, X + q, x), ty = pick("y", Y, Y - q, Y + q, y);
            std::string tw = pick("width", X + W - x, std::max(X + W - q - x, W / 2), X + W + q - x, w);
            std::string th = pick("height", Y + H - y, std::max(Y + H - q - y, H / 2), Y + H + q - y, h);
            if (verbatim.count("width")) w = W;  // written as it is: its edge moves with x
            if (verbatim.count("height")) h = H;
            out.bound = std::hypot(std::max(std::fabs(x - X), std::fabs(x + w - X - W)),
                                   std::max(std::fabs(y - Y), std::fabs(y + h - Y - H)));
            write("x", tx), write("y", ty), write("width", tw), write("height", th);
        }
        out.where = {X, Y};
        out.name = "rect";
    } else {
        return std::nullopt;
    }
    if (!(out.bound <= tol)) return std::nullopt;
    return out;
}

}  // namespace splice::formats::svg
