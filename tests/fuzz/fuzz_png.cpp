// libFuzzer target: the defensive PNG decoder (formats/graphics/png_decode.cpp).
// Invariants: no crash, no allocation beyond the pixel limit (libFuzzer's -rss_limit_mb catches that), failures are status 65 with a
// one-line message, a decoded image has exactly width × height × 4 bytes —
// and the decoder (its libdeflate fast path where it vouches for a file)
// agrees with libpng alone: the same status, message and pixels. Each input
// is tried as it is and with every whole chunk's CRC made right, so that
// mutations reach the decoders past the CRC checks.
#include <cstdint>
#include <cstdlib>
#include <string>

#include <libdeflate.h>

#include "../../formats/graphics/png_codec.hpp"

namespace {

void check(const std::string& bytes) {
    splice::formats::Image image;
    splice::formats::GraphicsStatus st = splice::formats::png::decode(bytes, "fuzz.png", 4'000'000, image);
    if (st.code == 0) {
        if (image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) std::abort();
    } else {
        if (st.code != 65 || st.message.empty() || st.message.find('\n') != std::string::npos) std::abort();
    }
    splice::formats::Image reference;
    splice::formats::GraphicsStatus ref = splice::formats::png::decode_with_libpng(bytes, "fuzz.png", 4'000'000, reference);
    if (ref.code != st.code || ref.message != st.message) std::abort();
    if (st.code == 0 && (reference.width != image.width || reference.height != image.height || reference.rgba != image.rgba))
        std::abort();
}

// The same bytes with each complete chunk's CRC recomputed; false when none changed.
bool with_crcs_fixed(std::string& b) {
    bool changed = false;
    std::size_t at = 8;
    while (at + 12 <= b.size()) {
        auto u = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(b[i])); };
        std::uint32_t len = u(at) << 24 | u(at + 1) << 16 | u(at + 2) << 8 | u(at + 3);
        if (len > b.size() - at - 12) break;
        std::uint32_t crc = libdeflate_crc32(0, b.data() + at + 4, len + 4);
        std::size_t c = at + 8 + len;
        for (int k = 0; k < 4; ++k) {
            char want = static_cast<char>(crc >> (24 - 8 * k));
            if (b[c + k] != want) changed = true;
            b[c + k] = want;
        }
        at = c + 4;
    }
    return changed;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string bytes(reinterpret_cast<const char*>(data), size);
    check(bytes);
    if (with_crcs_fixed(bytes)) check(bytes);
    return 0;
}
