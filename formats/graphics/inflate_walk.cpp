// The walk over a raw deflate stream; see inflate_walk.hpp.
#include "inflate_walk.hpp"

namespace splice::formats::png {
namespace {

using u8 = std::uint8_t;

constexpr u8 kLengthExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr u8 kDistanceExtra[30] = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                   6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
// The order the code-length code's lengths come in (RFC 1951 §3.2.7).
constexpr u8 kOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};

// A canonical Huffman code: how many codewords of each length, the symbols by codeword.
struct Code {
    short count[16];
    short symbol[320];
};

// Builds c from n code lengths; false when the code is over-subscribed or,
// by `codes`, incomplete (`lone_ok`: a lone codeword of length 1, or none, is
// allowed, as zlib allows it for the length and distance codes).
bool build(Code& c, const u8* lens, int n, Codes codes, bool lone_ok) {
    for (auto& k : c.count) k = 0;
    for (int i = 0; i < n; ++i) ++c.count[lens[i]];
    short offs[16];
    offs[1] = 0;
    for (int len = 1; len < 15; ++len) offs[len + 1] = static_cast<short>(offs[len] + c.count[len]);
    for (int i = 0; i < n; ++i)
        if (lens[i]) c.symbol[offs[lens[i]]++] = static_cast<short>(i);
    int max = 15;
    while (max >= 1 && c.count[max] == 0) --max;
    int left = 1;
    for (int len = 1; len <= 15; ++len) {
        left = (left << 1) - c.count[len];
        if (left < 0) return false;  // over-subscribed
    }
    if (codes == Codes::any || left == 0) return true;
    return lone_ok && max <= 1;
}

// Bits least significant first, as deflate packs them (RFC 1951 §3.1.1).
// The strictness is a template argument: the symbol loop is the PNG reader's
// hottest, and stays as tight as with one rule.
template <Codes codes_>
class Walker {
public:
    Walker(const u8* data, std::size_t size) : begin_(data), at_(data), end_(data + size) {}

    InflateWalk run() {
        InflateWalk w;
        for (bool last = false; !last;) {
            w.final_header_bit = position();
            std::uint32_t head;
            if (!bits(3, head)) return {};
            last = head & 1;
            const std::uint32_t type = head >> 1;
            const bool ok = type == 0 ? stored() : type == 1 ? fixed() : type == 2 ? dynamic() : false;
            if (!ok) return {};
        }
        w.ok = true;
        w.end_bit = position();
        return w;
    }

private:
    std::size_t position() const { return static_cast<std::size_t>(at_ - begin_) * 8 - static_cast<std::size_t>(have_); }

    // false when the input ends.
    bool bits(int n, std::uint32_t& v) {
        while (have_ < n) {
            if (at_ == end_) return false;
            buf_ |= std::uint64_t{*at_++} << have_;
            have_ += 8;
        }
        v = static_cast<std::uint32_t>(buf_ & ((std::uint64_t{1} << n) - 1));
        buf_ >>= n;
        have_ -= n;
        return true;
    }

    // The next symbol; -1 when no symbol has the codeword (or the input ended).
    int decode(const Code& c) {
        int code = 0, first = 0, index = 0;
        for (int len = 1; len <= 15; ++len) {
            std::uint32_t b;
            if (!bits(1, b)) return -1;
            code |= static_cast<int>(b);
            const int count = c.count[len];
            if (code - count < first) return c.symbol[index + (code - first)];
            index += count;
            first = (first + count) << 1;
            code <<= 1;
        }
        return -1;
    }

    bool stored() {
        buf_ >>= have_ % 8;  // to the byte boundary
        have_ -= have_ % 8;
        std::uint32_t len, nlen;
        if (!bits(16, len) || !bits(16, nlen) || (len ^ 0xffff) != nlen) return false;
        while (len > 0 && have_ >= 8) {  // whole bytes still buffered come first
            buf_ >>= 8;
            have_ -= 8;
            --len;
        }
        if (static_cast<std::size_t>(end_ - at_) < len) return false;
        at_ += len;
        return true;
    }

    // One block's symbols, up to its end-of-block.
    bool symbols(const Code& litlen, const Code& dist) {
        for (;;) {
            const int sym = decode(litlen);
            if (sym < 0 || sym > 285) return false;  // 286, 287: zlib's "invalid literal/length code"
            if (sym < 256) continue;
            if (sym == 256) return true;
            std::uint32_t v;
            if (!bits(kLengthExtra[sym - 257], v)) return false;
            const int d = decode(dist);
            if (d < 0 || d > 29) return false;  // 30, 31: "invalid distance code"
            if (!bits(kDistanceExtra[d], v)) return false;
        }
    }

    bool fixed() {
        u8 lens[288];
        int i = 0;
        for (; i < 144; ++i) lens[i] = 8;
        for (; i < 256; ++i) lens[i] = 9;
        for (; i < 280; ++i) lens[i] = 7;
        for (; i < 288; ++i) lens[i] = 8;
        u8 dlens[30];
        for (auto& l : dlens) l = 5;
        Code litlen, dist;
        build(litlen, lens, 288, Codes::any, false);
        build(dist, dlens, 30, Codes::any, false);  // 30 of 32 five-bit codewords: 30 and 31 have none
        return symbols(litlen, dist);
    }

    // The code lengths of a dynamic block, nlen + ndist of them, into lens.
    bool code_lengths(const Code& pre, u8* lens, int total) {
        int have = 0;
        while (have < total) {
            const int sym = decode(pre);
            if (sym < 0) return false;
            if (sym < 16) {
                lens[have++] = static_cast<u8>(sym);
                continue;
            }
            std::uint32_t extra;
            int len = 0, copy = 0;
            if (sym == 16) {
                if (have == 0 || !bits(2, extra)) return false;  // "invalid bit length repeat"
                len = lens[have - 1];
                copy = 3 + static_cast<int>(extra);
            } else if (sym == 17) {
                if (!bits(3, extra)) return false;
                copy = 3 + static_cast<int>(extra);
            } else {
                if (!bits(7, extra)) return false;
                copy = 11 + static_cast<int>(extra);
            }
            if (have + copy > total) return false;
            while (copy--) lens[have++] = static_cast<u8>(len);
        }
        return true;
    }

    bool dynamic() {
        std::uint32_t hlit, hdist, hclen;
        if (!bits(5, hlit) || !bits(5, hdist) || !bits(4, hclen)) return false;
        const int nlen = static_cast<int>(hlit) + 257, ndist = static_cast<int>(hdist) + 1;
        if (nlen > 286 || ndist > 30) return false;  // "too many length or distance symbols"
        u8 lens[320] = {};
        for (std::uint32_t i = 0; i < hclen + 4; ++i) {
            std::uint32_t v;
            if (!bits(3, v)) return false;
            lens[kOrder[i]] = static_cast<u8>(v);
        }
        Code pre;
        if (!build(pre, lens, 19, codes_, false)) return false;  // "invalid code lengths set"
        if (!code_lengths(pre, lens, nlen + ndist)) return false;
        if (lens[256] == 0) return false;  // "invalid code -- missing end-of-block"
        Code litlen, dist;
        if (!build(litlen, lens, nlen, codes_, true) || !build(dist, lens + nlen, ndist, codes_, true)) return false;
        return symbols(litlen, dist);
    }

    const u8* begin_;
    const u8* at_;
    const u8* end_;
    std::uint64_t buf_ = 0;
    int have_ = 0;
};

}  // namespace

InflateWalk walk_deflate(const std::uint8_t* p, std::size_t n, Codes codes) {
    return codes == Codes::any ? Walker<Codes::any>(p, n).run() : Walker<Codes::as_zlib>(p, n).run();
}

}  // namespace splice::formats::png
