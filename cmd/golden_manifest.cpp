// The manifest: reading it (golden_runner.hpp states the format), the cases
// a run selects, the paths they name, and its `# made-with:` line.
#include "golden_runner.hpp"

#include <algorithm>
#include <cstdint>

#include <splice/formats/curve_handler.hpp>
#include <splice/formats/errors.hpp>
#include <splice/formats/input.hpp>
#include <splice/formats/number.hpp>
#include <splice/formats/pts_reader.hpp>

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

bool ends_with_png(const std::string& path) {
    if (path.size() < 5) return false;
    std::string ext = path.substr(path.size() - 4);
    for (char& ch : ext) ch = static_cast<char>(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
    return ext == ".png";
}

bool valid_name(const std::string& n) {
    if (n.empty()) return false;
    for (char c : n)
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.')) return false;
    return true;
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
    if (words[0].text.size() > kMaxCaseName)
        bad(words[0], "case names are at most " + std::to_string(kMaxCaseName) + " bytes (file names are made of them), found " +
                          std::to_string(words[0].text.size()));
    if (!valid_name(words[0].text)) bad(words[0], "case names are kebab-case ([a-z0-9._-]), found " + quote(words[0].text));
    c.name = words[0].text;
    if (words.size() < 2) bad(words.back(), "expected NAME INPUT COMMAND [ARGS…], or NAME IMAGE.png for a picture made elsewhere");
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
    // No command: the input is the actual picture, made by another program.
    if (end == 2) {
        if (!ends_with_png(c.input))
            bad(words[1], "a case without a command compares a PNG file made elsewhere (INPUT ending in .png), found " +
                              quote(c.input) + "; expected NAME INPUT COMMAND [ARGS…]");
        return c;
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

}  // namespace

std::string directory_of(const std::string& path) {
    auto slash = path.rfind('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

std::string join_path(const std::string& dir, const std::string& rel) {
    if (!rel.empty() && rel[0] == '/') return rel;
    return dir == "." ? rel : dir + "/" + rel;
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

std::string case_input(const Manifest& m, const GoldenCase& c) { return join_path(m.dir, c.input); }

std::string stage_extension(const std::vector<std::string>& stage) {
    for (std::size_t i = 0; i + 1 < stage.size(); ++i)
        if (stage[i] == "--to") return stage[i + 1];
    return stage[0] == "convert" ? "svg" : "png";
}

std::string stage_output(const std::string& out_dir, const GoldenCase& c, std::size_t i) {
    const bool last = i + 1 == c.stages.size();
    return out_dir + "/" + c.name + (last ? "" : ".stage" + std::to_string(i + 1)) + "." + stage_extension(c.stages[i]);
}

std::vector<std::string> case_includes(const Manifest& m, const GoldenCase& c) {
    std::vector<std::string> included;
    std::string in = case_input(m, c);
    if (c.stages.empty() || in.size() < 4 || in.compare(in.size() - 4, 4, ".pts") != 0) return included;
    try {
        LineReader reader(in);
        BoundsHandler nothing;
        PtsOptions options;
        options.dependencies = &included;
        // The folders the first stage reads includes from, as the runner
        // gives them: the manifest's, then the stage's own --include-path
        // (both spellings, as written: relative to where golden runs).
        options.include_path.push_back(m.dir);
        const auto& st = c.stages.front();
        for (std::size_t i = 1; i < st.size(); ++i) {
            constexpr std::string_view kOption = "--include-path";
            if (st[i] == kOption && i + 1 < st.size()) options.include_path.push_back(st[++i]);
            else if (st[i].size() > kOption.size() && st[i].compare(0, kOption.size() + 1, std::string(kOption) + "=") == 0)
                options.include_path.push_back(st[i].substr(kOption.size() + 1));
        }
        read_pts(reader, Overrides{}, nothing, options);
    } catch (const Error&) {
        // The run reports it; the includes read before the error are listed.
    }
    return included;
}

std::string case_reference(const Manifest& m, const GoldenCase& c) {
    return join_path(m.dir, (c.expect.empty() ? c.name : c.expect) + ".png");
}

}  // namespace splice::cmd
