// Path data in the fewest bytes within a distance (convert --max-error).
//
// MinPathOut collects one `d` (M/L/C/Z as a PathSink) and flush() writes it:
// every coordinate rounded to a grid of 10^-d (integers on the grid, so
// relative coordinates are taken from the ROUNDED previous point and errors
// do not accumulate), each command absolute or relative, whichever is
// shorter, H/V for a horizontal/vertical line, S when the first control is
// exactly (on the grid) the reflection of the previous second control, L for
// a cubic whose chord_deviation (quantize.hpp) fits in what rounding leaves
// of the budget, implicit repeated commands, and numbers packed as SVG
// allows (`.5`, `-` and a second `.` as separators).
//
// The grid: the coarsest of safe_decimals(tol) (safe by quantize.hpp's bound)
// and up to two coarser ones whose MEASURED Hausdorff distance (distance.hpp,
// written text parsed back by parse_path against the exact segments) is
// within tol. If even the safe grid measures above tol (rounding of the
// doubles themselves, at a tol near 1e-16 of the coordinates), the path is
// written exactly (shortest round trip) instead.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <splice/formats/output.hpp>
#include <splice/formats/path_data.hpp>

namespace splice::formats {

// The worst measured distance over the paths written, and where.
struct MinifyReport {
    double distance = 0;
    Vec2 where;              // the point where it is attained
    std::string path;        // the curve name (or element) of that path
    long long paths = 0;     // paths written
    long long exact = 0;     // of them, written exactly (no grid fits)
};

class MinPathOut final : public PathSink {
public:
    explicit MinPathOut(double max_error) : tol_(max_error) {}
    void move_to(Vec2 p) override;
    void line_to(Vec2 p) override;
    void cubic_to(Vec2 c1, Vec2 c2, Vec2 p) override;
    void close() override;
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
    };
    struct Subpath {
        Vec2 start;
        std::vector<Segment> segments;
        bool closed = false;
    };
    Subpath& current();
    std::string write(int decimals, bool lines) const;
    std::string write_exact() const;

    double tol_;
    std::vector<Subpath> subpaths_;
    MinifyReport report_;
};

}  // namespace splice::formats
