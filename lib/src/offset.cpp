// Offsets and stroke outlines of cubic chains (see offset.hpp for the method).
#include <splice/offset.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <splice/analysis.hpp>
#include <splice/arc.hpp>

namespace splice {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kFitSamples = 16;     // least-squares samples per piece
constexpr int kErrorSamples = 32;   // 33 points each way per piece
constexpr int kAngleSamples = 8;    // + 8 interior points equally spaced in tangent angle
constexpr double kAccept = 0.98;    // fitted pieces are accepted at ≤ 0.98·TOL
constexpr int kMaxDepth = 24;

Vec2 perp(Vec2 v) { return {-v.y, v.x}; }
Vec2 unit(Vec2 v) {
    double l = length(v);
    return l > 0 ? v / l : Vec2{};
}
Vec2 rotate(Vec2 v, double a) {
    double c = std::cos(a), s = std::sin(a);
    return {c * v.x - s * v.y, s * v.x + c * v.y};
}
double turn(Vec2 a, Vec2 b) { return std::atan2(cross(a, b), dot(a, b)); }

// The size the round-off thresholds are relative to: the control legs.
double legs(const CubicBezier& c) { return distance(c.p0, c.p1) + distance(c.p1, c.p2) + distance(c.p2, c.p3); }

// The unit tangent of travel at u, approached from the right (after u) or
// the left: where Q' vanishes (a cusp, or an end whose control point
// coincides with it) the limit direction is that of the first non-zero
// derivative, Q' ≈ Q''·(t − u), Q' ≈ Q'''·(t − u)²/2.
Vec2 tangent(const CubicBezier& c, double u, bool from_right) {
    double s = legs(c);
    Vec2 d = c.derivative(u);
    if (length(d) > 1e-9 * s) return unit(d);
    Vec2 dd = c.second_derivative(u);
    if (length(dd) > 1e-9 * s) return unit(from_right ? dd : -dd);
    Vec2 d3 = c.third_derivative();
    if (length(d3) > 1e-9 * s) return unit(d3);
    return unit(c.p3 - c.p0);
}

// Real roots of a·u² + b·u + c in [lo, hi].
void quadratic_roots(double a, double b, double c, double lo, double hi, std::vector<double>& out) {
    auto keep = [&](double u) {
        if (std::isfinite(u) && u > lo && u < hi) out.push_back(u);
    };
    double scale = std::max({std::fabs(a), std::fabs(b), std::fabs(c)});
    if (scale == 0) return;
    if (std::fabs(a) <= 1e-12 * scale) {
        if (b != 0) keep(-c / b);
        return;
    }
    double disc = b * b - 4 * a * c;
    if (disc < 0) {
        if (disc > -1e-12 * b * b) keep(-b / (2 * a));
        return;
    }
    double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    keep(q / a);
    if (q != 0) keep(c / q);
}

// The u in [lo, hi] where Q' is parallel to v: cross(Q'(u), v) = 0, with
// Q'/3 = d0 + 2u(d1 − d0) + u²(d0 − 2d1 + d2).
void parallel_to(const CubicBezier& c, Vec2 v, double lo, double hi, std::vector<double>& out) {
    Vec2 d0 = c.p1 - c.p0, d1 = c.p2 - c.p1, d2 = c.p3 - c.p2;
    quadratic_roots(cross(d0 - 2.0 * d1 + d2, v), 2 * cross(d1 - d0, v), cross(d0, v), lo, hi, out);
}

struct Source {
    const CubicBezier& c;
    double d;
    Vec2 point(double u, bool from_right = true) const { return c.eval(u) + d * perp(tangent(c, u, from_right)); }
    // O'(u) = Q'(u)·(1 − D·κ(u)), κ > 0 turning left.
    Vec2 velocity(double u) const {
        Vec2 v = c.derivative(u), a = c.second_derivative(u);
        double s = length(v);
        if (s == 0) return {};
        return v * (1 - d * cross(v, a) / (s * s * s));
    }
};

// Newton projection of p onto a cubic from the guess s; the distance to the
// best point met (an upper bound of the distance to the curve).
double project_cubic(const CubicBezier& q, Vec2 p, double& s) {
    double best = distance(q.eval(s), p), best_s = s;
    for (int i = 0; i < 5; ++i) {
        Vec2 r = q.eval(s) - p, d1 = q.derivative(s), d2 = q.second_derivative(s);
        double den = dot(d1, d1) + dot(r, d2);
        if (den <= 0) den = dot(d1, d1);
        if (!(den > 0)) break;
        s = std::clamp(s - dot(r, d1) / den, 0.0, 1.0);
        double e = distance(q.eval(s), p);
        if (e < best) best = e, best_s = s;
    }
    s = best_s;
    return best;
}

// Gauss-Newton projection of p onto the exact offset over [lo, hi].
double project_offset(const Source& o, Vec2 p, double lo, double hi, double u) {
    double mid = 0.5 * (lo + hi);
    double best = distance(o.point(u, u < mid), p);
    for (int i = 0; i < 6; ++i) {
        Vec2 r = o.point(u, u < mid) - p, v = o.velocity(u);
        double vv = dot(v, v);
        if (!(vv > 0)) break;
        u = std::clamp(u - dot(r, v) / vv, lo, hi);
        best = std::min(best, distance(o.point(u, u < mid), p));
    }
    return best;
}

// Bernstein weights of degree 3.
struct B3 {
    double b0, b1, b2, b3;
    explicit B3(double t) {
        double s = 1 - t;
        b0 = s * s * s, b1 = 3 * t * s * s, b2 = 3 * t * t * s, b3 = t * t * t;
    }
};

// The cubic with O's end points and end tangents whose arm lengths fit O's
// samples best in the least-squares sense (arms may be negative: reversed stretches).
CubicBezier fit_piece(const Source& o, double u0, double u1) {
    Vec2 t0 = tangent(o.c, u0, true), t3 = tangent(o.c, u1, false);
    Vec2 p0 = o.c.eval(u0) + o.d * perp(t0), p3 = o.c.eval(u1) + o.d * perp(t3);
    double chord = distance(p0, p3);
    CubicBezier q{p0, p0 + t0 * (chord / 3), p3 - t3 * (chord / 3), p3};
    Vec2 target[kFitSamples];
    double param[kFitSamples];
    for (int i = 0; i < kFitSamples; ++i) {
        param[i] = (i + 0.5) / kFitSamples;
        target[i] = o.point(u0 + (u1 - u0) * param[i]);
    }
    for (int round = 0; round < 3; ++round) {
        double m11 = 0, m12 = 0, m22 = 0, r1 = 0, r2 = 0, c03 = dot(t0, t3);
        for (int i = 0; i < kFitSamples; ++i) {
            B3 b(param[i]);
            Vec2 r = target[i] - (b.b0 + b.b1) * p0 - (b.b2 + b.b3) * p3;
            m11 += b.b1 * b.b1, m22 += b.b2 * b.b2, m12 -= b.b1 * b.b2 * c03;
            r1 += b.b1 * dot(t0, r), r2 -= b.b2 * dot(t3, r);
        }
        double det = m11 * m22 - m12 * m12;
        if (!(std::fabs(det) > 1e-12 * m11 * m22)) break;
        double a = (r1 * m22 - r2 * m12) / det, bl = (m11 * r2 - m12 * r1) / det;
        if (!std::isfinite(a) || !std::isfinite(bl)) break;
        q = {p0, p0 + a * t0, p3 - bl * t3, p3};
        if (round == 2) break;
        for (int i = 0; i < kFitSamples; ++i) project_cubic(q, target[i], param[i]);
    }
    return q;
}

// The source parameters in [u0, u1] where the tangent has turned by the
// fractions k/(n+1) of the piece's total turn (a piece turns < 180°).
std::vector<double> angle_params(const CubicBezier& c, double u0, double u1, int n) {
    Vec2 t0 = tangent(c, u0, true), t1 = tangent(c, u1, false);
    double phi = turn(t0, t1);
    std::vector<double> out;
    for (int k = 1; k <= n; ++k) {
        Vec2 v = rotate(t0, phi * k / (n + 1));
        std::vector<double> r;
        parallel_to(c, v, u0, u1, r);
        for (double u : r)
            if (dot(c.derivative(u), v) > 0) {
                out.push_back(u);
                break;
            }
    }
    return out;
}

}  // namespace

double offset_error(const CubicBezier& c, double u0, double u1, double d, const CubicBezier& fit) {
    Source o{c, d};
    double worst = 0, s = 0;
    auto from_offset = [&](double u) {
        double guess = (u - u0) / (u1 - u0);
        s = std::clamp(guess, 0.0, 1.0);
        // At an end that is a cusp of Q the offset is taken from inside the piece.
        worst = std::max(worst, project_cubic(fit, o.point(u, guess < 0.5), s));
    };
    for (int i = 0; i <= kErrorSamples; ++i) from_offset(u0 + (u1 - u0) * i / kErrorSamples);
    for (double u : angle_params(c, u0, u1, kAngleSamples)) from_offset(u);
    for (int i = 0; i <= kErrorSamples; ++i) {
        double t = static_cast<double>(i) / kErrorSamples;
        worst = std::max(worst, project_offset(o, fit.eval(t), u0, u1, u0 + (u1 - u0) * t));
    }
    return worst;
}

std::vector<double> offset_cusps(const CubicBezier& c, double d) {
    std::vector<double> out;
    if (d == 0) return out;
    // f(u) = |Q'|³ − D·cross(Q', Q''): zero where 1 − D·κ = 0.
    auto f = [&](double u) {
        Vec2 v = c.derivative(u);
        double s = length(v);
        return s * s * s - d * cross(v, c.second_derivative(u));
    };
    constexpr int n = 64;
    double prev = f(0);
    for (int i = 1; i <= n; ++i) {
        double lo = static_cast<double>(i - 1) / n, hi = static_cast<double>(i) / n, cur = f(hi);
        if ((prev < 0) != (cur < 0) && prev != 0 && cur != 0) {
            double flo = prev;
            for (int k = 0; k < 60; ++k) {
                double m = 0.5 * (lo + hi), fm = f(m);
                if ((fm < 0) == (flo < 0)) lo = m, flo = fm;
                else hi = m;
            }
            double u = 0.5 * (lo + hi);
            if (u > 0 && u < 1) out.push_back(u);
        }
        prev = cur;
    }
    return out;
}

namespace {

struct Piece {
    CubicBezier c;
    bool reversed = false;
};

// Fits O over [u0, u1], halving until within tolerance.
void fit_range(const Source& o, double u0, double u1, double tol, int depth, bool reversed, std::vector<Piece>& out,
               double& worst) {
    CubicBezier q = fit_piece(o, u0, u1);
    double e = offset_error(o.c, u0, u1, o.d, q);
    bool finite = is_finite(q.p1) && is_finite(q.p2);
    if ((e <= kAccept * tol && finite) || depth >= kMaxDepth || !(u1 - u0 > 1e-14)) {
        if (!finite) q = CubicBezier::line(q.p0, q.p3);
        if (!finite) e = offset_error(o.c, u0, u1, o.d, q);
        out.push_back({q, reversed});
        worst = std::max(worst, e);
        return;
    }
    double m = 0.5 * (u0 + u1);
    if (auto a = angle_params(o.c, u0, u1, 1); !a.empty()) m = 0.5 * (m + a[0]);
    fit_range(o, u0, m, tol, depth + 1, reversed, out, worst);
    fit_range(o, m, u1, tol, depth + 1, reversed, out, worst);
}

// The parameters at which a cubic's offset is cut before fitting, with
// whether each is a cusp of Q (O jumps there).
struct Cut {
    double u;
    bool source_cusp;
};

std::vector<Cut> cuts(const CubicBezier& c, double d) {
    // Candidates: where the tangent is parallel to 0°, 45°, 90°, 135° (so
    // consecutive candidates are less than 45° apart and the turn between
    // them is unambiguous), and the cusps of O.
    struct Candidate {
        double u;
        bool must;
    };
    std::vector<Candidate> cand;
    std::vector<double> u;
    for (double a : {0.0, kPi / 4, kPi / 2, 3 * kPi / 4}) parallel_to(c, {std::cos(a), std::sin(a)}, 0, 1, u);
    for (double v : u) cand.push_back({v, false});
    for (double v : offset_cusps(c, d)) cand.push_back({v, true});
    std::sort(cand.begin(), cand.end(), [](const Candidate& a, const Candidate& b) { return a.u < b.u; });
    double s = legs(c);
    std::vector<Cut> out;
    double last = 0, turned = 0;
    Vec2 prev = tangent(c, 0, true);
    for (std::size_t i = 0; i <= cand.size(); ++i) {
        double v = i < cand.size() ? cand[i].u : 1.0;
        if (i < cand.size() && (v - last < 1e-12 || v < 1e-12 || v > 1 - 1e-12)) continue;
        bool cusp = i < cand.size() && length(c.derivative(v)) <= 1e-9 * s;
        Vec2 t = tangent(c, v, false);
        turned += std::fabs(turn(prev, t));
        prev = cusp ? tangent(c, v, true) : t;
        if (i == cand.size()) break;
        // The candidate just before this one ends a piece when the turn
        // would pass 90° (pieces of at most 90° fit well and are densely sampled).
        bool next_over = false;
        if (i + 1 <= cand.size()) {
            double w = i + 1 < cand.size() ? cand[i + 1].u : 1.0;
            next_over = turned + std::fabs(turn(t, tangent(c, w, false))) > kPi / 2;
        }
        if (cand[i].must || cusp || next_over) {
            out.push_back({v, cusp});
            last = v;
            turned = 0;
        }
    }
    return out;
}

// A circular arc about `center` from `from` sweeping `phi` radians, within tol.
void arc_pieces(Vec2 center, Vec2 from, double phi, double tol, bool reversed, std::vector<Piece>& out,
                double& worst) {
    double r = distance(center, from);
    Vec2 to = center + rotate(from - center, phi);
    if (r * (1 - std::cos(0.5 * std::min(std::fabs(phi), kPi))) <= 0.5 * tol || r == 0) {
        if (!(from == to)) out.push_back({CubicBezier::line(from, to), reversed});
        worst = std::max(worst, r * (1 - std::cos(0.5 * std::min(std::fabs(phi), kPi))));
        return;
    }
    // Two halves, so a half turn is never ambiguous for the endpoint form.
    Vec2 mid = center + rotate(from - center, phi / 2);
    for (auto [a, b] : {std::pair{from, mid}, std::pair{mid, to}}) {
        ArcParams p{a, r, r, 0, false, phi > 0, b};
        ArcResult res = arc_to_cubics(p, tol, [&](const CubicBezier& q) { out.push_back({q, reversed}); });
        if (res.kind == ArcResult::line) out.push_back({CubicBezier::line(a, b), reversed});
        if (res.count > 0)
            worst = std::max(worst, kArcQuarterError * r * std::pow(std::fabs(res.delta) / res.count / (kPi / 2), 6));
    }
    out.back().c.p3 = to;
}

// The raw offset of one cubic: pieces between cuts, arcs at Q's cusps.
double offset_pieces(const CubicBezier& c, double d, double tol, std::vector<Piece>& out) {
    double worst = 0;
    if (legs(c) == 0) return 0;
    // Below ~1e-12 of the coordinates no fit can be resolved in doubles (the
    // caller refuses such a tolerance; this keeps the halving finite anyway).
    double size = std::fabs(d);
    for (Vec2 p : {c.p0, c.p1, c.p2, c.p3}) size = std::max({size, std::fabs(p.x), std::fabs(p.y)});
    tol = std::max(tol, 1e-12 * size);
    Source o{c, d};
    auto cs = cuts(c, d);
    double u0 = 0;
    for (std::size_t i = 0; i <= cs.size(); ++i) {
        double u1 = i < cs.size() ? cs[i].u : 1.0;
        double mid = 0.5 * (u0 + u1);
        Vec2 v = c.derivative(mid);
        double sp = length(v);
        bool reversed = sp > 0 && sp * sp * sp - d * cross(v, c.second_derivative(mid)) < 0;
        fit_range(o, u0, u1, tol, 0, reversed, out, worst);
        if (i < cs.size() && cs[i].source_cusp) {
            Vec2 a = c.second_derivative(u1), b = c.third_derivative();
            double sense = cross(a, b) > 0 ? -1.0 : 1.0;
            Vec2 p = c.eval(u1);
            Vec2 from = out.back().c.p3;
            arc_pieces(p, from, sense * kPi, tol, d * sense > 0, out, worst);
        }
        u0 = u1;
    }
    return worst;
}

// ---- self-intersections -----------------------------------------------------

struct Hit {
    double s, u;  // parameters on the first and second cubic
};

Rect hull_box(const CubicBezier& c) {
    Rect r;
    r.add(c.p0), r.add(c.p1), r.add(c.p2), r.add(c.p3);
    return r;
}
bool overlap(const Rect& a, const Rect& b) {
    return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y;
}

// Crossings of a over [s0, s1] and b over [u0, u1] by subdividing both.
// `adjacent`: b starts where a ends; that shared point is not a crossing.
void intersect(const CubicBezier& a, double s0, double s1, const CubicBezier& b, double u0, double u1, double eps,
               bool adjacent, int depth, std::vector<Hit>& out, int& budget) {
    if (--budget < 0) return;
    if (adjacent && s0 > 1 - 1e-3 && u1 < 1e-3) return;
    Rect ra = hull_box(a), rb = hull_box(b);
    if (!overlap(ra, rb)) return;
    bool small_a = std::max(ra.width(), ra.height()) < eps, small_b = std::max(rb.width(), rb.height()) < eps;
    if ((small_a && small_b) || depth > 50) {
        // The chords' intersection, or the middles.
        Vec2 da = a.p3 - a.p0, db = b.p3 - b.p0;
        double den = cross(da, db), ta = 0.5, tb = 0.5;
        if (std::fabs(den) > 0) {
            ta = std::clamp(cross(b.p0 - a.p0, db) / den, 0.0, 1.0);
            tb = std::clamp(cross(b.p0 - a.p0, da) / den, 0.0, 1.0);
        }
        double s = s0 + (s1 - s0) * ta, u = u0 + (u1 - u0) * tb;
        for (const Hit& h : out)
            if (std::fabs(h.s - s) < 1e-6 && std::fabs(h.u - u) < 1e-6) return;
        out.push_back({s, u});
        return;
    }
    double sm = 0.5 * (s0 + s1), um = 0.5 * (u0 + u1);
    auto [a1, a2] = a.split(0.5);
    auto [b1, b2] = b.split(0.5);
    if (small_a) {
        intersect(a, s0, s1, b1, u0, um, eps, adjacent, depth + 1, out, budget);
        intersect(a, s0, s1, b2, um, u1, eps, adjacent, depth + 1, out, budget);
    } else if (small_b) {
        intersect(a1, s0, sm, b, u0, u1, eps, adjacent, depth + 1, out, budget);
        intersect(a2, sm, s1, b, u0, u1, eps, adjacent, depth + 1, out, budget);
    } else {
        intersect(a1, s0, sm, b1, u0, um, eps, adjacent, depth + 1, out, budget);
        intersect(a1, s0, sm, b2, um, u1, eps, adjacent, depth + 1, out, budget);
        intersect(a2, sm, s1, b1, u0, um, eps, adjacent, depth + 1, out, budget);
        intersect(a2, sm, s1, b2, um, u1, eps, adjacent, depth + 1, out, budget);
    }
}

struct Crossing {
    double a, b;  // positions along the path (piece index + parameter), a < b
};

std::vector<Crossing> self_crossings(const std::vector<Piece>& p, bool closed, double eps) {
    std::vector<Crossing> out;
    std::vector<Rect> boxes;
    for (const auto& q : p) boxes.push_back(hull_box(q.c));
    std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            if (!overlap(boxes[i], boxes[j])) continue;
            bool adjacent = j == i + 1;
            bool seam = closed && i == 0 && j == n - 1;
            std::vector<Hit> hits;
            int budget = 20000;
            if (seam) {  // the last piece ends where the first starts
                intersect(p[j].c, 0, 1, p[i].c, 0, 1, eps, true, 0, hits, budget);
                for (auto& h : hits) std::swap(h.s, h.u);
            } else {
                intersect(p[i].c, 0, 1, p[j].c, 0, 1, eps, adjacent, 0, hits, budget);
            }
            for (const Hit& h : hits) {
                double a = i + h.s, b = j + h.u;
                if (b - a < 1e-6) continue;
                if (seam && (a < 1e-6 && b > n - 1e-6)) continue;
                out.push_back({a, b});
            }
        }
    std::sort(out.begin(), out.end(), [](const Crossing& x, const Crossing& y) { return x.a < y.a; });
    return out;
}

bool any_reversed(const std::vector<Piece>& p, double a, double b) {
    for (std::size_t k = 0; k < p.size(); ++k)
        if (p[k].reversed && k + 1 > a && k < b) {
            double lo = std::max(a, static_cast<double>(k)), hi = std::min(b, static_cast<double>(k + 1));
            if (hi - lo > 1e-9) return true;
        }
    return false;
}

// The pieces of p between positions a < b (a part of a piece cut by de Casteljau).
void copy_span(const std::vector<Piece>& p, double a, double b, std::vector<CubicBezier>& out) {
    auto k0 = static_cast<std::size_t>(std::floor(a)), k1 = static_cast<std::size_t>(std::ceil(b));
    for (std::size_t k = k0; k < k1 && k < p.size(); ++k) {
        double lo = std::max(a - k, 0.0), hi = std::min(b - k, 1.0);
        if (hi - lo < 1e-12) continue;
        CubicBezier q = p[k].c.subsegment(lo, hi);
        if (!out.empty()) q.p0 = out.back().p3;  // the crossing: one point for both
        out.push_back(q);
    }
}

// Removes the loops (see offset.hpp) from one raw offset. Each crossing
// delimits a loop: the part between its two points (on a closed offset the
// shorter of the two parts, which may run across the seam); a loop is removed
// when it contains a reversed stretch. Loops are taken smallest first, a loop
// that partly overlaps one already taken is left (nested ones merge).
OffsetPath remove_loops(const std::vector<Piece>& p, bool closed, double eps) {
    OffsetPath out;
    out.closed = closed;
    auto xs = self_crossings(p, closed, eps);
    double n = static_cast<double>(p.size());
    struct Loop {
        double from, to;  // positions; to may exceed n (across the seam)
    };
    std::vector<Loop> cand;
    for (const auto& x : xs) {
        Loop l{x.a, x.b};
        if (closed && n - (x.b - x.a) < x.b - x.a) l = {x.b, x.a + n};
        bool rev = l.to <= n ? any_reversed(p, l.from, l.to) : any_reversed(p, l.from, n) || any_reversed(p, 0, l.to - n);
        if (rev) cand.push_back(l);
    }
    std::sort(cand.begin(), cand.end(), [](const Loop& x, const Loop& y) { return x.to - x.from < y.to - y.from; });
    auto inside = [&](double v, const Loop& l) {  // v in [from, to] on the circle (or the line)
        if (closed && v < l.from) v += n;
        return v >= l.from && v <= l.to;
    };
    std::vector<Loop> taken;
    for (const auto& l : cand) {
        bool ok = true;
        std::vector<std::size_t> nested;
        for (std::size_t i = 0; i < taken.size() && ok; ++i) {
            const Loop& t = taken[i];
            bool a_in = inside(std::fmod(t.from, n), l), b_in = inside(std::fmod(t.to, n), l);
            bool l_in = inside(std::fmod(l.from, n), t) && inside(std::fmod(l.to, n), t);
            if (a_in && b_in) nested.push_back(i);      // t inside l: l replaces it
            else if (a_in || b_in || l_in) ok = false;  // partial overlap (or inside t already)
        }
        if (!ok || l.to - l.from >= n - 1e-9) continue;
        for (auto it = nested.rbegin(); it != nested.rend(); ++it) taken.erase(taken.begin() + static_cast<long>(*it));
        taken.push_back(l);
    }
    if (taken.empty()) {
        copy_span(p, 0, n, out.segments);
        if (closed && !out.segments.empty()) out.segments.back().p3 = out.segments.front().p0;
        return out;
    }
    // The kept parts, in order along the path; a closed one starts where a loop ends.
    std::sort(taken.begin(), taken.end(), [](const Loop& x, const Loop& y) { return x.from < y.from; });
    if (!closed) {
        double cursor = 0;
        for (const auto& l : taken) {
            copy_span(p, cursor, l.from, out.segments);
            cursor = l.to;
        }
        copy_span(p, cursor, n, out.segments);
        return out;
    }
    for (std::size_t i = 0; i < taken.size(); ++i) {
        double from = taken[i].to, to = i + 1 < taken.size() ? taken[i + 1].from : taken[0].from + n;
        if (from >= n) from -= n, to -= n;
        if (to <= n) copy_span(p, from, to, out.segments);
        else {
            copy_span(p, from, n, out.segments);
            copy_span(p, 0, to - n, out.segments);
        }
    }
    if (!out.segments.empty()) out.segments.back().p3 = out.segments.front().p0;
    return out;
}

double chain_scale(std::span<const CubicBezier> chain) {
    double s = 0;
    for (const auto& c : chain)
        for (Vec2 p : {c.p0, c.p1, c.p2, c.p3}) s = std::max({s, std::fabs(p.x), std::fabs(p.y)});
    return s;
}

// The raw offset of a chain with arcs at its corners.
double raw_offset(std::span<const CubicBezier> chain, bool closed, double d, double tol, std::vector<Piece>& out) {
    double worst = 0;
    std::vector<const CubicBezier*> segs;
    for (const auto& c : chain)
        if (legs(c) > 0) segs.push_back(&c);
    for (std::size_t i = 0; i < segs.size(); ++i) {
        std::size_t before = out.size();
        worst = std::max(worst, offset_pieces(*segs[i], d, tol, out));
        if (before > 0 && out.size() > before) out[before].c.p0 = out[before - 1].c.p3;
        bool last = i + 1 == segs.size();
        if (last && !closed) break;
        const CubicBezier& next = *segs[last ? 0 : i + 1];
        Vec2 t1 = tangent(*segs[i], 1, false), t2 = tangent(next, 0, true);
        double phi = turn(t1, t2);
        if (std::fabs(phi) > 1e-9) arc_pieces(segs[i]->p3, out.back().c.p3, phi, tol, d * phi > 0, out, worst);
    }
    if (closed && !out.empty()) out.back().c.p3 = out.front().c.p0;
    return worst;
}

}  // namespace

double offset_cubic(const CubicBezier& c, double distance, double tolerance, std::vector<CubicBezier>& out,
                    std::vector<bool>* reversed) {
    std::vector<Piece> p;
    double e = offset_pieces(c, distance, tolerance, p);
    for (const auto& q : p) {
        out.push_back(q.c);
        if (reversed) reversed->push_back(q.reversed);
    }
    return e;
}

OffsetResult offset_chain(std::span<const CubicBezier> chain, bool closed, const OffsetOptions& options) {
    OffsetResult r;
    if (chain.empty()) return r;
    if (options.distance == 0) {
        r.paths.push_back({std::vector<CubicBezier>(chain.begin(), chain.end()), closed});
        return r;
    }
    std::vector<Piece> raw;
    r.max_error = raw_offset(chain, closed, options.distance, options.tolerance, raw);
    if (raw.empty()) return r;
    if (options.keep_loops) {
        OffsetPath path{{}, closed};
        for (const auto& p : raw) path.segments.push_back(p.c);
        r.paths.push_back(std::move(path));
        return r;
    }
    double eps = std::max(1e-9 * (chain_scale(chain) + std::fabs(options.distance)), 1e-3 * options.tolerance);
    r.paths.push_back(remove_loops(raw, closed, eps));
    if (r.paths.back().segments.empty()) r.paths.pop_back();
    return r;
}

// ---- strokes ------------------------------------------------------------------

namespace {

void push_line(std::vector<CubicBezier>& out, Vec2 a, Vec2 b) {
    if (!(a == b)) out.push_back(CubicBezier::line(a, b));
}

void push_arc(std::vector<CubicBezier>& out, Vec2 center, Vec2 from, double phi, double tol, double& worst) {
    std::vector<Piece> p;
    arc_pieces(center, from, phi, tol, false, p, worst);
    for (const auto& q : p) out.push_back(q.c);
}

// One side of a stroke (h = +w left, −w right), in the direction of travel,
// with joins: the chosen join on the outer side of a corner, through the
// joint on the inner side.
double stroke_side(const std::vector<const CubicBezier*>& segs, bool closed, double h, const StrokeOptions& o,
                   std::vector<CubicBezier>& out) {
    double worst = 0, tol = o.tolerance;
    for (std::size_t i = 0; i < segs.size(); ++i) {
        std::vector<Piece> p;
        worst = std::max(worst, offset_pieces(*segs[i], h, tol, p));
        for (const auto& q : p) {
            CubicBezier c = q.c;
            if (!out.empty()) c.p0 = out.back().p3;
            out.push_back(c);
        }
        bool last = i + 1 == segs.size();
        if (last && !closed) break;
        const CubicBezier& next = *segs[last ? 0 : i + 1];
        Vec2 pivot = segs[i]->p3, t1 = tangent(*segs[i], 1, false), t2 = tangent(next, 0, true);
        Vec2 a = pivot + h * perp(t1), b = pivot + h * perp(t2);
        double phi = turn(t1, t2);
        if (std::fabs(phi) <= 1e-9) {
            push_line(out, out.back().p3, b);
            continue;
        }
        if (h * phi > 0) {  // inner side
            push_line(out, out.back().p3, pivot);
            push_line(out, pivot, b);
            continue;
        }
        double w = std::fabs(h);
        switch (o.join) {
        case Join::round: push_arc(out, pivot, out.back().p3, phi, tol, worst); break;
        case Join::miter:
            // Miter length / stroke width = 1 / sin(θ/2), θ = π − |φ| the angle between the segments.
            if (1 / std::cos(std::fabs(phi) / 2) <= o.miter_limit) {
                Vec2 m = a + t1 * (w * std::tan(std::fabs(phi) / 2));
                push_line(out, out.back().p3, m);
                push_line(out, m, b);
                break;
            }
            [[fallthrough]];
        case Join::bevel: push_line(out, out.back().p3, b); break;
        }
        if (!out.empty()) out.back().p3 = b;
    }
    return worst;
}

void reverse_chain(std::vector<CubicBezier>& c) {
    std::reverse(c.begin(), c.end());
    for (auto& q : c) q = {q.p3, q.p2, q.p1, q.p0};
}

// The cap at `p` (direction of travel t outwards) from `from` (left of t... or
// right) to `to`, turning clockwise about p.
void cap(std::vector<CubicBezier>& out, Vec2 p, Vec2 t, Vec2 from, Vec2 to, double w, Cap kind, double tol,
         double& worst) {
    switch (kind) {
    case Cap::butt: push_line(out, from, to); break;
    case Cap::square:
        push_line(out, from, from + w * t);
        push_line(out, from + w * t, to + w * t);
        push_line(out, to + w * t, to);
        break;
    case Cap::round: push_arc(out, p, from, -kPi, tol, worst); break;
    }
    if (!out.empty()) out.back().p3 = to;
}

// A chain of zero length: a dot for round caps, a square for square caps.
void dot_outline(Vec2 p, const StrokeOptions& o, OffsetResult& r) {
    double w = o.half_width;
    OffsetPath path{{}, true};
    if (o.cap == Cap::round) {
        push_arc(path.segments, p, p + Vec2{w, 0}, 2 * kPi, o.tolerance, r.max_error);
    } else if (o.cap == Cap::square) {
        Vec2 c[4] = {p + Vec2{w, w}, p + Vec2{-w, w}, p + Vec2{-w, -w}, p + Vec2{w, -w}};
        for (int i = 0; i < 4; ++i) push_line(path.segments, c[i], c[(i + 1) % 4]);
    }
    if (!path.segments.empty()) {
        path.segments.back().p3 = path.segments.front().p0;
        r.paths.push_back(std::move(path));
    }
}

void outline_piece(std::span<const CubicBezier> chain, bool closed, const StrokeOptions& o, OffsetResult& r) {
    std::vector<const CubicBezier*> segs;
    for (const auto& c : chain)
        if (legs(c) > 0) segs.push_back(&c);
    if (segs.empty()) {
        if (!chain.empty()) dot_outline(chain.front().p0, o, r);
        return;
    }
    double w = o.half_width;
    std::vector<CubicBezier> left, right;
    r.max_error = std::max(r.max_error, stroke_side(segs, closed, w, o, left));
    r.max_error = std::max(r.max_error, stroke_side(segs, closed, -w, o, right));
    reverse_chain(right);
    if (closed) {
        left.back().p3 = left.front().p0;
        right.back().p3 = right.front().p0;
        r.paths.push_back({std::move(left), true});
        r.paths.push_back({std::move(right), true});
        return;
    }
    std::vector<CubicBezier> loop = std::move(left);
    Vec2 pe = segs.back()->p3, te = tangent(*segs.back(), 1, false);
    cap(loop, pe, te, loop.back().p3, right.front().p0, w, o.cap, o.tolerance, r.max_error);
    for (auto c : right) {
        c.p0 = loop.back().p3;
        loop.push_back(c);
    }
    Vec2 ps = segs.front()->p0, ts = tangent(*segs.front(), 0, true);
    cap(loop, ps, -ts, loop.back().p3, loop.front().p0, w, o.cap, o.tolerance, r.max_error);
    loop.back().p3 = loop.front().p0;
    r.paths.push_back({std::move(loop), true});
}

}  // namespace

std::vector<std::vector<CubicBezier>> dash_chain(std::span<const CubicBezier> chain, bool closed,
                                                 std::span<const double> pattern) {
    std::vector<double> pat(pattern.begin(), pattern.end());
    if (pat.size() % 2 == 1) pat.insert(pat.end(), pattern.begin(), pattern.end());
    std::vector<std::vector<CubicBezier>> out;
    double total = 0;
    for (double v : pat) total += v;
    if (pat.empty() || !(total > 0)) {
        out.emplace_back(chain.begin(), chain.end());
        return out;
    }
    std::size_t k = 0;
    double left = pat[0];  // what remains of the current dash or gap
    bool on = true, started_on = true, ended_on = false;
    std::vector<CubicBezier> cur;
    for (const auto& c : chain) {
        double len = arc_length(c);
        double pos = 0;  // arc length done on c
        while (pos < len) {
            double step = std::min(left, len - pos);
            if (on && step > 0) {
                double a = inverse_arc_length(c, pos, len), b = inverse_arc_length(c, pos + step, len);
                if (b > a) cur.push_back(c.subsegment(a, b));
            }
            pos += step;
            left -= step;
            if (left <= 0) {
                if (on && !cur.empty()) out.push_back(std::move(cur)), cur.clear();
                on = !on;
                k = (k + 1) % pat.size();
                left = pat[k];
            }
        }
    }
    ended_on = on && !cur.empty();
    if (ended_on) out.push_back(std::move(cur));
    if (closed && started_on && ended_on && out.size() > 1 && pat[0] > 0) {
        // The dash across the seam: the last piece runs on into the first.
        auto& last = out.back();
        last.insert(last.end(), out.front().begin(), out.front().end());
        out.front() = std::move(last);
        out.pop_back();
    }
    return out;
}

OffsetResult stroke_outline(std::span<const CubicBezier> chain, bool closed, const StrokeOptions& options) {
    OffsetResult r;
    if (chain.empty() || !(options.half_width > 0)) return r;
    if (options.dash.empty()) {
        outline_piece(chain, closed, options, r);
        return r;
    }
    for (const auto& piece : dash_chain(chain, closed, options.dash)) outline_piece(piece, false, options, r);
    return r;
}

}  // namespace splice
