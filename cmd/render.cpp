// splice render: control points (drawn with Cairo), SVG (librsvg) or PDF
// (poppler) → png | pdf | ps | eps | svg; control points also → tikz (tikz.hpp).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <splice/basis.hpp>
#include <splice/formats/document.hpp>
#include <splice/formats/errors.hpp>
#include <splice/formats/files.hpp>
#include <splice/formats/graphics.hpp>
#include <splice/formats/input.hpp>
#include <splice/formats/number.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/scene.hpp>
#include <splice/formats/svg_reader.hpp>
#include <splice/formats/svg_images.hpp>
#include <splice/formats/tikz.hpp>

#include "batch.hpp"
#include "commands.hpp"
#include "output_options.hpp"
#include "curve_options.hpp"
#include "output_names.hpp"
#include "render_options.hpp"
#include "validators.hpp"

namespace splice::cmd {
namespace {

using namespace splice::formats;

struct RenderOptions {
    std::string input = "-";
    std::string output = "-";
    std::string to;
    std::optional<std::string> width, height, stroke_width;  // lengths (parse_length)
    std::optional<double> zoom, zoom_x, zoom_y, margin;
    std::optional<double> dpi, dpi_x, dpi_y;
    bool keep_aspect = false, unlimited = false, strict = false;
    std::string export_id, stylesheet, stylesheet_text;  // rsvg-convert -i, -s (the file, its CSS)
    std::string page_width, page_height, left, top;     // rsvg-convert's page, lengths
    std::string background, stroke, fill, dash;
    std::optional<bool> y_up;  // set only when --y-up is given (true, or --y-up=false)
    std::vector<double> frame;  // --frame X0,Y0,X1,Y1
    bool tikz_document = false;
    std::vector<std::string> show;
    std::optional<std::string> title, xlabel, ylabel, font, font_size, palette, theme;
    std::optional<std::string> marker_size, label_size;  // lengths, as font_size
    long long max_pixels = 100'000'000;
    int png_compression = kDefaultPngCompression;
    std::size_t max_input_size = LineReader::kDefaultMaxInput;
    CurveOptions curve;
    std::vector<std::string> inputs{"-"};  // the positional inputs; `input` is the one being rendered
    BatchOptions batch;
    PtsOptions pts;  // per input: where its includes are recorded
    Output* held = nullptr;  // set: the rendered file goes here, not to `output` (a page of a joined PDF)
};

Paint paint_option(const std::string& text, const char* option) {
    auto p = parse_paint(text);
    if (!p)
        throw Error(kExitUsage, std::string(option) + ": expected a color (#rgb, #rrggbb, #rrggbbaa, rgb(), hsl(), a CSS "
                                                      "name) or none, found " + quote(text));
    return *p;
}

long long source_date_epoch() {
    const char* s = std::getenv("SOURCE_DATE_EPOCH");
    if (!s || !*s) return -1;
    char* end = nullptr;
    long long v = std::strtoll(s, &end, 10);
    if (*end != '\0' || v < 0) throw Error(kExitUsage, "SOURCE_DATE_EPOCH: expected seconds since 1970, found " + quote(s));
    return v;
}

// The option checks that are the same for every input.
void check_options(const RenderOptions& o) {
    if (o.zoom && (o.zoom_x || o.zoom_y))
        throw Error(kExitUsage, "--zoom cannot be used with --x-zoom or --y-zoom (as in rsvg-convert)");
    if (o.page_width.empty() != o.page_height.empty())
        throw Error(kExitUsage, "--page-width and --page-height go together (as in rsvg-convert): give both");
    if (o.page_width.empty() && (!o.left.empty() || !o.top.empty()))
        std::fprintf(stderr, "splice: warning: --left and --top place the picture on a page: without --page-width "
                             "and --page-height they do nothing (as in rsvg-convert)\n");
}

// The first of rsvg-convert's SVG options given, with its verb, or nullptr.
const char* svg_only_option(const RenderOptions& o) {
    if (!o.export_id.empty()) return "--export-id applies";
    if (!o.stylesheet.empty()) return "--stylesheet applies";
    if (!o.page_width.empty()) return "--page-width and --page-height apply";
    return nullptr;
}

// rsvg-convert's page (--page-width …) in px at the target's dpi.
void place_on_page(const RenderOptions& o, RenderTarget& t) {
    if (o.page_width.empty()) return;
    t.page.width = css_length_px(o.page_width, t.dpi, "--page-width");
    t.page.height = css_length_px(o.page_height, t.y_dpi(), "--page-height");
    if (!o.left.empty()) t.page.left = css_length_px(o.left, t.dpi, "--left");
    if (!o.top.empty()) t.page.top = css_length_px(o.top, t.y_dpi(), "--top");
    if (!(t.page.width > 0 && t.page.height > 0))
        throw Error(kExitUsage, "--page-width and --page-height: expected positive lengths, found " +
                                    quote(o.page_width) + " and " + quote(o.page_height));
    // As rsvg-convert, and as plan_canvas for the picture: Cairo draws at most 32767 px a side.
    double w = std::ceil(t.page.width), h = std::ceil(t.page.height);
    bool raster = t.format == RenderFormat::png;
    if (w > 32767 || h > 32767 || (raster && w * h > static_cast<double>(o.max_pixels)))
        throw Error(kExitUsage, "--page-width/--page-height: a page of " + number_string(w) + " x " + number_string(h) +
                                    " px is larger than " +
                                    (w > 32767 || h > 32767 ? std::string("32767 px a side (Cairo's limit)")
                                                            : "--max-pixels " + std::to_string(o.max_pixels)));
}

// The target's format (--to, else the output's extension, else png), dpi,
// background and PNG settings.
RenderTarget target_of(const RenderOptions& o, const std::string& output) {
    RenderTarget t;
    t.format = *parse_choice(kRenderFormats, choose_output_format(kRenderOutputs, o.to, output, "png"));
    t.dpi = o.dpi_x.value_or(o.dpi.value_or(96));
    t.dpi_y = o.dpi_y.value_or(o.dpi.value_or(96));
    t.unlimited = o.unlimited;
    t.png_compression = o.png_compression;
    t.source_date_epoch = source_date_epoch();
    if (!o.background.empty()) {
        Paint p = paint_option(o.background, "--background");
        t.background = p.none ? Color{0, 0, 0, 0} : p.color;
    }
    return t;
}

// A -w/-h length in px, as rsvg-convert 2.54: a unit converts at the
// resolution along its axis (--dpi-x, --dpi-y; default 96), a bare number is px.
double size_px(const Length& l, double dpi) { return l.on_output() ? l.px(dpi) : l.value; }

SizeOptions size_of(const RenderOptions& o, const RenderTarget& t) {
    SizeOptions size;
    if (o.width) size.width = size_px(*parse_length(*o.width, LengthUnit::px), t.dpi);
    if (o.height) size.height = size_px(*parse_length(*o.height, LengthUnit::px), t.dpi_y);
    size.zoom_x = o.zoom ? *o.zoom : o.zoom_x.value_or(1);
    size.zoom_y = o.zoom ? *o.zoom : o.zoom_y.value_or(1);
    size.keep_aspect = o.keep_aspect;
    size.max_pixels = o.max_pixels;
    size.raster = t.format == RenderFormat::png;
    return size;
}

// The drawn file into the held result, or into `output` (opened before
// drawing: it refuses to overwrite the input before any work).
void deliver(const RenderOptions& o, const std::string& output, const std::function<std::string()>& draw) {
    if (o.held) {
        o.held->write(draw());
        return;
    }
    Output out(output, false, o.input);
    out.write(draw());
    out.commit();
}

// Control points, converted and drawn with Cairo (PNG input is refused by the reader).
void render_curves(const RenderOptions& o, LineReader& in, InputKind kind, RenderTarget& t, SizeOptions& size,
                   const std::string& output, std::size_t max_input) {
    std::string name = display_name(o.input);
    const char* only_svg = svg_only_option(o);
    if (only_svg) throw Error(kExitUsage, std::string(only_svg) + " to SVG input, not to control points (" + name + ")");
    SceneOptions so;
    so.margin = o.margin;
    so.y_up = o.y_up;
    if (!o.stroke.empty()) so.style.stroke = paint_option(o.stroke, "--stroke");
    if (!o.fill.empty()) so.style.fill = paint_option(o.fill, "--fill");
    if (o.stroke_width) so.style.stroke_width = parse_length(*o.stroke_width);
    if (!o.dash.empty()) so.style.dash = parse_dash_lengths(o.dash, "--dash");
    if (!o.frame.empty()) so.frame = frame_option(o.frame);
    std::string show;
    for (const auto& s : o.show) show += s + ",";
    so.show = parse_show(show);
    so.figure.title = o.title;
    so.figure.xlabel = o.xlabel;
    so.figure.ylabel = o.ylabel;
    so.figure.font = o.font;
    for (auto [text, length, option] : {std::tuple{&o.font_size, &so.figure.font_size, "--font-size"},
                                        std::tuple{&o.marker_size, &so.figure.marker_size, "--marker-size"},
                                        std::tuple{&o.label_size, &so.figure.label_size, "--label-size"}}) {
        if (!*text) continue;
        *length = parse_font_size(**text);
        if (!*length)
            throw Error(kExitUsage, std::string(option) + ": expected a positive size up to 10000 with a unit px, pt, mm, cm "
                                                          "or in (10pt), found " + quote(**text));
    }
    if (o.palette) so.figure.palette = parse_choice(kPaletteChoices, *o.palette, true);
    if (o.theme) so.figure.theme = parse_choice(kThemeChoices, *o.theme, true);
    if (t.background.a > 0 || !o.background.empty()) so.background = t.background;
    so.dpi = t.dpi;
    Document doc = read_document(in, kind, o.curve.overrides(), max_input, o.curve.reader_options(o.pts), so.show.uses_control_points());
    std::optional<Length> file_width, file_height;  // the file's `size W H`, which -w and -h override
    for (const auto& c : doc.curves)
        if (c.info.style.width) file_width = c.info.style.width, file_height = c.info.style.height;
    Scene scene = build_scene(std::move(doc), so);
    // Framed as convert's SVG: whole px at the natural size, the frame grown to match.
    // (A plot or a figure with text is laid out by add_axes, from the data frame.)
    if (!scene.axes && !scene.grid && !scene.texts.any()) scene.frame = natural_view(scene.frame).frame;
    size.default_side = kDefaultSide;  // the width and height convert's SVG says
    if (file_width && !o.width && !o.height) {
        size.width = size_px(*file_width, t.dpi);
        size.height = size_px(*file_height, t.dpi_y);
    }
    // A plot with no size asked for: 512 x 384, x and y scaled separately.
    if ((so.show.axes || so.show.grid) && !size.width && !size.height && size.zoom_x == 1 && size.zoom_y == 1) {
        size.width = kDefaultSide;
        size.height = 0.75 * kDefaultSide;
    }
    t.canvas = plan_canvas(scene.frame.width, scene.frame.height, size, name);
    add_axes(scene, t.canvas);
    resolve_lengths(scene, t.canvas);
    check_drawable(t, scene.frame, name);
    if (t.format == RenderFormat::tikz)  // the same scene, written as TeX
        return deliver(o, output, [&] { return write_tikz(scene, t, TikzOptions{o.tikz_document, name}); });
    deliver(o, output, [&] { return render_scene(scene, t); });
}

// An SVG (librsvg) or PDF (poppler, first page); the options for control
// points are refused.
void render_document(const RenderOptions& o, LineReader& in, InputKind kind, RenderTarget& t, const SizeOptions& size,
                     const std::string& output, std::size_t max_input) {
    std::string name = display_name(o.input);
    const char* only_pts = nullptr;
    if (!o.show.empty()) only_pts = "--show";
    else if (o.y_up) only_pts = "--y-up";
    else if (o.margin) only_pts = "--margin";
    else if (!o.frame.empty()) only_pts = "--frame";
    else if (!o.stroke.empty() || !o.fill.empty() || !o.dash.empty() || o.stroke_width) only_pts = "style options";
    else if (o.title || o.xlabel || o.ylabel || o.font || o.font_size || o.palette || o.theme) only_pts = "text and theme options";
    else if (o.marker_size || o.label_size) only_pts = "--marker-size and --label-size";
    else if (o.curve.any()) only_pts = "basis options";
    if (t.format == RenderFormat::tikz)
        throw Error(kExitUsage, name + ": TikZ is written from control points (.pts or Bézier text); " +
                                    (kind == InputKind::svg ? "SVG" : "PDF") +
                                    " input is drawn by " + (kind == InputKind::svg ? "librsvg" : "poppler") +
                                    " into png, pdf, ps, eps or svg only");
    if (kind != InputKind::svg && !only_pts) {
        if (const char* only_svg = svg_only_option(o))
            throw Error(kExitUsage, std::string(only_svg) + " to SVG input, not to PDF (" + name + ")");
    }
    if (only_pts)
        throw Error(kExitUsage, std::string(only_pts) + " apply to control-point input, not to " +
                                    (kind == InputKind::svg ? "SVG" : "PDF") + " (" + name + ")");
    std::string data;
    if (kind == InputKind::svg) {
        // Read as convert reads it first: its words for XML errors, its warnings.
        SvgOptions so;
        so.max_input_size = max_input;
        so.strict = o.strict;
        data = check_svg(in, so);
        // Linked images under the include policy, inlined for librsvg (which gets no base to read from).
        SvgImageOptions io;
        io.include_path = o.curve.include_path;
        io.strict = o.strict;
        io.dependencies = o.pts.dependencies;  // the depfile lists them as it lists includes
        data = inline_svg_images(std::move(data), o.input, io);
    } else {
        data = in.read_all(max_input);
    }
    t.export_id = o.export_id;
    t.stylesheet = o.stylesheet_text;
    place_on_page(o, t);
    VectorSize natural = kind == InputKind::svg ? svg_size(data, name, t) : pdf_size(data, name, t.dpi);
    t.canvas = plan_canvas(natural.width, natural.height, size, name);
    check_drawable(t, Frame{0, 0, natural.width, natural.height}, name);
    deliver(o, output, [&] { return kind == InputKind::svg ? render_svg(data, name, t) : render_pdf(data, name, t); });
}

// Renders o.input into `output` ("-": stdout), or into o.held.
void render_file(const RenderOptions& o, const std::string& output) {
    RenderTarget t = target_of(o, output);
    if (o.tikz_document && t.format != RenderFormat::tikz)
        throw Error(kExitUsage, "--tikz-document applies to TikZ output (-f tikz, or an output named .tex or .pgf), not to " +
                                    std::string(choice_name(kRenderFormats, t.format)));
    SizeOptions size = size_of(o, t);
    std::size_t max_input = o.unlimited ? std::numeric_limits<std::size_t>::max() : o.max_input_size;
    LineReader in(o.input);
    InputKind kind = sniff_input(o.input, in);
    if (kind != InputKind::svg && kind != InputKind::pdf) render_curves(o, in, kind, t, size, output, max_input);
    else render_document(o, in, kind, t, size, output, max_input);
}

// Each input into its output (-o DIR/: DIR/NAME.png, or NAME.FORMAT with
// --to), or several into one PDF, a page each in input order, written only
// when every page could be made (a missing page would mislead).
int run_renders(const RenderOptions& o) {
    check_options(o);  // once, before any folder is made or input read
    RenderOptions with_css = o;
    if (!o.stylesheet.empty()) with_css.stylesheet_text = read_binary(o.stylesheet, 16u << 20);
    // A terminal is no place for PNG or PDF bytes (as compare --diff -).
    if (o.output == "-" && ::isatty(STDOUT_FILENO)) {
        std::string format = choose_output_format(kRenderOutputs, o.to, "-", "png");
        if (format == "png" || format == "pdf")
            throw Error(kExitUsage, "standard output is a terminal: name a file with -o (-o picture." + format +
                                        ") or pipe the " + (format == "png" ? "PNG" : "PDF") + " to a program");
    }
    BatchPlan plan;
    plan.folder_extension = o.to.empty() ? "png" : o.to == "tikz" ? "tex" : o.to;
    plan.several = [&]() -> Joiner {
        if (o.output != "-" && choose_output_format(kRenderOutputs, o.to, o.output, "png") == "pdf")
            return [](const std::vector<std::string>& pages) { return join_pdf(pages, source_date_epoch()); };
        throw Error(kExitUsage, "several inputs need -o DIR/ (one output each) or -o FILE.pdf (one page each), not -o " +
                                    (o.output == "-" ? std::string("- (stdout)") : o.output));
    };
    return run_inputs(o.inputs, o.output, o.batch, plan, [&](const BatchItem& item) {
        RenderOptions one = with_css;
        one.input = item.input;
        one.pts = item.pts;
        one.held = item.held;
        render_file(one, item.output);
    });
}

}  // namespace

void setup_render(CLI::App& app) {
    auto o = std::make_shared<RenderOptions>();
    CLI::App* sub = app.add_subcommand(
        "render",
        "Draw curves, or an SVG or PDF, as PNG, PDF, PostScript, EPS or SVG; curves also as TikZ for LaTeX.\n\n"
        "The options mean what rsvg-convert's do (-w, -h, -a, -z, -x, -y, -d, -p, -b, -f, -o, -u), so a\n"
        "Makefile written for rsvg-convert works with `splice render` in its place; in render -h is the\n"
        "height and help is --help or -?. With both -w and -h the picture is stretched to exactly W x H\n"
        "(x and y scale separately); -a fits it inside instead, keeping the ratio.\n"
        "Control points (.pts) are converted as by `splice convert` and drawn with Cairo, framed and sized\n"
        "exactly like convert's SVG (the larger side 512 px by default), so `splice render x.pts -w 400`\n"
        "and any SVG renderer at width 400 on `splice convert x.pts` give the same picture. SVG input is\n"
        "drawn by librsvg and matches rsvg-convert with the same options; PDF input (first page) by poppler.\n"
        "The format comes from -f/--to, else the output's extension (any case), else png.\n"
        "Output is deterministic (PDF/PS dates come from SOURCE_DATE_EPOCH, or are left out) and written\n"
        "atomically. --show draws the lecture's constructions over the curves, or plot axes:\n"
        "  " + std::string(show_names()) + "\n\n"
        "Examples:\n"
        "  splice render examples/demo.pts -o demo.png -w 400\n"
        "  splice render bezier.pts -o casteljau.png --show points,polygon,casteljau=0.5,labels -z 2\n"
        "  splice render theta.pts -o theta.png -w 600 -h 400 --show axes,grid --y-up\n"
        "  splice render waves.pts -o waves.png --show axes,grid,legend --palette tab10 --title 'Two waves'\n"
        "  splice render plot.pts -o plot.pdf --y-up --stroke steelblue --stroke-width 2 --dash 6,3\n"
        "  splice render plot.pts -o plot.tex -w 400 -h 300 --show axes   # TikZ: \\input{plot.tex} in LaTeX\n"
        "  splice render figure.svg -o figure.png -h 300 -b 'rgb(255 255 255)'\n"
        "  splice render figures/*.pts -o out/ --depfile out/figures.d   # a batch: out/NAME.png each\n"
        "  splice render a.pts b.pts c.svg -o slides.pdf                 # one page per input");
    // rsvg-convert's spellings: -h is the height, help is --help or -?.
    sub->set_help_flag("-?,--help", "print this help and exit");
    sub->add_option("input", o->inputs, ".pts, .svg or .pdf inputs, - for stdin (default; the kind is sniffed)");
    add_output_option(sub, o->output, true);
    sub->add_option("-f,--format,--to", o->to,
                    "output format: png, pdf, ps, eps, svg or tikz (a tikzpicture for LaTeX, from control points), any case (default: from the output's extension, any "
                    "case, else png)")
        ->transform(one_of(choice_names(kRenderFormats), true));  // "PDF" becomes "pdf"
    sub->add_flag("--tikz-document", o->tikz_document,
                  "with TikZ output: a whole LaTeX document that pdflatex compiles by itself (its page the picture's "
                  "size), not the picture alone for \\input");
    sub->add_option("-w,--width", o->width,
                    "width: px, or a length with a unit (8cm, 3in, 200pt, 96px; at --dpi-x); alone it keeps the aspect "
                    "ratio")
        ->check(positive_length(LengthUnit::px));
    sub->add_option("-h,--height", o->height,
                    "height: px or a length (as --width, at --dpi-y); alone it keeps the aspect ratio; with --width the "
                    "picture is stretched to exactly W x H (x and y scale separately) unless -a")
        ->check(positive_length(LengthUnit::px));
    sub->add_flag("-a,--keep-aspect-ratio", o->keep_aspect,
                  "with --width and --height: fit inside W x H keeping the aspect ratio instead of stretching");
    sub->add_option("-z,--zoom", o->zoom,
                    "scale factor over the natural size (SVG: its own size; .pts: larger side 512 px); with "
                    "--width/--height those are a maximum")
        ->check(positive_number());
    sub->add_option("-x,--x-zoom", o->zoom_x, "horizontal zoom factor (as --zoom, along x only)")->check(positive_number());
    sub->add_option("-y,--y-zoom", o->zoom_y, "vertical zoom factor (as --zoom, along y only)")->check(positive_number());
    auto* dpi = sub->add_option("--dpi", o->dpi,
                                "resolution along x and y: PNG metadata, vector page size (px·72/dpi pt), SVG/PDF units "
                                "(default 96)")
                    ->check(positive_number());
    sub->add_option("-d,--dpi-x", o->dpi_x, "resolution along x (PNG metadata, page width, SVG units; default 96)")
        ->check(positive_number())
        ->excludes(dpi);
    sub->add_option("-p,--dpi-y", o->dpi_y, "resolution along y (page height, SVG units; default 96)")
        ->check(positive_number())
        ->excludes(dpi);
    sub->add_option("-b,--background-color,--background", o->background,
                    "background color: #rgb, #rrggbb, #rrggbbaa, rgb(), hsl(), a CSS name (default transparent)");
    sub->add_option("--margin", o->margin, "margin around the curves in input units (default 5 % of the larger side)")
        ->check(non_negative_number());
    add_y_up_flag(sub, o->y_up,
                  "y grows upwards (mathematical plots; the default with axes or grid; --y-up=false: down); labels "
                  "stay upright");
    add_frame_option(sub, o->frame);
    sub->add_option("--show", o->show, "constructions to draw, comma-separated (repeatable): " + std::string(show_names()))
        ->allow_extra_args(false);
    sub->add_option("--stroke", o->stroke, "curve color (default black; a curve's `stroke` directive wins)");
    sub->add_option("--stroke-width", o->stroke_width,
                    "curve width: a number in input units, or a length with a unit: 1.5pt, 0.5mm, 2px (default 1.5pt; "
                    "a curve's `stroke-width` wins)")
        ->check(positive_length(LengthUnit::input));
    sub->add_option("--fill", o->fill, "fill color (default none)");
    sub->add_option("--dash", o->dash, "dash pattern in input units, e.g. 6,3, or with units: 3pt,2pt (default solid)");
    // rsvg-convert's, for SVG input.
    sub->add_option("-i,--export-id", o->export_id,
                    "SVG input: draw only the element with this id (ID or #ID); its box is the picture's natural size");
    sub->add_option("-s,--stylesheet", o->stylesheet, "SVG input: a CSS file applied over the document's own styles");
    sub->add_option("--page-width", o->page_width,
                    "SVG input: the page's width, a length (px, in, cm, mm, pt, pc; default: the picture's); with "
                    "--page-height")
        ->check(css_length());
    sub->add_option("--page-height", o->page_height, "SVG input: the page's height, a length (with --page-width)")
        ->check(css_length());
    sub->add_option("--left", o->left, "with a page: the picture's distance from the page's left edge (default 0)")
        ->check(css_length());
    sub->add_option("--top", o->top, "with a page: the picture's distance from the page's top edge (default 0)")
        ->check(css_length());
    sub->add_option("--title", o->title, "the figure's title, above it (a file's `title` wins)");
    sub->add_option("--xlabel", o->xlabel, "the x axis's title (a file's `xlabel` wins)");
    sub->add_option("--ylabel", o->ylabel, "the y axis's title (a file's `ylabel` wins)");
    sub->add_option("--font", o->font,
                    "font of every text, a fontconfig name: \"Latin Modern Roman\", \"DejaVu Sans:bold\" (default "
                    "DejaVu Sans; a file's `font` wins)");
    sub->add_option("--font-size", o->font_size,
                    "size of tick labels, axis titles and texts: 10pt, 4mm, 14px (default a 32nd of the smaller side; "
                    "the title is 1.2 times it)");
    sub->add_option("--marker-size", o->marker_size,
                    "--show's markers: a joint square's side, 6pt by default (2mm, 10px; dots, handles and construction "
                    "lines scale with it; a file's `marker-size` wins)");
    sub->add_option("--label-size", o->label_size,
                    "font size of --show labels: 9pt by default (3mm, 16px; a file's `label-size` wins)");
    sub->add_option("--palette", o->palette, "tab10: curves without a stroke take matplotlib's ten colours in turn")
        ->transform(one_of(choice_names(kPaletteChoices), true));
    sub->add_option("--theme", o->theme,
                    "auto (default: dark on a dark -b), light or dark: the colour of axes, labels and default curves")
        ->transform(one_of(choice_names(kThemeChoices), true));
    auto* max_input = sub->add_option("--max-input-size", o->max_input_size,
                                      "refuse SVG or PDF input larger than this many bytes (default 67108864, 64 MiB)")
                          ->check(positive_whole_number<std::size_t>());
    sub->add_flag("--strict", o->strict,
                  "SVG input: treat recoverable problems (a linked <image> that cannot be loaded) as errors (exit 65)");
    sub->add_flag("-u,--unlimited", o->unlimited,
                  "allow huge SVG files (as rsvg-convert): lifts libxml2's size limits and --max-input-size; the "
                  "entity-expansion bound and the element and depth limits stay")
        ->excludes(max_input);
    sub->add_option("--png-compression", o->png_compression,
                    "PNG deflate level: 0 stored, 1 fast ... 9 smallest (default 2: as small as zlib's 6 on rendered "
                    "figures, 2-10x faster)")
        ->check(CLI::Range(0, 9));
    sub->add_option("--max-pixels", o->max_pixels, "refuse PNGs with more pixels than this (default 100000000)")
        ->check(positive_whole_number<long long>());
    add_curve_options(sub, o->curve);
    add_batch_options(sub, o->batch);
    sub->callback([o] { g_status = run_renders(*o); });
}

}  // namespace splice::cmd
