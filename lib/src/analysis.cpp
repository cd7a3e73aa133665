#include <splice/analysis.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "format_short.hpp"
#include "numeric.hpp"
#include "scale.hpp"

namespace splice {

using detail::format_short;
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// √(x² + y²) rather than hypot: a few times faster, and exact enough on the
// unit-size copies (detail::scaled) that every kernel below works on.
double speed_unit(const CubicBezier& c, double u) {
    Vec2 d = c.derivative(u);
    return std::sqrt(dot(d, d));
}

// 16-point Gauss–Legendre of |Q'| over [a, b].
double gl_speed(const CubicBezier& c, double a, double b) {
    const auto& g = detail::gauss_legendre<16>();
    double h = b - a, sum = 0;
    for (int i = 0; i < 16; ++i) sum += g.w[i] * speed_unit(c, a + h * g.x[i]);
    return sum * h;
}

// Adaptive: accept `whole` when the two halves agree with it to `tol`
// (absolute), else recurse with half the tolerance on each half. The halves'
// sum is returned (the better estimate). A non-finite estimate stops at once,
// since no halving can make it finite. Two more bounds keep the work finite
// on any input: agreement to the rounding noise of the estimates counts as
// agreement (a tolerance below it can never be met), and `budget` caps the
// number of halvings for one integral (fuzzing found curves whose speed has
// a kink near a turning point, spread over 300 decades, that recursed as a
// tree to depth 50). Smooth segments meet the tolerance long before either.
double adaptive(const CubicBezier& c, double a, double b, double whole, double tol, int depth, long& budget) {
    double m = 0.5 * (a + b);
    double left = gl_speed(c, a, m), right = gl_speed(c, m, b);
    double both = left + right;
    if (!std::isfinite(both) || !(tol > 0)) return both;
    double noise = 64 * std::numeric_limits<double>::epsilon() * (std::fabs(left) + std::fabs(right));
    if (std::fabs(both - whole) <= std::max(tol, noise) || depth >= 50 || m <= a || m >= b || --budget <= 0)
        return both;
    return adaptive(c, a, m, left, 0.5 * tol, depth + 1, budget) +
           adaptive(c, m, b, right, 0.5 * tol, depth + 1, budget);
}

// The kernels on a copy of unit size (see scale.hpp); callers scale back.
double arc_length_unit(const CubicBezier& c, double u0, double u1, double rel_tol) {
    if (!(u1 > u0)) return 0;
    double whole = gl_speed(c, u0, u1);
    // The control polygon bounds the length from above: a floor for the
    // absolute tolerance when the first estimate is tiny (nearly a point).
    double poly = distance(c.p0, c.p1) + distance(c.p1, c.p2) + distance(c.p2, c.p3);
    double tol = rel_tol * std::max(whole, 1e-300 * poly);
    long budget = 20000;
    return adaptive(c, u0, u1, whole, tol, 0, budget);
}

double curvature_unit(const CubicBezier& c, double u) {
    Vec2 d1 = c.derivative(u), d2 = c.second_derivative(u);
    double v = length(d1);
    if (v == 0) {
        Vec2 d3 = c.third_derivative();
        if (length(d2) == 0 && length(d3) == 0) return 0;
        return kInf;
    }
    return cross(d1, d2) / (v * v * v);
}

double inverse_arc_length_unit(const CubicBezier& c, double s, double len, double rel_tol) {
    if (!(s > 0) || !(len > 0)) return 0;
    if (s >= len) return 1;
    double lo = 0, hi = 1;
    double u = s / len, su = arc_length_unit(c, 0, u, rel_tol);  // s(u), updated incrementally
    double tol = 0.1 * rel_tol * len;
    for (int it = 0; it < 100; ++it) {
        double f = su - s;
        if (std::fabs(f) <= tol) break;
        if (f > 0) hi = u; else lo = u;
        double v = speed_unit(c, u);
        double next = v > 0 ? u - f / v : -1;
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (next == u) break;
        su += next > u ? arc_length_unit(c, u, next, rel_tol) : -arc_length_unit(c, next, u, rel_tol);
        u = next;
        if (hi - lo <= 4 * std::numeric_limits<double>::epsilon()) break;
    }
    return u;
}

double scale_of(const CubicBezier& a, const CubicBezier& b) {
    Rect r = control_bounds(a);
    r.add(control_bounds(b));
    double d = std::hypot(r.width(), r.height());
    return d > 1e-300 ? d : 1e-300;
}

double angle_between(Vec2 a, Vec2 b) { return std::atan2(std::fabs(cross(a, b)), dot(a, b)); }

}  // namespace

// Each public kernel runs on the copy scaled by 2^-k to unit size and scales
// its result back: length is homogeneous of degree 1, curvature of degree −1.
// A result beyond the double range comes back infinite (never after hanging).
double speed(const CubicBezier& c, double u) {
    int k = detail::exponent_of(c);
    return std::ldexp(speed_unit(detail::scaled(c, -k), u), k);
}

double curvature(const CubicBezier& c, double u) {
    int k = detail::exponent_of(c);
    return std::ldexp(curvature_unit(detail::scaled(c, -k), u), -k);
}

double arc_length(const CubicBezier& c, double u0, double u1, double rel_tol) {
    int k = detail::exponent_of(c);
    return std::ldexp(arc_length_unit(detail::scaled(c, -k), u0, u1, rel_tol), k);
}

double inverse_arc_length(const CubicBezier& c, double s, double len, double rel_tol) {
    int k = detail::exponent_of(c);
    return inverse_arc_length_unit(detail::scaled(c, -k), std::ldexp(s, -k), std::ldexp(len, -k), rel_tol);
}

ChainPosition at_parameter(std::size_t n, double t) {
    if (n == 0) return {};
    if (!(t > 0)) return {0, 0};
    if (t >= 1) return {n - 1, 1};
    double x = t * static_cast<double>(n);
    auto k = static_cast<std::size_t>(x);
    if (k >= n) return {n - 1, 1};
    return {k, x - static_cast<double>(k)};
}

double parameter_of(std::size_t n, ChainPosition p) {
    return n == 0 ? 0 : (static_cast<double>(p.segment) + p.u) / static_cast<double>(n);
}

ArcLengthTable::ArcLengthTable(std::span<const CubicBezier> chain, double rel_tol)
    : chain_(chain), cumulative_(chain.size() + 1, 0.0), rel_tol_(rel_tol) {
    // Kahan-compensated running sum: 1e6 segments keep the total to ~1 ulp.
    double sum = 0, carry = 0;
    for (std::size_t k = 0; k < chain.size(); ++k) {
        double y = arc_length(chain[k], 0, 1, rel_tol) - carry;
        double t = sum + y;
        carry = std::isfinite(t) ? (t - sum) - y : 0;  // an overflowed total stays +inf (inf - inf is NaN)
        sum = t;
        cumulative_[k + 1] = sum;
    }
}

double ArcLengthTable::at(ChainPosition p) const {
    if (chain_.empty()) return 0;
    return cumulative_[p.segment] + arc_length(chain_[p.segment], 0, p.u, rel_tol_);
}

ChainPosition ArcLengthTable::locate(double s) const {
    if (chain_.empty()) return {};
    if (!(s > 0)) return {0, 0};
    if (s >= total()) return {chain_.size() - 1, 1};
    // First k with cumulative[k+1] > s; zero-length segments are skipped.
    auto it = std::upper_bound(cumulative_.begin() + 1, cumulative_.end(), s);
    auto k = static_cast<std::size_t>(it - cumulative_.begin()) - 1;
    if (k >= chain_.size()) return {chain_.size() - 1, 1};
    double len = cumulative_[k + 1] - cumulative_[k];
    return {k, inverse_arc_length(chain_[k], s - cumulative_[k], len, rel_tol_)};
}

SampleValues sample_values(const SampleSpec& spec, double total) {
    SampleValues r;
    double end = spec.by == SampleBy::parameter ? 1.0 : total;
    if (!std::isfinite(end)) {
        r.problem = Diagnostic{"the arc length is beyond the double range (about 1.8e308): the coordinates are too large to sample by arc length",
                               "length", -1};
        return r;
    }
    const char* unit = spec.by == SampleBy::parameter ? "parameter" : "arc length";
    if (spec.count) {
        if (*spec.count < 2) {
            r.problem = Diagnostic{"must be at least 2 (both ends are included), got " + std::to_string(*spec.count), "count", -1};
            return r;
        }
        long long n = *spec.count;
        r.values.reserve(static_cast<std::size_t>(n));
        for (long long i = 0; i < n; ++i)
            r.values.push_back(i == n - 1 ? end : end * static_cast<double>(i) / static_cast<double>(n - 1));
    } else if (spec.step) {
        double h = *spec.step;
        if (!(h > 0) || !std::isfinite(h)) {
            r.problem = Diagnostic{"must be a positive number", "step", -1};
            return r;
        }
        double n = std::floor(end / h * (1 + 1e-12));
        if (n > 1e8) {
            r.problem = Diagnostic{"gives more than 10^8 samples", "step", -1};
            return r;
        }
        for (long long i = 0; i <= static_cast<long long>(n); ++i) r.values.push_back(std::min(end, h * static_cast<double>(i)));
    } else {
        for (std::size_t i = 0; i < spec.at.size(); ++i) {
            double v = spec.at[i];
            double slack = 1e-12 * std::max(1.0, end);
            if (!(v >= -slack && v <= end + slack)) {
                r.problem = Diagnostic{std::string(unit) + " " + format_short(v) + " is outside [0, " +
                                           format_short(end) + "]",
                                       "at", static_cast<std::ptrdiff_t>(i)};
                return r;
            }
            r.values.push_back(std::clamp(v, 0.0, end));
        }
    }
    return r;
}

std::vector<Sample> sample_chain(std::span<const CubicBezier> chain, const SampleSpec& spec,
                                 const std::vector<double>& values, const ArcLengthTable& table) {
    std::vector<Sample> out;
    if (chain.empty()) return out;
    out.reserve(values.size());
    const double n = static_cast<double>(chain.size());
    for (double v : values) {
        Sample smp;
        if (spec.by == SampleBy::parameter) {
            smp.pos = at_parameter(chain.size(), v);
            smp.t = v;
            smp.s = table.at(smp.pos);
        } else {
            smp.pos = table.locate(v);
            smp.t = parameter_of(chain.size(), smp.pos);
            smp.s = v;
        }
        const CubicBezier& c = chain[smp.pos.segment];
        smp.point = c.eval(smp.pos.u);
        smp.d1 = n * c.derivative(smp.pos.u);
        smp.kappa = curvature(c, smp.pos.u);
        out.push_back(smp);
    }
    return out;
}

Vec2 end_tangent(const CubicBezier& c, bool at_end) {
    double u = at_end ? 1 : 0;
    Vec2 d = c.derivative(u);
    double scale = distance(c.p0, c.p1) + distance(c.p1, c.p2) + distance(c.p2, c.p3);
    double eps = 1e-15 * scale;
    if (length(d) > eps) return d;
    // Q'(u) ≈ Q''(1)(u - 1) near the end: motion along -Q''(1); along +Q''(0) at the start.
    Vec2 d2 = c.second_derivative(u);
    if (length(d2) > eps) return at_end ? -d2 : d2;
    return c.third_derivative();  // Q' ≈ Q'''(u - u0)²/2: along Q''' at both ends
}

std::string Joint::label() const {
    if (!c0) return "none";
    if (c2) return "C2";
    if (c1) return g2 ? "C1 G2" : "C1";
    if (g2) return "G2";
    if (g1) return "G1";
    return "C0";
}

Joint classify_joint(const CubicBezier& a, const CubicBezier& b, const ContinuityTolerance& tol) {
    Joint j;
    double scale = scale_of(a, b);
    j.gap = distance(a.p3, b.p0);
    j.c0 = j.gap <= tol.position * scale;
    if (!j.c0) return j;
    Vec2 da = a.derivative(1), db = b.derivative(0);
    Vec2 sa = a.second_derivative(1), sb = b.second_derivative(0);
    double v1 = std::max({length(da), length(db), tol.position * scale});
    j.c1 = length(da - db) <= tol.derivative * v1;
    double v2 = std::max({length(sa), length(sb), length(da), length(db)});
    j.c2 = j.c1 && length(sa - sb) <= tol.derivative * v2;
    Vec2 ta = end_tangent(a, true), tb = end_tangent(b, false);
    j.angle = (length(ta) > 0 && length(tb) > 0) ? angle_between(ta, tb) : 0;
    j.g1 = j.angle <= tol.angle;
    j.kappa_a = curvature(a, 1);
    j.kappa_b = curvature(b, 0);
    if (j.g1 && std::isfinite(j.kappa_a) && std::isfinite(j.kappa_b)) {
        double k = std::max({std::fabs(j.kappa_a), std::fabs(j.kappa_b), 1 / scale});
        j.g2 = std::fabs(j.kappa_a - j.kappa_b) <= tol.curvature * k;
    }
    if (j.c2) j.g2 = j.g1;  // C2 with a regular joint implies G2
    return j;
}

std::vector<ChainJoint> classify_joints(std::span<const CubicBezier> subpath, bool closed,
                                        const ContinuityTolerance& tol) {
    std::vector<ChainJoint> out;
    const std::size_t n = subpath.size();
    for (std::size_t k = 0; k + 1 < n; ++k) out.push_back({k, k + 1, classify_joint(subpath[k], subpath[k + 1], tol)});
    if (closed && n > 1) out.push_back({n - 1, 0, classify_joint(subpath[n - 1], subpath[0], tol)});
    return out;
}

std::string_view continuity_name(Continuity c) {
    switch (c) {
    case Continuity::C0: return "C0";
    case Continuity::G1: return "G1";
    case Continuity::C1: return "C1";
    case Continuity::G2: return "G2";
    case Continuity::C2: return "C2";
    }
    return "?";
}

bool meets(const Joint& j, Continuity c) {
    switch (c) {
    case Continuity::C0: return j.c0;
    case Continuity::G1: return j.g1;
    case Continuity::C1: return j.c1;
    case Continuity::G2: return j.g2;
    case Continuity::C2: return j.c2;
    }
    return false;
}

CurvatureExtreme max_curvature(std::span<const CubicBezier> chain) {
    CurvatureExtreme best;
    double best_abs = -1;
    constexpr int kSamples = 64;
    for (std::size_t k = 0; k < chain.size(); ++k) {
        const int e = detail::exponent_of(chain[k]);
        const CubicBezier c = detail::scaled(chain[k], -e);  // |κ| of the unit copy; scaled back below
        double vals[kSamples + 1];
        int arg = 0;
        for (int i = 0; i <= kSamples; ++i) {
            vals[i] = std::fabs(curvature_unit(c, static_cast<double>(i) / kSamples));
            if (vals[i] > vals[arg]) arg = i;
        }
        double u = static_cast<double>(arg) / kSamples, value = vals[arg];
        if (std::isfinite(value)) {
            // Golden-section search for the maximum of |κ| around the best sample.
            double lo = std::max(0.0, u - 1.0 / kSamples), hi = std::min(1.0, u + 1.0 / kSamples);
            const double g = 0.5 * (std::sqrt(5.0) - 1);
            double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
            double f1 = std::fabs(curvature_unit(c, x1)), f2 = std::fabs(curvature_unit(c, x2));
            for (int it = 0; it < 80 && hi - lo > 1e-15; ++it) {
                if (f1 > f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = std::fabs(curvature_unit(c, x1)); }
                else { lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = std::fabs(curvature_unit(c, x2)); }
            }
            double um = 0.5 * (lo + hi), fm = std::fabs(curvature_unit(c, um));
            if (fm > value) { u = um; value = fm; }
        }
        value = std::ldexp(value, -e);  // in the chain's units, to compare segments
        if (value > best_abs) {
            best_abs = value;
            best.pos = {k, u};
            best.point = chain[k].eval(u);
            best.kappa = curvature(chain[k], u);
        }
    }
    return best;
}

Rect tight_bounds(std::span<const CubicBezier> chain) {
    Rect r;
    for (const auto& c : chain) r.add(tight_bounds(c));
    return r;
}

Rect control_bounds(std::span<const CubicBezier> chain) {
    Rect r;
    for (const auto& c : chain) r.add(control_bounds(c));
    return r;
}

FunctionCheck check_function_of_x(std::span<const CubicBezier> chain) {
    FunctionCheck r;
    if (chain.empty()) { r.reason = "the curve has no segments"; return r; }
    double x0 = chain.front().p0.x, x1 = chain.back().p3.x;
    if (x1 == x0) { r.reason = "x is the same at both ends, so x cannot be monotone"; return r; }
    r.direction = x1 > x0 ? 1 : -1;
    const double dir = r.direction;
    for (std::size_t k = 0; k < chain.size(); ++k) {
        const CubicBezier& c = chain[k];
        // A gap between subpaths must not step back either.
        if (k > 0 && dir * (c.p0.x - chain[k - 1].p3.x) < 0) {
            r.segment = k;
            r.reason = "segment " + std::to_string(k + 1) + " starts behind the end of the one before";
            return r;
        }
        // dir·x'(u)/3 = a(1-u)² + 2b·u(1-u) + c·u² in Bernstein form.
        double a = dir * (c.p1.x - c.p0.x), b = dir * (c.p2.x - c.p1.x), e = dir * (c.p3.x - c.p2.x);
        double eps = 1e-12 * (std::fabs(a) + std::fabs(b) + std::fabs(e));
        auto dx = [&](double u) { return a * (1 - u) * (1 - u) + 2 * b * u * (1 - u) + e * u * u; };
        double first_bad = -1;
        if (a < -eps) first_bad = 0;
        else {
            double roots[2];
            double aa = a - 2 * b + e, bb = 2 * (b - a);
            int n = detail::quadratic_roots(aa, bb, a, 0.0, 1.0, roots);
            // The vertex of the parabola is where the minimum of dx can sit.
            double vertex = aa > 0 ? -bb / (2 * aa) : -1;
            if (vertex > 0 && vertex < 1 && dx(vertex) < -eps) {
                first_bad = vertex;
                for (int i = 0; i < n; ++i) if (roots[i] < vertex) { first_bad = roots[i]; break; }
            } else if (e < -eps) {
                first_bad = n > 0 ? roots[n - 1] : 1;
            }
        }
        if (first_bad >= 0) {
            r.segment = k;
            r.u = first_bad;
            r.reason = std::string("x turns back in segment ") + std::to_string(k + 1) + " (x " +
                       (dir > 0 ? "increases" : "decreases") + " from end to end but " +
                       (dir > 0 ? "decreases" : "increases") + " there)";
            return r;
        }
    }
    r.is_function = true;
    return r;
}

ThetaValues solve_theta(std::span<const CubicBezier> chain, const FunctionCheck& check, std::span<const double> ts) {
    ThetaValues r;
    const double dir = check.direction;
    double xa = chain.front().p0.x, xb = chain.back().p3.x;
    double lo_x = std::min(xa, xb), hi_x = std::max(xa, xb);
    for (std::size_t i = 0; i < ts.size(); ++i) {
        double t = ts[i];
        double slack = 1e-12 * std::max(1.0, hi_x - lo_x);
        if (!(t >= lo_x - slack && t <= hi_x + slack)) {
            r.problem = Diagnostic{"t = " + format_short(t) + " is outside the curve's x range [" +
                                       format_short(lo_x) + ", " + format_short(hi_x) + "]",
                                   "at", static_cast<std::ptrdiff_t>(i)};
            return r;
        }
        // The segment whose end x first reaches t (ends are monotone in x).
        std::size_t k = 0;
        {
            std::size_t lo = 0, hi = chain.size() - 1;
            while (lo < hi) {
                std::size_t mid = (lo + hi) / 2;
                if (dir * (chain[mid].p3.x - t) >= 0) hi = mid; else lo = mid + 1;
            }
            k = lo;
        }
        const CubicBezier& c = chain[k];
        // Safeguarded Newton on x(u) - t in a bracket where dir·(x - t) changes sign.
        double lo = 0, hi = 1, u = 0.5;
        double span = std::fabs(c.p3.x - c.p0.x);
        if (span > 0) u = std::clamp((t - c.p0.x) / (c.p3.x - c.p0.x), 0.0, 1.0);
        for (int it = 0; it < 200; ++it) {
            double f = dir * (c.eval(u).x - t);
            if (f == 0) break;
            if (f > 0) hi = u; else lo = u;
            double d = dir * c.derivative(u).x;
            double next = d > 0 ? u - f / d : -1;
            if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
            if (next == u || hi - lo <= 2 * std::numeric_limits<double>::epsilon()) { u = next; break; }
            u = next;
        }
        r.samples.push_back({t, c.eval(u).y, {k, u}});
    }
    return r;
}

}  // namespace splice
