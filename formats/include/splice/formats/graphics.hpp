// The graphics calls: drawing scenes, SVG and PDF into PNG, PDF, PS, EPS or
// SVG bytes, and reading and writing PNG. Two ways behind one set of calls:
//
//   render_scene, decode_png, encode_png   called directly: Cairo, FreeType,
//                                           libpng and libdeflate are linked
//                                           into every program that links
//                                           splice::formats (formats/graphics/)
//   svg_size, render_svg                    libsplice-rsvg.so (librsvg, GLib, GIO)
//   pdf_size, render_pdf, join_pdf          libsplice-poppler.so (poppler-glib)
//
// The two modules are loaded with dlopen() on their first call (thread-safe,
// once per process), so only SVG or PDF input maps GLib, librsvg, poppler or
// fontconfig; a failed load is Error(70) naming every path tried. Each module
// is looked for, in order, in: $SPLICE_GRAPHICS_MODULE (a directory, or the
// path of a file in it; tests, moved installs), the directory of
// /proc/self/exe (the build tree), LIBDIR/splice/ relative to it
// (../lib/splice/ by default, so an installed tree can move), and the
// configured install directory (CMAKE_INSTALL_FULL_LIBDIR/splice, for other
// programs linking splice::formats). docs/graphics.md says what each build
// links and how.
//
// Every call throws Error: 65 for data the library refuses (with its
// message), 70 for internal failures.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <splice/choices.hpp>
#include <splice/formats/errors.hpp>
#include <splice/formats/image_diff.hpp>
#include <splice/formats/scene.hpp>

namespace splice::formats {

// tikz is written by write_tikz (tikz.hpp) from the same Scene, never drawn
// by render_scene (which refuses it: 70).
enum class RenderFormat { png, pdf, ps, eps, svg, tikz };
inline constexpr Choice<RenderFormat> kRenderFormats[] = {
    {"png", RenderFormat::png}, {"pdf", RenderFormat::pdf}, {"ps", RenderFormat::ps},
    {"eps", RenderFormat::eps}, {"svg", RenderFormat::svg}, {"tikz", RenderFormat::tikz}};

// --png-compression's default: libdeflate's level 2, on a 4096² figure half
// the time of its level 1 and the size of zlib's 6 (bench/RESULTS.md).
inline constexpr int kDefaultPngCompression = 2;

struct RenderTarget {
    RenderFormat format = RenderFormat::png;
    Canvas canvas;
    double dpi = 96;               // PNG pHYs; vector page = px · 72 / dpi pt; SVG/PDF input units
    double dpi_y = 0;              // the same along y (rsvg-convert -p); 0: dpi
    bool unlimited = false;        // SVG input: lift libxml2's size limits (rsvg-convert -u)
    double y_dpi() const { return dpi_y > 0 ? dpi_y : dpi; }
    Color background{0, 0, 0, 0};  // alpha 0: transparent
    long long source_date_epoch = -1;  // PDF/PS dates; -1: no date at all
    int png_compression = kDefaultPngCompression;  // 0 stored, 1 … 9 smallest (libdeflate's levels)
    // SVG input, as rsvg-convert 2.54: the one element drawn (-i; "#id" or
    // "id"), its ink box the natural size; CSS applied over the document's
    // (-s, the stylesheet's text); a page of its own size in px with the
    // picture at left, top (--page-width/--page-height/--left/--top; width 0:
    // no page, the picture is the page).
    std::string export_id;
    std::string stylesheet;
    struct PageBox {
        double width = 0, height = 0, left = 0, top = 0;
    } page;
    // The surface: the page when there is one, else the canvas (px).
    double surface_width() const { return page.width > 0 ? page.width : canvas.width; }
    double surface_height() const { return page.width > 0 ? page.height : canvas.height; }
};

struct VectorSize {
    double width = 0, height = 0;  // px at the given dpi
};

// Refuses, with Error(65) "NAME: cannot draw: …" (a SettingError for dpi or
// size when one of them is the cause), a target whose
// user-to-device transform Cairo cannot use: a scale (px per user unit,
// times 72/dpi pt per px on PDF/PS pages) that is not finite or whose square
// is 0 or infinite (not invertible), or a frame corner that lands at an
// infinite offset. `view` is the region drawn, in user units (the scene's
// frame; {0, 0, w, h} for SVG and PDF input). Call it before drawing, so
// that 70 is left to real internal errors.
void check_drawable(const RenderTarget& target, const Frame& view, const std::string& name);

// The graphics libraries in use, for `splice --version` and the golden
// reports' made-with line (loads both modules: Error(70) naming every path
// tried when one cannot be loaded).
struct GraphicsModuleVersions {
    std::string file;       // "libsplice-rsvg.so"
    std::string path;       // the path it was loaded from
    std::string libraries;  // its own library first: "librsvg 2.54.7, cairo 1.16.0, libdeflate 1.14"
};
struct GraphicsVersions {
    // The made-with line: "cairo 1.16.0, librsvg 2.54.7, poppler 22.12.0, libpng 1.6.39, libdeflate 1.14"
    std::string libraries;
    // The libraries linked in: "cairo 1.16.0, FreeType 2.12.1, libpng 1.6.39, libdeflate 1.14"
    std::string linked;
    std::vector<GraphicsModuleVersions> modules;  // rsvg, poppler
};
GraphicsVersions graphics_versions();

// A scene drawn into the whole file (PNG, PDF, PS, EPS or SVG).
std::string render_scene(const Scene& scene, const RenderTarget& target);
// The natural size of an SVG (librsvg's intrinsic size in px at the target's dpi).
VectorSize svg_size(const std::string& data, const std::string& name, const RenderTarget& target);
// An SVG document rendered with rsvg_handle_render_document into the canvas.
std::string render_svg(const std::string& data, const std::string& name, const RenderTarget& target);
// The first page's size of a PDF (poppler), in px at dpi.
VectorSize pdf_size(const std::string& data, const std::string& name, double dpi);
std::string render_pdf(const std::string& data, const std::string& name, const RenderTarget& target);
// A PNG decoded defensively (signature, CRCs, header and size limits before
// any pixel memory). Invalid data: 65.
Image decode_png(const std::string& data, const std::string& name, long long max_pixels = 100'000'000);
std::string encode_png(const Image& image, double dpi = 96);
// One PDF of the first pages of `pdfs`, in order, each at its own size
// (poppler draws each page onto a Cairo PDF page: vectors stay vectors).
std::string join_pdf(const std::vector<std::string>& pdfs, long long source_date_epoch = -1);

}  // namespace splice::formats
