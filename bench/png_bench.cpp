// PNG encoders and decoders side by side on the same pixels, in one process:
// splice's writer (row filter "up" + libdeflate, png_encode.cpp) at levels
// 0-9, libspng's encoder (zlib, its default adaptive filters and "up" only),
// and libpng's simplified writer (zlib level 6, adaptive filters: what the
// module used before); decoding with splice's reader (libpng), libspng and
// libpng's simplified reader.
// Prints, per row, the best and median CPU time of N runs (CPU time, not
// wall: the machine may be shared) and the file size.
//
// usage: png_bench FILE.png [RUNS]
#include <spng.h>
#include <png.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "../formats/graphics/png_codec.hpp"

using namespace splice::formats;

namespace {

double cpu_now() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void row(const char* name, int runs, const std::function<std::size_t()>& f) {
    std::vector<double> t;
    std::size_t bytes = 0;
    for (int i = 0; i < runs; ++i) {
        double t0 = cpu_now();
        bytes = f();
        t.push_back(cpu_now() - t0);
    }
    std::sort(t.begin(), t.end());
    std::printf("%-34s %9.1f %9.1f %12zu\n", name, t.front() * 1e3, t[t.size() / 2] * 1e3, bytes);
}

std::size_t spng_encode(const Image& im, int level, bool up_only) {
    spng_ctx* c = spng_ctx_new(SPNG_CTX_ENCODER);
    spng_set_option(c, SPNG_ENCODE_TO_BUFFER, 1);
    spng_set_option(c, SPNG_IMG_COMPRESSION_LEVEL, level);
    if (up_only) spng_set_option(c, SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_UP);
    spng_ihdr ihdr{};
    ihdr.width = static_cast<std::uint32_t>(im.width);
    ihdr.height = static_cast<std::uint32_t>(im.height);
    ihdr.bit_depth = 8;
    ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
    spng_set_ihdr(c, &ihdr);
    int r = spng_encode_image(c, im.rgba.data(), im.rgba.size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE);
    std::size_t len = 0;
    int err = 0;
    void* buf = spng_get_png_buffer(c, &len, &err);
    if (r || err) std::fprintf(stderr, "libspng: %s\n", spng_strerror(r ? r : err));
    std::free(buf);
    spng_ctx_free(c);
    return len;
}

std::size_t libpng_encode(const Image& im) {
    png_image p{};
    p.version = PNG_IMAGE_VERSION;
    p.width = static_cast<png_uint_32>(im.width);
    p.height = static_cast<png_uint_32>(im.height);
    p.format = PNG_FORMAT_RGBA;
    png_alloc_size_t size = 0;
    png_image_write_to_memory(&p, nullptr, &size, 0, im.rgba.data(), 0, nullptr);
    std::vector<unsigned char> out(size);
    if (!png_image_write_to_memory(&p, out.data(), &size, 0, im.rgba.data(), 0, nullptr))
        std::fprintf(stderr, "libpng: %s\n", p.message);
    return size;
}

std::size_t spng_decode(const std::string& data) {
    spng_ctx* c = spng_ctx_new(0);
    spng_set_png_buffer(c, data.data(), data.size());
    std::size_t size = 0;
    spng_decoded_image_size(c, SPNG_FMT_RGBA8, &size);
    std::vector<unsigned char> px(size);
    spng_decode_image(c, px.data(), size, SPNG_FMT_RGBA8, SPNG_DECODE_TRNS);
    spng_ctx_free(c);
    return size;
}

std::size_t libpng_decode(const std::string& data) {
    png_image p{};
    p.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&p, data.data(), data.size())) return 0;
    p.format = PNG_FORMAT_RGBA;
    std::vector<unsigned char> px(PNG_IMAGE_SIZE(p));
    png_image_finish_read(&p, nullptr, px.data(), 0, nullptr);
    return px.size();
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: png_bench FILE.png [RUNS]\n");
        return 64;
    }
    int runs = argc > 2 ? std::atoi(argv[2]) : 5;
    std::ifstream f(argv[1], std::ios::binary);
    std::string data((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    Image im;
    GraphicsStatus st = png::decode(data, argv[1], 1'000'000'000, im);
    if (st.code) {
        std::fprintf(stderr, "%s\n", st.message.c_str());
        return st.code;
    }
    std::printf("%s: %dx%d, %s; CPU ms best and median of %d\n", argv[1], im.width, im.height, png::versions().c_str(), runs);
    std::printf("%-34s %9s %9s %12s\n", "encoder / decoder", "best ms", "median ms", "bytes");
    for (int level : {0, 1, 2, 3, 6, 9}) {
        std::string name = "splice (up + libdeflate) level " + std::to_string(level);
        row(name.c_str(), runs, [&] {
            std::string out;
            png::encode(im, 96, level, out);
            return out.size();
        });
    }
    for (int level : {1, 6}) {
        row(("libspng adaptive, zlib " + std::to_string(level)).c_str(), runs, [&] { return spng_encode(im, level, false); });
        row(("libspng up, zlib " + std::to_string(level)).c_str(), runs, [&] { return spng_encode(im, level, true); });
    }
    row("libpng simplified (zlib 6, adaptive)", runs, [&] { return libpng_encode(im); });
    std::string ours;
    png::encode(im, 96, 1, ours);
    for (const auto& [label, bytes] : {std::pair{"level-1 file", &ours}, std::pair{"input file", &data}}) {
        row((std::string("decode ") + label + ": splice (libpng)").c_str(), runs, [&] {
            Image o;
            png::decode(*bytes, "x", 1'000'000'000, o);
            return o.rgba.size();
        });
        row((std::string("decode ") + label + ": libspng").c_str(), runs, [&] { return spng_decode(*bytes); });
        row((std::string("decode ") + label + ": libpng simplified").c_str(), runs, [&] { return libpng_decode(*bytes); });
    }
    return 0;
}
