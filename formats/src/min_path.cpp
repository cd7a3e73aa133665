#include <splice/formats/min_path.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <optional>
#include <span>

#include <splice/arc.hpp>
#include <splice/distance.hpp>
#include <splice/formats/number.hpp>
#include <splice/quantize.hpp>

#include "min_path_choices.hpp"
#include "min_path_numbers.hpp"

namespace splice::formats {
namespace {

using namespace min_path_numbers;
using namespace min_path_choices;

// Segments with their kind; a closed subpath's closing line when its end
// is not its start.
class SegmentCollector final : public PathSink {
public:
    struct Seg {
        CubicBezier c;
        bool line = false;
    };
    std::vector<Seg> segs;
    void move_to(Vec2 p) override { cur_ = start_ = p; }
    void line_to(Vec2 p) override {
        segs.push_back({CubicBezier::line(cur_, p), true});
        cur_ = p;
    }
    void cubic_to(Vec2 c1, Vec2 c2, Vec2 p) override {
        segs.push_back({{cur_, c1, c2, p}, false});
        cur_ = p;
    }
    void close() override {
        if (!(cur_ == start_)) line_to(start_);
        cur_ = start_;
    }
    std::vector<CubicBezier> cubics() const {
        std::vector<CubicBezier> v;
        v.reserve(segs.size());
        for (const Seg& s : segs) v.push_back(s.c);
        return v;
    }

private:
    Vec2 cur_, start_;
};

}  // namespace

std::string shortest_decimal_in(double lo, double hi, double target) {
    auto n = shortest_in(lo, hi, target);
    return n ? n->text : number_string(target);
}

MinPathOut::Subpath& MinPathOut::current() {
    if (subpaths_.empty() || subpaths_.back().closed) {
        // A drawing command after Z starts a new subpath at the old start.
        Vec2 s = subpaths_.empty() ? Vec2{} : subpaths_.back().start;
        subpaths_.push_back({s, {}, false});
    }
    return subpaths_.back();
}

void MinPathOut::move_to(Vec2 p) { subpaths_.push_back({p, {}, false}); }
void MinPathOut::line_to(Vec2 p) { current().segments.push_back({true, {}, {}, p}); }
void MinPathOut::cubic_to(Vec2 c1, Vec2 c2, Vec2 p) { current().segments.push_back({false, c1, c2, p}); }
void MinPathOut::close() { current().closed = true; }
void MinPathOut::arc_to(const ArcParams& arc, std::span<const CubicBezier> pieces) {
    if (pieces.empty()) return;  // draws nothing
    Subpath& sp = current();
    // The pieces' distance from the true arc (through a transform the
    // pieces are the original's moved, within rounding of the arc's own).
    const double e = arc_to_cubics_in(arc, static_cast<int>(pieces.size()), [](const CubicBezier&) {}).error * (1 + 1e-6);
    sp.arcs.push_back({sp.segments.size(), pieces.size(), arc, e});
    for (const CubicBezier& c : pieces) sp.segments.push_back({false, c.p1, c.p2, c.p3, e});
}

void MinPathOut::approximated(std::size_t count, double error) {
    if (subpaths_.empty()) return;
    auto& segs = subpaths_.back().segments;
    for (std::size_t k = segs.size() - std::min(count, segs.size()); k < segs.size(); ++k) segs[k].used = std::max(segs[k].used, error);
}

void MinPathOut::flip_y(double sum) {
    auto f = [sum](Vec2& v) { v.y = sum - v.y; };
    for (Subpath& sp : subpaths_) {
        f(sp.start);
        for (Segment& s : sp.segments) f(s.c1), f(s.c2), f(s.p);
        sp.arcs.clear();  // written as their pieces
    }
}


std::string MinPathOut::write(double r, std::vector<ArcRun>& arcs) const {
    arcs.clear();
    std::size_t first = 0;  // the index of the subpath's first segment among the collector's
    std::string text;
    Pen pen;
    Vec2 start;  // as a reader places it
    const Vec2 zero{};
    // A beam search over the segments: the kBeam cheapest ways (in bytes so
    // far) of writing the first i segments, each distinct in where it
    // leaves the reader, each extended by its kBranch cheapest choices for
    // the next segment, or by an arc over the next few.
    constexpr std::size_t kBeam = 4, kBranch = 3;
    struct Node {
        int parent;
        Choice choice;
        Pen pen;
        std::size_t cost;
        std::size_t arc_count;  // > 0: choice is an arc over that many segments
        double arc_bound;
    };
    auto same_state = [](const Pen& a, const Pen& b) {
        return a.cur == b.cur && a.kind == b.kind && (a.kind == 0 || a.ctrl == b.ctrl) && a.pack.last == b.pack.last && a.pack.dot == b.pack.dot;
    };
    ProofCache proofs;
    for (const Subpath& sp : subpaths_) {
        // The input arcs by their first segment; an arc is written as one
        // only from its exact start (through a moved start it is another
        // arc, possibly far off where its radii had to be scaled up).
        auto arc_at = [&](std::size_t i) -> const InputArc* {
            for (const InputArc& a : sp.arcs)
                if (a.first == i) return &a;
            return nullptr;
        };
        // After Z the pen is at the closed subpath's start: a subpath that starts
        // there again needs no M (its first command starts it), unless an input arc
        // starts it and the pen is not exactly there.
        const Subpath* prev = &sp == subpaths_.data() ? nullptr : &sp - 1;
        if (prev && prev->closed && prev->start == sp.start && !sp.segments.empty() && !text.empty() &&
            (!arc_at(0) || pen.cur == sp.start)) {
            start = pen.cur;
        } else {
            // M: absolute or relative (the first one reads as absolute either way);
            // exact when an input arc starts there and that costs at most 2 bytes
            // more (the arc can then keep its own numbers).
            auto a = choose_point(sp.start, r, zero);
            auto b = text.empty() ? std::nullopt : choose_point(sp.start, r, pen.cur);
            if (arc_at(0)) {
                auto size = [&](char l, const std::optional<PointChoice>& q) { return q ? encoded_size(l, {q->x, q->y}, pen.pack) : SIZE_MAX; };
                auto ea = exact_point(sp.start, zero), eb = text.empty() ? std::nullopt : exact_point(sp.start, pen.cur);
                if (std::min(size('M', ea), size('m', eb)) <= std::min(size('M', a), size('m', b)) + 2) a = ea, b = eb;
            }
            if (!a && !b) return std::string();
            bool rel = b && (!a || encoded_size('m', {b->x, b->y}, pen.pack) < encoded_size('M', {a->x, a->y}, pen.pack));
            const PointChoice& c = rel ? *b : *a;
            text += encode(rel ? 'm' : 'M', {c.x, c.y}, pen.pack);
            pen.cur = start = c.at;
        }
        pen.kind = 0;
        // The segments drawn (a closed subpath's closing line is Z's to draw).
        const std::size_t n = sp.segments.size();
        auto is_z = [&](std::size_t i, Vec2 written_cur) {
            return sp.closed && i + 1 == n && sp.segments[i].line && sp.segments[i].p == sp.start && !(written_cur == start);
        };
        auto next_c1 = [&](std::size_t i) -> const Vec2* {
            return i + 1 < n && !sp.segments[i + 1].line ? &sp.segments[i + 1].c1 : nullptr;
        };
        std::vector<Node> nodes{{-1, {}, pen, 0, 0, 0}};
        std::vector<std::vector<int>> at(n + 1);  // the nodes that have written segments [0, i)
        at[0].push_back(0);
        int done = -1;
        for (std::size_t i = 0; i <= n; ++i) {
            std::vector<int>& here = at[i];
            std::stable_sort(here.begin(), here.end(), [&](int x, int y) { return nodes[x].cost < nodes[y].cost; });
            std::vector<int> kept;
            for (int x : here) {
                if (kept.size() == kBeam) break;
                if (std::none_of(kept.begin(), kept.end(), [&](int k) { return same_state(nodes[k].pen, nodes[x].pen); })) kept.push_back(x);
            }
            const InputArc* input_arc = i < n ? arc_at(i) : nullptr;
            const Vec2 arc_start = i == 0 ? sp.start : sp.segments[i - 1].p;
            if (input_arc) {  // the cheapest way that ends exactly at the arc's start stays too
                auto exact_here = [&](int x) { return nodes[x].pen.cur == arc_start; };
                if (std::none_of(kept.begin(), kept.end(), exact_here))
                    if (auto it = std::find_if(here.begin(), here.end(), exact_here); it != here.end()) kept.push_back(*it);
            }
            if (i == n) {
                if (!kept.empty()) done = kept[0];
                break;
            }
            const Vec2 exact_cur = i == 0 ? sp.start : sp.segments[i - 1].p;
            const Segment& seg = sp.segments[i];
            const double rs = r - seg.used;  // this segment's budget
            std::pair<const Segment*, std::optional<PointChoice>> abs_end{nullptr, std::nullopt};
            proofs.clear();  // a new exact segment
            for (int x : kept) {
                const Pen from = nodes[x].pen;
                const std::size_t cost = nodes[x].cost;
                if (is_z(i, from.cur)) {
                    at[n].push_back(x);
                    continue;
                }
                // Only children that can be among the kBeam cheapest at i + 1 matter
                // (and, but from the cheapest way, those within 3 bytes of its cheapest).
                std::size_t limit = SIZE_MAX;
                if (at[i + 1].size() >= kBeam) {
                    std::vector<std::size_t> totals;
                    for (int y : at[i + 1]) totals.push_back(nodes[y].cost);
                    std::nth_element(totals.begin(), totals.begin() + (kBeam - 1), totals.end());
                    limit = totals[kBeam - 1] > cost ? totals[kBeam - 1] - cost : 0;
                }
                // An input arc as one `A`: its own numbers with every digit, or the
                // shortest numbers within a share of TOL (radii, axis and end), each
                // absolute or relative. Each is proved like every segment, from what
                // a reader makes of it: its cubics of the arc as written (from where
                // the pen is) against the exact segments, piece by piece (0 for the
                // input's own arc from its own start).
                if (input_arc) {
                    const ArcParams& p = input_arc->arc;
                    std::optional<Choice> best_arc;
                    double best_bound = 0;
                    // The true arcs are compared through their pieces: the
                    // written arc in as many pieces as the input's, piece by
                    // piece, plus each set's distance from its arc (0 in all
                    // for the input's own arc from its own start).
                    auto prove = [&](const ArcParams& w) -> double {
                        if (w.p0 == p.p0 && w.rx == p.rx && w.ry == p.ry && w.x_axis_rotation == p.x_axis_rotation && w.p1 == p.p1 &&
                            exact_cur == p.p0)
                            return 0;
                        std::vector<CubicBezier> written;
                        const double ew = arc_to_cubics_in(w, static_cast<int>(input_arc->count),
                                                           [&](const CubicBezier& q) { written.push_back(q); }).error * (1 + 1e-6);
                        if (written.size() != input_arc->count) return INFINITY;
                        double b = 0;
                        const double room = r - ew - input_arc->error;
                        for (std::size_t k = 0; k < written.size() && b <= room; ++k) {
                            const Segment& e = sp.segments[i + k];
                            b = std::max(b, hausdorff_bound({k == 0 ? exact_cur : sp.segments[i + k - 1].p, e.c1, e.c2, e.p}, written[k]));
                        }
                        return b + ew + input_arc->error;
                    };
                    const double big = std::max(std::fabs(p.rx), std::fabs(p.ry));
                    for (bool rounded : {false, true}) {
                        if (!rounded && !(from.cur == exact_cur)) continue;  // the exact numbers serve from the exact start
                        for (bool rel : {false, true}) {
                            const Vec2 o = rel ? from.cur : zero;
                            std::optional<PointChoice> e = rounded ? choose_point(p.p1, r / 2, o) : exact_point(p.p1, o);
                            if (!e) continue;
                            std::optional<Num> nrx, nry, nphi;
                            if (rounded) {
                                nrx = shortest_in(p.rx - r / 8, p.rx + r / 8, p.rx), nry = shortest_in(p.ry - r / 8, p.ry + r / 8, p.ry);
                                const double dphi = big > 0 ? r / 8 / big * (180 / std::numbers::pi) : 0;
                                nphi = shortest_in(p.x_axis_rotation - dphi, p.x_axis_rotation + dphi, p.x_axis_rotation);
                                if (!nrx || !nry || !nphi) continue;
                            }
                            const ArcParams w{from.cur, rounded ? nrx->value : p.rx, rounded ? nry->value : p.ry,
                                              rounded ? nphi->value : p.x_axis_rotation, p.large_arc, p.sweep, e->at};
                            std::vector<std::string> nums{rounded ? nrx->text : exact_number(p.rx), rounded ? nry->text : exact_number(p.ry),
                                                          rounded ? nphi->text : exact_number(p.x_axis_rotation), p.large_arc ? "1" : "0",
                                                          p.sweep ? "1" : "0", e->x, e->y};
                            const char letter = rel ? 'a' : 'A';
                            const std::size_t c = encoded_size(letter, nums, from.pack);
                            if (best_arc && c >= best_arc->cost) continue;
                            const double b = std::max(prove(w), dist(e->at, p.p1));
                            if (!(b <= r)) continue;
                            best_arc = Choice{c, letter, std::move(nums), e->at, {}, 0};
                            best_bound = b;
                        }
                    }
                    if (best_arc) {
                        Pen to = after(from, *best_arc);
                        const std::size_t arc_cost = best_arc->cost;
                        nodes.push_back({x, std::move(*best_arc), to, cost + arc_cost, input_arc->count, best_bound});
                        at[i + input_arc->count].push_back(static_cast<int>(nodes.size() - 1));
                    }
                }
                std::vector<Choice> cs;
                if (rs > 0)
                    cs = choices(from, exact_cur, seg, rs, next_c1(i), i + 1 < n ? (x == kept[0] ? 6 : 3) : -1, limit, &abs_end, x == kept[0],
                                 &proofs);
                // Before an input arc: also the cheapest way that ends exactly
                // (controls within the budget choices() gives them when the
                // end moves by nothing), so the arc can be written as one.
                if (i + 1 < n && arc_at(i + 1) && rs > 0) {
                    const double e0 = dist(from.cur, exact_cur);
                    std::optional<Choice> best_exact;
                    for (bool rel : {false, true}) {
                        const Vec2 o = rel ? from.cur : zero;
                        auto e = exact_point(seg.p, o);
                        if (!e) continue;
                        const char d = rel ? 'a' - 'A' : 0;
                        std::optional<Choice> c;
                        if (seg.line) {
                            std::vector<std::string> nums{e->x, e->y};
                            const char letter = static_cast<char>('L' + d);
                            c = Choice{encoded_size(letter, nums, from.pack), letter, std::move(nums), seg.p, {}, 0};
                        } else if (const double budget = (4 * rs - e0) / 3; budget > 0) {
                            auto q1 = choose_point(seg.c1, budget, o), q2 = choose_point(seg.c2, budget, o);
                            if (!q1 || !q2) continue;
                            std::vector<std::string> nums{q1->x, q1->y, q2->x, q2->y, e->x, e->y};
                            const char letter = static_cast<char>('C' + d);
                            c = Choice{encoded_size(letter, nums, from.pack), letter, std::move(nums), seg.p, q2->at, 'c'};
                        }
                        if (c && (!best_exact || c->cost < best_exact->cost)) best_exact = std::move(c);
                    }
                    if (best_exact) {
                        Pen to = after(from, *best_exact);
                        const std::size_t exact_cost = best_exact->cost;
                        nodes.push_back({x, std::move(*best_exact), to, cost + exact_cost, 0, 0});
                        at[i + 1].push_back(static_cast<int>(nodes.size() - 1));
                    }
                }
                std::stable_sort(cs.begin(), cs.end(), [](const Choice& u, const Choice& v) { return u.cost < v.cost; });
                std::vector<Pen> branched;
                for (const Choice& c : cs) {
                    if (branched.size() == kBranch) break;
                    Pen to = after(from, c);
                    if (std::any_of(branched.begin(), branched.end(), [&](const Pen& q) { return same_state(q, to); })) continue;
                    branched.push_back(to);
                    nodes.push_back({x, c, to, cost + c.cost, 0, 0});
                    at[i + 1].push_back(static_cast<int>(nodes.size() - 1));
                }
                // A run of cubics as one arc, when that is cheaper than
                // writing them one by one (greedily from here: computed only
                // for a run that passes arc_choice's cheap refusal); tried
                // from the cheapest way so far only.
                if (seg.line || cs.empty() || x != kept[0]) continue;  // from the cheapest way only
                Pen sim = from;
                Vec2 sim_exact = exact_cur;
                std::size_t one_by_one = 0, simulated = 0;
                double used = 0;  // the most any of the run's segments used already
                for (std::size_t m = 1; m <= 4 && i + m <= n && !sp.segments[i + m - 1].line; ++m) {
                    used = std::max(used, sp.segments[i + m - 1].used);
                    if (!(r - used > 0)) break;
                    auto limit_of = [&]() -> std::size_t {
                        for (; simulated < m; ++simulated) {
                            const Segment& s = sp.segments[i + simulated];
                            if (!(r - s.used > 0)) return SIZE_MAX;
                            std::vector<Choice> g = simulated == 0 ? cs : choices(sim, sim_exact, s, r - s.used, nullptr, -1);
                            if (g.empty()) return SIZE_MAX;
                            const Choice& c = simulated == 0 ? g.front() : g.back();
                            one_by_one += c.cost;
                            sim = after(sim, c);
                            sim_exact = s.p;
                        }
                        return one_by_one;
                    };
                    auto arc = arc_choice(from, exact_cur, &sp.segments[i], m, r - used, limit_of);
                    if (!arc && m > 1) arc = ellipse_arc_choice(from, exact_cur, &sp.segments[i], m, r - used, limit_of);
                    if (!arc) continue;
                    Pen to = from;
                    encode(arc->first.letter, arc->first.nums, to.pack);
                    to.cur = arc->first.at, to.kind = 0;
                    const std::size_t arc_cost = arc->first.cost;
                    nodes.push_back({x, std::move(arc->first), to, cost + arc_cost, m, arc->second + used});
                    at[i + m].push_back(static_cast<int>(nodes.size() - 1));
                }
            }
        }
        if (done < 0) return std::string();
        std::vector<int> chain;
        std::vector<std::size_t> seg_at;  // the segment index each chosen command starts at
        for (int x = done; x > 0; x = nodes[x].parent) chain.push_back(x);
        std::reverse(chain.begin(), chain.end());
        std::size_t i = 0;
        for (int x : chain) {
            const Node& nd = nodes[x];
            text += encode(nd.choice.letter, nd.choice.nums, pen.pack);
            if (nd.arc_count > 0) arcs.push_back({first + i, nd.arc_count, nd.choice.at, nd.arc_bound});
            i += nd.arc_count > 0 ? nd.arc_count : 1;
        }
        pen.cur = nodes[done].pen.cur, pen.ctrl = nodes[done].pen.ctrl, pen.kind = nodes[done].pen.kind;
        Vec2 last = sp.segments.empty() ? sp.start : sp.segments.back().p;
        first += n + (sp.closed && !(last == sp.start));  // the collector's closing line
        if (sp.closed) {
            text += 'Z';
            pen.pack = {'Z', false};
            pen.cur = start;
            pen.kind = 0;
        }
    }
    return text;
}

std::string MinPathOut::write_exact() const {
    std::string s;
    auto num = [&](double v) {
        if (!s.empty() && s.back() != 'M' && s.back() != 'L' && s.back() != 'C' && s.back() != 'Z') s += ' ';
        s += number_string(v);
    };
    for (const Subpath& sp : subpaths_) {
        s += 'M';
        num(sp.start.x), num(sp.start.y);
        for (const Segment& seg : sp.segments) {
            s += seg.line ? 'L' : 'C';
            if (!seg.line) num(seg.c1.x), num(seg.c1.y), num(seg.c2.x), num(seg.c2.y);
            num(seg.p.x), num(seg.p.y);
        }
        if (sp.closed) s += 'Z';
    }
    return s;
}

std::string MinPathOut::minify(std::string_view name) {
    SegmentCollector exact;
    std::vector<double> used;  // per exact segment: Segment::used (0 for a closing line)
    double most_used = 0;
    for (const Subpath& sp : subpaths_) {
        exact.move_to(sp.start);
        for (const Segment& seg : sp.segments) {
            seg.line ? exact.line_to(seg.p) : exact.cubic_to(seg.c1, seg.c2, seg.p);
            used.push_back(seg.used);
            most_used = std::max(most_used, seg.used);
        }
        if (sp.closed) exact.close();
        used.resize(exact.segs.size(), 0.0);
    }
    // Text read back; nullopt when it does not parse.
    auto read_back = [&](const std::string& text) -> std::optional<SegmentCollector> {
        SegmentCollector back;
        if (text.empty() != subpaths_.empty() || parse_path(text, back)) return std::nullopt;
        return back;
    };
    // The bound, segment by segment, on the text as read back: the
    // parametric distance (quantize.hpp), or for a cubic written as a line
    // its chord deviation plus how far the ends moved; for a run written as
    // an arc, the bound write() proved against the true arc (the reader's
    // cubics for it, up to the one ending at the arc's end, are skipped).
    // Infinity when the segments do not pair up (then, without arcs, only a
    // Hausdorff measurement can tell).
    auto bound = [&](const SegmentCollector& back, const std::vector<ArcRun>& arcs, Vec2& where) -> double {
        double worst = 0;
        std::size_t bi = 0, next_arc = 0;
        for (std::size_t i = 0; i < exact.segs.size(); ++i, ++bi) {
            const CubicBezier& e = exact.segs[i].c;
            double u = 0, h;
            if (next_arc < arcs.size() && arcs[next_arc].first == i) {
                const ArcRun& a = arcs[next_arc++];
                while (bi < back.segs.size() && !(back.segs[bi].c.p3 == a.end)) ++bi;
                if (bi == back.segs.size()) return INFINITY;
                h = a.bound;
                i += a.count - 1;
            } else {
                if (bi >= back.segs.size()) return INFINITY;
                const CubicBezier& w = back.segs[bi].c;
                if (exact.segs[i].line && back.segs[bi].line) {
                    double a = distance(e.p0, w.p0), b = distance(e.p3, w.p3);
                    h = std::max(a, b), u = a >= b ? 0 : 1;
                } else {
                    h = hausdorff_bound(e, w, &u);
                    if (back.segs[bi].line) h = std::min(h, chord_deviation(e) + std::max(distance(e.p0, w.p0), distance(e.p3, w.p3)));
                }
                h += used[i];
            }
            if (h > worst || i == 0) worst = h, where = e.eval(u);
        }
        return bi == back.segs.size() ? worst : INFINITY;
    };
    std::string best;
    Vec2 where;
    double dist = INFINITY;
    // The tolerance less a hair for the reader's own rounding of c + offset;
    // halved when the text read back does not prove itself within tol.
    for (double r = tol_ * (1 - 1e-9), tries = 0; tries < 4 && !(dist <= tol_); r *= 0.5, ++tries) {
        std::vector<ArcRun> arcs;
        best = write(r, arcs);
        auto back = read_back(best);
        if (!back) continue;
        dist = bound(*back, arcs, where);
        if (!(dist <= tol_) && arcs.empty() && back->segs.size() != exact.segs.size() && !exact.segs.empty()) {
            HausdorffDistance h = hausdorff(exact.cubics(), back->cubics());
            dist = h.distance + most_used, where = h.from;
        }
    }
    if (!(dist <= tol_)) {
        best = write_exact();
        auto back = read_back(best);
        HausdorffDistance h = back && !exact.segs.empty() ? hausdorff(exact.cubics(), back->cubics()) : HausdorffDistance{};
        dist = h.distance + most_used, where = h.from;
        ++report_.exact;
    }
    if (measure_ && !exact.segs.empty()) {
        auto back = read_back(best);
        if (back) {
            HausdorffDistance h = hausdorff(exact.cubics(), back->cubics());
            if (h.distance > report_.hausdorff) report_.hausdorff = h.distance;
        }
    }
    ++report_.paths;
    if (dist > report_.distance || report_.paths == 1) {
        report_.distance = dist;
        report_.where = where;
        report_.path = std::string(name);
    }
    subpaths_.clear();
    return best;
}

void MinPathOut::flush(Output& out, std::string_view name) { out.write(minify(name)); }

}  // namespace splice::formats
