// Number formatting: the one function every writer uses for coordinates.
//
// precision 0: the shortest decimal that reads back to the same double,
// byte for byte what std::to_chars writes (digits by Dragonbox, see
// number.cpp); precision N (1..17): N significant digits. Negative zero
// is written as 0; callers never pass NaN or infinity (lib guarantees finite
// output).
#pragma once

#include <string>

namespace splice::formats {

// Writes at most kMaxNumberChars bytes at out and returns the end of the
// number (at most 24 characters; the bytes after it are scratch).
constexpr int kMaxNumberChars = 32;
char* format_number(char* out, double value, int precision = 0);

// Reading's fast path: a plain decimal "[-]ddd[.ddd]" (no '+', no exponent)
// of at most 19 digits whose digits as an integer m are at most 2^53 (so at
// most 19 after the point). m and 10^k are then exact doubles and one division
// rounds correctly (Clinger 1990), so the value is std::from_chars's, bit for
// bit. Returns the end of the number (the first byte that cannot continue it),
// or nullptr when the text at p is not such a number: read it with from_chars.
const char* parse_plain_decimal(const char* p, const char* end, double& value);

// The same as a string (for messages): "0.0001", "1e+300", never "0.000000".
inline std::string number_string(double value, int precision = 0) {
    char buf[kMaxNumberChars];
    return std::string(buf, format_number(buf, value, precision));
}

}  // namespace splice::formats
