// Scene: what `splice render` draws, as plain data: the frame, the canvas
// size, and a list of filled/stroked paths and text labels in the input's
// own coordinates. Built here without any graphics library, drawn by
// render_scene (graphics.hpp), so the decisions (framing, sizes, limits,
// styles, the --show constructions) are testable without Cairo.
//
// Framing is frame_for()'s, exactly as `splice convert` writes its SVG, so a
// plain render and any SVG renderer on convert's output agree. Elements of
// --show that reach outside the curves (control points of a B-spline, the
// comb, osculating circles no larger than the picture) widen the bounds the
// frame is made from, so what is drawn stays in view. Osculating circles
// larger than four times the picture (nearly straight places) are not drawn;
// the comb's longest tooth is 15 % of the picture's larger side.
//
// Canvas size (rsvg-convert's rules, so SVG input and .pts input agree and
// a Makefile written for rsvg-convert works with `splice render`): the
// natural size is the frame's width x height at 1 unit = 1 px, or, for .pts
// input (default_side), that size scaled so its larger side is default_side
// px (what convert's SVG says in its width and height). Then:
//   --width alone or --height alone: scale uniformly to that width or height;
//   both: stretch to exactly W x H (x and y scale separately), or with
//     keep_aspect fit inside W x H keeping the ratio (rsvg-convert -a);
//   --zoom Z (or --x-zoom / --y-zoom): multiply the natural size; with
//     --width/--height too, those are a maximum: a side larger than its
//     maximum is clamped to it (with keep_aspect the picture is fitted
//     inside instead, keeping its ratio).
// Raster sizes round up (ceil), as rsvg-convert's do.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <splice/frame.hpp>
#include <splice/formats/color.hpp>
#include <splice/formats/document.hpp>
#include <splice/formats/length.hpp>

namespace splice::formats {

struct SceneItem {
    enum class Kind { path, text };
    Kind kind = Kind::path;
    // path
    std::vector<Subpath> subpaths;
    Paint stroke{true, {}}, fill{true, {}};
    double stroke_width = 1;
    std::vector<double> dash;  // empty: solid
    // A marker (a point's dot, a joint's square, a tick): its subpaths are
    // around (0, 0) and drawn at the device position of `at`, unstretched.
    bool marker = false;
    // text: drawn upright at the device position of `at`, moved by
    // (dx, dy) along the device's right and down directions, `align` of its
    // width to the left (0 starts at the point, 0.5 centred, 1 ends there).
    // Widths, dashes, markers and text sizes are in user units at the pen
    // scale (pen_scale below: the scale itself unless the picture is
    // stretched), or in px:
    // pen_px: stroke_width, a marker's subpaths, font_size, dx and dy are in
    // output px (length.hpp) instead; dash_px: the dash lengths are.
    // resolve_lengths() turns the others into px too once the canvas is known;
    // render_scene draws only resolved scenes.
    bool pen_px = false, dash_px = false;
    Vec2 at;
    double dx = 0, dy = 0, align = 0;
    std::string text;
    double font_size = 10;  // user units
    Color color;
};

struct Scene {
    Frame frame;  // the view box, in user units
    bool y_up = false;  // --y-up or the file's `y-up` directive
    // --show axes / grid: `data` is the curves' bounds with a margin per axis
    // (5 % of each side); add_axes() widens the frame around it for labels.
    bool axes = false, grid = false;
    Frame data;
    std::vector<SceneItem> items;
    bool has_text = false;
};

// Which lecture elements to draw (render --show, parsed in cmd/render_options).
struct ShowList {
    bool points = false, polygon = false, joints = false, hull = false, tangents = false, comb = false,
         labels = false, axes = false, grid = false;
    std::vector<double> casteljau, osculating;  // parameters u in [0, 1]
    // Whether any element drawn reads the curves' control-point records
    // (a render that shows none need not keep them: a third of its memory
    // on a long curve), or their segments after the curves are drawn.
    bool uses_control_points() const { return points || polygon || hull || labels || !casteljau.empty(); }
    bool uses_segments_after_curves() const {
        return joints || tangents || comb || !casteljau.empty() || !osculating.empty();
    }
};

struct StyleOptions {
    std::optional<Paint> stroke, fill;
    std::optional<Length> stroke_width;       // default: kDefaultPenPt on the output
    std::optional<std::vector<Length>> dash;  // all input or all output units
};

struct SceneOptions {
    std::optional<double> margin;
    // --y-up (true) or --y-up=false; unset: the file's `y-up`, else up when
    // axes or a grid are drawn, else down.
    std::optional<bool> y_up;
    // --frame: the drawn region (over the file's `frame`); the margin does not apply.
    std::optional<CurveStyle::Region> frame;
    StyleOptions style;  // command-line defaults; the file's directives win
    ShowList show;
};

Scene build_scene(const Document& doc, const SceneOptions& options);
// The same, moving the curves' segments into the scene where nothing drawn
// after them needs them (no copy of a million-segment curve); doc is left
// valid but its subpaths may be empty.
Scene build_scene(Document&& doc, const SceneOptions& options);

struct SizeOptions {
    std::optional<double> width, height;
    double zoom_x = 1, zoom_y = 1;       // --zoom sets both; 1: no zoom (as rsvg-convert)
    bool keep_aspect = false;            // rsvg-convert -a
    std::optional<double> default_side;  // .pts: the natural size's larger side in px
    long long max_pixels = 100'000'000;
    bool raster = true;  // png: pixel-count limit applies
};
// The picture's size in px (fractional, for vector pages and viewports) and
// its raster size (whole pixels).
struct Canvas {
    double width = 0, height = 0;
    int px_width = 0, px_height = 0;
    double scale = 1;    // px per user unit along x
    double scale_y = 1;  // along y: differs from scale only when stretched
    bool stretched() const { return scale != scale_y; }
};
// The scale of pens, markers and text in a stretched picture: the px per
// unit along the frame's larger side (= scale when x and y scale alike), so
// the default stroke stays 1 % of that side's length in px. Stroke widths are drawn round with it, never
// stretched: the stretch applies to the geometry, not to the pen.
inline double pen_scale(const Canvas& canvas, double frame_width, double frame_height) {
    if (!canvas.stretched()) return canvas.scale;
    return frame_width >= frame_height ? canvas.scale : canvas.scale_y;
}
// The default larger side, in px, of a .pts picture (render and convert).
constexpr double kDefaultSide = 512;

// The one framing of a .pts picture at its natural size, for convert's SVG
// and render alike: the frame's larger side `side` px, the other side in
// proportion rounded up to whole px, and the frame grown along that side
// (at its far end, keeping its origin, as rsvg-convert's rounding up adds
// the fraction there: SVG input and .pts input stay aligned) so that it maps
// onto exactly width x height px; its numbers are
// rounded to 7 significant digits of its larger side (a viewBox reads
// "-0.3", not "-0.30000000000000004"). Browsers draw a whole-pixel SVG as
// splice's PNG, with no fraction of a pixel left over. A frame that is not
// finite is returned as it is (plan_canvas refuses it).
struct NaturalView {
    Frame frame;
    double width = 0, height = 0;  // whole px
    double scale = 1;              // px per input unit
};
NaturalView natural_view(const Frame& frame, double side = kDefaultSide);

// --show axes,grid, once the canvas is known: reserves room for the tick
// labels inside the canvas (its px size stays), so the frame grows around
// scene.data and the canvas's scales change (x and y separately when it is
// stretched, else alike, the data centred), then adds the grid lines at the
// ticks (nice numbers: 1, 2 or 5 x 10^k), the left and bottom axes, the
// ticks and their upright labels in curve units. Does nothing without
// axes or grid.
void add_axes(Scene& scene, Canvas& canvas);
// Every size of the scene's items in output px (pen_px and dash_px all
// true): input-unit sizes times the canvas's pen scale. Call once, after
// add_axes, before drawing: render_scene strokes in px, so a pen is the
// same on the page whatever the coordinates (Cairo's stroker sees the same
// numbers for a figure and the figure scaled by 1000).
void resolve_lengths(Scene& scene, const Canvas& canvas);
constexpr int kMaxSide = 32767;  // Cairo's image surface limit
// Throws a SettingError(65) "NAME: …", before anything is allocated, when a
// side exceeds kMaxSide or the pixel count max_pixels (size, max_pixels), or
// when the frame or the scale overflows (margin, size).
Canvas plan_canvas(double natural_width, double natural_height, const SizeOptions& options, const std::string& name);

}  // namespace splice::formats
