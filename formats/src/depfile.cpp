#include <splice/formats/depfile.hpp>

#include <set>

#include <splice/formats/errors.hpp>
#include <splice/formats/output.hpp>

namespace splice::formats {

std::string make_escape(std::string_view path) {
    if (path.find('\n') != std::string_view::npos || path.find('\r') != std::string_view::npos)
        throw SettingError(kExitUsage, Setting::depfile, std::string(path),
                           {Setting::depfile, ": a make rule cannot name " + quote(path) + " (it holds a line break)"});
    std::string out;
    out.reserve(path.size() + 8);
    for (std::size_t i = 0; i < path.size(); ++i) {
        char c = path[i];
        if (c == ' ' || c == '\t' || c == '#') {
            // Backslashes just before are doubled, as gcc does: "a\ b" stays a backslash then a blank.
            for (std::size_t k = i; k > 0 && path[k - 1] == '\\'; --k) out += '\\';
            out += '\\';
            out += c;
        } else if (c == '$') {
            out += "$$";
        } else {
            out += c;
        }
    }
    return out;
}

std::string depfile_text(const std::vector<DepRule>& rules) {
    std::string text;
    std::set<std::string> inputs, phony;
    std::vector<std::string> phony_order;
    for (const auto& r : rules)
        for (const auto& in : r.inputs) inputs.insert(in);
    for (const auto& r : rules) {
        text += make_escape(r.target) + ':';
        for (const auto& in : r.inputs)
            if (in != "-") text += ' ' + make_escape(in);
        for (const auto& inc : r.included) {
            text += ' ' + make_escape(inc);
            if (!inputs.count(inc) && phony.insert(inc).second) phony_order.push_back(inc);
        }
        text += '\n';
    }
    for (const auto& p : phony_order) text += '\n' + make_escape(p) + ":\n";
    return text;
}

void write_depfile(const std::string& path, const std::vector<DepRule>& rules) {
    std::string text = depfile_text(rules);
    Output out(path, true);
    out.write(text);
    out.commit();
}

}  // namespace splice::formats
