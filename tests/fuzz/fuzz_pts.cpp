// libFuzzer target: the .pts reader and every basis converter behind it.
// Invariants checked on every input: the reader either succeeds or throws
// formats::Error with a one-line message and a data/usage status; every
// emitted coordinate is finite; joints are shared exactly.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <splice/formats/errors.hpp>
#include <splice/formats/input.hpp>
#include <splice/formats/pts_reader.hpp>

namespace {

class Checker final : public splice::formats::CurveHandler {
public:
    void begin_curve(const splice::formats::CurveInfo&) override { have_last_ = false; }
    void segment(const splice::CubicBezier& c) override {
        for (splice::Vec2 p : {c.p0, c.p1, c.p2, c.p3})
            if (!std::isfinite(p.x) || !std::isfinite(p.y)) std::abort();
        if (have_last_ && !(c.p0 == last_)) std::abort();
        last_ = c.p3;
        have_last_ = true;
    }
    void line(splice::Vec2 a, splice::Vec2 b) override { segment(splice::CubicBezier::line(a, b)); }
    void end_curve() override {}

private:
    splice::Vec2 last_{};
    bool have_last_ = false;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        splice::formats::LineReader in("fuzz.pts", text);
        Checker c;
        splice::formats::PtsOptions no_files;
        no_files.includes = false;  // a fuzz target never touches the file system
        splice::formats::read_pts(in, {}, c, no_files);
    } catch (const splice::formats::Error& e) {
        std::string m = e.what();
        if (m.empty() || m.find('\n') != std::string::npos) std::abort();
        if (e.exit_code() != splice::formats::kExitData && e.exit_code() != splice::formats::kExitUsage) std::abort();
    }
    return 0;
}
