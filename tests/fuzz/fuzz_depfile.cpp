// libFuzzer target: the depfile writer (formats/depfile.hpp). The input is
// a list of names separated by NUL bytes, the first byte of each saying what
// it is (mod 3: 0 a rule's target, 1 an input, 2 an included file).
// Invariants: depfile_text either refuses with a SettingError (64) exactly
// when some name holds a character make cannot read back (a line break, '=',
// ';', '|'), or writes text that, read as GNU make 4.3 reads a rule line
// (checked against make by tests/cli/test_hostile_outputs.cpp), gives back
// every rule's target and prerequisites and one empty rule per included file
// that is no input, in order.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <splice/formats/depfile.hpp>
#include <splice/formats/errors.hpp>

namespace {

using splice::formats::DepRule;

bool inexpressible(const std::string& name) { return name.find_first_of("\n\r=;|") != std::string::npos; }

bool quotable(char c, bool target) {
    return c == ' ' || c == '\t' || c == '#' || c == ':' || c == '*' || c == '?' || c == '[' || (target && c == '%');
}

// One line read as make reads names: a run of k backslashes before a
// quotable character is k/2 backslashes, and that character is literal when
// k is odd; elsewhere (and at the end of the line) backslashes are literal;
// "$$" is '$'. Fills `targets` (before the first unquoted ':') and
// `prerequisites`; aborts on anything the writer must never produce.
void read_line(std::string_view line, std::vector<std::string>& targets, std::vector<std::string>& prerequisites) {
    bool in_targets = true, colon = false;
    std::string name;
    bool have = false;
    auto end_name = [&] {
        if (have) (in_targets ? targets : prerequisites).push_back(name);
        name.clear();
        have = false;
    };
    for (std::size_t i = 0; i < line.size();) {
        char c = line[i];
        if (c == '\\') {
            std::size_t k = 0;
            while (i + k < line.size() && line[i + k] == '\\') ++k;
            std::size_t next = i + k;
            if (next < line.size() && quotable(line[next], in_targets)) {
                name.append(k / 2, '\\');
                have = true;
                if (k % 2 == 1) {
                    name += line[next];
                    i = next + 1;
                    continue;
                }
                i = next;  // the character after is unquoted: handled below
                continue;
            }
            name.append(k, '\\');
            have = true;
            i = next;
            continue;
        }
        if (c == '$') {
            if (i + 1 >= line.size() || line[i + 1] != '$') std::abort();  // a variable reference
            name += '$';
            have = true;
            i += 2;
            continue;
        }
        if (c == ' ') {
            end_name();
            ++i;
            continue;
        }
        if (c == ':' && in_targets) {
            end_name();
            in_targets = false;
            colon = true;
            ++i;
            continue;
        }
        if (quotable(c, in_targets) || c == '=' || c == ';' || c == '|' || c == '\r') std::abort();  // unquoted
        name += c;
        have = true;
        ++i;
    }
    end_name();
    if (!colon) std::abort();
}

void check(const std::vector<DepRule>& rules) {
    bool refused = false;
    for (const auto& r : rules) {
        refused = refused || inexpressible(r.target);
        for (const auto& n : r.inputs) refused = refused || (n != "-" && inexpressible(n));
        for (const auto& n : r.included) refused = refused || inexpressible(n);
    }
    std::string text;
    try {
        text = splice::formats::depfile_text(rules);
    } catch (const splice::formats::Error& e) {
        if (!refused || e.exit_code() != splice::formats::kExitUsage) std::abort();
        return;
    }
    if (refused) std::abort();
    // The expected rules, then the empty ones.
    std::vector<std::vector<std::string>> want;
    std::vector<std::string> all_inputs, phony;
    for (const auto& r : rules)
        for (const auto& n : r.inputs) all_inputs.push_back(n);
    auto contains = [](const std::vector<std::string>& v, const std::string& s) {
        for (const auto& x : v)
            if (x == s) return true;
        return false;
    };
    for (const auto& r : rules) {
        std::vector<std::string> line{r.target};
        for (const auto& n : r.inputs)
            if (n != "-") line.push_back(n);
        for (const auto& n : r.included) {
            line.push_back(n);
            if (!contains(all_inputs, n) && !contains(phony, n)) phony.push_back(n);
        }
        want.push_back(line);
    }
    for (const auto& p : phony) {
        want.push_back({});  // the blank line before it
        want.push_back({p});
    }
    std::size_t at = 0, row = 0;
    while (at < text.size()) {
        std::size_t nl = text.find('\n', at);
        if (nl == std::string::npos) std::abort();  // every line ends with one
        std::string_view line(text.data() + at, nl - at);
        at = nl + 1;
        if (row >= want.size()) std::abort();
        const auto& w = want[row++];
        if (w.empty()) {
            if (!line.empty()) std::abort();
            continue;
        }
        std::vector<std::string> targets, prerequisites;
        read_line(line, targets, prerequisites);
        if (targets.size() != 1 || targets[0] != w[0]) std::abort();
        if (prerequisites.size() + 1 != w.size()) std::abort();
        for (std::size_t k = 0; k < prerequisites.size(); ++k)
            if (prerequisites[k] != w[k + 1]) std::abort();
    }
    if (row != want.size()) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view d(reinterpret_cast<const char*>(data), size);
    std::vector<DepRule> rules;
    std::size_t at = 0;
    while (at < d.size()) {
        std::size_t end = d.find('\0', at);
        if (end == std::string_view::npos) end = d.size();
        std::string_view field = d.substr(at, end - at);
        at = end + 1;
        if (field.size() < 2) continue;  // no role, or an empty name (no file has one)
        std::string name(field.substr(1));
        int role = static_cast<unsigned char>(field[0]) % 3;
        if (role == 0 || rules.empty()) rules.push_back(DepRule{role == 0 ? name : "out", {}, {}});
        if (role == 1) rules.back().inputs.push_back(name);
        if (role == 2) rules.back().included.push_back(name);
    }
    check(rules);
    return 0;
}
