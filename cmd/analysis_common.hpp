// Shared option wiring for the analysis commands (sample, info, flatten,
// distance): reading an input into a Document under the curve options, and turning a lib Diagnostic
// about an option's value into a usage error; many inputs as a batch (batch.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <splice/diagnostic.hpp>
#include <splice/formats/document.hpp>
#include <splice/formats/errors.hpp>

#include "batch.hpp"
#include "curve_options.hpp"
#include "messages.hpp"

namespace splice::cmd {

// The control-point records (CurveRecord::points) are kept only when asked
// for (info counts them): the other commands read the curves alone, and a
// record is a heap block each.
enum class ControlPoints { drop, keep };
inline formats::Document load(const std::string& input, const formats::Overrides& overrides, const CurveOptions& curve,
                              const formats::PtsOptions& pts = {}, ControlPoints points = ControlPoints::drop) {
    return formats::read_document(input, overrides, formats::LineReader::kDefaultMaxInput, curve.reader_options(pts),
                                  points == ControlPoints::keep);
}
inline formats::Document load(const std::string& input, const CurveOptions& curve, const formats::PtsOptions& pts = {},
                              ControlPoints points = ControlPoints::drop) {
    return load(input, curve.overrides(), curve, pts, points);
}

// "curve 2 \"name\"" for messages (1-based, the name when there is one).
inline std::string curve_label(const formats::CurveRecord& c, std::size_t index) {
    std::string s = "curve " + std::to_string(index + 1);
    if (!c.info.name.empty()) s += " \"" + c.info.name + "\"";
    return s;
}

[[noreturn]] inline void usage_error(const std::string& message) { throw formats::Error(formats::kExitUsage, message); }

// Runs a command; a data error found after reading (a result beyond the
// double range, say) is given the input's name like every other message.
template <class F>
int naming_input(const std::string& name, F&& run) {
    try {
        return run();
    } catch (const formats::Error& e) {
        std::string m = message_of(e);
        // An error in an included file is located there already.
        bool included = m.find(" (included from ") != std::string::npos;
        if (e.exit_code() == formats::kExitData && m.rfind(name, 0) != 0 && !included)
            throw formats::Error(e.exit_code(), name + ": " + m);
        throw;
    }
}

// The inputs of a command that writes one result per input to standard
// output (or -o FILE), and the per-input fields set on a copy of the
// command's options for each input: `input`, `held` (where the result goes
// when the batch driver collects it) and `pts`.
struct Inputs {
    std::vector<std::string> inputs{"-"};
    BatchOptions batch;
};

// Declares the positional inputs, -j, -q and --depfile.
inline void add_inputs(CLI::App* sub, Inputs& in, const std::string& help) {
    sub->add_option("input", in.inputs, help + "; several: each result under a ==> NAME <== header (JSON: one line each)");
    add_batch_options(sub, in.batch);
}

// Where one input's result goes: the batch's held output, or `path` opened
// here (atomically) and made final by commit().
class ResultOutput {
public:
    ResultOutput(formats::Output* held, const std::string& path, const std::string& input) : held_(held) {
        if (!held_) own_.emplace(path, true, input);
    }
    formats::Output& get() { return held_ ? *held_ : *own_; }
    void commit() {
        if (own_) own_->commit();
    }

private:
    formats::Output* held_;
    std::optional<formats::Output> own_;
};

// Runs `run(options)` once per input of `o` (options with .inputs, .input,
// .output, .held, .pts, .batch), each under naming_input, through the batch
// driver (JSON lines when `json`).
template <class O, class Run>
int run_each_input(const O& o, bool json, Run run) {
    BatchPlan plan;
    plan.json_lines = json;
    return run_inputs(o.inputs, o.output, o.batch, plan, [&](const BatchItem& item) {
        O each = o;
        each.input = item.input;
        each.held = item.held;
        each.pts = item.pts;
        naming_input(formats::display_name(each.input), [&] { return run(each); });
    });
}

}  // namespace splice::cmd
