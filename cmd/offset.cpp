// splice offset: parallel curves and stroke outlines within a measured tolerance.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <splice/analysis.hpp>
#include <splice/formats/document.hpp>
#include <splice/formats/number.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/verbose_report.hpp>
#include <splice/formats/writers.hpp>
#include <splice/offset.hpp>

#include "analysis_common.hpp"
#include "commands.hpp"
#include "output_options.hpp"
#include "output_names.hpp"
#include "progress.hpp"
#include "render_options.hpp"
#include "tolerance_floor.hpp"
#include "validators.hpp"

namespace splice::cmd {
namespace {

using namespace splice::formats;

struct OffsetCmdOptions {
    std::string input = "-";
    std::string output = "-";
    std::string to;
    double distance = 0;
    CurveOptions curve;
    bool keep_loops = false, outline = false, verbose = false, quiet = false;
    std::string join, cap, dash;
    std::optional<double> miter_limit;
    int precision = 0;
};

void check_options(const OffsetCmdOptions& o) {
    if (!o.curve.tolerance) usage_error("--tolerance is required: the largest distance allowed from the exact offset");
    if (!o.outline) {
        const char* stroke_only = !o.join.empty() ? "--join" : !o.cap.empty() ? "--cap" : o.miter_limit ? "--miter-limit" : nullptr;
        if (stroke_only) usage_error(std::string(stroke_only) + " applies to --outline only");
    }
    if (o.outline && o.keep_loops) usage_error("--keep-loops applies to the offset, not to --outline (the outline keeps them)");
    if (o.outline && !(o.distance != 0)) usage_error("--outline needs a non-zero --distance (the stroke is 2·|D| wide)");
}

// Progress over a whole run, in source cubics: a chain of L cubics reporting
// `done` of `total` of its own units counts L·done/total.
struct RunProgress {
    ProgressLine& line;
    std::size_t base = 0, total = 0;
    ProgressFn for_chain(std::size_t cubics) {
        return [this, cubics](std::size_t done, std::size_t of) {
            line.update(base + (of > 0 ? cubics * std::min(done, of) / of : 0), total);
        };
    }
    void advance(std::size_t cubics) {
        base += cubics;
        line.update(base, total);
    }
};

// The offset (or outline) of every subpath of one curve.
CurveRecord offset_record(const CurveRecord& in, const OffsetCmdOptions& o, const StrokeOptions& so,
                          const std::vector<double>& dash, RunProgress& progress) {
    CurveRecord out;
    out.info = in.info;
    if (o.outline) {
        out.info.style = CurveStyle{};
        out.info.style.fill = Paint{false, Color{0, 0, 0, 1}};
        out.info.style.stroke = Paint{true, {}};
    }
    Accuracy acc;
    acc.tolerance = *o.curve.tolerance;
    auto emit = [&](const OffsetResult& r) {
        acc.max_error = std::max(acc.max_error, r.max_error);
        for (const auto& p : r.paths) {
            Subpath sp;
            sp.closed = p.closed;
            for (const auto& c : p.segments) sp.segments.push_back({c, c == CubicBezier::line(c.p0, c.p3)});  // L in path data
            acc.fitted += static_cast<long long>(p.segments.size());
            out.subpaths.push_back(std::move(sp));
        }
    };
    OffsetOptions oo{o.distance, *o.curve.tolerance, o.keep_loops};
    for (const auto& sp : in.subpaths) {
        auto chain = cubics_of(sp);
        if (o.outline) {
            emit(stroke_outline(chain, sp.closed, so, progress.for_chain(chain.size())));
        } else if (dash.empty()) {
            emit(offset_chain(chain, sp.closed, oo, progress.for_chain(chain.size())));
        } else {
            const auto pieces = dash_chain(chain, sp.closed, dash);
            const std::size_t base = progress.base;
            for (std::size_t i = 0; i < pieces.size(); ++i) {
                emit(offset_chain(pieces[i], false, oo));
                progress.base = base + chain.size() * (i + 1) / pieces.size();
                progress.line.update(progress.base, progress.total);
            }
            progress.base = base;
        }
        progress.advance(chain.size());
    }
    out.accuracy = acc;
    return out;
}

// The most dashes --dash may cut (each becomes its own outline or offset).
constexpr double kMaxDashes = 1e6;

// A pattern much finer than the path (--dash 1e-9 over a long curve) would
// cut more dashes than any output holds: refused before any is cut.
std::string dash_text(const std::vector<double>& dash) {
    std::string t;
    for (double v : dash) t += (t.empty() ? "" : ",") + number_string(v, 6);
    return t;
}

void check_dash_count(const Document& in, const std::vector<double>& dash) {
    if (dash.empty()) return;
    // An odd pattern repeats twice (on and off swap): its period is twice its sum.
    const bool odd = dash.size() % 2 == 1;
    const double per_period = odd ? static_cast<double>(dash.size()) : static_cast<double>(dash.size()) / 2;
    double period = 0, length = 0;
    for (double v : dash) period += v;
    if (odd) period *= 2;
    if (!(period > 0)) return;
    for (const auto& rec : in.curves)
        for (const auto& sp : rec.subpaths)
            for (const auto& c : cubics_of(sp)) length += arc_length(c);
    const double dashes = length / period * per_period;
    if (!(dashes > kMaxDashes)) return;
    const double least = length * per_period / kMaxDashes * (odd ? 0.5 : 1) * 1.01;  // the pattern's sum
    usage_error("--dash " + dash_text(dash) + " over the path's length " + number_string(length, 6) + " cuts about " +
                number_string(dashes, 2) + " dashes, more than " + std::to_string(static_cast<long long>(kMaxDashes)) +
                ": a pattern summing to at least " + number_string(least, 2) + " works");
}

int run_offset(const OffsetCmdOptions& o) {
    check_options(o);
    std::vector<double> dash = o.dash.empty() ? std::vector<double>{} : parse_dash(o.dash, "--dash");
    OutputFormat format = *parse_format(choose_output_format(kOffsetOutputs, o.to, o.output, "svg"));
    PtsOptions pts;
    pts.output = o.output;  // an include may not name it
    Document in = load(o.input, o.curve, pts);
    // As flatten and fit: a tolerance double precision cannot resolve is refused.
    check_tolerance_floor("--tolerance", *o.curve.tolerance, tolerance_scale(in.bounds(), o.distance),
                          "the coordinates and distance");
    check_dash_count(in, dash);
    StrokeOptions so;
    so.half_width = std::fabs(o.distance);
    so.tolerance = *o.curve.tolerance;
    if (!o.join.empty()) so.join = *parse_choice(kJoins, o.join);
    if (!o.cap.empty()) so.cap = *parse_choice(kCaps, o.cap);
    so.miter_limit = o.miter_limit.value_or(4);
    so.dash = dash;
    // A long run shows a progress line on a terminal (none with --quiet), counting source cubics.
    std::size_t cubics = 0;
    for (const auto& rec : in.curves)
        for (const auto& sp : rec.subpaths) cubics += sp.segments.size();
    std::optional<ProgressLine> line;
    line.emplace(cubics, o.quiet);
    RunProgress progress{*line, 0, cubics};
    Document doc;
    for (const auto& rec : in.curves) {
        doc.curves.push_back(offset_record(rec, o, so, dash, progress));
        for (const auto& sp : doc.curves.back().subpaths)
            for (const auto& s : sp.segments)
                if (!is_finite(s.c.p0) || !is_finite(s.c.p1) || !is_finite(s.c.p2) || !is_finite(s.c.p3))
                    throw Error(kExitData, curve_label(rec, doc.curves.size() - 1) +
                                               ": the offset leaves the double range (coordinates near 1.8e308)");
    }
    line.reset();  // erased before anything is written
    Output out(o.output, is_streamable(format), o.input);
    WriterOptions wo;
    wo.precision = o.precision;
    auto writer = make_writer(format, out, wo);
    ReportingHandler report(*writer, stderr);
    replay(doc, o.verbose ? static_cast<CurveHandler&>(report) : *writer);
    writer->finish();
    out.commit();
    return kExitOk;
}

}  // namespace

void setup_offset(CLI::App& app) {
    auto opts = std::make_shared<OffsetCmdOptions>();
    CLI::App* sub = app.add_subcommand(
        "offset",
        "Offset curves: the parallel curve at signed distance D along the normal (-dy, dx) of the\n"
        "direction of travel (left of travel when y is up, right on a y-down screen), as few cubics\n"
        "as possible, each within TOL of the exact offset Q(u) + D·N(u) (measured at 33 points each\n"
        "way per cubic and 8 more equally spaced in tangent angle; -v and --to json report it).\n"
        "Where the curvature radius equals |D| the offset has a cusp (it is split there); where it is\n"
        "smaller the offset makes a loop, removed unless --keep-loops: the part between two crossings\n"
        "of the offset with itself that runs backwards. Corners are joined by the arc of radius |D|.\n\n"
        "--outline writes instead the closed outline of the stroke of width 2|D| as SVG paints it\n"
        "(join miter, cap butt, miter limit 4 unless given; --dash first), to fill with the nonzero\n"
        "rule: open subpaths give one loop, closed ones two. With --to svg it is drawn filled.\n"
        "--tolerance (required) is also the one of converting the input to cubics (.pts bases that\n"
        "are approximated, SVG arcs): the offset is of those cubics.\n"
        "Inputs: .pts, SVG, Bézier text; outputs as convert: svg, path, bezier, json.\n\n"
        "Examples:\n"
        "  splice offset examples/demo.pts --distance 2 --tolerance 0.01 -o demo-offset.svg\n"
        "  splice offset curve.bezier --distance -5 --tolerance 1e-3 --to bezier -v\n"
        "  splice offset path.svg --distance 4 --tolerance 0.01 --outline --join round --cap round\n"
        "  splice offset curve.pts --distance 3 --tolerance 0.01 --outline --dash 10,5 --to path");
    sub->add_option("input", opts->input, "input file (.pts, .svg, Bézier text), - for stdin (default)");
    add_output_option(sub, opts->output);
    sub->add_option("--to", opts->to, "output format (default: from the output's extension, else svg)")
        ->check(one_of(choice_names(kOutputFormats)));
    sub->add_option("--distance", opts->distance, "signed offset distance D (> 0: left of travel, y up)")
        ->required()
        ->check(finite_number());
    add_curve_options(sub, opts->curve);
    sub->add_flag("--keep-loops", opts->keep_loops, "keep the loops where the curvature radius is below |D|");
    sub->add_flag("--outline", opts->outline, "the outline of the stroke of width 2|D| instead of the offset");
    sub->add_option("--join", opts->join, "outline corners: " + choice_list(kJoins) + " (default miter)")
        ->check(one_of(choice_names(kJoins)));
    sub->add_option("--miter-limit", opts->miter_limit, "miter length / stroke width above which a miter is bevelled (default 4)")
        ->check(detail::real([](double x) { return x >= 1; }, "a number ≥ 1", "NUMBER ≥ 1"));
    sub->add_option("--cap", opts->cap, "outline open ends: " + choice_list(kCaps) + " (default butt)")
        ->check(one_of(choice_names(kCaps)));
    sub->add_option("--dash", opts->dash, "dash pattern applied first, lengths in input units, e.g. 6,3 (as render)");
    sub->add_flag("-q,--quiet", opts->quiet, "no progress line on a terminal for a long offset");
    sub->add_flag("-v,--verbose", opts->verbose, "print one line per curve to stderr: segments, tolerance, measured worst error");
    add_precision_option(sub, opts->precision);
    sub->callback(
        [opts] { g_status = naming_input(formats::display_name(opts->input), [&] { return run_offset(*opts); }); });
}

}  // namespace splice::cmd
