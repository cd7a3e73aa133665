// splice render: control points (drawn with Cairo), SVG (librsvg) or PDF
// (poppler) → png | pdf | ps | eps | svg.
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <splice/basis.hpp>
#include <splice/formats/document.hpp>
#include <splice/formats/errors.hpp>
#include <splice/formats/graphics.hpp>
#include <splice/formats/input.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/scene.hpp>
#include <splice/formats/xml_prepare.hpp>

#include "commands.hpp"
#include "curve_options.hpp"
#include "render_options.hpp"
#include "validators.hpp"

namespace splice::cmd {
namespace {

using namespace splice::formats;

struct RenderOptions {
    std::string input = "-";
    std::string output = "-";
    std::string to;
    std::optional<double> width, height, zoom, margin, stroke_width;
    double dpi = 96;
    std::string background, stroke, fill, dash;
    bool y_up = false;
    std::vector<std::string> show;
    long long max_pixels = 100'000'000;
    int png_compression = kDefaultPngCompression;
    std::size_t max_input_size = LineReader::kDefaultMaxInput;
    CurveOptions curve;
};

RenderFormat choose_format(const RenderOptions& o) {
    if (!o.to.empty()) return *parse_choice(kRenderFormats, o.to);
    if (o.output != "-")
        for (const auto& f : kRenderFormats)
            if (has_extension(o.output, "." + std::string(f.name))) return f.value;
    return RenderFormat::png;
}

Paint paint_option(const std::string& text, const char* option) {
    auto p = parse_paint(text);
    if (!p) throw Error(kExitUsage, std::string(option) + ": expected a color (#rgb, #rrggbb, #rrggbbaa, a CSS name) or none, found " + quote(text));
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

int run_render(const RenderOptions& o) {
    RenderTarget t;
    t.format = choose_format(o);
    t.dpi = o.dpi;
    t.png_compression = o.png_compression;
    t.source_date_epoch = source_date_epoch();
    if (!o.background.empty()) {
        Paint p = paint_option(o.background, "--background");
        t.background = p.none ? Color{0, 0, 0, 0} : p.color;
    }
    SizeOptions size;
    size.width = o.width;
    size.height = o.height;
    size.zoom = o.zoom;
    size.max_pixels = o.max_pixels;
    size.raster = t.format == RenderFormat::png;

    LineReader in(o.input);
    InputKind kind = sniff_input(o.input, in);
    std::string bytes;
    if (kind != InputKind::svg && kind != InputKind::pdf) {  // curves (PNG: refused by the reader)
        Overrides ov = o.curve.overrides();
        SceneOptions so;
        so.margin = o.margin;
        so.y_up = o.y_up;
        if (!o.stroke.empty()) so.style.stroke = paint_option(o.stroke, "--stroke");
        if (!o.fill.empty()) so.style.fill = paint_option(o.fill, "--fill");
        so.style.stroke_width = o.stroke_width;
        if (!o.dash.empty()) so.style.dash = parse_dash(o.dash, "--dash");
        std::string show;
        for (const auto& s : o.show) show += s + ",";
        so.show = parse_show(show);
        Document doc = read_document(in, kind, ov, o.max_input_size);
        Scene scene = build_scene(doc, so);
        t.canvas = plan_canvas(scene.frame.width, scene.frame.height, size, display_name(o.input));
        check_drawable(t, scene.frame, display_name(o.input));
        Output out(o.output, false, o.input);  // refuses to overwrite the input before any work
        bytes = render_scene(scene, t);
        out.write(bytes);
        out.commit();
        return kExitOk;
    }
    const char* only_pts = nullptr;
    if (!o.show.empty()) only_pts = "--show";
    else if (o.y_up) only_pts = "--y-up";
    else if (o.margin) only_pts = "--margin";
    else if (!o.stroke.empty() || !o.fill.empty() || !o.dash.empty() || o.stroke_width) only_pts = "style options";
    else if (o.curve.any()) only_pts = "basis options";
    if (only_pts)
        throw Error(kExitUsage, std::string(only_pts) + " apply to control-point input, not to " +
                                    (kind == InputKind::svg ? "SVG" : "PDF") + " (" + display_name(o.input) + ")");
    std::string name = display_name(o.input);
    std::string data = in.read_all(o.max_input_size);
    if (kind == InputKind::svg) data = prepare_xml(std::move(data), name);  // what convert reads too
    VectorSize natural = kind == InputKind::svg ? svg_size(data, name, o.dpi) : pdf_size(data, name, o.dpi);
    t.canvas = plan_canvas(natural.width, natural.height, size, name);
    check_drawable(t, Frame{0, 0, natural.width, natural.height, 1}, name);
    Output out(o.output, false, o.input);
    bytes = kind == InputKind::svg ? render_svg(data, name, t) : render_pdf(data, name, t);
    out.write(bytes);
    out.commit();
    return kExitOk;
}

}  // namespace

void setup_render(CLI::App& app) {
    auto o = std::make_shared<RenderOptions>();
    CLI::App* sub = app.add_subcommand(
        "render",
        "Draw curves, or an SVG or PDF, as PNG, PDF, PostScript, EPS or SVG.\n\n"
        "Control points (.pts) are converted as by `splice convert` and drawn with Cairo, framed exactly\n"
        "like convert's SVG (1 unit = 1 px plus a 5 % margin), so `splice render x.pts --width 400` and\n"
        "any SVG renderer at width 400 on `splice convert x.pts` give the same picture. SVG input is\n"
        "drawn by librsvg and matches rsvg-convert with the same options; PDF input (first page) by poppler.\n"
        "Output is deterministic (PDF/PS dates come from SOURCE_DATE_EPOCH, or are left out) and written\n"
        "atomically. --show draws the lecture's constructions over the curves:\n"
        "  " + std::string(show_names()) + "\n\n"
        "Examples:\n"
        "  splice render examples/demo.pts -o demo.png --width 400\n"
        "  splice render bezier.pts -o casteljau.png --show points,polygon,casteljau=0.5,labels --zoom 2\n"
        "  splice render plot.pts -o plot.pdf --y-up --stroke steelblue --stroke-width 2 --dash 6,3\n"
        "  splice render figure.svg -o figure.png --height 300 --background white");
    sub->add_option("input", o->input, ".pts, .svg or .pdf input, - for stdin (default; the kind is sniffed)");
    sub->add_option("-o,--output", o->output, "output file, - for stdout (default); written atomically");
    sub->add_option("--to", o->to, "output format (default: from the output's extension, else png)")
        ->check(CLI::IsMember(choice_names(kRenderFormats)));
    auto* w = sub->add_option("--width", o->width, "width in px; alone it keeps the aspect ratio")
                  ->check(positive_number());
    auto* h = sub->add_option("--height", o->height, "height in px; alone it keeps the aspect ratio; with --width the "
                                                     "picture fits inside both")
                  ->check(positive_number());
    sub->add_option("--zoom", o->zoom, "scale factor over the natural size (1 unit = 1 px)")
        ->check(positive_number())
        ->excludes(w)
        ->excludes(h);
    sub->add_option("--dpi", o->dpi, "resolution: PNG metadata, vector page size (px·72/dpi pt), SVG/PDF units (default 96)")
        ->check(positive_number());
    sub->add_option("--background", o->background, "background color (default transparent)");
    sub->add_option("--margin", o->margin, "margin around the curves in input units (default 5 % of the larger side)")
        ->check(non_negative_number());
    sub->add_flag("--y-up", o->y_up, "y grows upwards (mathematical plots); labels stay upright");
    sub->add_option("--show", o->show, "constructions to draw, comma-separated (repeatable): " + std::string(show_names()))
        ->allow_extra_args(false);
    sub->add_option("--stroke", o->stroke, "curve color (default black; a curve's `stroke` directive wins)");
    sub->add_option("--stroke-width", o->stroke_width, "curve width in input units (default as convert's SVG)")
        ->check(positive_number());
    sub->add_option("--fill", o->fill, "fill color (default none)");
    sub->add_option("--dash", o->dash, "dash pattern in input units, e.g. 6,3 (default solid)");
    sub->add_option("--max-input-size", o->max_input_size,
                    "refuse SVG or PDF input larger than this many bytes (default 67108864, 64 MiB)")
        ->check(positive_whole_number<std::size_t>());
    sub->add_option("--png-compression", o->png_compression, "PNG deflate level: 0 stored, 1 fast … 9 smallest (default 2: as small as 6 on rendered figures, 2-10x faster than zlib's 6)")->check(CLI::Range(0, 9));
    sub->add_option("--max-pixels", o->max_pixels, "refuse PNGs with more pixels than this (default 100000000)")
        ->check(positive_whole_number<long long>());
    add_curve_options(sub, o->curve);
    sub->callback([o] { g_status = run_render(*o); });
}

}  // namespace splice::cmd
