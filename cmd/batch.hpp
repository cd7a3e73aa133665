// Batch work: one job per input, run on a pool of threads, with the failure
// of one input reported and the rest completed.
//
// Every command that reads one input takes many. Commands that write files
// (render, convert -o DIR/) run the jobs in any order; commands that write
// to standard output (info, sample, flatten, convert) print the results in
// input order, each under a `==> NAME <==` header as head(1) does when there
// is more than one input (JSON: one document per line instead, JSON lines).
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

#include <splice/formats/depfile.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/pts_reader.hpp>

namespace splice::cmd {

// 64 signal slots in formats/output.cpp, two per job to spare.
inline constexpr int kMaxJobs = 32;

struct BatchOptions {
    int jobs = 0;  // 0: the number of cores
    bool quiet = false;
};

// Declares -j/--jobs and -q/--quiet on `sub`.
void add_batch_options(CLI::App* sub, BatchOptions& o);

// The threads for `count` jobs: `requested` (0: the cores), at most kMaxJobs
// and `count`, at least 1.
int job_count(int requested, std::size_t count);

// Runs task(i) for every i in [begin, end), each once, on `jobs` threads (the
// calling thread is one of them). An exception escaping a task is a bug in
// the caller: it ends the process (std::terminate), so tasks catch their own.
void parallel_for(std::size_t begin, std::size_t end, int jobs, const std::function<void(std::size_t)>& task);

// Every error as one line: library messages (librsvg, libxml, poppler) may
// hold newlines; they become "; ". The single rule for main and batches.
std::string one_line(std::string message);

// An exception as splice reports it: the sysexits status and the line
// without "splice: " (Error: its own; bad_alloc: out of memory, 70; others:
// internal error, 70).
struct Failure {
    int code = 0;
    std::string message;
};
Failure failure_of(std::exception_ptr e);

// Runs job(i) for each input (writing its own files). Returns the first
// failed input's status, or 0.
int run_file_batch(const std::vector<std::string>& inputs, const BatchOptions& options,
                   const std::function<void(std::size_t)>& job);

// Runs job(i, out) for each input with `out` held in memory, then writes
// the results to `output` ("-" or a file, written atomically at the end) in
// input order: with head(1)'s headers when there are several inputs, or,
// with `json_lines`, each document on one line. Returns as run_file_batch.
int run_stdout_batch(const std::vector<std::string>& inputs, const BatchOptions& options, const std::string& output,
                     bool json_lines, const std::function<void(std::size_t, formats::Output&)>& job);

// ---- outputs named after inputs, and depfiles ----

// Whether -o names a folder: it ends in '/' or is an existing directory.
bool is_folder(const std::string& output);

// Creates `path` and its parents (mkdir -p); Error 73 when it cannot.
void make_dirs(const std::string& path);

// The output for each input in folder `dir`: DIR/STEM.EXT (`a/b.pts` →
// DIR/b.EXT). Creates the folder. Error 64 for standard input (no name to
// derive one from) and for two inputs that would write the same file.
std::vector<std::string> folder_targets(const std::vector<std::string>& inputs, const std::string& dir,
                                        const std::string& ext);

// Declares --depfile on `sub`.
void add_depfile_option(CLI::App* sub, std::string& path);

// One make rule per output, collected from the jobs (thread-safe) and
// written in input order; see formats/depfile.hpp. Inactive (no rules kept)
// when no --depfile was given.
class Depfile {
public:
    Depfile(std::string path, std::size_t inputs) : path_(std::move(path)), rules_(path_.empty() ? 0 : inputs) {}
    bool active() const { return !path_.empty(); }
    // Reader options for input `index`: includes recorded into its rule.
    // `target`: the output being written for that input (includes may not name it).
    formats::PtsOptions reader_options(std::size_t index, const std::string& target = {});
    // Input `index` made `target` from `inputs` (and what reader_options recorded).
    void made(std::size_t index, const std::string& target, std::vector<std::string> inputs);
    // Writes the rules of the outputs made (a failed input has none); usage
    // error 64 up front when there is no output file to name.
    void write() const;
    // --depfile needs -o, may not name an input (73) or the output (64), and
    // its folder is made before any work (so a bad --depfile never leaves
    // the outputs made without their rules).
    static void require_file_output(const std::string& depfile, const std::string& output,
                                    const std::vector<std::string>& inputs);

private:
    std::string path_;
    std::vector<formats::DepRule> rules_;
};

// JSON text on one line: the newlines between tokens and the indentation
// after them removed (JSON strings hold no raw newline), one '\n' at the end.
std::string json_line(std::string_view json);

}  // namespace splice::cmd
