// ASCII case: the one lower-casing for the words a user types (basis and
// choice names, file extensions, encoding names, SVG keywords), in every
// layer. Only A-Z change; every other byte, UTF-8 included, is kept as it is,
// and no locale is consulted (std::tolower's answer depends on one).
#pragma once

#include <string>
#include <string_view>

namespace splice {

constexpr char ascii_lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

// `s` with A-Z lower-cased.
inline std::string ascii_lower(std::string_view s) {
    std::string r(s);
    for (char& c : r) c = ascii_lower(c);
    return r;
}

// Whether `a` and `b` are the same but for the case of A-Z.
constexpr bool ascii_iequals(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (ascii_lower(a[i]) != ascii_lower(b[i])) return false;
    return true;
}

}  // namespace splice
