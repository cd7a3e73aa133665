// The batch driver: every command that reads one input takes many, and hands
// run_inputs() what it does with one input; the driver decides the rest (the
// output of each input, the threads, the depfile, standard input read once).
// One input to one output runs on this thread with errors as always; otherwise
// one job per input runs on a pool of threads, the failure of one input is
// reported and the rest completed.
//
// Outputs: -o DIR/ (a command that names its folder extension) gives one file
// per input, DIR/STEM.EXT, jobs in any order. Several inputs into one output
// (standard output or -o FILE) are, unless the command joins them itself (one
// PDF of pages), printed in input order, each under a `==> NAME <==` header as
// head(1) does (JSON: one document per line instead, JSON lines), the file
// written atomically at the end and only when every input succeeded.
//
// Standard input can be read once: "-" twice among the inputs is a usage
// error. --depfile (it needs -o): one make rule per output made, written at
// the end in input order (formats/depfile.hpp). The outputs and the depfile
// are committed together or not at all (formats::CommitGroup): every output
// waits under its temporary name until the rules are written, so a depfile
// that cannot be written (73, 74) or a name make cannot express (64) leaves
// no new output for make to believe. The depfile is opened before any work
// (a directory or a read-only folder fails first), may not be an input, an
// included file or one of the outputs (64).
//
// Threads: -j N (default: the cores, at most kMaxJobs). Memory: a job's
// result is held only until it is printed, and a job starts only when fewer
// than 2·N results wait, so 10,000 inputs need no more than a few.
// Temporaries: every job writes at most one atomic output at a time, and
// kMaxJobs leaves room in the signal handler's fixed slots (formats/output)
// for every one of them.
//
// Errors: a failed input prints its usual one line ("splice: a.pts:3:1: …")
// on stderr (in input order for standard output, as it happens for files);
// the batch goes on. The exit status is then the status of the first failed
// input in input order (so it does not depend on -j), 0 when none failed.
//
// Progress: on a terminal (stderr), a batch that has run for more than a
// second shows one line `[====>   ] 120/400  35.2/s  ETA 8s`, redrawn a few
// times a second and erased at the end; nothing with --quiet or when stderr
// is not a terminal.
#pragma once

#include <cstddef>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <splice/formats/files.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/pts_reader.hpp>

namespace splice::cmd {

// 64 signal slots in formats/output.cpp, two per job to spare.
inline constexpr int kMaxJobs = 32;

struct BatchOptions {
    int jobs = 0;  // 0: the number of cores
    bool quiet = false;
    std::string depfile;  // --depfile: make rules for the outputs made ("": none)
};

// Declares -j/--jobs, -q/--quiet and --depfile on `sub`.
void add_batch_options(CLI::App* sub, BatchOptions& o);

// One input's work, as the driver hands it to the command.
struct BatchItem {
    const std::string& input;
    const std::string& output;     // where its result goes: -o, or DIR/STEM.EXT
    formats::Output* held;         // set: write the result here (collected by the driver), not to `output`
    const formats::PtsOptions& pts;  // reader options: the includes read go into the input's depfile rule
};
using PerInput = std::function<void(const BatchItem&)>;

// Several inputs' results made into one file (render: one PDF of pages).
using Joiner = std::function<std::string(const std::vector<std::string>& results)>;

// What the command says of its outputs.
struct BatchPlan {
    std::string folder_extension;  // -o DIR/ gives DIR/STEM.EXT ("": -o DIR/ is no folder target)
    bool json_lines = false;       // several results on one stream: JSON lines, not headers
    // Called when several inputs go into one output (-o FILE or -): returns a
    // Joiner, or an empty one to print them in order, or throws the command's
    // usage error. Unset: printed in order.
    std::function<Joiner()> several;
};

// Runs `each` for every input (`output`: -o) as the plan says; returns the
// status of the first failed input in input order, 0 when none failed. One
// input into one output: its error is thrown as it is.
int run_inputs(const std::vector<std::string>& inputs, const std::string& output, const BatchOptions& options,
               const BatchPlan& plan, const PerInput& each);

// The threads for `count` jobs: `requested` (0: the cores), at most kMaxJobs
// and `count`, at least 1 (batches, golden).
int job_count(int requested, std::size_t count);

// Runs task(i) for every i in [begin, end), each once, on `jobs` threads (the
// calling thread is one of them). An exception escaping a task is a bug in
// the caller: it ends the process (std::terminate), so tasks catch their own.
void parallel_for(std::size_t begin, std::size_t end, int jobs, const std::function<void(std::size_t)>& task);

// Every error as one line: library messages (librsvg, libxml, poppler) may
// hold newlines; they become "; ". The single rule for main and batches.
std::string one_line(std::string message);

// Creates `path` and its parents (mkdir -p): formats' one helper.
using formats::make_dirs;

}  // namespace splice::cmd
