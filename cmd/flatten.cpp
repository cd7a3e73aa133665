// splice flatten: curves → polylines within a distance tolerance.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <splice/flatten.hpp>
#include <splice/quantize.hpp>
#include <splice/formats/number.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/analysis_writers.hpp>

#include "analysis_common.hpp"
#include "commands.hpp"
#include "output_options.hpp"
#include "output_names.hpp"
#include "tolerance_floor.hpp"
#include "validators.hpp"

namespace splice::cmd {
namespace {

using namespace splice::formats;

struct FlattenCmdOptions : Inputs {
    std::string input = "-";
    std::string output = "-";
    Output* held = nullptr;
    PtsOptions pts;
    double flatness = 0;  // curve ↔ polyline distance; --tolerance is the curve options' (curve → cubics)
    std::string method = "optimal";
    std::string to = "text";
    std::optional<double> epsilon;
    bool verbose = false;
    CurveOptions curve;
    int precision = 0;
};

// The grid the vertices are written on (precision 0): the coarsest decimal
// grid q = 10^-d whose rounding moves a vertex by at most 1% of TOL (both
// coordinates by q/2, grid_error(q), plus the rounding of the arithmetic, at
// most 2^-50 of the largest coordinate each), so that the numbers are short;
// the method aims at TOL minus that move (`reserve`) and the polyline written
// is still within TOL of the curve (each point of it moves by at most what its
// segment's ends move). None (reserve 0, the vertices' shortest round trip)
// when the grid would be finer than doubles resolve at that size.
constexpr double kVertexReserve = 0.01;

struct VertexGrid {
    double q = 0;        // the grid step; 0: none
    double scale = 0;    // 10^d when d > 0 (x = round(x·10^d) / 10^d), else 0 (x = round(x/q)·q)
    double reserve = 0;  // the largest move of a vertex
    double snap(double x) const { return scale > 0 ? std::round(x * scale) / scale : std::round(x / q) * q; }
};

VertexGrid vertex_grid(double tolerance, double size) {
    VertexGrid g;
    double slack = std::sqrt(2.0) * std::ldexp(size, -50);
    double room = kVertexReserve * tolerance - slack;
    if (!(room > 0.5 * kVertexReserve * tolerance) || !std::isfinite(size)) return g;
    int d = safe_decimals(room);
    double q = std::pow(10.0, -d);
    if (!(size / q < 0x1p50)) return g;
    g.q = q;
    g.scale = d > 0 ? std::pow(10.0, d) : 0;
    g.reserve = grid_error(q) + slack;
    return g;
}

struct Stats {
    std::size_t segments = 0;
    double bound = 0, worst = 0;
};

int run_flatten(const FlattenCmdOptions& o) {
    if (!(o.flatness > 0) || !std::isfinite(o.flatness)) usage_error("--flatness must be a positive number");
    if (o.epsilon && o.method != "flatness") usage_error("--epsilon applies to --method flatness only");
    if (o.epsilon && !(*o.epsilon >= 1e-12 && std::isfinite(*o.epsilon)))
        usage_error("--epsilon must be a number of at least 1e-12 (the ratio test cannot resolve less)");
    check_output_name(kFlattenOutputs, o.output, o.to);
    Document doc = load(o.input, o.curve, o.pts);
    double size = tolerance_scale(doc.bounds());
    check_tolerance_floor("--flatness", o.flatness, size);
    // --precision N writes N digits as asked (no grid, no reserve).
    VertexGrid grid = o.precision == 0 ? vertex_grid(o.flatness, size) : VertexGrid{};

    FlattenOptions fo;
    fo.method = *parse_flatten_method(o.method);
    fo.tolerance = o.flatness - grid.reserve;
    fo.epsilon = o.epsilon;
    bool report = o.to == "info";
    std::vector<PolylineCurve> curves;
    std::vector<Stats> stats;
    for (const auto& rec : doc.curves) {
        PolylineCurve pc;
        pc.name = rec.info.name;
        pc.y_up = rec.info.style.y_up.value_or(false);
        Stats st;
        for (const auto& sp : rec.subpaths) {
            auto chain = cubics_of(sp);
            if (chain.empty()) continue;
            auto poly = flatten(chain, fo);
            if (grid.q > 0)
                for (auto& v : poly) v.p = {grid.snap(v.p.x), grid.snap(v.p.y)};
            st.segments += poly.size() - 1;
            if (report || o.verbose) {
                st.bound += flatten_lower_bound(chain, o.flatness);
                st.worst = std::max(st.worst, measure_deviation(chain, poly));
            }
            std::vector<Vec2> pts;
            pts.reserve(poly.size());
            for (const auto& v : poly) pts.push_back(v.p);
            pc.polylines.push_back(std::move(pts));
            pc.closed.push_back(sp.closed);
        }
        curves.push_back(std::move(pc));
        stats.push_back(st);
    }
    ResultOutput result(o.held, o.output, o.input);
    Output& out = result.get();
    if (report) {
        for (std::size_t i = 0; i < curves.size(); ++i)
            out.write("curve " + std::to_string(i + 1) + (curves[i].name.empty() ? "" : " \"" + curves[i].name + "\"") +
                      ": " + std::to_string(stats[i].segments) + " segments (lower bound " + number_string(stats[i].bound, 6) +
                      "), worst measured deviation " + number_string(stats[i].worst, 6) + ", tolerance " + number_string(o.flatness, 6) +
                      ", method " + o.method + "\n");
    } else {
        write_polylines(out, curves, *parse_polyline_format(o.to), o.precision);
    }
    result.commit();
    if (o.verbose) {
        Stats total;
        for (const auto& s : stats) {
            total.segments += s.segments;
            total.bound += s.bound;
            total.worst = std::max(total.worst, s.worst);
        }
        std::fprintf(stderr, "splice: flatten: %zu segments (lower bound %s), worst measured deviation %s, tolerance %s, method %s\n",
                     total.segments, number_string(total.bound, 6).c_str(), number_string(total.worst, 6).c_str(), number_string(o.flatness, 6).c_str(),
                     o.method.c_str());
    }
    return kExitOk;
}

}  // namespace

void setup_flatten(CLI::App& app) {
    auto opts = std::make_shared<FlattenCmdOptions>();
    CLI::App* sub = app.add_subcommand(
        "flatten",
        "Flatten curves into polylines: every point of the curve within TOL of the polyline and\n"
        "every point of the polyline within TOL of the curve (Hausdorff distance <= TOL, --flatness TOL;\n"
        "--tolerance is, as in every command, that of the cubics the curves are converted to).\n\n"
        "Methods:\n"
        "  optimal    (default) chords of equal curvature density, checked exactly; close to the\n"
        "             lower bound n = integral of sqrt(kappa / (8 TOL)) ds (within a few %)\n"
        "  subdivide  de Casteljau halving until Willcocks' proven bound <= TOL\n"
        "  flatness   the notes' test: control polygon / chord < 1 + eps, eps chosen per piece so\n"
        "             that the distance is proven <= TOL (or fixed with --epsilon: no guarantee)\n"
        "Output: text (x y per vertex, blank line between polylines), svg, json; --to info prints\n"
        "the segment count, the lower bound and the worst measured deviation instead. Vertices are\n"
        "written on the coarsest decimal grid that moves them by at most 1% of TOL (3 decimals at\n"
        "--flatness 0.1), and every method aims at TOL minus that move: what is written is within TOL.\n\n"
        "Examples:\n"
        "  splice flatten examples/demo.pts --flatness 0.1\n"
        "  splice flatten curve.pts --flatness 0.05 --method subdivide --to svg -o curve-lines.svg\n"
        "  splice flatten curve.pts --flatness 0.01 --to info");
    add_inputs(sub, *opts, "input files, - for stdin (default)");
    add_output_option(sub, opts->output);
    sub->add_option("--flatness", opts->flatness, "maximum distance between curve and polyline (curve units)")
        ->required()
        ->check(positive_number());
    sub->add_option("--method", opts->method, choice_list(kFlattenMethods) + " (default optimal)")
        ->check(one_of(choice_names(kFlattenMethods)));
    std::vector<std::string> to = choice_names(kPolylineFormats);
    to.emplace_back("info");
    sub->add_option("--to", opts->to, choice_list(kPolylineFormats, ", ") + " or info (default text)")
        ->check(one_of(to));
    sub->add_option("--epsilon", opts->epsilon, "flatness only: the notes' fixed epsilon (scale-free, no distance guarantee)")
        ->check(positive_number());
    sub->add_flag("-v,--verbose", opts->verbose, "report count, lower bound and worst measured deviation on stderr");
    add_curve_options(sub, opts->curve);
    add_precision_option(sub, opts->precision, PrecisionDefault::flatten_grid);
    sub->callback(
        [opts] { g_status = run_each_input(*opts, opts->to == "json", run_flatten); });
}

}  // namespace splice::cmd
