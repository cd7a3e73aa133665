#include <splice/distance.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "scale.hpp"

namespace splice {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double box_distance(const Rect& r, Vec2 p) {
    double dx = std::max({r.min.x - p.x, 0.0, p.x - r.max.x});
    double dy = std::max({r.min.y - p.y, 0.0, p.y - r.max.y});
    return std::hypot(dx, dy);
}

// The one root in [0, 1] of the quintic with Bernstein coefficients b (whose
// signs change exactly once): the Illinois method.
double single_root(const double (&b)[6]) {
    auto eval = [&](double t) {
        double c[6];
        std::copy(b, b + 6, c);
        for (int r = 1; r < 6; ++r)
            for (int i = 0; i < 6 - r; ++i) c[i] = (1 - t) * c[i] + t * c[i + 1];
        return c[0];
    };
    // Illinois (modified regula falsi): bracketing like bisection, superlinear like the secant.
    // Estimates 1e-15 apart are taken for convergence only once the bracket confirms it
    // (the sign changes within 1e-15 on the open side): an end value near 0 (the root of
    // Q' at a cusp sits on the split point u = ½) makes the estimates creep from that end
    // by tiny steps, which the old unconfirmed rule (1e-13) took for the root, answering
    // the end instead (a cusp curve was 1.64 from itself). Unconfirmed, the next step bisects.
    constexpr double kConverged = 1e-15;  // in u of this piece: the distance to ~1e-15 of the size
    double a = 0, z = 1, fa = b[0], fz = b[5], prev = -1;
    int side = 0;
    bool bisect = false;
    for (int it = 0; it < 200 && z - a > 1e-16; ++it) {
        double m = (a * fz - z * fa) / (fz - fa);
        if (bisect || !(m > a && m < z)) m = 0.5 * (a + z);
        bisect = false;
        double fm = eval(m);
        if (fm == 0) { a = z = m; break; }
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
        if (std::fabs(m - prev) < kConverged) {
            if (z - a <= 2 * kConverged) break;
            double t = m == a ? std::min(z, m + kConverged) : std::max(a, m - kConverged), ft = eval(t);
            bool t_like_a = (ft < 0) == (fa < 0) && ft != 0;
            // Confirmed: m itself (the secant's estimate, far nearer than 1e-13 as a rule).
            if (m == a) { if (t_like_a) a = t, fa = ft; else { z = a; break; } }
            else { if (t_like_a) { a = z; break; } z = t, fz = ft; }
            bisect = true;
        }
        prev = m;
    }
    return 0.5 * (a + z);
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
        consider(lo + (hi - lo) * single_root(b));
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

// Near a cusp (Q' ≈ 0) the quintic (Q - p)·Q' is a product of two small
// factors, so rounding moves its root by up to ~1e-5 in u (the cube root of
// the rounding), and the distance found by ~1e-10 of the curve's size. There
// the distance itself is minimised by golden-section search around the root:
// every point tried is on the curve, so taking the least never overshoots.
void polish_near_cusp(const CubicBezier& c, Vec2 p, NearestPoint& best) {
    if (!(best.u > 0 && best.u < 1)) return;
    auto l1 = [](Vec2 v) { return std::fabs(v.x) + std::fabs(v.y); };  // cheap: this runs on every query
    double size = l1(c.p1 - c.p0) + l1(c.p2 - c.p1) + l1(c.p3 - c.p2);
    Vec2 v = c.derivative(best.u);
    if (!(dot(v, v) < 1e-6 * size * size)) return;
    auto f = [&](double u) { return distance(c.eval(u), p); };
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    double lo = std::max(0.0, best.u - 1e-4), hi = std::min(1.0, best.u + 1e-4);
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = f(x1), f2 = f(x2);
    for (int it = 0; it < 80 && hi - lo > 1e-17; ++it) {
        if (f1 < f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = f(x1); }
        else { lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = f(x2); }
    }
    double u = 0.5 * (lo + hi), d = f(u);
    if (d < best.distance) best = {u, d};
}

struct Nearest {
    double distance = kInf;
    Vec2 point;
    std::size_t index = 0;
};

// The cubics of a set in a uniform grid of about as many cells as cubics, each
// cubic listed in every cell its control box touches. A query visits rings of
// cells around the query point's cell (clamped to the grid); a cell k rings
// away is at least (k - 1)·cell from the point, so the search stops once that
// reaches the best distance found. Each cubic is examined once per query.
class NearestIndex {
public:
    explicit NearestIndex(std::span<const CubicBezier> set) {
        for (const auto& c : set) all_.add(control_bounds(c));
        double side = std::max({all_.width(), all_.height(), 1e-300});
        double n = std::max(1.0, std::sqrt(static_cast<double>(set.size())));
        cell_ = side / n;
        // A cubic much larger than a cell (long cubics crossing each other)
        // is listed as up to 64 parts, so that a query meets the parts near
        // it, not every cubic whose box holds it (that made the index quadratic).
        for (std::size_t k = 0; k < set.size(); ++k) {
            Rect box = control_bounds(set[k]);
            double parts = std::clamp(std::ceil(std::max(box.width(), box.height()) / cell_), 1.0, 64.0);
            if (!(parts > 1)) {
                add_part(set[k], k);
                continue;
            }
            for (int i = 0; i < static_cast<int>(parts); ++i)
                add_part(set[k].subsegment(i / parts, (i + 1) / parts), k);
        }
        seen_.assign(set_.size(), 0);
        cell_ = side / std::max(1.0, std::sqrt(static_cast<double>(set_.size())));  // as many cells as parts
        nx_ = std::clamp(static_cast<long>(all_.width() / cell_) + 1, 1L, 4096L);
        ny_ = std::clamp(static_cast<long>(all_.height() / cell_) + 1, 1L, 4096L);
        // Big overlapping boxes list a cubic in many cells: coarsen until the
        // lists hold at most 32 entries per cubic on average.
        for (;;) {
            cell_ = std::max(all_.width() / static_cast<double>(nx_), all_.height() / static_cast<double>(ny_));
            if (!(cell_ > 0)) cell_ = 1;
            double entries = 0;
            for (const Rect& r : boxes_)
                entries += static_cast<double>(cx(r.max.x) - cx(r.min.x) + 1) * static_cast<double>(cy(r.max.y) - cy(r.min.y) + 1);
            if (entries <= 32.0 * static_cast<double>(boxes_.size()) + 1024 || (nx_ == 1 && ny_ == 1)) break;
            nx_ = std::max(1L, nx_ / 2);
            ny_ = std::max(1L, ny_ / 2);
        }
        start_.assign(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
        for (int pass = 0; pass < 2; ++pass) {  // count, then fill (compressed rows)
            std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
            for (std::size_t k = 0; k < boxes_.size(); ++k) {
                long x0 = cx(boxes_[k].min.x), x1 = cx(boxes_[k].max.x), y0 = cy(boxes_[k].min.y), y1 = cy(boxes_[k].max.y);
                for (long y = y0; y <= y1; ++y)
                    for (long x = x0; x <= x1; ++x) {
                        std::size_t c = static_cast<std::size_t>(y * nx_ + x);
                        if (pass == 0) ++start_[c + 1];
                        else items_[fill[c]++] = static_cast<std::uint32_t>(k);
                    }
            }
            if (pass == 0) {
                for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
                items_.resize(start_.back());
            }
        }
    }

    Nearest query(Vec2 p) {
        Nearest best;
        ++stamp_;
        long px = cx(p.x), py = cy(p.y);
        for (long ring = 0; ring <= std::max(nx_, ny_); ++ring) {
            if (static_cast<double>(ring - 1) * cell_ >= best.distance) break;
            for (long y = py - ring; y <= py + ring; ++y) {
                if (y < 0 || y >= ny_) continue;
                bool edge = y == py - ring || y == py + ring;
                for (long x = px - ring; x <= px + ring; x += edge ? 1 : 2 * ring) {
                    if (x >= 0 && x < nx_) visit(static_cast<std::size_t>(y * nx_ + x), p, best);
                    if (ring == 0) break;
                }
            }
        }
        return best;
    }

private:
    long cx(double x) const { return std::clamp(static_cast<long>((x - all_.min.x) / cell_), 0L, nx_ - 1); }
    long cy(double y) const { return std::clamp(static_cast<long>((y - all_.min.y) / cell_), 0L, ny_ - 1); }
    void visit(std::size_t cell, Vec2 p, Nearest& best) {
        for (std::size_t i = start_[cell]; i < start_[cell + 1]; ++i) {
            std::uint32_t k = items_[i];
            if (seen_[k] == stamp_) continue;
            seen_[k] = stamp_;
            if (box_distance(boxes_[k], p) >= best.distance) continue;
            NearestPoint np = nearest_point(set_[k], p);
            if (np.distance < best.distance) best = {np.distance, set_[k].eval(np.u), owner_[k]};
        }
    }

    void add_part(const CubicBezier& c, std::size_t owner) {
        set_.push_back(c);
        owner_.push_back(owner);
        boxes_.push_back(control_bounds(c));
    }

    std::vector<CubicBezier> set_;  // the cubics, or their parts
    std::vector<std::size_t> owner_;  // the cubic of each part
    std::vector<Rect> boxes_;
    Rect all_;
    double cell_ = 1;
    long nx_ = 1, ny_ = 1;
    std::vector<std::size_t> start_;
    std::vector<std::uint32_t> items_;
    std::vector<std::uint64_t> seen_;
    std::uint64_t stamp_ = 0;
};

}  // namespace

// Both kernels below run on copies scaled by an exact power of two to unit
// size (scale.hpp), so that the squares and the quintic's products neither
// overflow (coordinates from ~1e154) nor underflow (below ~1e-160); the
// distance, homogeneous of degree 1, is scaled back.
double distance_to_segment(Vec2 p0, Vec2 a0, Vec2 b0) {
    detail::Extent ext(a0);
    ext.add(b0);
    ext.add(p0);
    const int k = ext.exponent();
    Vec2 p = detail::scaled(p0, -k), a = detail::scaled(a0, -k), b = detail::scaled(b0, -k);
    Vec2 d = b - a;
    double l2 = dot(d, d);
    if (l2 == 0) return std::ldexp(distance(p, a), k);
    double t = std::clamp(dot(p - a, d) / l2, 0.0, 1.0);
    return std::ldexp(distance(p, lerp(a, b, t)), k);
}

NearestPoint nearest_point(const CubicBezier& c0, Vec2 p0) {
    detail::Extent ext(c0.p0);
    ext.add(c0);
    ext.add(p0);
    const int k = ext.exponent();
    const CubicBezier c = detail::scaled(c0, -k);
    const Vec2 p = detail::scaled(p0, -k);
    // (Q - p)·Q' in Bernstein form of degree 5: a_i = V_i - p (cubic), e_j = 3(V_{j+1} - V_j) (quadratic);
    // coefficient k = Σ_{i+j=k} C(3,i)C(2,j)/C(5,k) a_i·e_j.
    const Vec2 a[4] = {c.p0 - p, c.p1 - p, c.p2 - p, c.p3 - p};
    const Vec2 e[3] = {3.0 * (c.p1 - c.p0), 3.0 * (c.p2 - c.p1), 3.0 * (c.p3 - c.p2)};
    static constexpr double C3[4] = {1, 3, 3, 1}, C2[3] = {1, 2, 1}, C5[6] = {1, 5, 10, 10, 5, 1};
    double b[6] = {};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j) b[i + j] += C3[i] * C2[j] * dot(a[i], e[j]);
    for (int i = 0; i < 6; ++i) b[i] /= C5[i];
    NearestPoint best{0, length(a[0])};
    double d1 = length(a[3]);
    if (d1 < best.distance) best = {1, d1};
    nearest_search(c, b, 0, 1, 0, p, c, best);
    polish_near_cusp(c, p, best);
    best.distance = std::ldexp(best.distance, k);
    return best;
}

namespace {

// h(A → B) as directed_distance measures it (sampled, the peaks polished),
// with `nearest(k, p)` the nearest point of B to the point p of A's cubic k.
template <class NearestOf>
DirectedDistance sampled_directed(std::span<const CubicBezier> a, NearestOf&& nearest) {
    DirectedDistance r;
    auto d_at = [&](std::size_t k, double u, Vec2* at = nullptr, Vec2* near = nullptr) {
        Vec2 p = a[k].eval(u);
        Nearest n = nearest(k, p);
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
            d[i] = d_at(k, static_cast<double>(i) / n, &at, &near);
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
        const std::size_t c = cand.cubic;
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

// Few cubics: each tried in turn (the one nearest last time first), the
// control box pruning the rest; more: a NearestIndex of them.
constexpr std::size_t kDirectNear = 16;

}  // namespace

DirectedDistance directed_distance(std::span<const CubicBezier> a, std::span<const CubicBezier> b) {
    if (a.empty()) return {};
    if (b.empty()) return {kInf, {}, {}};
    NearestIndex index(b);
    return sampled_directed(a, [&](std::size_t, Vec2 p) { return index.query(p); });
}

DirectedDistance directed_distance_near(std::span<const CubicBezier> a, std::span<const CubicBezier> b,
                                        std::span<const std::vector<std::size_t>> near) {
    if (a.empty()) return {};
    // The candidates of the cubic last asked about (the samples come cubic by
    // cubic, and neighbours often share their lists).
    const std::vector<std::size_t>* listed = nullptr;
    std::vector<CubicBezier> local;
    std::vector<Rect> boxes;
    std::optional<NearestIndex> index;
    std::size_t last_best = 0;
    auto nearest = [&](std::size_t k, Vec2 p) {
        const std::vector<std::size_t>& want = near[k];
        if (!listed || want != *listed) {
            listed = &near[k];
            local.clear();
            boxes.clear();
            for (std::size_t i : want) local.push_back(b[i]), boxes.push_back(control_bounds(b[i]));
            index.reset();
            if (local.size() > kDirectNear) index.emplace(local);
            last_best = 0;
        }
        Nearest best;
        if (local.empty()) return best;  // nothing to be near: +infinity
        if (index) {
            best = index->query(p);
        } else {
            auto visit = [&](std::size_t i) {
                if (box_distance(boxes[i], p) >= best.distance) return;
                NearestPoint np = nearest_point(local[i], p);
                if (np.distance < best.distance) best = {np.distance, local[i].eval(np.u), i};
            };
            visit(last_best);
            for (std::size_t i = 0; i < local.size(); ++i)
                if (i != last_best) visit(i);
            last_best = best.index;
        }
        best.index = want[best.index];
        return best;
    };
    return sampled_directed(a, nearest);
}

double points_to_curves(std::span<const Vec2> points, std::span<const CubicBezier> b) {
    if (points.empty()) return 0;
    if (b.empty()) return kInf;
    NearestIndex index(b);
    double worst = 0;
    for (Vec2 p : points) worst = std::max(worst, index.query(p).distance);
    return worst;
}

HausdorffDistance hausdorff(std::span<const CubicBezier> a, std::span<const CubicBezier> b) {
    DirectedDistance ab = directed_distance(a, b), ba = directed_distance(b, a);
    if (ab.distance >= ba.distance) return {ab.distance, ab.from, ab.to, true};
    return {ba.distance, ba.from, ba.to, false};
}

}  // namespace splice
