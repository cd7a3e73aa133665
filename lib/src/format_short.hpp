// The one number formatter of lib/'s messages: the shortest decimal that
// reads back to the same double, laid out as std::to_chars does (fixed or
// exponent form, whichever is shorter, fixed on a tie: 0.5, 1e-30, 1e+05),
// like every number splice writes. Locale-free, no I/O headers. Not installed.
#pragma once

#include <charconv>
#include <string>

namespace splice::detail {

inline std::string format_short(double v) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

}  // namespace splice::detail
