// The I/O buffers' growth (internal: Output's and LineReader's; not
// installed): new bytes are not zeroed.
//
// The buffers (Output's up to 1 MiB, LineReader's 256 KiB) are written before
// they are read; zeroing them cost a quarter of a small `convert`'s
// instructions and a page fault per 4 KiB touched for nothing. Allocated
// without initialisation, a large buffer stays untouched, unmapped memory
// until bytes are written into it.
#pragma once

#include <cstddef>
#include <cstring>
#include <memory>

namespace splice::formats {

// Makes `buf` (of `size` bytes) `want` bytes long and sets `size`: its first
// `keep` bytes (at most both sizes) are kept, the others are uninitialised.
inline void resize_buffer(std::unique_ptr<char[]>& buf, std::size_t& size, std::size_t want, std::size_t keep) {
    auto grown = std::make_unique_for_overwrite<char[]>(want);
    keep = std::min({keep, size, want});
    if (keep > 0) std::memcpy(grown.get(), buf.get(), keep);
    buf = std::move(grown);
    size = want;
}

}  // namespace splice::formats
