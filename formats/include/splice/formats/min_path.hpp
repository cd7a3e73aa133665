// Path data in the fewest bytes within a distance (convert --max-error).
//
// MinPathOut collects one `d` (M/L/C/Z as a PathSink) and flush() writes it.
// Every point is written with the shortest numbers that keep it within a
// budget of the exact point, each number chosen on its own (the fewest
// decimals that land in the interval the budget leaves, after the other
// coordinate took its share): the end points within r = the tolerance, the
// control points within (4r - e)/3 where e is how far the segment's ends
// moved (the curve then moves by at most r: quantize.hpp). Offsets of
// relative commands are taken from where the reader puts the previous point,
// so errors do not accumulate. A command is one of: absolute or relative;
// L, H or V for a line (and for a cubic whose chord_deviation fits in what
// its start left of the budget); C, or S when the reflected control passes
// the bound (hausdorff_bound, quantize.hpp; control points on the coarsest
// grids it proves); Q or T for a cubic it proves near a quadratic; A for a
// run of cubics near a circular or elliptic arc (arc_distance_bound, against
// the true arc; an ellipse's through the inverse of its map); implicit repeated commands; Z for a closing line; numbers packed as
// SVG allows (`.5`, `-` and a second `.` as separators). The commands are
// chosen by a beam search: the few cheapest ways of writing the segments so
// far, each extended by its cheapest next commands.
//
// The text is then read back (parse_path) and bounded segment by segment
// against the exact segments: hausdorff_bound (quantize.hpp), or chord
// deviation plus end movement for a cubic written as a line, or an arc's
// own bound; that bound is
// ≥ the Hausdorff distance and is what report() gives. If it exceeds the
// tolerance (a reader's rounding at a tolerance near 1e-16 of the
// coordinates) the budget is halved, up to four times, then the path is
// written exactly (shortest round trip). With `measure`, the Hausdorff
// distance of every path written (distance.hpp) is measured as well (-v).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <splice/formats/output.hpp>
#include <splice/formats/path_data.hpp>

namespace splice::formats {

// The shortest decimal text of a number in [lo, hi] (of the shortest, the
// nearest target); the number_string of target when none fits in a double.
std::string shortest_decimal_in(double lo, double hi, double target);

// The worst measured distance over the paths written, and where.
struct MinifyReport {
    double distance = 0;
    Vec2 where;              // the point where it is attained
    std::string path;        // the curve name (or element) of that path
    long long paths = 0;     // paths written
    long long exact = 0;     // of them, written exactly (no budget proved itself)
    double hausdorff = -1;   // with `measure`: the largest Hausdorff distance measured
};

class MinPathOut final : public PathSink {
public:
    explicit MinPathOut(double max_error, bool measure = false) : tol_(max_error), measure_(measure) {}
    void move_to(Vec2 p) override;
    void line_to(Vec2 p) override;
    void cubic_to(Vec2 c1, Vec2 c2, Vec2 p) override;
    void close() override;
    // An elliptic arc of the input: written back as one `A` with its own
    // numbers when the segment before it can end exactly where it starts and
    // the reader's cubics of it, as written, are proved within TOL of
    // `pieces` (hausdorff_bound piece by piece: 0 for the input's own arc,
    // a few ulps after a transform); else as its pieces, like any cubics.
    bool keeps_arcs() const override { return true; }
    void arc_to(const ArcParams& arc, std::span<const CubicBezier> pieces) override;
    // Cubics of an input arc sent one by one: `error` of TOL is theirs
    // already (they are that far from the true arc), what is left is the
    // budget of each, and the bounds proved for them include it.
    void approximated(std::size_t count, double error) override;
    // The tolerance, for the paths not yet written.
    void set_tolerance(double tol) { tol_ = tol; }
    // y → sum - y on what is collected (a y-up figure written without a flip transform).
    void flip_y(double sum);
    // Writes the collected `d`, measures it, adds it to report() under
    // `name`, and starts the next path.
    void flush(Output& out, std::string_view name);
    // The same, returning the text (tests, and what flush writes).
    std::string minify(std::string_view name);
    const MinifyReport& report() const { return report_; }

private:
    struct Segment {
        bool line = false;
        Vec2 c1, c2, p;
        double used = 0;  // how far it is from the input's true curve (an arc's piece): out of its budget
    };
    // An input arc over segments [first, first + count) of its subpath, its
    // pieces within `error` of it.
    struct InputArc {
        std::size_t first = 0, count = 0;
        ArcParams arc;
        double error = 0;
    };
    struct Subpath {
        Vec2 start;
        std::vector<Segment> segments;
        bool closed = false;
        std::vector<InputArc> arcs;
    };
    // A run of exact segments written as one arc, its end as read, and the
    // bound proved for it (the reader's cubics for the arc do not pair up
    // with the exact segments).
    struct ArcRun {
        std::size_t first = 0, count = 0;
        Vec2 end;
        double bound = 0;
    };
    Subpath& current();
    std::string write(double r, std::vector<ArcRun>& arcs) const;
    std::string write_exact() const;

    double tol_;
    bool measure_;
    std::vector<Subpath> subpaths_;
    MinifyReport report_;
};

}  // namespace splice::formats
