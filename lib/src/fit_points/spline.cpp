// The C2 fit of fit_points (fit_points.hpp's "C2"): cubic B-spline least
// squares, parameters refined by Newton steps, knots added where the
// certificate fails; the Bézier pieces come from the bspline basis converter.
#include <algorithm>
#include <cmath>

#include <splice/basis.hpp>
#include <splice/distance.hpp>

#include "../numeric.hpp"
#include "internal.hpp"

namespace splice::detail {
namespace {

// Nonzero cubic B-spline basis values at t in span `span` (knots[span] ≤ t < knots[span+1]).
void basis_values(const std::vector<double>& kn, std::size_t span, double t, double out[4]) {
    double left[4], right[4];
    out[0] = 1;
    for (int j = 1; j <= 3; ++j) {
        left[j] = t - kn[span + 1 - static_cast<std::size_t>(j)];
        right[j] = kn[span + static_cast<std::size_t>(j)] - t;
        double saved = 0;
        for (int r = 0; r < j; ++r) {
            double den = right[r + 1] + left[j - r];
            double tmp = den != 0 ? out[r] / den : 0;
            out[r] = saved + right[r + 1] * tmp;
            saved = left[j - r] * tmp;
        }
        out[j] = saved;
    }
}

// The spline's Bézier pieces through the bspline basis converter (what
// `convert` of the .pts form computes).
class Collect final : public SegmentSink {
public:
    std::vector<CubicBezier> out;
    void segment(const CubicBezier& c) override { out.push_back(c); }
};
std::vector<CubicBezier> spline_pieces(const CubicSpline& sp, bool closed) {
    const BasisSpec* spec = find_basis("bspline");
    BasisParams params;
    params.degree = 3;
    params.closed = closed;
    params.knots = sp.knots;
    Collect sink;
    if (!spec || validate(*spec, params)) return {};
    auto conv = make_converter(*spec, params, sink);
    for (Vec2 v : sp.control) {
        double r[2] = {v.x, v.y};
        if (conv->push(r)) return {};
    }
    if (conv->finish()) return {};
    return sink.out;
}

// The open spline's normal equations are banded (each point touches four
// consecutive control points): half-bandwidth 3, solved by Cholesky in O(n).
bool banded_least_squares(std::span<const Vec2> p, const std::vector<double>& arc, const std::vector<double>& t,
                          CubicSpline& sp, std::size_t n) {
    constexpr std::size_t kBand = 4;  // diagonal + 3
    std::vector<double> a(n * kBand, 0.0);  // a[i*kBand + d] = A(i, i+d)
    std::vector<Vec2> rhs(n);
    const auto& kn = sp.knots;
    for (std::size_t k = 0; k < p.size(); ++k) {
        double w[4];
        std::size_t span = static_cast<std::size_t>(std::upper_bound(kn.begin(), kn.end(), t[k]) - kn.begin()) - 1;
        span = std::clamp(span, std::size_t{3}, n - 1);
        basis_values(kn, span, t[k], w);
        for (std::size_t i = 0; i < 4; ++i) {
            std::size_t r = span - 3 + i;
            rhs[r] += w[i] * p[k];
            for (std::size_t j = i; j < 4; ++j) a[r * kBand + (j - i)] += w[i] * w[j];
        }
    }
    const double pull = 1e-3;
    for (std::size_t i = 0; i < n; ++i) {
        double xi = (kn[i + 1] + kn[i + 2] + kn[i + 3]) / 3;
        a[i * kBand] += pull;
        rhs[i] += pull * point_at(p, arc, false, xi);
    }
    // Clamped ends: rows 0 and n-1 become identities (moved to the right-hand side).
    for (std::size_t end : {std::size_t{0}, n - 1}) {
        Vec2 v = end == 0 ? p.front() : p.back();
        for (std::size_t d = 1; d < kBand; ++d) {
            if (end + d < n) rhs[end + d] -= a[end * kBand + d] * v, a[end * kBand + d] = 0;
            if (end >= d) rhs[end - d] -= a[(end - d) * kBand + d] * v, a[(end - d) * kBand + d] = 0;
        }
        a[end * kBand] = 1;
        rhs[end] = v;
    }
    // Banded Cholesky A = L·Lᵀ, L stored as its transpose's rows in `a`.
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t d = 0; d < kBand && i + d < n; ++d) {
            double v = a[i * kBand + d];
            for (std::size_t k = 1; k + d < kBand && k <= i; ++k) v -= a[(i - k) * kBand + k] * a[(i - k) * kBand + k + d];
            if (d == 0) {
                if (!(v > 0)) return false;
                a[i * kBand] = std::sqrt(v);
            } else {
                a[i * kBand + d] = v / a[i * kBand];
            }
        }
    }
    for (std::size_t i = 0; i < n; ++i) {  // forward: Lᵀ-rows
        Vec2 v = rhs[i];
        for (std::size_t k = 1; k < kBand && k <= i; ++k) v -= a[(i - k) * kBand + k] * rhs[i - k];
        rhs[i] = v / a[i * kBand];
    }
    for (std::size_t i = n; i-- > 0;) {  // back
        Vec2 v = rhs[i];
        for (std::size_t d = 1; d < kBand && i + d < n; ++d) v -= a[i * kBand + d] * rhs[i + d];
        rhs[i] = v / a[i * kBand];
    }
    for (Vec2 v : rhs)
        if (!is_finite(v)) return false;
    sp.control = rhs;
    return true;
}

// Closed splines are solved densely (the periodic system wraps around): up to this many control points.
constexpr std::size_t kMaxDenseControls = 3000;

// For points with parameters t (in the spline's domain), the least-squares
// control points (open: ends fixed at the data's ends); `arc` is the
// polyline's cumulative length (arc_lengths).
bool spline_least_squares(std::span<const Vec2> p, const std::vector<double>& arc, const std::vector<double>& t,
                          CubicSpline& sp, bool closed, std::size_t count) {
    const std::size_t n = count;
    if (closed && n > kMaxDenseControls) return false;
    if (!closed) return banded_least_squares(p, arc, t, sp, n);
    std::vector<double> a(n * n, 0.0);
    std::vector<Vec2> rhs(n);
    auto add = [&](std::size_t i, std::size_t j, double v) { a[i * n + j] += v; };
    for (std::size_t k = 0; k < p.size(); ++k) {
        double w[4];
        std::size_t idx[4];
        if (closed) {
            // Uniform periodic: segment i = floor(t) on points i-1..i+2.
            double tt = t[k];
            std::size_t seg = std::min(static_cast<std::size_t>(std::floor(tt)), n - 1);
            double f = tt - static_cast<double>(seg), g = 1 - f;
            w[0] = g * g * g / 6, w[1] = (3 * f * f * f - 6 * f * f + 4) / 6, w[2] = (-3 * f * f * f + 3 * f * f + 3 * f + 1) / 6,
            w[3] = f * f * f / 6;
            for (int j = 0; j < 4; ++j) idx[j] = (seg + n + static_cast<std::size_t>(j) - 1) % n;
        } else {
            const auto& kn = sp.knots;
            std::size_t span = static_cast<std::size_t>(std::upper_bound(kn.begin(), kn.end(), t[k]) - kn.begin()) - 1;
            span = std::clamp(span, std::size_t{3}, n - 1);
            basis_values(kn, span, t[k], w);
            for (int j = 0; j < 4; ++j) idx[j] = span - 3 + static_cast<std::size_t>(j);
        }
        for (int i = 0; i < 4; ++i) {
            rhs[idx[i]] += w[i] * p[k];
            for (int j = 0; j < 4; ++j) add(idx[i], idx[j], w[i] * w[j]);
        }
    }
    // A faint pull of each control point towards the polyline at its Greville
    // abscissa: spans with few points or none stay determined, and as knots
    // are added the spline tends to the polyline (refinement converges).
    const double pull = 1e-3;
    const double total = arc.back();
    for (std::size_t i = 0; i < n; ++i) {
        double xi = closed ? static_cast<double>(i) / static_cast<double>(n) * total
                           : (sp.knots[i + 1] + sp.knots[i + 2] + sp.knots[i + 3]) / 3;
        add(i, i, pull);
        rhs[i] += pull * point_at(p, arc, closed, xi);
    }
    if (!closed) {
        // Clamp the ends: rows 0 and n-1 become identities.
        for (std::size_t end : {std::size_t{0}, n - 1}) {
            Vec2 v = end == 0 ? p.front() : p.back();
            for (std::size_t i = 0; i < n; ++i) {
                if (i == end) continue;
                rhs[i] -= a[i * n + end] * v;
                a[i * n + end] = 0;
                a[end * n + i] = 0;
            }
            a[end * n + end] = 1;
            rhs[end] = v;
        }
    }
    if (!solve_linear(a.data(), rhs.data(), n)) return false;
    sp.control = rhs;
    return true;
}

// The knots of fit_c2 as it refines them. Closed: `spans` uniform periodic
// spans, the domain [0, spans). Open: clamped knots, the domain [0, total]
// (the polyline's length) with the interior knots `interior`.
struct Domain {
    bool closed = false;
    double total = 0;
    std::size_t spans = 0;
    std::vector<double> interior;

    void make_uniform(std::size_t count) {
        spans = count;
        interior.clear();
        for (std::size_t i = 1; i < spans; ++i)
            interior.push_back(static_cast<double>(i) * total / static_cast<double>(spans));
    }
    // The pieces' boundaries in the parameter t.
    std::vector<double> bounds() const {
        std::vector<double> b;
        if (closed) {
            for (std::size_t i = 0; i <= spans; ++i) b.push_back(static_cast<double>(i));
        } else {
            b.push_back(0);
            b.insert(b.end(), interior.begin(), interior.end());
            b.push_back(total);
        }
        return b;
    }
    // The spline's knots (none when closed), its control count, and each
    // point's first parameter (its arc length s, mapped to the domain).
    std::size_t start(const std::vector<double>& s, CubicSpline& sp, std::vector<double>& t) const {
        t.resize(s.size() - (closed ? 1 : 0));
        if (closed) {
            for (std::size_t i = 0; i < t.size(); ++i) t[i] = s[i] / total * static_cast<double>(spans);
            return spans;
        }
        sp.knots.assign(4, 0.0);
        for (double k : interior) sp.knots.push_back(k);
        for (int i = 0; i < 4; ++i) sp.knots.push_back(total);
        for (std::size_t i = 0; i < t.size(); ++i) t[i] = s[i];
        return sp.knots.size() - 4;
    }
};

// The piece of `bounds` that holds t (the last one for t at the end).
std::size_t piece_of(const std::vector<double>& bounds, std::size_t pieces, double t) {
    std::size_t j = static_cast<std::size_t>(std::upper_bound(bounds.begin(), bounds.end(), t) - bounds.begin());
    return std::clamp<std::size_t>(j, 1, pieces) - 1;
}

// One Newton step on each point's parameter, within its piece (the ends of
// an open spline stay where they are; a closed one's first point stays at 0).
void newton_parameters(std::span<const Vec2> p, const std::vector<CubicBezier>& pieces,
                       const std::vector<double>& bounds, bool closed, std::vector<double>& t) {
    const std::size_t n = p.size();
    for (std::size_t i = closed ? 0 : 1; i + (closed ? 0 : 1) < n; ++i) {
        std::size_t j = piece_of(bounds, pieces.size(), t[i]);
        double a = bounds[j], b = bounds[j + 1], h = b - a;
        const CubicBezier& c = pieces[j];
        double u = (t[i] - a) / h;
        Vec2 d = c.eval(u) - p[i], d1 = c.derivative(u), d2 = c.second_derivative(u);
        double den = dot(d1, d1) + dot(d, d2);
        if (!(den > 0)) continue;
        double nu = std::clamp(u - dot(d, d1) / den, 0.0, 1.0);
        if (std::isfinite(nu)) t[i] = a + nu * h;
    }
    if (closed) t[0] = 0;
}

// The spline's pieces checked against their points, as fit_c2 measures them.
struct PieceCheck {
    std::vector<bool> bad;
    std::vector<Source> sources;  // each piece's points (indices of p)
    std::size_t passed_points = 0;  // the points of the pieces that pass
    double worst = 0;
    bool all = true;
};

// Whether piece j of the spline meets the certificate: its points (`members`)
// within tol of it, and it within tol of its part of the polyline (from the
// point before its first to the one after its last); `w` grows to the distances met.
bool piece_passes(std::span<const Vec2> p, const std::vector<double>& t, const Domain& dom, const CubicBezier& c,
                  double a, double b, const std::vector<std::size_t>& members, double tol, double& w, Source& src) {
    const std::size_t n = p.size();
    std::size_t lo = n, hi = 0;
    for (std::size_t i : members) lo = std::min(lo, i), hi = std::max(hi, i);
    for (std::size_t i : members) {
        double d = distance(c.eval((t[i] - a) / (b - a)), p[i]);
        if (d > tol) d = std::min(d, nearest_point(c, p[i]).distance);
        if (d > tol) return false;
        w = std::max(w, d);
    }
    std::size_t from, to;
    if (lo == n) {  // no point inside: the edge it spans
        std::size_t k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), 0.5 * (a + b)) - t.begin());
        from = k == 0 ? 0 : k - 1, to = k;
    } else {
        from = lo == 0 ? 0 : lo - 1, to = hi + 1;
    }
    std::vector<Vec2> q;
    std::vector<double> u;
    for (std::size_t i = from; i <= to; ++i) {
        if (i >= n && !(dom.closed && i == n)) continue;
        q.push_back(p[i % n]);
        double ti = i < n ? t[i] : static_cast<double>(dom.spans);
        u.push_back(std::clamp((ti - a) / (b - a), 0.0, 1.0));
    }
    src = {from, std::min(to, dom.closed ? n : n - 1) - from + 1};  // index n: p[0] again
    if (dom.closed && from == 0 && lo == 0) {  // the piece after the seam also touches the last edge
        q.insert(q.begin(), p[n - 1]);
        u.insert(u.begin(), 0.0);
        src = {n - 1, src.count + 1};
    }
    std::sort(u.begin(), u.end());
    return q.size() >= 2 && curve_near_polyline(c, q, u, tol, w);
}

// Checks every piece against its own points and part of the polyline.
PieceCheck check_pieces(std::span<const Vec2> p, const std::vector<double>& t, const Domain& dom,
                        const std::vector<CubicBezier>& pieces, double tol) {
    const std::vector<double> bounds = dom.bounds();
    PieceCheck r;
    r.bad.assign(pieces.size(), false);
    // The points of each piece (those whose t lies in it; a t on a boundary in both).
    std::vector<std::vector<std::size_t>> members(pieces.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        std::size_t j = piece_of(bounds, pieces.size(), t[i]);
        members[j].push_back(i);
        if (j > 0 && t[i] == bounds[j]) members[j - 1].push_back(i);
    }
    r.sources.resize(pieces.size());
    for (std::size_t j = 0; j < pieces.size(); ++j) {
        double w = 0;
        if (!piece_passes(p, t, dom, pieces[j], bounds[j], bounds[j + 1], members[j], tol, w, r.sources[j]))
            r.bad[j] = true, r.all = false;
        else
            r.passed_points += members[j].size();
        r.worst = std::max(r.worst, w);
    }
    r.passed_points = std::min(r.passed_points, p.size());
    return r;
}

// More knots after a round that missed: closed or `uniform`, a quarter more
// spans everywhere; otherwise one knot in the middle of each span that missed.
// False when the knots would outnumber the points beyond reason.
bool refine(Domain& dom, const std::vector<bool>& bad, bool uniform, std::size_t n) {
    if (dom.closed || uniform) {
        std::size_t spans = dom.spans + std::max<std::size_t>(1, dom.spans / 4);
        if (spans > 16 * n + 8) return false;
        dom.make_uniform(spans);
        return true;
    }
    const std::vector<double> bounds = dom.bounds();
    std::vector<double> next;
    for (std::size_t j = 0; j < bad.size(); ++j) {
        if (j > 0) next.push_back(bounds[j]);
        if (bad[j]) next.push_back(0.5 * (bounds[j] + bounds[j + 1]));
    }
    dom.interior = next;
    return dom.interior.size() <= 16 * n + 8;
}

}  // namespace

// Fits p (open, or closed: the loop) by a C2 cubic B-spline; `start_spans` spans to begin with.
// `uniform`: knots evenly spaced (refined by adding spans everywhere), so that
// the pieces are C2 in each segment's own parameter too (what C1 output needs);
// otherwise knots are added only in the spans that miss (C2 in the spline's parameter).
bool fit_c2(std::span<const Vec2> p, bool closed, double tol, std::size_t start_spans, bool uniform, FitData& out,
            const Reached& progress) {
    const std::size_t n = p.size();
    auto s = arc_lengths(p, closed);
    Domain dom{closed, s.back(), 0, {}};
    if (!(dom.total > 0)) return false;
    dom.make_uniform(std::max<std::size_t>(start_spans, closed ? 3 : 1));
    std::size_t reached = 0;
    for (int round = 0; round < 40; ++round) {
        CubicSpline sp;
        std::vector<double> t;
        const std::size_t count = dom.start(s, sp, t);
        std::vector<CubicBezier> pieces;
        for (int it = 0; it < 6; ++it) {
            if (!spline_least_squares(p, s, t, sp, closed, count)) return false;
            pieces = spline_pieces(sp, closed);
            if (pieces.empty()) return false;
            newton_parameters(p, pieces, dom.bounds(), closed, t);
        }
        const PieceCheck check = check_pieces(p, t, dom, pieces, tol);
        if (progress && check.passed_points > reached) progress(reached = check.passed_points);
        if (check.all) {
            out.segments = pieces;
            out.sources.clear();
            for (Source src : check.sources) out.sources.push_back({src.first, src.count});
            out.control = sp.control;
            out.knots = sp.knots;
            out.max_error = check.worst;
            return true;
        }
        if (!refine(dom, check.bad, uniform, n)) return false;
    }
    return false;
}

// C2 with corners: each run its own clamped spline, joined into one with a
// knot of multiplicity 3 at each corner (C0 there, C2 elsewhere).
bool fit_c2_runs(const Runs& r, double tol, const std::vector<std::size_t>& g1_counts, bool uniform, FitData& out,
                 const Reached& progress) {
    std::vector<Vec2> control;
    std::vector<double> knots(4, 0.0);
    std::vector<FitData::Source> sources;
    double offset = 0, worst = 0;
    for (std::size_t i = 0; i + 1 < r.cuts.size(); ++i) {
        const std::size_t at = r.cuts[i];
        std::span<const Vec2> run(r.seq.data() + at, r.cuts[i + 1] - at + 1);
        FitData part;
        Reached within;
        if (progress) within = [&](std::size_t done) { progress(at + done); };
        if (!fit_c2(run, false, tol, g1_counts[i], uniform, part, within)) return false;
        for (auto src : part.sources) sources.push_back({at + src.first, src.count});
        worst = std::max(worst, part.max_error);
        std::size_t from = control.empty() ? 0 : 1;  // the corner point is shared
        control.insert(control.end(), part.control.begin() + static_cast<std::ptrdiff_t>(from), part.control.end());
        double len = part.knots.back();
        for (std::size_t k = 4; k + 4 < part.knots.size(); ++k) knots.push_back(offset + part.knots[k]);
        offset += len;
        for (int k = 0; k < (i + 2 < r.cuts.size() ? 3 : 4); ++k) knots.push_back(offset);
    }
    CubicSpline sp{control, knots};
    out.segments = spline_pieces(sp, false);
    if (out.segments.empty()) return false;
    out.control = control;
    out.knots = knots;
    out.sources = sources;
    out.max_error = worst;
    return true;
}

}  // namespace splice::detail
