// UTF-8, strictly (internal to formats/; not installed): the one decoder
// behind XML preparation's character checks and valid_utf8(), inline for
// the former's loop over every non-ASCII character.
//
// A sequence is well-formed when it is the shortest form of a code point up
// to U+10FFFF that is not a surrogate (RFC 3629): no stray continuation
// byte, no overlong form, no truncated sequence.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace splice::formats {

// The UTF-8 character at s[i] (i < s.size()): its length in bytes (1 to 4)
// with its code point in `cp`, or 0 when the bytes there are not
// well-formed, with `why` set to a phrase for messages ("an overlong
// encoding", "a truncated sequence", …).
inline std::size_t decode_utf8(std::string_view s, std::size_t i, char32_t& cp, const char*& why) {
    auto b0 = static_cast<unsigned char>(s[i]);
    if (b0 < 0x80) {
        cp = b0;
        return 1;
    }
    if (b0 < 0xC0) return why = "a continuation byte with no lead byte", 0;
    if (b0 < 0xC2) return why = "an overlong encoding", 0;
    std::size_t n = b0 < 0xE0 ? 2 : b0 < 0xF0 ? 3 : b0 < 0xF5 ? 4 : 0;
    if (n == 0) return why = "a byte that never occurs in UTF-8", 0;
    cp = b0 & (0x7F >> n);
    for (std::size_t k = 1; k < n; ++k) {
        if (i + k >= s.size() || (static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80)
            return why = "a truncated sequence", 0;
        cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    }
    if ((n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000)) return why = "an overlong encoding", 0;
    if (cp >= 0xD800 && cp <= 0xDFFF) return why = "an encoded surrogate", 0;
    if (cp > 0x10FFFF) return why = "a code point beyond U+10FFFF", 0;
    return n;
}

// Appends code point `c` (at most U+10FFFF, not a surrogate) as UTF-8.
inline void append_utf8(std::string& s, char32_t c) {
    if (c < 0x80) {
        s += static_cast<char>(c);
    } else if (c < 0x800) {
        s += static_cast<char>(0xC0 | (c >> 6));
        s += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
        s += static_cast<char>(0xE0 | (c >> 12));
        s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        s += static_cast<char>(0x80 | (c & 0x3F));
    } else {
        s += static_cast<char>(0xF0 | (c >> 18));
        s += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
        s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        s += static_cast<char>(0x80 | (c & 0x3F));
    }
}

}  // namespace splice::formats
