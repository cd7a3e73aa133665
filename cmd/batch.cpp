#include "batch.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <set>
#include <sys/stat.h>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <new>
#include <optional>
#include <thread>
#include <unistd.h>

#include <splice/formats/errors.hpp>
#include <splice/formats/files.hpp>
#include <splice/formats/input.hpp>

#include "messages.hpp"
#include "validators.hpp"

namespace splice::cmd {
namespace {

using namespace splice::formats;
using Clock = std::chrono::steady_clock;

// "1m05s", "42s".
std::string duration_text(double seconds) {
    long long s = static_cast<long long>(seconds + 0.5);
    char buf[32];
    if (s >= 3600) std::snprintf(buf, sizeof buf, "%lldh%02lldm", s / 3600, s / 60 % 60);
    else if (s >= 60) std::snprintf(buf, sizeof buf, "%lldm%02llds", s / 60, s % 60);
    else std::snprintf(buf, sizeof buf, "%llds", s);
    return buf;
}

// stderr for a batch: error lines, and the progress line when stderr is a
// terminal. One mutex orders both, so an error erases the bar first and the
// next tick draws it again below.
class Progress {
public:
    Progress(std::size_t total, bool quiet) : total_(total), enabled_(!quiet && isatty(STDERR_FILENO) == 1) {
        if (enabled_) ticker_ = std::thread([this] { tick(); });
    }
    ~Progress() {
        {
            std::lock_guard<std::mutex> lock(m_);
            stop_ = true;
        }
        cv_.notify_all();
        if (ticker_.joinable()) ticker_.join();
        erase();
    }
    void done_one() { done_.fetch_add(1, std::memory_order_relaxed); }
    // A usage error (64) comes from the options, so the same line would
    // follow for every input: it is printed once (the count of failed
    // inputs still decides the status). Data errors name their input.
    void error(const std::string& message, int code) {
        std::lock_guard<std::mutex> lock(m_);
        if (code == kExitUsage && !usage_said_.insert(message).second) return;
        erase();
        std::fprintf(stderr, "splice: %s\n", one_line(message).c_str());
        std::fflush(stderr);
    }

private:
    std::set<std::string> usage_said_;
    void erase() {
        if (!drawn_) return;
        std::fputs("\r\033[K", stderr);
        std::fflush(stderr);
        drawn_ = false;
    }
    void tick() {
        std::unique_lock<std::mutex> lock(m_);
        const auto start = Clock::now();
        while (!cv_.wait_for(lock, std::chrono::milliseconds(200), [this] { return stop_; })) {
            double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
            if (elapsed < 1.0) continue;
            std::size_t done = done_.load(std::memory_order_relaxed);
            double rate = done / elapsed;
            constexpr int kWidth = 24;
            int filled = static_cast<int>(kWidth * static_cast<double>(done) / static_cast<double>(total_));
            std::string bar(static_cast<std::size_t>(filled), '=');
            if (filled < kWidth) bar += '>';
            bar.resize(kWidth, ' ');
            std::string eta = rate > 0 ? duration_text(static_cast<double>(total_ - done) / rate) : "?";
            std::fprintf(stderr, "\r[%s] %zu/%zu  %.1f/s  ETA %s\033[K", bar.c_str(), done, total_, rate, eta.c_str());
            std::fflush(stderr);
            drawn_ = true;
        }
    }

    const std::size_t total_;
    const bool enabled_;
    std::atomic<std::size_t> done_{0};
    std::mutex m_;
    std::condition_variable cv_;
    bool stop_ = false, drawn_ = false;
    std::thread ticker_;
};

// The first failure in input order.
class FirstFailure {
public:
    void note(std::size_t index, int code) {
        std::lock_guard<std::mutex> lock(m_);
        if (index < index_) index_ = index, code_ = code;
    }
    int code() const { return code_; }

private:
    std::mutex m_;
    std::size_t index_ = static_cast<std::size_t>(-1);
    int code_ = 0;
};

}  // namespace

void add_batch_options(CLI::App* sub, BatchOptions& o) {
    sub->add_option("-j,--jobs", o.jobs,
                    "inputs processed in parallel (default: the number of cores, at most " +
                        std::to_string(kMaxJobs) + ")")
        ->check(whole_number_between(1, kMaxJobs));
    sub->add_flag("-q,--quiet", o.quiet, "no progress line on a terminal for batches of many inputs");
}

int job_count(int requested, std::size_t count) {
    int jobs = requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
    jobs = std::clamp(jobs, 1, kMaxJobs);
    return static_cast<int>(std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(jobs), count)));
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

// Standard input can be read once: "-" twice among the inputs is a usage error
// (the second would read nothing and fail as an empty input).
static void refuse_stdin_twice(const std::vector<std::string>& inputs) {
    if (std::count(inputs.begin(), inputs.end(), std::string("-")) > 1)
        throw Error(kExitUsage, "standard input (-) is named more than once among the inputs; it can be read only once");
}

int run_file_batch(const std::vector<std::string>& inputs, const BatchOptions& options,
                   const std::function<void(std::size_t)>& job) {
    refuse_stdin_twice(inputs);
    Progress progress(inputs.size(), options.quiet);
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
    return first.code();
}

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

int run_stdout_batch(const std::vector<std::string>& inputs, const BatchOptions& options, const std::string& output,
                     bool json_lines, const std::function<void(std::size_t, Output&)>& job) {
    refuse_stdin_twice(inputs);
    if (output != "-") refuse_overwriting(output, inputs);
    const std::size_t n = inputs.size();
    const int jobs = job_count(options.jobs, n);
    const std::size_t window = 2 * static_cast<std::size_t>(jobs);
    struct Result {
        std::string bytes;
        std::optional<Failure> failure;
    };
    std::vector<std::optional<Result>> ring(window);
    std::mutex m;
    std::condition_variable cv;
    std::size_t next_job = 0, next_print = 0;
    Progress progress(n, options.quiet);
    FirstFailure first;

    // Workers take the next input while fewer than `window` results wait.
    auto worker = [&] {
        for (;;) {
            std::size_t i;
            {
                std::unique_lock<std::mutex> lock(m);
                cv.wait(lock, [&] { return next_job >= n || next_job < next_print + window; });
                if (next_job >= n) return;
                i = next_job++;
            }
            Result r;
            try {
                Output held("-", false);  // held whole in memory: never written
                job(i, held);
                r.bytes = held.held();
            } catch (...) {
                r.failure = failure_of(std::current_exception());
                r.bytes.clear();
            }
            progress.done_one();
            {
                std::lock_guard<std::mutex> lock(m);
                ring[i % window] = std::move(r);
            }
            cv.notify_all();
        }
    };
    std::vector<std::thread> pool;
    for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
    // This thread prints, in input order: standard output straight away (so
    // results and error lines interleave as they belong), a file through
    // Output (atomic, committed at the end).
    std::optional<Output> file;
    try {
        if (output != "-") file.emplace(output, true);
        auto put = [&](std::string_view s) {
            if (file) file->write(s);
            else if (std::fwrite(s.data(), 1, s.size(), stdout) != s.size())
                throw Error(kExitIo, "<stdout>: write error");
        };
        bool printed_any = false;
        for (std::size_t i = 0; i < n; ++i) {
            Result r;
            {
                std::unique_lock<std::mutex> lock(m);
                cv.wait(lock, [&] { return ring[i % window].has_value(); });
                r = std::move(*ring[i % window]);
                ring[i % window].reset();
                next_print = i + 1;
            }
            cv.notify_all();
            if (r.failure) {
                std::fflush(stdout);
                progress.error(r.failure->message, r.failure->code);
                first.note(i, r.failure->code);
                continue;
            }
            if (json_lines) {
                put(json_line(r.bytes));
            } else {
                if (n > 1) put((printed_any ? "\n==> " : "==> ") + display_name(inputs[i]) + " <==\n");
                put(r.bytes);
            }
            printed_any = true;
        }
        // A file is all or nothing, as for one input: when any input failed
        // it is not committed (the old file stays, make sees no new target).
        if (file && first.code() == kExitOk) file->commit();
        else if (!file && std::fflush(stdout) != 0) throw Error(kExitIo, "<stdout>: write error");
    } catch (...) {
        {
            std::lock_guard<std::mutex> lock(m);
            next_job = n;  // the workers stop after their current job
        }
        cv.notify_all();
        for (auto& t : pool) t.join();
        throw;
    }
    for (auto& t : pool) t.join();
    return first.code();
}

bool is_folder(const std::string& output) {
    if (output.empty() || output == "-") return false;
    if (output.back() == '/') return true;
    struct stat st {};
    return stat(output.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

void make_dirs(const std::string& path) {
    std::string cur;
    for (std::size_t i = 0; i <= path.size(); ++i) {
        if (i == path.size() || path[i] == '/') {
            if (!cur.empty() && ::mkdir(cur.c_str(), 0777) != 0) {
                int err = errno;
                struct stat st {};
                if (err == EEXIST && ::stat(cur.c_str(), &st) == 0 && !S_ISDIR(st.st_mode)) err = ENOTDIR;
                if (err != EEXIST) throw Error(kExitCantCreate, cur + ": cannot create directory: " + std::strerror(err));
            }
        }
        if (i < path.size()) cur += path[i];
    }
}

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

void add_depfile_option(CLI::App* sub, std::string& path) {
    sub->add_option("--depfile", path,
                    "also write make rules (OUTPUT: INPUT INCLUDED...) to this file, as gcc -MD does; "
                    "use with -include in a Makefile");
}

formats::PtsOptions Depfile::reader_options(std::size_t index, const std::string& target) {
    formats::PtsOptions o;
    o.output = target;
    if (active()) o.dependencies = &rules_[index].included;
    return o;
}

void Depfile::made(std::size_t index, const std::string& target, std::vector<std::string> inputs) {
    if (!active()) return;
    rules_[index].target = target;
    rules_[index].inputs = std::move(inputs);
}

void Depfile::write() const {
    if (!active()) return;
    std::vector<formats::DepRule> made;
    for (const auto& r : rules_)
        if (!r.target.empty()) made.push_back(r);
    formats::write_depfile(path_, made);
}

void Depfile::require_file_output(const std::string& depfile, const std::string& output,
                                  const std::vector<std::string>& inputs) {
    if (depfile.empty()) return;
    if (output == "-") throw Error(kExitUsage, "--depfile needs an output file (-o FILE or -o DIR/) to name in its rules");
    refuse_overwriting(depfile, inputs);  // 73, through links too
    struct stat d {}, t {};
    if (depfile == output || (stat(depfile.c_str(), &d) == 0 && stat(output.c_str(), &t) == 0 && d.st_dev == t.st_dev &&
                              d.st_ino == t.st_ino))
        throw Error(kExitUsage, "--depfile " + depfile + " names the output itself (-o); give the rules a file of their own");
    // Its folder is made now, as -o DIR/ and golden's --junit are (73 if it cannot be).
    if (auto slash = depfile.find_last_of('/'); slash != std::string::npos && slash > 0) make_dirs(depfile.substr(0, slash));
}

}  // namespace splice::cmd
