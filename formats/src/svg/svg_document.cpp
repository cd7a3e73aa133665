#include "svg_internal.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>

#include <splice/formats/errors.hpp>
#include <splice/formats/xml_prepare.hpp>

namespace splice::formats::svg {

// Depth and element count over the whole tree, iteratively (the walks
// below recurse, so the depth is bounded before they start).
void Walker::check_structure() const {
    long long elements = 0;
    int depth = 0;
    pugi::xml_node n = doc_.first_child();
    while (n) {
        if (n.type() == pugi::node_element) {
            if (++elements > kMaxElements)
                throw Error(kExitData, file_ + ": more than 1000000 elements (the limit librsvg and usvg also keep)");
        }
        if (pugi::xml_node c = n.first_child()) {
            if (++depth > kMaxDepth) throw Error(kExitData, file_ + ": elements nested deeper than 1024 levels");
            n = c;
            continue;
        }
        while (n && !n.next_sibling()) {
            n = n.parent();
            --depth;
        }
        if (n) n = n.next_sibling();
    }
}

Walker::Walker(LineReader& in, const SvgOptions& o, std::string* prepared) : o_(o), file_(in.name()) {
    // With the newlines' offsets, for lines in messages (pugixml parses in
    // place, turning the newlines of attribute values into spaces).
    std::vector<std::size_t> newlines;
    text_ = prepare_xml(in.read_all(o.max_input_size), file_, {o.strict, o.warn, &source_map_, &newlines});
    lines_ = source_map_.expansions.empty() ? LineIndex(text_, std::move(newlines)) : LineIndex(source_map_.source);
    if (prepared) *prepared = text_;
    unsigned flags = pugi::parse_escapes | pugi::parse_eol | pugi::parse_wconv_attribute | pugi::parse_cdata |
                     pugi::parse_comments | pugi::parse_pi | pugi::parse_ws_pcdata;
    pugi::xml_parse_result r = doc_.load_buffer_inplace(text_.data(), text_.size(), flags, pugi::encoding_auto);
    if (!r) {
        auto [line, col] = line_col(static_cast<std::size_t>(r.offset));
        throw Error(kExitData, located(file_, line, col, std::string("XML: ") + r.description()));
    }
    check_structure();
    root_ = doc_.document_element();
    std::string_view rn = root_ ? root_.name() : "";
    if (rn != "svg") {
        throw Error(kExitData, file_ + ": not an SVG document (the root element is " +
                                   (rn.empty() ? std::string("missing") : "<" + std::string(rn) + ">") + ")");
    }
}

std::pair<long long, long long> Walker::line_col(std::size_t offset) const {
    return lines_.line_col(source_map_.expansions.empty() ? offset : source_map_.source_offset(offset));
}

std::size_t Walker::offset_of(const pugi::xml_node& e) const {
    std::ptrdiff_t o = e.offset_debug();
    return o > 0 ? static_cast<std::size_t>(o - 1) : 0;  // the '<'
}

[[noreturn]] void Walker::overflow(const pugi::xml_node& e) const {
    auto [line, col] = line_col(offset_of(e));
    throw Error(kExitData, located(file_, line, col,
                                   "arithmetic overflow: <" + std::string(e.name()) +
                                       "> has coordinates beyond the double range (after its transforms)"));
}

void Walker::warn(const pugi::xml_node& e, std::string_view message, std::optional<long long> column) {
    if (quiet_) return;  // the pass that counts says it (or, with --strict, refuses)
    auto [line, col] = line_col(offset_of(e));
    std::string where = located(file_, line, column.value_or(col), "");
    if (o_.strict) throw Error(kExitData, where + std::string(message));
    std::string w = where + "warning: " + std::string(message);
    if (thread_) thread_->warning(std::move(w));  // said in its place among the handler's calls
    else say(w);
}

void Walker::say(const std::string& w) const {
    if (o_.warn) o_.warn(w);
    else std::fprintf(stderr, "splice: %s\n", w.c_str());
}

Viewport Walker::viewport_of(const pugi::xml_node& svg, const Context& ctx) {
    Viewport vp = ctx.vp;
    if (auto vb = parse_view_box(svg.attribute("viewBox").value())) return {vb->w, vb->h};
    if (auto w = parse_length(svg.attribute("width").value(), Axis::x, ctx.vp, ctx.font_size)) vp.w = *w;
    if (auto h = parse_length(svg.attribute("height").value(), Axis::y, ctx.vp, ctx.font_size)) vp.h = *h;
    return vp;
}

double Walker::font_size_of(const pugi::xml_node& e, double parent, const Viewport& vp) {
    auto fs = property(e, "font-size");
    if (!fs) return parent;
    std::string_view s = trim(*fs);
    if (!s.empty() && s.back() == '%') {
        PathCursor c(s);
        double v;
        if (c.number(v) && c.offset() + 1 == s.size()) return parent * v / 100;
        return parent;
    }
    auto v = parse_length(s, Axis::other, vp, parent);
    return v && *v >= 0 ? *v : parent;
}

void Walker::inherit_stroke(const pugi::xml_node& e, Context& cc) {
    if (auto v = property(e, "stroke")) {
        std::string_view t = trim(*v);
        if (t != "inherit") cc.stroked = t != "none";
    }
    if (auto v = property(e, "stroke-width")) {
        std::string_view t = trim(*v);
        if (t != "inherit") cc.stroke_width = parse_length(t, Axis::other, cc.vp, cc.font_size);
    }
    if (auto v = property(e, "stroke-linecap")) {
        std::string_view t = trim(*v);
        if (t != "inherit") cc.capped = t == "round" || t == "square";
    }
    if (auto v = property(e, "stroke-dasharray")) {
        std::string_view t = trim(*v);
        if (t != "inherit") cc.dashed = t != "none";
    }
    if (auto v = style_property(e, "marker")) {  // the shorthand exists in CSS only
        std::string_view t = trim(*v);
        if (t != "inherit") cc.markers[0] = cc.markers[1] = cc.markers[2] = t != "none";
    }
    static const char* const kMarkers[3] = {"marker-start", "marker-mid", "marker-end"};
    for (int i = 0; i < 3; ++i)
        if (auto v = property(e, kMarkers[i])) {
            std::string_view t = trim(*v);
            if (t != "inherit") cc.markers[i] = t != "none";
        }
}

// Own transform (identity when absent; warns and ignores when malformed).
Affine Walker::own_transform(const pugi::xml_node& e) {
    auto a = e.attribute("transform");
    if (!a) return {};
    auto m = parse_transform(a.value());
    if (!m) {
        warn(e, "invalid transform " + quote(a.value()) + " ignored");
        return {};
    }
    return *m;
}

std::optional<double> Walker::length(const pugi::xml_node& e, const char* name, Axis axis, const Context& ctx) {
    auto a = e.attribute(name);
    if (!a) return std::nullopt;
    auto v = parse_length(a.value(), axis, ctx.vp, ctx.font_size);
    if (!v) warn(e, std::string("invalid length ") + quote(a.value()) + " in '" + name + "' ignored");
    return v;
}

pugi::xml_node Walker::by_id(std::string_view id) {
    if (!ids_built_) {
        ids_built_ = true;
        for_each_element([&](const pugi::xml_node& e) {
            const char* v = e.attribute("id").value();
            if (*v) ids_.emplace(std::string_view(v), e);
        });
    }
    auto it = ids_.find(id);
    return it == ids_.end() ? pugi::xml_node() : it->second;
}

}  // namespace splice::formats::svg
