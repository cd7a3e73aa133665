// Golden-image suites: a manifest of cases, each rendered by splice and
// compared with its reference PNG. `splice golden check|update` runs them;
// ctest runs one case per test (`--case NAME`).
//
// The manifest format (one case per line: NAME INPUT COMMAND ARGS… [| …]
// [[KEY=VALUE …]]), the outcomes and the reports are specified in
// docs/golden.md (installed as share/doc/splice/docs/golden.md); the parser is
// golden_manifest.cpp.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <splice/formats/image_diff.hpp>

namespace splice::cmd {

// A case name's bytes at most: the runner makes file names of it
// (NAME.stage1.log, NAME.expected.png), and a file name is at most 255.
inline constexpr std::size_t kMaxCaseName = 200;

struct GoldenCase {
    std::string name, input;
    // The splice commands; none for a picture made by another program (the
    // input is then the actual image: `NAME shot.png [options]`).
    std::vector<std::vector<std::string>> stages;
    formats::DiffOptions diff;
    formats::DiffLimits limits;
    std::string expect;  // another case's name, or empty
    long long line = 0;
};

struct Manifest {
    std::string path, dir;
    std::string made_with;
    std::vector<GoldenCase> cases;
};

// Throws Error(65) "MANIFEST:LINE:COL: …" for a malformed line, 66 if missing.
Manifest read_manifest(const std::string& path);

struct GoldenOptions {
    bool update = false;
    std::string out_dir = "golden-out";  // actual images, diffs, logs
    std::string report_dir;              // HTML report (empty: none)
    std::string junit;                   // JUnit XML file (empty: none)
    std::string depfile;                 // make rules: OUT/NAME.png from the manifest, input, includes, reference (empty: none)
    int jobs = 0;                        // 0: the cores (at most kMaxJobs)
    int shard_index = 1, shard_count = 1;  // run the K-th of N stable slices
    std::vector<std::string> only;         // case names (empty: all)
    std::string splice;                    // the splice binary the stages run
    bool json = false;                     // one splice.golden/1 document on stdout; the words on stderr
    bool annotations = false;              // ::error workflow commands on stderr (GITHUB_ACTIONS is set)
};

// JSON schemas (docs/json.md).
inline constexpr std::string_view kGoldenSchema = "splice.golden/1";
inline constexpr std::string_view kGoldenListSchema = "splice.golden-list/1";

// Runs the cases; prints one line per failure (and per update) and a summary.
// Returns 0 when nothing failed, 1 otherwise.
// With `update`, references written set the manifest's `# made-with:` line to
// this machine's library versions (a missing line is added in any case).
// With `annotations`, one `::error file=MANIFEST,line=N,title=…::…` line per
// failed case on stderr. The --report and --junit folders are made first.
int run_golden(const Manifest& manifest, const GoldenOptions& options);

// `golden list`: "NAME: INPUT -> REFERENCE" per selected case (for make), or
// with `json` one splice.golden-list/1 document.
int list_golden(const Manifest& manifest, const GoldenOptions& options);

// "X,Y,W,H" → rectangle; throws Error(64) naming `what`.
formats::IgnoreRect parse_ignore_rect(const std::string& text, const std::string& what);

// Which shard (1..count) a case name belongs to: FNV-1a of the name, so a
// case keeps its shard when others are added or removed.
int shard_of(const std::string& name, int count);

// ---- The manifest's paths and selection (golden_manifest.cpp) ----

// The folder of `path` ("." when it names none, "/" for a file at the root).
std::string directory_of(const std::string& path);
// `rel` under `dir` ("." leaves it as it is); an absolute `rel` as it is.
std::string join_path(const std::string& dir, const std::string& rel);
// A case's input and the reference it is compared with (expect='s when set).
std::string case_input(const Manifest& m, const GoldenCase& c);
std::string case_reference(const Manifest& m, const GoldenCase& c);
// A stage's output type: its --to, else svg for convert and png for the rest.
std::string stage_extension(const std::vector<std::string>& stage);
// Where stage `i` of `c` writes: OUT/NAME.png for the last, else
// OUT/NAME.stageN.EXT.
std::string stage_output(const std::string& out_dir, const GoldenCase& c, std::size_t i);
// The files a case's .pts input `include`s (read now, in reading order), for
// make; none for other inputs. An input that cannot be read gives the
// includes read before the error (the run reports the error).
std::vector<std::string> case_includes(const Manifest& m, const GoldenCase& c);
// The cases of --case and --shard in manifest order; Error(64) for a --case
// that names none.
std::vector<const GoldenCase*> select_cases(const Manifest& m, const GoldenOptions& o);
// The manifest text with its `# made-with:` line set to `versions`: replaced
// in place, or added after the comment lines that open the file.
std::string with_made_with(const std::string& text, const std::string& versions);

}  // namespace splice::cmd
