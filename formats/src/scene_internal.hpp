// Drawing pieces shared by the scene builder (scene.cpp) and the plot
// layout (axes.cpp): paints, polylines, stroked items and text metrics.
// Internal to formats/src; the interface is scene.hpp.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <splice/formats/scene.hpp>

namespace splice::formats::scene_detail {

inline Paint paint(Color c) { return Paint{false, c}; }
inline const Paint kNone{true, {}};

inline Subpath polyline(const std::vector<Vec2>& p, bool closed) {
    Subpath s;
    s.closed = closed && p.size() > 2;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) s.segments.push_back({CubicBezier::line(p[i], p[i + 1]), true});
    if (s.closed) s.segments.push_back({CubicBezier::line(p.back(), p.front()), true});
    return s;
}

inline SceneItem stroked(std::vector<Subpath> sp, Color c, double width, std::vector<double> dash = {}) {
    SceneItem it;
    it.subpaths = std::move(sp);
    it.stroke = paint(c);
    it.fill = kNone;
    it.stroke_width = width;
    it.dash = std::move(dash);
    it.pen_px = it.dash_px = true;
    return it;
}

// A text's width in em, for room and boxes (Cairo measures it again to
// align it): code points times DejaVu Sans's widest common letters.
inline double text_em(const std::string& s) {
    double n = 0;
    for (unsigned char ch : s) n += (ch & 0xC0) != 0x80;
    return 0.62 * n;
}

// A legend entry's name without one pair of quotes around it (`curve "sin x"`).
inline std::string shown_name(const std::string& name) {
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"') return name.substr(1, name.size() - 2);
    return name;
}

inline void anchor_text(SceneItem& it, TextAnchor a) {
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

}  // namespace splice::formats::scene_detail
