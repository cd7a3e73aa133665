// What the fit_points files share (fit_points.hpp has the method): the
// polyline (polyline.cpp), one cubic through points (one_cubic.cpp), the
// G1/C1 greedy reach (greedy.cpp) and the C2 spline (spline.cpp); the entry
// points are lib/src/fit_points.cpp. Coordinates are unit-size here. Not installed.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include <splice/fit_points.hpp>

namespace splice::detail {

// ---- the polyline (polyline.cpp) ----------------------------------------------

// Cumulative chord lengths s[0] = 0 … s[n-1]; closed: s[n] = the whole loop.
std::vector<double> arc_lengths(std::span<const Vec2> p, bool closed);
// The point at arc length t (wrapped when closed, clamped when open).
Vec2 point_at(std::span<const Vec2> p, const std::vector<double>& s, bool closed, double t);
// The corners of p (fit_points.hpp's step 1), ascending indices.
std::vector<std::size_t> find_corners(std::span<const Vec2> p, bool closed, double window, double degrees);

// The runs of p between corners, as index ranges of `seq` (a loop with
// corners is rotated to start at its first one and repeats it at the end).
struct Runs {
    std::vector<Vec2> seq;
    std::vector<std::size_t> cuts;
    std::size_t rotation = 0;  // seq[i] is p[(rotation + i) % p.size()]
};
Runs split_at_corners(const std::vector<Vec2>& p, const std::vector<std::size_t>& corners, bool closed);

// ---- one cubic (one_cubic.cpp) ------------------------------------------------

// How a piece's end handle is bound: free (solved for), a direction (its
// length solved for), or fixed whole.
struct EndBinding {
    enum Kind { free, direction, fixed } kind = free;
    Vec2 v;  // direction: unit vector into the piece; fixed: the control point
};

// The points a piece was fitted to and certified against: `count` points
// from `first` (indices of the sequence at hand, wrapping when it is a loop).
struct Source {
    std::size_t first = 0, count = 0;
};

// One fitted cubic of the greedy reach, its measured worst distance (both
// sides) and its points (indices of fit_run's q).
struct FittedPiece {
    CubicBezier c;
    double error = 0;
    Source from;
};

// Whether every point of c is within tol of the polyline q (the certificate
// of fit_points.hpp); `u` are q's parameters on c, sorted (where to look
// first). `worst` grows to the largest distance measured.
bool curve_near_polyline(const CubicBezier& c, std::span<const Vec2> q, std::span<const double> u, double tol,
                         double& worst);

// One cubic through q (q.front() and q.back() are its ends) with the end
// bindings s and e, certified within tol both ways, or nothing.
std::optional<FittedPiece> fit_one_cubic(std::span<const Vec2> q, const EndBinding& s, const EndBinding& e, double tol);

// ---- the greedy reach (greedy.cpp) --------------------------------------------

// The start binding for the piece after c (G1: its end tangent; C1: its handle mirrored).
EndBinding next_start(const CubicBezier& c, FitContinuity k);

// Fits q (one run between corners, or a whole smooth loop) by greedy reach,
// starting with the binding `start`; appends to out. With `seam` the last
// piece ends bound to *seam_with (G1: its start tangent; C1: its handle), or
// to the run's own first piece when seam_with is null. False when a piece
// could not be fitted within the tolerance (it is then bound to nothing at its start).
// How many points of the sequence at hand a fit has reached (may be empty).
using Reached = std::function<void(std::size_t)>;

// `progress` is told how many points of q are reached.
bool fit_run(std::span<const Vec2> q, double tol, FitContinuity k, EndBinding start, bool seam,
             const CubicBezier* seam_with, std::vector<FittedPiece>& out, const Reached& progress = {});

// ---- C2 (spline.cpp) ----------------------------------------------------------

// A cubic B-spline: de Boor points and knots (clamped; empty: uniform periodic).
struct CubicSpline {
    std::vector<Vec2> control;
    std::vector<double> knots;
};

// Fits p (open, or closed: the loop) by a C2 cubic B-spline certified within
// tol, starting from `start_spans` spans; `uniform`: knots evenly spaced
// (what C1 output needs). False when refinement does not converge.
// out.sources gets each piece's points (indices of p); `progress` is told
// after each round how many points lie in the spans that passed.
bool fit_c2(std::span<const Vec2> p, bool closed, double tol, std::size_t start_spans, bool uniform, FitData& out,
            const Reached& progress = {});

// C2 with corners: each run its own clamped spline (starting from its G1
// piece count), joined with a triple knot at each corner.
// out.sources: indices of r.seq.
bool fit_c2_runs(const Runs& r, double tol, const std::vector<std::size_t>& g1_counts, bool uniform, FitData& out,
                 const Reached& progress = {});

}  // namespace splice::detail
