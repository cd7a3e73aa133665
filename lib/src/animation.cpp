// Animation curves θ(t) as web easing: exact key splines by splitting, and
// the fewest linear() stops the greedy walk finds within a tolerance.
#include <splice/animation.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "format_short.hpp"
#include "numeric.hpp"

namespace splice {
namespace {

CubicBezier reversed(const CubicBezier& c) { return {c.p3, c.p2, c.p1, c.p0}; }

// The value range of the chain's control points (the scale of "flat").
double value_scale(std::span<const CubicBezier> chain) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, big = 0;
    for (const CubicBezier& c : chain)
        for (Vec2 p : {c.p0, c.p1, c.p2, c.p3}) {
            lo = std::min(lo, p.y), hi = std::max(hi, p.y);
            big = std::max(big, std::fabs(p.y));
        }
    return std::max(hi - lo, big);
}

// Inside [0, 1] up to rounding (1e-9), then clamped there.
bool in_unit(double& v) {
    if (!(v >= -1e-9 && v <= 1 + 1e-9)) return false;
    v = std::clamp(v, 0.0, 1.0);
    return true;
}

struct KeyBuilder {
    SplineBox box;
    double flat;  // |v1 − v0| at or below this is a flat piece
    SplineKeys out;
    std::string problem;

    void straight(const CubicBezier& c) {
        out.splines.push_back({0, 0, 1, 1});
        out.keys.push_back(c.p3);
    }

    bool piece(const CubicBezier& c, int depth) {
        const double dt = c.p3.x - c.p0.x, dv = c.p3.y - c.p0.y;
        // A piece of no duration is a jump; one whose θ does not move (it is
        // monotone in θ, split at the extrema) is constant whatever the timing.
        if (!(dt > 0) || std::fabs(dv) <= flat) {
            straight(c);
            return true;
        }
        KeySpline s{(c.p1.x - c.p0.x) / dt, (c.p1.y - c.p0.y) / dv, (c.p2.x - c.p0.x) / dt, (c.p2.y - c.p0.y) / dv};
        bool fits = in_unit(s.x1) && in_unit(s.x2);
        if (fits && box == SplineBox::unit_square) fits = in_unit(s.y1) && in_unit(s.y2);
        if (fits && std::isfinite(s.y1) && std::isfinite(s.y2)) {
            out.splines.push_back(s);
            out.keys.push_back(c.p3);
            return true;
        }
        if (depth >= 48) {
            problem = "the piece from t = " + detail::format_short(c.p0.x) + " to " + detail::format_short(c.p3.x) +
                      " keeps its controls outside the key spline's box after 48 halvings";
            return false;
        }
        auto [a, b] = c.split(0.5);
        return piece(a, depth + 1) && piece(b, depth + 1);
    }
};

// The u in [0, 1] where x(u) = t on a cubic whose x does not decrease.
double u_at(const CubicBezier& c, double t) {
    if (!(c.p3.x > c.p0.x)) return 0;
    if (t <= c.p0.x) return 0;
    if (t >= c.p3.x) return 1;
    double lo = 0, hi = 1;
    for (int i = 0; i < 64 && hi - lo > 4 * std::numeric_limits<double>::epsilon(); ++i) {
        double mid = 0.5 * (lo + hi);
        (c.eval(mid).x < t ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// The first segment whose end reaches t (ends are non-decreasing in x).
std::size_t segment_at(std::span<const CubicBezier> chain, double t) {
    std::size_t lo = 0, hi = chain.size() - 1;
    while (lo < hi) {
        std::size_t mid = (lo + hi) / 2;
        if (chain[mid].p3.x >= t) hi = mid; else lo = mid + 1;
    }
    return lo;
}

constexpr int kSamples = 48;

}  // namespace

std::vector<CubicBezier> forwards_in_time(std::span<const CubicBezier> chain) {
    std::vector<CubicBezier> out(chain.begin(), chain.end());
    if (!out.empty() && out.back().p3.x < out.front().p0.x) {
        std::reverse(out.begin(), out.end());
        for (CubicBezier& c : out) c = reversed(c);
    }
    return out;
}

SplineKeysResult spline_keys(std::span<const CubicBezier> given, SplineBox box) {
    std::vector<CubicBezier> chain = forwards_in_time(given);
    SplineKeysResult r;
    if (chain.empty()) {
        r.problem = "no segments";
        return r;
    }
    KeyBuilder b{box, 1e-12 * value_scale(chain), {}, {}};
    b.out.keys.push_back(chain.front().p0);
    for (std::size_t k = 0; k < chain.size(); ++k) {
        const CubicBezier& c = chain[k];
        // Split at the extrema of θ: y'(u)/3 = (d0 − 2d1 + d2)u² + 2(d1 − d0)u + d0.
        double d0 = c.p1.y - c.p0.y, d1 = c.p2.y - c.p1.y, d2 = c.p3.y - c.p2.y;
        double roots[2];
        // Needed for a key spline (θ must stay between its ends) and for a
        // segment whose ends are level (no box to normalise θ into); a time-box
        // easing may overshoot its ends.
        bool level = std::fabs(c.p3.y - c.p0.y) <= b.flat;
        int n = box == SplineBox::unit_square || level
                    ? detail::quadratic_roots(d0 - 2 * d1 + d2, 2 * (d1 - d0), d0, 1e-9, 1 - 1e-9, roots)
                    : 0;
        CubicBezier rest = c;
        double done = 0;
        bool ok = true;
        for (int i = 0; i < n && ok; ++i) {
            auto [head, tail] = rest.split((roots[i] - done) / (1 - done));
            ok = b.piece(head, 0);
            rest = tail, done = roots[i];
        }
        if (!ok || !b.piece(rest, 0)) {
            r.problem = "segment " + std::to_string(k + 1) + ": " + b.problem;
            return r;
        }
    }
    r.keys = std::move(b.out);
    return r;
}

ChordError chord_error(std::span<const CubicBezier> chain, LinearStop a, LinearStop b) {
    ChordError worst;
    worst.t = a.t;
    if (chain.empty() || !(b.t >= a.t)) return worst;
    const double dt = b.t - a.t;
    auto line = [&](double t) { return dt > 0 ? a.value + (b.value - a.value) * ((t - a.t) / dt) : a.value; };
    for (std::size_t k = segment_at(chain, a.t); k < chain.size() && chain[k].p0.x <= b.t; ++k) {
        const CubicBezier& c = chain[k];
        double u0 = u_at(c, a.t), u1 = u_at(c, b.t);
        // A segment of no duration at a.t or b.t (a jump) counts whole.
        if (!(c.p3.x > c.p0.x)) u0 = 0, u1 = 1;
        auto err = [&](double u) {
            Vec2 p = c.eval(u);
            return std::fabs(p.y - line(std::clamp(p.x, a.t, b.t)));
        };
        int best = 0;
        double best_e = -1, us[kSamples + 1];
        for (int i = 0; i <= kSamples; ++i) {
            us[i] = u0 + (u1 - u0) * i / kSamples;
            double e = err(us[i]);
            if (e > best_e) best_e = e, best = i;
        }
        // Golden section between the neighbours of the worst sample.
        double lo = us[std::max(best - 1, 0)], hi = us[std::min(best + 1, kSamples)];
        const double g = 0.6180339887498949;
        double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), e1 = err(x1), e2 = err(x2);
        for (int i = 0; i < 40; ++i) {
            if (e1 > e2) hi = x2, x2 = x1, e2 = e1, x1 = hi - g * (hi - lo), e1 = err(x1);
            else lo = x1, x1 = x2, e1 = e2, x2 = lo + g * (hi - lo), e2 = err(x2);
        }
        for (double cand : {us[best], x1, x2}) {
            double e = err(cand);
            if (e > worst.error) worst.error = e, worst.t = c.eval(cand).x;
        }
    }
    return worst;
}

LinearStops linear_stops(std::span<const CubicBezier> given, double tolerance) {
    std::vector<CubicBezier> chain = forwards_in_time(given);
    LinearStops r;
    if (chain.empty()) return r;
    auto at = [&](std::size_t k, double u) {
        Vec2 p = chain[k].eval(u);
        if (u == 1) p = chain[k].p3;
        return LinearStop{p.x, p.y};
    };
    auto fits = [&](LinearStop a, LinearStop b) { return chord_error(chain, a, b).error <= tolerance; };
    const std::size_t n = chain.size();
    LinearStop cur = at(0, 0);
    std::size_t k = 0;  // the segment cur lies in
    double cu = 0;
    r.stops.push_back(cur);
    while (true) {
        // The farthest segment end the chord from cur reaches: doubling, then halving.
        std::size_t good = n, step = 1, probe = k;  // good: the last end that fits (n: none)
        while (probe < n && fits(cur, at(probe, 1))) {
            good = probe;
            probe = k + step, step *= 2;
        }
        std::size_t bad = std::min(probe, n);  // the first end known not to fit (or n)
        if (good != n) {
            std::size_t lo = good, hi = bad;  // lo fits; hi does not (or is n)
            while (hi - lo > 1) {
                std::size_t mid = lo + (hi - lo) / 2;
                (fits(cur, at(mid, 1)) ? lo : hi) = mid;
            }
            good = lo, bad = hi;
        }
        if (good == n - 1) {
            r.stops.push_back(at(n - 1, 1));
            break;
        }
        // Within segment `bad` (or k's own, when not even its end fits), the
        // farthest u that fits.
        std::size_t s = good == n ? k : good + 1;
        double lo = s == k ? cu : 0, hi = 1;
        for (int i = 0; i < 50; ++i) {
            double mid = 0.5 * (lo + hi);
            (fits(cur, at(s, mid)) ? lo : hi) = mid;
        }
        if (s == k && !(lo > cu)) {
            // No progress: the tolerance is below what doubles resolve here.
            lo = std::min(1.0, cu + std::max(1e-9, 1e-3 * (1 - cu)));
        }
        // Just past a corner of θ (segment s's start): stop at the corner itself.
        auto corner = [&] {
            Vec2 a = chain[s - 1].derivative(1), b = chain[s].derivative(0);
            double la = std::hypot(a.x, a.y), lb = std::hypot(b.x, b.y);
            return la > 0 && lb > 0 && (std::fabs(a.x * b.y - a.y * b.x) > 1e-3 * la * lb || a.x * b.x + a.y * b.y < 0);
        };
        if (s != k && (lo == 0 || (lo < 0.01 && corner()))) {
            // The chord fits only to segment s's start, or just past a corner there: stop at the start.
            cur = at(good, 1), k = s, cu = 0;
        } else {
            cur = at(s, lo), k = s, cu = lo;
        }
        r.stops.push_back(cur);
        if (k == n - 1 && cu >= 1) break;
    }
    for (std::size_t i = 0; i + 1 < r.stops.size(); ++i) {
        ChordError e = chord_error(chain, r.stops[i], r.stops[i + 1]);
        if (e.error > r.max_error) r.max_error = e.error, r.at_t = e.t;
    }
    return r;
}

}  // namespace splice
