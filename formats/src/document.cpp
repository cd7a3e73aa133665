#include <splice/formats/document.hpp>

#include "handler_thread.hpp"

#include <splice/formats/bezier_reader.hpp>
#include <splice/formats/errors.hpp>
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
    if (keep_points_) doc_.curves.back().points.emplace_back(record.begin(), record.end());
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

namespace {

// A large .pts file (from SvgOptions::threaded_from, 4 MiB) is read and
// converted on this thread while the handler (a writer formatting numbers)
// works on a second one: the same calls in the same order (HandlerThread).
// An error of the reader is thrown after the handler has had every call made
// before it, as on one thread; a handler's error stops the reader.
void read_pts_maybe_threaded(LineReader& in, const SvgOptions& options, CurveHandler& handler, const PtsOptions& pts) {
    read_on_handler_thread(in.file_size() >= options.threaded_from, handler, [](const std::string&) {},
                           [&](CurveHandler& to, HandlerThread*) { read_pts(in, options.overrides, to, pts); });
}

}  // namespace

void read_curves(LineReader& in, InputKind kind, const SvgOptions& options, CurveHandler& handler,
                 const PtsOptions& pts) {
    switch (kind) {
        case InputKind::svg: return read_svg(in, options, handler);
        case InputKind::bezier: return read_bezier(in, handler);  // splice's own --to bezier text
        case InputKind::pts: return read_pts_maybe_threaded(in, options, handler, pts);
        case InputKind::pdf:
        case InputKind::png: break;
    }
    throw Error(kExitData, in.name() + ": " + input_kind_name(kind) +
                               " input holds no curves (curves come from .pts, Bézier text or SVG)");
}

Document read_document(LineReader& in, InputKind kind, const Overrides& overrides, std::size_t max_input_size,
                       const PtsOptions& pts, bool keep_points) {
    Document doc;
    DocumentBuilder b(doc, keep_points);
    SvgOptions o;
    o.overrides = overrides;
    o.tolerance = overrides.tolerance.value_or(0);
    o.arc_relative_tolerance = overrides.arc_relative_tolerance.value_or(0);
    o.max_input_size = max_input_size;
    read_curves(in, kind, o, b, pts);
    return doc;
}

Document read_document(const std::string& path, const Overrides& overrides, std::size_t max_input_size,
                       const PtsOptions& pts, bool keep_points) {
    LineReader in(path);
    return read_document(in, sniff_input(path, in), overrides, max_input_size, pts, keep_points);
}

}  // namespace splice::formats
