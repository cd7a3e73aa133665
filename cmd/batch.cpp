#include "batch.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <new>
#include <optional>
#include <set>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

#include <splice/formats/depfile.hpp>
#include <splice/formats/errors.hpp>
#include <splice/formats/files.hpp>
#include <splice/formats/input.hpp>

#include "messages.hpp"
#include "progress.hpp"
#include "validators.hpp"

namespace splice::cmd {
namespace {

using namespace splice::formats;

// The first failure in input order.
class FirstFailure {
public:
    void note(std::size_t index, int code) {
        std::lock_guard<std::mutex> lock(m_);
        ++failed_;
        if (code == kExitUsage) ++usage_;
        if (index < index_) index_ = index, code_ = code;
    }
    int code() const { return code_; }
    // "2 of 200 inputs failed" when some of several did ("" otherwise): the
    // last line of a long batch says how it went.
    // Not when every failure is a usage error: the options were wrong, and
    // that was said once for all.
    std::string summary(std::size_t inputs) const {
        if (failed_ == usage_ || inputs < 2) return "";
        return std::to_string(failed_) + " of " + std::to_string(inputs) + " inputs failed";
    }

private:
    std::mutex m_;
    std::size_t index_ = static_cast<std::size_t>(-1);
    std::size_t failed_ = 0, usage_ = 0;
    int code_ = 0;
};

// An exception as splice reports it: the sysexits status and the line
// without "splice: " (Error: its own; bad_alloc: out of memory, 70; others:
// internal error, 70).
struct Failure {
    int code = 0;
    std::string message;
};

Failure failure_of(std::exception_ptr e) {
    try {
        std::rethrow_exception(e);
    } catch (const Error& x) {
        return {x.exit_code(), message_of(x)};
    } catch (const std::bad_alloc&) {
        return {kExitSoftware, "out of memory"};
    } catch (const std::exception& x) {
        return {kExitSoftware, std::string("internal error: ") + x.what()};
    } catch (...) {
        return {kExitSoftware, "internal error"};
    }
}

}  // namespace

int job_count(int requested, std::size_t count) {
    int jobs = requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
    jobs = std::clamp(jobs, 1, kMaxJobs);
    return static_cast<int>(std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(jobs), count)));
}

namespace {

// Standard input can be read once: "-" twice among the inputs is a usage error
// (the second would read nothing and fail as an empty input).
void refuse_stdin_twice(const std::vector<std::string>& inputs) {
    if (std::count(inputs.begin(), inputs.end(), std::string("-")) > 1)
        throw Error(kExitUsage, "standard input (-) is named more than once among the inputs; it can be read only once");
}

// JSON text on one line: the newlines between tokens and the indentation
// after them removed (JSON strings hold no raw newline), one '\n' at the end.
std::string json_line(std::string_view json) {
    std::string out;
    out.reserve(json.size());
    for (std::size_t i = 0; i < json.size(); ++i) {
        if (json[i] != '\n') {
            out += json[i];
            continue;
        }
        while (i + 1 < json.size() && json[i + 1] == ' ') ++i;
    }
    out += '\n';
    return out;
}

// Whether -o names a folder: it ends in '/' or is an existing directory.
bool is_folder(const std::string& output) {
    if (output.empty() || output == "-") return false;
    if (output.back() == '/') return true;
    struct stat st {};
    return stat(output.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

// The output for each input in folder `dir`: DIR/STEM.EXT (`a/b.pts` →
// DIR/b.EXT). Creates the folder. Error 64 for standard input (no name to
// derive one from) and for two inputs that would write the same file.
std::vector<std::string> folder_targets(const std::vector<std::string>& inputs, const std::string& dir,
                                        const std::string& ext) {
    std::string base = dir;
    while (base.size() > 1 && base.back() == '/') base.pop_back();
    std::vector<std::string> targets;
    std::set<std::string> seen;
    for (const auto& in : inputs) {
        if (in == "-")
            throw Error(kExitUsage, "-o " + dir + ": standard input has no name to give its output; use -o FILE");
        std::string name = in.substr(in.rfind('/') == std::string::npos ? 0 : in.rfind('/') + 1);
        if (auto dot = name.rfind('.'); dot != std::string::npos && dot > 0) name.resize(dot);
        std::string target = (base == "/" ? "" : base) + "/" + name + "." + ext;
        if (!seen.insert(target).second)
            throw Error(kExitUsage, "-o " + dir + ": two inputs would write " + target + " (" + quote(in) + " is one)");
        targets.push_back(std::move(target));
    }
    make_dirs(base);
    return targets;
}

// One make rule per output, collected from the jobs (thread-safe) and
// written in input order; see formats/depfile.hpp. Inactive (no rules kept)
// when no --depfile was given. Its file is opened (a temporary) before any
// work and committed before the outputs, which wait in `group` meanwhile.
class Depfile {
public:
    Depfile(std::string path, std::size_t inputs) : path_(std::move(path)), rules_(path_.empty() ? 0 : inputs) {}
    bool active() const { return !path_.empty(); }
    // Checks the depfile against the run's files (see require) and opens it.
    void open(const std::string& output, const std::vector<std::string>& inputs, const std::vector<std::string>& targets);
    // Reader options for input `index`: includes recorded into its rule.
    // `target`: the output being written for that input (includes may name
    // neither it nor the depfile).
    PtsOptions reader_options(std::size_t index, const std::string& target);
    // Input `index` made `target` from `inputs` (and what reader_options recorded).
    void made(std::size_t index, const std::string& target, std::vector<std::string> inputs);
    // Writes the rules of the outputs made (a failed input has none), then
    // renames the outputs waiting in `group` into place.
    void commit(CommitGroup& group);
    // --depfile needs -o, may not name an input, the output or one of the
    // batch's outputs (64), names make can express (64), and its folder is
    // made before any work.
    static void require_file_output(const std::string& depfile, const std::string& output,
                                    const std::vector<std::string>& inputs, const std::vector<std::string>& targets);

private:
    std::string path_;
    std::vector<DepRule> rules_;
    std::optional<Output> file_;
};

void Depfile::open(const std::string& output, const std::vector<std::string>& inputs,
                   const std::vector<std::string>& targets) {
    if (!active()) return;
    require_file_output(path_, output, inputs, targets);
    file_.emplace(path_, true);  // before any CommitGroup::Scope: committed by itself, first
}

PtsOptions Depfile::reader_options(std::size_t index, const std::string& target) {
    PtsOptions o;
    o.output = target;
    if (active()) {
        o.dependencies = &rules_[index].included;
        o.also_written.push_back(path_);
    }
    return o;
}

void Depfile::made(std::size_t index, const std::string& target, std::vector<std::string> inputs) {
    if (!active()) return;
    rules_[index].target = target;
    rules_[index].inputs = std::move(inputs);
}

void Depfile::commit(CommitGroup& group) {
    if (active()) {
        std::vector<DepRule> made;
        for (const auto& r : rules_)
            if (!r.target.empty()) made.push_back(r);
        file_->write(depfile_text(made));  // 64 for a name make cannot express: nothing renamed yet
        file_->commit();                   // 73, 74 (a full disk, /dev/full): the outputs are then removed
    }
    group.commit();
}

void Depfile::require_file_output(const std::string& depfile, const std::string& output,
                                  const std::vector<std::string>& inputs, const std::vector<std::string>& targets) {
    if (depfile.empty()) return;
    if (output == "-") throw Error(kExitUsage, "--depfile needs an output file (-o FILE or -o DIR/) to name in its rules");
    // Names make cannot express refused now (64), before any work.
    for (const auto& t : targets.empty() ? std::vector<std::string>{output} : targets) make_escape(t, true);
    for (const auto& in : inputs)
        if (in != "-") make_escape(in);
    if (same_file(depfile, output))
        throw Error(kExitUsage, "--depfile " + depfile + " names the output itself (-o); give the rules a file of their own");
    for (const auto& t : targets)
        if (same_file(depfile, t))
            throw Error(kExitUsage, "--depfile " + depfile + " names " + t + ", an output of this batch (-o " + output +
                                        "); give the rules a file of their own");
    for (const auto& in : inputs)
        if (same_file(depfile, in))
            throw Error(kExitUsage, "--depfile " + depfile + ": refusing to overwrite the input file" +
                                        (in == depfile ? std::string() : " " + in + " (the same file)"));
    // Its folder is made now, as -o DIR/ and golden's --junit are (73 if it cannot be).
    if (auto slash = depfile.find_last_of('/'); slash != std::string::npos && slash > 0) make_dirs(depfile.substr(0, slash));
}

// ---- the three ways to run many inputs ----

// Runs job(i) for each input, which writes its own files; an error is
// printed as it happens. Returns the first failed input's status, or 0.
int run_file_batch(const std::vector<std::string>& inputs, const BatchOptions& options,
                   const std::function<void(std::size_t)>& job) {
    ProgressLine progress(inputs.size(), options.quiet);
    FirstFailure first;
    parallel_for(0, inputs.size(), job_count(options.jobs, inputs.size()), [&](std::size_t i) {
        try {
            job(i);
        } catch (...) {
            Failure f = failure_of(std::current_exception());
            progress.error(f.message, f.code);
            first.note(i, f.code);
        }
        progress.done_one();
    });
    if (std::string m = first.summary(inputs.size()); !m.empty()) progress.error(m, kExitOk);
    return first.code();
}

// Runs job(i, out) for each input with `out` held in memory, and writes the
// results to `output` ("-" or a file, written atomically at the end) in input
// order: with head(1)'s headers when there are several inputs, or, with
// `json_lines`, each document on one line. Workers take the next input while
// fewer than `window` results wait; the calling thread prints.
class StreamBatch {
public:
    using Job = std::function<void(std::size_t, Output&)>;
    StreamBatch(const std::vector<std::string>& inputs, const BatchOptions& options, bool json_lines, const Job& job)
        : inputs_(inputs), n_(inputs.size()), jobs_(job_count(options.jobs, n_)),
          window_(2 * static_cast<std::size_t>(jobs_)), json_lines_(json_lines), job_(job), ring_(window_),
          progress_(n_, options.quiet) {}

    int run(const std::string& output) {
        std::vector<std::thread> pool;
        for (int j = 0; j < jobs_; ++j) pool.emplace_back([this] { work(); });
        try {
            print(output);
        } catch (...) {
            {
                std::lock_guard<std::mutex> lock(m_);
                next_job_ = n_;  // the workers stop after their current job
            }
            cv_.notify_all();
            for (auto& t : pool) t.join();
            throw;
        }
        for (auto& t : pool) t.join();
        if (std::string m = first_.summary(n_); !m.empty()) progress_.error(m, kExitOk);
        return first_.code();
    }

private:
    struct Result {
        std::string bytes;
        std::optional<Failure> failure;
    };

    void work() {
        for (;;) {
            std::size_t i;
            {
                std::unique_lock<std::mutex> lock(m_);
                cv_.wait(lock, [&] { return next_job_ >= n_ || next_job_ < next_print_ + window_; });
                if (next_job_ >= n_) return;
                i = next_job_++;
            }
            Result r;
            try {
                Output held("-", false);  // held whole in memory: never written
                job_(i, held);
                r.bytes = held.held();
            } catch (...) {
                r.failure = failure_of(std::current_exception());
                r.bytes.clear();
            }
            progress_.done_one();
            {
                std::lock_guard<std::mutex> lock(m_);
                ring_[i % window_] = std::move(r);
            }
            cv_.notify_all();
        }
    }

    Result take(std::size_t i) {
        Result r;
        {
            std::unique_lock<std::mutex> lock(m_);
            cv_.wait(lock, [&] { return ring_[i % window_].has_value(); });
            r = std::move(*ring_[i % window_]);
            ring_[i % window_].reset();
            next_print_ = i + 1;
        }
        cv_.notify_all();
        return r;
    }

    // In input order: standard output straight away (so results and error
    // lines interleave as they belong), a file through Output (atomic,
    // committed at the end).
    void print(const std::string& output) {
        std::optional<Output> file;
        if (output != "-") file.emplace(output, true);
        auto put = [&](std::string_view s) {
            if (file) file->write(s);
            else if (std::fwrite(s.data(), 1, s.size(), stdout) != s.size())
                throw Error(kExitIo, "<stdout>: write error");
        };
        bool printed_any = false;
        for (std::size_t i = 0; i < n_; ++i) {
            Result r = take(i);
            if (r.failure) {
                std::fflush(stdout);
                progress_.error(r.failure->message, r.failure->code);
                first_.note(i, r.failure->code);
                continue;
            }
            if (json_lines_) {
                put(json_line(r.bytes));
            } else {
                if (n_ > 1) put((printed_any ? "\n==> " : "==> ") + display_name(inputs_[i]) + " <==\n");
                put(r.bytes);
            }
            printed_any = true;
        }
        // A file is all or nothing, as for one input: when any input failed
        // it is not committed (the old file stays, make sees no new target).
        if (file && first_.code() == kExitOk) file->commit();
        else if (!file && std::fflush(stdout) != 0) throw Error(kExitIo, "<stdout>: write error");
    }

    const std::vector<std::string>& inputs_;
    const std::size_t n_;
    const int jobs_;
    const std::size_t window_;
    const bool json_lines_;
    const Job job_;
    std::vector<std::optional<Result>> ring_;
    std::mutex m_;
    std::condition_variable cv_;
    std::size_t next_job_ = 0, next_print_ = 0;
    ProgressLine progress_;
    FirstFailure first_;
};

// Every input's result held, then joined into `output` when all succeeded.
int run_joined(const std::vector<std::string>& inputs, const std::string& output, const BatchOptions& options,
               const Joiner& join, const std::function<void(std::size_t, Output&)>& job) {
    refuse_overwriting(output, inputs);
    refuse_stdin_twice(inputs);
    std::vector<std::string> results(inputs.size());
    int status = run_file_batch(inputs, options, [&](std::size_t i) {
        Output held("-", false);
        job(i, held);
        results[i] = held.held();
    });
    if (status != kExitOk) return status;  // a missing piece would mislead: nothing written, no rules
    Output out(output, false);
    out.write(join(results));
    out.commit();  // waits in the run's CommitGroup until the depfile is written
    return kExitOk;
}

}  // namespace

void add_batch_options(CLI::App* sub, BatchOptions& o) {
    sub->add_option("-j,--jobs", o.jobs,
                    "inputs processed in parallel (default: the number of cores, at most " +
                        std::to_string(kMaxJobs) + ")")
        ->check(whole_number_between(1, kMaxJobs));
    sub->add_flag("-q,--quiet", o.quiet, "no progress line on a terminal for batches of many inputs");
    sub->add_option("--depfile", o.depfile,
                    "also write make rules (OUTPUT: INPUT INCLUDED...) to this file, as gcc -MD does; "
                    "use with -include in a Makefile");
}

void parallel_for(std::size_t begin, std::size_t end, int jobs, const std::function<void(std::size_t)>& task) {
    std::atomic<std::size_t> next{begin};
    auto worker = [&] {
        for (std::size_t i; (i = next++) < end;) task(i);
    };
    std::size_t count = end > begin ? end - begin : 0;
    int threads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(jobs, 1)), std::max<std::size_t>(count, 1)));
    std::vector<std::thread> pool;
    for (int j = 1; j < threads; ++j) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
}

std::string one_line(std::string m) {
    while (!m.empty() && (m.back() == '\n' || m.back() == '\r' || m.back() == ' ')) m.pop_back();
    std::string out;
    out.reserve(m.size());
    for (std::size_t i = 0; i < m.size(); ++i) {
        if (m[i] != '\n' && m[i] != '\r') {
            out += m[i];
            continue;
        }
        while (i + 1 < m.size() && (m[i + 1] == '\n' || m[i + 1] == '\r' || m[i + 1] == ' ')) ++i;
        while (!out.empty() && out.back() == ' ') out.pop_back();
        if (!out.empty() && out.back() != ':' && out.back() != ';') out += ';';
        out += ' ';
    }
    return out;
}

int run_inputs(const std::vector<std::string>& inputs, const std::string& output, const BatchOptions& options,
               const BatchPlan& plan, const PerInput& each) {
    const bool folder = !plan.folder_extension.empty() && is_folder(output);
    std::vector<std::string> targets;
    Joiner join;
    if (folder) targets = folder_targets(inputs, output, plan.folder_extension);
    else if (inputs.size() > 1 && plan.several) join = plan.several();
    Depfile deps(options.depfile, inputs.size());
    deps.open(output, inputs, targets);
    // With a depfile, every output waits in `group` until the rules are written.
    std::optional<CommitGroup> group;
    if (deps.active()) group.emplace();
    auto scoped = [&](auto&& work) {
        if (!group) return work();
        CommitGroup::Scope scope(*group);
        return work();
    };
    // Input i into `target`, or into `held` when results are collected.
    auto one = [&](std::size_t i, const std::string& target, Output* held) {
        PtsOptions pts = deps.reader_options(i, target);
        scoped([&] { each(BatchItem{inputs[i], target, held, pts}); });
        deps.made(i, target, {inputs[i]});  // several rules for one target: make merges them
    };
    int status = kExitOk;
    if (folder) {
        refuse_stdin_twice(inputs);
        status = run_file_batch(inputs, options, [&](std::size_t i) { one(i, targets[i], nullptr); });
    } else if (inputs.size() == 1) {
        one(0, output, nullptr);  // errors as always: one line from main
    } else if (join) {
        status = scoped([&] {
            return run_joined(inputs, output, options, join, [&](std::size_t i, Output& held) { one(i, output, &held); });
        });
        if (status != kExitOk) return status;  // nothing made: no rules either
    } else {
        refuse_stdin_twice(inputs);
        if (output != "-") refuse_overwriting(output, inputs);
        StreamBatch batch(inputs, options, plan.json_lines, [&](std::size_t i, Output& held) { one(i, output, &held); });
        status = scoped([&] { return batch.run(output); });
    }
    if (group) deps.commit(*group);
    return status;
}

}  // namespace splice::cmd
