// One zlib stream compressed in pieces on two threads; see deflate_parts.hpp.
#include "deflate_parts.hpp"

#include <libdeflate.h>

#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <thread>

#include "guarded.hpp"
#include "inflate_walk.hpp"

namespace splice::formats::png {
namespace {

struct CompressorDeleter {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};
using Compressor = std::unique_ptr<libdeflate_compressor, CompressorDeleter>;

Compressor compressor(int level) {
    Compressor z(libdeflate_alloc_compressor(level));
    if (!z) throw std::bad_alloc();
    return z;
}

std::size_t whole(const std::uint8_t* in, std::size_t n, int level, HugeBuffer& out) {
    Compressor z = compressor(level);
    const std::size_t bound = libdeflate_zlib_compress_bound(z.get(), n);
    out = HugeBuffer(bound);  // pages never written are never touched
    const std::size_t m = libdeflate_zlib_compress(z.get(), in, n, out.get(), bound);
    if (m == 0) throw graphics::Failure{70, "PNG writer: libdeflate could not compress the image"};
    return m;
}

// A raw deflate stream of in[0, n) into a buffer of its own.
struct Piece {
    HugeBuffer bytes;
    std::size_t size = 0;
    void compress(const std::uint8_t* in, std::size_t n, int level) {
        Compressor z = compressor(level);
        const std::size_t bound = libdeflate_deflate_compress_bound(z.get(), n);
        bytes = HugeBuffer(bound);
        size = libdeflate_deflate_compress(z.get(), in, n, bytes.get(), bound);
    }
};

}  // namespace

std::size_t zlib_compress_parts(const std::uint8_t* in, std::size_t n, int level, HugeBuffer& out) {
    if (n < kSplitFrom) return whole(in, n, level, out);
    const std::size_t half = n / 2;
    Piece a, b;
    std::exception_ptr error;
    std::size_t final_header = 0, end = 0;
    bool walked = false;
    auto first = [&] {
        try {
            a.compress(in, half, level);
            if (a.size == 0) return;
            const InflateWalk w = walk_deflate(a.bytes.get(), a.size, Codes::any);
            walked = w.ok;
            final_header = w.final_header_bit;
            end = w.end_bit;
        } catch (...) {
            error = std::current_exception();
        }
    };
    std::thread t;
    try {
        t = std::thread(first);
    } catch (...) {  // no thread: the same work, one piece after the other
        first();
    }
    try {
        b.compress(in + half, n - half, level);
    } catch (...) {
        if (t.joinable()) t.join();
        throw;
    }
    if (t.joinable()) t.join();
    if (error) std::rethrow_exception(error);
    if (!walked || b.size == 0) return whole(in, n, level, out);

    // zlib header (deflate, 32 KiB window, no dictionary), the first half up
    // to its end without BFINAL, an empty stored block, the second half, Adler-32.
    const std::size_t a_bytes = (end + 3 + 7) / 8;  // + the stored block's 3 header bits, to the byte
    const std::size_t total = 2 + a_bytes + 4 + b.size + 4;
    out = HugeBuffer(total);
    std::uint8_t* o = out.get();
    o[0] = 0x78;
    o[1] = 0x01;
    std::memcpy(o + 2, a.bytes.get(), end / 8 + (end % 8 ? 1 : 0));
    std::uint8_t* s = o + 2;
    s[final_header / 8] = static_cast<std::uint8_t>(s[final_header / 8] & ~(1u << (final_header % 8)));
    if (end % 8) s[end / 8] = static_cast<std::uint8_t>(s[end / 8] & ((1u << (end % 8)) - 1));  // bits after the end: 0
    for (std::size_t i = (end + 7) / 8; i < a_bytes; ++i) s[i] = 0;  // BFINAL 0, BTYPE 00, padding
    std::uint8_t* q = s + a_bytes;
    q[0] = 0x00;  // LEN 0, NLEN 0xffff
    q[1] = 0x00;
    q[2] = 0xff;
    q[3] = 0xff;
    q += 4;
    std::memcpy(q, b.bytes.get(), b.size);
    q += b.size;
    const std::uint32_t adler = libdeflate_adler32(1, in, n);
    for (int sh = 24; sh >= 0; sh -= 8) *q++ = static_cast<std::uint8_t>(adler >> sh);
    return static_cast<std::size_t>(q - o);
}

}  // namespace splice::formats::png
