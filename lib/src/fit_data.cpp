#include <splice/fit_data.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include <splice/basis.hpp>
#include <splice/distance.hpp>

namespace splice {

namespace {

// ---- the polyline ------------------------------------------------------------

// Cumulative chord lengths s[0] = 0 … s[n-1]; closed: s[n] = the whole loop.
std::vector<double> arc_lengths(std::span<const Vec2> p, bool closed) {
    std::vector<double> s(p.size() + (closed ? 1 : 0), 0.0);
    for (std::size_t i = 1; i < s.size(); ++i) s[i] = s[i - 1] + distance(p[i - 1], p[i % p.size()]);
    return s;
}

// The point at arc length t (wrapped when closed, clamped when open).
Vec2 point_at(std::span<const Vec2> p, const std::vector<double>& s, bool closed, double t) {
    double total = s.back();
    if (closed && total > 0) t -= std::floor(t / total) * total;
    t = std::clamp(t, 0.0, total);
    std::size_t j = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), t) - s.begin());
    if (j == 0) return p[0];
    if (j >= s.size()) return closed ? p[0] : p.back();
    double len = s[j] - s[j - 1];
    double f = len > 0 ? (t - s[j - 1]) / len : 0.0;
    return lerp(p[j - 1], p[j % p.size()], f);
}

// Corners: the turn between the chords over `window` before and after each
// point, and again over twice that (at least three samples each way); kept
// where both are above the threshold and the first is the largest within the
// window. A true corner turns as much at either scale; a point the noise
// displaced by e turns about 2·atan(e/w) over a window w, much less over the
// wider one (so noise of a quarter of the tolerance makes no corner).
std::vector<std::size_t> find_corners(std::span<const Vec2> p, bool closed, double window, double degrees) {
    std::vector<std::size_t> out;
    if (p.size() < 3 || degrees >= 180) return out;
    auto s = arc_lengths(p, closed);
    const double limit = degrees * std::numbers::pi / 180;
    auto turn_at = [&](std::size_t i, double w) {
        Vec2 a = point_at(p, s, closed, s[i] - w), b = point_at(p, s, closed, s[i] + w);
        Vec2 din = p[i] - a, dout = b - p[i];
        if (length(din) == 0 || length(dout) == 0) return 0.0;
        return std::fabs(std::atan2(cross(din, dout), dot(din, dout)));
    };
    std::vector<double> turn(p.size(), 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!closed && (i == 0 || i + 1 == p.size())) continue;
        turn[i] = turn_at(i, window);
        if (!(turn[i] > limit)) continue;
        // The second scale spans three samples each way where they are sparser than the window.
        std::size_t prev = i > 0 ? i - 1 : p.size() - 1, next = i + 1 < p.size() ? i + 1 : 0;
        double gaps = (closed || (i > 0 && i + 1 < p.size())) ? length(p[i] - p[prev]) + length(p[next] - p[i]) : 0;
        if (!(turn_at(i, std::max(2 * window, 1.5 * gaps)) > limit)) turn[i] = 0;  // noise, not a corner
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!(turn[i] > limit)) continue;
        bool largest = true;
        // Neighbours within the window (both ways, wrapping when closed).
        for (int dir : {-1, 1}) {
            for (std::size_t k = 1; k < p.size() && largest; ++k) {
                std::ptrdiff_t j = static_cast<std::ptrdiff_t>(i) + dir * static_cast<std::ptrdiff_t>(k);
                if (!closed && (j < 0 || j >= static_cast<std::ptrdiff_t>(p.size()))) break;
                std::size_t jj = static_cast<std::size_t>((j % static_cast<std::ptrdiff_t>(p.size()) +
                                                           static_cast<std::ptrdiff_t>(p.size())) %
                                                          static_cast<std::ptrdiff_t>(p.size()));
                double gap = std::fabs(s[jj] - s[i]);
                if (closed) gap = std::min(gap, s.back() - gap);
                if (gap > window) break;
                if (turn[jj] > turn[i] || (turn[jj] == turn[i] && jj < i)) largest = false;
            }
        }
        if (largest) out.push_back(i);
    }
    return out;
}

// ---- one cubic through points -------------------------------------------------

// How a piece's end handle is bound: free (solved for), a direction (its
// length solved for), or fixed whole.
struct End {
    enum Kind { free, direction, fixed } kind = free;
    Vec2 v;  // direction: unit vector into the piece; fixed: the control point
};

// Squared distance from x to the segment [a, b]; plain arithmetic (coordinates
// are scaled to unit size, so nothing overflows; distance_to_segment's
// scaling costs more than the rest of the fit).
double segment_distance2(Vec2 x, Vec2 a, Vec2 b) {
    Vec2 d = b - a, r = x - a;
    double dd = dot(d, d), t = dd > 0 ? std::clamp(dot(r, d) / dd, 0.0, 1.0) : 0.0;
    Vec2 e = r - t * d;
    return dot(e, e);
}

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
        if (best > 0.25 * tol2) scan(j > 64 ? j - 64 : 0, std::min(last, j + 63), best);
        return std::sqrt(best);
    };
    auto within_edge = [&](const CubicBezier& piece, std::size_t e) {
        if (last == 0) return false;
        for (std::size_t k = e > 0 ? e - 1 : 0; k <= std::min(last - 1, e + 1); ++k) {
            if (segment_distance2(piece.p0, q[k], q[k + 1]) <= tol2 && segment_distance2(piece.p1, q[k], q[k + 1]) <= tol2 &&
                segment_distance2(piece.p2, q[k], q[k + 1]) <= tol2 && segment_distance2(piece.p3, q[k], q[k + 1]) <= tol2)
                return true;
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

// Bernstein weights of the cubic at u.
struct Weights {
    double b0, b1, b2, b3;
};
Weights bernstein(double u) {
    double s = 1 - u;
    return {s * s * s, 3 * u * s * s, 3 * u * u * s, u * u * u};
}

// Solves the small symmetric system a·z = r (n ≤ 4) by Gaussian elimination
// with partial pivoting; false when singular.
bool solve_small(double a[4][4], double r[4], int n) {
    for (int c = 0; c < n; ++c) {
        int piv = c;
        for (int i = c + 1; i < n; ++i)
            if (std::fabs(a[i][c]) > std::fabs(a[piv][c])) piv = i;
        if (!(std::fabs(a[piv][c]) > 1e-300)) return false;
        if (piv != c) {
            for (int k = 0; k < n; ++k) std::swap(a[c][k], a[piv][k]);
            std::swap(r[c], r[piv]);
        }
        for (int i = c + 1; i < n; ++i) {
            double f = a[i][c] / a[c][c];
            for (int k = c; k < n; ++k) a[i][k] -= f * a[c][k];
            r[i] -= f * r[c];
        }
    }
    for (int c = n - 1; c >= 0; --c) {
        double v = r[c];
        for (int k = c + 1; k < n; ++k) v -= a[c][k] * r[k];
        r[c] = v / a[c][c];
    }
    return std::isfinite(r[0]) && (n < 2 || std::isfinite(r[1])) && (n < 3 || std::isfinite(r[2])) &&
           (n < 4 || std::isfinite(r[3]));
}

// Least squares for the unbound control values of the cubic from q[0] to
// q.back() through q at parameters u. A small pull towards the chord's
// thirds keeps the system regular when there are few points.
CubicBezier least_squares(std::span<const Vec2> q, std::span<const double> u, const End& s, const End& e) {
    const Vec2 p0 = q.front(), p3 = q.back();
    const double chord = distance(p0, p3);
    const Vec2 dir = chord > 0 ? (p3 - p0) / chord : Vec2{1, 0};
    // Default controls (the pull's target) and the unknowns' generators.
    Vec2 d1 = s.kind == End::fixed ? s.v : p0 + (chord / 3) * (s.kind == End::direction ? s.v : dir);
    Vec2 d2 = e.kind == End::fixed ? e.v : p3 + (chord / 3) * (e.kind == End::direction ? e.v : -1.0 * dir);
    // Unknown k: control 1 or 2 moves by z_k · g_k.
    struct Unknown {
        int control;
        Vec2 g;
    };
    Unknown unk[4];
    int n = 0;
    if (s.kind == End::free) unk[n++] = {1, {1, 0}}, unk[n++] = {1, {0, 1}};
    if (s.kind == End::direction) unk[n++] = {1, s.v};
    if (e.kind == End::free) unk[n++] = {2, {1, 0}}, unk[n++] = {2, {0, 1}};
    if (e.kind == End::direction) unk[n++] = {2, e.v};
    CubicBezier c{p0, d1, d2, p3};
    if (n == 0) return c;
    double a[4][4] = {}, r[4] = {};
    for (std::size_t i = 1; i + 1 < q.size(); ++i) {
        Weights w = bernstein(u[i]);
        Vec2 base = w.b0 * p0 + w.b1 * d1 + w.b2 * d2 + w.b3 * p3;
        Vec2 res = q[i] - base;
        Vec2 g[4];
        for (int k = 0; k < n; ++k) g[k] = (unk[k].control == 1 ? w.b1 : w.b2) * unk[k].g;
        for (int k = 0; k < n; ++k) {
            r[k] += dot(g[k], res);
            for (int l = 0; l < n; ++l) a[k][l] += dot(g[k], g[l]);
        }
    }
    const double pull = 1e-6 * static_cast<double>(q.size());
    for (int k = 0; k < n; ++k) a[k][k] += pull;
    if (!solve_small(a, r, n)) return c;
    for (int k = 0; k < n; ++k) (unk[k].control == 1 ? c.p1 : c.p2) += r[k] * unk[k].g;
    // A direction handle solved backwards (or vanishing) would break the
    // tangent: Schneider's fallback, a third of the chord.
    auto fix = [&](const End& end, Vec2& ctrl, Vec2 at) {
        if (end.kind != End::direction) return;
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

struct Piece {
    CubicBezier c;
    double error = 0;  // the measured worst distance (both sides)
};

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

// One cubic through q (q.front() and q.back() are its ends), or nothing.
std::optional<Piece> fit_piece(std::span<const Vec2> q, const End& s, const End& e, double tol) {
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
        if (best_err <= 4 * tol && certify(best_c, q, best_u, tol, worst)) return Piece{best_c, worst};
        if (n > 4) return std::nullopt;
    }
    // Few points (or least squares missed): handles along the bound
    // directions, shorter and shorter; the piece tends to its chord.
    Vec2 dir = chord > 0 ? (q.back() - q.front()) / chord : Vec2{1, 0};
    double len = total > 0 ? total / 3 : chord / 3;
    for (int j = 0; j < 40; ++j, len *= 0.5) {
        CubicBezier c{q.front(), q.front() + len * (s.kind == End::free ? dir : s.v),
                      q.back() - len * (e.kind == End::free ? dir : -1.0 * e.v), q.back()};
        if (s.kind == End::fixed) c.p1 = s.v;
        if (e.kind == End::fixed) c.p2 = e.v;
        if (s.kind == End::free && e.kind == End::free) c = CubicBezier::line(q.front(), q.back());
        for (std::size_t i = 1; i + 1 < n; ++i) u[i] = nearest_point(c, q[i]).u;
        if (certify(c, q, u, tol, worst)) return Piece{c, worst};
        if (s.kind == End::free && e.kind == End::free) break;
        if (s.kind != End::direction && e.kind != End::direction) break;  // nothing to shorten
    }
    return std::nullopt;
}

// ---- G1 / C1: greedy reach ----------------------------------------------------

Vec2 unit(Vec2 v) {
    double l = length(v);
    return l > 0 ? v / l : Vec2{1, 0};
}

// The start binding for the piece after c.
End next_start(const CubicBezier& c, FitContinuity k) {
    if (k == FitContinuity::c1) return {End::fixed, c.p3 + (c.p3 - c.p2)};
    Vec2 t = c.p3 - c.p2;
    if (length(t) == 0) t = c.p3 - c.p1;
    if (length(t) == 0) t = c.p3 - c.p0;
    return {End::direction, unit(t)};
}
// The end binding that makes the seam smooth with the first piece c.
End seam_end(const CubicBezier& c, FitContinuity k) {
    if (k == FitContinuity::c1) return {End::fixed, c.p0 - (c.p1 - c.p0)};
    Vec2 t = c.p1 - c.p0;
    if (length(t) == 0) t = c.p2 - c.p0;
    if (length(t) == 0) t = c.p3 - c.p0;
    return {End::direction, -1.0 * unit(t)};
}

// Fits q (one run between corners, or a whole smooth loop) by greedy reach,
// starting with the binding `start`; appends to out. With `seam` the last
// piece ends bound to *seam (G1: its start tangent; C1: its handle), or to
// the run's own first piece when seam is null. False when a piece could not
// be fitted within the tolerance (it is then bound to nothing at its start).
bool fit_run(std::span<const Vec2> q, double tol, FitContinuity k, End start, bool seam, const CubicBezier* seam_with,
             std::vector<Piece>& out) {
    const std::size_t last = q.size() - 1;
    const std::size_t first = out.size();
    std::size_t s = 0, prev_s = 0;
    End prev_start{};
    bool met = true;
    while (s < last) {
        auto end_for = [&](std::size_t e) {
            if (e != last || !seam) return End{};
            if (seam_with) return seam_end(*seam_with, k);
            return out.size() > first ? seam_end(out[first].c, k) : End{};
        };
        auto attempt = [&](std::size_t e) { return fit_piece(q.subspan(s, e - s + 1), start, end_for(e), tol); };
        std::optional<Piece> good;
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
            Piece prev = out.back();
            bool retried = false;
            Vec2 handle = prev.c.p3 - prev.c.p2;
            for (int j = 1; j <= 10; ++j) {
                handle = 0.5 * handle;
                End bound{End::fixed, prev.c.p3 - handle};
                auto refit = fit_piece(q.subspan(prev_s, s - prev_s + 1), prev_start, bound, tol);
                if (!refit) continue;
                End trial = next_start(refit->c, k);
                if (fit_piece(q.subspan(s, 2), trial, end_for(s + 1), tol)) {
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
            good = fit_piece(q.subspan(s, 2), End{}, end_for(s + 1), tol);
            if (!good) good = Piece{CubicBezier::line(q[s], q[s + 1]), distance(q[s], q[s + 1])};
            lo = s + 1;
        } else {
            // Bisection between the reach and the miss.
            while (hi > lo + 1) {
                std::size_t mid = lo + (hi - lo) / 2;
                if (auto p = attempt(mid)) good = p, lo = mid;
                else hi = mid;
            }
        }
        out.push_back(*good);
        prev_s = s, prev_start = start;
        start = next_start(good->c, k);
        s = lo;
    }
    return met;
}

// Exact power of two bringing the largest coordinate near 1.
double unit_scale(std::span<const Vec2> p) {
    double m = 0;
    for (Vec2 v : p) m = std::max({m, std::fabs(v.x), std::fabs(v.y)});
    if (!(m > 0)) return 1;
    int e = 0;
    std::frexp(m, &e);
    return std::ldexp(1.0, -e);
}

// ---- C2: cubic B-spline least squares -----------------------------------------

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

struct Spline {
    std::vector<Vec2> control;
    std::vector<double> knots;  // clamped; empty: uniform periodic
};

// Dense symmetric solve (normal equations are small: one unknown per control point).
bool solve_dense(std::vector<double>& a, std::vector<Vec2>& rhs, std::size_t n) {
    for (std::size_t c = 0; c < n; ++c) {
        std::size_t piv = c;
        for (std::size_t i = c + 1; i < n; ++i)
            if (std::fabs(a[i * n + c]) > std::fabs(a[piv * n + c])) piv = i;
        if (!(std::fabs(a[piv * n + c]) > 1e-300)) return false;
        if (piv != c) {
            for (std::size_t k = 0; k < n; ++k) std::swap(a[c * n + k], a[piv * n + k]);
            std::swap(rhs[c], rhs[piv]);
        }
        for (std::size_t i = c + 1; i < n; ++i) {
            double f = a[i * n + c] / a[c * n + c];
            if (f == 0) continue;
            for (std::size_t k = c; k < n; ++k) a[i * n + k] -= f * a[c * n + k];
            rhs[i] -= f * rhs[c];
        }
    }
    for (std::size_t c = n; c-- > 0;) {
        Vec2 v = rhs[c];
        for (std::size_t k = c + 1; k < n; ++k) v -= a[c * n + k] * rhs[k];
        rhs[c] = v / a[c * n + c];
    }
    return true;
}

// The spline's Bézier pieces through the bspline basis converter (what
// `convert` of the .pts form computes).
class Collect final : public SegmentSink {
public:
    std::vector<CubicBezier> out;
    void segment(const CubicBezier& c) override { out.push_back(c); }
};
std::vector<CubicBezier> spline_pieces(const Spline& sp, bool closed) {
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
                          Spline& sp, std::size_t n) {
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
                          Spline& sp, bool closed, std::size_t count) {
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
    if (!solve_dense(a, rhs, n)) return false;
    sp.control = rhs;
    return true;
}

// Fits p (open, or closed: the loop) by a C2 cubic B-spline; `start_spans` spans to begin with.
// `uniform`: knots evenly spaced (refined by adding spans everywhere), so that
// the pieces are C2 in each segment's own parameter too (what C1 output needs);
// otherwise knots are added only in the spans that miss (C2 in the spline's parameter).
bool fit_c2(std::span<const Vec2> p, bool closed, double tol, std::size_t start_spans, bool uniform, FitData& out) {
    const std::size_t n = p.size();
    auto s = arc_lengths(p, closed);
    const double total = s.back();
    if (!(total > 0)) return false;
    std::size_t spans = std::max<std::size_t>(start_spans, closed ? 3 : 1);
    // Domain: open [0, spans] with clamped knots (non-uniform once refined), closed [0, spans).
    std::vector<double> interior;  // open: the interior knots
    for (std::size_t i = 1; i < spans; ++i) interior.push_back(static_cast<double>(i) * total / static_cast<double>(spans));
    // The pieces' boundaries in the parameter t.
    auto piece_bounds = [&] {
        std::vector<double> b;
        if (closed) {
            for (std::size_t i = 0; i <= spans; ++i) b.push_back(static_cast<double>(i));
        } else {
            b.push_back(0);
            b.insert(b.end(), interior.begin(), interior.end());
            b.push_back(total);
        }
        return b;
    };
    for (int round = 0; round < 40; ++round) {
        Spline sp;
        std::size_t count;
        std::vector<double> t(n);
        if (closed) {
            count = spans;
            for (std::size_t i = 0; i < n; ++i) t[i] = s[i] / total * static_cast<double>(spans);
        } else {
            sp.knots.assign(4, 0.0);
            for (double k : interior) sp.knots.push_back(k);
            for (int i = 0; i < 4; ++i) sp.knots.push_back(total);
            count = sp.knots.size() - 4;
            for (std::size_t i = 0; i < n; ++i) t[i] = s[i];
        }
        std::vector<CubicBezier> pieces;
        for (int it = 0; it < 6; ++it) {
            if (!spline_least_squares(p, s, t, sp, closed, count)) return false;
            pieces = spline_pieces(sp, closed);
            if (pieces.empty()) return false;
            // Newton steps on each point's parameter, within its piece.
            const std::vector<double> bounds = piece_bounds();
            for (std::size_t i = closed ? 0 : 1; i + (closed ? 0 : 1) < n; ++i) {
                std::size_t j = static_cast<std::size_t>(std::upper_bound(bounds.begin(), bounds.end(), t[i]) - bounds.begin());
                j = std::clamp<std::size_t>(j, 1, pieces.size()) - 1;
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
        // Check every piece against its own points and part of the polyline.
        const std::vector<double> bounds = piece_bounds();
        std::vector<bool> bad(pieces.size(), false);
        double worst = 0;
        bool all = true;
        // The points of each piece (those whose t lies in it; a t on a boundary in both).
        std::vector<std::vector<std::size_t>> members(pieces.size());
        for (std::size_t i = 0; i < n; ++i) {
            std::size_t j = static_cast<std::size_t>(std::upper_bound(bounds.begin(), bounds.end(), t[i]) - bounds.begin());
            j = std::clamp<std::size_t>(j, 1, pieces.size()) - 1;
            members[j].push_back(i);
            if (j > 0 && t[i] == bounds[j]) members[j - 1].push_back(i);
        }
        for (std::size_t j = 0; j < pieces.size(); ++j) {
            const CubicBezier& c = pieces[j];
            double a = bounds[j], b = bounds[j + 1];
            std::vector<Vec2> q;
            std::vector<double> u;
            // The piece's points span a run of the polyline (from the lowest index to the highest).
            std::size_t lo = n, hi = 0;
            for (std::size_t i : members[j]) lo = std::min(lo, i), hi = std::max(hi, i);
            bool ok = true;
            double w = 0;
            for (std::size_t i : members[j]) {
                if (!ok) break;
                double d = distance(c.eval((t[i] - a) / (b - a)), p[i]);
                if (d > tol) d = std::min(d, nearest_point(c, p[i]).distance);
                if (d > tol) ok = false;
                w = std::max(w, d);
            }
            if (ok) {
                // The polyline around the piece: from the point before its first to the one after its last.
                std::size_t from, to;
                if (lo == n) {  // no point inside: the edge it spans
                    std::size_t k = static_cast<std::size_t>(
                        std::upper_bound(t.begin(), t.end(), 0.5 * (a + b)) - t.begin());
                    from = k == 0 ? 0 : k - 1, to = k;
                } else {
                    from = lo == 0 ? 0 : lo - 1, to = hi + 1;
                }
                for (std::size_t i = from; i <= to; ++i) {
                    if (i >= n && !(closed && i == n)) continue;
                    q.push_back(p[i % n]);
                    double ti = i < n ? t[i] : static_cast<double>(spans);
                    u.push_back(std::clamp((ti - a) / (b - a), 0.0, 1.0));
                }
                if (closed && from == 0 && lo == 0) {  // the piece after the seam also touches the last edge
                    q.insert(q.begin(), p[n - 1]);
                    u.insert(u.begin(), 0.0);
                }
                std::sort(u.begin(), u.end());
                if (q.size() < 2 || !curve_near_polyline(c, q, u, tol, w)) ok = false;
            }
            if (!ok) bad[j] = true, all = false;
            worst = std::max(worst, w);
        }
        if (all) {
            out.segments = pieces;
            out.control = sp.control;
            out.knots = sp.knots;
            out.max_error = worst;
            return true;
        }
        if (closed || uniform) {
            spans = spans + std::max<std::size_t>(1, spans / 4);
            if (spans > 16 * n + 8) return false;
            interior.clear();
            for (std::size_t i = 1; i < spans; ++i)
                interior.push_back(static_cast<double>(i) * total / static_cast<double>(spans));
        } else {
            std::vector<double> next;
            for (std::size_t j = 0; j < pieces.size(); ++j) {
                if (j > 0) next.push_back(bounds[j]);
                if (bad[j]) next.push_back(0.5 * (bounds[j] + bounds[j + 1]));
            }
            interior = next;
            if (interior.size() > 16 * n + 8) return false;
        }
    }
    return false;
}

void scale_all(FitData& f, double k) {
    for (auto& c : f.segments) c = {k * c.p0, k * c.p1, k * c.p2, k * c.p3};
    for (auto& v : f.control) v = k * v;
    for (auto& t : f.knots) t *= k;
    f.max_error *= k;
}

// The runs of p between corners, as index ranges of `seq` (a loop with
// corners is rotated to start at its first one and repeats it at the end).
struct Runs {
    std::vector<Vec2> seq;
    std::vector<std::size_t> cuts;
};
Runs split_at_corners(const std::vector<Vec2>& p, const std::vector<std::size_t>& corners, bool closed) {
    Runs r;
    if (closed) {
        std::size_t c0 = corners.front();
        for (std::size_t i = 0; i <= p.size(); ++i) r.seq.push_back(p[(c0 + i) % p.size()]);
        for (std::size_t c : corners) r.cuts.push_back((c + p.size() - c0) % p.size());
        r.cuts.push_back(p.size());
    } else {
        r.seq = p;
        r.cuts.push_back(0);
        for (std::size_t c : corners) r.cuts.push_back(c);
        r.cuts.push_back(p.size() - 1);
    }
    return r;
}

// C2 with corners: each run its own clamped spline, joined into one with a
// knot of multiplicity 3 at each corner (C0 there, C2 elsewhere).
bool fit_c2_runs(const Runs& r, double tol, const std::vector<std::size_t>& g1_counts, bool uniform, FitData& out) {
    std::vector<Vec2> control;
    std::vector<double> knots(4, 0.0);
    double offset = 0, worst = 0;
    for (std::size_t i = 0; i + 1 < r.cuts.size(); ++i) {
        std::span<const Vec2> run(r.seq.data() + r.cuts[i], r.cuts[i + 1] - r.cuts[i] + 1);
        FitData part;
        if (!fit_c2(run, false, tol, g1_counts[i], uniform, part)) return false;
        worst = std::max(worst, part.max_error);
        std::size_t from = control.empty() ? 0 : 1;  // the corner point is shared
        control.insert(control.end(), part.control.begin() + static_cast<std::ptrdiff_t>(from), part.control.end());
        double len = part.knots.back();
        for (std::size_t k = 4; k + 4 < part.knots.size(); ++k) knots.push_back(offset + part.knots[k]);
        offset += len;
        for (int k = 0; k < (i + 2 < r.cuts.size() ? 3 : 4); ++k) knots.push_back(offset);
    }
    Spline sp{control, knots};
    out.segments = spline_pieces(sp, false);
    if (out.segments.empty()) return false;
    out.control = control;
    out.knots = knots;
    out.max_error = worst;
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

FitData fit_points(std::span<const Vec2> input, const FitDataOptions& options) {
    FitData out;
    const double k = unit_scale(input);
    const double tol = options.tolerance * k;
    // Scaled, exact repeats dropped (also the last point repeating the first of a loop).
    std::vector<Vec2> p;
    for (Vec2 v : input) {
        Vec2 w = k * v;
        if (p.empty() || !(w == p.back())) p.push_back(w);
    }
    bool closed = options.closed;
    while (closed && p.size() > 1 && p.back() == p.front()) p.pop_back();
    if (p.size() < 3) closed = false;  // one point, or a there-and-back: an open curve
    out.closed = closed;
    if (p.size() == 1) {
        out.segments.push_back({p[0], p[0], p[0], p[0]});
        scale_all(out, 1 / k);
        return out;
    }
    std::vector<std::size_t> corners = find_corners(p, closed, tol, options.corner_degrees);
    // C1 is met by the C2 spline (its pieces are C2, hence C1) and, where that
    // fails, by the greedy reach with mirrored handles (often stuck: a handle
    // fitted for one piece can be too long for the next).
    const bool c2 = options.continuity != FitContinuity::g1;
    const FitContinuity cont = FitContinuity::g1;
    std::vector<Piece> pieces;
    std::vector<std::size_t> run_counts;
    bool met = true;
    Runs runs;
    if (closed && corners.empty()) {
        std::vector<Vec2> loop = p;
        loop.push_back(p.front());
        met = fit_run(loop, tol, cont, End{}, true, nullptr, pieces);
        if (pieces.size() == 1) {
            // One piece spanning the loop met no seam binding: two halves, the
            // second bound to the first at both ends.
            pieces.clear();
            std::size_t half = p.size() / 2;
            std::span<const Vec2> all(loop);
            met = fit_run(all.subspan(0, half + 1), tol, cont, End{}, false, nullptr, pieces);
            CubicBezier head = pieces.front().c;
            met = fit_run(all.subspan(half), tol, cont, next_start(pieces.back().c, cont), true, &head, pieces) && met;
        }
        run_counts.push_back(pieces.size());
    } else {
        runs = split_at_corners(p, corners, closed);
        for (std::size_t r = 0; r + 1 < runs.cuts.size(); ++r) {
            std::size_t before = pieces.size();
            if (r > 0 || closed) out.corners.push_back(pieces.size());
            std::span<const Vec2> run(runs.seq.data() + runs.cuts[r], runs.cuts[r + 1] - runs.cuts[r] + 1);
            met = fit_run(run, tol, cont, End{}, false, nullptr, pieces) && met;
            run_counts.push_back(pieces.size() - before);
        }
    }
    if (c2) {
        // The G1 count is the first guess of the spans the spline needs.
        const bool uniform = options.continuity == FitContinuity::c1;
        bool ok = corners.empty() ? fit_c2(p, closed, tol, std::max<std::size_t>(1, pieces.size()), uniform, out)
                                  : fit_c2_runs(runs, tol, run_counts, uniform, out);
        if (ok) {
            out.closed = closed;
            // Corners of the spline: where its tangent turns (the triple knots).
            out.corners.clear();
            for (std::size_t i = closed ? 0 : 1; i < out.segments.size(); ++i) {
                const CubicBezier& a = out.segments[(i + out.segments.size() - 1) % out.segments.size()];
                Vec2 ta = unit(a.p3 - a.p2), tb = unit(out.segments[i].p1 - out.segments[i].p0);
                if (dot(ta, tb) < 1 - 1e-9) out.corners.push_back(i);
            }
            if (options.continuity == FitContinuity::c1) out.control.clear(), out.knots.clear();
            scale_all(out, 1 / k);
            return out;
        }
        out = FitData{};
        out.closed = closed;
        if (options.continuity == FitContinuity::c2) {
            out.met = false;  // G1 pieces instead, reported as not met
        } else {
            pieces.clear();
            met = true;
            if (closed && corners.empty()) {
                std::vector<Vec2> loop = p;
                loop.push_back(p.front());
                met = fit_run(loop, tol, FitContinuity::c1, End{}, true, nullptr, pieces) && pieces.size() > 1;
            } else {
                for (std::size_t r = 0; r + 1 < runs.cuts.size(); ++r) {
                    if (r > 0 || closed) out.corners.push_back(pieces.size());
                    std::span<const Vec2> run(runs.seq.data() + runs.cuts[r], runs.cuts[r + 1] - runs.cuts[r] + 1);
                    met = fit_run(run, tol, FitContinuity::c1, End{}, false, nullptr, pieces) && met;
                }
            }
        }
    }
    for (const auto& pc : pieces) {
        out.segments.push_back(pc.c);
        out.max_error = std::max(out.max_error, pc.error);
    }
    out.met = out.met && met;
    scale_all(out, 1 / k);
    return out;
}

FitError measure_fit(std::span<const CubicBezier> curve, std::span<const Vec2> points, bool closed) {
    FitError e;
    if (curve.empty() || points.empty()) return e;
    std::vector<Rect> boxes;
    for (const auto& c : curve) boxes.push_back(control_bounds(c));
    auto box_distance = [](const Rect& r, Vec2 p) {
        double dx = std::max({r.min.x - p.x, 0.0, p.x - r.max.x}), dy = std::max({r.min.y - p.y, 0.0, p.y - r.max.y});
        return std::hypot(dx, dy);
    };
    std::size_t hint = 0;
    for (Vec2 p : points) {
        double best = nearest_point(curve[hint], p).distance;
        for (std::size_t j = 0; j < curve.size(); ++j) {
            if (j == hint || box_distance(boxes[j], p) >= best) continue;
            double d = nearest_point(curve[j], p).distance;
            if (d < best) best = d, hint = j;
        }
        e.points_to_curve = std::max(e.points_to_curve, best);
    }
    std::vector<CubicBezier> poly;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) poly.push_back(CubicBezier::line(points[i], points[i + 1]));
    if (closed && points.size() > 2) poly.push_back(CubicBezier::line(points.back(), points.front()));
    if (poly.empty()) poly.push_back(CubicBezier::line(points[0], points[0]));
    e.curve_to_polyline = directed_distance(curve, poly).distance;
    return e;
}

}  // namespace splice
