// splice render: control points (drawn with Cairo), SVG (librsvg) or PDF
// (poppler) → png | pdf | ps | eps | svg.
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <splice/ascii.hpp>
#include <splice/basis.hpp>
#include <splice/formats/document.hpp>
#include <splice/formats/errors.hpp>
#include <splice/formats/files.hpp>
#include <splice/formats/graphics.hpp>
#include <splice/formats/input.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/scene.hpp>
#include <splice/formats/xml_prepare.hpp>

#include "batch.hpp"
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
    std::optional<double> width, height, zoom, zoom_x, zoom_y, margin, stroke_width;
    std::optional<double> dpi, dpi_x, dpi_y;
    bool keep_aspect = false, unlimited = false;
    std::string background, stroke, fill, dash;
    bool y_up = false;
    std::vector<std::string> show;
    long long max_pixels = 100'000'000;
    int png_compression = kDefaultPngCompression;
    std::size_t max_input_size = LineReader::kDefaultMaxInput;
    CurveOptions curve;
    std::vector<std::string> inputs{"-"};  // the positional inputs; `input` is the one being rendered
    BatchOptions batch;
    std::string depfile;
    PtsOptions pts;  // per input: where its includes are recorded
    std::string* bytes = nullptr;  // set: the rendered file goes here, not to `output` (a page of a joined PDF)
};

// The output's extension, lower-cased, without the dot ("" when none).
std::string extension_of(const std::string& path) {
    auto slash = path.find_last_of('/');
    std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    auto dot = base.find_last_of('.');
    if (dot == std::string::npos || dot == 0) return "";
    return ascii_lower(base.substr(dot + 1));
}

std::string format_list() {
    std::string s;
    for (std::size_t i = 0; i < std::size(kRenderFormats); ++i)
        s += std::string(i == 0 ? "" : i + 1 == std::size(kRenderFormats) ? " or " : ", ") + std::string(kRenderFormats[i].name);
    return s;
}

// --to (or -f), else the output's extension (any case), else png. An
// extension splice does not write is an error unless --to says the format;
// --to against a contradicting extension warns.
RenderFormat choose_format(const std::string& to, const std::string& output) {
    std::string ext = output == "-" ? "" : extension_of(output);
    auto by_ext = ext.empty() ? std::nullopt : parse_choice(kRenderFormats, ext);
    if (!to.empty()) {
        RenderFormat f = *parse_choice(kRenderFormats, ascii_lower(to));
        if (!ext.empty() && (!by_ext || *by_ext != f))
            std::fprintf(stderr, "splice: warning: %s: the extension .%s contradicts --to %s; writing %s\n",
                         output.c_str(), ext.c_str(), ascii_lower(to).c_str(), ascii_lower(to).c_str());
        return f;
    }
    if (by_ext) return *by_ext;
    if (!ext.empty())
        throw Error(kExitUsage, output + ": splice render does not write ." + ext + " files; it writes " + format_list() +
                                    " (name the output so, or choose one with --to)");
    return RenderFormat::png;
}

Paint paint_option(const std::string& text, const char* option) {
    auto p = parse_paint(text);
    if (!p)
        throw Error(kExitUsage, std::string(option) + ": expected a color (#rgb, #rrggbb, #rrggbbaa, rgb(), rgba(), a CSS "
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
}

// Renders one input into one output file ("-": stdout). The batch driver
// calls this once per input.
void render_file(const RenderOptions& o, const std::string& input, const std::string& output) {
    RenderTarget t;
    t.format = choose_format(o.to, output);
    t.dpi = o.dpi_x.value_or(o.dpi.value_or(96));
    t.dpi_y = o.dpi_y.value_or(o.dpi.value_or(96));
    t.unlimited = o.unlimited;
    t.png_compression = o.png_compression;
    t.source_date_epoch = source_date_epoch();
    if (!o.background.empty()) {
        Paint p = paint_option(o.background, "--background");
        t.background = p.none ? Color{0, 0, 0, 0} : p.color;
    }
    SizeOptions size;
    size.width = o.width;
    size.height = o.height;
    size.zoom_x = o.zoom ? *o.zoom : o.zoom_x.value_or(1);
    size.zoom_y = o.zoom ? *o.zoom : o.zoom_y.value_or(1);
    size.keep_aspect = o.keep_aspect;
    size.max_pixels = o.max_pixels;
    size.raster = t.format == RenderFormat::png;
    std::size_t max_input = o.unlimited ? std::numeric_limits<std::size_t>::max() : o.max_input_size;

    LineReader in(input);
    InputKind kind = sniff_input(input, in);
    std::string name = display_name(input);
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
        Document doc = read_document(in, kind, ov, max_input, o.pts, so.show.uses_control_points());
        Scene scene = build_scene(std::move(doc), so);
        size.default_side = kDefaultSide;  // the width and height convert's SVG says
        // A plot with no size asked for: 512 x 384, x and y scaled separately.
        if ((so.show.axes || so.show.grid) && !o.width && !o.height && size.zoom_x == 1 && size.zoom_y == 1) {
            size.width = kDefaultSide;
            size.height = 0.75 * kDefaultSide;
        }
        t.canvas = plan_canvas(scene.frame.width, scene.frame.height, size, name);
        add_axes(scene, t.canvas);
        check_drawable(t, scene.frame, name);
        if (o.bytes) {  // a page of a joined PDF
            *o.bytes = render_scene(scene, t);
            return;
        }
        Output out(output, false, input);  // refuses to overwrite the input before any work
        bytes = render_scene(scene, t);
        out.write(bytes);
        out.commit();
        return;
    }
    const char* only_pts = nullptr;
    if (!o.show.empty()) only_pts = "--show";
    else if (o.y_up) only_pts = "--y-up";
    else if (o.margin) only_pts = "--margin";
    else if (!o.stroke.empty() || !o.fill.empty() || !o.dash.empty() || o.stroke_width) only_pts = "style options";
    else if (o.curve.any()) only_pts = "basis options";
    if (only_pts)
        throw Error(kExitUsage, std::string(only_pts) + " apply to control-point input, not to " +
                                    (kind == InputKind::svg ? "SVG" : "PDF") + " (" + name + ")");
    std::string data = in.read_all(max_input);
    if (kind == InputKind::svg) data = prepare_xml(std::move(data), name);  // what convert reads too
    VectorSize natural = kind == InputKind::svg ? svg_size(data, name, t) : pdf_size(data, name, t.dpi);
    t.canvas = plan_canvas(natural.width, natural.height, size, name);
    check_drawable(t, Frame{0, 0, natural.width, natural.height, 1}, name);
    if (o.bytes) {
        *o.bytes = kind == InputKind::svg ? render_svg(data, name, t) : render_pdf(data, name, t);
        return;
    }
    Output out(output, false, input);
    bytes = kind == InputKind::svg ? render_svg(data, name, t) : render_pdf(data, name, t);
    out.write(bytes);
    out.commit();
}

int run_render(const RenderOptions& o) {
    render_file(o, o.input, o.output);
    return kExitOk;
}

// Several inputs into one PDF, a page each in input order; written only when
// every page could be made (a missing page would mislead).
int run_multipage(const RenderOptions& o) {
    refuse_overwriting(o.output, o.inputs);
    Depfile deps(o.depfile, o.inputs.size());
    std::vector<std::string> pages(o.inputs.size());
    int status = run_file_batch(o.inputs, o.batch, [&](std::size_t i) {
        RenderOptions one = o;
        one.input = o.inputs[i];
        one.pts = deps.reader_options(i, o.output);
        one.bytes = &pages[i];
        run_render(one);
        deps.made(i, o.output, {o.inputs[i]});
    });
    if (status != kExitOk) return status;
    Output out(o.output, false);
    out.write(join_pdf(pages, source_date_epoch()));
    out.commit();
    deps.write();
    return kExitOk;
}

// Several inputs, or -o DIR/: one output per input (batch.hpp), or one
// multi-page PDF. One input to one file: run_render.
int run_renders(const RenderOptions& o) {
    check_options(o);  // once, before any folder is made or input read
    Depfile::require_file_output(o.depfile, o.output, o.inputs);
    std::vector<std::string> targets;
    if (is_folder(o.output)) {
        std::string ext = o.to.empty() ? "png" : ascii_lower(o.to);
        targets = folder_targets(o.inputs, o.output, ext);
    } else if (o.inputs.size() > 1 && choose_format(o.to, o.output) == RenderFormat::pdf && o.output != "-") {
        return run_multipage(o);
    } else if (o.inputs.size() > 1) {
        throw Error(kExitUsage, "several inputs need -o DIR/ (one output each) or -o FILE.pdf (one page each), not -o " +
                                    (o.output == "-" ? std::string("- (stdout)") : o.output));
    } else {
        targets = {o.output};
    }
    Depfile deps(o.depfile, o.inputs.size());
    auto job = [&](std::size_t i) {
        RenderOptions one = o;
        one.input = o.inputs[i];
        one.output = targets[i];
        one.pts = deps.reader_options(i, targets[i]);
        run_render(one);
        deps.made(i, targets[i], {o.inputs[i]});
    };
    int status = kExitOk;
    if (o.inputs.size() == 1 && !is_folder(o.output)) job(0);  // errors as always: one line from main
    else status = run_file_batch(o.inputs, o.batch, job);
    deps.write();
    return status;
}

}  // namespace

void setup_render(CLI::App& app) {
    auto o = std::make_shared<RenderOptions>();
    CLI::App* sub = app.add_subcommand(
        "render",
        "Draw curves, or an SVG or PDF, as PNG, PDF, PostScript, EPS or SVG.\n\n"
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
        "  splice render plot.pts -o plot.pdf --y-up --stroke steelblue --stroke-width 2 --dash 6,3\n"
        "  splice render figure.svg -o figure.png -h 300 -b 'rgb(255 255 255)'\n"
        "  splice render figures/*.pts -o out/ --depfile out/figures.d   # a batch: out/NAME.png each\n"
        "  splice render a.pts b.pts c.svg -o slides.pdf                 # one page per input");
    // rsvg-convert's spellings: -h is the height, help is --help or -?.
    sub->set_help_flag("-?,--help", "print this help and exit");
    sub->add_option("input", o->inputs, ".pts, .svg or .pdf inputs, - for stdin (default; the kind is sniffed)");
    sub->add_option("-o,--output", o->output,
                    "output file, - for stdout (default), or a folder (DIR/ or an existing directory) for one output "
                    "per input; written atomically");
    sub->add_option("-f,--format,--to", o->to,
                    "output format: png, pdf, ps, eps or svg, any case (default: from the output's extension, any "
                    "case, else png)")
        ->check(CLI::IsMember(choice_names(kRenderFormats), CLI::ignore_case));
    sub->add_option("-w,--width", o->width, "width in px; alone it keeps the aspect ratio")->check(positive_number());
    sub->add_option("-h,--height", o->height,
                    "height in px; alone it keeps the aspect ratio; with --width the picture is stretched to exactly "
                    "W x H (x and y scale separately) unless -a")
        ->check(positive_number());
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
                    "background color: #rgb, #rrggbb, #rrggbbaa, rgb(), rgba(), a CSS name (default transparent)");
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
    auto* max_input = sub->add_option("--max-input-size", o->max_input_size,
                                      "refuse SVG or PDF input larger than this many bytes (default 67108864, 64 MiB)")
                          ->check(positive_whole_number<std::size_t>());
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
    add_depfile_option(sub, o->depfile);
    sub->callback([o] { g_status = run_renders(*o); });
}

}  // namespace splice::cmd
