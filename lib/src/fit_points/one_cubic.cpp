// One cubic through points (fit_points.hpp's step 2, per piece): least
// squares with Newton reparameterisation (Schneider), then the certificate
// that both one-sided distances are within the tolerance.
#include <algorithm>
#include <cmath>
#include <utility>

#include <splice/distance.hpp>

#include "../numeric.hpp"
#include "internal.hpp"

namespace splice::detail {
namespace {

// Squared distance from x to the segment [a, b]; plain arithmetic (coordinates
// are scaled to unit size, so nothing overflows; distance_to_segment's
// scaling costs more than the rest of the fit).
double segment_distance2(Vec2 x, Vec2 a, Vec2 b) {
    Vec2 d = b - a, r = x - a;
    double dd = dot(d, d), t = dd > 0 ? std::clamp(dot(r, d) / dd, 0.0, 1.0) : 0.0;
    Vec2 e = r - t * d;
    return dot(e, e);
}

}  // namespace

// The certificate: every point of c within tol of the polyline q (see the header).
// `u` are the points' parameters, sorted (hints for where to look first).
// An interval [a, b] of c's parameter is certified by either of:
//   Lipschitz  (d(a) + d(b) + A)/2 ≤ tol, A the length of the piece's control
//              polygon (≥ its arc length), d the distance to the polyline;
//   convexity  the piece's four control points within tol of one edge: the
//              distance to a segment is convex and the piece lies in the hull
//              of its control points (this one certifies long pieces that
//              follow a straight stretch, where the first would need a sample
//              every 2·tol).
// Otherwise the interval is halved.
bool curve_near_polyline(const CubicBezier& c, std::span<const Vec2> q, std::span<const double> u, double tol,
                         double& worst) {
    const std::size_t last = q.size() - 1;
    const double tol2 = tol * tol;
    // The distance from c(t) to the polyline (an upper bound: a window of
    // edges around the parameter's neighbours), and the nearest edge found.
    auto dist = [&](double t, std::size_t& edge) {
        std::size_t j = static_cast<std::size_t>(std::upper_bound(u.begin(), u.end(), t) - u.begin());
        Vec2 x = c.eval(t);
        if (last == 0) return edge = 0, distance(x, q[0]);
        auto scan = [&](std::size_t lo, std::size_t hi, double& best) {
            for (std::size_t k = lo; k < hi; ++k)
                if (double d2 = segment_distance2(x, q[k], q[k + 1]); d2 < best) best = d2, edge = k;
        };
        double best = HUGE_VAL;
        scan(j > 4 ? j - 4 : 0, std::min(last, j + 3), best);
        if (best > tol2) scan(j > 64 ? j - 64 : 0, std::min(last, j + 63), best);
        return std::sqrt(best);
    };
    auto near_segment = [&](const CubicBezier& piece, Vec2 a, Vec2 b, double r2) {
        return segment_distance2(piece.p0, a, b) <= r2 && segment_distance2(piece.p1, a, b) <= r2 &&
               segment_distance2(piece.p2, a, b) <= r2 && segment_distance2(piece.p3, a, b) <= r2;
    };
    auto within_edge = [&](const CubicBezier& piece, std::size_t e) {
        if (last == 0) return false;
        for (std::size_t k = e > 0 ? e - 1 : 0; k <= std::min(last - 1, e + 1); ++k)
            if (near_segment(piece, q[k], q[k + 1], tol2)) return true;
        // Across a vertex: the chord from q[i] to q[j] and h, the largest
        // distance of q[i..j] from its line. The polyline between them lies in
        // the band of half-width h around that line and crosses the
        // perpendicular at every point of the chord, so each point of the
        // chord is within h of the polyline; a piece within tol − h of the
        // chord (convexity, as above) is within tol of the polyline. This
        // certifies short pieces that straddle a vertex, which otherwise
        // halve down to the Lipschitz bound (~log(edge/tol) levels at every
        // vertex: most of the work at fine tolerances).
        const std::size_t lo = e > 0 ? e - 1 : 0, hi = std::min(last, e + 2);
        for (auto [i, j] : {std::pair{lo, std::min(last, e + 1)}, std::pair{e, hi}, std::pair{lo, hi}}) {
            if (j < i + 2) continue;
            Vec2 d = q[j] - q[i];
            double dd = dot(d, d), h2 = 0;
            if (!(dd > 0)) continue;
            for (std::size_t k = i + 1; k < j; ++k) {
                double off = cross(q[k] - q[i], d);
                h2 = std::max(h2, off * off / dd);
            }
            double r = tol - std::sqrt(h2);
            if (r > 0 && near_segment(piece, q[i], q[j], r * r)) return true;
        }
        return false;
    };
    struct Interval {
        double a, b, da, db;
        std::size_t edge;
        int depth;
    };
    constexpr int kStart = 8;
    std::vector<Interval> stack;
    std::size_t edge = 0;
    double prev = dist(0.0, edge);
    worst = std::max(worst, prev);
    if (prev > tol) return false;
    for (int k = 1; k <= kStart; ++k) {
        double b = static_cast<double>(k) / kStart;
        std::size_t eb = 0;
        double d = dist(b, eb);
        worst = std::max(worst, d);
        if (d > tol) return false;
        stack.push_back({static_cast<double>(k - 1) / kStart, b, prev, d, eb, 0});
        prev = d;
    }
    long long budget = 20000;
    while (!stack.empty()) {
        Interval iv = stack.back();
        stack.pop_back();
        CubicBezier piece = c.subsegment(iv.a, iv.b);
        double arc = distance(piece.p0, piece.p1) + distance(piece.p1, piece.p2) + distance(piece.p2, piece.p3);
        if ((iv.da + iv.db + arc) / 2 <= tol) continue;
        if (within_edge(piece, iv.edge)) continue;
        if (iv.depth > 50 || --budget < 0) return false;
        double m = 0.5 * (iv.a + iv.b);
        std::size_t em = 0;
        double dm = dist(m, em);
        worst = std::max(worst, dm);
        if (dm > tol) return false;
        stack.push_back({iv.a, m, iv.da, dm, em, iv.depth + 1});
        stack.push_back({m, iv.b, dm, iv.db, em, iv.depth + 1});
    }
    return true;
}

namespace {

// Least squares for the unbound control values of the cubic from q[0] to
// q.back() through q at parameters u. A small pull towards the chord's
// thirds keeps the system regular when there are few points.
CubicBezier least_squares(std::span<const Vec2> q, std::span<const double> u, const EndBinding& s,
                          const EndBinding& e) {
    const Vec2 p0 = q.front(), p3 = q.back();
    const double chord = distance(p0, p3);
    const Vec2 dir = chord > 0 ? (p3 - p0) / chord : Vec2{1, 0};
    // Default controls (the pull's target) and the unknowns' generators.
    Vec2 d1 = s.kind == EndBinding::fixed ? s.v : p0 + (chord / 3) * (s.kind == EndBinding::direction ? s.v : dir);
    Vec2 d2 =
        e.kind == EndBinding::fixed ? e.v : p3 + (chord / 3) * (e.kind == EndBinding::direction ? e.v : -1.0 * dir);
    // Unknown k: control 1 or 2 moves by z_k · g_k.
    struct Unknown {
        int control;
        Vec2 g;
    };
    Unknown unk[4];
    int n = 0;
    if (s.kind == EndBinding::free) unk[n++] = {1, {1, 0}}, unk[n++] = {1, {0, 1}};
    if (s.kind == EndBinding::direction) unk[n++] = {1, s.v};
    if (e.kind == EndBinding::free) unk[n++] = {2, {1, 0}}, unk[n++] = {2, {0, 1}};
    if (e.kind == EndBinding::direction) unk[n++] = {2, e.v};
    CubicBezier c{p0, d1, d2, p3};
    if (n == 0) return c;
    double a[16] = {}, r[4] = {};  // a[k·n + l]
    for (std::size_t i = 1; i + 1 < q.size(); ++i) {
        const Bernstein3 w = bernstein3(u[i]);
        Vec2 base = w.b0 * p0 + w.b1 * d1 + w.b2 * d2 + w.b3 * p3;
        Vec2 res = q[i] - base;
        Vec2 g[4];
        for (int k = 0; k < n; ++k) g[k] = (unk[k].control == 1 ? w.b1 : w.b2) * unk[k].g;
        for (int k = 0; k < n; ++k) {
            r[k] += dot(g[k], res);
            for (int l = 0; l < n; ++l) a[k * n + l] += dot(g[k], g[l]);
        }
    }
    const double pull = 1e-6 * static_cast<double>(q.size());
    for (int k = 0; k < n; ++k) a[k * n + k] += pull;
    if (!solve_linear(a, r, static_cast<std::size_t>(n))) return c;
    for (int k = 0; k < n; ++k) (unk[k].control == 1 ? c.p1 : c.p2) += r[k] * unk[k].g;
    // A direction handle solved backwards (or vanishing) would break the
    // tangent: Schneider's fallback, a third of the chord.
    auto fix = [&](const EndBinding& end, Vec2& ctrl, Vec2 at) {
        if (end.kind != EndBinding::direction) return;
        double len = dot(ctrl - at, end.v);
        if (!(len > 1e-6 * chord)) ctrl = at + (chord / 3) * end.v;
    };
    fix(s, c.p1, p0);
    fix(e, c.p2, p3);
    return c;
}

// Newton step on (Q(u) − q)·Q'(u) = 0 for each point's parameter.
void reparameterise(const CubicBezier& c, std::span<const Vec2> q, std::vector<double>& u) {
    for (std::size_t i = 1; i + 1 < q.size(); ++i) {
        Vec2 d = c.eval(u[i]) - q[i], d1 = c.derivative(u[i]), d2 = c.second_derivative(u[i]);
        double den = dot(d1, d1) + dot(d, d2);
        if (!(std::fabs(den) > 0)) continue;
        double next = u[i] - dot(d, d1) / den;
        if (std::isfinite(next)) u[i] = std::clamp(next, 0.0, 1.0);
    }
}

double parametric_error(const CubicBezier& c, std::span<const Vec2> q, std::span<const double> u) {
    double worst = 0;
    for (std::size_t i = 1; i + 1 < q.size(); ++i) worst = std::max(worst, distance(c.eval(u[i]), q[i]));
    return worst;
}

// Every point within tol of c (by parameter, else exactly) and c within tol of q.
bool certify(const CubicBezier& c, std::span<const Vec2> q, std::vector<double>& u, double tol, double& worst) {
    double w = 0;
    for (std::size_t i = 1; i + 1 < q.size(); ++i) {
        double d = distance(c.eval(u[i]), q[i]);
        if (d > 1.5 * tol) return false;  // after Newton steps the parameter is near the nearest point
        if (d > tol) {
            NearestPoint np = nearest_point(c, q[i]);
            if (np.distance < d) d = np.distance, u[i] = np.u;
        }
        if (d > tol) return false;
        w = std::max(w, d);
    }
    std::vector<double> sorted(u.begin(), u.end());
    std::sort(sorted.begin(), sorted.end());
    if (!curve_near_polyline(c, q, sorted, tol, w)) return false;
    worst = w;
    return true;
}

}  // namespace

// One cubic through q (q.front() and q.back() are its ends), or nothing.
std::optional<FittedPiece> fit_one_cubic(std::span<const Vec2> q, const EndBinding& s, const EndBinding& e,
                                         double tol) {
    const std::size_t n = q.size();
    std::vector<double> u(n, 0.0);
    double total = 0;
    for (std::size_t i = 1; i < n; ++i) u[i] = total += distance(q[i - 1], q[i]);
    for (std::size_t i = 1; i < n; ++i) u[i] = total > 0 ? u[i] / total : static_cast<double>(i) / static_cast<double>(n - 1);
    const double chord = distance(q.front(), q.back());
    double worst = 0;
    if (n > 2) {
        CubicBezier c = least_squares(q, u, s, e);
        double err = parametric_error(c, q, u);
        std::vector<double> best_u = u;
        CubicBezier best_c = c;
        double best_err = err;
        for (int it = 0; it < 8 && err > 0.05 * tol; ++it) {
            if (err > 20 * tol && it >= 2) break;  // hopeless: the caller will try a shorter piece
            reparameterise(c, q, u);
            c = least_squares(q, u, s, e);
            double next = parametric_error(c, q, u);
            if (next < best_err) best_err = next, best_c = c, best_u = u;
            if (next > 0.99 * err && it >= 3) break;
            err = next;
        }
        if (best_err <= 4 * tol && certify(best_c, q, best_u, tol, worst)) return FittedPiece{best_c, worst};
        if (n > 4) return std::nullopt;
    }
    // Few points (or least squares missed): handles along the bound
    // directions, shorter and shorter; the piece tends to its chord.
    Vec2 dir = chord > 0 ? (q.back() - q.front()) / chord : Vec2{1, 0};
    double len = total > 0 ? total / 3 : chord / 3;
    for (int j = 0; j < 40; ++j, len *= 0.5) {
        CubicBezier c{q.front(), q.front() + len * (s.kind == EndBinding::free ? dir : s.v),
                      q.back() - len * (e.kind == EndBinding::free ? dir : -1.0 * e.v), q.back()};
        if (s.kind == EndBinding::fixed) c.p1 = s.v;
        if (e.kind == EndBinding::fixed) c.p2 = e.v;
        if (s.kind == EndBinding::free && e.kind == EndBinding::free) c = CubicBezier::line(q.front(), q.back());
        for (std::size_t i = 1; i + 1 < n; ++i) u[i] = nearest_point(c, q[i]).u;
        if (certify(c, q, u, tol, worst)) return FittedPiece{c, worst};
        if (s.kind == EndBinding::free && e.kind == EndBinding::free) break;
        if (s.kind != EndBinding::direction && e.kind != EndBinding::direction) break;  // nothing to shorten
    }
    return std::nullopt;
}

}  // namespace splice::detail
