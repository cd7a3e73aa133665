// UTF-8, strictly (internal to formats/; not installed): the one decoder
// behind XML preparation's character checks and valid_utf8().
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
std::size_t decode_utf8(std::string_view s, std::size_t i, char32_t& cp, const char*& why);

// Appends code point `c` (at most U+10FFFF, not a surrogate) as UTF-8.
void append_utf8(std::string& s, char32_t c);

}  // namespace splice::formats
