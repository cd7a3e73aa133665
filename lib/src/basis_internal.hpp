// Internal to the basis table: the joint keeper shared by every converter and
// the converters of the non-window rows (converters.cpp).
#pragma once

#include <string>

#include <splice/basis.hpp>

namespace splice::detail {

inline MaybeDiagnostic overflow(std::ptrdiff_t index) {
    return Diagnostic{"arithmetic overflow: the coordinates are too large to convert", "point", index};
}

inline bool finite(const CubicBezier& c) {
    return is_finite(c.p0) && is_finite(c.p1) && is_finite(c.p2) && is_finite(c.p3);
}

// Emits segments with exactly shared joints, and checks for overflow.
class JointKeeper {
public:
    explicit JointKeeper(SegmentSink& sink, bool lines) : sink_(sink), lines_(lines) {}

    // `window_start` is the index of the first point of the window (for messages).
    MaybeDiagnostic emit(CubicBezier c, std::ptrdiff_t window_start) {
        if (count_ > 0) c.p0 = last_end_;
        if (!finite(c)) return overflow(window_start);
        if (count_ == 0) first_start_ = c.p0;
        last_end_ = c.p3;
        ++count_;
        if (lines_) sink_.line(c.p0, c.p3);
        else sink_.segment(c);
        return std::nullopt;
    }
    // Closed curves: the last segment ends exactly where the first began.
    MaybeDiagnostic emit_last(CubicBezier c, std::ptrdiff_t window_start) {
        c.p3 = first_start_;
        return emit(c, window_start);
    }
    long long count() const { return count_; }

private:
    SegmentSink& sink_;
    bool lines_;
    long long count_ = 0;
    Vec2 first_start_{}, last_end_{};
};

std::unique_ptr<Converter> make_bezier(const BasisSpec&, const BasisParams&, SegmentSink&);
std::unique_ptr<Converter> make_rational_bezier(const BasisSpec&, const BasisParams&, SegmentSink&);
std::unique_ptr<Converter> make_nurbs(const BasisSpec&, const BasisParams&, SegmentSink&);
std::unique_ptr<Converter> make_interpolating(const BasisSpec&, const BasisParams&, SegmentSink&);
std::unique_ptr<Converter> make_hermite(const BasisSpec&, const BasisParams&, SegmentSink&);

MaybeDiagnostic check_knot_params(const BasisParams&);
// The class a bspline / nurbs row promises at its joints (converters.cpp).
Continuity knot_continuity(const BasisParams&, bool rational);
MaybeDiagnostic check_interpolating(const BasisParams&);

}  // namespace splice::detail
