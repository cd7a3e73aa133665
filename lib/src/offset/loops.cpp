// Offsets of chains: the raw offset (each cubic's, arcs at the corners) and
// the removal of its loops (offset.hpp's "Loops").
#include <splice/offset.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <map>
#include <utility>

#include "internal.hpp"

namespace splice {
namespace {

using namespace detail;

// ---- self-intersections -----------------------------------------------------

struct Hit {
    double s, u;  // parameters on the first and second cubic
};

bool overlap(const Rect& a, const Rect& b) {
    return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y;
}

// Crossings of a over [s0, s1] and b over [u0, u1] by subdividing both.
// `adjacent`: b starts where a ends; that shared point is not a crossing.
void intersect(const CubicBezier& a, double s0, double s1, const CubicBezier& b, double u0, double u1, double eps,
               bool adjacent, int depth, std::vector<Hit>& out, int& budget) {
    if (--budget < 0) return;
    if (adjacent && s0 > 1 - 1e-3 && u1 < 1e-3) return;
    Rect ra = control_bounds(a), rb = control_bounds(b);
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

// The pairs (i < j) of boxes that overlap, ascending, found through a uniform
// grid (about as many cells as boxes, coarsened while big boxes would list
// too many entries): each pair is met in the one cell holding the larger of
// the two boxes' lower corners, so the work grows with the boxes and the pairs
// that are close, not with all pairs.
std::vector<std::pair<std::uint32_t, std::uint32_t>> overlapping_pairs(const std::vector<Rect>& boxes) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
    Rect all;
    for (const Rect& r : boxes) all.add(r);
    if (boxes.size() < 2) return out;
    const double w = all.width(), h = all.height();
    long nx = std::clamp(static_cast<long>(std::sqrt(static_cast<double>(boxes.size()))), 1L, 4096L), ny = nx;
    double cell_x = 1, cell_y = 1;
    auto cx = [&](double x) { return std::clamp(static_cast<long>((x - all.min.x) / cell_x), 0L, nx - 1); };
    auto cy = [&](double y) { return std::clamp(static_cast<long>((y - all.min.y) / cell_y), 0L, ny - 1); };
    for (;;) {
        cell_x = w > 0 ? w / static_cast<double>(nx) : 1;
        cell_y = h > 0 ? h / static_cast<double>(ny) : 1;
        double entries = 0;
        for (const Rect& r : boxes)
            entries += static_cast<double>(cx(r.max.x) - cx(r.min.x) + 1) * static_cast<double>(cy(r.max.y) - cy(r.min.y) + 1);
        if (entries <= 16.0 * static_cast<double>(boxes.size()) + 1024 || (nx == 1 && ny == 1)) break;
        nx = std::max(1L, nx / 2), ny = std::max(1L, ny / 2);
    }
    std::vector<std::pair<long, std::uint32_t>> items;  // (cell, box)
    for (std::size_t k = 0; k < boxes.size(); ++k)
        for (long y = cy(boxes[k].min.y); y <= cy(boxes[k].max.y); ++y)
            for (long x = cx(boxes[k].min.x); x <= cx(boxes[k].max.x); ++x)
                items.push_back({y * nx + x, static_cast<std::uint32_t>(k)});
    std::sort(items.begin(), items.end());
    for (std::size_t a = 0; a < items.size();) {
        std::size_t b = a;
        while (b < items.size() && items[b].first == items[a].first) ++b;
        const long cell = items[a].first;
        for (std::size_t i = a; i < b; ++i)
            for (std::size_t j = i + 1; j < b; ++j) {
                const Rect &ri = boxes[items[i].second], &rj = boxes[items[j].second];
                if (!overlap(ri, rj)) continue;
                long x = std::max(cx(ri.min.x), cx(rj.min.x)), y = std::max(cy(ri.min.y), cy(rj.min.y));
                if (y * nx + x == cell) out.push_back({items[i].second, items[j].second});  // i < j: sorted by box
            }
        a = b;
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<Crossing> self_crossings(const std::vector<OffsetPiece>& p, bool closed, double eps) {
    std::vector<Crossing> out;
    std::vector<Rect> boxes;
    for (const auto& q : p) boxes.push_back(control_bounds(q.c));
    std::size_t n = p.size();
    for (auto [bi, bj] : overlapping_pairs(boxes)) {
        const std::size_t i = bi, j = bj;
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

// Whether the stretch between positions a < b holds a reversed piece (by
// more than 1e-9 of it); `before[k]` counts the reversed pieces before k.
bool any_reversed(const std::vector<OffsetPiece>& p, const std::vector<std::size_t>& before, double a, double b) {
    auto partly = [&](std::size_t k) {
        if (k >= p.size() || !p[k].reversed || !(k + 1 > a && k < b)) return false;
        double lo = std::max(a, static_cast<double>(k)), hi = std::min(b, static_cast<double>(k + 1));
        return hi - lo > 1e-9;
    };
    if (!(b > a)) return false;
    auto k0 = static_cast<std::size_t>(std::max(0.0, std::floor(a)));
    auto k1 = static_cast<std::size_t>(std::min(static_cast<double>(p.size()), std::floor(b)));
    if (partly(k0) || partly(k1)) return true;
    return k1 > k0 + 1 && before[k1] - before[k0 + 1] > 0;  // the whole pieces between
}

// The pieces of p between positions a < b (a part of a piece cut by de Casteljau).
void copy_span(const std::vector<OffsetPiece>& p, double a, double b, std::vector<CubicBezier>& out) {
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
OffsetPath remove_loops(const std::vector<OffsetPiece>& p, bool closed, double eps) {
    OffsetPath out;
    out.closed = closed;
    auto xs = self_crossings(p, closed, eps);
    double n = static_cast<double>(p.size());
    struct Loop {
        double from, to;  // positions; to may exceed n (across the seam)
    };
    std::vector<std::size_t> before(p.size() + 1, 0);
    for (std::size_t k = 0; k < p.size(); ++k) before[k + 1] = before[k] + (p[k].reversed ? 1 : 0);
    std::vector<Loop> cand;
    for (const auto& x : xs) {
        Loop l{x.a, x.b};
        if (closed && n - (x.b - x.a) < x.b - x.a) l = {x.b, x.a + n};
        bool rev = l.to <= n ? any_reversed(p, before, l.from, l.to)
                             : any_reversed(p, before, l.from, n) || any_reversed(p, before, 0, l.to - n);
        if (rev) cand.push_back(l);
    }
    std::sort(cand.begin(), cand.end(), [](const Loop& x, const Loop& y) { return x.to - x.from < y.to - y.from; });
    auto inside = [&](double v, const Loop& l) {  // v in [from, to] on the circle (or the line)
        if (closed && v < l.from) v += n;
        return v >= l.from && v <= l.to;
    };
    // The loops taken are disjoint (one overlapping another is not taken): a
    // candidate can only be refused by the one holding its start or its end;
    // those with their start inside it lie inside it and are replaced (so each
    // loop is visited about once however long the candidates).
    std::vector<Loop> kept;
    std::vector<bool> alive;
    std::multimap<double, std::size_t> starts;  // start positions mod n → index in `kept`
    auto holder = [&](double x, std::vector<std::size_t>& ids) {  // the taken loop that may hold position x
        if (auto it = starts.upper_bound(x); it != starts.begin()) ids.push_back(std::prev(it)->second);
        if (closed && !starts.empty()) ids.push_back(std::prev(starts.end())->second);
    };
    for (const auto& l : cand) {
        if (l.to - l.from >= n - 1e-9) continue;
        std::vector<std::size_t> near;
        holder(std::fmod(l.from, n), near);
        holder(std::fmod(l.to, n), near);
        const std::size_t boundary = near.size();
        bool ok = true;
        std::vector<std::size_t> nested;
        auto judge = [&](std::size_t i) {
            const Loop& t = kept[i];
            bool a_in = inside(std::fmod(t.from, n), l), b_in = inside(std::fmod(t.to, n), l);
            bool l_in = inside(std::fmod(l.from, n), t) && inside(std::fmod(l.to, n), t);
            if (a_in && b_in) nested.push_back(i);      // t inside l: l replaces it
            else if (a_in || b_in || l_in) ok = false;  // partial overlap (or inside t already)
        };
        for (std::size_t k = 0; k < boundary && ok; ++k) judge(near[k]);
        auto interior = [&](double lo, double hi) {
            for (auto it = starts.lower_bound(lo); ok && it != starts.end() && it->first <= hi; ++it)
                if (std::find(near.begin(), near.begin() + boundary, it->second) == near.begin() + boundary) judge(it->second);
        };
        if (ok) interior(l.from, l.to);
        if (ok && closed && l.to >= n) interior(0, l.to - n);
        if (!ok) continue;
        auto erase = [](std::multimap<double, std::size_t>& m, double key, std::size_t id) {
            for (auto [it, end] = m.equal_range(key); it != end; ++it)
                if (it->second == id) return void(m.erase(it));
        };
        std::sort(nested.begin(), nested.end());
        nested.erase(std::unique(nested.begin(), nested.end()), nested.end());
        for (std::size_t i : nested) {
            alive[i] = false;
            erase(starts, std::fmod(kept[i].from, n), i);
        }
        starts.insert({std::fmod(l.from, n), kept.size()});
        kept.push_back(l);
        alive.push_back(true);
    }
    std::vector<Loop> taken;
    for (std::size_t i = 0; i < kept.size(); ++i)
        if (alive[i]) taken.push_back(kept[i]);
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
double raw_offset(std::span<const CubicBezier> chain, bool closed, double d, double tol,
                  std::vector<OffsetPiece>& out) {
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

OffsetResult offset_chain(std::span<const CubicBezier> chain, bool closed, const OffsetOptions& options) {
    OffsetResult r;
    if (chain.empty()) return r;
    if (options.distance == 0) {
        r.paths.push_back({std::vector<CubicBezier>(chain.begin(), chain.end()), closed});
        return r;
    }
    std::vector<OffsetPiece> raw;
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

}  // namespace splice
