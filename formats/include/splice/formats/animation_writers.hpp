// Animation curves θ(t) for the web (convert --to css|smil|waapi).
//
// Each curve is a function of time (x = t in seconds, θ = y; the caller has
// checked it with check_function_of_x). The animation starts at the curve's
// first t (its delay, or SMIL's begin) and lasts until its last; `duration`
// stretches the time axis to that many seconds, delay included.
//   css    @keyframes NAME from θ(t0) to θ(t1) and a .NAME rule: one cubic is
//          the timing function cubic-bezier() when its time controls lie in
//          [0, 1] (exact); otherwise linear() with the fewest stops the greedy
//          walk finds within `tolerance` (θ units), measured.
//   smil   <animateTransform type="rotate"> (property rotate) or <animate
//          attributeName=PROPERTY>, calcMode="spline": values, keyTimes and
//          one keySplines entry per piece (exact: split, never refit).
//   waapi  {"schema":"splice.waapi/1","animations":[{"name","keyframes":
//          [{"offset", PROPERTY (camelCase), "easing"}…],"options":{"duration"
//          (ms),"delay" (ms),"fill":"both"}}]}: element.animate(a.keyframes,
//          a.options). Exact (per-keyframe cubic-bezier()).
// Numbers are the shortest that read back to the same double.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <splice/choices.hpp>
#include <splice/cubic_bezier.hpp>
#include <splice/formats/output.hpp>

namespace splice::formats {

enum class AnimationFormat { css, smil, waapi };
inline constexpr Choice<AnimationFormat> kAnimationFormats[] = {
    {"css", AnimationFormat::css}, {"smil", AnimationFormat::smil}, {"waapi", AnimationFormat::waapi}};

struct AnimationOptions {
    std::string property = "rotate";  // a CSS property (css, waapi) or SVG attribute (smil)
    std::string unit = "deg";         // appended to each value ("" for none)
    std::optional<double> duration;   // seconds; default: the curve's own span of t
    double tolerance = 0;             // linear(): the largest |θ − line| allowed (θ units); 0: 1e-3 of θ's range
    std::string source;               // the input's name, for the comment
};

struct AnimatedCurve {
    std::string name;  // "" → theta (theta-K for the K-th curve of several)
    std::vector<CubicBezier> chain;
};

// What was written for one curve (for -v).
struct AnimationReport {
    std::string name;
    std::string easing;  // "cubic-bezier", "linear", "keySplines", "keyframes"
    std::size_t pieces = 0;
    bool exact = true;
    double tolerance = 0, max_error = 0, at_t = 0;  // linear(): measured after rounding for output
};

// Throws Error(kExitData) naming the curve when a piece cannot be written.
std::vector<AnimationReport> write_animation(Output& out, AnimationFormat format, std::span<const AnimatedCurve> curves,
                                             const AnimationOptions& options);

}  // namespace splice::formats
