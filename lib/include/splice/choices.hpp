// Named choices: a table of {name, value} is the one place where a word the
// user types (`--ends free`, `ends free` in a file) becomes an enum and back.
// Parsers, name lookups and the lists in --help all read the same table, so a
// list cannot offer a choice that does not exist or miss one that does.
#pragma once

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

}  // namespace splice
