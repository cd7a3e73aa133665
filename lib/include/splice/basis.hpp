// Bases: every spline basis as a row of data, and the one converter.
//
// A basis turns a sequence of control-point records into cubic Bézier
// segments. Most bases of the notes are a *window rule*: slide a window of
// `size` points along the sequence by `step`, and map each window to the four
// Bézier points with a fixed 4×size matrix (the notes' "V = M P"):
//
//   V_r = (Σ_j N[r][j] · P_j) / denominator
//
// written with integer-valued numerators where the notes' matrix has
// fractions (the B-spline's 1/6 becomes N/6), so that rows with a single unit
// entry copy a point exactly and every other row rounds once per operation.
// `ends interpolate` repeats each end point `end_repeats` times (once for
// Catmull-Rom, twice for the cubic B-spline: the notes' "Endpoints of …");
// `closed` wraps the windows around the point list.
//
// Bases that are not a fixed window (global solves, non-uniform knots, fits)
// supply their own converter through `make`; callers never special-case a
// basis: they look it up, validate, push records and finish.
//
// Guarantees of every converter: segments are emitted in curve order; a
// segment's start is bit-identical to the previous segment's end, and on a
// closed curve the last end is bit-identical to the first start; no emitted
// coordinate is NaN or infinite (overflow is reported as a Diagnostic).
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <splice/cubic_bezier.hpp>
#include <splice/diagnostic.hpp>
#include <splice/fit.hpp>

namespace splice {

// End handling. Window bases and B-splines: interpolate (repeat the end
// points / clamp the knots) or free. The interpolating spline: natural (=
// interpolate, the default), clamped (start-tangent / end-tangent) or not-a-knot.
enum class Ends { interpolate, free, natural, clamped, not_a_knot };

// Parameters a curve may set; each basis reads the ones it uses.
struct BasisParams {
    double tension = 0.5;  // Catmull-Rom's τ: V1 = P1 + τ/3 (P2 − P0); every tangent-scaling basis
    int degree = 3;        // bezier-spline piece degree; bspline / nurbs degree p
    bool closed = false;
    Ends ends = Ends::interpolate;
    double continuity = 0;  // kochanek-bartels c
    double bias = 0;        // kochanek-bartels b
    double alpha = 0;       // catmull-rom / cardinal knot spacing |ΔP|^α: 0 uniform, 0.5 centripetal, 1 chordal
    double tolerance = 0;   // absolute approximation tolerance; 0: kDefaultRelativeTolerance × bbox diagonal
    std::vector<double> knots;            // bspline / nurbs; empty: uniform (clamped under ends interpolate)
    std::optional<Vec2> start_tangent;    // interpolating: clamped start, dQ/du at P0
    std::optional<Vec2> end_tangent;      // interpolating: clamped end
};

// V = N·P / denominator over a window of `size` points, stepping by `step`.
struct WindowMatrix {
    int size = 4;
    int step = 1;
    double n[4][4] = {};  // rows V0..V3, columns P0..P(size-1)
    double denominator = 1;
    // Every row is an affine combination of points (its entries sum to the
    // denominator). Then a row whose points are all the same point yields
    // that point exactly, so repeated end points are interpolated bit for bit.
    bool affine = true;
};

// Receives the segments of one curve, in order.
class SegmentSink {
public:
    virtual ~SegmentSink() = default;
    virtual void segment(const CubicBezier& c) = 0;
    // A segment that is a straight line (a degree-1 piece); writers may emit
    // `L`. The default treats it as the cubic with controls at 1/3 and 2/3.
    virtual void line(Vec2 a, Vec2 b) { segment(CubicBezier::line(a, b)); }
    // Called once, before the converter's finish() returns, by converters
    // that approximate (bezier of degree > 3, rational-bezier, nurbs, bspline
    // of degree > 3): the tolerance used and the worst error measured. Bases
    // that are exact by construction never call it.
    virtual void accuracy(const Accuracy& /*a*/) {}
};

// Converts one curve: push every record, then finish.
class Converter {
public:
    virtual ~Converter() = default;
    // One control-point record: `columns` numbers (x y, or more for some bases).
    // Returns a diagnostic when the record itself is unusable (index = its position).
    virtual MaybeDiagnostic push(std::span<const double> record) = 0;
    // Ends the curve: emits what is left and reports too few points and the like.
    virtual MaybeDiagnostic finish() = 0;
};

struct BasisSpec;
using MakeConverter = std::unique_ptr<Converter> (*)(const BasisSpec&, const BasisParams&, SegmentSink&);

struct BasisSpec {
    std::string_view name;     // the .pts and --basis spelling
    std::string_view summary;  // one line for --help and the README
    int continuity;            // C^k promised at every joint of the output
    bool interpolating;        // passes through every control point
    int columns;               // numbers per record (2: x y)
    int end_repeats;           // repeats of each end point under `ends interpolate`
    int closed_offset;         // closed: segment i's window starts at i·step + offset
    bool closable;             // accepts `closed`
    WindowMatrix (*matrix)(const BasisParams&);  // window rule, or null
    MakeConverter make;        // converter for non-window bases, or null
    // The record's last column is an optional weight (default 1, must be > 0).
    bool weighted = false;
    // Checks of the parameters this row reads (after the generic ones), or null.
    MaybeDiagnostic (*check)(const BasisParams&) = nullptr;
};

// The table of bases, in --help order.
std::span<const BasisSpec> bases();
// nullptr when unknown (names are lower case; lookup is case-insensitive).
const BasisSpec* find_basis(std::string_view name);
// "bezier, bezier-spline, catmull-rom, bspline".
std::string basis_names();

// Checks the parameters before any point is pushed (tension finite, degree in
// range, closed allowed).
MaybeDiagnostic validate(const BasisSpec& spec, const BasisParams& params);

// The converter for a spec; precondition: validate() returned nothing.
std::unique_ptr<Converter> make_converter(const BasisSpec& spec, const BasisParams& params, SegmentSink& sink);

// Apply a window rule to one window of points (exposed for tests and tools).
CubicBezier apply_window(const WindowMatrix& m, const Vec2* window);

}  // namespace splice
