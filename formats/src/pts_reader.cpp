#include "pts_reader_internal.hpp"

#include <charconv>
#include <cmath>

namespace splice::formats {

using pts_detail::Reader;

std::optional<double> parse_number(std::string_view s) {
    if (s.empty()) return std::nullopt;
    const char* b = s.data();
    const char* e = s.data() + s.size();
    if (*b == '+') ++b;
    if (b == e) return std::nullopt;
    // Only decimal digits, one dot, one exponent: rules out inf, nan, hex floats.
    char c0 = *b == '-' ? (b + 1 < e ? b[1] : '\0') : *b;
    if (!((c0 >= '0' && c0 <= '9') || c0 == '.')) return std::nullopt;
    for (const char* p = b; p < e; ++p) {
        char c = *p;
        if (c == 'x' || c == 'X' || c == 'p' || c == 'P') return std::nullopt;
    }
    double v = 0;
    if (parse_plain_decimal(b, e, v) == e) return v;
    auto r = std::from_chars(b, e, v, std::chars_format::general);
    if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v)) return std::nullopt;
    return v;
}

void read_pts(LineReader& in, const Overrides& overrides, CurveHandler& handler, const PtsOptions& options) {
    Reader(in, overrides, options, handler).run();
}

std::vector<std::string_view> pts_directive_names() { return Reader::directive_names(); }

}  // namespace splice::formats