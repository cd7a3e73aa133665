#include <splice/basis.hpp>

#include <splice/ascii.hpp>
#include <splice/ends.hpp>

#include <splice/nurbs.hpp>

#include "basis_internal.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace splice {
namespace {

using detail::JointKeeper;

// ---- window matrices, in the notes' orientation (rows V, columns P) ----

// bezier-spline of degree d: pieces of d+1 points sharing joints, elevated
// exactly to cubics. Degree 1 (P0,P1):    V = [3 0; 2 1; 1 2; 0 3] / 3
//                    Degree 2 (P0,P1,P2): V = [3 0 0; 1 2 0; 0 2 1; 0 0 3] / 3
//                    Degree 3:            identity.
WindowMatrix bezier_spline_matrix(const BasisParams& p) {
    WindowMatrix m;
    m.size = p.degree + 1;
    m.step = p.degree;
    switch (p.degree) {
    case 1: {
        const double n[4][2] = {{3, 0}, {2, 1}, {1, 2}, {0, 3}};
        for (int r = 0; r < 4; ++r) for (int c = 0; c < 2; ++c) m.n[r][c] = n[r][c];
        m.denominator = 3;
        break;
    }
    case 2: {
        const double n[4][3] = {{3, 0, 0}, {1, 2, 0}, {0, 2, 1}, {0, 0, 3}};
        for (int r = 0; r < 4; ++r) for (int c = 0; c < 3; ++c) m.n[r][c] = n[r][c];
        m.denominator = 3;
        break;
    }
    default:
        for (int r = 0; r < 4; ++r) m.n[r][r] = 1;
        m.denominator = 1;
    }
    return m;
}

// Catmull-Rom with tension τ (the notes' "Tension control"; E. Catmull and
// R. Rom, "A class of local interpolating splines", 1974):
//   V0 = P1, V1 = P1 + τ/3 (P2 − P0), V2 = P2 − τ/3 (P3 − P1), V3 = P2
//   N = [0 3 0 0; −τ 3 τ 0; 0 τ 3 −τ; 0 0 3 0], denominator 3.
WindowMatrix catmull_rom_matrix(const BasisParams& p) {
    const double t = p.tension;
    WindowMatrix m;
    const double n[4][4] = {{0, 3, 0, 0}, {-t, 3, t, 0}, {0, t, 3, -t}, {0, 0, 3, 0}};
    for (int r = 0; r < 4; ++r) for (int c = 0; c < 4; ++c) m.n[r][c] = n[r][c];
    m.denominator = 3;
    return m;
}

// Uniform cubic B-spline from de Boor points (the notes' M_B-spline):
//   N = [1 4 1 0; 0 4 2 0; 0 2 4 0; 0 1 4 1], denominator 6.
WindowMatrix bspline_matrix(const BasisParams&) {
    WindowMatrix m;
    const double n[4][4] = {{1, 4, 1, 0}, {0, 4, 2, 0}, {0, 2, 4, 0}, {0, 1, 4, 1}};
    for (int r = 0; r < 4; ++r) for (int c = 0; c < 4; ++c) m.n[r][c] = n[r][c];
    m.denominator = 6;
    return m;
}

// Kochanek-Bartels (TCB) with the notes' tension τ, continuity c and bias b
// (D. Kochanek and R. Bartels, "Interpolating splines with local tension,
// continuity, and bias control", SIGGRAPH 1984).
// Outgoing tangent at P1 and incoming tangent at P2 (classic tension T = 1 − 2τ,
// so 1 − T = 2τ and c = b = 0 is Catmull-Rom with tension τ):
//   D1⁺ = τ[(1+b)(1+c)(P1 − P0) + (1−b)(1−c)(P2 − P1)]
//   D2⁻ = τ[(1+b)(1−c)(P2 − P1) + (1−b)(1+c)(P3 − P2)]
//   V1 = P1 + D1⁺/3, V2 = P2 − D2⁻/3; denominator 3.
WindowMatrix kochanek_bartels_matrix(const BasisParams& p) {
    const double t = p.tension, c = p.continuity, b = p.bias;
    const double a1 = t * (1 + b) * (1 + c), b1 = t * (1 - b) * (1 - c);  // D1⁺ weights of (P1−P0), (P2−P1)
    const double a2 = t * (1 + b) * (1 - c), b2 = t * (1 - b) * (1 + c);  // D2⁻ weights of (P2−P1), (P3−P2)
    WindowMatrix m;
    const double n[4][4] = {{0, 3, 0, 0}, {-a1, 3 + a1 - b1, b1, 0}, {0, a2, 3 - a2 + b2, -b2}, {0, 0, 3, 0}};
    for (int r = 0; r < 4; ++r) for (int k = 0; k < 4; ++k) m.n[r][k] = n[r][k];
    m.denominator = 3;
    return m;
}

// Catmull-Rom with knot spacing |Pᵢ₊₁ − Pᵢ|^α (P. Barry and R. Goldman, "A
// recursive evaluation algorithm for a class of Catmull-Rom splines",
// SIGGRAPH 1988; α = 0.5 is
// centripetal, free of cusps and self-intersections within a segment). With
// dᵢ = |Pᵢ₊₁ − Pᵢ|^α, the tangents of segment P1→P2 in its own parameter are
//   m1 = d1 [(P1 − P0)/d0 − (P2 − P0)/(d0 + d1) + (P2 − P1)/d1]
//   m2 = d1 [(P2 − P1)/d1 − (P3 − P1)/(d1 + d2) + (P3 − P2)/d2]
// scaled by 2τ (τ = 0.5: the curve itself). A zero-length end chord (a
// repeated end point) borrows the middle chord's length, which reproduces the
// uniform spline's end; a zero middle chord is a point.
CubicBezier alpha_window(const Vec2* P, double alpha, double tau) {
    double d0 = std::pow(distance(P[0], P[1]), alpha), d1 = std::pow(distance(P[1], P[2]), alpha),
           d2 = std::pow(distance(P[2], P[3]), alpha);
    if (d1 == 0) return {P[1], P[1], P[2], P[2]};
    if (d0 == 0) d0 = d1;
    if (d2 == 0) d2 = d1;
    Vec2 m1 = d1 * ((P[1] - P[0]) / d0 - (P[2] - P[0]) / (d0 + d1) + (P[2] - P[1]) / d1);
    Vec2 m2 = d1 * ((P[2] - P[1]) / d1 - (P[3] - P[1]) / (d1 + d2) + (P[3] - P[2]) / d2);
    double s = 2 * tau / 3;
    return {P[1], P[1] + s * m1, P[2] - s * m2, P[2]};
}

// "3k+1 points (4, 7, 10, …)", or closed "3k points (3, 6, 9, …)", for a window stepping by d.
std::string count_rule(const WindowMatrix& m, bool closed) {
    int d = m.step;
    if (closed) return std::to_string(d) + "k points (" + std::to_string(d) + ", " + std::to_string(2 * d) + ", " +
                       std::to_string(3 * d) + ", …)";
    return std::to_string(d) + "k+1 points (" + std::to_string(d + 1) + ", " + std::to_string(2 * d + 1) + ", " +
           std::to_string(3 * d + 1) + ", …)";
}

// The generic window converter. Open curves stream: memory is one window.
// Closed curves keep their points: the first segment's window wraps around
// to the last point, which is known only at the end.
class WindowConverter final : public Converter {
public:
    WindowConverter(const BasisSpec& spec, const BasisParams& p, SegmentSink& sink, double alpha = 0)
        : spec_(spec), m_(spec.matrix(p)), alpha_(alpha), tension_(p.tension), closed_(p.closed),
          repeats_(p.ends == Ends::interpolate && !p.closed ? spec.end_repeats : 0),
          emit_(sink, m_.size == 2 && m_.step == 1 && spec.end_repeats == 0) {}

    MaybeDiagnostic push(std::span<const double> r) override {
        Vec2 p{r[0], r[1]};
        if (closed_) {
            points_.push_back(p);
            ++n_;
            return std::nullopt;
        }
        if (n_ == 0)
            for (int i = 0; i < repeats_; ++i)
                if (auto d = push_sequence(p)) return d;
        last_ = p;
        ++n_;
        return push_sequence(p);
    }

    MaybeDiagnostic finish() override {
        if (closed_) return finish_closed();
        long long min = std::max<long long>(2, m_.size - 2LL * repeats_);
        if (n_ < min) return too_few(min);
        for (int i = 0; i < repeats_; ++i)
            if (auto d = push_sequence(last_)) return d;
        if ((seq_ - m_.size) % m_.step != 0)
            return Diagnostic{std::string(spec_.name) + " of degree " + std::to_string(m_.step) + " needs " +
                                  count_rule(m_, false) + ", got " + std::to_string(n_),
                              "", -1};
        return std::nullopt;
    }

private:
    MaybeDiagnostic too_few(long long min) const {
        return Diagnostic{std::string(spec_.name) + (closed_ ? " (closed)" : "") + " needs at least " +
                              std::to_string(min) + " points, got " + std::to_string(n_),
                          "", -1};
    }

    // Appends one point of the padded sequence and emits a window when one is complete.
    MaybeDiagnostic push_sequence(Vec2 p) {
        ring_[static_cast<unsigned long long>(seq_) % 4] = p;
        ++seq_;
        // (No division for the common step of 1: a 64-bit idiv per point.)
        if (seq_ < m_.size || (m_.step != 1 && (seq_ - m_.size) % m_.step != 0)) return std::nullopt;
        Vec2 w[4];
        for (int j = 0; j < m_.size; ++j) w[j] = ring_[static_cast<unsigned long long>(seq_ - m_.size + j) % 4];
        std::ptrdiff_t first_point = std::max<long long>(0, seq_ - m_.size - repeats_);
        return emit_.emit(window(w), first_point);
    }

    MaybeDiagnostic finish_closed() {
        long long n = n_;
        long long min = m_.step == 1 ? 3 : m_.step;
        if (n < min) return too_few(min);
        if (n % m_.step != 0)
            return Diagnostic{std::string(spec_.name) + " (closed) of degree " + std::to_string(m_.step) + " needs " +
                                  count_rule(m_, true) + ", got " + std::to_string(n),
                              "", -1};
        long long segments = n / m_.step;
        for (long long i = 0; i < segments; ++i) {
            Vec2 w[4];
            long long start = i * m_.step + spec_.closed_offset;
            for (int j = 0; j < m_.size; ++j) w[j] = points_[static_cast<size_t>(((start + j) % n + n) % n)];
            CubicBezier c = window(w);
            std::ptrdiff_t at = static_cast<std::ptrdiff_t>(((start % n) + n) % n);
            auto d = i + 1 == segments ? emit_.emit_last(c, at) : emit_.emit(c, at);
            if (d) return d;
        }
        return std::nullopt;
    }

    CubicBezier window(const Vec2* w) const { return alpha_ == 0 ? apply_window(m_, w) : alpha_window(w, alpha_, tension_); }

    const BasisSpec& spec_;
    WindowMatrix m_;
    double alpha_, tension_;
    bool closed_;
    int repeats_;
    JointKeeper emit_;
    Vec2 ring_[4];
    long long seq_ = 0;  // points of the padded sequence so far
    long long n_ = 0;    // input points so far
    Vec2 last_{};
    std::vector<Vec2> points_;  // closed only
};

std::unique_ptr<Converter> make_catmull_rom(const BasisSpec& spec, const BasisParams& p, SegmentSink& sink) {
    return std::make_unique<WindowConverter>(spec, p, sink, p.alpha);
}

// bspline: the uniform cubic window rule unless a degree other than 3 or knots are given.
std::unique_ptr<Converter> make_bspline(const BasisSpec& spec, const BasisParams& p, SegmentSink& sink) {
    if (p.degree == 3 && p.knots.empty()) return std::make_unique<WindowConverter>(spec, p, sink);
    return detail::make_nurbs(spec, p, sink);
}

MaybeDiagnostic check_catmull_rom(const BasisParams& p) {
    if (!(p.alpha >= 0 && p.alpha <= 1))
        return Diagnostic{"alpha must be between 0 (uniform) and 1 (chordal), 0.5 is centripetal", "alpha", -1};
    return std::nullopt;
}

// ---- what each row promises at its joints (BasisSpec::continuity) ----

// A chain of pieces sharing end points and nothing else.
Continuity c0(const BasisParams&) { return Continuity::C0; }
// One curve, cut into fitted cubics (fit_curve.hpp: the pieces keep the curve's
// tangent directions at every cut).
Continuity fitted(const BasisParams&) { return Continuity::G1; }
// Points with their tangents: both sides of a joint use the same tangent.
Continuity hermite(const BasisParams&) { return Continuity::C1; }
// The interpolating spline is C2 by construction (interpolate.hpp).
Continuity c2(const BasisParams&) { return Continuity::C2; }

// Uniform Catmull-Rom: both sides of the joint at Pᵢ take τ(Pᵢ₊₁ − Pᵢ₋₁), C1.
// Non-uniform (α > 0, Barry–Goldman): the tangent at Pᵢ has one direction, but
// each segment scales it by its own chord's |ΔP|^α, so G1 only. τ = 0 makes
// every tangent vanish: C1 with stationary joints (corners), for any α.
Continuity catmull_rom(const BasisParams& p) {
    return p.alpha > 0 && p.tension != 0 ? Continuity::G1 : Continuity::C1;
}

// Kochanek–Bartels: the incoming and outgoing tangents at Pᵢ differ unless
// c = 0 (or τ = 0, both vanish): C1, else C0 (Kochanek & Bartels 1984, the
// continuity parameter "introduces a kink").
Continuity kochanek_bartels(const BasisParams& p) {
    return p.continuity == 0 || p.tension == 0 ? Continuity::C1 : Continuity::C0;
}

// The uniform cubic window is C2; other degrees and knots: the knot rule.
Continuity bspline(const BasisParams& p) {
    if (p.degree == 3 && p.knots.empty()) return Continuity::C2;
    return detail::knot_continuity(p, false);
}
Continuity nurbs(const BasisParams& p) { return detail::knot_continuity(p, true); }

// The Catmull-Rom rows (one rule, two names): a window of four points that
// passes through its middle two, each end point repeated once under `ends
// interpolate`; closed, segment i starts at point i (the window one before).
constexpr BasisSpec catmull_rom_row(std::string_view name, std::string_view summary) {
    return {.name = name,
            .summary = summary,
            .continuity = catmull_rom,
            .interpolating = true,
            .end_repeats = 1,
            .closed_offset = -1,
            .matrix = catmull_rom_matrix,
            .make = make_catmull_rom,
            .check = check_catmull_rom};
}

// The table, in --help order.
constexpr BasisSpec kBases[] = {
    {.name = "bezier",
     .summary = "one Bézier curve, degree = points − 1 (1 to 64); above 3 fitted by cubics within the tolerance",
     .continuity = fitted,
     .closable = false,
     .make = detail::make_bezier},
    {.name = "bezier-spline",
     .summary = "C0 chain of Bézier pieces sharing joints: 3k+1 points (degree 3), 3k closed",
     .continuity = c0,
     .degrees = {1, 3},
     .matrix = bezier_spline_matrix},
    catmull_rom_row("catmull-rom",
                    "C1 interpolating spline with tension τ (`tension`, default 0.5) and knot spacing `alpha`"),
    catmull_rom_row("cardinal", "catmull-rom with any tension τ: tangents τ(Pᵢ₊₁ − Pᵢ₋₁); `alpha` as catmull-rom"),
    {.name = "kochanek-bartels",
     .summary = "interpolating TCB spline: `tension` τ, `continuity` c, `bias` b (C1 when c = 0)",
     .continuity = kochanek_bartels,
     .interpolating = true,
     .end_repeats = 1,
     .closed_offset = -1,
     .matrix = kochanek_bartels_matrix},
    {.name = "bspline",
     .summary = "C2 uniform cubic B-spline from de Boor points; any `degree` and `knots` (non-uniform)",
     .continuity = bspline,
     .degrees = {1, kMaxDegree},
     .end_repeats = 2,
     .closed_offset = -1,
     .matrix = bspline_matrix,
     .make = make_bspline,
     .check = detail::check_knot_params},
    {.name = "interpolating",
     .summary = "C2 interpolating cubic spline through every point (global solve); `ends` natural, clamped, "
                "not-a-knot",
     .continuity = c2,
     .interpolating = true,
     .ends = kSplineEnds,
     .make = detail::make_interpolating,
     .check = detail::check_interpolating},
    {.name = "hermite",
     .summary = "C1 points with tangents, `x y dx dy` per line (the Hermite-to-Bézier matrix)",
     .continuity = hermite,
     .interpolating = true,
     .columns = 4,
     .make = detail::make_hermite},
    {.name = "nurbs",
     .summary = "non-uniform rational B-spline: `degree`, `knots`, weights as `x y w`; fitted by cubics within the tolerance",
     .continuity = nurbs,
     .columns = 3,
     .weighted = true,
     .degrees = {1, kMaxDegree},
     .make = detail::make_nurbs,
     .check = detail::check_knot_params},
    {.name = "rational-bezier",
     .summary = "one rational Bézier curve, `x y w` per line, degree = points − 1; fitted by cubics within the tolerance",
     .continuity = fitted,
     .columns = 3,
     .weighted = true,
     .closable = false,
     .make = detail::make_rational_bezier},
};

}  // namespace

namespace {

// The numerators (3·P1, 4·B1, …) overflow before the result does when the
// points are near the double range (a line between ±1e308). Scaling by a
// power of two is exact, so the row is recomputed at 1/64 scale and scaled
// back; a result that is still not finite is a real overflow.
Vec2 apply_row_scaled(const WindowMatrix& m, int r, const Vec2* w) {
    double x = 0, y = 0;
    for (int j = 0; j < m.size; ++j) {
        x += m.n[r][j] * std::ldexp(w[j].x, -6);
        y += m.n[r][j] * std::ldexp(w[j].y, -6);
    }
    return {std::ldexp(x / m.denominator, 6), std::ldexp(y / m.denominator, 6)};
}

}  // namespace

namespace {

// The rows of a window of N points (N = 0: m.size, known at run time). The
// common windows get their loops unrolled; the operations and their order are
// the same for every N, so the results are too, bit for bit.
template <int N>
CubicBezier apply_window_of(const WindowMatrix& m, const Vec2* w) {
    const int size = N > 0 ? N : m.size;
    Vec2 v[4];
    for (int r = 0; r < 4; ++r) {
        // Every row is affine (WindowMatrix): a row whose points are all the
        // same point (one entry, or a repeated end point) copies it exactly.
        int first = -1;
        bool same = true;
        for (int j = 0; j < size; ++j) {
            if (m.n[r][j] == 0) continue;
            if (first < 0) first = j;
            else same = same && w[j] == w[first];
        }
        if (first >= 0 && same) {
            v[r] = w[first];
            continue;
        }
        double x = 0, y = 0;
        for (int j = 0; j < size; ++j) {
            x += m.n[r][j] * w[j].x;
            y += m.n[r][j] * w[j].y;
        }
        v[r] = m.denominator == 1 ? Vec2{x, y} : Vec2{x / m.denominator, y / m.denominator};
        if (!is_finite(v[r])) v[r] = apply_row_scaled(m, r, w);
    }
    return {v[0], v[1], v[2], v[3]};
}

}  // namespace

CubicBezier apply_window(const WindowMatrix& m, const Vec2* w) {
    switch (m.size) {
    case 4: return apply_window_of<4>(m, w);
    case 2: return apply_window_of<2>(m, w);
    default: return apply_window_of<0>(m, w);
    }
}

std::span<const BasisSpec> bases() { return kBases; }

const BasisSpec* find_basis(std::string_view name) {
    for (const auto& b : kBases)
        if (ascii_iequals(b.name, name)) return &b;
    return nullptr;
}

std::string basis_names() {
    std::string s;
    for (const auto& b : kBases) {
        if (!s.empty()) s += ", ";
        s += b.name;
    }
    return s;
}

namespace {

// The end rules in `set` as text: "a, b and c" (or "or"). Interpolate is not
// named where natural is in the set too (it is natural's default spelling there).
std::string ends_text(unsigned set, std::string_view last_joint) {
    std::vector<std::string_view> names;
    for (const auto& [name, e] : kEndsChoices)
        if ((set & ends_bit(e)) && !(e == Ends::interpolate && (set & ends_bit(Ends::natural)))) names.push_back(name);
    std::string s;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i > 0) s += i + 1 == names.size() ? std::string(" ") + std::string(last_joint) + " " : std::string(", ");
        s += names[i];
    }
    return s;
}

// Refusing an end rule: when one other row takes the rules this row refuses,
// say which ("… are for the interpolating basis; bspline takes interpolate or
// free"), else what this row takes.
Diagnostic refuse_ends(const BasisSpec& spec, Ends e) {
    const BasisSpec* taker = nullptr;
    int takers = 0;
    for (const auto& b : kBases)
        if (b.ends & ends_bit(e)) taker = &b, ++takers;
    const std::string name(spec.name);
    if (takers == 1)
        return Diagnostic{"ends " + ends_text(~spec.ends & taker->ends, "and") + " are for the " +
                              std::string(taker->name) + " basis; " + name + " takes " + ends_text(spec.ends, "or"),
                          "ends", -1};
    return Diagnostic{name + " ends must be " + ends_text(spec.ends, "or"), "ends", -1};
}

// A short range is listed ("bezier-spline degree must be 1, 2 or 3"), a long one bounded.
Diagnostic refuse_degree(const BasisSpec& spec, int degree) {
    const DegreeRange r = spec.degrees;
    std::string got = ", got " + std::to_string(degree);
    if (r.max - r.min > 2)
        return Diagnostic{"degree must be between " + std::to_string(r.min) + " and " + std::to_string(r.max) + got,
                          "degree", -1};
    std::string list;
    for (int d = r.min; d <= r.max; ++d)
        list += (d == r.min ? "" : d == r.max ? " or " : ", ") + std::to_string(d);
    return Diagnostic{std::string(spec.name) + " degree must be " + list + got, "degree", -1};
}

}  // namespace

MaybeDiagnostic validate(const BasisSpec& spec, const BasisParams& p) {
    if (!std::isfinite(p.tension)) return Diagnostic{"tension must be a finite number", "tension", -1};
    if (!std::isfinite(p.continuity)) return Diagnostic{"continuity must be a finite number", "continuity", -1};
    if (!std::isfinite(p.bias)) return Diagnostic{"bias must be a finite number", "bias", -1};
    if (!(p.tolerance >= 0) || !std::isfinite(p.tolerance))
        return Diagnostic{"tolerance must be a positive number", "tolerance", -1};
    const DegreeRange r = spec.degrees;
    if (r.max > 0 && (p.degree < r.min || p.degree > r.max)) return refuse_degree(spec, p.degree);
    if (p.closed && !spec.closable) return Diagnostic{std::string(spec.name) + " cannot be closed", "closed", -1};
    if (!(spec.ends & ends_bit(p.ends))) return refuse_ends(spec, p.ends);
    if (spec.check) return spec.check(p);
    return std::nullopt;
}

std::unique_ptr<Converter> make_converter(const BasisSpec& spec, const BasisParams& p, SegmentSink& sink) {
    if (spec.make) return spec.make(spec, p, sink);
    return std::make_unique<WindowConverter>(spec, p, sink);
}

}  // namespace splice
