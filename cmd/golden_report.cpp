#include "golden_report.hpp"

#include <algorithm>
#include <cstdio>

#include <splice/formats/errors.hpp>
#include <splice/formats/files.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/text.hpp>

#include "batch.hpp"

namespace splice::cmd {

using namespace splice::formats;

namespace {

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

}  // namespace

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

long long GoldenRun::count(Status s) const {
    return std::count_if(outcomes.begin(), outcomes.end(), [s](const Outcome& o) { return o.status == s; });
}

std::string markup_text(const std::string& s) {
    std::string text = valid_utf8(s);
    for (char& c : text)
        if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t' && c != '\r') c = ' ';
    return xml_escape_verbatim(text, XmlPlace::attribute);
}

std::string shell_word(const std::string& word) {
    bool plain = !word.empty() && std::all_of(word.begin(), word.end(), [](char ch) {
        return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
               std::string_view("_./:=,+@%-").find(ch) != std::string_view::npos;
    });
    if (plain) return word;
    std::string out = "'";
    for (char ch : word) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return out + "'";
}

std::string update_command(const Manifest& m, const GoldenCase& c) {
    return "splice golden update " + shell_word(m.path) + " --case " + shell_word(c.name);
}

std::string compare_command(const GoldenCase& c, const Outcome& o) {
    std::string s = "splice compare " + shell_word(o.actual) + " " + shell_word(o.reference) + " --diff " + shell_word(o.diff);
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

std::string annotation(const Manifest& m, const GoldenCase& c, const Outcome& r) {
    std::string msg = std::string(status_name(r.status)) + " " + c.name + ": " + r.message +
                      (r.diff.empty() ? "" : "\ndiff image: " + r.diff) + (r.accept.empty() ? "" : "\naccept: " + r.accept);
    return "::error file=" + actions_escape(m.path, true) + ",line=" + std::to_string(c.line) +
           ",title=" + actions_escape("golden " + c.name, true) + "::" + actions_escape(msg, false) + "\n";
}

void write_html_report(const std::string& dir, const GoldenRun& run) {
    const auto& cases = run.cases;
    const auto& outcomes = run.outcomes;
    make_dirs(dir);
    std::string html =
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>splice golden report</title>\n"
        "<style>body{font-family:sans-serif}td,th{padding:4px 8px;vertical-align:top;border-bottom:1px solid #ddd}"
        "img{max-width:420px;background:repeating-conic-gradient(#eee 0 25%,#fff 0 50%) 0 0/16px 16px}"
        ".FAIL,.XPASS{color:#b00}.PASS,.XFAIL{color:#070}</style></head><body>\n<h1>splice golden: " +
        markup_text(run.manifest.path) + "</h1>\n<table><tr><th>case</th><th>status</th><th>expected</th><th>actual</th><th>diff</th></tr>\n";
    auto copy = [&](const std::string& from, const std::string& name) -> std::string {
        if (from.empty() || !file_exists(from)) return "";
        try {
            write_atomically(dir + "/" + name, read_binary(from));
        } catch (const Error&) {
            return "";
        }
        return "<img src=\"" + markup_text(name) + "\">";
    };
    // Failures first, then the rest in manifest order.
    std::vector<std::size_t> order(cases.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        auto bad = [&](std::size_t i) { return is_failure(outcomes[i].status); };
        return bad(a) && !bad(b);
    });
    for (std::size_t i : order) {
        const auto& c = *cases[i];
        const auto& o = outcomes[i];
        std::string st = status_name(o.status);
        html += "<tr><td>" + markup_text(c.name) + "</td><td class=\"" + st + "\">" + st + "<br><small>" +
                markup_text(o.message) +
                (o.accept.empty() ? "" : "<br>accept: <code>" + markup_text(o.accept) + "</code>") + "</small></td><td>" + copy(o.reference, c.name + ".expected.png") + "</td><td>" +
                copy(o.actual, c.name + ".actual.png") + "</td><td>" + copy(o.diff, c.name + ".diff.png") + "</td></tr>\n";
    }
    html += "</table></body></html>\n";
    write_atomically(dir + "/index.html", html);
}

void write_junit(const std::string& path, const GoldenRun& run) {
    const auto& cases = run.cases;
    const auto& outcomes = run.outcomes;
    const long long failures = run.failed(), skipped = run.count(Status::xfail);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3f", run.seconds);
    std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n<testsuite name=\"golden\" tests=\"" +
                    std::to_string(cases.size()) + "\" failures=\"" + std::to_string(failures) + "\" skipped=\"" +
                    std::to_string(skipped) + "\" time=\"" + buf + "\">\n";
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const auto& o = outcomes[i];
        std::snprintf(buf, sizeof buf, "%.3f", o.seconds);
        x += "  <testcase classname=\"golden\" name=\"" + markup_text(cases[i]->name) + "\" time=\"" + buf + "\"";
        if (is_failure(o.status))
            x += "><failure message=\"" + markup_text(o.message + (o.accept.empty() ? "" : " (accept: " + o.accept + ")")) +
                 "\">" + markup_text(o.message) + (o.diff.empty() ? "" : "\ndiff image: " + markup_text(o.diff)) +
                 (o.accept.empty() ? "" : "\naccept: " + markup_text(o.accept)) + "</failure></testcase>\n";
        else if (o.status == Status::xfail)
            x += "><skipped message=\"expected failure (xfail image)\"/></testcase>\n";
        else
            x += "/>\n";
    }
    x += "</testsuite>\n</testsuites>\n";
    write_atomically(path, x);
}


std::string golden_json(const GoldenRun& run) {
    const Manifest& m = run.manifest;
    // Manifest order (the run put expect= cases last).
    std::vector<std::size_t> order(run.cases.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return run.cases[a]->line < run.cases[b]->line; });
    std::string j = "{\"schema\": \"" + std::string(kGoldenSchema) + "\", \"manifest\": " + json_quote(m.path) +
                    ", \"mode\": " + (run.update ? "\"update\"" : "\"check\"") + ", \"versions\": " +
                    json_quote(run.versions) + ", \"made_with\": " + json_or_null(m.made_with) + ",\n \"cases\": [";
    for (std::size_t k = 0; k < order.size(); ++k) {
        const GoldenCase& c = *run.cases[order[k]];
        const Outcome& r = run.outcomes[order[k]];
        j += std::string(k ? ",\n  {" : "\n  {") + "\"name\": " + json_quote(c.name) + ", \"line\": " +
             std::to_string(c.line) + ", \"status\": \"" + status_name(r.status) + "\", \"input\": " +
             json_quote(case_input(m, c)) + ", \"reference\": " + json_quote(case_reference(m, c)) +
             ", \"actual\": " + json_or_null(r.actual) + ", \"diff\": " + json_or_null(r.diff) +
             ", \"message\": " + json_quote(r.message) + ", \"accept\": " + json_or_null(r.accept) + ", \"seconds\": " + seconds_text(r.seconds) +
             ",\n   \"compare\": " + (r.figures.empty() ? "null" : r.figures) + "}";
    }
    auto n = [&](Status s) { return std::to_string(run.count(s)); };
    j += std::string(order.empty() ? "]" : "\n ]") + ",\n \"summary\": {\"cases\": " + std::to_string(run.cases.size()) +
         ", \"passed\": " + n(Status::pass) + ", \"failed\": " + std::to_string(run.failed()) +
         ", \"xfail\": " + n(Status::xfail) + ", \"created\": " + n(Status::created) +
         ", \"updated\": " + n(Status::updated) + ", \"seconds\": " + seconds_text(run.seconds) + "}}\n";
    return j;
}

int list_golden(const Manifest& m, const GoldenOptions& o) {
    std::vector<const GoldenCase*> cases = select_cases(m, o);
    std::string out;
    if (!o.json) {
        for (const GoldenCase* c : cases) {
            out += c->name + ": " + case_input(m, *c);
            for (const auto& inc : case_includes(m, *c)) out += " " + inc;
            out += " -> " + case_reference(m, *c) + "\n";
        }
    } else {
        out = "{\"schema\": \"" + std::string(kGoldenListSchema) + "\", \"manifest\": " + json_quote(m.path) + ", \"cases\": [";
        for (std::size_t k = 0; k < cases.size(); ++k) {
            const GoldenCase& c = *cases[k];
            std::string inputs = json_quote(case_input(m, c));
            for (const auto& inc : case_includes(m, c)) inputs += ", " + json_quote(inc);
            std::string stages;
            for (std::size_t i = 0; i < c.stages.size(); ++i) {
                stages += i ? ", [" : "[";
                for (std::size_t w = 0; w < c.stages[i].size(); ++w) stages += (w ? ", " : "") + json_quote(c.stages[i][w]);
                stages += "]";
            }
            out += std::string(k ? ",\n  {" : "\n  {") + "\"name\": " + json_quote(c.name) + ", \"line\": " +
                   std::to_string(c.line) + ", \"inputs\": [" + inputs + "], \"reference\": " +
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
