// splice sample: points along each curve, by parameter or by arc length, or θ(t) for animation curves.
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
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

struct SampleOptions : Inputs {
    std::string input = "-";
    std::string output = "-";
    Output* held = nullptr;
    PtsOptions pts;
    std::optional<long long> count;
    std::optional<double> step;
    std::vector<double> at;
    std::vector<double> function;
    std::string by = "parameter";
    std::string columns = "x,y";
    std::string to = "text";
    CurveOptions curve;
    int precision = 0;
};

const char* const kColumns[] = {"x", "y", "u", "s", "dx", "dy", "k"};

std::vector<std::string> parse_columns(const std::string& list) {
    std::vector<std::string> out;
    std::stringstream ss(list);
    std::string c;
    while (std::getline(ss, c, ',')) {
        bool known = false;
        for (const char* k : kColumns) known = known || c == k;
        if (!known) usage_error("--columns: unknown column \"" + c + "\" (expected x, y, u, s, dx, dy, k)");
        out.push_back(c);
    }
    if (out.empty()) usage_error("--columns: no columns given");
    return out;
}

double column_value(const std::string& c, const Sample& s) {
    if (c == "x") return s.point.x;
    if (c == "y") return s.point.y;
    if (c == "u") return s.t;
    if (c == "s") return s.s;
    if (c == "dx") return s.d1.x;
    if (c == "dy") return s.d1.y;
    return s.kappa;  // "k"
}

std::string nth(std::ptrdiff_t i) { return std::to_string(i + 1); }

int run_function(const SampleOptions& o, const Document& doc, Output& out) {
    TableWriter w(out, *parse_table_format(o.to), {"t", "theta"}, o.precision);
    for (std::size_t i = 0; i < doc.curves.size(); ++i) {
        auto chain = cubics_of(doc.curves[i]);
        FunctionCheck f = check_function_of_x(chain);
        if (!f.is_function)
            throw Error(kExitData, display_name(o.input) + ": " + curve_label(doc.curves[i], i) +
                                       " is not a function of x (theta(t) needs x to move one way): " + f.reason +
                                       (f.reason.find("turns back") != std::string::npos
                                            ? " at u " + std::to_string(f.u)
                                            : ""));
        ThetaValues v = solve_theta(chain, f, o.function);
        if (v.problem) usage_error("--function value " + nth(v.problem->index) + ": " + v.problem->message);
        w.begin_curve(doc.curves[i].info.name);
        for (const auto& s : v.samples) {
            double row[2] = {s.t, s.theta};
            w.row(row);
        }
        w.end_curve();
    }
    w.finish();
    return kExitOk;
}

int run_sample(const SampleOptions& o) {
    int chosen = (o.count ? 1 : 0) + (o.step ? 1 : 0) + (o.at.empty() ? 0 : 1) + (o.function.empty() ? 0 : 1);
    if (chosen > 1) usage_error("give only one of --count, --step, --at and --function");
    std::vector<std::string> columns = parse_columns(o.columns);
    SampleSpec spec;
    spec.by = *parse_choice(kSampleBy, o.by);
    spec.count = o.count;
    spec.step = o.step;
    spec.at = o.at;
    if (chosen == 0) spec.count = 11;

    check_output_name(kSampleOutputs, o.output, o.to);
    Document doc = load(o.input, o.curve, o.pts);
    ResultOutput result(o.held, o.output, o.input);
    Output& out = result.get();
    if (!o.function.empty()) {
        run_function(o, doc, out);
        result.commit();
        return kExitOk;
    }
    TableWriter w(out, *parse_table_format(o.to), columns, o.precision);
    std::vector<double> row(columns.size());
    for (std::size_t i = 0; i < doc.curves.size(); ++i) {
        auto chain = cubics_of(doc.curves[i]);
        ArcLengthTable table(chain);
        SampleValues values = sample_values(spec, table.total());
        if (values.problem) {
            const Diagnostic& d = *values.problem;
            // A length beyond the double range is the data's fault, not the options'.
            if (d.field == "length") throw Error(kExitData, curve_label(doc.curves[i], i) + ": " + d.message);
            // The library says what is wrong with the value; the option is named here.
            std::string where = d.field == "at" ? "--at value " + nth(d.index) + ": " : "--" + d.field + " ";
            usage_error(where + d.message + (d.field == "at" ? " (" + curve_label(doc.curves[i], i) + ")" : ""));
        }
        w.begin_curve(doc.curves[i].info.name);
        for (const Sample& s : sample_chain(chain, spec, values.values, table)) {
            for (std::size_t c = 0; c < columns.size(); ++c) row[c] = column_value(columns[c], s);
            w.row(row);
        }
        w.end_curve();
    }
    w.finish();
    result.commit();
    return kExitOk;
}

}  // namespace

void setup_sample(CLI::App& app) {
    auto opts = std::make_shared<SampleOptions>();
    CLI::App* sub = app.add_subcommand(
        "sample",
        "Sample points along each curve.\n\n"
        "--by parameter (default) samples the curve parameter u in [0, 1] (segment k of S covers\n"
        "[k/S, (k+1)/S]); --by arclength samples equal distances along the curve (arc length by\n"
        "adaptive Gauss-Legendre quadrature, inverted by safeguarded Newton; spacing equal to 1e-9).\n"
        "Columns: x y (position), u (parameter), s (arc length), dx dy (dQ/du), k (signed curvature).\n"
        "--function T,... treats the curve as an animation curve theta(t): t = x(u), theta = y(u),\n"
        "and prints t theta; a curve whose x turns back is not a function (error, naming the segment).\n"
        "Input: .pts, SVG, or the Bézier text of `convert --to bezier`.\n\n"
        "Examples:\n"
        "  splice sample curve.pts --count 5\n"
        "  splice sample curve.pts --by arclength --step 10 --columns x,y,s,k --to csv\n"
        "  splice sample anim.pts --function 0,0.5,1");
    add_inputs(sub, *opts, "input files, - for stdin (default)");
    add_output_option(sub, opts->output);
    sub->add_option("--count", opts->count, "N samples, both ends included (default 11)")
        ->check(whole_number<long long>(std::numeric_limits<long long>::min(), std::numeric_limits<long long>::max(),
                                        "a whole number", "N"));
    sub->add_option("--step", opts->step, "a sample every S (parameter or length units), from the start")
        ->check(finite_number());
    sub->add_option("--at", opts->at, "samples at these values (comma-separated)")
        ->delimiter(',')
        ->check(finite_number());
    sub->add_option("--function", opts->function, "theta at these times t (comma-separated)")
        ->delimiter(',')
        ->check(finite_number());
    sub->add_option("--by", opts->by, choice_list(kSampleBy) + " (default parameter)")->check(one_of(choice_names(kSampleBy)));
    sub->add_option("--columns", opts->columns, "comma-separated from x,y,u,s,dx,dy,k (default x,y)");
    sub->add_option("--to", opts->to, choice_list(kTableFormats) + " (default text)")->check(one_of(choice_names(kTableFormats)));
    add_curve_options(sub, opts->curve);
    add_precision_option(sub, opts->precision);
    sub->callback(
        [opts] { g_status = run_each_input(*opts, opts->to == "json", run_sample); });
}

}  // namespace splice::cmd
