#include <splice/flatten.hpp>

#include <algorithm>
#include <cmath>

#include <splice/distance.hpp>

#include "poly.hpp"
#include "scale.hpp"

namespace splice {
namespace {

constexpr int kMaxDepth = 60;           // recursion bound for the halving methods
constexpr double kCornerAngle = 1e-6;   // radians: a sharper joint is always a vertex
constexpr double kMinEpsilon = 1e-12;   // below this, rounding decides the ratio test, not the curve

// ---- the halving methods ----------------------------------------------------

template <class Flat>
void halve(const CubicBezier& c, std::size_t seg, double u0, double u1, int depth, const Flat& flat,
           std::vector<Vertex>& out) {
    if (depth >= kMaxDepth || flat(c)) {
        out.push_back({c.p3, {seg, u1}});
        return;
    }
    auto [left, right] = c.split(0.5);
    double um = 0.5 * (u0 + u1);
    halve(left, seg, u0, um, depth + 1, flat, out);
    halve(right, seg, um, u1, depth + 1, flat, out);
}

double polygon_length(const CubicBezier& c) {
    return std::sqrt(dot(c.p1 - c.p0, c.p1 - c.p0)) + std::sqrt(dot(c.p2 - c.p1, c.p2 - c.p1)) +
           std::sqrt(dot(c.p3 - c.p2, c.p3 - c.p2));
}

// The tests on a unit-size copy (see scale.hpp): their squares would
// overflow from ~1e154 and underflow below ~1e-160.
bool flat_enough_unit(const CubicBezier& c, double tol) {
    double chord2 = dot(c.p3 - c.p0, c.p3 - c.p0);
    return polygon_length(c) <= std::sqrt(chord2 + 4 * tol * tol);
}

double willcocks_unit(const CubicBezier& c) {
    Vec2 u = 3.0 * c.p1 - 2.0 * c.p0 - c.p3, v = 3.0 * c.p2 - c.p0 - 2.0 * c.p3;
    return 0.25 * std::sqrt(std::max(u.x * u.x, v.x * v.x) + std::max(u.y * u.y, v.y * v.y));
}

// ---- optimal: density integral, equal-density cuts, exact chord check ------

constexpr int kTablePieces = 8;  // the density table: 8 pieces × 4-point Gauss–Legendre
constexpr int kTableRule = 4;

// √(x² + y²) without hypot's care for overflow (coordinates here are far
// below 1e150) and at a fraction of its cost; hot loops only.
double norm(Vec2 v) { return std::sqrt(dot(v, v)); }

// g(u) = √|κ|·|Q'| = √(|Q' × Q''| / |Q'|): the density of chords per √(8 TOL).
double density(const CubicBezier& c, double u) {
    Vec2 d1 = c.derivative(u), d2 = c.second_derivative(u);
    double v = norm(d1);
    return v > 0 ? std::sqrt(std::fabs(cross(d1, d2)) / v) : 0.0;
}

struct DensityTable {
    double cum[kTablePieces + 1];  // ∫₀^(i/m) g, i = 0..m
};

DensityTable density_table(const CubicBezier& c) {
    const auto& g = detail::gauss_legendre<kTableRule>();
    DensityTable t;
    t.cum[0] = 0;
    const double h = 1.0 / kTablePieces;
    for (int i = 0; i < kTablePieces; ++i) {
        double s = 0;
        for (int j = 0; j < kTableRule; ++j) s += g.w[j] * density(c, h * (i + g.x[j]));
        t.cum[i + 1] = t.cum[i] + s * h;
    }
    return t;
}

Vec2 point_at(std::span<const CubicBezier> chain, ChainPosition p) {
    const CubicBezier& c = chain[p.segment];
    if (p.u == 0) return c.p0;
    if (p.u == 1) return c.p3;
    return c.eval(p.u);
}

// Range over [u0, u1] of f(u) = f0 + f1·u + f2·u² + f3·u³: the ends and the
// zeros of f' inside.
detail::Range power_range(double f0, double f1, double f2, double f3, double u0, double u1) {
    auto f = [&](double u) { return f0 + u * (f1 + u * (f2 + u * f3)); };
    double e0 = f(u0), e1 = f(u1);
    detail::Range r{std::min(e0, e1), std::max(e0, e1)};
    double roots[2];
    int n = detail::quadratic_roots(3 * f3, 2 * f2, f1, u0, u1, roots);
    for (int i = 0; i < n; ++i) {
        double v = f(roots[i]);
        r.min = std::min(r.min, v);
        r.max = std::max(r.max, v);
    }
    return r;
}

// The exact bound √(h² + overshoot²) of the curve between a and b against the
// chord pa pb (see the header). The offset h(u) = d × (Q(u) − a) and the
// projection d·(Q(u) − a) are cubics in u; in power form their extremes
// need no subsegment.
double chord_error(std::span<const CubicBezier> chain, ChainPosition a, Vec2 pa, ChainPosition b, Vec2 pb) {
    Vec2 d = pb - pa;
    double len = norm(d);
    double h = 0, lo = 0, hi = 0, far = 0;
    for (std::size_t k = a.segment; k <= b.segment; ++k) {
        double u0 = k == a.segment ? a.u : 0, u1 = k == b.segment ? b.u : 1;
        if (!(u1 > u0)) continue;
        const CubicBezier& c = chain[k];
        if (len == 0) {  // a closed loop's single chord: the hull's farthest point bounds it
            CubicBezier q = c.subsegment(u0, u1);
            for (Vec2 w : {q.p0, q.p1, q.p2, q.p3}) far = std::max(far, length(w - pa));
            continue;
        }
        // Q(u) − a = C0 + C1·u + C2·u² + C3·u³
        Vec2 c0 = c.p0 - pa, c1 = 3.0 * (c.p1 - c.p0), c2 = 3.0 * (c.p0 - 2.0 * c.p1 + c.p2),
             c3 = c.p3 - c.p0 + 3.0 * (c.p1 - c.p2);
        detail::Range off = power_range(cross(d, c0), cross(d, c1), cross(d, c2), cross(d, c3), u0, u1);
        detail::Range along = power_range(dot(d, c0), dot(d, c1), dot(d, c2), dot(d, c3), u0, u1);
        h = std::max(h, std::max(-off.min, off.max));
        lo = std::min(lo, along.min);
        hi = std::max(hi, along.max);
    }
    if (len == 0) return far;
    h /= len;
    double over = std::max({-lo / len, hi / len - len, 0.0});
    return std::sqrt(h * h + over * over);
}

// Global parameter midpoint of two positions (for pieces where the density vanishes).
ChainPosition parameter_midpoint(ChainPosition a, ChainPosition b) {
    double ga = static_cast<double>(a.segment) + a.u, gb = static_cast<double>(b.segment) + b.u;
    double m = 0.5 * (ga + gb);
    auto k = static_cast<std::size_t>(m);
    if (k > b.segment) k = b.segment;
    double u = m - static_cast<double>(k);
    if (k == b.segment && u > b.u) u = b.u;
    return {k, std::clamp(u, 0.0, 1.0)};
}

// ---- optimal: Levien's parabola integral, in closed form -------------------
//
// R. Levien, "Flattening quadratic Béziers" (2019), as in kurbo's flatten:
// each cubic is cut into n quadratics (n from its third difference, so that
// each is within kQuadShare·TOL of it), each quadratic is mapped onto the
// parabola y = x², where the density ∫ √(κ / (8·TOL)) ds has the closed-form
// approximation A(x) = x / (1 − D + ⁴√(D⁴ + x²/4)) with an equally closed
// inverse. Cuts go at equal steps of that integral along the whole smooth
// run (chords span joints), on the cubic itself (the quadratic's t mapped
// back to the cubic's u). The density assumes the curvature constant over a
// chord; where it is not (Catmull-Rom joints, inflections) a chord can miss
// TOL, so every chord is checked exactly (chord_error) and a chord that fails is
// shortened by the square law (err ∝ step²) until it passes, the next cut
// then being a full step further on.

constexpr double kQuadShare = 0.1;  // of TOL, for cubic → quadratics (kurbo's TO_QUAD_TOL)

double parabola_integral(double x) {
    constexpr double D = 0.67, D4 = D * D * D * D;
    return x / (1 - D + std::sqrt(std::sqrt(D4 + 0.25 * x * x)));
}
double parabola_inverse(double x) {
    constexpr double B = 0.39;
    return x * (1 - B + std::sqrt(B * B + 0.25 * x * x));
}

// One quadratic of a cubic, on the cubic's parameter range [u0, u1], with its
// parabola parameters; val is its share of the integral, w0 the run's
// integral where it starts.
struct QuadPiece {
    std::size_t segment;
    double u0, u1;
    double a0, da, v0, vscale, val, w0;

    // The cubic's u where the run's integral reaches w (w0 ≤ w ≤ w0 + val).
    double u_at(double w) const {
        double t = (parabola_inverse(a0 + da * ((w - w0) / val)) - v0) * vscale;
        return u0 + std::clamp(t, 0.0, 1.0) * (u1 - u0);
    }
};

// The parabola parameters of the quadratic p0 p1 p2 (kurbo's estimate_subdiv);
// val 0 for a straight or degenerate one.
QuadPiece quad_piece(Vec2 p0, Vec2 p1, Vec2 p2, double sqrt_tol) {
    QuadPiece q{};
    Vec2 d01 = p1 - p0, d12 = p2 - p1, dd = d01 - d12;
    double cr = cross(p2 - p0, dd);
    double x0 = dot(d01, dd) / cr, x2 = dot(d12, dd) / cr;
    double scale = std::fabs(cr / (norm(dd) * (x2 - x0)));
    double a0 = parabola_integral(x0), a2 = parabola_integral(x2);
    double val = 0;
    if (std::isfinite(scale)) {
        double da = std::fabs(a2 - a0), sqrt_scale = std::sqrt(scale);
        if (std::signbit(x0) == std::signbit(x2)) val = da * sqrt_scale;
        else val = sqrt_tol * da / parabola_integral(sqrt_tol / sqrt_scale);  // holds the vertex
    }
    if (!(val > 0) || !std::isfinite(val)) return q;
    q.a0 = a0;
    q.da = a2 - a0;
    q.v0 = parabola_inverse(a0);
    q.vscale = 1 / (parabola_inverse(a2) - q.v0);
    q.val = val;
    return q;
}

class Optimal {
public:
    Optimal(std::span<const CubicBezier> chain, double tol, std::vector<Vertex>& out)
        : chain_(chain), tol_(tol), sqrt_tol_(std::sqrt(tol)), step_(2 * kAim * std::sqrt(tol)), out_(out),
          halve_budget_(100000 + 64 * chain.size()) {}

    void run(std::size_t first, std::size_t last) {
        pieces_.clear();
        from_ = 0;
        total_ = 0;
        prev_ = {first, 0};
        prev_p_ = chain_[first].p0;
        prev_w_ = 0;
        const double acc = kQuadShare * tol_;
        for (std::size_t k = first; k <= last; ++k) {
            const CubicBezier& c = chain_[k];
            // kurbo: one quadratic is within (√3/36)·|V3 − 3V2 + 3V1 − V0| of the cubic.
            Vec2 e = (3.0 * c.p2 - c.p3) - (3.0 * c.p1 - c.p0);
            double ratio = dot(e, e) / (432 * acc * acc);
            // n = ⌈ratio^(1/6)⌉, without the roots for the usual 1 to 3.
            int nq = ratio <= 1 ? 1 : ratio <= 64 ? 2 : ratio <= 729 ? 3
                   : static_cast<int>(std::min(std::ceil(std::cbrt(std::sqrt(ratio))), 65536.0));
            for (int i = 0; i < nq; ++i) {
                double u0 = static_cast<double>(i) / nq, u1 = static_cast<double>(i + 1) / nq;
                CubicBezier s = nq == 1 ? c : c.subsegment(u0, u1);
                QuadPiece q = quad_piece(s.p0, 0.25 * ((3.0 * s.p1 - s.p0) + (3.0 * s.p2 - s.p3)), s.p3, sqrt_tol_);
                if (q.val == 0) continue;
                q.segment = k;
                q.u0 = u0;
                q.u1 = u1;
                q.w0 = total_;
                total_ += q.val;
                pieces_.push_back(q);
            }
            while (prev_w_ + step_ < total_) place(step_);
        }
        // The rest of the run, shortened like any chord while it fails.
        const ChainPosition end{last, 1};
        const Vec2 pend = chain_[last].p3;
        for (int tries = 0;; ++tries) {
            double err = error(prev_, prev_p_, end, pend);
            if (err <= tol_) break;
            double rest = total_ - prev_w_;
            if (tries >= 16 || !(rest > 1e-9 * step_)) {  // no density left to place a cut by
                halve(prev_, prev_p_, end, pend, 0);
                return;
            }
            place(rest * std::clamp(0.97 * std::sqrt(tol_ / err), 0.25, 0.97));
        }
        out_.push_back({pend, end});
    }

private:
    static constexpr double kAim = 1.0;  // step: the integral for an error of TOL on a parabola

    double error(ChainPosition a, Vec2 pa, ChainPosition b, Vec2 pb) const {
        return chord_error(chain_, a, pa, b, pb);
    }

    ChainPosition at(double w) {
        while (from_ + 1 < pieces_.size() && pieces_[from_ + 1].w0 <= w) ++from_;
        const QuadPiece& q = pieces_[from_];
        return {q.segment, q.u_at(std::min(w, q.w0 + q.val))};
    }

    // A cut about `step` of the integral after the last one: shortened by the
    // square law while the chord fails; halving in parameter as a last resort.
    void place(double step) {
        double s = step;
        ChainPosition b{};
        Vec2 pb{};
        for (int tries = 0; tries < 8; ++tries) {
            std::size_t keep = from_;
            b = at(prev_w_ + s);
            if (!(prev_.segment < b.segment || (prev_.segment == b.segment && prev_.u < b.u))) {
                from_ = keep;
                s *= 2;  // no progress in parameter: take more
                continue;
            }
            pb = point_at(chain_, b);
            double err = error(prev_, prev_p_, b, pb);
            if (err <= tol_) {
                accept(b, pb, s);
                return;
            }
            from_ = keep;
            s *= std::clamp(0.97 * std::sqrt(tol_ / err), 0.25, 0.97);
        }
        b = at(prev_w_ + s);
        pb = point_at(chain_, b);
        halve(prev_, prev_p_, b, pb, 0);
        accept(b, pb, s, false);
    }

    void accept(ChainPosition b, Vec2 pb, double s, bool push = true) {
        if (push) out_.push_back({pb, b});
        prev_ = b;
        prev_p_ = pb;
        prev_w_ += s;
        if (from_ > 4096) {  // drop the pieces behind the cut
            pieces_.erase(pieces_.begin(), pieces_.begin() + static_cast<std::ptrdiff_t>(from_));
            from_ = 0;
        }
    }

    // Parameter halving until every chord passes (emits b's vertex last).
    // Bounded in work as a whole (kHalveBudget): only a TOL far below what
    // doubles resolve along the curve (a control point at 1e300 with TOL
    // 0.5) exhausts it, and the chords are then kept as they are.
    void halve(ChainPosition a, Vec2 pa, ChainPosition b, Vec2 pb, int depth) {
        if (depth >= kMaxDepth || halve_budget_ == 0 || (--halve_budget_, error(a, pa, b, pb) <= tol_)) {
            out_.push_back({pb, b});
            return;
        }
        ChainPosition m = parameter_midpoint(a, b);
        Vec2 pm = point_at(chain_, m);
        halve(a, pa, m, pm, depth + 1);
        halve(m, pm, b, pb, depth + 1);
    }

    std::span<const CubicBezier> chain_;
    double tol_, sqrt_tol_, step_;
    std::vector<Vertex>& out_;
    std::vector<QuadPiece> pieces_;
    std::size_t from_ = 0;
    double total_ = 0;
    ChainPosition prev_{};
    Vec2 prev_p_{};
    double prev_w_ = 0;
    std::size_t halve_budget_;
};

bool is_corner(const CubicBezier& a, const CubicBezier& b) {
    if (!(a.p3 == b.p0)) return true;
    Vec2 ta = a.p3 - a.p2, tb = b.p1 - b.p0;  // the end tangents when the handles are not degenerate
    if (ta == Vec2{} || tb == Vec2{}) {
        ta = end_tangent(a, true);
        tb = end_tangent(b, false);
        if (ta == Vec2{} || tb == Vec2{}) return false;
    }
    // angle > kCornerAngle  ⟺  turned back, or |ta × tb| > sin(kCornerAngle)·|ta||tb|
    double d = dot(ta, tb), x = cross(ta, tb);
    return d <= 0 || x * x > kCornerAngle * kCornerAngle * dot(ta, ta) * dot(tb, tb);
}

}  // namespace

static void flatten_unit(std::span<const CubicBezier> chain, const FlattenOptions& o, double tol, std::vector<Vertex>& out);

std::optional<FlattenMethod> parse_flatten_method(std::string_view name) { return parse_choice(kFlattenMethods, name); }

std::string_view flatten_method_name(FlattenMethod m) { return choice_name(kFlattenMethods, m); }

bool flat_enough_ratio(const CubicBezier& c, double epsilon) {
    const CubicBezier n = detail::scaled(c, -detail::exponent_of(c));  // the ratio is scale-free
    double poly = polygon_length(n);
    if (poly == 0) return true;  // a point: nothing to draw (and halving it would never end)
    return poly < (1 + std::max(epsilon, kMinEpsilon)) * std::sqrt(dot(n.p3 - n.p0, n.p3 - n.p0));
}

bool flat_enough(const CubicBezier& c, double tol) {
    const int k = detail::exponent_of(c);
    return flat_enough_unit(detail::scaled(c, -k), std::ldexp(tol, -k));
}

double willcocks_bound(const CubicBezier& c) {
    const int k = detail::exponent_of(c);
    return std::ldexp(willcocks_unit(detail::scaled(c, -k)), k);
}

double density_integral(const CubicBezier& c) {
    const int k = detail::exponent_of(c);  // ∫√κ ds is homogeneous of degree ½
    return density_table(detail::scaled(c, -k)).cum[kTablePieces] * detail::sqrt_pow2(k);
}

double flatten_lower_bound(std::span<const CubicBezier> chain, double tol) {
    // Σ∫√κ ds / √(8·TOL) is scale-free: evaluate it on the unit-size copy.
    if (chain.empty()) return 0;
    detail::Extent ext(chain.front().p0);
    for (const auto& c : chain) ext.add(c);
    const int k = ext.exponent();
    double sum = 0;
    for (const auto& c : chain) sum += density_table(detail::scaled(c, -k)).cum[kTablePieces];
    return sum / std::sqrt(8 * std::ldexp(tol, -k));
}

// Every method runs on the chain scaled by 2^-k to unit size, with the
// tolerance scaled alike, and its vertices are scaled back: exactly the
// polyline it gives at ordinary scales, and the same guarantee at any scale
// (at 1e-160 the squares underflowed: 24 chords instead of ≥ 54, 168·TOL off).
void flatten_append(std::span<const CubicBezier> original, const FlattenOptions& o, std::vector<Vertex>& out) {
    if (original.empty()) return;
    detail::Extent ext(original.front().p0);
    for (const auto& c : original) ext.add(c);
    const int scale = ext.exponent();
    // One factor for the whole chain (detail::scaled computes 2^k per call).
    const bool by_factor = scale >= -1022 && scale <= 1022;
    const double down = by_factor ? std::ldexp(1.0, -scale) : 0, up = by_factor ? std::ldexp(1.0, scale) : 0;
    std::vector<CubicBezier> unit;
    unit.reserve(original.size());
    for (const auto& c : original)
        unit.push_back(by_factor ? CubicBezier{c.p0 * down, c.p1 * down, c.p2 * down, c.p3 * down} : detail::scaled(c, -scale));
    const std::span<const CubicBezier> chain(unit);
    const std::size_t first_new = out.size();
    flatten_unit(chain, o, std::ldexp(o.tolerance, -scale), out);
    for (std::size_t i = first_new; i < out.size(); ++i) out[i].p = by_factor ? out[i].p * up : detail::scaled(out[i].p, scale);
}

static void flatten_unit(std::span<const CubicBezier> chain, const FlattenOptions& o, double tol, std::vector<Vertex>& out) {
    switch (o.method) {
    case FlattenMethod::flatness:
        for (std::size_t k = 0; k < chain.size(); ++k) {
            if (o.epsilon) {
                double eps = *o.epsilon;
                halve(chain[k], k, 0, 1, 0, [eps](const CubicBezier& c) { return flat_enough_ratio(c, eps); }, out);
            } else {
                halve(chain[k], k, 0, 1, 0, [tol](const CubicBezier& c) { return flat_enough_unit(c, tol); }, out);
            }
        }
        return;
    case FlattenMethod::subdivide:
        for (std::size_t k = 0; k < chain.size(); ++k)
            halve(chain[k], k, 0, 1, 0, [tol](const CubicBezier& c) { return willcocks_unit(c) <= tol; }, out);
        return;
    case FlattenMethod::optimal: {
        Optimal opt(chain, tol, out);
        std::size_t first = 0;
        for (std::size_t k = 1; k <= chain.size(); ++k) {
            if (k == chain.size() || is_corner(chain[k - 1], chain[k])) {
                opt.run(first, k - 1);
                first = k;
            }
        }
        return;
    }
    }
}

std::vector<Vertex> flatten(std::span<const CubicBezier> chain, const FlattenOptions& o) {
    std::vector<Vertex> out;
    if (chain.empty()) return out;
    out.push_back({chain.front().p0, {0, 0}});
    flatten_append(chain, o, out);
    return out;
}

double measure_deviation(std::span<const CubicBezier> chain, std::span<const Vertex> poly) {
    constexpr int kSamples = 64, kChordSamples = 16;
    double worst = 0;
    for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
        ChainPosition a = poly[i].pos, b = poly[i + 1].pos;
        Vec2 pa = poly[i].p, pb = poly[i + 1].p;
        std::vector<CubicBezier> pieces;
        for (std::size_t k = a.segment; k <= b.segment && k < chain.size(); ++k) {
            double u0 = k == a.segment ? a.u : 0, u1 = k == b.segment ? b.u : 1;
            if (u1 > u0) pieces.push_back(chain[k].subsegment(u0, u1));
        }
        for (const auto& q : pieces)
            for (int j = 0; j <= kSamples; ++j)
                worst = std::max(worst, distance_to_segment(q.eval(static_cast<double>(j) / kSamples), pa, pb));
        for (int j = 0; j <= kChordSamples; ++j) {
            Vec2 p = lerp(pa, pb, static_cast<double>(j) / kChordSamples);
            double near = pieces.empty() ? distance(p, pa) : 1e300;
            for (const auto& q : pieces) near = std::min(near, nearest_point(q, p).distance);
            worst = std::max(worst, near);
        }
    }
    return worst;
}

}  // namespace splice
