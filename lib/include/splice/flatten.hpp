// Flattening: a chain of cubics → a polyline within a distance tolerance.
//
// Every method returns a polyline whose Hausdorff distance to the chain is at
// most `tolerance` (same units as the curve); they differ in how many
// segments they spend. The chain must be continuous (one subpath).
//
// flatness   The notes' recursive test (de Casteljau at ½ until flat): a piece
//            is flat when  |V0V1| + |V1V2| + |V2V3| < (1 + ε)|V0V3|.  With ε
//            fixed the test is scale-free and proves nothing about distance,
//            so ε is chosen per piece from the tolerance: all four control
//            points then lie in the ellipse with foci V0, V3 and major axis
//            (1 + ε)|V0V3|, hence so does the curve (convex hull), and every
//            point of either is within the semi-minor axis
//            b = ½|V0V3|·√((1 + ε)² − 1) of the other; b ≤ TOL gives the test
//                  polygon length ≤ √(chord² + (2·TOL)²).
//            FlattenOptions::epsilon forces the notes' fixed ε instead (no
//            distance guarantee then; the count is what the ratio gives;
//            ε below 1e-12 is taken as 1e-12, where rounding would decide).
// subdivide  Recursive halving with Roger Willcocks' parametric bound (as
//            written up in K. Fischer, "Piecewise linear approximation of
//            Bézier curves", 2000): with
//            u = 3V1 − 2V0 − V3, v = 3V2 − V0 − 2V3,
//                  Q(t) − L(t) = t(1 − t)((1 − t)u + t v),   L(t) = (1 − t)V0 + tV3,
//            and t(1 − t) ≤ ¼, so max(ux², vx²) + max(uy², vy²) ≤ 16·TOL² proves
//            |Q(t) − L(t)| ≤ TOL for every t, hence the Hausdorff bound.
// optimal    (default) Near-greedy chords, each checked exactly: from each
//            vertex the next chord is aimed at an error of 0.92·TOL by equal
//            density (a circle of curvature κ deviates κℓ²/8 from a chord of
//            length ℓ, so a chord over which g = √|k|, k = |Q' × Q''|/|Q'|,
//            integrates to √(8·0.92·TOL) is about on target; ∫ g du = ∫ √κ ds,
//            the lower bound's measure, in any parameter, joints included):
//            per cubic a table of ∫ g du at its quarters (eighths where the
//            cubic takes more than 4 chords), g taken at their midpoints,
//            walked without divisions; on a cubic with several chords the
//            step is scaled by the bias learnt from an earlier chord on it.
//            Then checked in closed form: with d the chord's
//            direction, h(u) = d × (Q(u) − a) and p'(u) = d · Q'(u);
//            when p' ≥ 0 on every piece the projection onto the chord is
//            monotone and the Hausdorff distance is exactly max|h|/|d|, the
//            extremes of h lying at joints and at the zeros of the quadratic
//            h' (about 60 flops a piece); otherwise the older bound
//            √(h_max² + overshoot²) (overshoot: how far the projection leaves
//            [0, |d|]) decides. A failing chord is shortened by the square law
//            (error ∝ step²), one below 0.4·TOL lengthened, and a bracketed
//            aim refined by regula falsi on √error (a few tries; the longest
//            passing chord is kept). Chords span joints (at most 4; a corner,
//            where the tangent turns back or by more than TOL/ℓ rad, ℓ the
//            longer chord of the two cubics, clamped to [1e-6, 0.1], is
//            always a vertex; smaller kinks, as rounding leaves, are not), so the count is near the lower bound
//            n ≈ ∫ √(κ / (8·TOL)) ds (chords straddling inflections can beat
//            it). Where no step passes (a cusp, a line that backtracks) the
//            chord is halved in parameter;
//            that halving is bounded in work (1e5 + 64 per cubic checks): only
//            a TOL far below what doubles resolve along the curve exhausts it
//            (the chords are then kept as they are, over TOL).
// Scale: every method runs on the chain scaled by an exact power of two to
// unit size, with the tolerance scaled alike, and scales the vertices back:
// the same polyline as at ordinary scales, and the same guarantee at any finite
// coordinates (the squares used to underflow below ~1e-160 and overflow from
// ~1e154, breaking the bound). The lower bound and the measurement likewise.
//
// Each vertex records the (segment, u) it came from, so callers can measure.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <splice/choices.hpp>
#include <splice/analysis.hpp>

namespace splice {

enum class FlattenMethod { flatness, subdivide, optimal };
inline constexpr Choice<FlattenMethod> kFlattenMethods[] = {
    {"optimal", FlattenMethod::optimal}, {"subdivide", FlattenMethod::subdivide}, {"flatness", FlattenMethod::flatness}};

// "flatness", "subdivide", "optimal" (nullopt otherwise) and back.
std::optional<FlattenMethod> parse_flatten_method(std::string_view name);
std::string_view flatten_method_name(FlattenMethod m);

struct FlattenOptions {
    FlattenMethod method = FlattenMethod::optimal;
    double tolerance = 0.1;
    std::optional<double> epsilon;  // flatness only: the notes' fixed ε (no distance guarantee)
};

struct Vertex {
    Vec2 p;
    ChainPosition pos;
};

// Vertices in order: the chain's start, then the end of every chord.
// Precondition: tolerance > 0 and finite; the chain continuous. The work grows
// as 1/√tolerance without a cap: below about 1e-12 of the chain's extent no
// double polyline can meet it anyway (the CLI refuses such tolerances).
std::vector<Vertex> flatten(std::span<const CubicBezier> chain, const FlattenOptions& options);
// Appends the chord ends only (no start vertex); for streaming callers.
void flatten_append(std::span<const CubicBezier> chain, const FlattenOptions& options, std::vector<Vertex>& out);

// The notes' test (ratio < 1 + epsilon) and the tolerance form used by `flatness`.
bool flat_enough_ratio(const CubicBezier& c, double epsilon);
bool flat_enough(const CubicBezier& c, double tolerance);
// Willcocks' bound: max distance between Q(t) and the chord point L(t) is ≤ the returned value.
double willcocks_bound(const CubicBezier& c);

// ∫ √|κ| ds over the segment (numerically, 16 pieces × 8-point Gauss–Legendre).
double density_integral(const CubicBezier& c);
// The asymptotic lower bound Σ ∫√|κ| ds / √(8·TOL) over the chain (continuous, not rounded).
double flatten_lower_bound(std::span<const CubicBezier> chain, double tolerance);

// The Hausdorff distance between a chain and the polyline made from it,
// measured by dense sampling (not from the flattening's own bound): for each
// chord, 64 points of the curve piece against the chord, and 16 points of the
// chord against the nearest point of the piece. An independent check.
double measure_deviation(std::span<const CubicBezier> chain, std::span<const Vertex> polyline);

}  // namespace splice
