// Path-data parser throughput: every d="…" of an SVG file through
// parse_path into a sink that only counts, best of N runs.
//   splice_bench_path FILE.svg [runs]
// Prints bytes of path data, segments, seconds and MB/s (10^6 bytes/s).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <splice/formats/path_data.hpp>

namespace {

struct Count final : splice::formats::PathSink {
    long long n = 0;
    double sum = 0;
    void move_to(splice::Vec2 p) override { sum += p.x; }
    void line_to(splice::Vec2 p) override { ++n; sum += p.x; }
    void cubic_to(splice::Vec2, splice::Vec2, splice::Vec2 p) override { ++n; sum += p.x; }
    void close() override {}
};

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: splice_bench_path FILE.svg [runs]\n");
        return 64;
    }
    int runs = argc > 2 ? std::atoi(argv[2]) : 5;
    std::ifstream f(argv[1], std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    std::string text = ss.str();
    std::vector<std::string_view> ds;
    std::size_t bytes = 0;
    for (std::size_t at = 0; (at = text.find(" d=\"", at)) != std::string::npos;) {
        std::size_t b = at + 4, e = text.find('"', b);
        ds.emplace_back(text.data() + b, e - b);
        bytes += e - b;
        at = e;
    }
    double best = 1e30;
    long long segs = 0;
    for (int r = 0; r < runs; ++r) {
        Count c;
        auto t0 = std::chrono::steady_clock::now();
        for (auto d : ds) {
            if (auto err = splice::formats::parse_path(d, c)) {
                std::fprintf(stderr, "error at %zu: %s\n", err->offset, err->message.c_str());
                return 65;
            }
        }
        double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (s < best) best = s;
        segs = c.n;
        if (c.sum == 12345.678) std::puts("");  // keep the work observable
    }
    std::printf("%s: %zu bytes of path data, %lld segments, %.4f s, %.0f MB/s, %.1f ns/segment\n", argv[1], bytes,
                segs, best, bytes / best / 1e6, best * 1e9 / static_cast<double>(segs));
    return 0;
}
