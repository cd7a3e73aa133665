// Writers for converted curves: SVG document, bare path data, Bézier text, JSON.
//
// Each writer is a CurveHandler writing into an Output as segments arrive,
// so streaming inputs stream out. Formats:
//   svg     SVG 1.1 document, viewBox = frame_for(tight bounds), one <path>
//           per curve (id = curve name), black stroke, no fill, closed curves
//           end in Z. The header is patched in at the end (bounds are known
//           only then), so an SVG on stdout is held whole.
//   path    the `d` data alone, one line per curve: M x y C … [Z]
//   bezier  one cubic per line "x0 y0 x1 y1 x2 y2 x3 y3", a blank line
//           between curves (lines are written as cubics with controls at
//           1/3 and 2/3)
//   json    {"curves":[{"name","basis","closed","segments":[[x0,y0,…,y3],…],
//            "tolerance","max_error"}]}; the last two only for curves that were
//            approximated (an Accuracy was reported): exact curves have no error
// and, for fitted curves (write_fitted_pts below), a .pts file.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <splice/choices.hpp>
#include <splice/fit_points.hpp>
#include <splice/formats/min_path.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/path_data.hpp>
#include <splice/formats/pts_reader.hpp>
#include <splice/frame.hpp>

namespace splice::formats {

enum class OutputFormat { svg, path, bezier, json };
inline constexpr Choice<OutputFormat> kOutputFormats[] = {
    {"svg", OutputFormat::svg}, {"path", OutputFormat::path}, {"bezier", OutputFormat::bezier}, {"json", OutputFormat::json}};

struct WriterOptions {
    int precision = 0;               // 0: shortest round trip
    std::optional<double> margin;    // svg frame margin (default: frame_for's)
    std::optional<bool> y_up;        // svg: --y-up (over the file's `y-up`)
    std::optional<CurveStyle::Region> frame;  // svg: --frame (over the file's `frame`; no margin)
    double max_error = 0;            // svg, path: > 0 writes each path through MinPathOut (min_path.hpp)
    bool measure_max_error = false;  // also measure each path's Hausdorff distance (convert -v)
    std::optional<Length> max_error_length;  // svg: the tolerance as an output length, at the picture's scale
};

// Closes the document; call once after the last curve, before Output::commit.
class CurveWriter : public CurveHandler {
public:
    virtual void finish() = 0;
    // With WriterOptions::max_error: the worst measured distance of the paths written.
    virtual const MinifyReport* minify_report() const { return nullptr; }
};

// Path data as it arrives, one command per call: "M x y L x y C x y x y x y Z",
// commands separated by one space, numbers through format_number. The `d` of
// the svg and path writers and of the SVG rewrite (convert_svg).
class PathDataOut final : public PathSink {
public:
    PathDataOut(Output& out, int precision) : out_(out), precision_(precision) {}
    void move_to(Vec2 p) override { command('M', p); }
    void line_to(Vec2 p) override { command('L', p); }
    void cubic_to(Vec2 c1, Vec2 c2, Vec2 p) override;
    void close() override;
    // The next command starts a new `d`: no separator before it.
    void restart() { any_ = false; }
    void number(double v);
    void pair(Vec2 p, char separator = ' ');
    Output& out() { return out_; }

private:
    void command(char letter, Vec2 p);
    void separate();

    Output& out_;
    int precision_;
    bool any_ = false;
};

// The JSON of convert, fit and offset (--to json): {"schema", "curves": [{name,
// basis, closed, segments: [[x0,y0,…,x3,y3]…], tolerance?, max_error?}]}.
inline constexpr std::string_view kCurvesSchema = "splice.curves/1";

// The opening of splice's SVG documents, up to and with the <g> that holds
// the drawing: width and height with the larger side kDefaultSide px (what
// `render` draws by default), the viewBox in curve units (`frame`), the pen,
// and for a `y-up` figure the flip about the frame's middle (as `render
// --y-up` draws it). Shared by convert's writer and flatten's polylines, so
// both frame a figure alike.
// The frame is grown and rounded by natural_view (scene.hpp), as render
// frames it; the pen is the default one, kDefaultPenPt on the output. With a
// `size W H` (width, height), those are the document's size as written
// (8cm, 3in, 400 = px) and the drawing is stretched into it, as render -w -h.
std::string svg_document_open(const Frame& frame, bool y_up);
struct SvgOpening {
    std::string text;
    double pen_scale = 1;  // output px per input unit, for output-unit pens
};
SvgOpening svg_document_open(const Frame& frame, bool y_up, const std::optional<Length>& width,
                             const std::optional<Length>& height);
// What svg_document_open writes, in parts: the viewBox, width and height as
// written, whether the drawing is stretched (preserveAspectRatio="none"),
// and output px per input unit.
struct SvgFrame {
    Frame view;
    std::string width, height;
    bool stretched = false;
    double pen_scale = 1;
};
SvgFrame svg_frame(const Frame& frame, const std::optional<Length>& width, const std::optional<Length>& height);

std::unique_ptr<CurveWriter> make_writer(OutputFormat format, Output& out, const WriterOptions& options);

// Whether the format can be flushed before the end (all but svg).
bool is_streamable(OutputFormat format);
// Parses "svg", "path", "bezier", "json" (nullopt otherwise).
std::optional<OutputFormat> parse_format(std::string_view name);
// From an output file name's extension: .svg .json .bezier/.txt .path/.d; nullopt otherwise.
std::optional<OutputFormat> format_for_path(std::string_view path);

// A curve fitted in pieces (fit: one per subpath).
struct FittedCurve {
    std::string name;
    std::vector<FitData> parts;
};

// Fitted curves as a .pts file that convert reads back as the same curves:
// `comment` as the first line (after "# "), then per piece `curve NAME`
// (NAME-K, K counting the pieces of the file, when a curve has several) and
// either, with `as_bspline` (a C2 fit), `basis bspline`, `closed` or `knots
// …`, and the de Boor points, or `basis bezier-spline`, `closed` for a closed
// chain of several cubics, and the cubics' points (each joint once).
// Numbers through number_string with `precision` (0: shortest round trip).
void write_fitted_pts(Output& out, const std::vector<FittedCurve>& curves, std::string_view comment, int precision,
                      bool as_bspline);

}  // namespace splice::formats
