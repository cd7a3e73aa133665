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

// Writes at most kMaxNumberChars characters at out; returns the end.
constexpr int kMaxNumberChars = 32;
char* format_number(char* out, double value, int precision = 0);

// The same as a string (for messages): "0.0001", "1e+300", never "0.000000".
inline std::string number_string(double value, int precision = 0) {
    char buf[kMaxNumberChars];
    return std::string(buf, format_number(buf, value, precision));
}

}  // namespace splice::formats
