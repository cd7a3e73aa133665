// The verbose report (--verbose): a CurveHandler that forwards everything to another
// handler and prints one line per curve to a stream (stderr):
//   splice: curve 1 "name" (nurbs): 14 segments, tolerance 0.00141, worst error 0.000873 (14 fitted)
//   splice: curve 2 (catmull-rom): 11 segments, exact
#pragma once

#include <cstdio>
#include <optional>

#include <splice/formats/pts_reader.hpp>

namespace splice::formats {

class ReportingHandler : public CurveHandler {
public:
    ReportingHandler(CurveHandler& inner, std::FILE* stream) : inner_(inner), stream_(stream) {}
    void begin_curve(const CurveInfo& info) override;
    void control_point(std::span<const double> record) override { inner_.control_point(record); }
    void segment(const CubicBezier& c) override {
        ++segments_;
        inner_.segment(c);
    }
    void line(Vec2 a, Vec2 b) override {
        ++segments_;
        inner_.line(a, b);
    }
    void next_subpath(bool closed) override { inner_.next_subpath(closed); }
    void accuracy(const Accuracy& a) override {
        accuracy_ = a;
        inner_.accuracy(a);
    }
    void end_curve() override;
    void figure(const Figure& f) override { inner_.figure(f); }

private:
    CurveHandler& inner_;
    std::FILE* stream_;
    CurveInfo info_;
    long long segments_ = 0;
    std::optional<Accuracy> accuracy_;
};

}  // namespace splice::formats
