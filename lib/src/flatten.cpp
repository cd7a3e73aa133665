#include <splice/flatten.hpp>

#include <algorithm>
#include <cmath>

#include <splice/distance.hpp>

#include "flatten_internal.hpp"
#include "numeric.hpp"
#include "scale.hpp"

namespace splice {
namespace {

using namespace flatten_detail;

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

constexpr int kTablePieces = 8;  // the density table: 8 pieces × 4-point Gauss–Legendre
constexpr int kTableRule = 4;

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

}  // namespace

static void flatten_unit(const UnitChain& chain, const FlattenOptions& o, double tol, std::vector<Vertex>& out);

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
    const UnitChain chain{original, scale, by_factor, down};
    const std::size_t first_new = out.size();
    flatten_unit(chain, o, std::ldexp(o.tolerance, -scale), out);
    for (std::size_t i = first_new; i < out.size(); ++i) out[i].p = by_factor ? out[i].p * up : detail::scaled(out[i].p, scale);
}

static void flatten_unit(const UnitChain& chain, const FlattenOptions& o, double tol, std::vector<Vertex>& out) {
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
        flatten_optimal(chain, tol, out);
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
