// The runner: each case's stages run as child processes of this splice
// (spawn.hpp), the final PNG compared with the reference (or written, for
// update), in two parallel phases; the lines on the terminal and the
// reports (golden_report.hpp) at the end.
#include "golden_runner.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <mutex>

#include <splice/formats/depfile.hpp>
#include <splice/formats/errors.hpp>
#include <splice/formats/files.hpp>
#include <splice/formats/graphics.hpp>
#include <splice/formats/image_diff.hpp>
#include <splice/formats/output.hpp>

#include "batch.hpp"
#include "golden_report.hpp"
#include "messages.hpp"
#include "spawn.hpp"

namespace splice::cmd {

using namespace splice::formats;

namespace {

// Whether a stage's command reads .pts or SVG (and so takes --include-path).
bool takes_include_path(const std::vector<std::string>& stage) {
    for (const char* c : {"render", "convert", "fit", "offset", "flatten", "info", "sample", "distance"})
        if (stage[0] == c) return true;
    return false;
}

std::string first_line(const std::string& path) {
    std::string s;
    try {
        s = read_binary(path, 1 << 20);
    } catch (const Error&) {
        return "";
    }
    auto nl = s.find('\n');
    return nl == std::string::npos ? s : s.substr(0, nl);
}

class Runner {
public:
    Runner(const Manifest& m, const GoldenOptions& o) : m_(m), o_(o) {}

    Outcome run(const GoldenCase& c) {
        auto t0 = std::chrono::steady_clock::now();
        Outcome out;
        try {
            out = run_case(c);
        } catch (const Error& e) {
            out.status = Status::fail;
            out.message = message_of(e);
        }
        out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return out;
    }

private:
    std::string reference_of(const std::string& name) const { return join_path(m_.dir, name + ".png"); }

    // Runs the stages; returns the final PNG's path.
    std::string render(const GoldenCase& c, Outcome& out) {
        std::string in = join_path(m_.dir, c.input);
        if (c.stages.empty() && !file_exists(in))  // a picture made elsewhere: it is the actual image
            throw Error(kExitNoInput, "no image " + in + " (the program that makes it has not run?)");
        for (std::size_t i = 0; i < c.stages.size(); ++i) {
            const auto& st = c.stages[i];
            bool last = i + 1 == c.stages.size();
            std::string ext = stage_extension(st);
            if (last && ext != "png")
                throw Error(kExitData, located(m_.path, c.line, 1, "the last stage must write PNG, not " + ext));
            std::string target = stage_output(o_.out_dir, c, i);
            std::string log = o_.out_dir + "/" + c.name + ".stage" + std::to_string(i + 1) + ".log";
            std::vector<std::string> argv{o_.splice};
            argv.insert(argv.end(), st.begin(), st.end());
            // A case's input may include what sits beside the manifest (the
            // include policy's folder for golden cases, besides its own).
            if (i == 0 && takes_include_path(st)) argv.insert(argv.end(), {"--include-path", m_.dir});
            argv.push_back(in);
            argv.push_back("-o");
            argv.push_back(target);
            int rc = splice_run_and_wait(argv, log);
            if (rc != 0) {
                // -1: it never started (errno says why; the log was not made).
                std::string why = rc == -1 ? (errno == ECANCELED ? "not started: splice is stopping on a signal"
                                                                 : "could not start " + argv[0] + ": " + std::strerror(errno))
                                           : first_line(log);
                std::string cmd;
                for (const auto& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
                out.message = "stage " + std::to_string(i + 1) + " failed (" +
                              (rc == -1 ? std::string("not run") : "exit " + std::to_string(rc)) + "): " + cmd + "\n  " + why;
                throw Error(kExitDifferent, out.message);
            }
            in = target;
        }
        return in;
    }

    // Compares; writes the diff image when they differ. Returns pass.
    bool compare(const GoldenCase& c, const Image& actual, const std::string& ref, const std::string& diff_path,
                 std::string& line, std::string* figures = nullptr) {
        Image expected = decode_png(read_binary(ref), ref);
        Image diff;
        DiffResult r = diff_images(actual, expected, c.diff, &diff);
        bool pass = within_limits(r, c.limits);
        line = describe(r, pass, actual, expected);
        if (figures) *figures = describe_json(r, pass, actual, expected, c.diff, c.limits);
        if (!pass && !diff_path.empty()) write_atomically(diff_path, encode_png(diff));
        return pass;
    }

    Outcome run_case(const GoldenCase& c) {
        Outcome out;
        out.actual = render(c, out);
        Image actual = decode_png(read_binary(out.actual), out.actual);
        out.reference = reference_of(c.expect.empty() ? c.name : c.expect);
        std::string xfail = join_path(m_.dir, c.name + ".xfail.png");
        std::string diff_path = o_.out_dir + "/" + c.name + ".diff.png";
        std::string line;
        bool has_xfail = file_exists(xfail);
        if (o_.update && c.expect.empty() && !has_xfail) {
            std::string bytes = read_binary(out.actual);
            if (!file_exists(out.reference)) {
                write_atomically(out.reference, bytes);
                out.status = Status::created;
                return out;
            }
            if (compare(c, actual, out.reference, "", line, &out.figures)) return out;
            write_atomically(out.reference, bytes);
            out.status = Status::updated;
            out.message = "was " + line;
            return out;
        }
        const bool updatable = c.expect.empty() && !has_xfail;  // what `golden update` rewrites
        if (!file_exists(out.reference)) {
            out.status = Status::fail;
            out.message = "no reference image " + out.reference;
            if (updatable) out.accept = update_command(m_, c);
            return out;
        }
        if (compare(c, actual, out.reference, diff_path, line, &out.figures)) {
            if (has_xfail) {
                out.status = Status::xpass;
                out.message = "passes although " + xfail + " exists: delete it";
            }
            return out;
        }
        std::string xfail_line;
        if (has_xfail && compare(c, actual, xfail, "", xfail_line)) {
            out.status = Status::xfail;
            out.message = "matches the known-wrong " + xfail;
            return out;
        }
        out.status = Status::fail;
        out.diff = diff_path;
        out.message = line;
        if (updatable) out.accept = update_command(m_, c);
        return out;
    }

    const Manifest& m_;
    const GoldenOptions& o_;
};

// A case's lines on the terminal as it ends: a failure with its diff image
// and the command that reproduces it (and its annotation on stderr), or the
// reference created or updated.
void print_outcome(std::FILE* text, const Manifest& m, const GoldenOptions& o, const GoldenCase& c, const Outcome& r) {
    if (is_failure(r.status)) {
        std::fprintf(text, "%s %s: %s\n", status_name(r.status), c.name.c_str(), r.message.c_str());
        if (!r.diff.empty())
            std::fprintf(text, "  diff image: %s   (view: xdg-open %s)\n  reproduce:  %s\n", r.diff.c_str(), r.diff.c_str(),
                         compare_command(c, r).c_str());
        if (!r.accept.empty()) std::fprintf(text, "  accept:     %s\n", r.accept.c_str());
        if (o.annotations) std::fputs(annotation(m, c, r).c_str(), stderr);
    } else if (r.status == Status::created || r.status == Status::updated) {
        std::fprintf(text, "%s %s%s%s\n", status_name(r.status), r.reference.c_str(), r.message.empty() ? "" : " (",
                     r.message.empty() ? "" : (r.message + ")").c_str());
    }
    std::fflush(text);
    if (text != stderr) std::fflush(stderr);
    std::fflush(stdout);
}

// Runs every case of `run` on o.jobs threads, in two phases: cases with
// expect= compare with another case's reference, which `update` may be
// writing in the first phase (they are moved last).
void run_cases(GoldenRun& run, const GoldenOptions& o, std::FILE* text) {
    auto& cases = run.cases;
    std::stable_partition(cases.begin(), cases.end(), [](const GoldenCase* c) { return c->expect.empty(); });
    std::size_t phase_one = static_cast<std::size_t>(
        std::count_if(cases.begin(), cases.end(), [](const GoldenCase* c) { return c->expect.empty(); }));
    run.outcomes.resize(cases.size());
    std::mutex print;
    Runner runner(run.manifest, o);
    auto run_case = [&](std::size_t i) {
        run.outcomes[i] = runner.run(*cases[i]);
        std::lock_guard<std::mutex> lock(print);
        print_outcome(text, run.manifest, o, *cases[i], run.outcomes[i]);
    };
    auto t0 = std::chrono::steady_clock::now();
    const int jobs = job_count(o.jobs, cases.size());
    parallel_for(0, phase_one, jobs, run_case);
    parallel_for(phase_one, cases.size(), jobs, run_case);
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// "golden: 12 cases, 11 passed, 1 failed, … (3.2 s)".
void print_summary(std::FILE* text, const GoldenRun& run) {
    std::size_t n = run.cases.size();
    std::fprintf(text, "golden: %zu case%s, %lld passed, %lld failed", n, n == 1 ? "" : "s", run.count(Status::pass),
                 run.failed());
    if (run.count(Status::xfail)) std::fprintf(text, ", %lld xfail", run.count(Status::xfail));
    if (run.update)
        std::fprintf(text, ", %lld created, %lld updated", run.count(Status::created), run.count(Status::updated));
    std::fprintf(text, " (%.1f s)\n", run.seconds);
}

// The references just written were made with this machine's libraries: the
// manifest says so (a missing line is added even when none changed).
void record_made_with(std::FILE* text, const GoldenRun& run) {
    const Manifest& m = run.manifest;
    bool wrote = run.count(Status::created) + run.count(Status::updated) > 0;
    if (!run.update || !(wrote || m.made_with.empty()) || m.made_with == run.versions) return;
    write_atomically(m.path, with_made_with(read_binary(m.path), run.versions));
    std::fprintf(text, "made-with: %s (recorded in %s)\n", run.versions.c_str(), m.path.c_str());
}

// --depfile: one make rule per case run, its actual image from the manifest,
// the input, the files it includes and the reference (and xfail image).
void write_golden_depfile(const std::string& path, const GoldenRun& run, const GoldenOptions& o) {
    const Manifest& m = run.manifest;
    std::vector<const GoldenCase*> cases = run.cases;
    std::sort(cases.begin(), cases.end(), [](const GoldenCase* a, const GoldenCase* b) { return a->line < b->line; });
    std::vector<DepRule> rules;
    for (const GoldenCase* c : cases) {
        DepRule r;
        r.target = o.out_dir + "/" + c->name + ".png";
        r.inputs = {m.path, case_input(m, *c), case_reference(m, *c)};
        std::string xfail = join_path(m.dir, c->name + ".xfail.png");
        if (file_exists(xfail)) r.inputs.push_back(xfail);
        r.included = case_includes(m, *c);
        rules.push_back(std::move(r));
    }
    write_depfile(path, rules);
}

}  // namespace

int run_golden(const Manifest& m, const GoldenOptions& o) {
    GoldenRun run{m, select_cases(m, o)};
    run.update = o.update;
    make_dirs(o.out_dir);
    // The report's, the JUnit file's and the depfile's folders now, not after the run: a
    // folder that cannot be made fails before any case (73), and one that is
    // merely missing is made (CI artifacts go to fresh paths).
    if (!o.report_dir.empty()) make_dirs(o.report_dir);
    if (!o.junit.empty()) make_dirs(directory_of(o.junit));
    if (!o.depfile.empty()) make_dirs(directory_of(o.depfile));
    // With --json the document is stdout's; the words go to stderr.
    std::FILE* text = o.json ? stderr : stdout;
    // The libraries' versions load every graphics module: only when a
    // made-with line is compared or written.
    if (!m.made_with.empty() || o.update) run.versions = graphics_versions().libraries;
    if (!m.made_with.empty() && m.made_with != run.versions)
        std::fprintf(text, "note: the references were made with %s; this machine has %s\n", m.made_with.c_str(),
                     run.versions.c_str());
    run_cases(run, o, text);
    print_summary(text, run);
    record_made_with(text, run);
    if (!o.report_dir.empty()) {
        write_html_report(o.report_dir, run);
        std::fprintf(text, "report: %s/index.html\n", o.report_dir.c_str());
    }
    if (!o.junit.empty()) write_junit(o.junit, run);
    if (!o.depfile.empty()) write_golden_depfile(o.depfile, run, o);
    if (o.json) {
        Output json("-", false);
        json.write(golden_json(run));
        json.commit();  // 74 on a write error (a full disk, /dev/full)
    }
    // The lines went out as the cases ended; a write error on any of them is 74.
    if (std::fflush(stdout) != 0 || std::ferror(stdout))
        throw Error(kExitIo, "<stdout>: write error: " + std::string(std::strerror(errno ? errno : EIO)));
    return run.failed() ? kExitDifferent : kExitOk;
}

}  // namespace splice::cmd
