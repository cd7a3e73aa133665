// Stroke outlines and dashes (offset.hpp's "stroke outlines"): both sides
// of a chain offset by the half width, with joins and caps.
#include <splice/offset.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <splice/analysis.hpp>

#include "internal.hpp"

namespace splice {
namespace {

using namespace detail;

constexpr double kPi = std::numbers::pi;

void push_line(std::vector<CubicBezier>& out, Vec2 a, Vec2 b) {
    if (!(a == b)) out.push_back(CubicBezier::line(a, b));
}

void push_arc(std::vector<CubicBezier>& out, Vec2 center, Vec2 from, double phi, double tol, double& worst) {
    std::vector<OffsetPiece> p;
    arc_pieces(center, from, phi, tol, false, p, worst);
    for (const auto& q : p) out.push_back(q.c);
}

// One side of a stroke (h = +w left, −w right), in the direction of travel,
// with joins: the chosen join on the outer side of a corner, through the
// joint on the inner side.
double stroke_side(const std::vector<const CubicBezier*>& segs, bool closed, double h, const StrokeOptions& o,
                   std::vector<CubicBezier>& out) {
    double worst = 0, tol = o.tolerance;
    for (std::size_t i = 0; i < segs.size(); ++i) {
        std::vector<OffsetPiece> p;
        worst = std::max(worst, offset_pieces(*segs[i], h, tol, p));
        for (const auto& q : p) {
            CubicBezier c = q.c;
            if (!out.empty()) c.p0 = out.back().p3;
            out.push_back(c);
        }
        bool last = i + 1 == segs.size();
        if (last && !closed) break;
        const CubicBezier& next = *segs[last ? 0 : i + 1];
        Vec2 pivot = segs[i]->p3, t1 = tangent(*segs[i], 1, false), t2 = tangent(next, 0, true);
        Vec2 a = pivot + h * perp(t1), b = pivot + h * perp(t2);
        double phi = turn(t1, t2);
        if (std::fabs(phi) <= 1e-9) {
            push_line(out, out.back().p3, b);
            continue;
        }
        if (h * phi > 0) {  // inner side
            push_line(out, out.back().p3, pivot);
            push_line(out, pivot, b);
            continue;
        }
        double w = std::fabs(h);
        switch (o.join) {
        case Join::round: push_arc(out, pivot, out.back().p3, phi, tol, worst); break;
        case Join::miter:
            // Miter length / stroke width = 1 / sin(θ/2), θ = π − |φ| the angle between the segments.
            if (1 / std::cos(std::fabs(phi) / 2) <= o.miter_limit) {
                Vec2 m = a + t1 * (w * std::tan(std::fabs(phi) / 2));
                push_line(out, out.back().p3, m);
                push_line(out, m, b);
                break;
            }
            [[fallthrough]];
        case Join::bevel: push_line(out, out.back().p3, b); break;
        }
        if (!out.empty()) out.back().p3 = b;
    }
    return worst;
}

void reverse_chain(std::vector<CubicBezier>& c) {
    std::reverse(c.begin(), c.end());
    for (auto& q : c) q = {q.p3, q.p2, q.p1, q.p0};
}

// The cap at `p` (direction of travel t outwards) from `from` (left of t... or
// right) to `to`, turning clockwise about p.
void cap(std::vector<CubicBezier>& out, Vec2 p, Vec2 t, Vec2 from, Vec2 to, double w, Cap kind, double tol,
         double& worst) {
    switch (kind) {
    case Cap::butt: push_line(out, from, to); break;
    case Cap::square:
        push_line(out, from, from + w * t);
        push_line(out, from + w * t, to + w * t);
        push_line(out, to + w * t, to);
        break;
    case Cap::round: push_arc(out, p, from, -kPi, tol, worst); break;
    }
    if (!out.empty()) out.back().p3 = to;
}

// A chain of zero length: a dot for round caps, a square for square caps.
void dot_outline(Vec2 p, const StrokeOptions& o, OffsetResult& r) {
    double w = o.half_width;
    OffsetPath path{{}, true};
    if (o.cap == Cap::round) {
        push_arc(path.segments, p, p + Vec2{w, 0}, 2 * kPi, o.tolerance, r.max_error);
    } else if (o.cap == Cap::square) {
        Vec2 c[4] = {p + Vec2{w, w}, p + Vec2{-w, w}, p + Vec2{-w, -w}, p + Vec2{w, -w}};
        for (int i = 0; i < 4; ++i) push_line(path.segments, c[i], c[(i + 1) % 4]);
    }
    if (!path.segments.empty()) {
        path.segments.back().p3 = path.segments.front().p0;
        r.paths.push_back(std::move(path));
    }
}

void outline_piece(std::span<const CubicBezier> chain, bool closed, const StrokeOptions& o, OffsetResult& r) {
    std::vector<const CubicBezier*> segs;
    for (const auto& c : chain)
        if (legs(c) > 0) segs.push_back(&c);
    if (segs.empty()) {
        if (!chain.empty()) dot_outline(chain.front().p0, o, r);
        return;
    }
    double w = o.half_width;
    std::vector<CubicBezier> left, right;
    r.max_error = std::max(r.max_error, stroke_side(segs, closed, w, o, left));
    r.max_error = std::max(r.max_error, stroke_side(segs, closed, -w, o, right));
    reverse_chain(right);
    if (closed) {
        left.back().p3 = left.front().p0;
        right.back().p3 = right.front().p0;
        r.paths.push_back({std::move(left), true});
        r.paths.push_back({std::move(right), true});
        return;
    }
    std::vector<CubicBezier> loop = std::move(left);
    Vec2 pe = segs.back()->p3, te = tangent(*segs.back(), 1, false);
    cap(loop, pe, te, loop.back().p3, right.front().p0, w, o.cap, o.tolerance, r.max_error);
    for (auto c : right) {
        c.p0 = loop.back().p3;
        loop.push_back(c);
    }
    Vec2 ps = segs.front()->p0, ts = tangent(*segs.front(), 0, true);
    cap(loop, ps, -ts, loop.back().p3, loop.front().p0, w, o.cap, o.tolerance, r.max_error);
    loop.back().p3 = loop.front().p0;
    r.paths.push_back({std::move(loop), true});
}


}  // namespace

std::vector<std::vector<CubicBezier>> dash_chain(std::span<const CubicBezier> chain, bool closed,
                                                 std::span<const double> pattern) {
    std::vector<double> pat(pattern.begin(), pattern.end());
    if (pat.size() % 2 == 1) pat.insert(pat.end(), pattern.begin(), pattern.end());
    std::vector<std::vector<CubicBezier>> out;
    double total = 0;
    for (double v : pat) total += v;
    if (pat.empty() || !(total > 0)) {
        out.emplace_back(chain.begin(), chain.end());
        return out;
    }
    std::size_t k = 0;
    double left = pat[0];  // what remains of the current dash or gap
    bool on = true, started_on = true, ended_on = false;
    std::vector<CubicBezier> cur;
    for (const auto& c : chain) {
        double len = arc_length(c);
        double pos = 0;  // arc length done on c
        while (pos < len) {
            double step = std::min(left, len - pos);
            if (on && step > 0) {
                double a = inverse_arc_length(c, pos, len), b = inverse_arc_length(c, pos + step, len);
                if (b > a) cur.push_back(c.subsegment(a, b));
            }
            pos += step;
            left -= step;
            if (left <= 0) {
                if (on && !cur.empty()) out.push_back(std::move(cur)), cur.clear();
                on = !on;
                k = (k + 1) % pat.size();
                left = pat[k];
            }
        }
    }
    ended_on = on && !cur.empty();
    if (ended_on) out.push_back(std::move(cur));
    if (closed && started_on && ended_on && out.size() > 1 && pat[0] > 0) {
        // The dash across the seam: the last piece runs on into the first.
        auto& last = out.back();
        last.insert(last.end(), out.front().begin(), out.front().end());
        out.front() = std::move(last);
        out.pop_back();
    }
    return out;
}

OffsetResult stroke_outline(std::span<const CubicBezier> chain, bool closed, const StrokeOptions& options,
                            const ProgressFn& progress) {
    OffsetResult r;
    if (chain.empty() || !(options.half_width > 0)) return r;
    if (options.dash.empty()) {
        outline_piece(chain, closed, options, r);
        if (progress) progress(1, 1);
        return r;
    }
    // Progress: the dashes outlined.
    const auto dashes = dash_chain(chain, closed, options.dash);
    for (std::size_t i = 0; i < dashes.size(); ++i) {
        if (progress && i % 256 == 0) progress(i, dashes.size());
        outline_piece(dashes[i], false, options, r);
    }
    if (progress) progress(dashes.size(), dashes.size());
    return r;
}

}  // namespace splice
