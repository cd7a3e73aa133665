// splice distance: the Hausdorff distance between two sets of curves (geometric golden checks).
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <splice/distance.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/analysis_writers.hpp>

#include "analysis_common.hpp"
#include "commands.hpp"
#include "output_options.hpp"
#include "validators.hpp"

namespace splice::cmd {
namespace {

using namespace splice::formats;

// SVG arcs are read within this × their larger radius (16 pieces a quarter).
constexpr double kArcRelative = 1e-9;

struct DistanceOptions {
    std::string a, b;
    std::optional<double> max_distance;
    CurveOptions curve;
    bool json = false;
    int precision = 0;
};

int run_distance(const DistanceOptions& o) {
    if (o.max_distance && (!(*o.max_distance >= 0) || !std::isfinite(*o.max_distance)))
        usage_error("--max-distance must be a non-negative number");
    if (o.a == "-" && o.b == "-") usage_error("only one of A and B can be standard input");
    // --tolerance was the pass limit before it became the curve options' one:
    // an old `distance A B --tolerance D` would now pass silently. Alone it is
    // refused; with --max-distance its meaning is clear.
    if (o.curve.tolerance && !o.max_distance)
        usage_error("--tolerance is the curve → cubic approximation tolerance; the limit for exit status 1 is "
                    "--max-distance (give both to set both)");
    // A measurement reads SVG arcs as they are: pieces within kArcRelative of
    // each arc's radius (not the 2.7e-4 of 90° pieces), unless --tolerance
    // says otherwise.
    Overrides ov = o.curve.overrides();
    if (!ov.tolerance) ov.arc_relative_tolerance = kArcRelative;
    Document da = load(o.a, ov, o.curve), db = load(o.b, ov, o.curve);
    std::vector<CubicBezier> all_a, all_b;
    for (const auto& c : da.curves)
        for (const auto& s : cubics_of(c)) all_a.push_back(s);
    for (const auto& c : db.curves)
        for (const auto& s : cubics_of(c)) all_b.push_back(s);
    DistanceReport r;
    r.tolerance = o.max_distance;
    r.overall = hausdorff(all_a, all_b);
    if (da.curves.size() == db.curves.size() && da.curves.size() > 1) {
        for (std::size_t i = 0; i < da.curves.size(); ++i) {
            auto ca = cubics_of(da.curves[i]), cb = cubics_of(db.curves[i]);
            r.pairs.push_back({da.curves[i].info.name, db.curves[i].info.name, hausdorff(ca, cb)});
        }
    }
    Output out("-", true);
    write_distance(out, r, o.json, o.precision);
    out.commit();
    return o.max_distance && r.overall.distance > *o.max_distance ? kExitDifferent : kExitOk;
}

}  // namespace

void setup_distance(CLI::App& app) {
    auto opts = std::make_shared<DistanceOptions>();
    CLI::App* sub = app.add_subcommand(
        "distance",
        "Hausdorff distance between the curves of A and of B, measured on the curves (not on their\n"
        "control points): the largest distance from a point of either set to the nearest point of\n"
        "the other, and where it is attained. When A and B have the same number of curves (more\n"
        "than one), each pair is measured too. Exit status 1 when it exceeds --max-distance, so a test\n"
        "can say \"this curve moved at most 0.02 units\" without anti-aliasing noise.\n"
        "Inputs: .pts, SVG, or the Bézier text of `convert --to bezier`, in any mix. SVG arcs (A) are\n"
        "measured as the true arcs (cubic pieces within 1e-9 × the radius; --tolerance sets an absolute\n"
        "limit instead), not as render's pieces of at most 90° (2.7e-4 × the radius off).\n\n"
        "Examples:\n"
        "  splice distance expected.bezier actual.pts --max-distance 0.02\n"
        "  splice convert --to bezier curve.pts > curve.bezier && splice distance curve.pts curve.bezier");
    sub->add_option("A", opts->a, "first input (- for stdin)")->required();
    sub->add_option("B", opts->b, "second input (- for stdin)")->required();
    sub->add_option("--max-distance", opts->max_distance, "exit 1 when the distance is above this")
        ->check(non_negative_number());
    add_curve_options(sub, opts->curve);
    add_json_flag(sub, opts->json, kDistanceSchema);
    add_precision_option(sub, opts->precision, PrecisionDefault::eight_in_text);
    sub->callback([opts] {
        std::string names = formats::display_name(opts->a) + " and " + formats::display_name(opts->b);
        g_status = naming_input(names, [&] { return run_distance(*opts); });
    });
}

}  // namespace splice::cmd
