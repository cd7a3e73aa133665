// One zlib stream compressed in two halves (formats/graphics/deflate_parts.cpp):
// the walk over a deflate stream's blocks (inflate_walk.cpp) finds where libdeflate's
// stream ends (stored, fixed and dynamic blocks), and the joined stream
// inflates (zlib framing, Adler-32 and all) to exactly the input at every level.
#include <doctest/doctest.h>

#include <libdeflate.h>

#include <cstdint>
#include <vector>

#include "../formats/graphics/deflate_parts.hpp"
#include "../formats/graphics/inflate_walk.hpp"
#include "support.hpp"

using namespace splice::formats;

namespace {

// Mostly runs of one byte (a rendered figure's rows) or noise; a fast
// generator (megabytes of it), seeded from the tests' seed.
std::vector<std::uint8_t> data(std::size_t n, double noise) {
    std::vector<std::uint8_t> v(n);
    std::uint64_t x = test::rng()() | 1;
    const auto noisy = static_cast<std::uint32_t>(noise * 4294967295.0);
    std::uint8_t run = 0;
    for (std::size_t i = 0; i < n; ++i) {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        if ((x & 1023) == 0) run = static_cast<std::uint8_t>(x >> 40);
        v[i] = static_cast<std::uint32_t>(x >> 32) < noisy ? static_cast<std::uint8_t>(x >> 24) : run;
    }
    return v;
}

}  // namespace

TEST_CASE("the walk over a deflate stream finds its end, whatever its blocks") {
    for (int level : {0, 1, 2, 6, 12})
        for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{100}, std::size_t{70000}, std::size_t{1} << 20})
            for (double noise : {0.0, 0.01, 1.0}) {
                CAPTURE(level);
                CAPTURE(n);
                CAPTURE(noise);
                const auto in = data(n, noise);
                libdeflate_compressor* z = libdeflate_alloc_compressor(level);
                REQUIRE(z);
                std::vector<std::uint8_t> out(libdeflate_deflate_compress_bound(z, n));
                const std::size_t m = libdeflate_deflate_compress(z, in.data(), n, out.data(), out.size());
                libdeflate_free_compressor(z);
                REQUIRE(m > 0);
                const png::InflateWalk w = png::walk_deflate(out.data(), m, png::Codes::any);
                REQUIRE(w.ok);
                const std::size_t header = w.final_header_bit, end = w.end_bit;
                CHECK((end + 7) / 8 == m);
                CHECK(header < end);
                CHECK(((out[header / 8] >> (header % 8)) & 1) == 1);  // BFINAL
                CHECK_FALSE(png::walk_deflate(out.data(), m - 1, png::Codes::any).ok);  // cut short
                CHECK(png::walk_deflate(out.data(), m, png::Codes::as_zlib).ok);  // zlib would take it too
            }
}

TEST_CASE("two halves joined inflate to the input, at every level") {
    struct Case {
        int level;
        double noise;
    };
    for (Case c : {Case{0, 0.02}, Case{1, 0.02}, Case{2, 0.0}, Case{2, 0.02}, Case{2, 1.0}, Case{6, 0.02}, Case{9, 0.0}}) {
        const int level = c.level;
        const double noise = c.noise;
        {
            CAPTURE(level);
            CAPTURE(noise);
            const std::size_t n = png::kSplitFrom + 12345;
            const auto in = data(n, noise);
            HugeBuffer z;
            const std::size_t m = png::zlib_compress_parts(in.data(), n, level, z);
            std::vector<std::uint8_t> back(n);
            std::size_t got = 0;
            libdeflate_decompressor* d = libdeflate_alloc_decompressor();
            REQUIRE(d);
            const auto r = libdeflate_zlib_decompress(d, z.get(), m, back.data(), n, &got);
            libdeflate_free_decompressor(d);
            REQUIRE(r == LIBDEFLATE_SUCCESS);
            CHECK(got == n);
            CHECK(back == in);
            // The same bytes again (the split depends on the size only).
            HugeBuffer again;
            const std::size_t m2 = png::zlib_compress_parts(in.data(), n, level, again);
            REQUIRE(m2 == m);
            CHECK(std::equal(z.get(), z.get() + m, again.get()));
        }
    }
}
