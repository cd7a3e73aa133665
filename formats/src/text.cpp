#include <splice/formats/text.hpp>

#include <cstdio>

#include "utf8.hpp"

namespace splice::formats {

std::string valid_utf8(std::string_view t) {
    std::string out;
    out.reserve(t.size());
    std::size_t i = 0;
    while (i < t.size()) {
        char32_t cp;
        const char* why;
        if (std::size_t len = decode_utf8(t, i, cp, why)) {
            out.append(t.substr(i, len));
            i += len;
        } else {
            out += "\xEF\xBF\xBD";
            i += 1;
        }
    }
    return out;
}

namespace {

// `s` with each byte c replaced by rep(c) when that is not null.
template <class Rep>
std::string replace_bytes(std::string_view s, Rep rep) {
    std::string r;
    r.reserve(s.size());
    for (char c : s) {
        if (const char* x = rep(c)) r += x;
        else r += c;
    }
    return r;
}

const char* markup_entity(char c) {
    switch (c) {
    case '&': return "&amp;";
    case '<': return "&lt;";
    case '>': return "&gt;";
    default: return nullptr;
    }
}

}  // namespace

std::string xml_escape(std::string_view text) {
    return replace_bytes(valid_utf8(text), [](char c) -> const char* {
        if (const char* e = markup_entity(c)) return e;
        if (c == '"') return "&quot;";
        return static_cast<unsigned char>(c) < 0x20 && c != '\t' ? " " : nullptr;
    });
}

std::string xml_escape_verbatim(std::string_view text, XmlPlace place) {
    bool attribute = place == XmlPlace::attribute;
    return replace_bytes(text, [attribute](char c) -> const char* {
        if (const char* e = markup_entity(c)) return e;
        if (c == '\r') return "&#13;";
        if (!attribute) return nullptr;
        return c == '"' ? "&quot;" : c == '\n' ? "&#10;" : c == '\t' ? "&#9;" : nullptr;
    });
}

std::string json_quote(std::string_view text) {
    std::string r = "\"", s = valid_utf8(text);
    for (char c : s) {
        unsigned char u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            r += '\\';
            r += c;
        } else if (u < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", u);
            r += buf;
        } else {
            r += c;
        }
    }
    return r + "\"";
}

}  // namespace splice::formats
