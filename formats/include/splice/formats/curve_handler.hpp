// What readers hand their curves to (CurveHandler), and the one way a
// curve's settings become a converter (the curve driver): the command line's
// Overrides applied over the file's settings, validation, the basis
// converter. The .pts reader and the SVG reader's --basis smoothing of
// polyline and polygon points both go through it.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <splice/basis.hpp>
#include <splice/formats/color.hpp>
#include <splice/formats/figure.hpp>
#include <splice/formats/length.hpp>

namespace splice::formats {

// Command-line values that override every curve's directives.
struct Overrides {
    std::optional<std::string> basis;
    std::optional<double> tension;
    std::optional<bool> closed;
    std::optional<Ends> ends;
    std::optional<int> degree;
    std::optional<double> tolerance;  // --tolerance: absolute, > 0
    // SVG arcs also within this × the arc's larger radius (splice distance's default).
    std::optional<double> arc_relative_tolerance;
    bool points_only = false;         // .pts: records to the handler, no basis converter (splice fit)
};

// A curve's style as the file sets it; unset fields take the renderer's defaults.
struct CurveStyle {
    std::optional<Paint> stroke, fill;
    std::optional<Length> stroke_width;       // a bare number: input units
    std::optional<std::vector<Length>> dash;  // empty vector: solid (`dash none`); all input or all output units
    // The whole figure's settings (directives before the first curve), on every curve:
    std::optional<bool> y_up;  // `y-up`: y grows upwards (render, convert); unset: up when axes are drawn
    // `frame X0 Y0 X1 Y1`: the drawn region, in input units (x0 < x1, y0 < y1), whatever the curves reach.
    struct Region {
        double x0, y0, x1, y1;
    };
    std::optional<Region> frame;
    // `size W H`: the picture's size (as render's -w and -h; a bare number is px).
    std::optional<Length> width, height;
};

struct CurveInfo {
    std::string name;  // from `curve NAME`; empty when unnamed
    const BasisSpec* basis = nullptr;
    BasisParams params;
    long long index = 0;  // 0-based position in the input
    CurveStyle style;
};

// Receives curves in input order: begin_curve, control points and segments
// (interleaved as they are produced), end_curve. A curve is one subpath,
// closed when info.params.closed, unless the source has several (an SVG path
// with several `M`): then next_subpath(closed) starts each further one with
// its own flag. A closed subpath's last segment ends exactly at its first
// segment's start and is written with Z.
//
// SVG path data says whether a subpath is closed only at its end (Z). A
// handler that can take the flag then (closes_late() true) is given false at
// begin_curve / next_subpath and the real flag by subpath_closed(closed) after
// the subpath's last segment, so the data streams through in one pass; any
// other handler gets the real flag up front, the reader holding the current
// subpath's segments until it ends.
class CurveHandler : public SegmentSink {
public:
    virtual void begin_curve(const CurveInfo& info) = 0;
    virtual void control_point(std::span<const double> /*record*/) {}
    // Ends the current subpath and starts another, closed or not; the next
    // segment's start is its move-to point.
    virtual void next_subpath(bool /*closed*/) {}
    virtual void end_curve() = 0;
    // Whether subpath_closed() may settle the flag after the segments.
    virtual bool closes_late() const { return false; }
    // The current subpath, just ended, is closed or not (when closes_late()).
    virtual void subpath_closed(bool /*closed*/) {}
    // The figure's own settings (figure.hpp), once, after the last end_curve
    // (.pts input only; the other readers have none).
    virtual void figure(const Figure& /*figure*/) {}
};

// The command line over a curve's settings: each value set in `o` replaces
// the file's (basis, tension, closed, ends, degree, tolerance).
// Passes every call on to `inner` (when there is one) and keeps the tight
// bounds of the segments that went through.
class BoundsHandler final : public CurveHandler {
public:
    explicit BoundsHandler(CurveHandler* inner = nullptr) : inner_(inner) {}
    void begin_curve(const CurveInfo& info) override {
        if (inner_) inner_->begin_curve(info);
    }
    void control_point(std::span<const double> record) override {
        if (inner_) inner_->control_point(record);
    }
    void segment(const CubicBezier& c) override {
        bounds_.add(tight_bounds(c));
        if (inner_) inner_->segment(c);
    }
    void line(Vec2 a, Vec2 b) override {
        bounds_.add(a);
        bounds_.add(b);
        if (inner_) inner_->line(a, b);
    }
    void next_subpath(bool closed) override {
        if (inner_) inner_->next_subpath(closed);
    }
    bool closes_late() const override { return inner_ && inner_->closes_late(); }
    void subpath_closed(bool closed) override {
        if (inner_) inner_->subpath_closed(closed);
    }
    void accuracy(const Accuracy& a) override {
        if (inner_) inner_->accuracy(a);
    }
    void end_curve() override {
        if (inner_) inner_->end_curve();
    }
    void figure(const Figure& f) override {
        if (inner_) inner_->figure(f);
    }
    const Rect& bounds() const { return bounds_; }

private:
    CurveHandler* inner_;
    Rect bounds_;
};

void apply_overrides(const Overrides& o, std::string& basis, BasisParams& params);

// One curve through its basis converter, settings already merged.
class CurveDriver {
public:
    // spec(): nullptr when `basis` names no basis.
    CurveDriver(const std::string& basis, const BasisParams& params);
    const BasisSpec* spec() const { return spec_; }
    const BasisParams& params() const { return params_; }
    // The settings' first problem (validate()), if any; precondition: spec().
    MaybeDiagnostic check() const { return validate(*spec_, params_); }
    // Starts the converter into `out`; precondition: check() found nothing.
    void start(SegmentSink& out) { converter_ = make_converter(*spec_, params_, out); }
    MaybeDiagnostic push(std::span<const double> record) { return converter_->push(record); }
    MaybeDiagnostic finish() { return converter_->finish(); }

private:
    const BasisSpec* spec_;
    BasisParams params_;
    std::unique_ptr<Converter> converter_;
};

}  // namespace splice::formats
