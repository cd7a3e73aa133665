// splice convert: control points → cubic Bézier segments → svg | path | bezier | json.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <splice/analysis.hpp>
#include <splice/basis.hpp>
#include <splice/formats/animation_writers.hpp>
#include <splice/formats/document.hpp>
#include <splice/formats/errors.hpp>
#include <splice/formats/input.hpp>
#include <splice/formats/number.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/pts_reader.hpp>
#include <splice/formats/verbose_report.hpp>
#include <splice/formats/shapes.hpp>
#include <splice/formats/svg_reader.hpp>
#include <splice/formats/writers.hpp>

#include "analysis_common.hpp"
#include "batch.hpp"
#include "commands.hpp"
#include "output_options.hpp"
#include "curve_options.hpp"
#include "output_names.hpp"
#include "render_options.hpp"
#include "validators.hpp"

namespace splice::cmd {
namespace {

using namespace splice::formats;

struct ConvertOptions {
    std::size_t max_input_size = LineReader::kDefaultMaxInput;
    std::vector<std::string> inputs{"-"};
    std::string output = "-";
    BatchOptions batch;
    std::string to;
    CurveOptions curve;
    int precision = 0;
    std::optional<double> margin;
    bool verbose = false;
    std::vector<double> circle, ellipse, arc;
    bool strict = false;
    bool keep_transforms = false;
    AnimationOptions animation;
    std::optional<std::string> unit;
    std::optional<bool> y_up;  // set only when --y-up is given (true, or --y-up=false)
    std::vector<double> frame;  // --frame X0,Y0,X1,Y1
    std::optional<std::string> max_error;  // a length (parse_length): bare = input units; unset: exact
};

// -v with --max-error: the worst measured distance of the paths written.
void say_minify(const MinifyReport& r, const std::string& tol) {
    if (r.paths == 0) {
        std::fprintf(stderr, "max-error %s: no paths written\n", tol.c_str());
        return;
    }
    std::string measured = r.hausdorff >= 0 ? number_string(r.hausdorff, 3) + " (Hausdorff), " : "";
    std::fprintf(stderr, "max-error %s: %lld paths, worst measured distance %sproved bound %s at (%s, %s) in %s%s\n",
                 tol.c_str(), r.paths, measured.c_str(), number_string(r.distance, 3).c_str(), number_string(r.where.x, 6).c_str(),
                 number_string(r.where.y, 6).c_str(), r.path.empty() ? "an unnamed curve" : r.path.c_str(),
                 r.exact ? (", " + std::to_string(r.exact) + " written exactly (no grid within the tolerance)").c_str() : "");
}

// A --margin that is finite but makes the SVG frame overflow (--margin 1e308)
// is refused (65) before the header would say width="inf".
void check_margin(const Rect& b, double m) {
    bool fits = std::isfinite(b.min.x - m) && std::isfinite(b.min.y - m) && std::isfinite(b.width() + 2 * m) &&
                std::isfinite(b.height() + 2 * m);
    bool curves_fit = std::isfinite(b.width()) && std::isfinite(b.height());
    if (!fits && curves_fit)
        throw Error(kExitData, "--margin " + number_string(m) +
                                   ": the SVG frame would be larger than the largest double (1.8e308); "
                                   "choose a smaller margin");
}

// θ(t) for the web: every curve must be a function of time (x), as for
// `sample --function`.
void convert_animation(const ConvertOptions& o, const std::string& input, AnimationFormat format, Output& out,
                       const PtsOptions& pts) {
    Document doc = load(input, o.curve, pts);
    std::vector<AnimatedCurve> curves;
    for (std::size_t i = 0; i < doc.curves.size(); ++i) {
        AnimatedCurve a{doc.curves[i].info.name, cubics_of(doc.curves[i])};
        if (a.chain.empty()) continue;
        FunctionCheck f = check_function_of_x(a.chain);
        if (!f.is_function)
            throw Error(kExitData, display_name(input) + ": " + curve_label(doc.curves[i], i) +
                                       " is not a function of x (an animation needs x, the time, to move one way): " +
                                       f.reason +
                                       (f.reason.find("turns back") != std::string::npos ? " at u " + number_string(f.u, 6)
                                                                                          : ""));
        curves.push_back(std::move(a));
    }
    if (curves.empty()) throw Error(kExitData, display_name(input) + ": no curve to animate");
    AnimationOptions ao = o.animation;
    ao.source = display_name(input);
    ao.tolerance = o.curve.tolerance.value_or(0);
    ao.unit = o.unit.value_or(ao.property == "rotate" ? "deg" : "");
    std::vector<AnimationReport> reports = write_animation(out, format, curves, ao);
    if (o.verbose)
        for (const AnimationReport& r : reports) {
            std::string line = "splice: " + display_name(input) + ": " + r.name + ": " + std::to_string(r.pieces) +
                               (r.easing == "linear" ? " linear() pieces" : " cubic pieces") + " (" + r.easing + ")";
            if (r.exact) line += ", exact";
            else
                line += ", tolerance " + number_string(r.tolerance, 6) + ", measured worst " +
                        number_string(r.max_error, 3) + " at t " + number_string(r.at_t, 6);
            std::fprintf(stderr, "%s\n", line.c_str());
        }
}

// Converts `input` into `given` (a batch's held result) or, when that is
// null, into `own`, opened here as o.output once the input is open and its
// kind known. The caller commits.
void convert_into(const ConvertOptions& o, const std::string& input, Output* given, std::optional<Output>& own,
                  const PtsOptions& pts) {
    auto open = [&](bool streamable) -> Output& {
        if (given) return *given;
        own.emplace(o.output, streamable, input);
        return *own;
    };
    Overrides ov = o.curve.overrides();

    std::optional<Shape> shape;
    std::string shape_option;
    if (!o.circle.empty()) shape = Shape{Shape::circle, o.circle}, shape_option = "--circle";
    if (!o.ellipse.empty()) shape = Shape{Shape::ellipse, o.ellipse}, shape_option = "--ellipse";
    if (!o.arc.empty()) shape = Shape{Shape::arc, o.arc}, shape_option = "--arc";
    // (run_convert refused an input file beside a generated shape.)

    std::string chosen = choose_output_format(kConvertOutputs, o.to, o.output, "svg");
    if (auto animation = parse_choice(kAnimationFormats, chosen)) {
        if (shape) throw Error(kExitUsage, "--to " + chosen + " animates a curve of time: " + shape_option +
                                               " draws a shape, not θ(t)");
        convert_animation(o, input, *animation, open(true), pts);
        return;
    }
    OutputFormat format = *parse_format(chosen);
    std::optional<LineReader> in;
    InputKind kind = InputKind::pts;
    if (!shape) in.emplace(input), kind = sniff_input(input, *in);
    SvgOptions so;
    so.strict = o.strict;
    so.keep_transforms = o.keep_transforms;
    so.tolerance = o.curve.tolerance.value_or(0);
    so.precision = o.precision;
    so.overrides = ov;
    so.max_input_size = o.max_input_size;
    if (o.max_error && format != OutputFormat::svg && format != OutputFormat::path)
        throw Error(kExitUsage, "--max-error applies to svg and path output, not --to " + std::string(choice_name(kOutputFormats, format)));
    // (the option's check accepted it: a positive finite length)
    const Length tol = o.max_error ? *parse_length(*o.max_error) : Length{};
    if (tol.on_output() && !(format == OutputFormat::svg && kind != InputKind::svg))
        throw Error(kExitUsage, "--max-error " + *o.max_error +
                                    ": a length in px, pt, mm, cm or in is one at the picture's size, which only SVG "
                                    "output from curves (not path data, not SVG input) has; give it in input units");
    MinifyReport minified;
    so.max_error = tol.on_output() ? 0 : tol.value;
    // --max-error is a distance from the input's true curves: SVG arcs are
    // read within a quarter of it (not the 2.7e-4 × radius of 90° pieces,
    // which can exceed it), unless --tolerance says how.
    const double arc_share = 0.25;
    const bool arcs_share_tol = kind == InputKind::svg && so.max_error > 0 && !o.curve.tolerance;
    if (arcs_share_tol) so.tolerance = arc_share * so.max_error;
    so.minify_report = &minified;
    so.measure_max_error = o.verbose;
    if (kind == InputKind::svg && format == OutputFormat::svg) {
        // The document itself, structure kept, streamed.
        convert_svg(*in, so, open(true));
        if (o.verbose && o.max_error) say_minify(minified, *o.max_error);
        return;
    }
    Output& out = open(is_streamable(format));
    WriterOptions wo;
    wo.precision = o.precision;
    wo.margin = o.margin;
    wo.y_up = o.y_up;
    if (!o.frame.empty()) wo.frame = frame_option(o.frame);
    if (tol.on_output()) wo.max_error_length = tol;
    // (a writer has the arcs' pieces as curves: the rest of TOL is theirs)
    else wo.max_error = arcs_share_tol ? (1 - arc_share) * tol.value : tol.value;
    wo.measure_max_error = o.verbose;
    auto writer = make_writer(format, out, wo);
    auto report_minify = [&] {
        if (o.verbose && writer->minify_report()) say_minify(*writer->minify_report(), *o.max_error);
    };
    if (kind == InputKind::svg) {
        read_svg(*in, so, *writer);
        writer->finish();
        report_minify();
        return;
    }
    ReportingHandler report(*writer, stderr);
    CurveHandler& inner = o.verbose ? static_cast<CurveHandler&>(report) : *writer;
    BoundsHandler bounds(&inner);
    CurveHandler& handler = o.margin && format == OutputFormat::svg ? bounds : inner;
    if (shape) write_shape(*shape, shape_option, handler);
    else read_curves(*in, kind, so, handler, o.curve.reader_options(pts));
    if (o.margin && format == OutputFormat::svg) check_margin(bounds.bounds(), *o.margin);
    writer->finish();
    report_minify();
}

// Each input converted into its output; many inputs as batch.hpp says
// (-o DIR/: DIR/NAME.svg, or NAME.FORMAT with --to).
int run_convert(const ConvertOptions& o) {
    const char* shape = !o.circle.empty() ? "--circle" : !o.ellipse.empty() ? "--ellipse" : !o.arc.empty() ? "--arc" : nullptr;
    if (shape && (o.inputs.size() != 1 || o.inputs[0] != "-"))
        throw Error(kExitUsage, std::string(shape) + " generates the curve: give no input file");
    BatchPlan plan;
    plan.folder_extension = o.to.empty() ? "svg" : o.to;  // the format names are their extensions
    plan.json_lines = chosen_output_format(kConvertOutputs, o.to, o.output, "svg") == "json";
    plan.several = [&]() -> Joiner {
        if (o.output != "-")
            throw Error(kExitUsage, "several inputs need -o DIR/ (one output each) or standard output, not -o " + o.output);
        return {};
    };
    return run_inputs(o.inputs, o.output, o.batch, plan, [&](const BatchItem& item) {
        ConvertOptions one = o;
        one.output = item.output;
        std::optional<Output> own;
        convert_into(one, item.input, item.held, own, item.pts);
        if (own) own->commit();
    });
}

}  // namespace

void setup_convert(CLI::App& app) {
    auto opts = std::make_shared<ConvertOptions>();
    CLI::App* sub = app.add_subcommand(
        "convert",
        "Convert control points to cubic Bézier segments.\n\n"
        "Reads a .pts control-point file or an SVG document (by the .svg extension, or input whose\n"
        "first non-blank character is '<'; stdin too) and writes SVG, path data, Bézier text or JSON.\n"
        "SVG in, SVG out keeps the document (groups, ids, styles) and rewrites every shape as a\n"
        "<path> of absolute M/L/C/Z with transforms applied; --to path|bezier|json writes the\n"
        "geometry only. --basis on SVG input turns polyline/polygon points into that spline.\n"
        "Bases: " + basis_names() + ".\n\n"
        "A .pts file has one point per line (x y, spaces or a comma) and directives before the\n"
        "points; `curve NAME` starts another curve; `#` starts a comment:\n"
        "  basis catmull-rom\n"
        "  tension 0.5\n"
        "  0 0\n"
        "  10 20\n"
        "  30 10\n\n"
        "Examples:\n"
        "  splice convert examples/demo.pts -o demo.svg\n"
        "  splice convert --basis bspline --closed --to path loop.pts\n"
        "  splice convert --to bezier --precision 6 - < curve.pts > curve.bezier\n"
        "  splice convert --tolerance 1e-4 --verbose --to json nurbs.pts\n"
        "  splice convert --circle 0,0,10 -o circle.svg\n"
        "  splice convert --max-error 0.01 -v figure.pts -o small.svg   # fewest bytes within 0.01\n"
        "  splice convert drawing.svg -o flat.svg          # shapes → M/L/C/Z paths\n"
        "  splice convert --basis catmull-rom --to path sketch.svg\n"
        "  splice convert *.pts -o svg/ -j 4                 # a batch: svg/NAME.svg each");
    sub->add_option("input", opts->inputs, "control-point files (.pts) or SVG documents, - for stdin (default)");
    add_output_option(sub, opts->output, true);
    std::vector<std::string> tos = choice_names(kOutputFormats);
    for (const auto& a : choice_names(kAnimationFormats)) tos.push_back(a);
    sub->add_option("--to", opts->to,
                    "output format: svg, path, bezier, json; css, smil, waapi for an animation curve θ(t) "
                    "(default: from the output's extension, else svg)")
        ->check(one_of(tos));
    sub->add_option("--property", opts->animation.property,
                    "css/smil/waapi: the property the animation drives (default rotate: θ in degrees)");
    sub->add_option("--unit", opts->unit, "css/smil/waapi: appended to each value (default deg for rotate, else none)");
    sub->add_option("--duration", opts->animation.duration,
                    "css/smil/waapi: seconds the animation lasts (default: the curve's span of t, in seconds)")
        ->check(positive_number());
    add_curve_options(sub, opts->curve);
    sub->add_flag("-v,--verbose", opts->verbose,
                  "print one line per curve to stderr: segments, tolerance and the measured worst error");
    auto* circle = sub->add_option("--circle", opts->circle,
                                   "generate a circle instead of reading input: cx,cy,r (4 cubics, radial error "
                                   "0.027 % of r)")
                       ->delimiter(',')
                       ->expected(3)
                       ->check(finite_number());
    auto* ellipse = sub->add_option("--ellipse", opts->ellipse, "generate an axis-aligned ellipse: cx,cy,rx,ry")
                        ->delimiter(',')
                        ->expected(4)
                        ->check(finite_number())
                        ->excludes(circle);
    sub->add_option("--arc", opts->arc,
                    "generate a circular arc: cx,cy,r,start,end in degrees (pieces of at most 90°)")
        ->delimiter(',')
        ->expected(5)
        ->check(finite_number())
        ->excludes(circle)
        ->excludes(ellipse);
    add_precision_option(sub, opts->precision);
    sub->add_option("--max-error", opts->max_error,
                    "svg and path output: the fewest bytes with every path within this Hausdorff distance of the "
                    "exact curves, proved on the text written (-v also measures it); input units, or px, pt, mm, "
                    "cm, in at the picture's size (0.1px)")
        ->check(positive_length(LengthUnit::input));
    sub->add_option("--margin", opts->margin, "SVG margin around the curves in input units (default 5 % of the larger side)")
        ->check(non_negative_number());
    add_y_up_flag(sub, opts->y_up,
                  "SVG: y grows upwards, as render --y-up (over the file's `y-up`; --y-up=false: down)");
    add_frame_option(sub, opts->frame);
    sub->add_option("--max-input-size", opts->max_input_size,
                    "refuse SVG input larger than this many bytes (default 67108864, 64 MiB)")
        ->check(positive_whole_number<std::size_t>());
    sub->add_flag("--strict", opts->strict,
                  "SVG input: treat recoverable problems (bad path data, negative radii, ...) as errors (exit 65)");
    sub->add_flag("--keep-transforms", opts->keep_transforms,
                  "SVG output from SVG input: keep transform attributes instead of applying them to coordinates");
    add_batch_options(sub, opts->batch);
    sub->callback([opts] { g_status = run_convert(*opts); });
}

}  // namespace splice::cmd
