#include <splice/basis.hpp>

#include "basis_internal.hpp"

#include <algorithm>
#include <cctype>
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

// Catmull-Rom with tension τ (the notes' "Tension control"):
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

// Kochanek-Bartels (TCB) with the notes' tension τ, continuity c and bias b.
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

// Catmull-Rom with knot spacing |Pᵢ₊₁ − Pᵢ|^α (Barry–Goldman; α = 0.5 is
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

std::string count_rule(const BasisSpec& spec, const WindowMatrix& m, bool closed) {
    int d = m.step;
    if (closed) return std::to_string(d) + "k points (" + std::to_string(d) + ", " + std::to_string(2 * d) + ", " +
                       std::to_string(3 * d) + ", …)";
    (void)spec;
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
                                  count_rule(spec_, m_, false) + ", got " + std::to_string(n_),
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
        ring_[seq_ % 4] = p;
        ++seq_;
        if (seq_ < m_.size || (seq_ - m_.size) % m_.step != 0) return std::nullopt;
        Vec2 w[4];
        for (int j = 0; j < m_.size; ++j) w[j] = ring_[(seq_ - m_.size + j) % 4];
        std::ptrdiff_t first_point = std::max<long long>(0, seq_ - m_.size - repeats_);
        return emit_.emit(window(w), first_point);
    }

    MaybeDiagnostic finish_closed() {
        long long n = n_;
        long long min = m_.step == 1 ? 3 : m_.step;
        if (n < min) return too_few(min);
        if (n % m_.step != 0)
            return Diagnostic{std::string(spec_.name) + " (closed) of degree " + std::to_string(m_.step) + " needs " +
                                  count_rule(spec_, m_, true) + ", got " + std::to_string(n),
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

// The table. Columns: name, summary, continuity, interpolating, columns,
// end_repeats, closed_offset, closable, matrix, make, weighted, check.
const BasisSpec kBases[] = {
    {"bezier", "one Bézier curve, degree = points − 1 (1 to 64); above 3 fitted within --tolerance", 0, false, 2, 0,
     0, false, nullptr, detail::make_bezier},
    {"bezier-spline", "C0 chain of Bézier pieces sharing joints: 3k+1 points (degree 3), 3k closed", 0, false, 2, 0, 0,
     true, bezier_spline_matrix, nullptr},
    {"catmull-rom", "C1 interpolating spline with tension τ (`tension`, default 0.5) and knot spacing `alpha`", 1, true,
     2, 1, -1, true, catmull_rom_matrix, make_catmull_rom, false, check_catmull_rom},
    {"cardinal", "catmull-rom with any tension τ: tangents τ(Pᵢ₊₁ − Pᵢ₋₁); `alpha` as catmull-rom", 1, true, 2, 1, -1,
     true, catmull_rom_matrix, make_catmull_rom, false, check_catmull_rom},
    {"kochanek-bartels", "interpolating TCB spline: `tension` τ, `continuity` c, `bias` b (C1 when c = 0)", 0, true, 2,
     1, -1, true, kochanek_bartels_matrix, nullptr},
    {"bspline", "C2 uniform cubic B-spline from de Boor points; any `degree` and `knots` (non-uniform)", 2, false, 2,
     2, -1, true, bspline_matrix, make_bspline, false, detail::check_nurbs_params},
    {"interpolating", "C2 interpolating cubic spline through every point (global solve); `ends` natural, clamped, "
                      "not-a-knot",
     2, true, 2, 0, 0, true, nullptr, detail::make_interpolating, false, detail::check_interpolating},
    {"hermite", "C1 points with tangents, `x y dx dy` per line (the Hermite-to-Bézier matrix)", 1, true, 4, 0, 0, true,
     nullptr, detail::make_hermite},
    {"nurbs", "non-uniform rational B-spline: `degree`, `knots`, weights as `x y w`; fitted within --tolerance", 0,
     false, 3, 0, 0, true, nullptr, detail::make_nurbs, true, detail::check_nurbs_params},
    {"rational-bezier", "one rational Bézier curve, `x y w` per line, degree = points − 1; fitted within --tolerance",
     0, false, 3, 0, 0, false, nullptr, detail::make_rational_bezier, true},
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

CubicBezier apply_window(const WindowMatrix& m, const Vec2* w) {
    Vec2 v[4];
    for (int r = 0; r < 4; ++r) {
        // A row with one entry equal to the denominator copies that point
        // exactly; so does an affine row whose points are all the same.
        int first = -1;
        bool same = true;
        for (int j = 0; j < m.size; ++j) {
            if (m.n[r][j] == 0) continue;
            if (first < 0) first = j;
            else same = same && w[j] == w[first];
        }
        if (first >= 0 && same && (m.affine || m.n[r][first] == m.denominator)) {
            v[r] = w[first];
            continue;
        }
        double x = 0, y = 0;
        for (int j = 0; j < m.size; ++j) {
            x += m.n[r][j] * w[j].x;
            y += m.n[r][j] * w[j].y;
        }
        v[r] = m.denominator == 1 ? Vec2{x, y} : Vec2{x / m.denominator, y / m.denominator};
        if (!is_finite(v[r])) v[r] = apply_row_scaled(m, r, w);
    }
    return {v[0], v[1], v[2], v[3]};
}

std::span<const BasisSpec> bases() { return kBases; }

const BasisSpec* find_basis(std::string_view name) {
    for (const auto& b : kBases) {
        if (b.name.size() != name.size()) continue;
        bool same = true;
        for (size_t i = 0; i < name.size() && same; ++i)
            same = std::tolower(static_cast<unsigned char>(name[i])) == b.name[i];
        if (same) return &b;
    }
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

MaybeDiagnostic validate(const BasisSpec& spec, const BasisParams& p) {
    if (!std::isfinite(p.tension)) return Diagnostic{"tension must be a finite number", "tension", -1};
    if (!std::isfinite(p.continuity)) return Diagnostic{"continuity must be a finite number", "continuity", -1};
    if (!std::isfinite(p.bias)) return Diagnostic{"bias must be a finite number", "bias", -1};
    if (!(p.tolerance >= 0) || !std::isfinite(p.tolerance))
        return Diagnostic{"tolerance must be a positive number", "tolerance", -1};
    if (spec.matrix == bezier_spline_matrix && (p.degree < 1 || p.degree > 3))
        return Diagnostic{"bezier-spline degree must be 1, 2 or 3, got " + std::to_string(p.degree), "degree", -1};
    if (p.closed && !spec.closable) return Diagnostic{std::string(spec.name) + " cannot be closed", "closed", -1};
    if (spec.check != detail::check_interpolating &&
        (p.ends == Ends::natural || p.ends == Ends::clamped || p.ends == Ends::not_a_knot))
        return Diagnostic{"ends natural, clamped and not-a-knot are for the interpolating basis; " +
                              std::string(spec.name) + " takes interpolate or free",
                          "ends", -1};
    if (spec.check) return spec.check(p);
    return std::nullopt;
}

std::unique_ptr<Converter> make_converter(const BasisSpec& spec, const BasisParams& p, SegmentSink& sink) {
    if (spec.make) return spec.make(spec, p, sink);
    return std::make_unique<WindowConverter>(spec, p, sink);
}

}  // namespace splice
