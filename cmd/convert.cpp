// splice convert: control points → cubic Bézier segments → svg | path | bezier | json.
#include <memory>
#include <optional>
#include <string>

#include <splice/basis.hpp>
#include <splice/formats/errors.hpp>
#include <splice/formats/input.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/pts_reader.hpp>
#include <splice/formats/svg_reader.hpp>
#include <splice/formats/writers.hpp>

#include "commands.hpp"

namespace splice::cmd {
namespace {

using namespace splice::formats;

struct ConvertOptions {
    std::size_t max_input_size = LineReader::kDefaultMaxInput;
    std::string input = "-";
    std::string output = "-";
    std::string to;
    std::string basis;
    std::optional<double> tension;
    bool closed = false;
    bool open = false;
    std::string ends;
    int precision = 0;
    std::optional<double> margin;
    bool strict = false;
    bool keep_transforms = false;
    double tolerance = 0;
};

OutputFormat choose_format(const ConvertOptions& o) {
    if (!o.to.empty()) return *parse_format(o.to);
    if (o.output != "-")
        if (auto f = format_for_path(o.output)) return *f;
    return OutputFormat::svg;
}

int run_convert(const ConvertOptions& o) {
    Overrides ov;
    if (!o.basis.empty()) ov.basis = o.basis;
    ov.tension = o.tension;
    if (o.closed) ov.closed = true;
    if (o.open) ov.closed = false;
    if (o.ends == "interpolate") ov.ends = Ends::interpolate;
    else if (o.ends == "free") ov.ends = Ends::free;

    OutputFormat format = choose_format(o);
    LineReader in(o.input);
    if (is_svg_input(o.input, in)) {
        SvgOptions so;
        so.strict = o.strict;
        so.keep_transforms = o.keep_transforms;
        so.tolerance = o.tolerance;
        so.precision = o.precision;
        so.overrides = ov;
        so.max_input_size = o.max_input_size;
        if (format == OutputFormat::svg) {
            // The document itself, structure kept, streamed.
            Output out(o.output, true, o.input);
            convert_svg(in, so, out);
            out.commit();
            return kExitOk;
        }
        Output out(o.output, is_streamable(format), o.input);
        WriterOptions wo;
        wo.precision = o.precision;
        wo.margin = o.margin;
        auto writer = make_writer(format, out, wo);
        read_svg(in, so, *writer);
        writer->finish();
        out.commit();
        return kExitOk;
    }
    Output out(o.output, is_streamable(format), o.input);
    WriterOptions wo;
    wo.precision = o.precision;
    wo.margin = o.margin;
    auto writer = make_writer(format, out, wo);
    read_pts(in, ov, *writer);
    writer->finish();
    out.commit();
    return kExitOk;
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
        "  splice convert drawing.svg -o flat.svg          # shapes → M/L/C/Z paths\n"
        "  splice convert --basis catmull-rom --to path sketch.svg");
    sub->add_option("input", opts->input, "control-point file (.pts) or SVG document, - for stdin (default)");
    sub->add_option("-o,--output", opts->output, "output file, - for stdout (default); written atomically");
    sub->add_option("--to", opts->to, "output format (default: from the output's extension, else svg)")
        ->check(CLI::IsMember({"svg", "path", "bezier", "json"}));
    std::vector<std::string> names;
    for (const auto& b : bases()) names.emplace_back(b.name);
    sub->add_option("--basis", opts->basis, "spline basis for every curve (overrides the file)")
        ->check(CLI::IsMember(names, CLI::ignore_case));
    sub->add_option("--tension", opts->tension, "Catmull-Rom tension τ (default 0.5)");
    auto* closed = sub->add_flag("--closed", opts->closed, "make every curve a closed loop");
    sub->add_flag("--open", opts->open, "make every curve open (overrides `closed` in the file)")->excludes(closed);
    sub->add_option("--ends", opts->ends, "end handling: interpolate (default) or free")
        ->check(CLI::IsMember({"interpolate", "free"}));
    sub->add_option("--precision", opts->precision,
                    "significant digits (1-17); default: shortest form that reads back exactly")
        ->check(CLI::Range(1, 17));
    sub->add_option("--margin", opts->margin, "SVG margin around the curves in input units (default 5 % of the larger side)")
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--max-input-size", opts->max_input_size,
                    "refuse SVG input larger than this many bytes (default 67108864, 64 MiB)")
        ->check(CLI::PositiveNumber);
    sub->add_flag("--strict", opts->strict,
                  "SVG input: treat recoverable problems (bad path data, negative radii, ...) as errors (exit 65)");
    sub->add_flag("--keep-transforms", opts->keep_transforms,
                  "SVG output from SVG input: keep transform attributes instead of applying them to coordinates");
    sub->add_option("--tolerance", opts->tolerance,
                    "SVG input: maximum distance of an arc's cubics from the true arc, in output units\n"
                    "(default 0: pieces of at most 90 degrees, error 2.7e-4 x radius)")
        ->check(CLI::NonNegativeNumber);
    sub->callback([opts] { g_status = run_convert(*opts); });
}

}  // namespace splice::cmd
