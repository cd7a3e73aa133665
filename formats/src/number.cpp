// Shortest round-trip formatting: the digits come from Dragonbox (Jeon,
// "Dragonbox: A New Floating-Point Binary-to-Decimal Conversion Algorithm",
// 2020, as shipped in libfmt), the layout is std::to_chars's: fixed or
// scientific, whichever is shorter, fixed on a tie, exponents of at least two
// digits. The unit test compares every result with std::to_chars over
// millions of values. Above 2^53, where to_chars writes a fixed integer's
// exact digits rather than the shortest ones padded with zeros, and for a
// fixed precision, std::to_chars itself is used.
#include <splice/formats/number.hpp>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <fmt/format.h>

#include "number_internal.hpp"

namespace splice::formats {
namespace {

constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

constexpr std::uint64_t kPow10[] = {1,
                                    10,
                                    100,
                                    1000,
                                    10000,
                                    100000,
                                    1000000,
                                    10000000,
                                    100000000,
                                    1000000000,
                                    10000000000,
                                    100000000000,
                                    1000000000000,
                                    10000000000000,
                                    100000000000000,
                                    1000000000000000,
                                    10000000000000000,
                                    100000000000000000,
                                    1000000000000000000,
                                    10000000000000000000u};

// Decimal digits of v > 0 (log10 from the bit length, corrected by one compare).
int count_digits(std::uint64_t v) {
    int t = (std::bit_width(v) * 1233) >> 12;
    return t - (v < kPow10[t]) + 1;
}

void write_pair(char* at, unsigned r) { std::memcpy(at, kPairs + 2 * r, 2); }

}  // namespace

namespace detail {

// Exactly eight digits of x < 10^8 (leading zeros kept), without a division
// loop: the two 4-digit halves go in the two 32-bit lanes of a word, each lane
// is split into hundreds (x·10486 >> 20 is x/100 below 43699), then each
// 16-bit lane into tens (x·103 >> 10 is x/10 below 179); lanes never carry
// into each other. Little-endian, so the first digit lands in the lowest byte.
// Checked against printf for all 10^8 inputs once, sampled in unit_number.
void write8_digits(char* out, std::uint32_t x) {
    std::uint64_t v = (x / 10000) | (std::uint64_t{x % 10000} << 32);
    std::uint64_t q = ((v * 10486) >> 20) & 0x0000007F0000007Fu;
    v = q | ((v - q * 100) << 16);
    std::uint64_t t = ((v * 103) >> 10) & 0x000F000F000F000Fu;
    v = t | ((v - t * 10) << 8);
    v |= 0x3030303030303030u;
    if constexpr (std::endian::native == std::endian::big) v = __builtin_bswap64(v);
    std::memcpy(out, &v, 8);
}

}  // namespace detail

namespace {

// The n digits of d < 10^17, written into buf (at least 48 bytes); returns
// where they start. Fixed-size copies out of it may then read past the digits.
const char* digits_of(char* buf, std::uint64_t d, int n) {
    if (d < 100000000) {
        detail::write8_digits(buf + 9, static_cast<std::uint32_t>(d));
    } else {
        std::uint64_t hi = d / 100000000;
        buf[0] = static_cast<char>('0' + hi / 100000000);
        detail::write8_digits(buf + 1, static_cast<std::uint32_t>(hi % 100000000));
        detail::write8_digits(buf + 9, static_cast<std::uint32_t>(d % 100000000));
    }
    return buf + 17 - n;
}

// d·10^e (n digits) in fixed notation: d000 (e ≥ 0), dd.ddd, or 0.000ddd.
// The fixed-size copies write at most 26 bytes past out (number.hpp's room).
char* write_fixed(char* out, const char* digits, int n, int e) {
    if (e >= 0) {
        std::memcpy(out, digits, 17);
        std::memset(out + n, '0', static_cast<std::size_t>(e));
        return out + n + e;
    }
    if (-e < n) {
        int point = n + e;  // digits before the point (at most 16)
        int frac = -e;      // at most 16; more than 8 only when point ≤ 8
        std::memcpy(out, digits, 16);
        out[point] = '.';
        if (frac <= 8) std::memcpy(out + point + 1, digits + point, 8);
        else std::memcpy(out + point + 1, digits + point, 16);
        return out + n + 1;
    }
    // At most three zeros after the point: 0.0000d is longer than de-05.
    int zeros = -e - n;
    std::memcpy(out, "0.000", 5);
    std::memcpy(out + 2 + zeros, digits, 17);
    return out + 2 + zeros + n;
}

// d.ddde±XX with exponent x.
char* write_scientific(char* out, const char* digits, int n, int x) {
    out[0] = digits[0];
    if (n > 1) {
        out[1] = '.';
        std::memcpy(out + 2, digits + 1, 16);
        out += n + 1;
    } else {
        out += 1;
    }
    *out++ = 'e';
    *out++ = x < 0 ? '-' : '+';
    int ax = x < 0 ? -x : x;
    if (ax >= 100) {
        *out++ = static_cast<char>('0' + ax / 100);
        ax %= 100;
    }
    write_pair(out, static_cast<unsigned>(ax));
    return out + 2;
}

}  // namespace

const char* parse_plain_decimal(const char* p, const char* end, double& value) {
    static constexpr double kExact10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,
                                          1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19};
    bool negative = p != end && *p == '-';
    p += negative;
    const char* start = p;
    const char* point = nullptr;
    std::uint64_t m = 0;  // wraps past 19 digits, which are declined below
    for (; p != end; ++p) {
        unsigned d = static_cast<unsigned>(*p) - '0';
        if (d < 10u) m = m * 10 + d;
        else if (*p == '.' && !point) point = p;
        else break;
    }
    long digits = (p - start) - (point != nullptr);
    long whole = point ? point - start : p - start;
    long frac = digits - whole;
    if (whole == 0 || (point && frac == 0)) return nullptr;  // ".5" and "5." are from_chars's to read
    if (digits > 19 || m > (std::uint64_t{1} << 53)) return nullptr;
    // An exponent or a second point: not this subset.
    if (p != end && (*p == 'e' || *p == 'E' || *p == '.')) return nullptr;
    double v = static_cast<double>(m) / kExact10[frac];
    value = negative ? -v : v;
    return p;
}

char* format_number(char* out, double value, int precision) {
    if (value == 0) {  // also turns -0 into 0
        *out = '0';
        return out + 1;
    }
    if (precision > 0)
        return std::to_chars(out, out + kMaxNumberChars, value, std::chars_format::general, precision).ptr;
    std::uint64_t d;
    int e;
    // A number of at most three decimals (a typed coordinate written back,
    // a third of what convert writes): m/1000 is correctly rounded (Clinger),
    // so if it is the value, m·10^-3 reads back to it; below 1e12 the value's
    // rounding interval is narrower than 10^-3, so no other decimal with its
    // last digit at or above the third decimal reads back to it, and every
    // shorter decimal would: m·10^-3 is the one shortest, Dragonbox's digits.
    // (The bound comes first: converting a larger value to an integer overflows.)
    bool decimals3 = false;
    if (std::fabs(value) < 1e12) {
        double t = value * 1000;
        auto m = static_cast<long long>(t < 0 ? t - 0.5 : t + 0.5);
        decimals3 = static_cast<double>(m) / 1000 == value;
        d = static_cast<std::uint64_t>(m < 0 ? -m : m);
    }
    if (decimals3) {
        e = -3;
        while (d % 10 == 0) {
            d /= 10;
            ++e;
        }
    } else {
        auto dec = fmt::detail::dragonbox::to_decimal(value);
        d = dec.significand;
        e = dec.exponent;
    }
    int n = count_digits(d);
    int x = e + n - 1;  // the scientific exponent
    int ax = x < 0 ? -x : x;
    int scientific_length = n + (n > 1) + 2 + (ax >= 100 ? 3 : 2);
    int fixed_length = e >= 0 ? n + e : (-e < n ? n + 1 : 2 - e);
    bool fixed = fixed_length <= scientific_length;
    if (fixed && e > 0 && std::fabs(value) >= 9007199254740992.0)  // 2^53: exact integer digits
        return std::to_chars(out, out + kMaxNumberChars, value).ptr;
    if (value < 0) *out++ = '-';
    char buf[48];
    const char* digits = digits_of(buf, d, n);
    return fixed ? write_fixed(out, digits, n, e) : write_scientific(out, digits, n, x);
}

}  // namespace splice::formats
