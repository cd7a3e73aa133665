// What a golden run found, and the reports made from it: the HTML report
// (--report DIR: index.html and the three pictures of each case, failures
// first), the JUnit XML (--junit FILE), GitHub Actions annotations (one
// `::error` line per failed case, on the manifest line that defines it) and
// the splice.golden/1 JSON document (--json, cases in manifest order).
// Names and messages go into the HTML and the XML through one escape,
// markup_text below.
#pragma once

#include <string>
#include <vector>

#include "golden_runner.hpp"

namespace splice::cmd {

enum class Status { pass, fail, xfail, xpass, created, updated };
inline constexpr int kStatusCount = 6;

// "PASS", "FAIL", "XFAIL", "XPASS", "CREATED", "UPDATED".
const char* status_name(Status s);
// FAIL and XPASS fail a run.
inline bool is_failure(Status s) { return s == Status::fail || s == Status::xpass; }

struct Outcome {
    Status status = Status::pass;
    std::string message;
    std::string actual, reference, diff;  // paths (may be empty)
    std::string figures;                  // the comparison with the reference, splice.compare JSON (may be empty)
    std::string accept;                   // a failure `golden update` can accept: the command that does (else empty)
    double seconds = 0;
};

// The cases run (in the order they ran), their outcomes, and the run's figures.
struct GoldenRun {
    const Manifest& manifest;
    std::vector<const GoldenCase*> cases;
    std::vector<Outcome> outcomes;  // outcomes[i] is cases[i]'s
    double seconds = 0;
    std::string versions;  // this machine's libraries ("" when not asked)
    bool update = false;

    long long count(Status s) const;
    long long failed() const { return count(Status::fail) + count(Status::xpass); }
};

// Valid UTF-8 with & < > " escaped, newlines, tabs and carriage returns as
// character references (an attribute would read them as spaces) and other
// control characters as spaces: safe in XML or HTML text and attribute values.
std::string markup_text(const std::string& s);

// `word` as one shell word: as it is when it holds only [A-Za-z0-9_./:=,+@%-]
// (and is not empty), else in single quotes ('\'' for a quote inside).
std::string shell_word(const std::string& word);

// `splice golden update MANIFEST --case NAME`: the command that makes a
// failed case's actual picture its reference (the manifest as the user named it).
std::string update_command(const Manifest& m, const GoldenCase& c);

// The `splice compare` command that reproduces a failed case's comparison.
std::string compare_command(const GoldenCase& c, const Outcome& o);

// The `::error file=MANIFEST,line=N,title=golden NAME::…` line of a failed case.
std::string annotation(const Manifest& m, const GoldenCase& c, const Outcome& r);

// DIR/index.html and the pictures beside it; the folder is made.
void write_html_report(const std::string& dir, const GoldenRun& run);
void write_junit(const std::string& path, const GoldenRun& run);
// The splice.golden/1 document, one '\n' at the end.
std::string golden_json(const GoldenRun& run);

}  // namespace splice::cmd
