// splice golden check|update|list MANIFEST: golden-image suites (ours and users').
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <splice/formats/errors.hpp>
#include <splice/formats/files.hpp>

#include "batch.hpp"
#include "commands.hpp"
#include "output_options.hpp"
#include "golden_runner.hpp"
#include "validators.hpp"

namespace splice::cmd {
namespace {

using namespace splice::formats;

struct GoldenCli {
    std::string manifest;
    std::string shard;
    GoldenOptions options;
};

std::string self_exe() {
    std::vector<char> buf(4096);
    ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
    if (n <= 0) throw Error(kExitSoftware, "cannot find the splice binary (/proc/self/exe)");
    return std::string(buf.data(), static_cast<std::size_t>(n));
}

// Where `path` lands: its folder resolved (links, "..") and its own name, or
// the path itself when the folder does not exist; so two paths that name one
// file compare equal whether the file exists or not.
std::string place_of(const std::string& path) {
    std::string dir = directory_of(path), name = path.substr(path.rfind('/') == std::string::npos ? 0 : path.rfind('/') + 1);
    std::unique_ptr<char, decltype(&std::free)> real(realpath(dir.c_str(), nullptr), &std::free);
    if (!real) return path;
    return std::string(real.get()) + "/" + name;
}

// The files a run reads and must never write: the manifest, every reference
// and xfail image, every input. Each is kept as named, where it lands, and
// (when it exists) the file it resolves to.
class Protected {
public:
    explicit Protected(const Manifest& m) {
        add(m.path);
        for (const auto& c : m.cases) {
            add(join_path(m.dir, c.name + ".png"));
            add(join_path(m.dir, c.name + ".xfail.png"));
            add(case_input(m, c));
        }
    }
    // The protected file (as named) that writing `target` would replace, or "".
    std::string hit(const std::string& target) const {
        std::string place = place_of(target);
        struct stat t {};
        const bool exists = ::stat(target.c_str(), &t) == 0;
        for (const auto& f : files_) {
            if (place == f.place || (!f.real.empty() && place == f.real)) return f.path;
            if (exists && f.exists && f.dev == t.st_dev && f.ino == t.st_ino) return f.path;  // a hard link
        }
        return "";
    }

private:
    struct File {
        std::string path, place, real;
        bool exists = false;
        dev_t dev = 0;
        ino_t ino = 0;
    };
    void add(const std::string& path) {
        File f{path, place_of(path), "", false, 0, 0};
        std::unique_ptr<char, decltype(&std::free)> real(realpath(path.c_str(), nullptr), &std::free);
        if (real) f.real = real.get();
        struct stat s {};
        if (::stat(path.c_str(), &s) == 0) f.exists = true, f.dev = s.st_dev, f.ino = s.st_ino;
        files_.push_back(std::move(f));
    }
    std::vector<File> files_;
};

// Before any case runs: the files a run writes must not land on the manifest,
// a reference, an xfail image or an input. --out (64): every stage output, log
// and diff image; a stage's own --depfile (65, at its manifest line); --junit,
// --depfile and the --report files (73, as for every output that would
// overwrite an input).
void refuse_overwriting_inputs(const Manifest& m, const GoldenOptions& o) {
    const Protected keep(m);
    for (const GoldenCase* c : select_cases(m, o)) {
        std::vector<std::string> writes{o.out_dir + "/" + c->name + ".diff.png"};
        for (std::size_t i = 0; i < c->stages.size(); ++i) {
            const auto& st = c->stages[i];
            writes.push_back(stage_output(o.out_dir, *c, i));
            writes.push_back(o.out_dir + "/" + c->name + ".stage" + std::to_string(i + 1) + ".log");
            for (std::size_t w = 0; w < st.size(); ++w) {
                std::string dep;
                if (st[w] == "--depfile" && w + 1 < st.size()) dep = st[w + 1];
                else if (st[w].rfind("--depfile=", 0) == 0) dep = st[w].substr(10);
                if (dep.empty()) continue;
                if (std::string hit = keep.hit(dep); !hit.empty())
                    throw Error(kExitData, located(m.path, c->line, 1, "case " + quote(c->name) + ": --depfile " + dep +
                                                                           " would overwrite " + hit +
                                                                           ", which the suite reads; give it a file of its own"));
            }
        }
        if (c->stages.empty() && case_input(m, *c) == case_reference(m, *c))
            throw Error(kExitData, located(m.path, c->line, 1, "case " + quote(c->name) + ": its image " + case_input(m, *c) +
                                                                   " is its own reference; the picture made elsewhere goes in a file of its own"));
        for (const auto& w : writes)
            if (std::string hit = keep.hit(w); !hit.empty())
                throw Error(kExitUsage, "--out " + o.out_dir + ": " + w + " (written by case " + quote(c->name) +
                                            ") would overwrite " + hit + ", which the suite reads; give --out a folder of its own (default golden-out)");
    }
    // In the words of every command's refusal (compare --diff, -o).
    auto refuse = [&](const std::string& target) {
        if (!keep.hit(target).empty()) throw Error(kExitUsage, target + ": refusing to overwrite the input file");
    };
    if (!o.junit.empty()) refuse(o.junit);
    if (!o.depfile.empty()) refuse(o.depfile);
    if (o.report_dir.empty()) return;
    refuse(o.report_dir + "/index.html");
    for (const auto& c : m.cases)
        for (const char* kind : {".expected.png", ".actual.png", ".diff.png"}) refuse(o.report_dir + "/" + c.name + kind);
}

void parse_shard(const GoldenCli& g, GoldenOptions& o) {
    if (!g.shard.empty()) {
        auto slash = g.shard.find('/');
        int k = 0, n = 0;
        try {
            if (slash == std::string::npos) throw 0;
            std::size_t used = 0;
            k = std::stoi(g.shard.substr(0, slash), &used);
            if (used != slash) throw 0;
            n = std::stoi(g.shard.substr(slash + 1), &used);
            if (used != g.shard.size() - slash - 1) throw 0;
        } catch (...) {
            k = n = 0;
        }
        if (n < 1 || k < 1 || k > n) throw Error(kExitUsage, "--shard: expected K/N with 1 <= K <= N, found " + quote(g.shard));
        o.shard_index = k;
        o.shard_count = n;
    }
}

int run(GoldenCli& g, bool update) {
    GoldenOptions o = g.options;
    o.update = update;
    o.splice = self_exe();
    // In a GitHub Actions job, failures also become annotations on the manifest's lines.
    const char* actions = std::getenv("GITHUB_ACTIONS");
    o.annotations = actions && std::string(actions) == "true";
    parse_shard(g, o);
    Manifest m = read_manifest(g.manifest);
    refuse_overwriting_inputs(m, o);
    return run_golden(m, o);
}

int list(GoldenCli& g) {
    GoldenOptions o = g.options;
    parse_shard(g, o);
    return list_golden(read_manifest(g.manifest), o);
}

// The options of check, update and list: which cases, and JSON.
void add_selection(CLI::App* sub, GoldenCli& g) {
    sub->add_option("manifest", g.manifest, "the manifest (its format: splice golden --help, man splice, docs/golden.md in the installed documentation)")->required();
    sub->add_option("--case", g.options.only, "only this case (repeatable)")->allow_extra_args(false);
    sub->add_option("--shard", g.shard, "K/N: the K-th of N stable slices (for CI matrices)");
    add_json_flag(sub, g.options.json, std::string(kGoldenSchema) + "; list: " + std::string(kGoldenListSchema),
                  "the lines go to stderr (docs/json.md)");
}

void add_common(CLI::App* sub, GoldenCli& g) {
    add_selection(sub, g);
    sub->add_option("--out", g.options.out_dir, "directory for actual images, diffs and logs (default golden-out)");
    sub->add_option("-j,--jobs", g.options.jobs,
                    "cases run in parallel (default: the cores; at most 32, so a signal always reaches every running stage)")
        ->check(whole_number_between(1, kMaxJobs));
    sub->add_option("--depfile", g.options.depfile,
                    "write make rules: OUT/NAME.png from the manifest, the input, the files it includes and the reference");
}

}  // namespace

void setup_golden(CLI::App& app) {
    auto g = std::make_shared<GoldenCli>();
    CLI::App* golden = app.add_subcommand(
        "golden",
        "Golden-image suites: render every case of a manifest and compare it with its reference PNG.\n\n"
        "A manifest line is NAME INPUT COMMAND ARGS… [| COMMAND ARGS…] [[threshold=T max-diff-pixels=N …]],\n"
        "or NAME IMAGE.png [[…]] for a picture another program made (matplotlib, a browser screenshot);\n"
        "the reference is NAME.png beside the manifest (NAME.xfail.png: today's known-wrong picture).\n"
        "INPUT is relative to the manifest; the runner appends each stage's input and -o FILE; `|` feeds\n"
        "one stage's output to the next; the last stage must give PNG. The options in [...]:\n"
        "threshold=T channel-tolerance=C max-diff-pixels=N max-diff-ratio=R ignore-antialiasing\n"
        "ignore=X,Y,W,H expect=OTHER (compare with OTHER's reference). `# ` starts a comment;\n"
        "\"double quotes\" keep blanks; a `# made-with:` line records the references' library versions.\n"
        "The whole format: docs/golden.md in the installed documentation (see man splice).\n\n"
        "Examples:\n"
        "  splice golden check golden/MANIFEST --report out/report --junit out/golden.xml -j 2\n"
        "  splice golden check golden/MANIFEST --case show-casteljau-0.5\n"
        "  splice golden check golden/MANIFEST --shard 2/4      # CI matrix job 2 of 4\n"
        "  splice golden update golden/MANIFEST                 # rewrite the references that changed\n"
        "  splice golden update golden/MANIFEST --case show-comb  # accept one case (a failure prints this)\n"
        "  splice golden list golden/MANIFEST                   # NAME: INPUT -> REFERENCE, for make\n\n"
        "In a GitHub Actions job (GITHUB_ACTIONS=true) each failed case is also an ::error annotation\n"
        "on its MANIFEST line.");
    golden->require_subcommand(1);
    CLI::App* check = golden->add_subcommand(
        "check", "Render every case and compare; one line per failure, a summary; exit 1 if any failed.\n\n"
                 "Example:\n  splice golden check golden/MANIFEST --report out/report -j 2");
    add_common(check, *g);
    check->add_option("--report", g->options.report_dir, "write an HTML report (expected, actual, diff) into DIR (made if missing)");
    check->add_option("--junit", g->options.junit, "write JUnit XML for CI dashboards (its folder made if missing)");
    check->callback([g] { g_status = run(*g, false); });
    CLI::App* update = golden->add_subcommand(
        "update", "Render every case and rewrite the references that changed (beyond the case's tolerances),\n"
                  "listing them, and record this machine's library versions in the manifest's\n"
                  "`# made-with:` line. Cases with expect= or an xfail image are only checked.\n\n"
                  "Example:\n  splice golden update golden/MANIFEST");
    add_common(update, *g);
    update->callback([g] { g_status = run(*g, true); });
    CLI::App* list_cmd = golden->add_subcommand(
        "list", "Print each case's input and reference, one line per case: NAME: INPUT -> REFERENCE\n"
                "(paths as the runner uses them), or with --json the cases with their stages.\n\n"
                "Example:\n  splice golden list golden/MANIFEST | sed 's/^[^:]*: //'");
    add_selection(list_cmd, *g);
    list_cmd->callback([g] { g_status = list(*g); });
}

}  // namespace splice::cmd
