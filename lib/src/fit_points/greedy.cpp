// The G1 / C1 greedy reach of fit_points (fit_points.hpp's steps 2 and 3):
// from each breakpoint the farthest point one cubic reaches, by doubling and
// bisection, the next piece bound to the last one's end tangent or handle.
#include <splice/distance.hpp>

#include "../numeric.hpp"
#include "internal.hpp"

namespace splice::detail {
namespace {

// The end binding that makes the seam smooth with the first piece c.
EndBinding seam_end(const CubicBezier& c, FitContinuity k) {
    if (k == FitContinuity::c1) return {EndBinding::fixed, c.p0 - (c.p1 - c.p0)};
    Vec2 t = c.p1 - c.p0;
    if (length(t) == 0) t = c.p2 - c.p0;
    if (length(t) == 0) t = c.p3 - c.p0;
    return {EndBinding::direction, -1.0 * unit(t, {1, 0})};
}

}  // namespace

// The start binding for the piece after c.
EndBinding next_start(const CubicBezier& c, FitContinuity k) {
    if (k == FitContinuity::c1) return {EndBinding::fixed, c.p3 + (c.p3 - c.p2)};
    Vec2 t = c.p3 - c.p2;
    if (length(t) == 0) t = c.p3 - c.p1;
    if (length(t) == 0) t = c.p3 - c.p0;
    return {EndBinding::direction, unit(t, {1, 0})};
}

// The greedy reach (internal.hpp): doubling until the first miss after a
// fit, then bisection between the reach and the miss.
bool fit_run(std::span<const Vec2> q, double tol, FitContinuity k, EndBinding start, bool seam,
             const CubicBezier* seam_with, std::vector<FittedPiece>& out, const Reached& progress) {
    const std::size_t last = q.size() - 1;
    const std::size_t first = out.size();
    std::size_t s = 0, prev_s = 0;
    EndBinding prev_start{};
    bool met = true;
    while (s < last) {
        auto end_for = [&](std::size_t e) {
            if (e != last || !seam) return EndBinding{};
            if (seam_with) return seam_end(*seam_with, k);
            return out.size() > first ? seam_end(out[first].c, k) : EndBinding{};
        };
        auto attempt = [&](std::size_t e) { return fit_one_cubic(q.subspan(s, e - s + 1), start, end_for(e), tol); };
        std::optional<FittedPiece> good;
        std::size_t lo = s, hi = 0, step = 1;
        // Doubling: the first miss after a fit bounds the reach. Before any
        // fit the doubling goes on: with a C1 handle fixed at the start a
        // short piece can miss where a longer one fits.
        for (;;) {
            std::size_t e = std::min(s + step, last);
            auto p = attempt(e);
            if (!p && good) {
                hi = e;
                break;
            }
            if (p) good = p, lo = e;
            if (e == last) break;
            step *= 2;
        }
        if (!good && k == FitContinuity::c1 && out.size() > first) {
            // C1: the previous piece's handle may be too long for what follows:
            // refit it with a shorter end handle (same tangent), then retry.
            FittedPiece prev = out.back();
            bool retried = false;
            Vec2 handle = prev.c.p3 - prev.c.p2;
            for (int j = 1; j <= 10; ++j) {
                handle = 0.5 * handle;
                EndBinding bound{EndBinding::fixed, prev.c.p3 - handle};
                auto refit = fit_one_cubic(q.subspan(prev_s, s - prev_s + 1), prev_start, bound, tol);
                if (!refit) continue;
                EndBinding trial = next_start(refit->c, k);
                if (fit_one_cubic(q.subspan(s, 2), trial, end_for(s + 1), tol)) {
                    refit->from = out.back().from;
                    out.back() = *refit;
                    start = trial;
                    retried = true;
                    break;
                }
            }
            if (retried) continue;  // the reach from s again, now that the next point fits
        }
        if (!good) {
            // Not even the next point: bind nothing at the start (a corner) as a last resort.
            met = false;
            good = fit_one_cubic(q.subspan(s, 2), EndBinding{}, end_for(s + 1), tol);
            if (!good) good = FittedPiece{CubicBezier::line(q[s], q[s + 1]), distance(q[s], q[s + 1]), {}};
            lo = s + 1;
        } else {
            // Bisection between the reach and the miss.
            while (hi > lo + 1) {
                std::size_t mid = lo + (hi - lo) / 2;
                if (auto p = attempt(mid)) good = p, lo = mid;
                else hi = mid;
            }
        }
        good->from = {s, lo - s + 1};
        out.push_back(*good);
        if (progress) progress(lo);
        prev_s = s, prev_start = start;
        start = next_start(good->c, k);
        s = lo;
    }
    return met;
}

}  // namespace splice::detail
