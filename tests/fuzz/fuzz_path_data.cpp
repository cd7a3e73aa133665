// libFuzzer target: SVG path data. Invariants: no crash; every coordinate
// handed to the sink is finite; the output is proportional to the input
// (at most 4 cubics per byte: an arc is split into at most four 90° pieces
// and needs several bytes), so no input makes the parser blow up.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include <splice/formats/path_data.hpp>

namespace {

struct Checker final : splice::formats::PathSink {
    std::size_t calls = 0;
    void check(splice::Vec2 p) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) std::abort();
        ++calls;
    }
    void move_to(splice::Vec2 p) override { check(p); }
    void line_to(splice::Vec2 p) override { check(p); }
    void cubic_to(splice::Vec2 a, splice::Vec2 b, splice::Vec2 p) override {
        check(a);
        check(b);
        check(p);
    }
    void close() override { ++calls; }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view d(reinterpret_cast<const char*>(data), size);
    Checker c;
    auto err = splice::formats::parse_path(d, c);
    if (c.calls > 12 * size + 12) std::abort();
    if (err && err->offset > size) std::abort();
    return 0;
}
