#include <splice/fit_curve.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace splice {

CubicBezier hermite_fit(const RationalBezier& f, double a, double b) {
    auto [p0, d0] = f.eval_with_derivative(a);
    auto [p3, d3] = f.eval_with_derivative(b);
    double h = (b - a) / 3;
    return {p0, p0 + h * d0, p3 - h * d3, p3};
}

namespace {

// The distance from q to the curve g over [lo, hi], found by Gauss–Newton
// projection from the parameter guess t (a few steps, clamped). Any parameter
// gives an upper bound of the true nearest distance, so a step that converges
// to a local minimum only overstates the error: the measure stays on the
// safe side.
template <class Eval>
double project(const Eval& g, Vec2 q, double t, double lo, double hi) {
    double best = 1e308;
    const double settled = 1e-10 * (hi - lo);
    for (int i = 0; i < 6; ++i) {
        auto [p, d] = g(t);
        Vec2 r = p - q;
        double dist = std::sqrt(dot(r, r));
        if (std::isinf(dist)) dist = std::hypot(r.x, r.y);  // huge but finite coordinates
        if (!std::isfinite(dist)) return std::nan("");  // overflow, for the caller to report
        best = std::min(best, dist);
        double dd = dot(d, d), step = dot(d, r) / dd;
        if (!(dd > 0) || !std::isfinite(step)) break;  // no direction, or one too large to square
        double next = std::clamp(t - step, lo, hi);
        if (std::fabs(next - t) <= settled) break;  // converged: a further step moves < 1e-10 of the piece
        t = next;
    }
    return best;
}

// max over samples of err(s), s in [0, 1], refined by golden section near the largest sample.
template <class Err>
double sampled_max(const Err& err) {
    double best = 0, best_s = 0;
    for (int k = 0; k <= kFitSamples; ++k) {
        double s = static_cast<double>(k) / kFitSamples;
        double e = err(s);
        if (std::isnan(e)) return e;  // overflow: reported by the caller
        if (e > best) { best = e; best_s = s; }
    }
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    double lo = std::max(0.0, best_s - 1.0 / kFitSamples), hi = std::min(1.0, best_s + 1.0 / kFitSamples);
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double e1 = err(x1), e2 = err(x2);
    for (int i = 0; i < 14; ++i) {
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

// The cubic with f's end points and end tangent directions whose middle
// c(1/2) = (V0 + V3)/2 + 3/8 (α T0 − β T3) is f's parametric middle: a 2×2
// solve for the handle lengths α, β. It reproduces the standard circle
// construction on a symmetric arc. Empty when the solve is degenerate or
// gives a handle pointing backwards.
std::optional<CubicBezier> midpoint_fit(const RationalBezier& f, double a, double b) {
    auto [p0, t0] = f.eval_with_derivative(a);
    auto [p3, t3] = f.eval_with_derivative(b);
    Vec2 pm = f.eval(0.5 * (a + b));
    Vec2 rhs = (8.0 / 3.0) * (pm - 0.5 * (p0 + p3));
    // α t0 − β t3 = rhs
    double det = cross(t0, -1.0 * t3);
    double scale = length(t0) * length(t3);
    if (!(std::fabs(det) > 1e-9 * scale)) return std::nullopt;
    double alpha = cross(rhs, -1.0 * t3) / det, beta = cross(t0, rhs) / det;
    if (!(alpha > 0) || !(beta > 0)) return std::nullopt;
    return CubicBezier{p0, p0 + alpha * t0, p3 - beta * t3, p3};
}

}  // namespace

double deviation(const CubicBezier& c, const RationalBezier& f, double a, double b) {
    auto on_f = [&](double t) { return f.eval_with_derivative(t); };
    auto on_c = [&](double s) { return std::pair<Vec2, Vec2>{c.eval(s), c.derivative(s)}; };
    // Cubic → curve: each cubic point's distance to f over [a, b].
    double to_f = sampled_max([&](double s) { return project(on_f, c.eval(s), a + s * (b - a), a, b); });
    // Curve → cubic: each curve point's distance to the cubic.
    double to_c = sampled_max([&](double s) { return project(on_c, f.eval(a + s * (b - a)), s, 0.0, 1.0); });
    if (std::isnan(to_f) || std::isnan(to_c)) return std::nan("");  // overflow, for the caller to report
    return std::max(to_f, to_c);
}

FitResult fit_cubics(const RationalBezier& f, double tolerance, std::vector<CubicBezier>& out,
                     const ProgressFn& progress) {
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
    constexpr std::size_t kProgressUnits = 1000;
    struct Interval {
        double a, b;
        int depth;
    };
    std::vector<Interval> stack{{0.0, 1.0, 0}};
    while (!stack.empty()) {
        Interval iv = stack.back();
        stack.pop_back();
        // The midpoint fit first (usually the closer); the Hermite fit when it is
        // unavailable or misses; the better of the two when both miss.
        CubicBezier c{};
        double e = HUGE_VAL;
        if (auto m = midpoint_fit(f, iv.a, iv.b)) c = *m, e = deviation(c, f, iv.a, iv.b);
        if (!(e <= tolerance)) {
            CubicBezier h = hermite_fit(f, iv.a, iv.b);
            double eh = deviation(h, f, iv.a, iv.b);
            if (!(eh >= e)) c = h, e = eh;  // also takes a NaN, so that overflow is seen
        }
        // Overflowing arithmetic (NaN or infinite error) cannot be cured by
        // splitting; neither can a piece at the depth limit. Stop at once, so
        // that the work stays bounded by depth × pieces.
        if (!std::isfinite(e) || !is_finite(c.p1) || !is_finite(c.p2) || (e > tolerance && iv.depth >= kMaxDepth)) {
            r.met = false;
            r.max_error = std::isfinite(e) ? e : HUGE_VAL;
            return r;
        }
        if (e > tolerance) {
            double m = 0.5 * (iv.a + iv.b);
            stack.push_back({m, iv.b, iv.depth + 1});
            stack.push_back({iv.a, m, iv.depth + 1});
            continue;
        }
        r.max_error = std::max(r.max_error, e);
        out.push_back(c);
        ++r.count;
        if (progress) progress(static_cast<std::size_t>(iv.b * kProgressUnits), kProgressUnits);
    }
    return r;
}

void add_samples(const RationalBezier& f, Rect& box) {
    for (int k = 0; k <= kFitSamples; ++k) box.add(f.eval(static_cast<double>(k) / kFitSamples));
}

}  // namespace splice
