#include <splice/formats/errors.hpp>

#include <cstdio>

#include "utf8.hpp"

namespace splice::formats {

std::string quote(std::string_view token) {
    constexpr std::size_t kMaxShown = 40;
    std::string out = "\"";
    std::size_t shown = 0, i = 0;
    while (i < token.size()) {
        if (shown >= kMaxShown) {
            out += "…";
            break;
        }
        unsigned char c = static_cast<unsigned char>(token[i]);
        char32_t cp;
        const char* why;
        std::size_t len = decode_utf8(token, i, cp, why);
        char esc[8];
        if (len == 0 || c < 0x20 || c == 0x7F) {
            if (c == '\t') out += "\\t";
            else {
                std::snprintf(esc, sizeof esc, "\\x%02X", c);
                out += esc;
            }
            i += 1;
        } else if (c == '"' || c == '\\') {
            out += '\\';
            out += static_cast<char>(c);
            i += 1;
        } else {
            out.append(token.substr(i, len));
            i += len;
        }
        ++shown;
    }
    out += '"';
    return out;
}

std::string located(std::string_view file, long long line, long long column, std::string_view message) {
    std::string s(file);
    s += ':' + std::to_string(line) + ':' + std::to_string(column) + ": ";
    s += message;
    return s;
}

long long column_of(std::string_view line, std::size_t offset) {
    long long col = 1;
    for (std::size_t i = 0; i < offset && i < line.size(); ++i)
        if ((static_cast<unsigned char>(line[i]) & 0xC0) != 0x80) ++col;
    return col;
}

}  // namespace splice::formats
