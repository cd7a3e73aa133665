// Parallel curves (offsets) of cubic Bézier chains, and stroke outlines.
//
// The exact offset of a cubic Q at signed distance D is O(u) = Q(u) + D·N(u),
// N the unit normal (−dy, dx)/|Q'| of the direction of travel: left of travel
// when y grows upwards. O'(u) = Q'(u)·(1 − D·κ(u)) with κ signed, > 0 turning
// left (written 1 + D·κ elsewhere, with κ measured the other way round): where the
// curvature radius equals |D| on the offset's side, 1 − D·κ = 0 and O has a
// cusp; where it is smaller O runs backwards (a "reversed" stretch) and makes
// a swallowtail loop.
//
// Method (after Levien, "Parallel curves of cubic Béziers", 2022, simplified):
//  1. Each source cubic is cut where O is not smooth or turns much: at the
//     cusps of O (sign changes of |Q'|³ − D·cross(Q', Q''), 64 samples, then
//     bisection), at cusps of Q itself (Q' = 0), and where the tangent of Q
//     is parallel to 0°, 45°, 90° or 135° (quadratic roots), so that every
//     piece turns by less than 45°.
//  2. Each piece is fitted by one cubic with O's end points and end tangents
//     (parallel to Q's), the two arm lengths by least squares on 16 samples of
//     O with two Newton reparameterisations. When the measured error (below)
//     is above 0.98·TOL the piece is cut in two (at the parameter where its
//     tangent has turned half way, or the middle) and both halves refitted.
//  3. Measured error of a fitted cubic C against O over a piece: the largest
//     distance from O to C and from C to O over 33 points each way, equally
//     spaced in the parameter, plus 9 points of O equally spaced in tangent
//     angle (so a sharp turn of Q, where O sweeps a circular arc of radius |D|
//     in a short parameter interval, is sampled too). Each point is projected
//     onto the other curve by safeguarded Newton steps; the distance to the
//     point found is an upper bound of the distance to the curve at that
//     sample.
//  4. Between source segments whose tangents differ, and at cusps of Q, O is
//     joined by the circular arc of radius |D| around the joint (the exact
//     parallel curve of a corner); on the inner side of a corner that arc is
//     a reversed stretch too.
//
// Loops (unless keep_loops): a point where the offset crosses itself
// delimits a loop, the part between its two passages (on a closed offset the
// shorter of the two parts, which may run across the seam). A loop is removed
// when it contains a reversed stretch; loops are taken smallest first, a loop
// containing loops already taken replaces them, one partly overlapping them
// is left. Only the crossings found near a reversed stretch are candidates
// (loops.cpp, closing_crossings): outward from each stretch, the first
// window (1, 2, 4, … pieces each side) where the offset before it crosses
// the offset after it, twice as wide once more, then wider while the pieces
// gained lie within 2|D| of the stretch or inside the |D| band of the source
// and the source makes no loop of its own wider than 2|D|. So the offsets of
// the source's own crossings (a figure-eight's) are kept, and the work grows
// with the stretches and their windows, not with all the crossings. A
// reversed stretch that closes no loop (near an open end) is kept.
// D = 0 gives the source back; zero-length segments are skipped; no output
// coordinate is ever NaN (non-finite input is the caller's to refuse).
#pragma once

#include <span>
#include <vector>

#include <splice/choices.hpp>
#include <splice/cubic_bezier.hpp>
#include <splice/progress.hpp>

namespace splice {

struct OffsetOptions {
    double distance = 0;   // signed: > 0 left of travel (y up)
    double tolerance = 0;  // > 0, absolute, input units
    bool keep_loops = false;
};

struct OffsetPath {
    std::vector<CubicBezier> segments;
    bool closed = false;
};

struct OffsetResult {
    std::vector<OffsetPath> paths;
    double max_error = 0;  // the largest measured error of any fitted cubic (0: all exact)
};

// The raw offset of one cubic (no joins, no loop removal), appended to `out`;
// returns the largest measured error. `reversed`, when given, receives one
// flag per appended cubic: whether it lies on a stretch where 1 − D·κ < 0.
double offset_cubic(const CubicBezier& c, double distance, double tolerance, std::vector<CubicBezier>& out,
                    std::vector<bool>* reversed = nullptr);

// The offset of a chain (consecutive cubics, each starting where the last
// ended; `closed` when the last ends at the first's start). `progress`, when
// given, hears the cubics offset and then the reversed stretches searched for
// their loops (the total grows by their count once they are known).
OffsetResult offset_chain(std::span<const CubicBezier> chain, bool closed, const OffsetOptions& options,
                          const ProgressFn& progress = {});

// The measured error of `fit` against the exact offset of c over [u0, u1]
// (step 3 above).
double offset_error(const CubicBezier& c, double u0, double u1, double distance, const CubicBezier& fit);

// The parameters in (0, 1) where the offset at `distance` has a cusp.
std::vector<double> offset_cusps(const CubicBezier& c, double distance);

// ---- stroke outlines ------------------------------------------------------

enum class Join { miter, round, bevel };
enum class Cap { butt, round, square };
inline constexpr Choice<Join> kJoins[] = {{"miter", Join::miter}, {"round", Join::round}, {"bevel", Join::bevel}};
inline constexpr Choice<Cap> kCaps[] = {{"butt", Cap::butt}, {"round", Cap::round}, {"square", Cap::square}};

struct StrokeOptions {
    double half_width = 0;  // |D|: the stroke is 2·half_width wide
    double tolerance = 0;
    Join join = Join::miter;  // SVG's defaults
    Cap cap = Cap::butt;
    double miter_limit = 4;
    std::vector<double> dash;  // lengths on, off, …; empty: solid (an odd count is repeated, as SVG)
};

// The closed outline of the stroke of a chain as SVG paints it, to be filled
// with the nonzero rule: an open chain gives one loop (left offset, end cap,
// right offset backwards, start cap), a closed one two (left offset forwards,
// right offset backwards); corners get the join on their outer side and go
// through the joint on the inner side; offsets keep their loops (the nonzero
// fill covers them as the stroke does). A chain of zero length gives a disc
// for round caps, an axis-aligned square for square caps, nothing for butt.
// `progress`, when given, hears the dashes outlined (one unit when solid).
OffsetResult stroke_outline(std::span<const CubicBezier> chain, bool closed, const StrokeOptions& options,
                            const ProgressFn& progress = {});

// Dashes: the pieces of the chain that the pattern keeps, starting "on" at
// the chain's start (no dash offset); for a closed chain a dash running
// across the seam is one open piece.
std::vector<std::vector<CubicBezier>> dash_chain(std::span<const CubicBezier> chain, bool closed,
                                                 std::span<const double> pattern);

}  // namespace splice
