// splice fit: few cubic Béziers through points (or an SVG path simplified),
// within a measured Hausdorff tolerance.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <splice/distance.hpp>
#include <splice/fit_points.hpp>
#include <splice/flatten.hpp>
#include <splice/formats/document.hpp>
#include <splice/formats/number.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/writers.hpp>

#include "analysis_common.hpp"
#include "commands.hpp"
#include "output_options.hpp"
#include "output_names.hpp"
#include "progress.hpp"
#include "tolerance_floor.hpp"
#include "validators.hpp"

namespace splice::cmd {
namespace {

using namespace splice::formats;

struct FitCmdOptions {
    std::string input = "-";
    std::string output = "-";
    double tolerance = 0;
    std::string continuity = "g1";
    double corner = 60;
    bool closed = false;
    std::string to;
    bool json = false;
    bool verbose = false;
    int precision = 0;
    bool quiet = false;
    std::vector<std::string> include_path;
};

// One input polyline (a .pts curve, a text of points, or a flattened SVG subpath).
struct FitInput {
    std::string name;
    std::vector<Vec2> points;
    bool closed = false;
    std::vector<CubicBezier> original;  // SVG / Bézier text: the path the fit must stay near
    std::vector<std::size_t> cubic_of;  // with `original`: the cubic each point was flattened from
    std::size_t owner = 0;              // the input curve it belongs to
};

// The points of every .pts curve, unconverted.
class PointsHandler final : public CurveHandler {
public:
    std::vector<FitInput> curves;
    void begin_curve(const CurveInfo& info) override {
        curves.push_back({info.name, {}, info.params.closed, {}, {}, curves.size()});
    }
    void control_point(std::span<const double> r) override { curves.back().points.push_back({r[0], r[1]}); }
    void segment(const CubicBezier&) override {}
    void end_curve() override {}
};


// The share of the tolerance spent on flattening an SVG path, and on its arcs.
constexpr double kFlattenShare = 0.05, kArcShare = 0.01;

// Indices 0 … size-1 around `at` (±1), wrapping when closed, into `list`.
void add_around(std::vector<std::size_t>& list, std::size_t at, std::size_t size, bool closed) {
    list.push_back(at);
    if (at > 0) list.push_back(at - 1);
    else if (closed) list.push_back(size - 1);
    if (at + 1 < size) list.push_back(at + 1);
    else if (closed) list.push_back(0);
}

void sort_unique(std::vector<std::size_t>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
}

// The Hausdorff distance between the fit and the original path, measured
// piece by piece: each fitted segment against the original cubics its points
// were flattened from (and their neighbours), each original cubic against the
// segments fitted to its points (and theirs). A part of a set is never nearer
// than the whole, so each one-sided distance is at least the one measured
// against everything; the work is linear in the path, where one index over a
// path that crosses itself everywhere (random cubics in a box) met about √n
// cubics per query. Without the fit's sources: the global measure.
double distance_to_path(const FitData& f, const FitInput& src) {
    const std::size_t n = src.points.size(), m = src.original.size(), segs = f.segments.size();
    if (f.sources.size() != segs || src.cubic_of.size() != n || n == 0)
        return hausdorff(f.segments, src.original).distance;
    std::vector<std::vector<std::size_t>> near_path(segs), near_fit(m);
    // Segment i against the cubics its points lie on and those its chords span
    // (a chord of the flattening may span a few short cubics, which then hold
    // no point of their own), and each of those cubics against segment i.
    std::size_t last = m;  // the cubic last added for the segment at hand
    auto add = [&](std::size_t i, std::size_t c) {
        if (c == last) return;
        last = c;
        add_around(near_path[i], c, m, f.closed);
        if (near_fit[c].empty() || near_fit[c].back() != i) near_fit[c].push_back(i);
    };
    for (std::size_t i = 0; i < segs; ++i) {
        const auto [first, count] = f.sources[i];
        last = m;
        std::size_t at = src.cubic_of[first % n];
        add(i, at);
        for (std::size_t k = 1; k < count; ++k) {
            std::size_t next = src.cubic_of[(first + k) % n];
            if (!f.closed && next < at) std::swap(at, next);  // (never: the points run forward)
            for (std::size_t steps = 0; at != next && steps < m; ++steps) {
                at = at + 1 < m ? at + 1 : 0;
                add(i, at);
            }
            at = next;
        }
    }
    for (auto& l : near_path) sort_unique(l);
    for (std::size_t c = 0; c < m; ++c)  // (every cubic is met above; an empty list would measure +infinity)
        if (near_fit[c].empty()) return hausdorff(f.segments, src.original).distance;
    for (auto& l : near_fit) {
        std::vector<std::size_t> padded;
        for (std::size_t i : l) add_around(padded, i, segs, f.closed);
        sort_unique(padded);
        l = std::move(padded);
    }
    const double to_path = directed_distance_near(f.segments, src.original, near_path).distance;
    const double to_fit = directed_distance_near(src.original, f.segments, near_fit).distance;
    return std::max(to_path, to_fit);
}

// Progress units of one input: its points for each pass of fit_points, and
// once more for the measure against an SVG path.
std::size_t work_of(const FitInput& src, const FitDataOptions& o) {
    std::size_t n = src.points.size();
    return n * (o.continuity == FitContinuity::g1 ? 1 : 2) + (src.original.empty() ? 0 : n);
}

// `progress(done, total)` reports within this input (total: work_of, growing
// by as much again for each tighter refit).
FitData fit_input(const FitInput& src, const FitDataOptions& base, const ProgressFn& progress) {
    FitDataOptions fo = base;
    fo.closed = base.closed || src.closed;
    if (src.original.empty()) return fit_points(src.points, fo, progress);
    // Against the original path: the fit of the polyline is within TOL' of it,
    // the polyline within the flattening bound of the path (triangle
    // inequality); the result is then measured against the path itself and
    // refitted tighter in the rare case that measure is above the budget.
    const double budget = base.tolerance * (1 - kArcShare);
    const std::size_t work = work_of(src, base), fitting = work - src.points.size();
    fo.tolerance = budget - base.tolerance * kFlattenShare;
    for (int attempt = 0;; ++attempt, fo.tolerance *= 0.8) {
        const std::size_t at = static_cast<std::size_t>(attempt) * work, total = at + work;
        ProgressFn within;
        if (progress)
            within = [&](std::size_t done, std::size_t all) {
                progress(at + done * fitting / std::max<std::size_t>(all, 1), total);
            };
        FitData f = fit_points(src.points, fo, within);
        f.max_error = distance_to_path(f, src);
        if (progress) progress(total, total);
        if (f.max_error <= budget || attempt == 5) {
            f.met = f.met && f.max_error <= budget;
            return f;
        }
    }
}

// As flatten and offset: a tolerance double precision cannot resolve is refused.
void check_floor(const FitCmdOptions& o, const Rect& box) {
    check_tolerance_floor("--tolerance", o.tolerance, tolerance_scale(box));
}

// How many points flattening a path within `tolerance` takes, as its lower
// bound predicts (the count it reaches is within a few per cent above).
double predicted_points(const FitInput& s, double tolerance) {
    return flatten_lower_bound(s.original, tolerance) + static_cast<double>(s.original.size()) + 1;
}

// A path is flattened within 5 % of TOL before it is fitted, into about
// ∫ √(κ / (8·0.05·TOL)) ds points: as TOL nears the floor, a single arc
// becomes millions of points (an arc of 100 at 1e-10: 3.5e6, minutes of
// fitting), each fitted piece spanning more of them (∝ TOL^(-1/3)). Refused
// (64, naming the path and the smallest TOL that keeps within the budget)
// when that count exceeds max(kMinPointBudget, kPointsPerCubic × cubics) over
// the input: a path of many cubics may have many points, one arc may not.
constexpr double kMinPointBudget = 2e5, kPointsPerCubic = 256;
void check_point_budget(const FitCmdOptions& o, const std::vector<FitInput>& inputs, double flat_tolerance) {
    double points = 0, cubics = 0, worst_share = 0;
    std::size_t worst = 0;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        double p = predicted_points(inputs[i], flat_tolerance);
        points += p;
        cubics += static_cast<double>(inputs[i].original.size());
        if (p > worst_share) worst_share = p, worst = i;
    }
    const double budget = std::max(kMinPointBudget, kPointsPerCubic * cubics);
    if (!(points > budget)) return;
    // The count grows as TOL^(-1/2) (plus a few per cubic): the tolerance whose count meets the budget.
    const double fixed = 2 * cubics + 2 * static_cast<double>(inputs.size());
    const double ratio = std::max(1.0, (points - fixed) / std::max(budget - fixed, 1.0));
    double enough = o.tolerance * ratio * ratio * 1.05;
    const double e = std::pow(10.0, std::floor(std::log10(enough)) - 1);
    enough = std::ceil(enough / e) * e;
    const FitInput& w = inputs[worst];
    std::string which = w.name.empty() ? "path " + std::to_string(w.owner + 1) : "path \"" + w.name + "\"";
    usage_error(formats::display_name(o.input) + ": " + which + ": --tolerance " + number_string(o.tolerance, 6) +
                " would flatten the input into " + number_string(points, 2) + " points (at most " +
                number_string(budget, 2) + " for " + number_string(cubics, 6) +
                " cubics) before fitting: too fine to fit in reasonable time; the smallest that works is " +
                number_string(enough, 2));
}

std::vector<FitInput> read_inputs(const FitCmdOptions& o, std::vector<std::string>& names) {
    LineReader in(o.input);
    InputKind kind = sniff_input(o.input, in);
    std::vector<FitInput> out;
    if (kind == InputKind::pts) {
        Overrides ov;
        ov.points_only = true;
        if (o.closed) ov.closed = true;
        PointsHandler h;
        PtsOptions pts;
        pts.output = o.output;  // an include may not name it
        pts.include_path = o.include_path;
        read_pts(in, ov, h, pts);
        Rect box;
        for (const auto& c : h.curves)
            for (Vec2 v : c.points)
                if (is_finite(v)) box.add(v);
        check_floor(o, box);
        for (auto& c : h.curves) {
            names.push_back(c.name);
            out.push_back(std::move(c));
        }
        return out;
    }
    Overrides ov;
    ov.tolerance = o.tolerance * kArcShare;  // SVG arcs as cubics within this
    Document doc = read_document(in, kind, ov);
    check_floor(o, doc.bounds());  // before flattening at a fraction of it
    FlattenOptions fl;
    fl.tolerance = o.tolerance * kFlattenShare;
    for (const auto& rec : doc.curves) {
        names.push_back(rec.info.name);
        for (const auto& sp : rec.subpaths) {
            FitInput s;
            s.name = rec.info.name;
            s.original = cubics_of(sp);
            if (s.original.empty()) continue;
            s.closed = sp.closed;
            s.owner = names.size() - 1;
            out.push_back(std::move(s));
        }
    }
    check_point_budget(o, out, fl.tolerance);  // before flattening anything
    for (auto& s : out) {
        for (const auto& v : flatten(s.original, fl)) {
            s.points.push_back(v.p);
            s.cubic_of.push_back(std::min(v.pos.segment, s.original.size() - 1));
        }
    }
    return out;
}

int run_fit(const FitCmdOptions& o) {
    if (!(o.tolerance > 0) || !std::isfinite(o.tolerance)) usage_error("--tolerance must be a positive number");
    FitDataOptions fo;
    fo.tolerance = o.tolerance;
    fo.continuity = *parse_choice(kFitContinuities, o.continuity);
    fo.corner_degrees = o.corner;
    fo.closed = o.closed;
    std::string to = choose_output_format(kFitOutputs, o.json ? "json" : o.to, o.output, "svg");

    std::vector<std::string> names;
    std::vector<FitInput> inputs = read_inputs(o, names);
    std::vector<FittedCurve> curves;
    for (const auto& n : names) curves.push_back({n, {}});
    const bool from_path = !inputs.empty() && !inputs.front().original.empty();
    // The progress line (on a terminal, after a second): points fitted over all inputs.
    std::size_t work = 0;
    for (const auto& s : inputs) work += work_of(s, fo);
    std::optional<ProgressLine> line;
    line.emplace(work, o.quiet);
    std::size_t done_before = 0;  // the work of the inputs fitted (refits count again)
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        const FitInput& s = inputs[i];
        if (auto d = check_fit_input(s.points, fo)) {
            std::string where = from_path ? "" : "curve " + std::to_string(i + 1) + ": ";
            throw Error(kExitData, where + d->message +
                                       (d->index >= 0 ? " (point " + std::to_string(d->index + 1) + ")" : std::string()));
        }
        const std::size_t own = work_of(s, fo);
        std::size_t spent = own;
        FitData f = fit_input(s, fo, [&](std::size_t done, std::size_t total) {
            spent = std::max(total, own);
            line->update(done_before + done, work + spent - own);
        });
        done_before += spent;
        work += spent - own;
        if (!f.met)
            throw Error(kExitData, "could not fit within --tolerance " + number_string(o.tolerance) +
                                       " (worst measured " + number_string(f.max_error, 6) + "); try a larger tolerance" +
                                       (fo.continuity != FitContinuity::g1 ? " or --continuity g1" : ""));
        curves[s.owner].parts.push_back(std::move(f));
    }
    line.reset();  // erased before anything is written
    std::size_t segments = 0;
    double worst = 0;
    for (const auto& c : curves)
        for (const auto& f : c.parts) segments += f.segments.size(), worst = std::max(worst, f.max_error);

    const bool c2 = fo.continuity == FitContinuity::c2;
    if (to == "pts") {
        Output out(o.output, true, o.input);
        write_fitted_pts(out, curves,
                         "splice fit --tolerance " + number_string(o.tolerance) + " --continuity " + o.continuity +
                             ": convert this file to get the fitted curve",
                         o.precision, c2);
        out.commit();
    } else {
        OutputFormat format = *parse_format(to);
        Output out(o.output, is_streamable(format), o.input);
        WriterOptions wo;
        wo.precision = o.precision;
        auto writer = make_writer(format, out, wo);
        const BasisSpec* basis = find_basis(c2 ? "bspline" : "bezier-spline");
        for (std::size_t i = 0; i < curves.size(); ++i) {
            const auto& c = curves[i];
            if (c.parts.empty()) continue;
            CurveInfo info;
            info.name = c.name;
            info.basis = basis;
            info.index = static_cast<long long>(i);
            info.params.closed = c.parts.front().closed;
            writer->begin_curve(info);
            double err = 0;
            long long count = 0;
            for (std::size_t k = 0; k < c.parts.size(); ++k) {
                if (k > 0) writer->next_subpath(c.parts[k].closed);
                for (const auto& s : c.parts[k].segments) writer->segment(s);
                err = std::max(err, c.parts[k].max_error);
                count += static_cast<long long>(c.parts[k].segments.size());
            }
            writer->accuracy(Accuracy{o.tolerance, err, count});
            writer->end_curve();
        }
        writer->finish();
        out.commit();
    }
    if (o.verbose)
        std::fprintf(stderr, "splice: fit: %zu segments, worst measured distance %s, tolerance %s, continuity %s\n",
                     segments, number_string(worst, 6).c_str(), number_string(o.tolerance).c_str(), o.continuity.c_str());
    return kExitOk;
}

}  // namespace

void setup_fit(CLI::App& app) {
    auto opts = std::make_shared<FitCmdOptions>();
    CLI::App* sub = app.add_subcommand(
        "fit",
        "Fit few cubic Béziers to points, or simplify an SVG path, within a measured tolerance:\n"
        "every input point within TOL of the curve and every point of the curve within TOL of the\n"
        "input polyline (Hausdorff distance <= TOL, certified piece by piece; -v reports the worst).\n"
        "SVG input: each subpath fitted, the distance held against the original path.\n\n"
        "Inputs: `x y` per line (# comments), a .pts file (each curve's points fitted on their own;\n"
        "its basis is not applied; `closed` curves give closed fits), SVG, or Bézier text.\n"
        "Joints are G1 (default), C1, or C2 (a cubic B-spline); a turn sharper than --corner\n"
        "degrees over a stretch about TOL long stays a corner.\n"
        "Output: svg, path, bezier, json (with tolerance and max_error) as in convert, or pts: a\n"
        ".pts file (bezier-spline, or bspline with knots for c2) that convert turns into the same curve.\n\n"
        "Examples:\n"
        "  splice fit samples.txt --tolerance 0.5 -o curve.svg\n"
        "  splice fit drawing.svg --tolerance 0.1 --to path -v\n"
        "  splice fit stroke.pts --tolerance 0.2 --continuity c2 --to pts -o smooth.pts\n"
        "  splice fit ring.txt --tolerance 0.01 --closed --to json");
    sub->add_option("input", opts->input, "input file, - for stdin (default)");
    add_output_option(sub, opts->output);
    sub->add_option("--tolerance", opts->tolerance, "the largest distance between the fit and the input (input units)")
        ->required()
        ->check(positive_number());
    sub->add_option("--continuity", opts->continuity, "joints: " + choice_list(kFitContinuities) + " (default g1)")
        ->check(one_of(choice_names(kFitContinuities)));
    sub->add_option("--corner", opts->corner, "turns sharper than this many degrees stay corners (default 60; 180: none)")
        ->check(number_between(0, 180));
    sub->add_flag("--closed", opts->closed, "the points form a loop (the seam is smooth)");
    std::vector<std::string> to = choice_names(kOutputFormats);
    to.emplace_back("pts");
    sub->add_option("--to", opts->to, "svg, path, bezier, json or pts (default: from -o's extension, else svg)")
        ->check(one_of(to));
    add_json_flag(sub, opts->json, kCurvesSchema, "the same as --to json");
    sub->add_flag("-v,--verbose", opts->verbose, "report segments and the worst measured distance on stderr");
    sub->add_flag("-q,--quiet", opts->quiet, "no progress line on a terminal for a long fit");
    add_precision_option(sub, opts->precision);
    add_include_path_option(sub, opts->include_path);
    sub->callback([opts] { g_status = naming_input(formats::display_name(opts->input), [&] { return run_fit(*opts); }); });
}

}  // namespace splice::cmd
