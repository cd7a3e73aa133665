// Converters of the rows that are not a fixed window: Bézier of any degree,
// rational Bézier, NURBS / non-uniform B-splines, the C2 interpolating spline
// and Hermite input. Each holds its points (these are global constructions)
// and emits in finish().
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <splice/analysis.hpp>
#include <splice/interpolate.hpp>
#include <splice/nurbs.hpp>

#include "basis_internal.hpp"
#include "format_short.hpp"

namespace splice::detail {

namespace {

// Emits approximated or exact cubics for a list of exact pieces, with the
// tolerance rule of fit_curve.hpp, and reports the accuracy when anything was fitted.
MaybeDiagnostic emit_pieces(const std::vector<RationalBezier>& pieces, const BasisParams& p, SegmentSink& sink,
                            bool closed, bool lines) {
    Rect box;
    bool exact = true;
    for (const auto& piece : pieces) {
        add_samples(piece, box);
        exact = exact && (lines || (piece.is_polynomial() && piece.degree() <= 3));
    }
    double diag = std::hypot(box.width(), box.height());
    double mag = box.empty ? 0 : std::max({std::fabs(box.min.x), std::fabs(box.min.y), std::fabs(box.max.x),
                                           std::fabs(box.max.y)});
    if (!std::isfinite(diag) || !std::isfinite(mag)) return overflow(0);
    double tol = p.tolerance > 0 ? p.tolerance : kDefaultRelativeTolerance * (diag > 0 ? diag : 1.0);
    // The smallest tolerance worth asking for: a fraction of the curve's size
    // (the fit must converge) and of its coordinates (rounding noise).
    const double floor = std::max(kMinRelativeTolerance * diag, kMinCoordinateTolerance * mag);
    if (!exact && tol < floor)
        return Diagnostic{"tolerance " + format_short(tol) + " is below what double precision can measure on this curve (" +
                              format_short(floor) + ")",
                          "tolerance", -1};
    JointKeeper emit(sink, lines);
    Accuracy acc{tol, 0, 0};
    std::vector<CubicBezier> out;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const RationalBezier& f = pieces[i];
        out.clear();
        if (lines) {
            out.push_back(CubicBezier::line(f.points.front(), f.points.back()));
        } else {
            FitResult r = fit_cubics(f, tol, out);
            if (!r.met && !std::isfinite(r.max_error))
                return Diagnostic{"arithmetic overflow: the coordinates or weights are too extreme to approximate",
                                  "point", 0};
            if (!r.met)
                return Diagnostic{"could not approximate the curve within tolerance " + format_short(tol) +
                                      " (worst measured error " + format_short(r.max_error) + ")",
                                  "tolerance", -1};
            acc.max_error = std::max(acc.max_error, r.max_error);
            if (!(f.is_polynomial() && f.degree() <= 3)) acc.fitted += r.count;
        }
        for (std::size_t j = 0; j < out.size(); ++j) {
            bool last = closed && i + 1 == pieces.size() && j + 1 == out.size();
            auto d = last ? emit.emit_last(out[j], 0) : emit.emit(out[j], 0);
            if (d) return d;
        }
    }
    if (!exact) sink.accuracy(acc);
    return std::nullopt;
}

MaybeDiagnostic weight_of(std::span<const double> r, std::ptrdiff_t index, double& w) {
    w = r.size() >= 3 ? r[2] : 1.0;
    if (!(w > 0))
        return Diagnostic{"weight must be positive, found " + format_short(w), "weight", index};
    return std::nullopt;
}

// bezier: one Bézier curve of degree points − 1 (≤ 64). Degrees 1 to 3 are
// exact; higher degrees are fitted within the tolerance.
class BezierConverter final : public Converter {
public:
    BezierConverter(const BasisSpec& spec, const BasisParams& p, SegmentSink& sink, bool rational)
        : spec_(spec), p_(p), sink_(sink), rational_(rational) {}
    MaybeDiagnostic push(std::span<const double> r) override {
        auto index = static_cast<std::ptrdiff_t>(points_.size());
        if (points_.size() == kMaxDegree + 1)
            return Diagnostic{std::string(spec_.name) + ": degree above " + std::to_string(kMaxDegree) + " (more than " +
                                  std::to_string(kMaxDegree + 1) +
                                  " points) is not supported; use bezier-spline or bspline for long point lists",
                              "point", index};
        double w = 1;
        if (rational_)
            if (auto d = weight_of(r, index, w)) return d;
        points_.push_back({r[0], r[1]});
        weights_.push_back(w);
        return std::nullopt;
    }
    MaybeDiagnostic finish() override {
        if (points_.size() < 2)
            return Diagnostic{std::string(spec_.name) + " needs at least 2 points, got " + std::to_string(points_.size()),
                              "", -1};
        RationalBezier f{points_, weights_};
        if (f.is_polynomial()) f.weights.assign(f.points.size(), 1.0);
        return emit_pieces({f}, p_, sink_, false, f.degree() == 1);
    }

private:
    const BasisSpec& spec_;
    BasisParams p_;
    SegmentSink& sink_;
    bool rational_;
    std::vector<Vec2> points_;
    std::vector<double> weights_;
};

// nurbs / non-uniform bspline: Bézier extraction, then exact or fitted cubics.
class NurbsConverter final : public Converter {
public:
    NurbsConverter(const BasisSpec& spec, const BasisParams& p, SegmentSink& sink) : spec_(spec), p_(p), sink_(sink) {}
    MaybeDiagnostic push(std::span<const double> r) override {
        double w = 1;
        if (spec_.weighted)
            if (auto d = weight_of(r, static_cast<std::ptrdiff_t>(c_.points.size()), w)) return d;
        c_.points.push_back({r[0], r[1]});
        c_.weights.push_back(w);
        return std::nullopt;
    }
    MaybeDiagnostic finish() override {
        const int p = p_.degree;
        const auto n = static_cast<int>(c_.points.size());
        c_.degree = p;
        const std::string name(spec_.name);
        if (p_.closed) {
            if (!p_.knots.empty())
                return Diagnostic{name + ": closed cannot be combined with knots (for a periodic curve with your own "
                                         "knots, repeat the first degree points and give all the knots)",
                                  "closed", -1};
            if (n < 3) return Diagnostic{name + " (closed) needs at least 3 points, got " + std::to_string(n), "", -1};
            if (p > n)
                return Diagnostic{name + " (closed) of degree " + std::to_string(p) + " needs at least " +
                                      std::to_string(p) + " points, got " + std::to_string(n),
                                  "degree", -1};
            // Periodic: the first p points again at the end, uniform knots.
            for (int i = 0; i < p; ++i) {
                c_.points.push_back(c_.points[static_cast<std::size_t>(i)]);
                c_.weights.push_back(c_.weights[static_cast<std::size_t>(i)]);
            }
            c_.knots = uniform_knots(n + p, p);
        } else if (p_.knots.empty()) {
            if (n < 2) return Diagnostic{name + " needs at least 2 points, got " + std::to_string(n), "", -1};
            if (p <= n - 1) c_.knots = p_.ends == Ends::free ? uniform_knots(n, p) : clamped_uniform_knots(n, p);
        } else {
            c_.knots = p_.knots;
        }
        if (auto d = check_nurbs(c_, name)) return d;
        bool equal = true;
        for (double w : c_.weights) equal = equal && w == c_.weights.front();
        if (equal) c_.weights.assign(c_.weights.size(), 1.0);  // the same curve, kept polynomial
        return emit_pieces(c_.to_bezier_pieces(), p_, sink_, p_.closed, p == 1);
    }

private:
    const BasisSpec& spec_;
    BasisParams p_;
    SegmentSink& sink_;
    Nurbs c_;
};

// interpolating: the C2 interpolating cubic spline (interpolate.hpp).
class InterpolatingConverter final : public Converter {
public:
    InterpolatingConverter(const BasisParams& p, SegmentSink& sink) : p_(p), sink_(sink) {}
    MaybeDiagnostic push(std::span<const double> r) override {
        points_.push_back({r[0], r[1]});
        return std::nullopt;
    }
    MaybeDiagnostic finish() override {
        const auto n = static_cast<long long>(points_.size());
        long long min = p_.closed ? 3 : 2;
        if (n < min)
            return Diagnostic{std::string("interpolating") + (p_.closed ? " (closed)" : "") + " needs at least " +
                                  std::to_string(min) + " points, got " + std::to_string(n),
                              "", -1};
        auto end = [&](const std::optional<Vec2>& t) {
            if (t) return EndCondition{EndCondition::clamped, *t};
            return EndCondition{p_.ends == Ends::not_a_knot ? EndCondition::not_a_knot : EndCondition::natural, {}};
        };
        std::vector<Vec2> d = interpolating_tangents(points_, end(p_.start_tangent), end(p_.end_tangent), p_.closed);
        JointKeeper emit(sink_, false);
        const auto segs = static_cast<std::size_t>(p_.closed ? n : n - 1);
        for (std::size_t i = 0; i < segs; ++i) {
            std::size_t j = (i + 1) % points_.size();
            CubicBezier c{points_[i], points_[i] + d[i] / 3.0, points_[j] - d[j] / 3.0, points_[j]};
            auto at = static_cast<std::ptrdiff_t>(i);
            auto r = p_.closed && i + 1 == segs ? emit.emit_last(c, at) : emit.emit(c, at);
            if (r) return r;
        }
        return std::nullopt;
    }

private:
    BasisParams p_;
    SegmentSink& sink_;
    std::vector<Vec2> points_;
};

// hermite: records x y dx dy; segment i is V = (Pᵢ, Pᵢ + Dᵢ/3, Pᵢ₊₁ − Dᵢ₊₁/3, Pᵢ₊₁)
// (the Hermite-to-Bézier matrix). Open curves stream; closed ones wrap.
class HermiteConverter final : public Converter {
public:
    HermiteConverter(const BasisParams& p, SegmentSink& sink) : closed_(p.closed), emit_(sink, false) {}
    MaybeDiagnostic push(std::span<const double> r) override {
        Rec rec{{r[0], r[1]}, {r[2], r[3]}};
        if (n_ == 0) first_ = rec;
        MaybeDiagnostic d;
        if (n_ > 0) d = emit_.emit(piece(last_, rec), static_cast<std::ptrdiff_t>(n_ - 1));
        last_ = rec;
        ++n_;
        return d;
    }
    MaybeDiagnostic finish() override {
        if (n_ < 2)
            return Diagnostic{std::string("hermite") + (closed_ ? " (closed)" : "") + " needs at least 2 points, got " +
                                  std::to_string(n_),
                              "", -1};
        if (closed_) return emit_.emit_last(piece(last_, first_), static_cast<std::ptrdiff_t>(n_ - 1));
        return std::nullopt;
    }

private:
    struct Rec {
        Vec2 p, d;
    };
    static CubicBezier piece(const Rec& a, const Rec& b) { return {a.p, a.p + a.d / 3.0, b.p - b.d / 3.0, b.p}; }
    bool closed_;
    JointKeeper emit_;
    Rec first_{}, last_{};
    long long n_ = 0;
};

}  // namespace

std::unique_ptr<Converter> make_bezier(const BasisSpec& s, const BasisParams& p, SegmentSink& sink) {
    return std::make_unique<BezierConverter>(s, p, sink, false);
}
std::unique_ptr<Converter> make_rational_bezier(const BasisSpec& s, const BasisParams& p, SegmentSink& sink) {
    return std::make_unique<BezierConverter>(s, p, sink, true);
}
std::unique_ptr<Converter> make_nurbs(const BasisSpec& s, const BasisParams& p, SegmentSink& sink) {
    return std::make_unique<NurbsConverter>(s, p, sink);
}
std::unique_ptr<Converter> make_interpolating(const BasisSpec&, const BasisParams& p, SegmentSink& sink) {
    return std::make_unique<InterpolatingConverter>(p, sink);
}
std::unique_ptr<Converter> make_hermite(const BasisSpec&, const BasisParams& p, SegmentSink& sink) {
    return std::make_unique<HermiteConverter>(p, sink);
}

// Degree (DegreeRange) and ends (BasisSpec::ends) are the table's; the knots are checked here.
MaybeDiagnostic check_knot_params(const BasisParams& p) { return check_knots(p.knots, p.degree); }

// A B-spline of degree p is C^(p−k) at a knot of multiplicity k, in the knot
// parameter (de Boor 1972, "On calculating with B-splines"; Piegl & Tiller,
// "The NURBS Book", 2nd ed. 1997, §2.3), and so is the rational curve
// (positive weights). Each emitted cubic runs over u ∈ [0, 1], one knot span:
// where spans differ in length the derivatives scale by the span, so C1 and C2
// become G1 and G2. Fitted pieces (degree above 3, or weights) keep only the
// tangent direction (fit_curve.hpp): G1 where the curve is at least C1.
Continuity knot_continuity(const BasisParams& p, bool rational) {
    const std::vector<double>& t = p.knots;
    const auto deg = static_cast<std::size_t>(p.degree);
    int k = 1;  // the largest multiplicity of a knot inside the curve
    bool equal_spans = true;
    if (!t.empty()) {
        if (t.size() < 2 * deg + 2) return Continuity::C0;  // not a curve (finish() says why)
        const double a = t[deg], b = t[t.size() - 1 - deg];  // the curve runs over [a, b]
        double prev = a, span = -1;
        for (std::size_t i = 0, j = 0; i < t.size(); i = j) {
            while (j < t.size() && t[j] == t[i]) ++j;  // t[i..j) is one knot value
            if (t[i] > a && t[i] < b) k = std::max(k, static_cast<int>(j - i));
            if (t[i] > a && t[i] <= b) {
                equal_spans = equal_spans && (span < 0 || t[i] - prev == span);
                span = t[i] - prev;
                prev = t[i];
            }
        }
    }
    const int smooth = p.degree - k;  // C^smooth in the knot parameter
    if (smooth <= 0) return Continuity::C0;
    if (rational || p.degree > 3) return Continuity::G1;
    if (smooth == 1) return equal_spans ? Continuity::C1 : Continuity::G1;
    return equal_spans ? Continuity::C2 : Continuity::G2;
}

MaybeDiagnostic check_interpolating(const BasisParams& p) {
    if (p.ends == Ends::free)
        return Diagnostic{"interpolating ends must be natural, clamped or not-a-knot", "ends", -1};
    if (p.closed && (p.start_tangent || p.end_tangent))
        return Diagnostic{"a closed interpolating curve has no ends: remove start-tangent and end-tangent",
                          p.start_tangent ? "start-tangent" : "end-tangent", -1};
    if (p.ends == Ends::clamped && !p.start_tangent)
        return Diagnostic{"ends clamped needs a start-tangent (and an end-tangent)", "ends", -1};
    if (p.ends == Ends::clamped && !p.end_tangent)
        return Diagnostic{"ends clamped needs an end-tangent", "ends", -1};
    if ((p.start_tangent && !is_finite(*p.start_tangent)) || (p.end_tangent && !is_finite(*p.end_tangent)))
        return Diagnostic{"tangents must be finite", p.start_tangent ? "start-tangent" : "end-tangent", -1};
    return std::nullopt;
}

}  // namespace splice::detail
