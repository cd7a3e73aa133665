#include <splice/formats/path_data.hpp>

#include <charconv>
#include <cstdint>
#include <cstring>
#include <vector>

#include <splice/arc.hpp>
#include <splice/formats/errors.hpp>

namespace splice::formats {
namespace {

constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

constexpr std::uint64_t kPow10Int[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};

// Appends the decimal digits at q to m (m = m·10ⁿ + digits), advancing q;
// returns n. Eight bytes at a time where the input allows: a per-byte "not
// a digit" mask finds the run's length without a branch per digit, and the
// run is converted by three multiply-and-shift steps. m wraps (harmlessly:
// callers use it only for n ≤ 19).
inline long scan_digits(const char*& q, const char* end, std::uint64_t& m) {
    const char* start = q;
    while (end - q >= 8) {
        std::uint64_t w;
        std::memcpy(&w, q, 8);
        std::uint64_t x = w ^ 0x3030303030303030ULL;  // digit bytes become 0..9
        std::uint64_t bad = (((x & 0x7F7F7F7F7F7F7F7FULL) + 0x7676767676767676ULL) | x) & 0x8080808080808080ULL;
        int n = bad ? __builtin_ctzll(bad) / 8 : 8;
        if (n == 0) return q - start;
        // Keep the n digit bytes, moved to the top (the low bytes become leading zeros).
        std::uint64_t v = x << (8 * (8 - n));
        v = (v * 10 + (v >> 8)) & 0x00FF00FF00FF00FFULL;
        v = (v * 100 + (v >> 16)) & 0x0000FFFF0000FFFFULL;
        v = (v * 10000 + (v >> 32)) & 0xFFFFFFFFULL;
        m = m * kPow10Int[n] + v;
        q += n;
        if (n < 8) return q - start;
    }
    unsigned d;
    while (q != end && (d = static_cast<unsigned>(*q) - '0') < 10u) {
        m = m * 10 + d;
        ++q;
    }
    return q - start;
}

}  // namespace

// Clinger's fast path: a mantissa below 2^53 and a power of ten up to 1e22 are
// both exact doubles, so one multiplication or division rounds correctly.
// Up to 19 digits accumulate in a uint64 without overflow; longer mantissas
// (and exponents beyond ±22) go to std::from_chars, which is exact too.
bool PathCursor::number(double& out, bool* out_of_range) {
    const char* p = p_;
    bool neg = false;
    if (p != end_ && (*p == '+' || *p == '-')) neg = *p++ == '-';
    const char* digits_start = p;
    std::uint64_t m = 0;
    const char* q = p;
    unsigned d;
    long ndigits = scan_digits(q, end_, m);
    long nfrac = 0;
    if (q != end_ && *q == '.') {
        const char* r = q + 1;
        nfrac = scan_digits(r, end_, m);
        if (ndigits == 0 && nfrac == 0) return false;  // a lone '.'
        ndigits += nfrac;
        q = r;
    }
    if (ndigits == 0) return false;
    int exp10 = 0;
    if (q != end_ && (*q == 'e' || *q == 'E')) {
        const char* r = q + 1;
        bool eneg = false;
        if (r != end_ && (*r == '+' || *r == '-')) eneg = *r++ == '-';
        if (r != end_ && static_cast<unsigned>(*r) - '0' < 10u) {
            int e = 0;
            while (r != end_ && (d = static_cast<unsigned>(*r) - '0') < 10u) {
                if (e < 100000) e = e * 10 + static_cast<int>(d);
                ++r;
            }
            exp10 = eneg ? -e : e;
            q = r;
        }
    }
    long e10 = exp10 - nfrac;
    double v;
    if (ndigits <= 19 && m <= (std::uint64_t{1} << 53) && e10 >= -22 && e10 <= 22) {
        v = e10 < 0 ? static_cast<double>(m) / kPow10[-e10] : static_cast<double>(m) * kPow10[e10];
    } else {
        auto r = std::from_chars(digits_start, q, v);
        if (r.ec == std::errc::result_out_of_range) {
            // Underflow to zero is a value (0.0 to the precision SVG needs); overflow is not.
            bool zeroish = exp10 < 0 || m == 0;
            if (!zeroish) {
                if (out_of_range) *out_of_range = true;
                return false;
            }
            v = 0;
        } else if (r.ec != std::errc() || r.ptr != q) {
            return false;
        }
    }
    out = neg ? -v : v;
    p_ = q;
    return true;
}

int path_arg_count(char c) {
    switch (c | 0x20) {
    case 'm': case 'l': case 't': return 2;
    case 'h': case 'v': return 1;
    case 'c': return 6;
    case 's': case 'q': return 4;
    case 'a': return 7;
    case 'z': return 0;
    default: return -1;
    }
}

std::string PathParser::found() const {
    if (cur_.at_end()) return "the end of the data";
    std::size_t o = cur_.offset();
    std::size_t n = 1;
    // One whole UTF-8 character.
    while (o + n < text_.size() && (static_cast<unsigned char>(text_[o + n]) & 0xC0) == 0x80) ++n;
    return quote(text_.substr(o, n));
}

bool PathParser::fail(std::string message) {
    error_ = PathError{cur_.offset(), std::move(message)};
    done_ = true;
    return false;
}

bool PathParser::next(PathCommand& cmd) {
    if (done_) return false;
    cur_.skip_wsp();
    if (cur_.at_end()) {
        done_ = true;
        if (need_number_) return fail("expected a number after ',', found the end of the data");
        return false;
    }
    cmd.offset = cur_.offset();
    char c = cur_.peek();
    int n = path_arg_count(c);
    if (n >= 0 && !need_number_) {
        if (last_ == 0 && (c | 0x20) != 'm')
            return fail(std::string("path data must begin with a move-to (M or m), found ") + found());
        cmd.letter = c;
        cmd.implicit = false;
        cur_.advance();
    } else if (cur_.at_number_start() && last_ != 0) {
        if ((last_ | 0x20) == 'z') return fail("a number cannot follow Z (close path takes no arguments)");
        cmd.letter = last_ == 'M' ? 'L' : last_ == 'm' ? 'l' : last_;
        cmd.implicit = true;
        n = path_arg_count(cmd.letter);
    } else if (need_number_) {
        return fail("expected a number after ',', found " + found());
    } else if (last_ == 0) {
        return fail("path data must begin with a move-to (M or m), found " + found());
    } else {
        return fail("expected a path command or a number, found " + found());
    }
    need_number_ = false;
    cmd.nargs = n;
    bool arc = (cmd.letter | 0x20) == 'a';
    for (int i = 0; i < n; ++i) {
        if (i > 0) cur_.skip_comma_wsp();
        else cur_.skip_wsp();
        if (arc && (i == 3 || i == 4)) {
            bool f;
            if (!cur_.flag(f))
                return fail(std::string(i == 3 ? "expected the large-arc flag (0 or 1), found "
                                               : "expected the sweep flag (0 or 1), found ") + found());
            cmd.args[i] = f ? 1 : 0;
            continue;
        }
        bool range = false;
        if (!cur_.number(cmd.args[i], &range)) {
            if (range) return fail("number out of range");
            return fail(std::string("expected a number (argument ") + std::to_string(i + 1) + " of " +
                        std::to_string(n) + " of '" + cmd.letter + "'), found " + found());
        }
    }
    // A comma may separate this command's arguments from the next repeat's.
    if (n > 0) need_number_ = cur_.skip_comma_wsp();
    last_ = cmd.letter;  // an implicit repeat of M/m is turned into L/l above
    return true;
}

// ---- layer 3 ----

namespace {

class Simplifier {
public:
    Simplifier(PathSink& sink, const PathOptions& o) : sink_(sink), opt_(o) {}

    void feed(const PathCommand& c) {
        const double* a = c.args;
        bool rel = c.relative();
        Vec2 base = rel ? cur_ : Vec2{0, 0};
        char k = c.upper();
        switch (k) {
        case 'M': {
            // An implicit repeat of M is an L (the parser already says so).
            cur_ = start_ = base + Vec2{a[0], a[1]};
            sink_.move_to(cur_);
            open_ = true;
            prev_ = 'M';
            return;
        }
        case 'Z':
            if (open_) sink_.close();
            open_ = false;
            cur_ = start_;
            prev_ = 'Z';
            return;
        default: break;
        }
        ensure_open();
        switch (k) {
        case 'L': line(base + Vec2{a[0], a[1]}); break;
        case 'H': line({rel ? cur_.x + a[0] : a[0], cur_.y}); break;
        case 'V': line({cur_.x, rel ? cur_.y + a[0] : a[0]}); break;
        case 'C': cubic(base + Vec2{a[0], a[1]}, base + Vec2{a[2], a[3]}, base + Vec2{a[4], a[5]}); break;
        case 'S': {
            Vec2 c1 = (prev_ == 'C' || prev_ == 'S') ? 2.0 * cur_ - ctrl_ : cur_;
            cubic(c1, base + Vec2{a[0], a[1]}, base + Vec2{a[2], a[3]});
            break;
        }
        case 'Q': quad(base + Vec2{a[0], a[1]}, base + Vec2{a[2], a[3]}); break;
        case 'T': {
            Vec2 q = (prev_ == 'Q' || prev_ == 'T') ? 2.0 * cur_ - ctrl_ : cur_;
            quad(q, base + Vec2{a[0], a[1]});
            break;
        }
        case 'A': {
            ArcParams arc{cur_, a[0], a[1], a[2], a[3] != 0, a[4] != 0, base + Vec2{a[5], a[6]}};
            arc_into(arc, sink_, opt_);
            cur_ = arc.p1;
            break;
        }
        default: break;
        }
        prev_ = k;
    }

private:
    void ensure_open() {
        if (!open_) {
            sink_.move_to(cur_);
            open_ = true;
        }
    }
    void line(Vec2 p) {
        sink_.line_to(p);
        cur_ = p;
    }
    void cubic(Vec2 c1, Vec2 c2, Vec2 p) {
        sink_.cubic_to(c1, c2, p);
        ctrl_ = c2;
        cur_ = p;
    }
    void quad(Vec2 q, Vec2 p) {
        CubicBezier c = quadratic_to_cubic(cur_, q, p);
        sink_.cubic_to(c.p1, c.p2, c.p3);
        ctrl_ = q;
        cur_ = p;
    }

    PathSink& sink_;
    PathOptions opt_;
    Vec2 cur_{}, start_{}, ctrl_{};
    char prev_ = 0;
    bool open_ = false;
};

}  // namespace

std::optional<PathError> parse_path(std::string_view d, PathSink& sink, const PathOptions& options) {
    PathParser parser(d);
    Simplifier s(sink, options);
    PathCommand c;
    while (parser.next(c)) s.feed(c);
    return parser.error();
}

void arc_into(const ArcParams& arc, PathSink& sink, const PathOptions& options) {
    if (sink.keeps_arcs()) {
        std::vector<CubicBezier> pieces;
        ArcResult r = arc_to_cubics(arc, options.arc_tolerance, options.arc_relative_tolerance,
                                    [&](const CubicBezier& q) { pieces.push_back(q); });
        if (r.kind == ArcResult::line) sink.line_to(arc.p1);
        else sink.arc_to(arc, pieces);
        return;
    }
    ArcResult r = arc_to_cubics(arc, options.arc_tolerance, options.arc_relative_tolerance,
                                [&](const CubicBezier& q) { sink.cubic_to(q.p1, q.p2, q.p3); });
    if (r.kind == ArcResult::line) sink.line_to(arc.p1);
    else if (r.kind == ArcResult::cubics) sink.approximated(static_cast<std::size_t>(r.count), r.error);
}

}  // namespace splice::formats
