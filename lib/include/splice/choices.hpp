// Named choices: a table of {name, value} is the one place where a word the
// user types (`--ends free`, `ends free` in a file) becomes an enum and back.
// Parsers, name lookups and the lists in --help all read the same table, so a
// list cannot offer a choice that does not exist or miss one that does.
#pragma once

#include <algorithm>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <splice/ascii.hpp>

namespace splice {

template <class E>
struct Choice {
    std::string_view name;
    E value;
};

// The value named `name` in `table`, or nullopt.
template <class Table>
auto parse_choice(const Table& table, std::string_view name, bool ignore_case = false)
    -> std::optional<std::remove_cvref_t<decltype(std::begin(table)->value)>> {
    for (const auto& c : table)
        if (ignore_case ? ascii_iequals(c.name, name) : c.name == name) return c.value;
    return std::nullopt;
}

// The name of `value` in `table` ("" when it has none).
template <class Table, class E>
std::string_view choice_name(const Table& table, E value) {
    for (const auto& c : table)
        if (c.value == value) return c.name;
    return {};
}

// Every name, in table order (for CLI::IsMember).
template <class Table>
std::vector<std::string> choice_names(const Table& table) {
    std::vector<std::string> out;
    for (const auto& c : table) out.emplace_back(c.name);
    return out;
}

// "a, b or c": the names for a sentence.
template <class Table>
std::string choice_list(const Table& table, std::string_view last = " or ") {
    std::vector<std::string> n = choice_names(table);
    std::string s;
    for (std::size_t i = 0; i < n.size(); ++i) s += (i == 0 ? "" : i + 1 == n.size() ? std::string(last) : ", ") + n[i];
    return s;
}

// Edit distance with adjacent transpositions (optimal string alignment):
// "--too" is 1 from "--to", "rendr" 1 from "render", "strok" 1 from "stroke".
inline std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
        for (std::size_t j = 1; j <= b.size(); ++j) {
            std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[a.size()][b.size()];
}

// The one "did you mean" of splice, for options, commands, choices and .pts
// directives alike: the name in `names` nearest to `typed`, or "" when none
// is close enough to be a typo. The one name `typed` begins, when only one
// does (and `typed` has at least 3 characters); else the nearest by edit
// distance, within 1 for up to 4 letters, 2 up to 8, 3 beyond (an option's
// leading dashes are not letters; under 2 letters nothing is guessed).
inline std::string nearest_name(std::string_view typed, const std::vector<std::string>& names) {
    std::string prefixed;
    int prefixes = 0;
    for (const auto& n : names)
        if (typed.size() > 2 && n.size() > typed.size() && n.compare(0, typed.size(), typed) == 0) prefixed = n, ++prefixes;
    if (prefixes == 1) return prefixed;
    std::size_t dashes = typed.rfind("--", 0) == 0 ? 2 : typed.rfind('-', 0) == 0 ? 1 : 0;
    std::size_t letters = typed.size() - dashes;
    if (letters < 2) return "";  // -j for -h would be a guess, not a typo
    std::size_t limit = letters <= 4 ? 1 : letters <= 8 ? 2 : 3;
    std::string best;
    std::size_t best_d = limit + 1;
    for (const auto& n : names)
        if (n != typed)
            if (std::size_t d = edit_distance(typed, n); d < best_d) best = n, best_d = d;
    return best;
}

// "; did you mean X?" for the end of a message, or "" (nearest_name).
inline std::string did_you_mean(std::string_view typed, const std::vector<std::string>& names) {
    std::string near = nearest_name(typed, names);
    return near.empty() ? std::string() : "; did you mean " + near + "?";
}

}  // namespace splice
