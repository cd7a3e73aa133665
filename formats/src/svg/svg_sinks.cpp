#include "svg_internal.hpp"

#include <cmath>

namespace splice::formats::svg {

Vec2 FiniteSink::check(Vec2 p) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) overflow_();
    return p;
}

void CurveSink::move_to(Vec2 p) {
    p = map(p);
    end_subpath(false);
    start_ = cur_ = p;
}

void CurveSink::line_to(Vec2 p) { to(map(p)); }

void CurveSink::to(Vec2 p) {
    add(CubicBezier::line(cur_, p), true);
    cur_ = p;
}

void CurveSink::cubic_to(Vec2 a, Vec2 b, Vec2 p) {
    a = map(a), b = map(b), p = map(p);
    add(CubicBezier{cur_, a, b, p}, false);
    cur_ = p;
}

void CurveSink::close() {
    if (in_subpath_ && cur_ != start_) to(start_);
    end_subpath(true);
    cur_ = start_;
}

void CurveSink::finish() {
    end_subpath(false);
    if (begun_) h_.end_curve();
}

void CurveSink::add(const CubicBezier& c, bool line) {
    if (!late_) {
        held_.push_back({c, line});
        in_subpath_ = true;
        return;
    }
    if (!in_subpath_) start_subpath(false);
    in_subpath_ = true;
    if (line) h_.line(c.p0, c.p3);
    else h_.segment(c);
}

// The curve's first subpath (its flag is the curve's) or a further one.
void CurveSink::start_subpath(bool closed) {
    if (!begun_) {
        info_.params.closed = closed;
        h_.begin_curve(info_);
        begun_ = true;
    } else {
        h_.next_subpath(closed);
    }
}

void CurveSink::end_subpath(bool closed) {
    if (!in_subpath_) return;
    in_subpath_ = false;
    if (late_) return h_.subpath_closed(closed);
    start_subpath(closed);
    for (const auto& [c, line] : held_) {
        if (line) h_.line(c.p0, c.p3);
        else h_.segment(c);
    }
    held_.clear();
}

void SegmentsToPath::segment(const CubicBezier& c) {
    start(c.p0);
    s_.cubic_to(c.p1, c.p2, c.p3);
}

void SegmentsToPath::line(Vec2 a, Vec2 b) {
    start(a);
    s_.line_to(b);
}

void SegmentsToPath::start(Vec2 p) {
    if (!started_) s_.move_to(p);
    started_ = true;
}

}  // namespace splice::formats::svg
