#include <splice/formats/document.hpp>

#include <splice/formats/bezier_reader.hpp>
#include <splice/formats/input.hpp>
#include <splice/formats/svg_reader.hpp>

namespace splice::formats {

Rect Document::bounds() const {
    Rect r;
    for (const auto& c : curves)
        for (const auto& sp : c.subpaths)
            for (const auto& s : sp.segments) r.add(s.line ? control_bounds(s.c) : tight_bounds(s.c));
    return r;
}

void DocumentBuilder::begin_curve(const CurveInfo& info) {
    CurveRecord rec;
    rec.info = info;
    rec.subpaths.push_back(Subpath{{}, info.params.closed});
    doc_.curves.push_back(std::move(rec));
}

void DocumentBuilder::control_point(std::span<const double> record) {
    doc_.curves.back().points.emplace_back(record.begin(), record.end());
}

void DocumentBuilder::segment(const CubicBezier& c) { doc_.curves.back().subpaths.back().segments.push_back({c, false}); }

void DocumentBuilder::line(Vec2 a, Vec2 b) {
    doc_.curves.back().subpaths.back().segments.push_back({CubicBezier::line(a, b), true});
}

void DocumentBuilder::next_subpath(bool closed) { doc_.curves.back().subpaths.push_back(Subpath{{}, closed}); }

std::vector<CubicBezier> cubics_of(const Subpath& s) {
    std::vector<CubicBezier> out;
    out.reserve(s.segments.size());
    for (const auto& seg : s.segments) out.push_back(seg.c);
    return out;
}

std::vector<CubicBezier> cubics_of(const CurveRecord& c) {
    std::vector<CubicBezier> out;
    for (const auto& sp : c.subpaths)
        for (const auto& seg : sp.segments) out.push_back(seg.c);
    return out;
}
void DocumentBuilder::accuracy(const Accuracy& a) { doc_.curves.back().accuracy = a; }

void replay(const Document& doc, CurveHandler& h) {
    for (const auto& c : doc.curves) {
        CurveInfo info = c.info;
        if (!c.subpaths.empty()) info.params.closed = c.subpaths.front().closed;
        h.begin_curve(info);
        for (const auto& p : c.points) h.control_point(p);
        for (size_t i = 0; i < c.subpaths.size(); ++i) {
            if (i > 0) h.next_subpath(c.subpaths[i].closed);
            for (const auto& s : c.subpaths[i].segments) {
                if (s.line) h.line(s.c.p0, s.c.p3);
                else h.segment(s.c);
            }
        }
        if (c.accuracy) h.accuracy(*c.accuracy);
        h.end_curve();
    }
}

Document read_document(const std::string& path, const Overrides& overrides, std::size_t max_input_size) {
    Document doc;
    LineReader in(path);
    DocumentBuilder b(doc);
    if (is_svg_input(path, in)) {
        SvgOptions o;
        o.overrides = overrides;
        o.max_input_size = max_input_size;
        read_svg(in, o, b);
    } else if (looks_like_bezier(in.peek())) {
        read_bezier(in, b);  // splice's own --to bezier text
    } else {
        read_pts(in, overrides, b);
    }
    return doc;
}

}  // namespace splice::formats
