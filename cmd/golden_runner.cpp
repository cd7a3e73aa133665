#include "golden_runner.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <mutex>

#include <splice/formats/errors.hpp>
#include <splice/formats/files.hpp>
#include <splice/formats/graphics.hpp>
#include <splice/formats/input.hpp>
#include <splice/formats/number.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/pts_reader.hpp>
#include <splice/formats/text.hpp>

#include "batch.hpp"
#include "messages.hpp"
#include "spawn.hpp"

namespace splice::cmd {

using namespace splice::formats;

namespace {

struct Word {
    std::string text;
    std::size_t column;  // 1-based
    bool quoted = false;
};

std::vector<Word> split_words(std::string_view line, const std::string& file, long long line_no) {
    std::vector<Word> out;
    std::size_t i = 0;
    while (i < line.size()) {
        if (line[i] == ' ' || line[i] == '\t') { ++i; continue; }
        // A comment starts with '#' followed by a blank (or the end), so colors like #ffd700 are arguments.
        if (line[i] == '#' && (i + 1 == line.size() || line[i + 1] == ' ' || line[i + 1] == '\t')) break;
        Word w;
        w.column = i + 1;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') {
            if (line[i] == '"') {
                std::size_t close = line.find('"', i + 1);
                if (close == std::string_view::npos)
                    throw Error(kExitData, located(file, line_no, static_cast<long long>(i + 1), "unterminated quote"));
                w.text.append(line.substr(i + 1, close - i - 1));
                w.quoted = true;
                i = close + 1;
            } else {
                w.text += line[i++];
            }
        }
        out.push_back(std::move(w));
    }
    return out;
}

bool valid_name(const std::string& n) {
    if (n.empty()) return false;
    for (char c : n)
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.')) return false;
    return true;
}

std::string directory_of(const std::string& path) {
    auto slash = path.rfind('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

std::string join(const std::string& dir, const std::string& rel) {
    if (!rel.empty() && rel[0] == '/') return rel;
    return dir == "." ? rel : dir + "/" + rel;
}

void apply_option(GoldenCase& c, const Word& w, const std::string& file, long long line) {
    auto bad = [&](const std::string& m) { throw Error(kExitData, located(file, line, static_cast<long long>(w.column), m)); };
    std::string key = w.text, value;
    if (auto eq = key.find('='); eq != std::string::npos) {
        value = key.substr(eq + 1);
        key = key.substr(0, eq);
    }
    auto number = [&](double lo, double hi) {
        auto v = parse_number(value);
        if (!v || *v < lo || *v > hi) bad(key + " needs a number in [" + number_string(lo) + ", " + number_string(hi) + "], found " + quote(value));
        return *v;
    };
    if (key == "threshold") c.diff.threshold = number(0, 1);
    else if (key == "channel-tolerance") c.diff.channel_tolerance = static_cast<int>(number(0, 255));
    else if (key == "max-diff-pixels") c.limits.max_diff_pixels = static_cast<long long>(number(0, 1e18));
    else if (key == "max-diff-ratio") c.limits.max_diff_ratio = number(0, 1);
    else if (key == "ignore-antialiasing" && (value.empty() || value == "true")) c.diff.ignore_antialiasing = true;
    else if (key == "ignore") {
        try {
            c.diff.ignore.push_back(parse_ignore_rect(value, "ignore"));
        } catch (const Error& e) {
            bad(e.what());
        }
    } else if (key == "expect" && valid_name(value)) c.expect = value;
    else bad("unknown case option " + quote(w.text) +
             " (expected threshold=, channel-tolerance=, max-diff-pixels=, max-diff-ratio=, ignore-antialiasing, "
             "ignore=X,Y,W,H, expect=CASE)");
}

GoldenCase parse_case(const std::vector<Word>& words, const std::string& file, long long line) {
    auto bad = [&](const Word& w, const std::string& m) {
        throw Error(kExitData, located(file, line, static_cast<long long>(w.column), m));
    };
    GoldenCase c;
    c.line = line;
    if (!valid_name(words[0].text)) bad(words[0], "case names are kebab-case ([a-z0-9._-]), found " + quote(words[0].text));
    c.name = words[0].text;
    if (words.size() < 3) bad(words.back(), "expected NAME INPUT COMMAND [ARGS…]");
    c.input = words[1].text;
    std::size_t end = words.size();
    // Trailing [options].
    for (std::size_t i = 2; i < words.size(); ++i)
        if (!words[i].quoted && words[i].text.rfind('[', 0) == 0) {
            end = i;
            break;
        }
    if (end < words.size()) {
        std::vector<Word> opts(words.begin() + static_cast<std::ptrdiff_t>(end), words.end());
        opts.front().text.erase(0, 1);
        if (opts.back().text.empty() || opts.back().text.back() != ']') bad(opts.back(), "expected ']' at the end of the options");
        opts.back().text.pop_back();
        for (const auto& w : opts)
            if (!w.text.empty()) apply_option(c, w, file, line);
    }
    c.stages.emplace_back();
    for (std::size_t i = 2; i < end; ++i) {
        if (!words[i].quoted && words[i].text == "|") {
            if (c.stages.back().empty()) bad(words[i], "empty stage before '|'");
            c.stages.emplace_back();
            continue;
        }
        c.stages.back().push_back(words[i].text);
    }
    if (c.stages.back().empty()) bad(words.back(), "empty stage at the end");
    return c;
}

std::string stage_extension(const std::vector<std::string>& stage) {
    for (std::size_t i = 0; i + 1 < stage.size(); ++i)
        if (stage[i] == "--to") return stage[i + 1];
    return stage[0] == "convert" ? "svg" : "png";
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

// Names and messages in the HTML report and the JUnit XML: text.hpp's
// escaping, newlines kept as character references (a newline in a JUnit
// message attribute would read as a space).
std::string html_escape(const std::string& s) { return xml_escape_verbatim(s, XmlPlace::attribute); }

enum class Status { pass, fail, xfail, xpass, created, updated };

const char* status_name(Status s) {
    switch (s) {
    case Status::pass: return "PASS";
    case Status::fail: return "FAIL";
    case Status::xfail: return "XFAIL";
    case Status::xpass: return "XPASS";
    case Status::created: return "CREATED";
    case Status::updated: return "UPDATED";
    }
    return "?";
}

struct Outcome {
    Status status = Status::pass;
    std::string message;
    std::string actual, reference, diff;  // paths (may be empty)
    std::string figures;                  // the comparison with the reference, splice.compare JSON (may be empty)
    double seconds = 0;
};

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
    std::string reference_of(const std::string& name) const { return join(m_.dir, name + ".png"); }

    // Runs the stages; returns the final PNG's path.
    std::string render(const GoldenCase& c, Outcome& out) {
        std::string in = join(m_.dir, c.input);
        for (std::size_t i = 0; i < c.stages.size(); ++i) {
            const auto& st = c.stages[i];
            bool last = i + 1 == c.stages.size();
            std::string ext = stage_extension(st);
            if (last && ext != "png")
                throw Error(kExitData, located(m_.path, c.line, 1, "the last stage must write PNG, not " + ext));
            std::string target = o_.out_dir + "/" + c.name + (last ? "" : ".stage" + std::to_string(i + 1)) + "." + ext;
            std::string log = o_.out_dir + "/" + c.name + ".stage" + std::to_string(i + 1) + ".log";
            std::vector<std::string> argv{o_.splice};
            argv.insert(argv.end(), st.begin(), st.end());
            argv.push_back(in);
            argv.push_back("-o");
            argv.push_back(target);
            int rc = splice_run_and_wait(argv, log);
            if (rc != 0) {
                std::string cmd;
                for (const auto& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
                out.message = "stage " + std::to_string(i + 1) + " failed (exit " + std::to_string(rc) + "): " + cmd +
                              "\n  " + first_line(log);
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
        std::string xfail = join(m_.dir, c.name + ".xfail.png");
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
        if (!file_exists(out.reference)) {
            out.status = Status::fail;
            out.message = "no reference image " + out.reference + " (run: splice golden update " + m_.path + ")";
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
        return out;
    }

    const Manifest& m_;
    const GoldenOptions& o_;
};

std::string compare_command(const GoldenCase& c, const Outcome& o) {
    std::string s = "splice compare " + o.actual + " " + o.reference + " --diff " + o.diff;
    char buf[64];
    if (c.diff.threshold > 0) { std::snprintf(buf, sizeof buf, " --threshold %g", c.diff.threshold); s += buf; }
    if (c.diff.channel_tolerance > 0) s += " --channel-tolerance " + std::to_string(c.diff.channel_tolerance);
    if (c.limits.max_diff_pixels >= 0) s += " --max-diff-pixels " + std::to_string(c.limits.max_diff_pixels);
    if (c.limits.max_diff_ratio >= 0) { std::snprintf(buf, sizeof buf, " --max-diff-ratio %g", c.limits.max_diff_ratio); s += buf; }
    if (c.diff.ignore_antialiasing) s += " --ignore-antialiasing";
    for (const auto& r : c.diff.ignore)
        s += " --ignore " + std::to_string(r.x) + "," + std::to_string(r.y) + "," + std::to_string(r.width) + "," +
             std::to_string(r.height);
    return s;
}

void write_report(const std::string& dir, const Manifest& m, const std::vector<const GoldenCase*>& cases,
                  const std::vector<Outcome>& outcomes) {
    make_dirs(dir);
    std::string html =
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>splice golden report</title>\n"
        "<style>body{font-family:sans-serif}td,th{padding:4px 8px;vertical-align:top;border-bottom:1px solid #ddd}"
        "img{max-width:420px;background:repeating-conic-gradient(#eee 0 25%,#fff 0 50%) 0 0/16px 16px}"
        ".FAIL,.XPASS{color:#b00}.PASS,.XFAIL{color:#070}</style></head><body>\n<h1>splice golden: " +
        xml_escape(m.path) + "</h1>\n<table><tr><th>case</th><th>status</th><th>expected</th><th>actual</th><th>diff</th></tr>\n";
    auto copy = [&](const std::string& from, const std::string& name) -> std::string {
        if (from.empty() || !file_exists(from)) return "";
        try {
            write_atomically(dir + "/" + name, read_binary(from));
        } catch (const Error&) {
            return "";
        }
        return "<img src=\"" + xml_escape(name) + "\">";
    };
    // Failures first, then the rest in manifest order.
    std::vector<std::size_t> order(cases.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        auto bad = [&](std::size_t i) { return outcomes[i].status == Status::fail || outcomes[i].status == Status::xpass; };
        return bad(a) && !bad(b);
    });
    for (std::size_t i : order) {
        const auto& c = *cases[i];
        const auto& o = outcomes[i];
        std::string st = status_name(o.status);
        html += "<tr><td>" + xml_escape(c.name) + "</td><td class=\"" + st + "\">" + st + "<br><small>" +
                xml_escape(o.message) + "</small></td><td>" + copy(o.reference, c.name + ".expected.png") + "</td><td>" +
                copy(o.actual, c.name + ".actual.png") + "</td><td>" + copy(o.diff, c.name + ".diff.png") + "</td></tr>\n";
    }
    html += "</table></body></html>\n";
    write_atomically(dir + "/index.html", html);
}

void write_junit(const std::string& path, const std::vector<const GoldenCase*>& cases, const std::vector<Outcome>& outcomes,
                 double seconds) {
    long long failures = 0, skipped = 0;
    for (const auto& o : outcomes) {
        failures += o.status == Status::fail || o.status == Status::xpass;
        skipped += o.status == Status::xfail;
    }
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3f", seconds);
    std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n<testsuite name=\"golden\" tests=\"" +
                    std::to_string(cases.size()) + "\" failures=\"" + std::to_string(failures) + "\" skipped=\"" +
                    std::to_string(skipped) + "\" time=\"" + buf + "\">\n";
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const auto& o = outcomes[i];
        std::snprintf(buf, sizeof buf, "%.3f", o.seconds);
        x += "  <testcase classname=\"golden\" name=\"" + html_escape(cases[i]->name) + "\" time=\"" + buf + "\"";
        if (o.status == Status::fail || o.status == Status::xpass)
            x += "><failure message=\"" + html_escape(o.message) + "\">" + html_escape(o.message) +
                 (o.diff.empty() ? "" : "\ndiff image: " + html_escape(o.diff)) + "</failure></testcase>\n";
        else if (o.status == Status::xfail)
            x += "><skipped message=\"expected failure (xfail image)\"/></testcase>\n";
        else
            x += "/>\n";
    }
    x += "</testsuite>\n</testsuites>\n";
    write_atomically(path, x);
}

// A GitHub Actions workflow command's data: %, CR and LF escaped; in a
// property value (file=, title=) also ':' and ','.
std::string actions_escape(const std::string& s, bool property) {
    std::string out;
    for (char c : s) {
        if (c == '%') out += "%25";
        else if (c == '\r') out += "%0D";
        else if (c == '\n') out += "%0A";
        else if (property && c == ':') out += "%3A";
        else if (property && c == ',') out += "%2C";
        else out += c;
    }
    return out;
}

std::string json_or_null(const std::string& s) { return s.empty() ? "null" : json_quote(s); }

std::string seconds_text(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", s);
    return buf;
}

// The manifest with its `# made-with:` line set to `versions`: replaced in
// place, or added after the comment lines that open the file.
std::string with_made_with(const std::string& text, const std::string& versions) {
    const std::string tag = "# made-with:";
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t nl = text.find('\n', start);
        lines.push_back(text.substr(start, nl == std::string::npos ? std::string::npos : nl - start));
        start = nl == std::string::npos ? text.size() : nl + 1;
    }
    bool replaced = false;
    std::size_t header = 0;  // lines of the opening comment block
    bool in_header = true;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        std::size_t ws = lines[i].find_first_not_of(" \t");
        std::string_view t = ws == std::string::npos ? std::string_view{} : std::string_view(lines[i]).substr(ws);
        const bool comment = !t.empty() && t[0] == '#';  // before lines[i] is replaced (t views it)
        if (t.substr(0, tag.size()) == tag) {
            lines[i] = lines[i].substr(0, ws) + tag + " " + versions;
            replaced = true;
        }
        if (in_header && comment) header = i + 1;
        else in_header = false;
    }
    if (!replaced) lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(header), tag + " " + versions);
    std::string out;
    for (const auto& l : lines) out += l + "\n";
    return out;
}

}  // namespace

IgnoreRect parse_ignore_rect(const std::string& text, const std::string& what) {
    IgnoreRect r;
    long long v[4];
    int n = 0;
    std::size_t start = 0;
    while (n < 4) {
        std::size_t comma = text.find(',', start);
        std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        auto d = parse_number(part);
        if (!d || *d < 0 || *d != static_cast<double>(static_cast<long long>(*d)) || *d > 1e9) break;
        v[n++] = static_cast<long long>(*d);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (n != 4 || std::count(text.begin(), text.end(), ',') != 3)
        throw Error(kExitUsage, what + ": expected X,Y,W,H (whole pixels), found " + quote(text));
    r.x = v[0], r.y = v[1], r.width = v[2], r.height = v[3];
    return r;
}

int shard_of(const std::string& name, int count) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : name) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return static_cast<int>(h % static_cast<std::uint64_t>(count)) + 1;
}

Manifest read_manifest(const std::string& path) {
    Manifest m;
    m.path = path;
    m.dir = directory_of(path);
    LineReader in(path);
    std::string_view line;
    while (in.next(line)) {
        std::string_view t = line;
        while (!t.empty() && (t.front() == ' ' || t.front() == '\t')) t.remove_prefix(1);
        const std::string_view tag = "# made-with:";
        if (t.substr(0, tag.size()) == tag) {
            std::string_view v = t.substr(tag.size());
            while (!v.empty() && v.front() == ' ') v.remove_prefix(1);
            m.made_with = std::string(v);
            continue;
        }
        auto words = split_words(line, in.name(), in.line_number());
        if (words.empty()) continue;
        GoldenCase c = parse_case(words, in.name(), in.line_number());
        for (const auto& other : m.cases)
            if (other.name == c.name)
                throw Error(kExitData, located(in.name(), c.line, 1, "case " + quote(c.name) + " already defined on line " +
                                                                      std::to_string(other.line)));
        m.cases.push_back(std::move(c));
    }
    for (const auto& c : m.cases) {
        if (c.expect.empty()) continue;
        bool found = std::any_of(m.cases.begin(), m.cases.end(), [&](const GoldenCase& o) { return o.name == c.expect; });
        if (!found || c.expect == c.name)
            throw Error(kExitData, located(in.name(), c.line, 1, "expect=" + c.expect + " names no other case"));
    }
    if (m.cases.empty()) throw Error(kExitData, in.name() + ": no cases");
    return m;
}

std::vector<const GoldenCase*> select_cases(const Manifest& m, const GoldenOptions& o) {
    std::vector<const GoldenCase*> cases;
    for (const auto& name : o.only)
        if (std::none_of(m.cases.begin(), m.cases.end(), [&](const GoldenCase& c) { return c.name == name; }))
            throw Error(kExitUsage, "--case: no case " + quote(name) + " in " + m.path);
    for (const auto& c : m.cases) {
        if (!o.only.empty() && std::find(o.only.begin(), o.only.end(), c.name) == o.only.end()) continue;
        if (o.shard_count > 1 && shard_of(c.name, o.shard_count) != o.shard_index) continue;
        cases.push_back(&c);
    }
    return cases;
}

std::string case_input(const Manifest& m, const GoldenCase& c) { return join(m.dir, c.input); }

std::string case_reference(const Manifest& m, const GoldenCase& c) {
    return join(m.dir, (c.expect.empty() ? c.name : c.expect) + ".png");
}

int run_golden(const Manifest& m, const GoldenOptions& o) {
    std::vector<const GoldenCase*> cases = select_cases(m, o);
    make_dirs(o.out_dir);
    // The report's and the JUnit file's folders now, not after the run: a
    // folder that cannot be made fails before any case (73), and one that is
    // merely missing is made (CI artifacts go to fresh paths).
    if (!o.report_dir.empty()) make_dirs(o.report_dir);
    if (!o.junit.empty()) make_dirs(directory_of(o.junit));
    // With --json the document is stdout's; the words go to stderr.
    std::FILE* text = o.json ? stderr : stdout;
    // The libraries' versions load every graphics module: only when a
    // made-with line is compared or written.
    std::string versions = !m.made_with.empty() || o.update ? graphics_versions().libraries : std::string();
    if (!m.made_with.empty() && m.made_with != versions)
        std::fprintf(text, "note: the references were made with %s; this machine has %s\n", m.made_with.c_str(),
                     versions.c_str());

    auto t0 = std::chrono::steady_clock::now();
    std::vector<Outcome> outcomes(cases.size());
    std::mutex print;
    Runner runner(m, o);
    auto run_case = [&](std::size_t i) {
        {
            outcomes[i] = runner.run(*cases[i]);
            const Outcome& r = outcomes[i];
            std::lock_guard<std::mutex> lock(print);
            const GoldenCase& c = *cases[i];
            if (r.status == Status::fail || r.status == Status::xpass) {
                std::fprintf(text, "%s %s: %s\n", status_name(r.status), c.name.c_str(), r.message.c_str());
                if (!r.diff.empty())
                    std::fprintf(text, "  diff image: %s   (view: xdg-open %s)\n  reproduce:  %s\n", r.diff.c_str(),
                                 r.diff.c_str(), compare_command(c, r).c_str());
                if (o.annotations) {
                    // One workflow command per failed case, on the manifest line that defines it.
                    std::string msg = std::string(status_name(r.status)) + " " + c.name + ": " + r.message +
                                      (r.diff.empty() ? "" : "\ndiff image: " + r.diff);
                    std::fprintf(stderr, "::error file=%s,line=%lld,title=%s::%s\n", actions_escape(m.path, true).c_str(),
                                 c.line, actions_escape("golden " + c.name, true).c_str(), actions_escape(msg, false).c_str());
                }
            } else if (r.status == Status::created || r.status == Status::updated) {
                std::fprintf(text, "%s %s%s%s\n", status_name(r.status), r.reference.c_str(), r.message.empty() ? "" : " (",
                             r.message.empty() ? "" : (r.message + ")").c_str());
            }
            std::fflush(text);
            if (text != stderr) std::fflush(stderr);
        }
        std::fflush(stdout);
    };
    // Two phases: cases with expect= compare with another case's reference,
    // which `update` may be writing in the first phase.
    std::stable_partition(cases.begin(), cases.end(), [](const GoldenCase* c) { return c->expect.empty(); });
    std::size_t phase_one = static_cast<std::size_t>(
        std::count_if(cases.begin(), cases.end(), [](const GoldenCase* c) { return c->expect.empty(); }));
    parallel_for(0, phase_one, o.jobs, run_case);
    parallel_for(phase_one, cases.size(), o.jobs, run_case);
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    long long count[6] = {};
    for (const auto& r : outcomes) ++count[static_cast<int>(r.status)];
    auto n = [&](Status s) { return count[static_cast<int>(s)]; };
    long long failed = n(Status::fail) + n(Status::xpass);
    std::fprintf(text, "golden: %zu case%s, %lld passed, %lld failed", cases.size(), cases.size() == 1 ? "" : "s",
                 n(Status::pass), failed);
    if (n(Status::xfail)) std::fprintf(text, ", %lld xfail", n(Status::xfail));
    if (o.update) std::fprintf(text, ", %lld created, %lld updated", n(Status::created), n(Status::updated));
    std::fprintf(text, " (%.1f s)\n", seconds);
    // The references just written were made with this machine's libraries:
    // the manifest says so (a missing line is added even when none changed).
    bool wrote = n(Status::created) + n(Status::updated) > 0;
    if (o.update && (wrote || m.made_with.empty()) && m.made_with != versions) {
        write_atomically(m.path, with_made_with(read_binary(m.path), versions));
        std::fprintf(text, "made-with: %s (recorded in %s)\n", versions.c_str(), m.path.c_str());
    }
    if (!o.report_dir.empty()) {
        write_report(o.report_dir, m, cases, outcomes);
        std::fprintf(text, "report: %s/index.html\n", o.report_dir.c_str());
    }
    if (!o.junit.empty()) write_junit(o.junit, cases, outcomes, seconds);
    if (o.json) {
        // Manifest order (the run put expect= cases last).
        std::vector<std::size_t> order(cases.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cases[a]->line < cases[b]->line; });
        std::string j = "{\"schema\": \"" + std::string(kGoldenSchema) + "\", \"manifest\": " + json_quote(m.path) +
                        ", \"mode\": " + (o.update ? "\"update\"" : "\"check\"") + ", \"versions\": " + json_quote(versions) +
                        ", \"made_with\": " + json_or_null(m.made_with) + ",\n \"cases\": [";
        for (std::size_t k = 0; k < order.size(); ++k) {
            const GoldenCase& c = *cases[order[k]];
            const Outcome& r = outcomes[order[k]];
            j += std::string(k ? ",\n  {" : "\n  {") + "\"name\": " + json_quote(c.name) + ", \"line\": " +
                 std::to_string(c.line) + ", \"status\": \"" + status_name(r.status) + "\", \"input\": " +
                 json_quote(case_input(m, c)) + ", \"reference\": " + json_quote(case_reference(m, c)) +
                 ", \"actual\": " + json_or_null(r.actual) + ", \"diff\": " + json_or_null(r.diff) +
                 ", \"message\": " + json_quote(r.message) + ", \"seconds\": " + seconds_text(r.seconds) +
                 ",\n   \"compare\": " + (r.figures.empty() ? "null" : r.figures) + "}";
        }
        j += std::string(order.empty() ? "]" : "\n ]") + ",\n \"summary\": {\"cases\": " + std::to_string(cases.size()) +
             ", \"passed\": " + std::to_string(n(Status::pass)) + ", \"failed\": " + std::to_string(failed) +
             ", \"xfail\": " + std::to_string(n(Status::xfail)) + ", \"created\": " + std::to_string(n(Status::created)) +
             ", \"updated\": " + std::to_string(n(Status::updated)) + ", \"seconds\": " + seconds_text(seconds) + "}}\n";
        std::fputs(j.c_str(), stdout);
        std::fflush(stdout);
    }
    return failed ? kExitDifferent : kExitOk;
}

int list_golden(const Manifest& m, const GoldenOptions& o) {
    std::vector<const GoldenCase*> cases = select_cases(m, o);
    std::string out;
    if (!o.json) {
        for (const GoldenCase* c : cases) out += c->name + ": " + case_input(m, *c) + " -> " + case_reference(m, *c) + "\n";
    } else {
        out = "{\"schema\": \"" + std::string(kGoldenListSchema) + "\", \"manifest\": " + json_quote(m.path) + ", \"cases\": [";
        for (std::size_t k = 0; k < cases.size(); ++k) {
            const GoldenCase& c = *cases[k];
            std::string stages;
            for (std::size_t i = 0; i < c.stages.size(); ++i) {
                stages += i ? ", [" : "[";
                for (std::size_t w = 0; w < c.stages[i].size(); ++w) stages += (w ? ", " : "") + json_quote(c.stages[i][w]);
                stages += "]";
            }
            out += std::string(k ? ",\n  {" : "\n  {") + "\"name\": " + json_quote(c.name) + ", \"line\": " +
                   std::to_string(c.line) + ", \"inputs\": [" + json_quote(case_input(m, c)) + "], \"reference\": " +
                   json_quote(case_reference(m, c)) + ", \"expect\": " + json_or_null(c.expect) + ", \"stages\": [" +
                   stages + "]}";
        }
        out += cases.empty() ? "]}\n" : "\n]}\n";
    }
    Output w("-", true);
    w.write(out);
    w.commit();
    return kExitOk;
}

}  // namespace splice::cmd
