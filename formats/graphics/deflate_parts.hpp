// One zlib stream compressed in pieces on two threads (internal; the PNG
// writer's IDAT).
//
// libdeflate compresses a buffer in one call into a complete deflate stream:
// its last block is marked final and it ends mid-byte, so two streams do not
// concatenate. zlib_compress_parts compresses the two halves of the input in
// parallel, walks the first half's blocks (inflate_walk.hpp, Huffman headers
// and codes, no output) to find its final block, clears that block's BFINAL bit and closes
// the half with an empty stored block (what zlib's Z_SYNC_FLUSH writes), so
// the second half's stream follows on a byte boundary; one Adler-32 of the
// whole input ends it. The split is fixed by the input's size (halves only from
// kSplitFrom bytes on), so the bytes never depend on the threads; below it, or
// if the walk ever failed, the input is compressed in one piece as before.
#pragma once

#include <cstddef>
#include <cstdint>

#include "png_codec.hpp"

namespace splice::formats::png {

constexpr std::size_t kSplitFrom = std::size_t{8} << 20;

// The zlib stream of in[0, n) at libdeflate `level`, into `out` (allocated
// here); returns its length. Throws graphics::Failure.
std::size_t zlib_compress_parts(const std::uint8_t* in, std::size_t n, int level, HugeBuffer& out);


}  // namespace splice::formats::png
