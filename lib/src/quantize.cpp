#include <splice/quantize.hpp>

#include <cmath>

#include <splice/distance.hpp>

namespace splice {

double grid_error(double q) { return q * (std::sqrt(2.0) / 2); }

int safe_decimals(double tol) {
    int d = static_cast<int>(std::floor(-std::log10(tol * std::sqrt(2.0))));
    // log10 is not exact: step until 10^-d is the largest power within tol.
    while (grid_error(std::pow(10.0, -d)) > tol) ++d;
    while (grid_error(std::pow(10.0, -(d - 1))) <= tol) --d;
    return d;
}

double chord_deviation(const CubicBezier& c) {
    return std::fmax(distance_to_segment(c.p1, c.p0, c.p3), distance_to_segment(c.p2, c.p0, c.p3));
}

}  // namespace splice

#include <algorithm>
#include <array>
#include <limits>
#include <queue>

namespace splice {
namespace {

double norm2(Vec2 v) { return v.x * v.x + v.y * v.y; }

// A polynomial curve of degree n ≤ kMaxDegree in Bernstein form.
constexpr int kMaxDegree = 9;
struct Bernstein {
    std::array<Vec2, kMaxDegree + 1> p{};
    int n = 0;
    std::pair<Bernstein, Bernstein> halves() const {
        Bernstein l, r;
        l.n = r.n = n;
        std::array<Vec2, kMaxDegree + 1> w = p;
        for (int k = 0; k <= n; ++k) {
            l.p[k] = w[0];
            r.p[n - k] = w[n - k];
            for (int i = 0; i < n - k; ++i) w[i] = 0.5 * (w[i] + w[i + 1]);
        }
        return {l, r};
    }
};

// Branch and bound for max over u of |d(u)|, on squared norms (no hypot): a
// piece's control points bound it (convex hull), its end points are
// attained. Stops as soon as the answer to "≤ accept?" is known: the upper
// bound has come down to accept (returned, ≤ accept), or a point above
// `refuse` was attained (returned, > refuse); accept = 0, refuse = ∞ run
// to a relative 1e-6. The value returned is never below the maximum unless
// it is above refuse.
double bernstein_max(const Bernstein& d, double accept, double refuse, double* at) {
    struct Piece {
        Bernstein d;
        double u0, u1, upper2;
        bool operator<(const Piece& o) const { return upper2 < o.upper2; }
    };
    auto upper2 = [](const Bernstein& b) {
        double m = 0;
        for (int i = 0; i <= b.n; ++i) m = std::max(m, norm2(b.p[i]));
        return m;
    };
    const double accept2 = accept * accept, refuse2 = refuse * refuse;
    double lower2 = norm2(d.p[0]), where = 0;
    if (norm2(d.p[d.n]) > lower2) lower2 = norm2(d.p[d.n]), where = 1;
    std::priority_queue<Piece> heap;
    heap.push({d, 0, 1, upper2(d)});
    for (int i = 0; i < 400; ++i) {
        const Piece& top = heap.top();
        // (1 + 1e-6)² on squares.
        if (top.upper2 <= lower2 * (1 + 2e-6) || top.upper2 <= accept2 || lower2 > refuse2) break;
        Piece p = top;
        heap.pop();
        auto [l, r] = p.d.halves();
        double um = 0.5 * (p.u0 + p.u1), m = norm2(l.p[l.n]);
        if (m > lower2) lower2 = m, where = um;
        heap.push({l, p.u0, um, upper2(l)});
        heap.push({r, um, p.u1, upper2(r)});
    }
    if (at) *at = where;
    return std::sqrt(lower2 > refuse2 ? lower2 : std::max(lower2, heap.top().upper2));
}

// bernstein_max(d, tol, tol) ≤ tol, depth first (no queue): true when every
// piece's control points are within tol, false as soon as a point beyond
// tol is attained or a piece is still undecided at depth 16 (not proved).
bool bernstein_within(const Bernstein& d, double tol) {
    const double tol2 = tol * tol;
    if (norm2(d.p[0]) > tol2 || norm2(d.p[d.n]) > tol2) return false;
    Bernstein stack[17];
    int depth[17];
    int top = 0;
    stack[0] = d, depth[0] = 0;
    while (top >= 0) {
        Bernstein b = stack[top];
        int level = depth[top--];
        bool inside = true;
        for (int i = 1; i < b.n && inside; ++i) inside = norm2(b.p[i]) <= tol2;
        if (inside) continue;
        if (level == 16) return false;
        auto [l, r] = b.halves();
        if (norm2(l.p[l.n]) > tol2) return false;
        stack[++top] = r, depth[top] = level + 1;
        stack[++top] = l, depth[top] = level + 1;
    }
    return true;
}

Bernstein difference(const CubicBezier& a, const CubicBezier& b) {
    Bernstein d;
    d.n = 3;
    d.p = {a.p0 - b.p0, a.p1 - b.p1, a.p2 - b.p2, a.p3 - b.p3};
    return d;
}

// b(φ(u)) in Bernstein form of degree 9, for φ the cubic with Bernstein
// coefficients (0, h1, h2, 1), 0 ≤ h1 ≤ h2 ≤ 1. In the homogeneous monomials
// u^k(1-u)^(n-k) the product of polynomials is a convolution; φ and 1 - φ
// have non-negative coefficients there, so each coefficient of the result
// is a convex combination of b's control points (no cancellation).
Bernstein compose(const CubicBezier& b, double h1, double h2) {
    using Poly = std::array<double, kMaxDegree + 1>;
    auto mul = [](const Poly& f, int nf, const Poly& g, int ng) {
        Poly r{};
        for (int i = 0; i <= nf; ++i)
            for (int j = 0; j <= ng; ++j) r[i + j] += f[i] * g[j];
        return r;
    };
    const Poly phi{0, 3 * h1, 3 * h2, 1}, rest{1, 3 * (1 - h1), 3 * (1 - h2), 0};
    Poly phi2 = mul(phi, 3, phi, 3), rest2 = mul(rest, 3, rest, 3);
    Poly phi3 = mul(phi2, 6, phi, 3), rest3 = mul(rest2, 6, rest, 3);
    // B_i³(φ) = C(3,i) φ^i (1-φ)^(3-i).
    const std::array<Poly, 4> basis{rest3, mul(phi, 3, rest2, 6), mul(phi2, 6, rest, 3), phi3};
    const std::array<Vec2, 4> ctrl{b.p0, b.p1, b.p2, b.p3};
    const double binom3[4] = {1, 3, 3, 1};
    const double binom9[10] = {1, 9, 36, 84, 126, 126, 84, 36, 9, 1};
    Bernstein r;
    r.n = 9;
    for (int k = 0; k <= 9; ++k) {
        Vec2 v{};
        for (int i = 0; i < 4; ++i) v += (binom3[i] * basis[i][k]) * ctrl[i];
        r.p[k] = v / binom9[k];
    }
    return r;
}

// The φ = u + u(1-u)(α(1-u) + βu) that best absorbs the error along b, to
// first order (a - b∘φ ≈ (a - b) - (φ - u)·b'): least squares over samples
// (kRounds > 1 reweights towards the largest residuals, the bound being a
// maximum: 0.1 % fewer bytes on the bench's 300 paths for 7 % more
// instructions, so one round). Returns (h1, h2) = (1/3 + α/3, 2/3 + β/3),
// clamped monotone, and the largest residual.
struct Phi {
    double h1, h2;
    double residual;  // the largest first-order residual at the samples
};
Phi fit_phi(const CubicBezier& a, const CubicBezier& b) {
    constexpr int kSamples = 7;
    // The cubic Bernstein basis and its derivative's at u_j = (j + 1)/(kSamples + 1).
    struct Table {
        double u[kSamples], w[kSamples][4], dw[kSamples][3];
    };
    static constexpr Table t = [] {
        Table tab{};
        for (int j = 0; j < kSamples; ++j) {
            double u = (j + 1) / (kSamples + 1.0), s = 1 - u;
            tab.u[j] = u;
            tab.w[j][0] = s * s * s, tab.w[j][1] = 3 * u * s * s, tab.w[j][2] = 3 * u * u * s, tab.w[j][3] = u * u * u;
            tab.dw[j][0] = 3 * s * s, tab.dw[j][1] = 6 * u * s, tab.dw[j][2] = 3 * u * u;
        }
        return tab;
    }();
    const Vec2 d0 = a.p0 - b.p0, d1 = a.p1 - b.p1, d2 = a.p2 - b.p2, d3 = a.p3 - b.p3;
    const Vec2 b01 = b.p1 - b.p0, b12 = b.p2 - b.p1, b23 = b.p3 - b.p2;
    Vec2 e[kSamples], g1[kSamples], g2[kSamples];
    double w[kSamples];
    for (int j = 0; j < kSamples; ++j) {
        double u = t.u[j], s = 1 - u;
        Vec2 db = t.dw[j][0] * b01 + t.dw[j][1] * b12 + t.dw[j][2] * b23;
        e[j] = t.w[j][0] * d0 + t.w[j][1] * d1 + t.w[j][2] * d2 + t.w[j][3] * d3;
        g1[j] = (u * s * s) * db;
        g2[j] = (u * u * s) * db;
        w[j] = 1;
    }
    double al = 0, be = 0, big = 0;
    for (int j = 0; j < kSamples; ++j) big = std::max(big, norm2(e[j]));
    constexpr int kRounds = 1;
    for (int round = 0; round < kRounds; ++round) {
        double m11 = 0, m12 = 0, m22 = 0, r1 = 0, r2 = 0;
        for (int j = 0; j < kSamples; ++j) {
            m11 += w[j] * dot(g1[j], g1[j]), m12 += w[j] * dot(g1[j], g2[j]), m22 += w[j] * dot(g2[j], g2[j]);
            r1 += w[j] * dot(g1[j], e[j]), r2 += w[j] * dot(g2[j], e[j]);
        }
        double det = m11 * m22 - m12 * m12;
        if (!(std::fabs(det) > 1e-300) || !std::isfinite(det)) break;
        al = (r1 * m22 - r2 * m12) / det, be = (m11 * r2 - m12 * r1) / det;
        big = 0;
        for (int j = 0; j < kSamples; ++j) big = std::max(big, norm2(e[j] - al * g1[j] - be * g2[j]));
        if (!(big > 0)) break;
        for (int j = 0; j < kSamples; ++j) w[j] *= 1 + 4 * norm2(e[j] - al * g1[j] - be * g2[j]) / big;
    }
    double h1 = std::clamp(1.0 / 3 + al / 3, 0.0, 1.0), h2 = std::clamp(2.0 / 3 + be / 3, h1, 1.0);
    if (!std::isfinite(h1) || !std::isfinite(h2)) return {1.0 / 3, 2.0 / 3, INFINITY};
    return {h1, h2, std::sqrt(big)};
}

// a - b∘φ for the fitted φ, and an allowance for the composition's own
// rounding (a few ulps of the largest coordinate) to add to its norm.
std::pair<Bernstein, double> along_difference(const CubicBezier& a, const CubicBezier& b, const Phi& phi) {
    auto [h1, h2, residual] = phi;
    Bernstein d = compose(a, 1.0 / 3, 2.0 / 3), bp = compose(b, h1, h2);
    for (int k = 0; k <= 9; ++k) d.p[k] -= bp.p[k];
    double big = 0;
    for (Vec2 v : {a.p0, a.p1, a.p2, a.p3, b.p0, b.p1, b.p2, b.p3}) big = std::max({big, std::fabs(v.x), std::fabs(v.y)});
    return {d, 64 * std::numeric_limits<double>::epsilon() * big};
}

}  // namespace

double parametric_distance(const CubicBezier& a, const CubicBezier& b, double* at) {
    return bernstein_max(difference(a, b), 0, INFINITY, at);
}

double hausdorff_bound(const CubicBezier& a, const CubicBezier& b, double* at) {
    double u = 0, v = 0;
    double p = parametric_distance(a, b, &u);
    auto [d, slack] = along_difference(a, b, fit_phi(a, b));
    double q = bernstein_max(d, 0, p, &v) + slack;
    if (at) *at = q < p ? v : u;
    return std::min(p, q);
}

bool within_hausdorff_bound(const CubicBezier& a, const CubicBezier& b, double tol) {
    if (bernstein_within(difference(a, b), tol)) return true;
    Phi phi = fit_phi(a, b);
    // Hopeless (the bound will find about that residual): not proved, unmeasured.
    if (!(phi.residual <= 1.25 * tol)) return false;
    auto [d, slack] = along_difference(a, b, phi);
    return bernstein_within(d, tol - slack);
}

}  // namespace splice

namespace splice {

namespace {

// The arc's standard cubic (placed at the centre) and its radial distance
// from the circle plus rounding room; radial = ∞ when there is no bound.
std::pair<CubicBezier, double> arc_cubic(Vec2 center, double radius, double t0, double t1) {
    const double delta = t1 - t0;
    if (!(std::fabs(delta) <= std::acos(-1.0) / 2 * (1 + 1e-12)) || !(radius > 0)) return {{}, INFINITY};
    const double k = 4.0 / 3 * std::tan(delta / 4);
    const Vec2 a0{std::cos(t0), std::sin(t0)}, a1{std::cos(t1), std::sin(t1)};
    // B relative to the centre, and B' / 3 (the hodograph's control points).
    const std::array<Vec2, 4> p{radius * a0, radius * (a0 + k * Vec2{-a0.y, a0.x}), radius * (a1 - k * Vec2{-a1.y, a1.x}), radius * a1};
    const std::array<Vec2, 3> h{p[1] - p[0], p[2] - p[1], p[3] - p[2]};
    // cross(B - centre, B'/3) in degree-5 Bernstein form: Σ C(3,i)C(2,j)/C(5,i+j) cross(p_i, h_j).
    const double c3[4] = {1, 3, 3, 1}, c2[3] = {1, 2, 1}, c5[6] = {1, 5, 10, 10, 5, 1}, c6[7] = {1, 6, 15, 20, 15, 6, 1};
    std::array<double, 6> turn{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j) turn[i + j] += c3[i] * c2[j] * cross(p[i], h[j]);
    for (int m = 0; m < 6; ++m)
        if (!(turn[m] / c5[m] * delta > 0)) return {{}, INFINITY};
    // ‖B - centre‖² - radius² in degree-6 Bernstein form, as a curve on the x axis.
    Bernstein g;
    g.n = 6;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) g.p[i + j].x += c3[i] * c3[j] * dot(p[i], p[j]);
    for (int m = 0; m <= 6; ++m) g.p[m].x = g.p[m].x / c6[m] - radius * radius;
    const double big = bernstein_max(g, 0, INFINITY, nullptr);
    // |ρ - R| = |ρ² - R²| / (ρ + R) and ρ ≥ √(R² - big).
    const double radial = big / (radius + std::sqrt(std::max(0.0, radius * radius - big)));
    // B is evaluated about the centre; placed at it, its coordinates round
    // by a few ulps of the largest.
    const CubicBezier b{center + p[0], center + p[1], center + p[2], center + p[3]};
    double large = std::max({std::fabs(center.x), std::fabs(center.y)}) + radius;
    return {b, radial + 16 * std::numeric_limits<double>::epsilon() * large};
}

}  // namespace

double arc_distance_bound(const CubicBezier& c, Vec2 center, double radius, double t0, double t1) {
    auto [b, radial] = arc_cubic(center, radius, t0, t1);
    return radial == INFINITY ? INFINITY : hausdorff_bound(c, b) + radial;
}

bool within_arc_distance_bound(const CubicBezier& c, Vec2 center, double radius, double t0, double t1, double tol) {
    auto [b, radial] = arc_cubic(center, radius, t0, t1);
    return radial < tol && within_hausdorff_bound(c, b, tol - radial);
}

}  // namespace splice
