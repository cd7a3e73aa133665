#include <splice/formats/depfile.hpp>

#include <set>

#include <splice/formats/errors.hpp>
#include <splice/formats/output.hpp>

namespace splice::formats {

namespace {

[[noreturn]] void cannot_name(std::string_view path, const std::string& why) {
    throw SettingError(kExitUsage, Setting::depfile, std::string(path),
                       {Setting::depfile, ": a make rule cannot name " + quote(path) + " (" + why + ")"});
}

// `path` as one name of a rule line; `line_end`: nothing follows it on the
// line (a backslash there is read as it is, elsewhere make halves a run of
// them before a blank or ':', so a trailing run is doubled).
std::string escape(std::string_view path, bool target, bool line_end) {
    if (path.find('\n') != std::string_view::npos || path.find('\r') != std::string_view::npos)
        cannot_name(path, "it holds a line break");
    // GNU make 4.3 has no quoting for these: '=' makes the line a variable
    // assignment, ';' starts the recipe, '|' splits the name (order-only).
    if (path.find('=') != std::string_view::npos) cannot_name(path, "make would read '=' as a variable assignment");
    if (path.find(';') != std::string_view::npos) cannot_name(path, "make would read ';' as the start of a recipe");
    if (path.find('|') != std::string_view::npos) cannot_name(path, "make would read '|' as order-only prerequisites");
    std::string out;
    out.reserve(path.size() + 8);
    std::size_t backslashes = 0;  // just before i
    for (std::size_t i = 0; i < path.size(); ++i) {
        char c = path[i];
        // A blank and '#' end a name, ':' ends the targets, '*', '?' and '['
        // are wildcards make expands, and '%' makes a target a pattern: each
        // is quoted with a backslash, and backslashes just before are doubled,
        // as gcc does for a blank: "a\ b" stays a backslash then a blank.
        bool quoted = c == ' ' || c == '\t' || c == '#' || c == ':' || c == '*' || c == '?' || c == '[' ||
                      (target && c == '%');
        if (quoted) {
            out.append(backslashes, '\\');
            out += '\\';
            out += c;
        } else if (c == '$') {
            out += "$$";
        } else {
            out += c;
        }
        backslashes = c == '\\' ? backslashes + 1 : 0;
    }
    if (!line_end) out.append(backslashes, '\\');
    return out;
}

}  // namespace

std::string make_escape(std::string_view path, bool target) { return escape(path, target, false); }

std::string depfile_text(const std::vector<DepRule>& rules) {
    std::string text;
    std::set<std::string> inputs, phony;
    std::vector<std::string> phony_order;
    for (const auto& r : rules)
        for (const auto& in : r.inputs) inputs.insert(in);
    for (const auto& r : rules) {
        std::vector<const std::string*> names;
        for (const auto& in : r.inputs)
            if (in != "-") names.push_back(&in);
        for (const auto& inc : r.included) {
            names.push_back(&inc);
            if (!inputs.count(inc) && phony.insert(inc).second) phony_order.push_back(inc);
        }
        text += escape(r.target, true, false) + ':';
        for (std::size_t k = 0; k < names.size(); ++k) text += ' ' + escape(*names[k], false, k + 1 == names.size());
        text += '\n';
    }
    for (const auto& p : phony_order) text += '\n' + escape(p, true, false) + ":\n";
    return text;
}

void write_depfile(const std::string& path, const std::vector<DepRule>& rules) {
    std::string text = depfile_text(rules);
    Output out(path, true);
    out.write(text);
    out.commit();
}

}  // namespace splice::formats
