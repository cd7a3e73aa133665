#include "svg_internal.hpp"

#include <algorithm>

#include <splice/basis.hpp>
#include <splice/formats/errors.hpp>

namespace splice::formats::svg {

void Walker::geometry(CurveHandler& h) {
    auto walk = [&](CurveHandler& to) {
        handler_ = &to;
        Context ctx;
        ctx.vp = viewport_of(root_, ctx);
        ctx.font_size = font_size_of(root_, ctx.font_size, ctx.vp);
        walk_geometry(root_, ctx);
    };
    read_on_handler_thread(
        text_.size() >= o_.threaded_from, h, [this](const std::string& w) { say(w); },
        [&](CurveHandler& to, HandlerThread* t) {
            thread_ = t;  // warnings go in the handler's stream (svg_document.cpp)
            try {
                walk(to);
            } catch (...) {
                thread_ = nullptr;
                throw;
            }
            thread_ = nullptr;
        });
}

bool Walker::displayed(const pugi::xml_node& e) {
    auto d = property(e, "display");
    return !d || trim(*d) != "none";
}

void Walker::walk_geometry(const pugi::xml_node& e, const Context& ctx) {
    for (auto c : e.children())
        if (c.type() == pugi::node_element) visit_geometry(c, ctx);
}

void Walker::visit_geometry(const pugi::xml_node& c, Context ctx) {
    if (++ctx.depth > kMaxDepth) throw Error(kExitData, file_ + ": elements nested deeper than 1024 levels");
    if (!displayed(c)) return;
    std::string_view n = c.name();
    Kind k = kind_of(n);
    if (k == Kind::reference && !(n == "symbol" && in_use_)) return;
    Context cc = ctx;
    cc.font_size = font_size_of(c, ctx.font_size, ctx.vp);
    cc.ctm = ctx.ctm * own_transform(c);
    if (k == Kind::shape) return shape_geometry(c, cc);  // children of shapes are not rendered
    if (n == "use") return use_geometry(c, ctx, cc);
    if (n == "svg") {
        cc.ctm = ctx.ctm * nested_viewport(c, ctx);
        cc.vp = viewport_of(c, ctx);
    }
    walk_geometry(c, cc);
}

// One shape, one curve (name = id), in one pass of its data.
void Walker::shape_geometry(const pugi::xml_node& c, const Context& cc) {
    CurveInfo info;
    info.name = c.attribute("id").value();
    info.basis = find_basis("bezier");
    info.index = curve_index_++;
    arc_tolerance_ = o_.tolerance > 0 ? o_.tolerance / std::max(cc.ctm.max_scale(), 1e-300) : 0;
    CurveSink cs(*handler_, info, cc.ctm, [&] { overflow(c); });
    shape(c, cc, cs);
    cs.finish();
}

// <use href="#id" x y>: the referenced element drawn under
// ctm · transform · translate(x, y). Cycles are reported; the total
// number of expansions is bounded (nested uses can multiply).
void Walker::use_geometry(const pugi::xml_node& u, const Context& ctx, Context cc) {
    std::string_view h = use_href(u);
    pugi::xml_node target;
    if (!h.empty() && h.front() == '#') target = by_id(h.substr(1));
    if (!target) {
        warn(u, "<use> reference " + quote(h) + " not found; nothing drawn");
        return;
    }
    for (const auto& a : active_uses_)
        if (a == target) {
            warn(u, "<use> reference " + quote(h) + " refers to itself; nothing drawn");
            return;
        }
    if (++expansions_ > kMaxUseExpansions)
        throw Error(kExitData, file_ + ": more than 1000000 <use> expansions");
    double x = length(u, "x", Axis::x, ctx).value_or(0), y = length(u, "y", Axis::y, ctx).value_or(0);
    cc.ctm = cc.ctm * Affine::translate(x, y);
    active_uses_.push_back(target);
    bool in_use = in_use_;
    in_use_ = true;
    visit_geometry(target, cc);
    in_use_ = in_use;
    active_uses_.pop_back();
}

// x/y and viewBox of a nested <svg> (preserveAspectRatio xMidYMid meet).
Affine Walker::nested_viewport(const pugi::xml_node& e, const Context& ctx) {
    double x = length(e, "x", Axis::x, ctx).value_or(0), y = length(e, "y", Axis::y, ctx).value_or(0);
    Affine m = Affine::translate(x, y);
    auto w = length(e, "width", Axis::x, ctx), h = length(e, "height", Axis::y, ctx);
    double W = w.value_or(ctx.vp.w), H = h.value_or(ctx.vp.h);
    if (auto vb = parse_view_box(e.attribute("viewBox").value())) {
        double s = std::min(W / vb->w, H / vb->h);
        double tx = (W - vb->w * s) / 2 - vb->x * s, ty = (H - vb->h * s) / 2 - vb->y * s;
        m = m * Affine{s, 0, 0, s, tx, ty};
    }
    return m;
}

}  // namespace splice::formats::svg
