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
#include <splice/formats/figure.hpp>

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
    // (dx, dy) user units along the device's right and down directions,
    // `align` of its width to the left (0 starts at the point, 0.5 centred,
    // 1 ends there). Widths, dashes, markers and text sizes are in user
    // units at the pen scale (pen_scale below: the scale itself unless the
    // picture is stretched).
    Vec2 at;
    // `valign`: where the point is on the text's height (baseline; top of
    // the capitals, 0.76 em above it; their middle, 0.38 em; bottom of the
    // descenders, 0.24 em below). `angle`: degrees counter-clockwise on the
    // page, about the point moved by (dx, dy) (90: an upright y axis title).
    // `font`: a fontconfig name; empty, DejaVu Sans from its file.
    enum class VAlign { baseline, top, middle, bottom };
    double dx = 0, dy = 0, align = 0;
    VAlign valign = VAlign::baseline;
    double angle = 0;
    std::string text;
    double font_size = 10;  // user units
    std::string font;
    Color color;
};

// The figure's texts that wait for the canvas (add_axes lays them out), and
// the colours of everything that is not a curve (the theme).
struct SceneText {
    std::optional<std::string> title, xlabel, ylabel;
    std::optional<LegendCorner> legend;
    struct Entry {  // a named curve, as drawn
        std::string name;
        Paint stroke, fill;
        double stroke_width = 1;  // user units at the pen scale, as the curve's
        std::vector<double> dash;
    };
    std::vector<Entry> entries;
    std::vector<FigureNote> notes;
    std::optional<double> font_px;  // font-size, in px; unset: a 32nd of the canvas's smaller side (6-28 px)
    std::string font, font_where;   // figure.hpp's
    bool dark = false;
    Color axis{0.25, 0.25, 0.25, 1}, grid{0.85, 0.85, 0.85, 1}, text{0.25, 0.25, 0.25, 1};
    Color legend_fill{1, 1, 1, 0.8}, legend_edge{0.8, 0.8, 0.8, 1};
    // Whether the layout reserves room around the data (titles) or only places things (legend, notes).
    bool any() const { return title || xlabel || ylabel || (legend && !entries.empty()) || !notes.empty(); }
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
    SceneText texts;
};

// Which lecture elements to draw (render --show, parsed in cmd/render_options).
struct ShowList {
    bool points = false, polygon = false, joints = false, hull = false, tangents = false, comb = false,
         labels = false, axes = false, grid = false, legend = false;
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
    std::optional<double> stroke_width;
    std::optional<std::vector<double>> dash;
};

struct SceneOptions {
    std::optional<double> margin;
    bool y_up = false;
    StyleOptions style;  // command-line defaults; the file's directives win
    ShowList show;
    Figure figure;       // --title, --font, --palette, --theme…: defaults; the file's directives win
    // -b: with Theme::automatic, a background at least half opaque whose
    // relative luminance is below 0.4 makes the theme dark.
    std::optional<Color> background;
    double dpi = 96;     // font-size's pt, mm, cm, in to px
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

// --show axes,grid and the figure's texts, once the canvas is known:
// reserves room for the tick labels, the title (above) and the axis titles
// (below, left) inside the canvas (its px size stays), so the frame grows
// around scene.data and the canvas's scales change (x and y separately when
// it is stretched, else alike, the data centred), then adds the grid lines at
// the ticks (nice numbers: 1, 2 or 5 x 10^k), the left and bottom axes, the
// ticks and their upright labels in curve units, the titles, the legend
// (inside a corner of scene.data) and the free texts. Does nothing without
// axes, grid or texts.
void add_axes(Scene& scene, Canvas& canvas);
constexpr int kMaxSide = 32767;  // Cairo's image surface limit
// Throws a SettingError(65) "NAME: …", before anything is allocated, when a
// side exceeds kMaxSide or the pixel count max_pixels (size, max_pixels), or
// when the frame or the scale overflows (margin, size).
Canvas plan_canvas(double natural_width, double natural_height, const SizeOptions& options, const std::string& name);

}  // namespace splice::formats
