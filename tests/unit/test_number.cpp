// format_number: shortest round trip through Dragonbox, byte-identical to
// std::to_chars (the reference) on every kind of double a writer meets.
#include <doctest/doctest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include <splice/formats/number.hpp>

#include "../formats/src/number_internal.hpp"

using splice::formats::format_number;
using splice::formats::kMaxNumberChars;
using splice::formats::parse_plain_decimal;

namespace {

std::string ours(double v) {
    char buf[kMaxNumberChars];
    return std::string(buf, format_number(buf, v, 0));
}

std::string reference(double v) {
    if (v == 0) return "0";
    char buf[64];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// Counts the values where the two disagree (and shows the first few).
struct Agreement {
    long checked = 0, differ = 0;
    void check(double v) {
        if (!std::isfinite(v)) return;
        ++checked;
        std::string a = ours(v), b = reference(v);
        if (a != b && ++differ <= 5) MESSAGE(b << " formatted as " << a);
    }
};

}  // namespace

TEST_CASE("format_number agrees with std::to_chars byte for byte") {
    Agreement agree;
    std::mt19937_64 rng(20261215);
    std::uniform_real_distribution<double> coordinate(-1000, 1000);
    for (long i = 0; i < 400000; ++i) {
        std::uint64_t bits = rng();
        double v;
        std::memcpy(&v, &bits, sizeof v);
        agree.check(v);                                         // any bit pattern, subnormals included
        agree.check(coordinate(rng));                           // full-precision coordinates
        agree.check(std::round(coordinate(rng) * 1000) / 1000);  // decimals typed by people
        agree.check(static_cast<double>(static_cast<long long>(coordinate(rng) * 1e6)) / (1 << (i % 30)));
        agree.check(std::ldexp(1.0, static_cast<int>(i % 2098) - 1074));  // every power of two
        double p10 = std::pow(10.0, static_cast<int>(i % 630) - 315);     // powers of ten and neighbours
        agree.check(p10);
        agree.check(std::nextafter(p10, 0.0));
        agree.check(std::nextafter(p10, 2 * p10));
    }
    // Around 2^53, where fixed notation changes from shortest to exact digits.
    for (double v = 9007199254740992.0 - 64; v < 9007199254740992.0 + 64; v = std::nextafter(v, 1e300)) agree.check(v);
    for (int k = 15; k < 24; ++k)
        for (int j = -20; j <= 20; ++j) agree.check(std::pow(10.0, k) + j * std::pow(2.0, k - 15));
    agree.check(std::numeric_limits<double>::max());
    agree.check(std::numeric_limits<double>::min());
    agree.check(std::numeric_limits<double>::denorm_min());
    agree.check(-std::numeric_limits<double>::max());
    CHECK(agree.checked > 3000000);
    CHECK(agree.differ == 0);
}

TEST_CASE("format_number agrees with std::to_chars at every digit count, point position and exponent") {
    Agreement agree;
    std::mt19937_64 rng(20261217);
    char text[64];
    // n significant digits (1..17) times 10^k: every fixed layout (d000, dd.ddd
    // with the point after each digit, 0.000ddd) and scientific on both sides.
    for (int n = 1; n <= 17; ++n) {
        std::uniform_int_distribution<std::uint64_t> digits(n == 1 ? 1 : std::uint64_t(std::pow(10.0, n - 1)),
                                                            std::uint64_t(std::pow(10.0, n)) - 1);
        for (int k = -40; k <= 40; ++k)
            for (int i = 0; i < 400; ++i) {
                int len = std::snprintf(text, sizeof text, "%s%llue%d", i % 2 ? "-" : "",
                                        static_cast<unsigned long long>(digits(rng)), k);
                double v = 0;
                std::from_chars(text, text + len, v);
                agree.check(v);
            }
    }
    // What the writers meet: Catmull-Rom control points (-a + 6b + c) / 6 and
    // midpoints of typed coordinates at every scale, and integers.
    std::uniform_int_distribution<long long> typed(-2000000, 2000000);
    for (long i = 0; i < 300000; ++i) {
        double scale = std::pow(10.0, static_cast<int>(i % 13) - 6);
        double a = static_cast<double>(typed(rng)) * scale, b = static_cast<double>(typed(rng)) * scale,
               c = static_cast<double>(typed(rng)) * scale;
        agree.check((-a + 6 * b + c) / 6);
        agree.check((a + b) / 2);
        agree.check(a);
        agree.check(static_cast<double>(typed(rng)));
    }
    // format_number's three-decimal shortcut up to its bound of 1e12 and past it.
    std::uniform_int_distribution<long long> millis(-2000000000000000, 2000000000000000);
    for (long i = 0; i < 200000; ++i) {
        double v = static_cast<double>(millis(rng) >> (i % 40)) / 1000;
        agree.check(v);
        agree.check(std::nextafter(v, 0.0));
        agree.check(std::nextafter(v, 1e300));
    }
    for (double v : {1e12, 999999999999.999, 999999999999.9999, -999999999999.999, 0.001, 0.0005, 0.0015})
        agree.check(v);
    CHECK(agree.checked > 2300000);
    CHECK(agree.differ == 0);
}

TEST_CASE("write8_digits: eight digits of every sampled value below 10^8") {
    std::mt19937 rng(8);
    std::uniform_int_distribution<std::uint32_t> any(0, 99999999);
    long bad = 0;
    auto check = [&](std::uint32_t x) {
        char ours[8], ref[16];
        splice::formats::detail::write8_digits(ours, x);
        std::snprintf(ref, sizeof ref, "%08u", x);
        if (std::memcmp(ours, ref, 8) != 0 && ++bad <= 5) MESSAGE(x << " written as " << std::string(ours, 8));
    };
    for (std::uint32_t x = 0; x < 200000; ++x) check(x);                 // every value with leading zeros
    for (std::uint32_t x = 99999999; x > 99800000; --x) check(x);         // the top
    for (std::uint32_t p = 10000; p <= 10000000; p *= 10)                  // around every power of ten
        for (std::uint32_t j = 0; j < 2000; ++j) check(p - 1000 + j);
    for (int i = 0; i < 1000000; ++i) check(any(rng));
    CHECK(bad == 0);
}

TEST_CASE("format_number: zero, signs and precision") {
    char buf[kMaxNumberChars];
    CHECK(std::string(buf, format_number(buf, -0.0, 0)) == "0");
    CHECK(std::string(buf, format_number(buf, 0.0, 5)) == "0");
    CHECK(ours(-2.5) == "-2.5");
    CHECK(ours(1e21) == "1e+21");
    CHECK(ours(1e-7) == "1e-07");
    CHECK(ours(123456789) == "123456789");
    CHECK(ours(0.001) == "0.001");
    CHECK(std::string(buf, format_number(buf, 1.0 / 3, 4)) == "0.3333");
}

TEST_CASE("parse_plain_decimal reads what std::from_chars reads, bit for bit, or declines") {
    std::mt19937_64 rng(20261218);
    long checked = 0, declined = 0, differ = 0;
    auto check = [&](const std::string& t) {
        double ours = 0, ref = 0;
        const char* b = t.data();
        const char* e = b + t.size();
        const char* end = parse_plain_decimal(b, e, ours);
        if (!end) {
            ++declined;
            return;
        }
        ++checked;
        auto r = std::from_chars(b, e, ref);
        std::uint64_t a = 0, c = 0;
        std::memcpy(&a, &ours, 8);
        std::memcpy(&c, &ref, 8);
        if ((r.ptr != end || a != c) && ++differ <= 5) MESSAGE(t << " read as " << ours << " not " << ref);
    };
    std::string digits = "0123456789";
    for (long i = 0; i < 1500000; ++i) {
        // Up to 21 digits with the point anywhere (or none), either sign,
        // leading zeros, and the 2^53 edge; sometimes followed by a blank.
        int n = 1 + static_cast<int>(rng() % 21);
        std::string t = rng() % 2 ? "-" : "";
        bool zeros = rng() % 4 == 0;
        for (int j = 0; j < n; ++j) t += zeros && j < 3 ? '0' : digits[rng() % 10];
        if (rng() % 5 != 0) t.insert(t.size() - static_cast<std::size_t>(rng() % static_cast<std::uint64_t>(n)), ".");
        if (i % 7 == 0) t += ' ';
        check(t);
    }
    for (std::uint64_t m = (std::uint64_t{1} << 53) - 20; m < (std::uint64_t{1} << 53) + 20; ++m)
        for (int k = 0; k <= 16; ++k) {
            std::string t = std::to_string(m);
            t.insert(t.size() - static_cast<std::size_t>(k), k ? "." : "");
            check(t);
        }
    for (const char* t : {"-0.0", "0", "-0", "0.0000000000000000000001", "1e5", "5.", ".5", "-", "", "1.2.3", "+1", "12x"})
        check(t);
    MESSAGE(checked << " read, " << declined << " declined");
    CHECK(checked > 900000);
    CHECK(declined > 100000);
    CHECK(differ == 0);
}
