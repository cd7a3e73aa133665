#include "render_options.hpp"

#include <splice/formats/errors.hpp>
#include <splice/formats/pts_reader.hpp>

namespace splice::cmd {

using namespace splice::formats;

namespace {

std::string trim(std::string s) {
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.pop_back();
    std::size_t i = 0;
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    return s.substr(i);
}

}  // namespace

const char* show_names() {
    return "points, polygon, joints, hull, tangents, comb, casteljau=U, osculating=U, labels, axes, grid, legend";
}

ShowList parse_show(const std::string& list) {
    ShowList s;
    std::size_t start = 0;
    while (start <= list.size()) {
        std::size_t comma = list.find(',', start);
        std::string item = trim(list.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        start = comma == std::string::npos ? list.size() + 1 : comma + 1;
        if (item.empty()) continue;
        std::string key = item, value;
        if (auto eq = item.find('='); eq != std::string::npos) {
            key = item.substr(0, eq);
            value = item.substr(eq + 1);
        }
        auto param = [&]() {
            auto u = parse_number(value);
            if (!u || *u < 0 || *u > 1)
                throw Error(kExitUsage, "--show: " + key + " needs a parameter in [0, 1] (" + key + "=0.5), found " +
                                            quote(item));
            return *u;
        };
        bool flag = value.empty() && item.find('=') == std::string::npos;
        if (key == "casteljau") s.casteljau.push_back(param());
        else if (key == "osculating") s.osculating.push_back(param());
        else if (flag && key == "points") s.points = true;
        else if (flag && key == "polygon") s.polygon = true;
        else if (flag && key == "joints") s.joints = true;
        else if (flag && key == "hull") s.hull = true;
        else if (flag && key == "tangents") s.tangents = true;
        else if (flag && key == "comb") s.comb = true;
        else if (flag && key == "labels") s.labels = true;
        else if (flag && key == "axes") s.axes = true;
        else if (flag && key == "grid") s.grid = true;
        else if (flag && key == "legend") s.legend = true;
        else throw Error(kExitUsage, "--show: unknown element " + quote(item) + " (expected " + show_names() + ")");
    }
    return s;
}

std::vector<double> parse_dash(const std::string& text, const std::string& option) {
    std::vector<double> d;
    if (trim(text) == "none") return d;
    std::string cur;
    double sum = 0;
    auto flush = [&] {
        if (cur.empty()) return;
        auto v = parse_number(cur);
        if (!v || *v < 0) throw Error(kExitUsage, option + ": expected non-negative lengths like 4,2, found " + quote(cur));
        d.push_back(*v);
        sum += *v;
        cur.clear();
    };
    for (char c : text) {
        if (c == ',' || c == ' ') flush();
        else cur += c;
    }
    flush();
    if (d.empty() || sum <= 0) throw Error(kExitUsage, option + ": expected lengths like 4,2 (not all 0), or none");
    return d;
}

}  // namespace splice::cmd
