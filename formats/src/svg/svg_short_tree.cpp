// The short document's decisions over the tree (convert --max-error on SVG
// input): groups left out or given their children's shared attributes, and a
// shape's own transform kept as written where that is shorter than baking it.
#include "svg_internal.hpp"

#include <algorithm>
#include <cstring>

#include <splice/formats/text.hpp>

namespace splice::formats::svg {

// A shape whose own transform (the only one above it) would be baked: the
// same shape in its own coordinates, the transform written as the input has
// it, when that is shorter (an ellipse turned by rotate() stays an ellipse,
// not a path). Its numbers then move within TOL over the transform's scale.
void Walker::unbake_if_shorter(const pugi::xml_node& e, const Context& ctx, Context& cc, Rewrite& r, std::string& d,
                               std::optional<ShapeElement>& element, MinifyReport& path_report, double& drawn) {
    auto t = e.attribute("transform");
    std::string_view text = trim(t.value());
    if (!t || text.empty() || !ctx.ctm.is_identity() || r.total.is_identity() || style_property(e, "transform") ||
        use_tree_.count(e.internal_object()))
        return;
    const std::size_t baked = r.as_element ? element_size(*element) : path_size(d, r.unmark);
    const std::size_t transform = 13 + xml_escape_verbatim(text, XmlPlace::attribute).size();  // ` transform=""`
    if (transform >= baked) return;
    Context own = cc;
    own.ctm = Affine{};
    const double scale = r.total.max_scale() * scale_above(e, ctx);
    MinifyReport own_path;
    std::string own_d = min_shape_data(e, own, Affine{}, scale, own_path, nullptr);
    std::optional<ShapeElement> own_element = short_shape_element(e, own, Affine{}, o_.max_error / std::max(scale, 1e-300));
    const bool as_element = own_element && element_size(*own_element) <= path_size(own_d, r.unmark);
    const std::size_t unbaked = transform + (as_element ? element_size(*own_element) : path_size(own_d, r.unmark));
    if (unbaked >= baked) return;
    r.bake = false;
    r.new_stroke_width.reset();
    r.transform_text = text;
    cc.ctm = Affine{};
    drawn = scale;
    d = std::move(own_d);
    path_report = own_path;
    element = std::move(own_element);
    r.as_element = false;
    if (as_element) take_element(r, *element);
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
        if (!short_drops_attribute(e, a, parent) && !hoisted_out(e, an)) return false;
    }
    return true;
}

namespace {
// Inherited presentation attributes: on a group or on each of its children
// alike, they give the children the same computed values (markers aside: a
// rect, circle or ellipse written as a path blocks them with its own).
constexpr std::string_view kInheritedAttrs[] = {
    "fill", "fill-opacity", "fill-rule", "clip-rule", "stroke", "stroke-width", "stroke-opacity", "stroke-linecap",
    "stroke-linejoin", "stroke-miterlimit", "stroke-dasharray", "stroke-dashoffset", "visibility", "color",
    "font-family", "font-size", "font-style", "font-variant", "font-weight", "font-stretch", "text-anchor",
    "letter-spacing", "word-spacing", "writing-mode", "direction", "dominant-baseline", "text-rendering",
    "shape-rendering", "image-rendering", "color-rendering", "color-interpolation", "paint-order"};
bool inherited_attr(std::string_view n) {
    return std::find(std::begin(kInheritedAttrs), std::end(kInheritedAttrs), n) != std::end(kInheritedAttrs);
}
// Elements that draw what they inherit: a group's attributes may move to or from them.
bool inheriting(std::string_view n) {
    return kind_of(n) == Kind::shape || n == "g" || n == "text" || n == "use" || n == "image" || n == "a";
}
}  // namespace

bool Walker::hoisted_out(const pugi::xml_node& e, std::string_view an) const {
    auto out = hoist_out_.find(e.internal_object());
    return out != hoist_out_.end() && std::find(out->second.begin(), out->second.end(), an) != out->second.end();
}

// The short document's own attributes of e, as written (name, value): its
// presentation attributes, those moved to it, not its geometry or transform.
Walker::Attrs Walker::short_attrs(const pugi::xml_node& e, unsigned parent) const {
    Attrs v;
    std::string_view name = e.name();
    for (auto a : e.attributes()) {
        std::string_view an = a.name();
        if (an == "transform" || (kind_of(name) == Kind::shape && is_geometry_attribute(name, an))) continue;
        if (short_drops_attribute(e, a, parent) || hoisted_out(e, an)) continue;
        v.push_back({std::string(an), short_value(e, an, a.value())});
    }
    if (auto in = hoist_in_.find(e.internal_object()); in != hoist_in_.end()) v.insert(v.end(), in->second.begin(), in->second.end());
    return v;
}

// A group's inherited attributes in the short document: a group with one
// child and nothing but such attributes gives them to the child and is left
// out (true); the attributes its children all have alike go to the group
// when that is shorter (hoist_in_/hoist_out_). Not where the tree's shape is
// seen (CSS, <switch>, <clipPath>, what a <use> draws).
bool Walker::short_group(const pugi::xml_node& g, const Rewrite& r, const Context& ctx, const Context& cc) {
    if (keep_defaults_ || r.wrap || use_tree_.count(g.internal_object())) return false;
    std::string_view up = g.parent().name();
    if (up == "switch" || up == "clipPath") return false;
    if (!(r.keep || r.bake) && !r.total.is_identity()) return false;
    if (r.keep && g.attribute("transform")) return false;
    std::vector<pugi::xml_node> kids;
    bool passive = false;  // a title or desc: the group's own
    for (auto c : g.children()) {
        if ((c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) && !trim(c.value()).empty()) return false;
        if (c.type() != pugi::node_element || short_drops_element(c)) continue;
        std::string_view n = c.name();
        if (n == "title" || n == "desc") passive = true;
        else if (!inheriting(n) || use_tree_.count(c.internal_object())) return false;
        else kids.push_back(c);
    }
    Attrs own = short_attrs(g, ctx.nondefault);
    if (kids.size() == 1 && !passive) {
        pugi::xml_node c = kids[0];
        for (const auto& [an, v] : own)
            if (!inherited_attr(an) || c.attribute(an.c_str()) || style_property(c, an)) return false;
        if (!own.empty()) hoist_in_[c.internal_object()] = own;
        return true;
    }
    if (kids.size() < 2) return false;
    // Baked under a scale, a stroked child writes its own stroke-width.
    bool rescaled = false;
    quiet_ = true;
    for (auto c : kids) {
        Context tmp;
        rescaled = rescaled || plan(c, cc, false, tmp).new_stroke_width.has_value();
    }
    quiet_ = false;
    std::vector<Attrs> theirs;
    for (auto c : kids) theirs.push_back(short_attrs(c, cc.nondefault));
    Attrs common;
    for (const auto& [an, v] : theirs[0]) {
        if (!inherited_attr(an) || (rescaled && an == "stroke-width") || g.attribute(an.c_str()) ||
            style_property(g, an) || hoist_in_.count(g.internal_object()))
            continue;
        bool all = std::all_of(theirs.begin() + 1, theirs.end(), [&](const Attrs& t) {
            return std::find(t.begin(), t.end(), std::pair{an, v}) != t.end();
        });
        if (all) common.push_back({an, v});
    }
    long saved = 0;
    for (const auto& [an, v] : common) saved += static_cast<long>((kids.size() - 1) * (an.size() + v.size() + 4));
    bool bare = !hoist_in_.count(g.internal_object()) && bare_group(g, r, ctx.nondefault);
    if (common.empty() || saved <= (bare ? 7 : 0)) return false;
    hoist_in_[g.internal_object()] = common;
    for (auto c : kids)
        for (const auto& a : common) hoist_out_[c.internal_object()].push_back(a.first);
    return false;
}

}  // namespace splice::formats::svg
