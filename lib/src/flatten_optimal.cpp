// The optimal method of flatten.hpp: chords cut at equal density of the
// chain, each checked exactly against the curve, crossing every joint that
// is not a corner.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "flatten_internal.hpp"

namespace splice::flatten_detail {
namespace {

// One cubic of a run as optimal's hot loop reads it, in one place.
constexpr int kNodes = 8;  // the density table's pieces per cubic
struct alignas(256) CubicInfo {  // 256 bytes: ring[k & kRingMask] is a shift, not a multiply by 208
    // Start, first leg L1 = V1 − V0 and the differences M2 = L2 − L1,
    // M3 = L3 − 2L2 + L1 (L2 = V2 − V1, L3 = V3 − V2): the power form
    // Q(u) = V0 + 3L1·u + 3M2·u² + M3·u³, Q'/3 = L1 + 2M2·u + M3·u², Q''/6 = M2 + M3·u.
    Vec2 p0, l1, m2, m3;
    double G[kNodes + 1];  // the density integral ∫₀^u √|k| du at u = i / kNodes (below)
    double ig[kNodes];     // 1/√|k| on each piece: parameter per unit of density
    bool run_end;          // a corner (or the chain's end) follows: no chord crosses it
};

// Optimal's window of set-up cubics: cubic k at ring[k & kRingMask].
constexpr std::size_t kRingSize = 512, kRingMask = kRingSize - 1;

// ---- optimal: the exact chord check in closed form -------------------------
//
// For the chord pa pb (d = pb − pa) and a piece of the chain between a and b,
// a cubic with legs L1 = V1 − V0, L2 = V2 − V1, L3 = V3 − V2:
//   h(u) = d × (Q(u) − pa)   (|d| times the signed distance from the line),
//   p'(u) = d · Q'(u)        (|d| times the speed of the projection onto it),
// with h'(u)/3 = (1−u)²X1 + 2u(1−u)X2 + u²X3 (Xi = d × Li) and
// p'(u)/3 the same in Gi = d · Li. When p' ≥ 0 on every piece the projection
// runs monotonely from 0 to |d|: every point of the pieces projects into the
// chord, at distance |h|/|d| from it, and every point of the chord is the
// projection of a point of the pieces (intermediate values) at distance |h|/|d|.
// The Hausdorff distance is then exactly max|h|/|d|, the extremes of the cubic
// h lying at the joints and at the zeros of the quadratic h' (closed form).
// p' ≥ 0 holds when every Gi ≥ 0 (a convex combination); otherwise the
// quadratic's minimum on [u0, u1] decides (its ends, its vertex). Returns
// max h² = err²·|d|², with |d|² in len2, so that a caller comparing with TOL
// need not wait for a division (−1 when the projection is not monotone: the
// caller then uses chord_error, which bounds the overshoot as well).
// The chord from (ka, ua) to (kb, ub) of a run (ka ≤ kb), its cubics in the ring.
// Two doubles in the two lanes of a vector register (SSE2's, on x86-64):
// monotone_error2 checks two pieces at once, lane by lane with the very
// operations of the one-piece code, so the two give the same values.
using Lanes = double __attribute__((vector_size(16)));
using LaneBits = long long __attribute__((vector_size(16)));
inline Lanes lanes_min(Lanes a, Lanes b) { return b < a ? b : a; }  // std::min(a, b), lane by lane (NaN rule too)
inline Lanes lanes_max(Lanes a, Lanes b) { return a < b ? b : a; }  // std::max(a, b)
inline Lanes lanes_abs(Lanes a) {
    return reinterpret_cast<Lanes>(reinterpret_cast<LaneBits>(a) & ~reinterpret_cast<LaneBits>(Lanes{-0.0, -0.0}));
}
inline Lanes lanes_copysign(Lanes mag, Lanes sign) {  // |mag| with sign's sign bit
    const LaneBits s = reinterpret_cast<LaneBits>(Lanes{-0.0, -0.0});
    return reinterpret_cast<Lanes>((reinterpret_cast<LaneBits>(mag) & ~s) | (reinterpret_cast<LaneBits>(sign) & s));
}

// The projection test of one piece (see above): false when p' < 0 somewhere on [u0, u1].
inline bool projection_monotone(double g1, double B, double A, double u0, double u1) {
    auto dp = [&](double u) { return g1 + u * (2 * B + u * A); };
    if (dp(u0) < 0 || dp(u1) < 0) return false;
    return !(A > 0 && -B > A * u0 && -B < A * u1 && g1 * A < B * B);
}

[[gnu::noinline]] double monotone_error2(const CubicInfo* ring, std::size_t ka, double ua, Vec2 pa, std::size_t kb, double ub, Vec2 pb,
                       double& len2) {
    const Vec2 d = pb - pa;
    len2 = dot(d, d);
    if (!(len2 > 0)) return -1;
    double hmax = 0;
    double h0 = cross(d, ring[ka & kRingMask].p0 - pa);  // h at the piece's u = 0
    std::size_t k = ka;
    // Two pieces k, k + 1 at a time (lane 0, lane 1); h0 is carried across
    // the joint between them as in the one-piece loop below.
    const Lanes dx{d.x, d.x}, dy{d.y, d.y};
    Lanes hmax2{0, 0};
    for (; k < kb; k += 2) {
        const CubicInfo* const c0 = &ring[k & kRingMask];
        const CubicInfo* const c1 = &ring[(k + 1) & kRingMask];
        const Lanes u0{k == ka ? ua : 0, 0}, u1{1, k + 1 == kb ? ub : 1};
        const Lanes l1x{c0->l1.x, c1->l1.x}, l1y{c0->l1.y, c1->l1.y}, m2x{c0->m2.x, c1->m2.x}, m2y{c0->m2.y, c1->m2.y},
            m3x{c0->m3.x, c1->m3.x}, m3y{c0->m3.y, c1->m3.y};
        const Lanes x1 = dx * l1y - dy * l1x, qb = dx * m2y - dy * m2x, qa = dx * m3y - dy * m3x;
        const Lanes g1 = dx * l1x + dy * l1y, B = dx * m2x + dy * m2y, A = dx * m3x + dy * m3y;
        const Lanes mono = lanes_min(g1, lanes_min(g1 + B, g1 + 2 * B + A));
        if (mono[0] < 0 || mono[1] < 0) {  // rare: the one-piece test, lane by lane
            for (int i = 0; i < 2; ++i)
                if (u1[i] > u0[i] && mono[i] < 0 && !projection_monotone(g1[i], B[i], A[i], u0[i], u1[i])) return -1;
        }
        const double hj = h0 + (3 * (x1[0] + qb[0]) + qa[0]);  // h at the joint between them
        const Lanes h0s{h0, hj};
        // detail::clamped_quadratic_roots, lane by lane
        const Lanes disc = qb * qb - qa * x1, dm = lanes_max(disc, Lanes{0, 0});
        const Lanes q = -(qb + lanes_copysign(Lanes{std::sqrt(dm[0]), std::sqrt(dm[1])}, qb));
        const Lanes r1 = lanes_max(u0, lanes_min(q / qa, u1)), r2 = lanes_max(u0, lanes_min(x1 / q, u1));
        const Lanes h1 = lanes_abs(h0s + r1 * (3 * x1 + r1 * (3 * qb + r1 * qa)));
        const Lanes h2 = lanes_abs(h0s + r2 * (3 * x1 + r2 * (3 * qb + r2 * qa)));
        // A lane whose piece is empty (u1 ≤ u0) adds nothing, as in the loop below.
        const Lanes live = reinterpret_cast<Lanes>((u0 < u1) & reinterpret_cast<LaneBits>(lanes_max(h1, h2)));
        hmax2 = lanes_max(hmax2, live);
        hmax = std::max(hmax, std::fabs(hj));
        h0 = hj + (3 * (x1[1] + qb[1]) + qa[1]);  // h(1) of piece k + 1
        if (k + 1 < kb) hmax = std::max(hmax, std::fabs(h0));
    }
    hmax = std::max(hmax, std::max(hmax2[0], hmax2[1]));
    if (k == kb) {  // the last piece alone
        const CubicInfo* const c = &ring[k & kRingMask];
        const double u0 = k == ka ? ua : 0, u1 = ub;
        // h'/3 = x1 + 2·qb·u + qa·u², in the power form's differences
        const double x1 = cross(d, c->l1), qb = cross(d, c->m2), qa = cross(d, c->m3);
        if (u1 > u0) {
            // p'/3 = g1 + 2Bu + Au²; its Bernstein coefficients g1, g1 + B, g1 + 2B + A
            const double g1 = dot(d, c->l1), B = dot(d, c->m2), A = dot(d, c->m3);
            if (std::min(g1, std::min(g1 + B, g1 + 2 * B + A)) < 0 && !projection_monotone(g1, B, A, u0, u1)) return -1;
            // The zeros of h', clamped into [u0, u1]: every candidate is then a
            // point of the piece, where |h| is at most its maximum, and the maximum
            // itself is among them (at an end, or at a zero inside). No branches:
            // whether a zero lies inside is data, not a pattern to predict. This
            // is detail::quadratic_roots in its branch-free form (numeric.hpp;
            // test_numeric.cpp checks that the two agree).
            const auto [r1, r2] = detail::clamped_quadratic_roots(qa, qb, x1, u0, u1);
            const double h1 = std::fabs(h0 + r1 * (3 * x1 + r1 * (3 * qb + r1 * qa)));
            const double h2 = std::fabs(h0 + r2 * (3 * x1 + r2 * (3 * qb + r2 * qa)));
            hmax = std::max(hmax, std::max(h1, h2));
        }
    }
    return hmax * hmax;
}

// A corner is a vertex of every polyline: the joint's tangent turns back, or
// by more than the angle a chord across it could absorb. A turn θ between
// cubics whose chords are at most ℓ long moves a chord across the joint by
// at most about θ·ℓ/2, so a turn below TOL/ℓ (what rounding a file's numbers
// to a few decimals leaves) uses at most half of the tolerance, and the exact
// check decides where chords may pass it. The limit is kept within
// [kCornerAngle, kSharpAngle]: a turn above 0.1 rad is always a corner.
// In squares, without a square root or a sine (optimal's set-up runs it at
// every joint): ta, tb the end tangents (not zero), la2, lb2 the squared
// chords, tol2 = TOL².
bool is_corner(Vec2 ta, Vec2 tb, double la2, double lb2, double tol2) {
    const double l2 = std::max(la2, lb2);
    const double y = std::clamp(l2 > 0 ? tol2 / l2 : kSharpAngle * kSharpAngle, kCornerAngle * kCornerAngle,
                                kSharpAngle * kSharpAngle);  // limit²
    // sin²(limit) = (1 − cos 2·limit)/2 by its series in y = limit² ≤ 0.01
    // (the next term is below 1e-19 of it)
    const double s2 = y * (1 - y * (1.0 / 3 - y * (2.0 / 45 - y * (1.0 / 315 - y * (2.0 / 14175 - y * (2.0 / 467775))))));
    // angle > limit  ⟺  turned back, or |ta × tb|² > sin²(limit)·|ta|²|tb|²
    const double d = dot(ta, tb), x = cross(ta, tb);
    return d <= 0 || x * x > s2 * dot(ta, ta) * dot(tb, tb);
}
bool is_corner(const CubicBezier& a, const CubicBezier& b, double tol) {
    if (!(a.p3 == b.p0)) return true;
    Vec2 ta = a.p3 - a.p2, tb = b.p1 - b.p0;  // the end tangents when the handles are not degenerate
    if (ta == Vec2{} || tb == Vec2{}) {
        ta = end_tangent(a, true);
        tb = end_tangent(b, false);
        if (ta == Vec2{} || tb == Vec2{}) return false;
    }
    return is_corner(ta, tb, dot(a.p3 - a.p0, a.p3 - a.p0), dot(b.p3 - b.p0, b.p3 - b.p0), tol * tol);
}

// ---- optimal: greedy chords, predicted by equal density -------------------
//
// From each vertex the next chord is aimed at an error of kTarget·TOL. A
// circle of curvature κ deviates κℓ²/8 from a chord of length ℓ, so a chord
// over which the density g = √κ·|Q'| = √|k|, k = |Q' × Q''| / |Q'|, integrates
// to √(8·kTarget·TOL) is about on target (the lower bound's own measure:
// ∫ g du = ∫ √κ ds, the same in any parameter, so joints need no speed ratio).
// Per cubic the table G holds ∫₀^u g du at u = i/8, with g taken exactly at
// the midpoints of quarters (each twice), or of eighths when the cubic takes
// more than kFine chords (piecewise constant; twelve or eight square roots and
// divisions a cubic, set up in chunks into a ring that stays in cache); a
// chord's end is then a walk over the table (no division, no square root on
// the chain from one chord to the next). On a cubic with many chords the
// step is scaled by the bias learnt from the chord before the previous one
// (what would have hit the aim). The chord is then checked exactly (above) and
// corrected: a failing chord is shortened by the square law (error ∝ step²),
// a passing one with an error below kShort·TOL lengthened, and once a passing
// and a failing step bracket the aim, regula falsi on √error picks the next (a
// few tries at most; the longest passing one is kept). Chords span joints (at
// most kMaxHops); a corner is always a vertex. Near-greedy chords (each as
// long as TOL allows) give fewer than the asymptotic bound ∫√(κ / (8·TOL)) ds
// where chords straddle inflections and curvature jumps; the window costs a
// few percent. (On the bench's corpus of short cubics the first guess is
// within ±10 % of the aim for a quarter to a half of the chords, TOL 0.25 to
// 0.025, the middle half within 0.8–1.17: about 1.5 checks a chord. Neither the
// curvature model before nor a closed-form signed deviation did better; the
// spread is the geometry's, not the table's; but with many chords a cubic,
// quarters were too coarse: 1.088× the bound at TOL 0.001 on a walk of
// cubics 0.01 to 9 long, 1.056× with eighths, 1.071× before.)

class Optimal {
public:
    Optimal(const UnitChain& chain, double tol, std::vector<Vertex>& out)
        : chain_(chain), tol_(tol), tol2_(tol * tol), aim_(8 * kTarget * tol), step_(std::sqrt(aim_)), short2_(kShort * kShort * tol * tol),
          root_aim_(std::sqrt(kTarget * tol)), aim2_(kTarget * kTarget * tol * tol), bias_scale_(root_aim_ / step_), out_(out),
          halve_budget_(100000 + 64 * chain.size()) {}

    // The whole chain, run by run: a corner ends a run (the set-up finds them).
    [[gnu::noinline]] void run() {  // inlined into flatten_optimal, GCC 12 made the loop 8 % longer (callgrind)
        last_ = chain_.size() - 1;
        // Room for the vertices up front, without the copies of growing by
        // doubling: about a chord a cubic on short cubics (1.07 on the bench's
        // cubic_1e5 at TOL 0.1); more chords than this just grow as before.
        out_.reserve(out_.size() + chain_.size() + chain_.size() / 4 + 16);
        ready_ = 0;
        ChainPosition a{0, 0};
        Vec2 pa = chain_[0].p0;  // the run's start (not on any hot path)
        double ga = 0;  // G at a, within a's cubic
        Bias bias;
        for (;;) {
            ensure(a.segment + kMaxHops + 1);
            // The density step for an error of kTarget·TOL, then corrections on it.
            double step = a.segment == bias.segment ? step_ * bias.now : step_;
            double lo = 0, hi = 0, glo = 0;
            Err elo2{0, 1}, ehi2{0, 1};  // their err², as n / d (divided only where needed)
            ChainPosition good{};
            Vec2 pgood{};
            bool good_at_end = false;
            for (int tries = 0; tries < kTries; ++tries) {
                bool at_end = false;
                double gb = 0;
                ChainPosition b = walk(a, ga, step, gb, at_end);
                if (!(a.segment < b.segment || (a.segment == b.segment && a.u < b.u))) {
                    step *= 2;  // no progress in parameter: take more
                    continue;
                }
                Vec2 pb = point(b);
                const Err e = error2(a, pa, b, pb);
                if (passes(e)) {  // the branches compare products; the divisions are for later
                    lo = step;
                    elo2 = e;
                    good = b;
                    pgood = pb;
                    glo = gb;
                    good_at_end = at_end;
                    if (at_end || e.n >= short2_ * e.d) break;
                } else {
                    hi = step;
                    ehi2 = e;
                }
                if (lo > 0 && hi > 0) {  // bracketed: regula falsi on √err
                    if (tries >= kBracketTries) break;
                    const double elo = std::sqrt(std::sqrt(elo2.n / elo2.d)), ehi = std::sqrt(std::sqrt(ehi2.n / ehi2.d));
                    step = lo + (hi - lo) * std::clamp((root_aim_ - elo) / (ehi - elo), 0.1, 0.9);
                } else {  // the square law from this try: √(aim / err) = (aim² / err²)^¼, one division
                    const double ratio = std::sqrt(std::sqrt(aim2_ * e.d / e.n));  // err = 0: ∞
                    step = lo > 0 ? lo * std::min(ratio, kGrow) : hi * std::clamp(ratio, 0.25, 0.97);
                }
            }
            if (!(lo > 0)) {  // no step passed (a cusp, a backtracking line): halve in parameter
                good = halve_stuck(a, pa, ga, step, good_at_end, pgood, glo);
            } else {
                out_.push_back({pgood, good});
                learn(bias, a, good, lo, elo2);
            }
            if (good_at_end) {  // the run's end: the chain's, or a corner's (the next run starts after it)
                if (good.segment == last_) return;
                a = {good.segment + 1, 0};
                pa = ring_[a.segment & kRingMask].p0;
                ga = 0;
                bias = Bias{};
                continue;
            }
            a = good;
            pa = pgood;
            ga = glo;
        }
    }

private:
    static constexpr double kTarget = 0.92;  // aim: this fraction of TOL
    static constexpr double kShort = 0.4;    // a passing chord below this fraction of TOL is lengthened
    static constexpr double kGrow = 4;       // at most this factor per lengthening
    static constexpr int kMaxHops = 4;       // a chord spans at most this many joints
    static constexpr double kFine = 4;       // a cubic with more chords than this gets the finer table
    static constexpr std::size_t kChunk = 128;  // cubics set up at a time (well inside the ring)
    static constexpr int kTries = 12;
    static constexpr int kBracketTries = 3;

    // The chord's err² as the quotient n / d (d > 0).
    struct Err {
        double n, d;
    };

    // The step's bias on cubic `segment` (1: none learnt), and the one learnt
    // last, waiting for its turn.
    struct Bias {
        double now = 1, pending = 1;
        std::size_t segment = SIZE_MAX, pending_segment = SIZE_MAX;
    };

    // After the chord a → good (the longest passing step lo, its err² elo2):
    // the step that would have hit the aim, when this chord stayed on its
    // cubic, for the chord after the next: one chord later than it could
    // be, so that no chord's step waits for the check of the one before
    // (a data dependency the processor cannot run ahead of, as it runs
    // ahead of the branches). Selects, not branches: it is data, not a pattern.
    // The branch on the segment is known as soon as the walk is (cheap to
    // mispredict); the bias itself, which waits for the check, is selected.
    void learn(Bias& bias, ChainPosition a, ChainPosition good, double lo, Err elo2) const {
        bias.now = bias.pending;
        bias.segment = bias.pending_segment;
        bias.pending_segment = SIZE_MAX;
        if (good.segment == a.segment) {
            const double ideal = lo * bias_scale_ * std::sqrt(std::sqrt(elo2.d / elo2.n));  // err = 0: ∞
            const bool keep = (ideal > 0.5) & (ideal < 2);
            bias.pending = keep ? ideal : bias.pending;
            bias.pending_segment = keep ? a.segment : SIZE_MAX;
        }
    }

    // No step passed from a: halving in parameter up to where the walk with
    // `step` got (without progress at all: the end of a's cubic, or of the
    // next, inside the set-up window). Returns that end, with its point, its
    // G and whether it is the run's end.
    ChainPosition halve_stuck(ChainPosition a, Vec2 pa, double ga, double step, bool& at_end, Vec2& pb, double& gb) {
        double g = 0;
        at_end = false;
        ChainPosition b = walk(a, ga, step, g, at_end);
        if (!(a.segment < b.segment || (a.segment == b.segment && a.u < b.u))) {
            b = a.u < 1 || ring_[a.segment & kRingMask].run_end ? ChainPosition{a.segment, 1} : ChainPosition{a.segment + 1, 1};
            at_end = ring_[b.segment & kRingMask].run_end;
        }
        pb = point(b);
        halve(a, pa, b, pb, 0);
        gb = g_at(b);
        return b;
    }

    // Per cubic: start, legs, and the density table G(u) = ∫₀^u g, g = √|k|,
    // k = |Q' × Q''| / |Q'| taken at the pieces' midpoints (piecewise constant);
    // and whether the joint before it is a corner (the previous cubic then ends
    // a run). Set up cubics ready_ .. min(k + kChunk, last_) when k is not yet: a
    // window that stays in cache (the chords reach at most kMaxHops + 1 cubics
    // ahead). One pass over the chain for all of it: each cubic is read once.
    void ensure(std::size_t k) {
        if (k >= ready_) set_up(k);
    }
    // Out of line: its loop gets registers of its own (inlined into run(), its
    // values were spilled around the loop's).
    [[gnu::noinline]] void set_up(std::size_t k) {
        const std::size_t to = std::min(k + kChunk, last_);
        for (k = ready_; k <= to; ++k) {
            const CubicBezier c = chain_[k];
            const Vec2 l1 = c.p1 - c.p0, l2 = c.p2 - c.p1, l3 = c.p3 - c.p2, m2 = l2 - l1, m3 = l3 - l2 - m2;
            CubicInfo& ci = ring_[k & kRingMask];
            ci.p0 = c.p0;
            ci.l1 = l1;
            ci.m2 = m2;
            ci.m3 = m3;
            ci.run_end = k == last_;
            const Vec2 chord = c.p3 - c.p0;
            const double chord2 = dot(chord, chord);
            if (k > 0) {
                // Most joints turn by far less than the limit: sin²(limit) ≥ 0.99·limit²
                // ≥ 0.99·min(TOL²/ℓ², 0.01) settles them without a division.
                const double x = cross(prev_leg_, l1), ll = std::max(prev_chord2_, chord2);
                const bool smooth = prev_end_ == c.p0 && dot(prev_leg_, l1) > 0 &&
                                    x * x * ll <= 0.99 * std::min(tol2_, 0.01 * ll) * dot(prev_leg_, prev_leg_) * dot(l1, l1);
                ring_[(k - 1) & kRingMask].run_end =
                    !smooth && (!(prev_end_ == c.p0) || (prev_leg_ == Vec2{} || l1 == Vec2{} ? is_corner(chain_[k - 1], c, tol_)
                                                                                               : is_corner(prev_leg_, l1, prev_chord2_, chord2, tol2_)));
            }
            prev_end_ = c.p3;
            prev_leg_ = l3;
            prev_chord2_ = chord2;
            // √|k| at the midpoints of n equal pieces, n = kNodes / 2 first; a cubic that
            // takes more than kFine chords gets all kNodes (its chords are many, so the
            // table's steps matter; elsewhere they would only cost set-up time).
            constexpr int kHalf = kNodes / 2;
            double g[kNodes], ig[kNodes];
            densities<kHalf>(l1, m2, m3, g, ig);
            const double total = (g[0] + g[1]) + (g[2] + g[3]);
            ci.G[0] = 0;
            double G = 0;
            if (total / kHalf > kFine * step_) {
                densities<kNodes>(l1, m2, m3, g, ci.ig);
                for (int q = 0; q < kNodes; ++q) ci.G[q + 1] = G += g[q] / kNodes;
            } else {  // each half-size piece twice
                for (int q = 0; q < kHalf; ++q) {
                    ci.G[2 * q + 1] = G + g[q] / kNodes;
                    ci.G[2 * q + 2] = G += g[q] / kHalf;
                    ci.ig[2 * q] = ci.ig[2 * q + 1] = ig[q];
                }
            }
        }
        ready_ = to + 1;
    }

    // g = √|k| at the midpoints of n equal pieces, from the power form, and 1/g:
    // what density() computes (g = 0 where there is no tangent or it is ∞),
    // written as loops over arrays without branches, which the compiler runs
    // two or four lanes at a time.
    template <int n>
    [[gnu::noinline]] static void densities(Vec2 l1, Vec2 m2, Vec2 m3, double* __restrict g, double* __restrict ig) {
        double d1x[n], d1y[n], d2x[n], d2y[n];
        for (int q = 0; q < n; ++q) {
            const double u = (q + 0.5) / n;
            d1x[q] = l1.x + u * (2 * m2.x + u * m3.x);  // Q'/3
            d1y[q] = l1.y + u * (2 * m2.y + u * m3.y);
            d2x[q] = m2.x + u * m3.x;  // Q''/6
            d2y[q] = m2.y + u * m3.y;
        }
        for (int q = 0; q < n; ++q) {
            const double v = std::sqrt(6 * std::fabs(d1x[q] * d2y[q] - d1y[q] * d2x[q]) / std::sqrt(d1x[q] * d1x[q] + d1y[q] * d1y[q]));
            g[q] = v < 1e150 ? v : 0.0;
            ig[q] = 1 / g[q];
        }
    }

    // G at a position (the rare path: after halving).
    double g_at(ChainPosition p) const {
        const CubicInfo& c = ring_[p.segment & kRingMask];
        const int q = std::min(kNodes - 1, static_cast<int>(kNodes * p.u));
        const double g0 = c.G[q];
        const double g = c.ig[q] > 0 && std::isfinite(c.ig[q]) ? 1 / c.ig[q] : 0;
        return g0 + (p.u - static_cast<double>(q) / kNodes) * g;
    }

    // The position where G has grown by `step` from a (G at a: ga, within its cubic).
    ChainPosition walk(ChainPosition a, double ga, double step, double& gb, bool& at_end) const {
        std::size_t k = a.segment;
        const CubicInfo* c = &ring_[k & kRingMask];
        double t = ga + step;
        // Not unrolled: unrolled, GCC computed all kMaxHops cubics' places in
        // the ring at every chord, where most chords hop once.
#pragma GCC unroll 1
        for (int hops = 0; t >= c->G[kNodes]; ++hops) {
            if (c->run_end) {
                at_end = true;
                gb = c->G[kNodes];
                return {k, 1};
            }
            if (hops == kMaxHops) {
                gb = c->G[kNodes];
                return {k, 1};
            }
            t -= c->G[kNodes];
            c = &ring_[++k & kRingMask];
        }
        int q = 0;
        for (int i = 1; i < kNodes; ++i) q += t >= c->G[i];
        const double g0 = c->G[q];
        gb = t;
        const double u = static_cast<double>(q) / kNodes + (t - g0) * c->ig[q];
        if (!(u < 1)) {  // rounded onto the cubic's end: the run's end is the end
            at_end = c->run_end;
            return {k, 1};
        }
        return {k, u};
    }

    // Q(u) in power form from the legs (Horner); the exact end at u = 1. Any
    // position from a to a chord's end: its cubic is in the ring.
    Vec2 point(ChainPosition p) const {
        if (p.u == 1) return chain_.end(p.segment);
        const CubicInfo& c = ring_[p.segment & kRingMask];
        const double u = p.u;
        return c.p0 + u * (3.0 * c.l1 + u * (3.0 * c.m2 + u * c.m3));
    }

    bool passes(Err e) const { return e.n <= tol2_ * e.d; }
    Err error2(ChainPosition a, Vec2 pa, ChainPosition b, Vec2 pb) const {
        double len2 = 0;
        const double h2 = monotone_error2(ring_.data(), a.segment, a.u, pa, b.segment, b.u, pb, len2);
        if (h2 >= 0) return {h2, len2};
        const double e = chord_error(chain_, a, pa, b, pb);
        return {e * e, 1};
    }

    // Parameter halving until every chord passes (emits b's vertex last).
    // Bounded in work as a whole (halve_budget_): only a TOL far below what
    // doubles resolve along the curve (a control point at 1e300 with TOL
    // 0.5) exhausts it, and the chords are then kept as they are.
    void halve(ChainPosition a, Vec2 pa, ChainPosition b, Vec2 pb, int depth) {
        if (depth >= kMaxDepth || halve_budget_ == 0 || (--halve_budget_, passes(error2(a, pa, b, pb)))) {
            out_.push_back({pb, b});
            return;
        }
        ChainPosition m = parameter_midpoint(a, b);
        Vec2 pm = point(m);
        halve(a, pa, m, pm, depth + 1);
        halve(m, pm, b, pb, depth + 1);
    }

    const UnitChain& chain_;
    double tol_, tol2_, aim_, step_, short2_, root_aim_, aim2_, bias_scale_;
    std::vector<Vertex>& out_;
    std::vector<CubicInfo> ring_ = std::vector<CubicInfo>(kRingSize);
    std::size_t last_ = 0, ready_ = 0;
    std::size_t halve_budget_;
    Vec2 prev_end_{}, prev_leg_{};  // the cubic before ready_: its end, its last leg L3
    double prev_chord2_ = 0;        // and its chord's square
};

}  // namespace

void flatten_optimal(const UnitChain& chain, double tol, std::vector<Vertex>& out) { Optimal(chain, tol, out).run(); }

}  // namespace splice::flatten_detail
