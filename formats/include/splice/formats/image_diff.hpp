// Image comparison on in-memory RGBA buffers: what `splice compare` and
// `splice golden` decide with. Pure: takes buffers, never paths.
//
// A pixel is *equal* when its largest channel difference (straight RGBA,
// 0–255) is at most `channel_tolerance`, or when its perceptual distance is
// at most `threshold`. The perceptual distance is pixelmatch's: both pixels
// are blended over white by their alpha, converted to YIQ, and
//   Δ = 0.5053·ΔY² + 0.299·ΔI² + 0.1957·ΔQ²
// is compared with 35215·threshold² (35215 is Δ between black and white, so
// threshold is a 0..1 fraction of the largest possible distance). With both
// tolerances 0 (the default), any difference counts. Two fully transparent
// pixels are equal whatever their color channels hold.
//
// `ignore_antialiasing` does not count a differing pixel that looks like an
// anti-aliased edge in either image (pixelmatch's test, after Vysniauskas
// 2009: its 3×3 neighbourhood has both a darker and a brighter neighbour,
// and that neighbour sits in a flat area of both images).
//
// Figures: `different` counted pixels, `ratio` = different / all pixels,
// `max_channel_diff` over compared pixels, RMSE over all channels of the
// compared pixels (0–255 scale), PSNR = 20·log10(255/RMSE) (infinite when
// equal). Pixels inside an ignored rectangle are not compared.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <splice/choices.hpp>

namespace splice::formats {

// Straight (not premultiplied) 8-bit RGBA, rows top to bottom, no padding.
struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4
};

// Sizes im.rgba to `bytes` (≥ its width × height × 4: a decoder may ask for
// room to work in place), every byte `fill`; large buffers in huge pages
// where the kernel offers them.
void allocate_pixels(Image& im, std::size_t bytes, std::uint8_t fill);

struct IgnoreRect {
    long long x = 0, y = 0, width = 0, height = 0;
};

struct DiffOptions {
    int channel_tolerance = 0;  // 0..255
    double threshold = 0;       // 0..1
    bool ignore_antialiasing = false;
    std::vector<IgnoreRect> ignore;
};

struct DiffResult {
    bool same_size = true;
    long long different = 0;       // pixels counted as different
    long long antialiased = 0;     // differing pixels not counted (ignore_antialiasing)
    long long compared = 0;        // pixels compared (not ignored)
    double ratio = 0;              // different / (width * height)
    int max_channel_diff = 0;
    double rmse = 0;
    double psnr = 0;               // +inf when rmse == 0
};

// How the diff picture is laid out. overlay (the default, as pixelmatch and
// odiff draw it): the inputs' size, a faded grey copy of expected with the
// counted pixels in red, ignored anti-aliased pixels in yellow and ignored
// rectangles in blue. panels: expected | that overlay | actual, side by side
// with 4 px white gutters. Different sizes: the larger canvas, all red.
enum class DiffLayout { overlay, panels };
inline constexpr Choice<DiffLayout> kDiffLayouts[] = {{"overlay", DiffLayout::overlay}, {"panels", DiffLayout::panels}};
std::optional<DiffLayout> parse_diff_layout(std::string_view name);

// Compares two images. Different sizes: same_size = false, every pixel of
// the larger canvas counts as different. With `diff` non-null, also draws
// the diff picture in `layout`.
DiffResult diff_images(const Image& actual, const Image& expected, const DiffOptions& options, Image* diff = nullptr,
                       DiffLayout layout = DiffLayout::overlay);

// diff_images drawing the diff picture over actual's own pixels (the same
// figures, the same picture): with the overlay layout, images of one size and
// no ignore_antialiasing (which reads neighbours) it needs no third buffer
// (64 MiB at 4096²); otherwise it draws apart and moves the picture in.
// Afterwards `actual` is the diff picture, its size too.
DiffResult diff_images_over(Image& actual, const Image& expected, const DiffOptions& options,
                            DiffLayout layout = DiffLayout::overlay);

// Pass/fail limits: pass when every set limit holds; with none set, 0 pixels.
struct DiffLimits {
    long long max_diff_pixels = -1;  // -1: not set
    double max_diff_ratio = -1;      // -1: not set
};
bool within_limits(const DiffResult& r, const DiffLimits& limits);

// Same size and no compared pixel differs in any channel (whatever the
// tolerances: a pass under --threshold is not identical).
bool identical(const DiffResult& r);

// The JSON schema of describe_json (docs/json.md): version 2
// renamed 1's "equal" to "pass" and added "identical", "compared_pixels"
// and "limits".
inline constexpr std::string_view kCompareSchema = "splice.compare/2";

// "equal: 0 pixels differ (0%), max channel diff 0, RMSE 0, PSNR unbounded (identical pixels)";
// "equal within the limits: …" when it passes with counted pixels; "different: …" when it fails.
// With `limits`, a failure says which limit it exceeded ("…, more than the 10
// allowed (max-diff-pixels)").
std::string describe(const DiffResult& r, bool pass, const Image& actual, const Image& expected,
                     const DiffLimits& limits = {});
// The same figures and the limits used, as one JSON object (no newline):
// {"schema", "pass", "identical", "same_size", "actual_size", "expected_size",
//  "different_pixels", "ratio", "antialiased_ignored", "compared_pixels",
//  "max_channel_diff", "rmse", "psnr" (null when identical),
//  "limits": {"threshold", "channel_tolerance", "max_diff_pixels" (null: not set),
//             "max_diff_ratio" (null), "ignore_antialiasing", "ignore": [[x, y, w, h], …]}}
std::string describe_json(const DiffResult& r, bool pass, const Image& actual, const Image& expected,
                          const DiffOptions& options, const DiffLimits& limits);

}  // namespace splice::formats
