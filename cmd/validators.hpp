// The checks every numeric option goes through, so that no NaN, infinity or
// out-of-range value gets past the command line and every refusal is one
// line in the same words: "--margin: expected a finite number ≥ 0, found nan".
//
// Numbers are read as .pts numbers are (formats::parse_number: a finite
// decimal, no hex, no nan/inf), so 1e400 is refused as too large for a
// double instead of becoming inf. CLI11's own Range/PositiveNumber checks are
// not used: they let NaN through and print their bounds as DBL_MAX in full.
#pragma once

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <system_error>

#include <CLI/CLI.hpp>

#include <splice/formats/length.hpp>
#include <splice/formats/pts_reader.hpp>

namespace splice::cmd {

namespace detail {

// "1e400 is too large for a double (at most 1.8e308)" when the text is a
// decimal number out of range; empty otherwise.
inline std::string overflow_note(const std::string& v) {
    errno = 0;
    char* end = nullptr;
    double x = std::strtod(v.c_str(), &end);
    bool decimal = !v.empty() && end == v.c_str() + v.size() && v.find_first_of("xXnN") == std::string::npos;
    if (decimal && errno == ERANGE && std::isinf(x)) return v + " is too large for a double (at most 1.8e308)";
    return {};
}

// A floating-point check: `ok(x)` on the parsed value, `expected` the words.
template <class Ok>
CLI::Validator real(Ok ok, const std::string& expected, const std::string& label) {
    return CLI::Validator(
        [ok, expected](std::string& v) {
            auto x = formats::parse_number(v);
            if (x && ok(*x)) return std::string();
            if (!x)
                if (std::string note = overflow_note(v); !note.empty()) return note;
            return "expected " + expected + ", found " + v;
        },
        label);
}

}  // namespace detail

// Any finite number (tension, coordinates of --circle, sample positions).
inline CLI::Validator finite_number() {
    return detail::real([](double) { return true; }, "a finite number", "NUMBER");
}

// A finite number > 0 (sizes, tolerances, dpi, widths).
inline CLI::Validator positive_number() {
    return detail::real([](double x) { return x > 0; }, "a positive number", "POSITIVE");
}

// A length > 0 with an optional unit (formats::parse_length): -w 8cm, 3in,
// 200pt, 96px, --stroke-width 1.5pt; `bare` says what a plain number means.
inline CLI::Validator positive_length(formats::LengthUnit bare) {
    return CLI::Validator(
        [bare](std::string& v) {
            auto l = formats::parse_length(v, bare);
            if (l && l->value > 0) return std::string();
            if (std::string note = detail::overflow_note(v); !note.empty()) return note;
            return "expected a positive number, or a length with a unit (" + std::string(formats::kLengthUnits) +
                   "), found " + v;
        },
        "LENGTH");
}

// A finite number ≥ 0 (margins, distances).
inline CLI::Validator non_negative_number() {
    return detail::real([](double x) { return x >= 0; }, "a finite number ≥ 0", "NON-NEGATIVE");
}

// A finite number in [lo, hi] ("a number from 0 to 1").
inline CLI::Validator number_between(double lo, double hi) {
    auto words = [](double b) {
        std::string s = std::to_string(b);
        s.erase(s.find_last_not_of('0') + 1);
        if (!s.empty() && s.back() == '.') s.pop_back();
        return s;
    };
    std::string range = words(lo) + " to " + words(hi);
    return detail::real([lo, hi](double x) { return x >= lo && x <= hi; }, "a number from " + range, range);
}

// A whole number of type T in [lo, hi]; `expected` says which, e.g.
// "a whole number ≥ 1". Decimal digits only (CLI11 would also take 0x… and
// wrap "-1" for unsigned types).
template <class T>
CLI::Validator whole_number(T lo, T hi, const std::string& expected, const std::string& label) {
    return CLI::Validator(
        [lo, hi, expected](std::string& v) {
            const char* b = v.data();
            const char* e = v.data() + v.size();
            if (b != e && *b == '+') ++b;
            T x{};
            auto [end, ec] = std::from_chars(b, e, x);
            bool digits = b != e && (*b == '-' || (*b >= '0' && *b <= '9'));
            if (digits && *b != '-' && end == e && ec == std::errc::result_out_of_range)
                return v + " is too large (at most " + std::to_string(hi) + ")";
            if (digits && end == e && ec == std::errc() && x >= lo && x <= hi) return std::string();
            // "-1" for an unsigned T: from_chars refuses the sign; say "found -1".
            return "expected " + expected + ", found " + v;
        },
        label);
}

template <class T>
CLI::Validator positive_whole_number() {
    return whole_number<T>(1, std::numeric_limits<T>::max(), "a whole number ≥ 1", "POSITIVE");
}

template <class T>
CLI::Validator non_negative_whole_number() {
    return whole_number<T>(0, std::numeric_limits<T>::max(), "a whole number ≥ 0", "NON-NEGATIVE");
}

template <class T>
CLI::Validator whole_number_between(T lo, T hi) {
    std::string range = std::to_string(lo) + " to " + std::to_string(hi);
    return whole_number<T>(lo, hi, "a whole number from " + range, range);
}

}  // namespace splice::cmd
