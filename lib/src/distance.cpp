#include <splice/distance.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace splice {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double box_distance(const Rect& r, Vec2 p) {
    double dx = std::max({r.min.x - p.x, 0.0, p.x - r.max.x});
    double dy = std::max({r.min.y - p.y, 0.0, p.y - r.max.y});
    return std::hypot(dx, dy);
}

// Branch and bound over [lo, hi]: q is the cubic restricted to it and b the
// quintic (Q - p)·Q' there (Bernstein coefficients). An interval whose
// control box is no nearer than the best point so far is dropped; one with
// no sign change holds no stationary point; one sign change means exactly
// one root, found by the Illinois method; otherwise split at ½.
void nearest_search(const CubicBezier& q, const double (&b)[6], double lo, double hi, int depth, Vec2 p,
                    const CubicBezier& whole, NearestPoint& best) {
    if (box_distance(control_bounds(q), p) >= best.distance) return;
    int changes = 0;
    bool all_zero = true;
    for (int i = 0; i < 6; ++i) {
        if (b[i] != 0) all_zero = false;
        if (i > 0 && (b[i - 1] < 0) != (b[i] < 0)) ++changes;
    }
    auto consider = [&](double u) {
        double d = distance(whole.eval(u), p);
        if (d < best.distance) best = {u, d};
    };
    if (all_zero) { consider(0.5 * (lo + hi)); return; }
    if (changes == 0) return;
    if (changes == 1) {
        auto eval = [&](double t) {
            double c[6];
            std::copy(b, b + 6, c);
            for (int r = 1; r < 6; ++r)
                for (int i = 0; i < 6 - r; ++i) c[i] = (1 - t) * c[i] + t * c[i + 1];
            return c[0];
        };
        // Illinois (modified regula falsi): bracketing like bisection, superlinear like the secant.
        // The distance is stationary at the root, so u to 1e-13 already gives it to rounding.
        double a = 0, z = 1, fa = b[0], fz = b[5], prev = -1;
        int side = 0;
        for (int it = 0; it < 100 && z - a > 1e-16; ++it) {
            double m = (a * fz - z * fa) / (fz - fa);
            if (!(m > a && m < z)) m = 0.5 * (a + z);
            double fm = eval(m);
            if (fm == 0 || std::fabs(m - prev) < 1e-13) { a = z = m; break; }
            prev = m;
            if ((fm < 0) == (fa < 0)) {
                a = m;
                fa = fm;
                if (side == -1) fz *= 0.5;
                side = -1;
            } else {
                z = m;
                fz = fm;
                if (side == 1) fa *= 0.5;
                side = 1;
            }
        }
        consider(lo + (hi - lo) * 0.5 * (a + z));
        return;
    }
    if (depth >= 40 || hi - lo < 1e-15) { consider(0.5 * (lo + hi)); return; }
    double left[6], right[6], c[6];
    std::copy(b, b + 6, c);
    left[0] = c[0];
    right[5] = c[5];
    for (int r = 1; r < 6; ++r) {
        for (int i = 0; i < 6 - r; ++i) c[i] = 0.5 * (c[i] + c[i + 1]);
        left[r] = c[0];
        right[5 - r] = c[5 - r];
    }
    auto [ql, qr] = q.split(0.5);
    double m = 0.5 * (lo + hi);
    // The nearer half first, so that the other is more often pruned.
    if (box_distance(control_bounds(ql), p) <= box_distance(control_bounds(qr), p)) {
        nearest_search(ql, left, lo, m, depth + 1, p, whole, best);
        nearest_search(qr, right, m, hi, depth + 1, p, whole, best);
    } else {
        nearest_search(qr, right, m, hi, depth + 1, p, whole, best);
        nearest_search(ql, left, lo, m, depth + 1, p, whole, best);
    }
}

// Nearest distance from p to any cubic of `set` (boxes precomputed); `hint` is tried first.
struct Nearest {
    double distance = kInf;
    Vec2 point;
    std::size_t index = 0;
};
Nearest nearest_in(std::span<const CubicBezier> set, const std::vector<Rect>& boxes, Vec2 p, std::size_t hint) {
    Nearest best;
    auto consider = [&](std::size_t k) {
        if (box_distance(boxes[k], p) >= best.distance) return;
        NearestPoint np = nearest_point(set[k], p);
        if (np.distance < best.distance) best = {np.distance, set[k].eval(np.u), k};
    };
    if (hint < set.size()) consider(hint);
    for (std::size_t k = 0; k < set.size(); ++k) consider(k);
    return best;
}

}  // namespace

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
    Vec2 d = b - a;
    double l2 = dot(d, d);
    if (l2 == 0) return distance(p, a);
    double t = std::clamp(dot(p - a, d) / l2, 0.0, 1.0);
    return distance(p, lerp(a, b, t));
}

NearestPoint nearest_point(const CubicBezier& c, Vec2 p) {
    // (Q - p)·Q' in Bernstein form of degree 5: a_i = V_i - p (cubic), e_j = 3(V_{j+1} - V_j) (quadratic);
    // coefficient k = Σ_{i+j=k} C(3,i)C(2,j)/C(5,k) a_i·e_j.
    const Vec2 a[4] = {c.p0 - p, c.p1 - p, c.p2 - p, c.p3 - p};
    const Vec2 e[3] = {3.0 * (c.p1 - c.p0), 3.0 * (c.p2 - c.p1), 3.0 * (c.p3 - c.p2)};
    static constexpr double C3[4] = {1, 3, 3, 1}, C2[3] = {1, 2, 1}, C5[6] = {1, 5, 10, 10, 5, 1};
    double b[6] = {};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j) b[i + j] += C3[i] * C2[j] * dot(a[i], e[j]);
    for (int k = 0; k < 6; ++k) b[k] /= C5[k];
    NearestPoint best{0, length(a[0])};
    double d1 = length(a[3]);
    if (d1 < best.distance) best = {1, d1};
    nearest_search(c, b, 0, 1, 0, p, c, best);
    return best;
}

DirectedDistance directed_distance(std::span<const CubicBezier> a, std::span<const CubicBezier> b) {
    DirectedDistance r;
    if (a.empty()) return r;
    if (b.empty()) { r.distance = kInf; return r; }
    std::vector<Rect> boxes;
    boxes.reserve(b.size());
    for (const auto& c : b) boxes.push_back(control_bounds(c));
    std::size_t hint = 0;
    auto d_at = [&](const CubicBezier& c, double u, Vec2* at = nullptr, Vec2* near = nullptr) {
        Vec2 p = c.eval(u);
        Nearest n = nearest_in(b, boxes, p, hint);
        hint = n.index;
        if (at) { *at = p; *near = n.point; }
        return n.distance;
    };
    // Sample spacing δ along the arc: kTotalSamples over all of A, at least kMinSamples per cubic.
    auto approx_length = [](const CubicBezier& c) {
        double poly = distance(c.p0, c.p1) + distance(c.p1, c.p2) + distance(c.p2, c.p3);
        return 0.5 * (poly + distance(c.p0, c.p3));  // within a few % of the arc length; only spacing uses it
    };
    double total = 0;
    for (const auto& c : a) total += approx_length(c);
    constexpr double kTotalSamples = 4096;
    constexpr int kMinSamples = 8, kMaxSamples = 4096;
    const double delta = total / kTotalSamples;
    struct Candidate {
        double d;
        std::size_t cubic;
        double u, h;  // sample parameter and spacing in u
        bool operator<(const Candidate& o) const { return d > o.d; }  // min-heap on d: keeps the largest
    };
    std::vector<Candidate> top;  // the kPolish largest local maxima of the samples
    constexpr std::size_t kPolish = 16;
    double best = -1;
    std::vector<double> d;
    for (std::size_t k = 0; k < a.size(); ++k) {
        const CubicBezier& c = a[k];
        int n = delta > 0 ? static_cast<int>(std::ceil(approx_length(c) / delta)) : kMinSamples;
        n = std::clamp(n, kMinSamples, kMaxSamples);
        d.resize(static_cast<std::size_t>(n) + 1);
        for (int i = 0; i <= n; ++i) {
            Vec2 at, near;
            d[i] = d_at(c, static_cast<double>(i) / n, &at, &near);
            if (d[i] > best) { best = d[i]; r = {d[i], at, near}; }
        }
        for (int i = 0; i <= n; ++i) {
            bool peak = (i == 0 || d[i] >= d[i - 1]) && (i == n || d[i] >= d[i + 1]);
            if (!peak) continue;
            Candidate cand{d[i], k, static_cast<double>(i) / n, 1.0 / n};
            if (top.size() < kPolish) { top.push_back(cand); std::push_heap(top.begin(), top.end()); }
            else if (cand.d > top.front().d) {
                std::pop_heap(top.begin(), top.end());
                top.back() = cand;
                std::push_heap(top.begin(), top.end());
            }
        }
    }
    // Golden-section search for the local maximum around each of the best sampled peaks.
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    for (const Candidate& cand : top) {
        const CubicBezier& c = a[cand.cubic];
        double lo = std::max(0.0, cand.u - cand.h), hi = std::min(1.0, cand.u + cand.h);
        double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
        double f1 = d_at(c, x1), f2 = d_at(c, x2);
        for (int it = 0; it < 80 && hi - lo > 1e-15; ++it) {
            if (f1 > f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = d_at(c, x1); }
            else { lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = d_at(c, x2); }
        }
        Vec2 at, near;
        double u = 0.5 * (lo + hi), v = d_at(c, u, &at, &near);
        if (v > best) { best = v; r = {v, at, near}; }
    }
    return r;
}

HausdorffDistance hausdorff(std::span<const CubicBezier> a, std::span<const CubicBezier> b) {
    DirectedDistance ab = directed_distance(a, b), ba = directed_distance(b, a);
    if (ab.distance >= ba.distance) return {ab.distance, ab.from, ab.to, true};
    return {ba.distance, ba.from, ba.to, false};
}

}  // namespace splice
