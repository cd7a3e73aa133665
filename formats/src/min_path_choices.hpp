// The command search of convert --max-error (min_path.cpp): where a reader
// is after the commands written so far (Pen), one way to write a segment
// (Choice), the ways a segment can be written within a budget, each proved
// (choices), a run of cubics as one circular arc proved against the true
// arc (arc_choice), and numbers with every digit (exact_number,
// exact_point). Used by MinPathOut::write only (one translation unit).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <splice/arc.hpp>
#include <splice/formats/number.hpp>
#include <splice/quantize.hpp>

#include "min_path_numbers.hpp"

namespace splice::formats::min_path_choices {

using namespace min_path_numbers;

// Where a reader is after the commands written so far.
struct Pen {
    Vec2 cur, ctrl;   // the current point and the last command's last control
    char kind = 0;    // the last command drew: 'c' a cubic (S reflects ctrl), 'q' a quadratic (T does), 0 else
    PackState pack;
};

// One way to write a segment: its command, numbers, bytes, and where it
// leaves the reader.
struct Choice {
    std::size_t cost = 0;
    char letter = 0;
    std::vector<std::string> nums;
    Vec2 at, ctrl;
    char kind = 0;  // as Pen::kind
};

// within_hausdorff_bound(exact, b, tol) for one exact segment, remembered:
// the beam's states that share a current point try the same candidates
// (the caller clears it when the exact segment changes).
class ProofCache {
public:
    template <class Prove>
    bool get(const CubicBezier& b, double tol, Prove&& prove) {
        const Key k{{b.p0.x, b.p0.y, b.p1.x, b.p1.y, b.p2.x, b.p2.y, b.p3.x, b.p3.y, tol}};
        if (auto it = known_.find(k); it != known_.end()) return it->second;
        const bool v = prove();
        known_.emplace(k, v);
        return v;
    }
    void clear() { known_.clear(); }

private:
    struct Key {
        std::array<double, 9> v;
        bool operator==(const Key& o) const { return std::memcmp(v.data(), o.v.data(), sizeof v) == 0; }
    };
    struct Hash {
        std::size_t operator()(const Key& k) const {
            std::uint64_t h = 1469598103934665603ull;
            for (double d : k.v) {
                std::uint64_t x;
                std::memcpy(&x, &d, sizeof x);
                h = (h ^ x) * 1099511628211ull;
                h ^= h >> 29;
            }
            return static_cast<std::size_t>(h);
        }
    };
    std::unordered_map<Key, bool, Hash> known_;
};

inline Pen after(Pen pen, const Choice& c) {
    encode(c.letter, c.nums, pen.pack);
    pen.cur = c.at, pen.ctrl = c.ctrl, pen.kind = c.kind;
    return pen;
}

// The encodings of the segment from exact_cur (written from pen.cur) to
// seg.p that its bound proves within r and that cost at most `limit` bytes
// and at most `slack` more than the cheapest found (slack -1: each one
// found cheaper than the last, the cheapest last). `next_c1`: the next
// segment's first control when it is a cubic; second controls whose
// reflection about the written end lands on it are tried too, so the next
// segment can be an S.
template <class Segment>
std::vector<Choice> choices(const Pen& pen, Vec2 exact_cur, const Segment& seg, double r, const Vec2* next_c1, long slack,
                            std::size_t limit = SIZE_MAX, std::pair<const Segment*, std::optional<PointChoice>>* abs_end = nullptr,
                            bool wide = false, ProofCache* cache = nullptr) {
    const Vec2 zero{}, cur = pen.cur;
    const double e0 = dist(cur, exact_cur);
    std::vector<Choice> out;
    std::size_t best = SIZE_MAX;
    // Kept when its cost is within the limits and `proved()` (the bound,
    // checked only then: it is the expensive part).
    auto offer_if = [&](char l, std::vector<std::string> n, Vec2 p, char kind, Vec2 ctrl, auto proved) {
        std::size_t cost = encoded_size(l, n, pen.pack);
        if (cost > limit || (best != SIZE_MAX && static_cast<long>(cost) > static_cast<long>(best) + slack) || !proved()) return false;
        out.push_back({cost, l, std::move(n), p, ctrl, kind});
        best = std::min(best, cost);
        return true;
    };
    // The same for numbers whose text is built (make()) only when kept.
    auto offer_lazy = [&](char l, std::size_t cost, auto make, Vec2 p, char kind, Vec2 ctrl, auto proved) {
        if (cost > limit || (best != SIZE_MAX && static_cast<long>(cost) > static_cast<long>(best) + slack) || !proved()) return false;
        out.push_back({cost, l, make(), p, ctrl, kind});
        best = std::min(best, cost);
        return true;
    };
    auto offer = [&](char l, std::vector<std::string> n, Vec2 p, char kind = 0, Vec2 ctrl = {}) {
        offer_if(l, std::move(n), p, kind, ctrl, [] { return true; });
    };
    // A line (the segment's own, or a cubic within `budget` of its chord):
    // L, H or V, absolute or relative, ending within rb.
    auto offer_line = [&](double rb) {
        for (bool rel : {false, true}) {
            Vec2 o = rel ? cur : zero;
            char d = rel ? 'a' - 'A' : 0;
            if (auto p = choose_point(seg.p, rb, o)) offer(static_cast<char>('L' + d), {p->x, p->y}, p->at);
            double ey = std::fabs(seg.p.y - cur.y), ex = std::fabs(seg.p.x - cur.x);
            if (ey <= rb)
                if (auto n = shortest_in(seg.p.x - std::sqrt(rb * rb - ey * ey) - o.x, seg.p.x + std::sqrt(rb * rb - ey * ey) - o.x,
                                         seg.p.x - o.x))
                    offer(static_cast<char>('H' + d), {n->text}, {o.x + n->value, cur.y});
            if (ex <= rb)
                if (auto n = shortest_in(seg.p.y - std::sqrt(rb * rb - ex * ex) - o.y, seg.p.y + std::sqrt(rb * rb - ex * ex) - o.y,
                                         seg.p.y - o.y))
                    offer(static_cast<char>('V' + d), {n->text}, {cur.x, o.y + n->value});
        }
    };
    if (seg.line) {
        offer_line(r);
        return out;
    }
    const CubicBezier exact_seg{exact_cur, seg.c1, seg.c2, seg.p};
    auto within = [&](const CubicBezier& b, double tol) {
        auto prove = [&] { return within_hausdorff_bound(exact_seg, b, tol); };
        return cache ? cache->get(b, tol, prove) : prove();
    };
    double dev = chord_deviation(exact_seg);
    if (dev + e0 <= r) offer_line(r - dev);
    const int dc = static_cast<int>(std::floor(-std::log10(r))) - 1;
    const Vec2 reflected = pen.kind == 'c' ? 2.0 * cur - pen.ctrl : cur;
    std::optional<PointChoice> ends[2];
    // The absolute end is the same from every state: computed once per segment.
    if (abs_end && abs_end->first == &seg) ends[0] = abs_end->second;
    else {
        ends[0] = choose_point(seg.p, r, zero);
        if (abs_end) *abs_end = {&seg, ends[0]};
    }
    ends[1] = choose_point(seg.p, r, cur);
    // First what needs no bound: control points may move by c when the ends
    // move by at most e ≤ r (the curve moves by at most max(e, e/4 + 3c/4)).
    for (bool rel : {false, true}) {
        const auto& p = ends[rel];
        if (!p) continue;
        Vec2 o = rel ? cur : zero;
        char d = rel ? 'a' - 'A' : 0;
        double c = (4 * r - std::max(e0, p->error)) / 3;
        auto q2 = choose_point(seg.c2, c, o);
        if (!q2) continue;
        if (dist(reflected, seg.c1) <= c) offer(static_cast<char>('S' + d), {q2->x, q2->y, p->x, p->y}, p->at, 'c', q2->at);
        if (auto q1 = choose_point(seg.c1, c, o))
            offer(static_cast<char>('C' + d), {q1->x, q1->y, q2->x, q2->y, p->x, p->y}, p->at, 'c', q2->at);
    }
    // A quadratic: Q, or T when the reflection of the last quadratic's
    // control serves. Its cubic form is computed here, not read, so the
    // bound leaves room for that rounding (a few ulps). The cubic is within
    // √3/36·|p3 - 3c2 + 3c1 - p0| of its nearest quadratic's midpoint form:
    // beyond r there is nothing to try.
    const Vec2 third = seg.p - 3.0 * seg.c2 + 3.0 * seg.c1 - exact_cur;
    if (std::sqrt(dot(third, third)) * (std::sqrt(3.0) / 36) <= 2 * r) {
        const Vec2 qe = 0.25 * (3.0 * (seg.c1 + seg.c2) - (exact_cur + seg.p));
        auto quad = [&](Vec2 q, Vec2 p) { return CubicBezier{cur, cur + (2.0 / 3) * (q - cur), p + (2.0 / 3) * (q - p), p}; };
        double big = std::max({std::fabs(cur.x), std::fabs(cur.y), std::fabs(seg.p.x), std::fabs(seg.p.y), std::fabs(qe.x), std::fabs(qe.y)});
        const double rq = r - 8 * std::numeric_limits<double>::epsilon() * big;
        for (bool rel : {false, true}) {
            const auto& p = ends[rel];
            if (!p) continue;
            Vec2 o = rel ? cur : zero;
            char d = rel ? 'a' - 'A' : 0;
            if (pen.kind == 'q') {
                Vec2 qr = 2.0 * cur - pen.ctrl;
                offer_if(static_cast<char>('T' + d), {p->x, p->y}, p->at, 'q', qr, [&] { return within(quad(qr, p->at), rq); });
            }
            const Shape px = shape_of(p->x), py = shape_of(p->y);
            for (int dq = dc; dq <= dc + 3; ++dq) {
                auto q = grid_point(qe, o, dq);
                const char l = static_cast<char>('Q' + d);
                if (q && offer_lazy(l, packed_size(l, {q->sx, q->sy, px, py}, pen.pack),
                                    [&] { return std::vector<std::string>{q->x(), q->y(), p->x, p->y}; }, p->at, 'q', q->at,
                                    [&] { return within(quad(q->at, p->at), rq); }))
                    break;
            }
        }
    }
    for (bool rel : {false, true}) {
        const auto& p = ends[rel];
        if (!p) continue;
        Vec2 o = rel ? cur : zero;
        char d = rel ? 'a' - 'A' : 0;
        // Second controls tried: the exact one, and (for an S next) the
        // reflection of the next first control about the written end and
        // the point halfway, each rounded to the grid.
        std::vector<Vec2> c2s{seg.c2};
        if (next_c1) c2s.push_back(2.0 * p->at - *next_c1), c2s.push_back(0.5 * (seg.c2 + 2.0 * p->at - *next_c1));
        // With `wide`, controls slid by ±3r along the end tangents too (a
        // move along the curve, which the bound does not count), where that
        // lands on numbers no longer on the same grid, on the grids before
        // the first that proves something.
        std::vector<Vec2> c1_slid, c2_slid;
        if (wide) {
            Vec2 t1 = seg.c1 - exact_cur, t2 = seg.p - seg.c2;
            double l1 = std::sqrt(dot(t1, t1)), l2 = std::sqrt(dot(t2, t2));
            if (l1 > 0) c1_slid = {seg.c1 + (3 * r / l1) * t1, seg.c1 - (3 * r / l1) * t1};
            if (l2 > 0) c2_slid = {seg.c2 + (3 * r / l2) * t2, seg.c2 - (3 * r / l2) * t2};
        }
        auto shorter = [](const GridPoint& a, const GridPoint& b) { return a.sx.len + a.sy.len <= b.sx.len + b.sy.len; };
        const Shape px = shape_of(p->x), py = shape_of(p->y);
        // Control points on grids of 10^-d1 and 10^-d2, coarsest first,
        // that hausdorff_bound proves within r: the first level (fewest
        // digits in all) where one is proved, and the next.
        int found_at = -1;
        // The grid points of the targets (c1, the c2s, the slid c1s and
        // c2s) on the 4 grids, each computed once: every pair of grids is
        // tried, so each grid of a target comes up 4 times.
        std::optional<GridPoint> grid[8][4];
        bool have[8][4] = {};
        auto grid_of = [&](int target, Vec2 t, int dg) -> const std::optional<GridPoint>& {
            if (!have[target][dg - dc]) grid[target][dg - dc] = grid_point(t, o, dg), have[target][dg - dc] = true;
            return grid[target][dg - dc];
        };
        for (int sum = 2 * dc; sum <= 2 * dc + 6 && (found_at < 0 || sum <= found_at + 1); ++sum) {
            const std::size_t before = out.size();
            for (int d1 = dc; d1 <= dc + 3; ++d1) {
                int d2 = sum - d1;
                if (d2 < dc || d2 > dc + 3) continue;
                // Grid points for the targets, each once; the slid ones only
                // when no longer than the exact target's (the first).
                auto add = [&](GridPoint* qs, int& nq, int target, Vec2 t, int dg, bool slid) {
                    const auto& q = grid_of(target, t, dg);
                    if (q && (!slid || (nq > 0 && shorter(*q, qs[0]))) &&
                        std::none_of(qs, qs + nq, [&](const GridPoint& x) { return x.at == q->at; }))
                        qs[nq++] = *q;
                };
                GridPoint q1s[3], q2s[5];
                int nq1 = 0, nq2 = 0;
                add(q1s, nq1, 0, seg.c1, d1, false);
                for (std::size_t k = 0; k < c2s.size(); ++k) add(q2s, nq2, 1 + static_cast<int>(k), c2s[k], d2, false);
                if (found_at < 0) {
                    for (std::size_t k = 0; k < c1_slid.size(); ++k) add(q1s, nq1, 4 + static_cast<int>(k), c1_slid[k], d1, true);
                    for (std::size_t k = 0; k < c2_slid.size(); ++k) add(q2s, nq2, 6 + static_cast<int>(k), c2_slid[k], d2, true);
                }
                const char lc = static_cast<char>('C' + d), ls = static_cast<char>('S' + d);
                for (const GridPoint& q2 : std::span(q2s, nq2)) {
                    for (const GridPoint& q1 : std::span(q1s, nq1))
                        offer_lazy(lc, packed_size(lc, {q1.sx, q1.sy, q2.sx, q2.sy, px, py}, pen.pack),
                                   [&] { return std::vector<std::string>{q1.x(), q1.y(), q2.x(), q2.y(), p->x, p->y}; }, p->at, 'c', q2.at,
                                   [&] { return within({cur, q1.at, q2.at, p->at}, r); });
                    offer_lazy(ls, packed_size(ls, {q2.sx, q2.sy, px, py}, pen.pack),
                               [&] { return std::vector<std::string>{q2.x(), q2.y(), p->x, p->y}; }, p->at, 'c', q2.at,
                               [&] { return within({cur, reflected, q2.at, p->at}, r); });
                }
            }
            if (found_at < 0 && out.size() > before) found_at = sum;
        }
    }
    return out;
}

// A run of cubics segs[0..m), the first from `start`: what arc_choice and
// ellipse_arc_choice fit an arc to.
template <class Segment>
struct CubicRun {
    Vec2 start;
    const Segment* segs;
    std::size_t m;
    CubicBezier cubic(std::size_t k) const { return {k == 0 ? start : segs[k - 1].p, segs[k].c1, segs[k].c2, segs[k].p}; }
    Vec2 end() const { return segs[m - 1].p; }
    // Its middle: the middle joint, or the middle cubic's midpoint.
    Vec2 middle() const { return m % 2 == 0 ? segs[m / 2 - 1].p : cubic(m / 2).eval(0.5); }
};

// `angle` as an angle from `from` turned the way of `delta` (the arc's sweep): from + x, x of delta's sign.
inline double angle_along(double angle, double from, double delta) {
    constexpr double pi = std::numbers::pi;
    double x = std::remainder(angle - from, 2 * pi);
    if (delta > 0 && x < 0) x += 2 * pi;
    if (delta < 0 && x > 0) x -= 2 * pi;
    return from + x;
}

// The angles the reader's arc is cut at to meet the run piece by piece: its
// start, each joint's (joint_angle(point)), its end.
template <class Segment, class JointAngle>
std::vector<double> piece_angles(const ArcResult& arc, const CubicRun<Segment>& run, JointAngle joint_angle) {
    std::vector<double> t{arc.theta1};
    for (std::size_t k = 1; k < run.m; ++k) t.push_back(angle_along(joint_angle(run.segs[k - 1].p), arc.theta1, arc.delta));
    t.push_back(arc.theta1 + arc.delta);
    return t;
}

// The run segs[0..m) (cubics, the first from exact_cur) as one circular
// arc `A R R 0 large sweep x y`: the circle through the run's ends and
// middle; R and the end the shortest numbers within a few budgets; the arc
// the reader draws from pen.cur (its centre by arc.hpp, the reader's own
// computation) cut at the angles of the exact joints, each piece bounded
// against its exact cubic by arc_distance_bound. The cheapest proved
// within r that costs less than limit() (called only for a run that passes
// the cheap refusal), with its bound.
template <class Segment, class Limit>
std::optional<std::pair<Choice, double>> arc_choice(const Pen& pen, Vec2 exact_cur, const Segment* segs, std::size_t m, double r,
                                                    Limit limit) {
    constexpr double pi = std::numbers::pi;
    const CubicRun<Segment> run{exact_cur, segs, m};
    auto cubic = [&](std::size_t k) { return run.cubic(k); };
    const Vec2 P = exact_cur, Q = run.end(), M = run.middle();
    // The circle through P, M, Q (relative to P).
    const Vec2 b = M - P, c = Q - P;
    const double d = 2 * cross(b, c);
    if (!(std::fabs(d) > 1e-12 * dot(c, c))) return std::nullopt;
    const Vec2 centre = P + Vec2{(c.y * dot(b, b) - b.y * dot(c, c)) / d, (b.x * dot(c, c) - c.x * dot(b, b)) / d};
    const double R0 = dist(P, centre);
    auto turn = [&](Vec2 x, Vec2 y) { return std::atan2(cross(x - centre, y - centre), dot(x - centre, y - centre)); };
    const double a1 = turn(P, M), a2 = turn(M, Q), total = a1 + a2;
    if (!(a1 * a2 > 0) || !(std::fabs(total) < 2 * pi - 1e-9)) return std::nullopt;
    // Cheap refusal: the run's points off the circle by more than r. The
    // radius tried is the middle of the sampled ones (a cubic circle bulges
    // out between its joints).
    double lo = R0, hi = R0;
    for (std::size_t k = 0; k < m; ++k)
        for (double u : {0.2, 0.5, 0.8}) {
            double rho = dist(cubic(k).eval(u), centre);
            if (!(std::fabs(rho - R0) <= r)) return std::nullopt;
            lo = std::min(lo, rho), hi = std::max(hi, rho);
        }
    const double Rfit = 0.5 * (lo + hi);
    const bool large = std::fabs(total) > pi, sweep = total > 0;
    const std::size_t most = limit();
    std::optional<std::pair<Choice, double>> best;
    const Vec2 zero{};
    std::vector<double> radii;
    for (double rw : {0.5, 0.25, 0.0625}) {
        auto R = shortest_in(Rfit - rw * r, Rfit + rw * r, Rfit);
        if (!R || std::find(radii.begin(), radii.end(), R->value) != radii.end()) continue;
        radii.push_back(R->value);
        for (bool rel : {false, true}) {
            Vec2 last_end{INFINITY, INFINITY};
            for (double ew : {0.5, 0.9}) {
                Vec2 o = rel ? pen.cur : zero;
                auto e = choose_point(Q, ew * r, o);
                if (!e || e->at == pen.cur || e->at == last_end) continue;
                last_end = e->at;
                Choice ch{0, static_cast<char>(rel ? 'a' : 'A'), {R->text, R->text, "0", large ? "1" : "0", sweep ? "1" : "0", e->x, e->y}, e->at,
                          e->at, 0};
                ch.cost = encoded_size(ch.letter, ch.nums, pen.pack);
                if (ch.cost >= most || (best && ch.cost >= best->first.cost)) continue;
                ArcResult arc = arc_to_cubics(ArcParams{pen.cur, R->value, R->value, 0, large, sweep, e->at}, 0, [](const CubicBezier&) {});
                if (arc.kind != ArcResult::cubics || !(arc.delta * total > 0)) continue;
                const std::vector<double> t = piece_angles(arc, run, [&](Vec2 p) {
                    const Vec2 v = p - arc.center;
                    return std::atan2(v.y, v.x);
                });
                // The reader's centre is a rounded computation, ill-conditioned
                // near a half circle (a square root of a difference): room for
                // a relative 1e-7 of the radius. What is recorded as proved is r.
                const double room = r - 1e-7 * arc.rx;
                bool proved = room > 0;
                for (std::size_t k = 0; k < m && proved; ++k)
                    proved = (t[k + 1] - t[k]) * arc.delta > 0 && within_arc_distance_bound(cubic(k), arc.center, arc.rx, t[k], t[k + 1], room);
                if (proved) best = std::pair{std::move(ch), r};
            }
        }
    }
    return best;
}


// The run segs[0..m) (cubics, the first from exact_cur) as one elliptic
// arc `A rx ry φ large sweep x y`: the conic fitted (least squares, x² and
// y² coefficients summing to 1) through points of the run, when it is an
// ellipse that is not a circle; rx, ry, φ and the end the shortest numbers
// within a few budgets; proved against the true arc the reader draws from
// pen.cur (its centre, radii and angles by arc.hpp): the exact cubics
// mapped by the inverse of the ellipse's map (unit circle → ellipse, whose
// largest stretch is max(rx, ry)) and bounded against the unit circle's arc
// by arc_distance_bound within tol / max(rx, ry) (|A x − A y| ≤ ‖A‖·|x − y|),
// less room for the reader's centre and the mapping's rounding. As
// arc_choice: the cheapest proved that costs less than limit().
template <class Segment, class Limit>
std::optional<std::pair<Choice, double>> ellipse_arc_choice(const Pen& pen, Vec2 exact_cur, const Segment* segs, std::size_t m, double r,
                                                            Limit limit) {
    constexpr double pi = std::numbers::pi;
    const CubicRun<Segment> run{exact_cur, segs, m};
    auto cubic = [&](std::size_t k) { return run.cubic(k); };
    const Vec2 P = exact_cur, Q = run.end();
    const double s = dist(P, Q);
    if (!(s > 0)) return std::nullopt;
    // Points of the run relative to P, scaled by the chord (conditioning).
    std::vector<Vec2> pts;
    for (std::size_t k = 0; k < m; ++k)
        for (double u : {0.0, 0.25, 0.5, 0.75}) pts.push_back((cubic(k).eval(u) - P) / s);
    pts.push_back((Q - P) / s);
    // A(x² − y²) + Bxy + Dx + Ey + F = −y² (C = 1 − A): normal equations.
    double N[5][6] = {};
    for (Vec2 q : pts) {
        const double row[5] = {q.x * q.x - q.y * q.y, q.x * q.y, q.x, q.y, 1}, rhs = -q.y * q.y;
        for (int i = 0; i < 5; ++i) {
            for (int j = 0; j < 5; ++j) N[i][j] += row[i] * row[j];
            N[i][5] += row[i] * rhs;
        }
    }
    for (int c = 0; c < 5; ++c) {
        int piv = c;
        for (int i = c + 1; i < 5; ++i)
            if (std::fabs(N[i][c]) > std::fabs(N[piv][c])) piv = i;
        if (!(std::fabs(N[piv][c]) > 1e-14)) return std::nullopt;
        for (int j = 0; j < 6; ++j) std::swap(N[c][j], N[piv][j]);
        for (int i = 0; i < 5; ++i) {
            if (i == c) continue;
            const double f = N[i][c] / N[c][c];
            for (int j = c; j < 6; ++j) N[i][j] -= f * N[c][j];
        }
    }
    const double A = N[0][5] / N[0][0], B = N[1][5] / N[1][1], D = N[2][5] / N[2][2], E = N[3][5] / N[3][3], F = N[4][5] / N[4][4];
    const double C = 1 - A, disc = B * B - 4 * A * C;
    if (!(disc < 0)) return std::nullopt;
    const double x0 = (2 * C * D - B * E) / disc, y0 = (2 * A * E - B * D) / disc, F0 = F + (D * x0 + E * y0) / 2;
    const double th = 0.5 * std::atan2(B, A - C), ct = std::cos(th), st = std::sin(th);
    const double l1 = A * ct * ct + B * st * ct + C * st * st, l2 = A * st * st - B * st * ct + C * ct * ct;
    if (!(-F0 / l1 > 0) || !(-F0 / l2 > 0)) return std::nullopt;
    const double Rx = s * std::sqrt(-F0 / l1), Ry = s * std::sqrt(-F0 / l2);
    const Vec2 centre = P + s * Vec2{x0, y0};
    if (!std::isfinite(Rx) || !std::isfinite(Ry) || std::fabs(Rx - Ry) <= r) return std::nullopt;  // a circle: arc_choice's
    const double phi_deg = th * (180 / pi);
    auto unit = [&](Vec2 x, Vec2 c, double rx, double ry, double cs, double sn) {
        const Vec2 d = x - c;
        return Vec2{(cs * d.x + sn * d.y) / rx, (-sn * d.x + cs * d.y) / ry};
    };
    // Cheap refusal: a point at unit radius ρ is at least |ρ − 1|·min(rx, ry) off the ellipse.
    const double lo_r = std::min(Rx, Ry);
    for (std::size_t k = 0; k < m; ++k)
        for (double u : {0.2, 0.5, 0.8}) {
            const Vec2 q = unit(cubic(k).eval(u), centre, Rx, Ry, ct, st);
            if (!(std::fabs(std::sqrt(dot(q, q)) - 1) * lo_r <= r)) return std::nullopt;
        }
    const Vec2 M = run.middle();
    const Vec2 uP = unit(P, centre, Rx, Ry, ct, st), uM = unit(M, centre, Rx, Ry, ct, st), uQ = unit(Q, centre, Rx, Ry, ct, st);
    auto turn = [](Vec2 x, Vec2 y) { return std::atan2(cross(x, y), dot(x, y)); };
    const double a1 = turn(uP, uM), a2 = turn(uM, uQ), total = a1 + a2;
    if (!(a1 * a2 > 0) || !(std::fabs(total) < 2 * pi - 1e-9)) return std::nullopt;
    const bool large = std::fabs(total) > pi, sweep = total > 0;
    const std::size_t most = limit();
    std::optional<std::pair<Choice, double>> best;
    const Vec2 zero{};
    const double big = std::max(Rx, Ry);
    for (double rw : {0.25, 0.0625}) {
        auto nrx = shortest_in(Rx - rw * r, Rx + rw * r, Rx), nry = shortest_in(Ry - rw * r, Ry + rw * r, Ry);
        const double dphi = rw * r / big * (180 / pi);
        auto nphi = shortest_in(phi_deg - dphi, phi_deg + dphi, phi_deg);
        if (!nrx || !nry || !nphi) continue;
        for (bool rel : {false, true}) {
            for (double ew : {0.5, 0.9}) {
                const Vec2 o = rel ? pen.cur : zero;
                auto e = choose_point(Q, ew * r, o);
                if (!e || e->at == pen.cur) continue;
                Choice ch{0, static_cast<char>(rel ? 'a' : 'A'), {nrx->text, nry->text, nphi->text, large ? "1" : "0", sweep ? "1" : "0", e->x, e->y},
                          e->at, e->at, 0};
                ch.cost = encoded_size(ch.letter, ch.nums, pen.pack);
                if (ch.cost >= most || (best && ch.cost >= best->first.cost)) continue;
                ArcResult arc = arc_to_cubics(ArcParams{pen.cur, nrx->value, nry->value, nphi->value, large, sweep, e->at}, 0,
                                              [](const CubicBezier&) {});
                if (arc.kind != ArcResult::cubics || !(arc.delta * total > 0)) continue;
                const double ph = nphi->value * (pi / 180), cs = std::cos(ph), sn = std::sin(ph);
                const double stretch = std::max(arc.rx, arc.ry);
                double coords = std::fabs(arc.center.x) + std::fabs(arc.center.y) + stretch;
                auto map = [&](Vec2 x) { return unit(x, arc.center, arc.rx, arc.ry, cs, sn); };
                const std::vector<double> t = piece_angles(arc, run, [&](Vec2 p) {
                    const Vec2 v = map(p);
                    return std::atan2(v.y, v.x);
                });
                // Room: the reader's centre (a relative 1e-7 of the radius, as
                // for circles) and the mapping's rounding (ulps of the
                // coordinates, stretched back by max/min radius).
                const double room = r - 1e-7 * stretch - 64 * std::numeric_limits<double>::epsilon() * coords * stretch / std::min(arc.rx, arc.ry);
                bool proved = room > 0;
                // A piece is bounded against its arc whole when that spans at
                // most 90° (arc_distance_bound's limit), else as its two
                // de Casteljau halves (exact sub-curves) against the arc cut
                // at its mapped midpoint's angle.
                auto prove_piece = [&](const CubicBezier& c, double t0, double t1) {
                    const CubicBezier u{map(c.p0), map(c.p1), map(c.p2), map(c.p3)};
                    if (!((t1 - t0) * arc.delta > 0)) return false;
                    if (std::fabs(t1 - t0) <= pi / 2) return within_arc_distance_bound(u, Vec2{0, 0}, 1, t0, t1, room / stretch);
                    auto [h0, h1] = u.split(0.5);
                    const double tm = angle_along(std::atan2(h0.p3.y, h0.p3.x), t0, arc.delta);
                    return (tm - t0) * arc.delta > 0 && (t1 - tm) * arc.delta > 0 && std::fabs(tm - t0) <= pi / 2 && std::fabs(t1 - tm) <= pi / 2 &&
                           within_arc_distance_bound(h0, Vec2{0, 0}, 1, t0, tm, room / stretch) &&
                           within_arc_distance_bound(h1, Vec2{0, 0}, 1, tm, t1, room / stretch);
                };
                for (std::size_t k = 0; k < m && proved; ++k) proved = prove_piece(cubic(k), t[k], t[k + 1]);
                if (proved) best = std::pair{std::move(ch), r};
            }
        }
    }
    return best;
}

// Every digit of v (the shortest text that reads back as v), without the
// leading zero SVG does not need (`.5`, `-.5`).
inline std::string exact_number(double v) {
    std::string t = number_string(v);
    if (t.starts_with("0.")) t.erase(0, 1);
    else if (t.starts_with("-0.")) t.erase(1, 1);
    return t;
}

// `target` written with every digit, as an offset from `origin`: nothing
// when a reader's origin + offset would not give target back bit for bit.
inline std::optional<PointChoice> exact_point(Vec2 target, Vec2 origin) {
    const Vec2 o = target - origin;
    if (!(origin + o == target)) return std::nullopt;
    return PointChoice{exact_number(o.x), exact_number(o.y), target, 0};
}

}  // namespace splice::formats::min_path_choices
