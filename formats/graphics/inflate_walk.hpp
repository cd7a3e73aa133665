// The one walk over a raw deflate stream (RFC 1951) that both PNG paths need
// (internal; not installed): it decodes every block's Huffman codes and
// symbols a bit at a time, as zlib's puff does, and writes no output.
//
//   - deflate_parts.cpp finds where libdeflate's stream's final block starts
//     and where the stream ends, to join two streams (Codes::any).
//   - png_decode.cpp's fast path asks whether zlib, libpng's inflater, would
//     take a stream that libdeflate already inflated (Codes::as_zlib).
//
// Both refuse what every inflater refuses: block type 3, a stored block
// whose length and complement disagree or that runs past the input, more
// than 286 length or 30 distance codes, a repeat with nothing to repeat or
// past the code lengths, no end-of-block code, an over-subscribed code, the
// length symbols 286/287 and distance symbols 30/31 when used, a codeword no
// symbol has, and input that ends inside a block. Only the completeness of
// the codes differs (`Codes`). Distances are not checked against the output
// (there is none), nor is anything after the final block.
#pragma once

#include <cstddef>
#include <cstdint>

namespace splice::formats::png {

enum class Codes {
    any,      // an incomplete code is accepted (its unused codewords fail when read)
    as_zlib,  // zlib's inflate_table: the code-length code complete; a length or
              // distance code complete, or a single codeword of length 1, or empty
};

struct InflateWalk {
    bool ok = false;                   // the stream is whole by the rules above
    std::size_t final_header_bit = 0;  // where the final block's header starts
    std::size_t end_bit = 0;           // the bit after the final block's last
};

// Walks p[0, n) up to the end of its final block.
InflateWalk walk_deflate(const std::uint8_t* p, std::size_t n, Codes codes);

}  // namespace splice::formats::png
