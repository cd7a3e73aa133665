// Offsets of chains: the raw offset (each cubic's, arcs at the corners) and
// the removal of its loops (offset.hpp's "Loops").
#include <splice/offset.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <map>
#include <tuple>
#include <unordered_map>
#include <utility>

#include <splice/distance.hpp>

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

// The pairs (a, b), a from `as`, b from `bs` (box indices into `boxes`),
// whose boxes overlap, found through a uniform grid over both sets (about as
// many cells as boxes, coarsened while big boxes would list too many
// entries): each pair is met in the one cell holding the larger of the two
// boxes' lower corners, and within a cell only boxes of different sets are
// paired, so the work grows with the boxes and the pairs that are close, not
// with all pairs, nor with the pairs inside one set.
std::vector<std::pair<std::size_t, std::size_t>> overlapping_pairs(const std::vector<Rect>& boxes,
                                                                   const std::vector<std::size_t>& as,
                                                                   const std::vector<std::size_t>& bs) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    if (as.empty() || bs.empty()) return out;
    Rect all;
    for (std::size_t k : as) all.add(boxes[k]);
    for (std::size_t k : bs) all.add(boxes[k]);
    const double count = static_cast<double>(as.size() + bs.size());
    const double w = all.width(), h = all.height();
    long nx = std::clamp(static_cast<long>(std::sqrt(count)), 1L, 4096L), ny = nx;
    double cell_x = 1, cell_y = 1;
    auto cx = [&](double x) { return std::clamp(static_cast<long>((x - all.min.x) / cell_x), 0L, nx - 1); };
    auto cy = [&](double y) { return std::clamp(static_cast<long>((y - all.min.y) / cell_y), 0L, ny - 1); };
    auto cells = [&](const Rect& r) {
        return static_cast<double>(cx(r.max.x) - cx(r.min.x) + 1) * static_cast<double>(cy(r.max.y) - cy(r.min.y) + 1);
    };
    for (;;) {
        cell_x = w > 0 ? w / static_cast<double>(nx) : 1;
        cell_y = h > 0 ? h / static_cast<double>(ny) : 1;
        double entries = 0;
        for (std::size_t k : as) entries += cells(boxes[k]);
        for (std::size_t k : bs) entries += cells(boxes[k]);
        if (entries <= 16.0 * count + 1024 || (nx == 1 && ny == 1)) break;
        nx = std::max(1L, nx / 2), ny = std::max(1L, ny / 2);
    }
    struct Item {
        long cell;
        bool second;  // from bs
        std::size_t box;
        bool operator<(const Item& o) const { return std::tie(cell, second, box) < std::tie(o.cell, o.second, o.box); }
    };
    std::vector<Item> items;
    auto list = [&](const std::vector<std::size_t>& set, bool second) {
        for (std::size_t k : set)
            for (long y = cy(boxes[k].min.y); y <= cy(boxes[k].max.y); ++y)
                for (long x = cx(boxes[k].min.x); x <= cx(boxes[k].max.x); ++x) items.push_back({y * nx + x, second, k});
    };
    list(as, false);
    list(bs, true);
    std::sort(items.begin(), items.end());
    for (std::size_t a = 0; a < items.size();) {
        std::size_t m = a, b = a;
        while (b < items.size() && items[b].cell == items[a].cell) ++b;
        while (m < b && !items[m].second) ++m;  // [a, m) from as, [m, b) from bs
        const long cell = items[a].cell;
        for (std::size_t i = a; i < m; ++i)
            for (std::size_t j = m; j < b; ++j) {
                const Rect &ri = boxes[items[i].box], &rj = boxes[items[j].box];
                if (!overlap(ri, rj)) continue;
                long x = std::max(cx(ri.min.x), cx(rj.min.x)), y = std::max(cy(ri.min.y), cy(rj.min.y));
                if (y * nx + x == cell) out.push_back({items[i].box, items[j].box});
            }
        a = b;
    }
    return out;
}

// The crossings between pieces i and j of p (positions i + s and j + u).
void crossings_of(const std::vector<OffsetPiece>& p, bool closed, double eps, std::size_t i, std::size_t j,
                  std::vector<Crossing>& out) {
    if (i > j) std::swap(i, j);
    const std::size_t n = p.size();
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

// The source chain, for the tests of a window around a reversed stretch.
struct Source {
    std::vector<const CubicBezier*> segs;
    std::vector<Rect> boxes;
    bool closed = false;
    double d = 0, tol = 0, eps = 0;
};

// The crossings of source cubics i < j (away from the point two neighbours share).
std::vector<Hit> source_crossings(const Source& s, std::size_t i, std::size_t j) {
    const std::size_t m = s.segs.size();
    std::vector<Hit> hits;
    int budget = 20000;
    if (s.closed && i == 0 && j == m - 1 && m > 2) {
        intersect(*s.segs[j], 0, 1, *s.segs[i], 0, 1, s.eps, true, 0, hits, budget);
        for (auto& h : hits) std::swap(h.s, h.u);
    } else {
        intersect(*s.segs[i], 0, 1, *s.segs[j], 0, 1, s.eps, j == i + 1, 0, hits, budget);
    }
    return hits;
}

// Whether the source cubics listed (in order along the chain) make a loop of
// their own larger than 2|D| across: the stretch between two points where
// it crosses itself is wider or taller than 2|D|. Such a loop has an offset
// of its own (a figure-eight's lobe); a smaller one (a curl) lies inside the
// band its neighbours' offsets bound.
bool source_lobe(const Source& s, const std::vector<std::size_t>& ids) {
    std::vector<std::size_t> at(s.segs.size(), 0);
    for (std::size_t k = 0; k < ids.size(); ++k) at[ids[k]] = k;
    const double wide = 2 * std::fabs(s.d);
    for (auto [i, j] : overlapping_pairs(s.boxes, ids, ids)) {
        if (!(at[i] < at[j])) continue;
        for (const Hit& h : source_crossings(s, std::min(i, j), std::max(i, j))) {
            // The stretch from the crossing on the first (along the window) to the one on the second.
            const bool swapped = i > j;
            double from = swapped ? h.u : h.s, to = swapped ? h.s : h.u;
            Rect r = tight_bounds(s.segs[i]->subsegment(from, 1));
            r.add(tight_bounds(s.segs[j]->subsegment(0, to)));
            for (std::size_t k = at[i] + 1; k < at[j] && !(std::max(r.width(), r.height()) > wide); ++k)
                r.add(s.boxes[ids[k]]);
            if (std::max(r.width(), r.height()) > wide) return true;
        }
    }
    return false;
}

// Whether piece q comes closer than |D| − 2·TOL to the source cubics listed
// (at its quarter points): it lies inside the band the offset bounds.
bool inside_band(const Source& s, const CubicBezier& q, const std::vector<std::size_t>& ids) {
    const double reach = std::fabs(s.d) - 2 * s.tol;
    if (!(reach > 0)) return false;
    for (double t : {0.25, 0.5, 0.75}) {
        Vec2 pt = q.eval(t);
        for (std::size_t k : ids) {
            const Rect& r = s.boxes[k];
            if (pt.x < r.min.x - reach || pt.x > r.max.x + reach || pt.y < r.min.y - reach || pt.y > r.max.y + reach) continue;
            if (nearest_point(*s.segs[k], pt).distance < reach) return true;
        }
    }
    return false;
}

// The crossings that may close a loop (offset.hpp's "Loops"). For each
// reversed stretch (a run of reversed pieces) a window of the offset around
// it is searched for crossings of its left part with the rest and of the
// stretch with its right part:
//  1. 1, 2, 4, … pieces on each side, until the window holds a crossing of
//     the offset before the stretch with the offset after it (the loop that
//     closes it) or the whole offset; then twice as wide once more (the
//     loops about that one);
//  2. then twice as wide again while the pieces the window gains lie near
//     the stretch (their boxes meet its box grown by 2|D|) or inside the band
//     of width |D| about the source under the window, and that source makes
//     no loop wider than 2|D| (source_lobe): loops around loops, several
//     stretches whose loops nest, as on the inner side of a spike or round a
//     small curl of the curve, lie there.
// The crossings of the last window are the candidates. Crossings of parts of
// the offset far from every reversed stretch (the offsets of the curve's own
// crossings) are never looked for, so the work grows with the stretches and
// the offset near them, not with all the crossings of the offset.
std::vector<Crossing> closing_crossings(const std::vector<OffsetPiece>& p, const Source& src, double eps,
                                        const ProgressFn& progress, std::size_t done, std::size_t total) {
    const bool closed = src.closed;
    const std::size_t n = p.size(), m = src.segs.size();
    std::vector<Crossing> out;
    std::vector<Rect> boxes;
    boxes.reserve(n);
    for (const auto& q : p) boxes.push_back(control_bounds(q.c));
    // The runs of reversed pieces: first piece and count (on a closed offset a
    // run may cross the seam; one covering everything has no outside).
    std::vector<std::pair<std::size_t, std::size_t>> runs;
    for (std::size_t k = 0; k < n;) {
        if (!p[k].reversed) {
            ++k;
            continue;
        }
        std::size_t c = 0;
        while (k + c < n && p[k + c].reversed) ++c;
        runs.push_back({k, c});
        k += c;
    }
    if (closed && runs.size() > 1 && runs.front().first == 0 && runs.back().first + runs.back().second == n) {
        runs.front() = {runs.back().first, runs.back().second + runs.front().second};
        runs.pop_back();
    }
    total += runs.size();
    std::vector<std::size_t> as, bs, ids;
    // Each pair's crossings are found once (the windows of neighbouring runs, and the
    // wider windows of one run, meet the same pairs again).
    std::unordered_map<std::uint64_t, std::pair<std::size_t, std::size_t>> met;  // pair → range in `known`
    std::vector<Crossing> known;
    auto pair_crossings = [&](std::size_t i, std::size_t j, std::vector<Crossing>& here) {
        if (i > j) std::swap(i, j);
        auto [it, fresh] = met.try_emplace(static_cast<std::uint64_t>(i) * n + j, known.size(), 0);
        if (fresh) {
            crossings_of(p, closed, eps, i, j, known);
            it->second.second = known.size() - it->second.first;
        }
        here.insert(here.end(), known.begin() + static_cast<std::ptrdiff_t>(it->second.first),
                    known.begin() + static_cast<std::ptrdiff_t>(it->second.first + it->second.second));
    };
    // The crossings of the window of wl pieces left of the run and wr right of it.
    auto search = [&](std::size_t start, std::size_t count, std::size_t wl, std::size_t wr, std::vector<Crossing>& here) {
        as.clear(), bs.clear();
        for (std::size_t k = wl; k >= 1; --k) as.push_back((start + n - k) % n);
        for (std::size_t k = 0; k < count; ++k) as.push_back((start + k) % n), bs.push_back((start + k) % n);
        for (std::size_t k = 0; k < wr; ++k) bs.push_back((start + count + k) % n);
        bool straddles = false;  // a crossing of the left arm with the right one: the run's loop
        for (auto [i, j] : overlapping_pairs(boxes, as, bs)) {
            const bool i_run = (i + n - start) % n < count, j_run = (j + n - start) % n < count;
            if (i_run && j_run && i >= j) continue;  // met twice inside the run, and a piece with itself
            const std::size_t had = here.size();
            pair_crossings(i, j, here);
            if (!i_run && !j_run && here.size() > had) straddles = true;
        }
        return straddles;
    };
    std::vector<Crossing> found, wider;
    for (std::size_t r = 0; r < runs.size(); ++r) {
        if (progress && r % 64 == 0) progress(done + r, total);
        const auto [start, count] = runs[r];
        if (count >= n) break;
        const std::size_t outside = n - count;  // pieces not in the run
        // Pieces left of the run: start − 1, start − 2, …; right: start + count, …
        const std::size_t room_left = closed ? outside : start;
        const std::size_t room_right = closed ? outside : n - start - count;
        auto fit = [&](std::size_t& wl, std::size_t& wr) {
            wl = std::min(wl, room_left), wr = std::min(wr, room_right);
            if (closed && wl + wr > outside) wl = std::min(wl, outside / 2), wr = std::min(wr, outside - wl);
            return closed ? wl + wr >= outside : wl >= room_left && wr >= room_right;
        };
        // 1.
        std::size_t wl = 0, wr = 0;
        bool closes = false, all = false;
        for (std::size_t wdt = 1;; wdt *= 2) {
            wl = wr = wdt;
            all = fit(wl, wr);
            found.clear();
            if (search(start, count, wl, wr, found) && !closes) {
                closes = true;
                if (!all) continue;
            }
            if (closes || all) break;
        }
        // 2.
        if (!all) {
            Rect near;
            for (std::size_t k = 0; k < count; ++k) near.add(boxes[(start + k) % n]);
            const double g = 2 * std::fabs(src.d);
            near.min = near.min - Vec2{g, g}, near.max = near.max + Vec2{g, g};
            for (std::size_t wdt = 2 * std::max(wl, wr);; wdt *= 2) {
                std::size_t l = wdt, rr = wdt;
                const bool whole = fit(l, rr);
                if (l <= wl && rr <= wr) break;
                ids.clear();
                const std::size_t s0 = p[(start + n - l) % n].source, s1 = p[(start + count + rr - 1) % n].source;
                for (std::size_t k = s0;; k = (k + 1) % m) {
                    ids.push_back(k);
                    if (k == s1 || ids.size() >= m) break;
                }
                if (source_lobe(src, ids)) break;
                wider.clear();
                search(start, count, l, rr, wider);
                found.swap(wider);
                bool gains = false;  // a piece the window gained is near the stretch or inside the band
                auto gained = [&](std::size_t k) {
                    gains = gains || overlap(boxes[k], near) || inside_band(src, p[k].c, ids);
                };
                for (std::size_t k = wl + 1; k <= l && !gains; ++k) gained((start + n - k) % n);
                for (std::size_t k = wr; k < rr && !gains; ++k) gained((start + count + k) % n);
                wl = l, wr = rr;
                if (!gains || whole) break;
            }
        }
        out.insert(out.end(), found.begin(), found.end());
    }
    if (progress) progress(total, total);
    std::sort(out.begin(), out.end(), [](const Crossing& x, const Crossing& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
    out.erase(std::unique(out.begin(), out.end(), [](const Crossing& x, const Crossing& y) { return x.a == y.a && x.b == y.b; }),
              out.end());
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
OffsetPath remove_loops(const std::vector<OffsetPiece>& p, const Source& src, double eps, const ProgressFn& progress,
                        std::size_t done, std::size_t total) {
    const bool closed = src.closed;
    OffsetPath out;
    out.closed = closed;
    auto xs = closing_crossings(p, src, eps, progress, done, total);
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
                  std::vector<OffsetPiece>& out, std::vector<const CubicBezier*>& segs, const ProgressFn& progress,
                  std::size_t total) {
    double worst = 0;
    for (const auto& c : chain)
        if (legs(c) > 0) segs.push_back(&c);
    for (std::size_t i = 0; i < segs.size(); ++i) {
        if (progress && i % 256 == 0) progress(i, total);
        std::size_t before = out.size();
        worst = std::max(worst, offset_pieces(*segs[i], d, tol, out));
        if (before > 0 && out.size() > before) out[before].c.p0 = out[before - 1].c.p3;
        for (std::size_t k = before; k < out.size(); ++k) out[k].source = i;
        before = out.size();
        bool last = i + 1 == segs.size();
        if (last && !closed) break;
        const CubicBezier& next = *segs[last ? 0 : i + 1];
        Vec2 t1 = tangent(*segs[i], 1, false), t2 = tangent(next, 0, true);
        double phi = turn(t1, t2);
        if (std::fabs(phi) > 1e-9) arc_pieces(segs[i]->p3, out.back().c.p3, phi, tol, d * phi > 0, out, worst);
        for (std::size_t k = before; k < out.size(); ++k) out[k].source = i;
    }
    if (closed && !out.empty()) out.back().c.p3 = out.front().c.p0;
    return worst;
}

}  // namespace

OffsetResult offset_chain(std::span<const CubicBezier> chain, bool closed, const OffsetOptions& options,
                          const ProgressFn& progress) {
    OffsetResult r;
    if (chain.empty()) return r;
    if (options.distance == 0) {
        r.paths.push_back({std::vector<CubicBezier>(chain.begin(), chain.end()), closed});
        return r;
    }
    std::vector<OffsetPiece> raw;
    // Progress: the cubics offset, then the reversed stretches searched (their count is known then).
    const std::size_t n = chain.size();
    Source src;
    src.closed = closed;
    r.max_error = raw_offset(chain, closed, options.distance, options.tolerance, raw, src.segs, progress, n);
    if (raw.empty() || options.keep_loops) {
        if (progress) progress(n, n);
        if (raw.empty()) return r;
        OffsetPath path{{}, closed};
        for (const auto& p : raw) path.segments.push_back(p.c);
        r.paths.push_back(std::move(path));
        return r;
    }
    double eps = std::max(1e-9 * (chain_scale(chain) + std::fabs(options.distance)), 1e-3 * options.tolerance);
    src.d = options.distance, src.tol = options.tolerance, src.eps = eps;
    for (const CubicBezier* c : src.segs) src.boxes.push_back(control_bounds(*c));
    r.paths.push_back(remove_loops(raw, src, eps, progress, n, n));
    if (r.paths.back().segments.empty()) r.paths.pop_back();
    return r;
}

}  // namespace splice
