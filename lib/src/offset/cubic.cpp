// The offset of one cubic (offset.hpp's steps 1 to 4): cuts, one fitted
// cubic per piece within the tolerance, arcs at the source's cusps; and the
// shared helpers of the offset and stroke files (internal.hpp).
#include <splice/offset.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <splice/analysis.hpp>
#include <splice/arc.hpp>

#include "../numeric.hpp"
#include "internal.hpp"

namespace splice::detail {

Vec2 rotate(Vec2 v, double a) {
    double c = std::cos(a), s = std::sin(a);
    return {c * v.x - s * v.y, s * v.x + c * v.y};
}
double turn(Vec2 a, Vec2 b) { return std::atan2(cross(a, b), dot(a, b)); }

double legs(const CubicBezier& c) { return distance(c.p0, c.p1) + distance(c.p1, c.p2) + distance(c.p2, c.p3); }

// Where Q' vanishes (a cusp, or an end whose control point coincides with
// it) the tangent of travel is the limit direction is that of the first non-zero
// derivative, Q' ≈ Q''·(t − u), Q' ≈ Q'''·(t − u)²/2.
Vec2 tangent(const CubicBezier& c, double u, bool from_right) {
    double s = legs(c);
    Vec2 d = c.derivative(u);
    if (length(d) > 1e-9 * s) return unit(d, {});
    Vec2 dd = c.second_derivative(u);
    if (length(dd) > 1e-9 * s) return unit(from_right ? dd : -dd, {});
    Vec2 d3 = c.third_derivative();
    if (length(d3) > 1e-9 * s) return unit(d3, {});
    return unit(c.p3 - c.p0, {});
}

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kFitSamples = 16;     // least-squares samples per piece
constexpr int kErrorSamples = 32;   // 33 points each way per piece
constexpr int kAngleSamples = 8;    // + 8 interior points equally spaced in tangent angle
constexpr double kAccept = 0.98;    // fitted pieces are accepted at ≤ 0.98·TOL
constexpr int kMaxDepth = 24;

// The u in (lo, hi) where Q' is parallel to v, appended ascending: cross(Q'(u), v) = 0,
// with Q'/3 = d0 + 2u(d1 − d0) + u²(d0 − 2d1 + d2).
void parallel_to(const CubicBezier& c, Vec2 v, double lo, double hi, std::vector<double>& out) {
    Vec2 d0 = c.p1 - c.p0, d1 = c.p2 - c.p1, d2 = c.p3 - c.p2;
    double roots[2];
    int n = quadratic_roots(cross(d0 - 2.0 * d1 + d2, v), 2 * cross(d1 - d0, v), cross(d0, v), lo, hi, roots);
    out.insert(out.end(), roots, roots + n);
}

struct ExactOffset {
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
double project_offset(const ExactOffset& o, Vec2 p, double lo, double hi, double u) {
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

// The cubic with O's end points and end tangents whose arm lengths fit O's
// samples best in the least-squares sense (arms may be negative: reversed stretches).
CubicBezier fit_piece(const ExactOffset& o, double u0, double u1) {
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
            const Bernstein3 b = bernstein3(param[i]);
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
}  // namespace splice::detail

namespace splice {

using namespace detail;

double offset_error(const CubicBezier& c, double u0, double u1, double d, const CubicBezier& fit) {
    ExactOffset o{c, d};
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

namespace detail {
namespace {

// Fits O over [u0, u1], halving until within tolerance.
void fit_range(const ExactOffset& o, double u0, double u1, double tol, int depth, bool reversed,
               std::vector<OffsetPiece>& out, double& worst) {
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

}  // namespace

// A circular arc about `center` from `from` sweeping `phi` radians, within tol.
void arc_pieces(Vec2 center, Vec2 from, double phi, double tol, bool reversed, std::vector<OffsetPiece>& out,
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
double offset_pieces(const CubicBezier& c, double d, double tol, std::vector<OffsetPiece>& out) {
    double worst = 0;
    if (legs(c) == 0) return 0;
    // Below ~1e-12 of the coordinates no fit can be resolved in doubles (the
    // caller refuses such a tolerance; this keeps the halving finite anyway).
    double size = std::fabs(d);
    for (Vec2 p : {c.p0, c.p1, c.p2, c.p3}) size = std::max({size, std::fabs(p.x), std::fabs(p.y)});
    tol = std::max(tol, 1e-12 * size);
    ExactOffset o{c, d};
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

}  // namespace detail

double offset_cubic(const CubicBezier& c, double distance, double tolerance, std::vector<CubicBezier>& out,
                    std::vector<bool>* reversed) {
    std::vector<OffsetPiece> p;
    double e = offset_pieces(c, distance, tolerance, p);
    for (const auto& q : p) {
        out.push_back(q.c);
        if (reversed) reversed->push_back(q.reversed);
    }
    return e;
}

}  // namespace splice
