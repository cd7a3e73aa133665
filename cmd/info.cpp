// splice info: per curve, what the analysis says (bounds, length, joints, curvature, θ(t) fitness).
#include <memory>
#include <string>
#include <vector>

#include <splice/analysis.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/analysis_writers.hpp>

#include "analysis_common.hpp"
#include "commands.hpp"
#include "output_options.hpp"
#include "output_names.hpp"
#include "validators.hpp"

namespace splice::cmd {
namespace {

using namespace splice::formats;

struct InfoOptions : Inputs {
    std::string input = "-";
    std::string output = "-";
    Output* held = nullptr;
    PtsOptions pts;
    bool json = false;
    CurveOptions curve;
    int precision = 0;
};

CurveSummary summarise(const CurveRecord& rec, const ContinuityTolerance& tol) {
    CurveSummary s;
    s.name = rec.info.name;
    s.basis = rec.info.basis ? std::string(rec.info.basis->name) : "";
    s.points = rec.points.size();
    s.subpaths = rec.subpaths.size();
    s.closed = !rec.subpaths.empty();
    std::size_t offset = 0;
    for (const auto& sp : rec.subpaths) {
        s.closed = s.closed && sp.closed;
        const std::vector<CubicBezier> cubics = cubics_of(sp);
        for (const auto& j : classify_joints(cubics, sp.closed, tol))
            s.joints.push_back({offset + j.index, offset + j.next, j.joint});
        offset += cubics.size();
    }
    auto chain = cubics_of(rec);
    s.segments = chain.size();
    s.tight = tight_bounds(std::span<const CubicBezier>(chain));
    s.control = control_bounds(std::span<const CubicBezier>(chain));
    s.length = ArcLengthTable(chain).total();
    s.max_kappa = max_curvature(chain);
    s.max_kappa_t = parameter_of(chain.size(), s.max_kappa.pos);
    s.function = check_function_of_x(chain);
    return s;
}

int run_info(const InfoOptions& o) {
    check_output_name(kInfoOutputs, o.output, o.json ? "json" : "text");
    Document doc = load(o.input, o.curve, o.pts, ControlPoints::keep);
    ContinuityTolerance tol;
    std::vector<CurveSummary> curves;
    for (const auto& c : doc.curves) curves.push_back(summarise(c, tol));
    ResultOutput result(o.held, o.output, o.input);
    write_info(result.get(), curves, tol, o.json, o.precision);
    result.commit();
    return kExitOk;
}

}  // namespace

void setup_info(CLI::App& app) {
    auto opts = std::make_shared<InfoOptions>();
    CLI::App* sub = app.add_subcommand(
        "info",
        "Describe each curve: basis, points, segments, tight and control-point bounding boxes,\n"
        "arc length, every joint's continuity, maximum curvature, whether it is a function of x\n"
        "(usable as an animation curve theta(t)) and whether it is closed.\n\n"
        "Joint classes: C2, C1 (derivatives agree), G1/G2 where C fails but the tangent direction\n"
        "(G1) and the curvature (G2) agree; C0 a corner; the tolerances used are printed.\n"
        "Input: .pts, SVG, or the Bézier text of `convert --to bezier`.\n\n"
        "Examples:\n"
        "  splice info examples/demo.pts\n"
        "  splice info --json curve.bezier | jq '.curves[0].arc_length'\n"
        "  splice info --json *.pts > all.jsonl             # many inputs: one JSON document per line");
    add_inputs(sub, *opts, "input files, - for stdin (default)");
    add_output_option(sub, opts->output);
    add_json_flag(sub, opts->json, kInfoSchema);
    add_curve_options(sub, opts->curve);
    add_precision_option(sub, opts->precision, PrecisionDefault::eight_in_text);
    sub->callback([opts] { g_status = run_each_input(*opts, opts->json, run_info); });
}

}  // namespace splice::cmd
