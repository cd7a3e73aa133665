// The entry points of fit_points.hpp: the input prepared (unit size, repeats
// dropped), corners, the greedy G1 pieces, the C2 or C1 spline when asked for
// (the greedy C1 reach where that fails), and the independent measure.
#include <splice/fit_points.hpp>

#include <algorithm>
#include <cmath>

#include <splice/distance.hpp>

#include "fit_points/internal.hpp"
#include "numeric.hpp"

namespace splice {
namespace {

using namespace detail;

// The power of two bringing the largest coordinate near 1, as an exponent:
// scaling is by ldexp, exact even for subnormal inputs (whose factor 2^1070
// is beyond the double range as a number).
int unit_shift(std::span<const Vec2> p) {
    double m = 0;
    for (Vec2 v : p) m = std::max({m, std::fabs(v.x), std::fabs(v.y)});
    if (!(m > 0)) return 0;
    int e = 0;
    std::frexp(m, &e);
    return -e;
}

Vec2 shifted(Vec2 v, int k) { return {std::ldexp(v.x, k), std::ldexp(v.y, k)}; }

void scale_all(FitData& f, int k) {
    for (auto& c : f.segments) c = {shifted(c.p0, k), shifted(c.p1, k), shifted(c.p2, k), shifted(c.p3, k)};
    for (auto& v : f.control) v = shifted(v, k);
    for (auto& t : f.knots) t = std::ldexp(t, k);
    f.max_error = std::ldexp(f.max_error, k);
}

// The input scaled by 2^k, exact repeats dropped (also the last point repeating
// the first of a loop); `closed` drops to open for one point or a there-and-back.
// `index` gets each kept point's index in the input.
std::vector<Vec2> prepare(std::span<const Vec2> input, int k, bool& closed, std::vector<std::size_t>& index) {
    std::vector<Vec2> p;
    for (std::size_t i = 0; i < input.size(); ++i) {
        Vec2 w = shifted(input[i], k);
        if (p.empty() || !(w == p.back())) p.push_back(w), index.push_back(i);
    }
    while (closed && p.size() > 1 && p.back() == p.front()) p.pop_back(), index.pop_back();
    if (p.size() < 3) closed = false;
    return p;
}

// Sources in indices of the prepared points p (n of them, wrapping when
// closed) → indices of the input (`index`: kept point → input index).
void sources_to_input(std::vector<FitData::Source>& sources, const std::vector<std::size_t>& index,
                      std::size_t input_size, bool closed) {
    const std::size_t n = index.size();
    for (auto& src : sources) {
        if (src.count == 0) continue;
        // The last kept point stands for its dropped repeats too (up to the next kept one).
        const std::size_t j = (src.first + src.count - 1) % n;
        std::size_t first = index[src.first % n], last = j + 1 < n ? index[j + 1] - 1 : input_size - 1;
        if (src.count >= n) src = {first, input_size};
        else if (closed && last < first) src = {first, last + input_size - first + 1};
        else src = {first, last - first + 1};
    }
}

// Reports fit_run's progress within a stretch that starts `at` points into the whole.
Reached offset_by(const Reached& progress, std::size_t at) {
    if (!progress) return {};
    return [&progress, at](std::size_t done) { progress(at + done); };
}

// Pieces from `from` on: their sources moved from a stretch starting at index
// `at` of p (n points, wrapping) into p's own indices.
void shift_sources(std::vector<FittedPiece>& pieces, std::size_t from, std::size_t at, std::size_t n) {
    for (std::size_t i = from; i < pieces.size(); ++i) pieces[i].from.first = (pieces[i].from.first + at) % n;
}

// The greedy reach around a smooth loop, the seam bound to the first piece.
// G1: one piece spanning the loop met no seam binding, so it is refitted as
// two halves, the second bound to the first at both ends. C1: a single piece
// counts as not met.
bool greedy_loop(const std::vector<Vec2>& p, double tol, FitContinuity k, std::vector<FittedPiece>& pieces,
                 const Reached& progress) {
    std::vector<Vec2> loop = p;
    loop.push_back(p.front());
    bool met = fit_run(loop, tol, k, EndBinding{}, true, nullptr, pieces, progress);
    if (k == FitContinuity::c1) return met && pieces.size() > 1;
    if (pieces.size() == 1) {
        pieces.clear();
        std::size_t half = p.size() / 2;
        std::span<const Vec2> all(loop);
        met = fit_run(all.subspan(0, half + 1), tol, k, EndBinding{}, false, nullptr, pieces);
        CubicBezier head = pieces.front().c;
        std::size_t second = pieces.size();
        met = fit_run(all.subspan(half), tol, k, next_start(pieces.back().c, k), true, &head, pieces) && met;
        shift_sources(pieces, second, half, p.size());
    }
    return met;
}

// The greedy reach over each run between corners: `corners` gets the index
// of each run's first piece (all but an open curve's first run), `counts`
// the pieces per run.
bool greedy_runs(const Runs& runs, bool closed, double tol, FitContinuity k, std::vector<FittedPiece>& pieces,
                 std::vector<std::size_t>& corners, std::vector<std::size_t>& counts, const Reached& progress) {
    bool met = true;
    const std::size_t n = closed ? runs.seq.size() - 1 : runs.seq.size();
    for (std::size_t r = 0; r + 1 < runs.cuts.size(); ++r) {
        std::size_t before = pieces.size();
        if (r > 0 || closed) corners.push_back(pieces.size());
        std::span<const Vec2> run(runs.seq.data() + runs.cuts[r], runs.cuts[r + 1] - runs.cuts[r] + 1);
        met = fit_run(run, tol, k, EndBinding{}, false, nullptr, pieces, offset_by(progress, runs.cuts[r])) && met;
        shift_sources(pieces, before, runs.rotation + runs.cuts[r], n);
        counts.push_back(pieces.size() - before);
    }
    return met;
}

// The C2 spline of p (C1: with uniform knots; the G1 piece counts are the
// first guess of its spans), its corners where its tangent turns (the triple
// knots); C1 output drops the spline's control points and knots.
bool spline_fit(const std::vector<Vec2>& p, bool closed, const std::vector<std::size_t>& corners, const Runs& runs,
                const std::vector<std::size_t>& run_counts, std::size_t g1_pieces, double tol, FitContinuity k,
                FitData& out, const Reached& progress) {
    const bool uniform = k == FitContinuity::c1;
    bool ok = corners.empty() ? fit_c2(p, closed, tol, std::max<std::size_t>(1, g1_pieces), uniform, out, progress)
                              : fit_c2_runs(runs, tol, run_counts, uniform, out, progress);
    if (!ok) return false;
    if (!corners.empty())  // indices of runs.seq → of p
        for (auto& src : out.sources) src.first = (src.first + runs.rotation) % p.size();
    if (out.sources.size() != out.segments.size()) out.sources.clear();  // (never seen) measured globally then
    out.closed = closed;
    out.corners.clear();
    for (std::size_t i = closed ? 0 : 1; i < out.segments.size(); ++i) {
        const CubicBezier& a = out.segments[(i + out.segments.size() - 1) % out.segments.size()];
        Vec2 ta = unit(a.p3 - a.p2, {1, 0}), tb = unit(out.segments[i].p1 - out.segments[i].p0, {1, 0});
        if (dot(ta, tb) < 1 - 1e-9) out.corners.push_back(i);
    }
    if (uniform) out.control.clear(), out.knots.clear();
    return true;
}

}  // namespace

MaybeDiagnostic check_fit_input(std::span<const Vec2> points, const FitDataOptions& options) {
    if (!(options.tolerance > 0) || !std::isfinite(options.tolerance))
        return Diagnostic{"the tolerance must be a positive finite number", "tolerance", -1};
    for (std::size_t i = 0; i < points.size(); ++i)
        if (!is_finite(points[i])) return Diagnostic{"not a finite point", "point", static_cast<std::ptrdiff_t>(i)};
    if (points.empty()) return Diagnostic{"no points to fit", "", -1};
    return std::nullopt;
}

// C1 is met by the C2 spline with uniform knots (its pieces are C2, hence C1)
// and, where that fails, by the greedy reach with mirrored handles (often
// stuck: a handle fitted for one piece can be too long for the next).
FitData fit_points(std::span<const Vec2> input, const FitDataOptions& options, const ProgressFn& progress) {
    FitData out;
    const int k = unit_shift(input);
    // Unit-size points: a tolerance far beyond their size lets anything pass
    // (capped so that its square stays finite for subnormal inputs).
    const double tol = std::min(std::ldexp(options.tolerance, k), 1e100);
    bool closed = options.closed;
    std::vector<std::size_t> index;
    const std::vector<Vec2> p = prepare(input, k, closed, index);
    out.closed = closed;
    if (p.size() == 1) {
        out.segments.push_back({p[0], p[0], p[0], p[0]});
        out.sources.push_back({0, input.size()});
        scale_all(out, -k);
        if (progress) progress(1, 1);
        return out;
    }
    // Progress in points reached: the G1 reach, then (c1, c2) the spline's rounds or the C1 reach.
    const std::size_t n = p.size(), total = options.continuity == FitContinuity::g1 ? n : 2 * n;
    Reached first_pass, second_pass;
    if (progress) {
        first_pass = [&](std::size_t done) { progress(std::min(done, n), total); };
        second_pass = [&](std::size_t done) { progress(n + std::min(done, n), total); };
    }
    const std::vector<std::size_t> corners = find_corners(p, closed, tol, options.corner_degrees);
    const bool loop = closed && corners.empty();
    std::vector<FittedPiece> pieces;
    std::vector<std::size_t> run_counts;
    Runs runs;
    if (!loop) runs = split_at_corners(p, corners, closed);
    bool met = loop ? greedy_loop(p, tol, FitContinuity::g1, pieces, first_pass)
                    : greedy_runs(runs, closed, tol, FitContinuity::g1, pieces, out.corners, run_counts, first_pass);
    if (loop) run_counts.push_back(pieces.size());
    if (options.continuity != FitContinuity::g1) {
        if (spline_fit(p, closed, corners, runs, run_counts, pieces.size(), tol, options.continuity, out, second_pass)) {
            sources_to_input(out.sources, index, input.size(), closed);
            scale_all(out, -k);
            if (progress) progress(total, total);
            return out;
        }
        out = FitData{};
        out.closed = closed;
        if (options.continuity == FitContinuity::c2) {
            out.met = false;  // G1 pieces instead, reported as not met
        } else {
            pieces.clear();
            std::vector<std::size_t> counts;
            met = loop ? greedy_loop(p, tol, FitContinuity::c1, pieces, second_pass)
                       : greedy_runs(runs, closed, tol, FitContinuity::c1, pieces, out.corners, counts, second_pass);
        }
    }
    for (const auto& pc : pieces) {
        out.segments.push_back(pc.c);
        out.sources.push_back({pc.from.first, pc.from.count});
        out.max_error = std::max(out.max_error, pc.error);
    }
    sources_to_input(out.sources, index, input.size(), closed);
    out.met = out.met && met;
    scale_all(out, -k);
    if (progress) progress(total, total);
    return out;
}

FitError measure_fit(std::span<const CubicBezier> curve, std::span<const Vec2> points, bool closed) {
    FitError e;
    if (curve.empty() || points.empty()) return e;
    e.points_to_curve = points_to_curves(points, curve);
    std::vector<CubicBezier> poly;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) poly.push_back(CubicBezier::line(points[i], points[i + 1]));
    if (closed && points.size() > 2) poly.push_back(CubicBezier::line(points.back(), points.front()));
    if (poly.empty()) poly.push_back(CubicBezier::line(points[0], points[0]));
    e.curve_to_polyline = directed_distance(curve, poly).distance;
    return e;
}

}  // namespace splice
