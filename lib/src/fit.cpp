#include <splice/fit.hpp>

#include <algorithm>
#include <cmath>

namespace splice {

CubicBezier hermite_fit(const RationalBezier& f, double a, double b) {
    auto [p0, d0] = f.eval_with_derivative(a);
    auto [p3, d3] = f.eval_with_derivative(b);
    double h = (b - a) / 3;
    return {p0, p0 + h * d0, p3 - h * d3, p3};
}

double deviation(const CubicBezier& c, const RationalBezier& f, double a, double b) {
    auto err = [&](double s) { return distance(c.eval(s), f.eval(a + s * (b - a))); };
    double best = 0, best_s = 0;
    for (int k = 0; k <= kFitSamples; ++k) {
        double s = static_cast<double>(k) / kFitSamples;
        double e = err(s);
        if (e > best) { best = e; best_s = s; }
    }
    // Golden-section search for the maximum between the neighbours of the best sample.
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    double lo = std::max(0.0, best_s - 1.0 / kFitSamples), hi = std::min(1.0, best_s + 1.0 / kFitSamples);
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double e1 = err(x1), e2 = err(x2);
    for (int i = 0; i < 24; ++i) {
        if (e1 > e2) {
            hi = x2; x2 = x1; e2 = e1;
            x1 = hi - g * (hi - lo); e1 = err(x1);
        } else {
            lo = x1; x1 = x2; e1 = e2;
            x2 = lo + g * (hi - lo); e2 = err(x2);
        }
    }
    return std::max({best, e1, e2});
}

FitResult fit_cubics(const RationalBezier& f, double tolerance, std::vector<CubicBezier>& out) {
    FitResult r;
    if (f.is_polynomial() && f.degree() >= 1 && f.degree() <= 3) {
        out.push_back(Bezier{f.points}.to_cubic());
        r.count = 1;
        return r;
    }
    if (f.degree() == 0) {
        out.push_back({f.points[0], f.points[0], f.points[0], f.points[0]});
        r.count = 1;
        return r;
    }
    // Depth-first over parameter intervals, left half first, so output is in curve order.
    // Depth is bounded: 2^-48 of the parameter range is below what a double resolves near 1.
    constexpr int kMaxDepth = 48;
    struct Interval {
        double a, b;
        int depth;
    };
    std::vector<Interval> stack{{0.0, 1.0, 0}};
    while (!stack.empty()) {
        Interval iv = stack.back();
        stack.pop_back();
        CubicBezier c = hermite_fit(f, iv.a, iv.b);
        double e = deviation(c, f, iv.a, iv.b);
        if (e > tolerance && iv.depth < kMaxDepth) {
            double m = 0.5 * (iv.a + iv.b);
            stack.push_back({m, iv.b, iv.depth + 1});
            stack.push_back({iv.a, m, iv.depth + 1});
            continue;
        }
        if (e > tolerance) r.met = false;
        r.max_error = std::max(r.max_error, e);
        out.push_back(c);
        ++r.count;
    }
    return r;
}

void add_samples(const RationalBezier& f, Rect& box) {
    for (int k = 0; k <= kFitSamples; ++k) box.add(f.eval(static_cast<double>(k) / kFitSamples));
}

}  // namespace splice
