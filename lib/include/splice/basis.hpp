// Bases: every spline basis as a row of data, and the one converter.
//
// The rows, in --help order: bezier (one curve of any degree), bezier-spline
// (a chain of pieces of degree 1 to 3), catmull-rom and cardinal (tension τ,
// knot spacing α), kochanek-bartels (tension, continuity, bias), bspline
// (uniform cubic, or any degree and knots), interpolating (the C2 global
// solve), hermite (points with tangents), nurbs and rational-bezier (weights).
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
// basis: they look it up, validate, push records and finish. validate()
// reads only the row's columns (degree range, end rules, closable), then the
// row's own `check`.
//
// Guarantees of every converter: segments are emitted in curve order; a
// segment's start is bit-identical to the previous segment's end, and on a
// closed curve the last end is bit-identical to the first start; no emitted
// coordinate is NaN or infinite (overflow is reported as a Diagnostic); every
// joint has at least the class the row's `continuity(params)` promises
// (tests/unit/test_basis_table.cpp checks each row on random input).
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <splice/analysis.hpp>
#include <splice/cubic_bezier.hpp>
#include <splice/diagnostic.hpp>
#include <splice/fit_curve.hpp>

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
    // Every row is an affine combination of points (its entries sum to the
    // denominator). Then a row whose points are all the same point yields
    // that point exactly, so repeated end points are interpolated bit for bit.
    double denominator = 1;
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

// The values of BasisParams::degree a row accepts; {0, 0}: the row does not read it.
struct DegreeRange {
    int min = 0, max = 0;
};

// A set of end rules (BasisParams::ends).
constexpr unsigned ends_bit(Ends e) { return 1u << static_cast<unsigned>(e); }
inline constexpr unsigned kWindowEnds = ends_bit(Ends::interpolate) | ends_bit(Ends::free);
// The interpolating spline's: interpolate is its default spelling of natural.
inline constexpr unsigned kSplineEnds =
    ends_bit(Ends::interpolate) | ends_bit(Ends::natural) | ends_bit(Ends::clamped) | ends_bit(Ends::not_a_knot);

struct BasisSpec {
    std::string_view name;     // the .pts and --basis spelling
    std::string_view summary;  // one line for --help and the README
    // The class every joint of the output has, for these parameters (the
    // weakest over all inputs; a curve of one segment has no joint at all).
    Continuity (*continuity)(const BasisParams&) = nullptr;
    bool interpolating = false;  // passes through every control point (bit for bit)
    int columns = 2;             // numbers per record (2: x y)
    // The record's last column is an optional weight (default 1, must be > 0).
    bool weighted = false;
    DegreeRange degrees;                 // BasisParams::degree accepted
    unsigned ends = kWindowEnds;         // BasisParams::ends accepted (ends_bit set)
    bool closable = true;                // accepts `closed`
    int end_repeats = 0;                 // window rows: repeats of each end point under `ends interpolate`
    int closed_offset = 0;               // window rows, closed: segment i's window starts at i·step + offset
    WindowMatrix (*matrix)(const BasisParams&) = nullptr;  // window rule, or null
    MakeConverter make = nullptr;        // converter for non-window bases, or null
    // Checks of the parameters this row reads (after the generic ones), or null.
    MaybeDiagnostic (*check)(const BasisParams&) = nullptr;
};

// The table of bases, in --help order.
std::span<const BasisSpec> bases();
// nullptr when unknown (names are lower case; lookup is case-insensitive).
const BasisSpec* find_basis(std::string_view name);
// The names in table order: "bezier, bezier-spline, catmull-rom, …, rational-bezier".
std::string basis_names();

// Checks the parameters before any point is pushed: the numbers finite, then
// the row's columns (degree in range, closed and the end rule allowed), then
// the row's own check.
MaybeDiagnostic validate(const BasisSpec& spec, const BasisParams& params);

// The converter for a spec; precondition: validate() returned nothing.
std::unique_ptr<Converter> make_converter(const BasisSpec& spec, const BasisParams& params, SegmentSink& sink);

// Apply a window rule to one window of points (exposed for tests and tools).
CubicBezier apply_window(const WindowMatrix& m, const Vec2* window);

}  // namespace splice
