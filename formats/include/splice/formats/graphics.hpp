// The graphics boundary: Cairo, librsvg, poppler, libpng and libdeflate live
// in separate shared modules built next to the splice binary, each loaded
// with dlopen() the first time a call needs it, so a command pays only for
// what its input needs:
//
//   libsplice-png.so      decode_png, encode_png (compare, golden)     libpng, libdeflate
//   libsplice-cairo.so    render_scene (.pts, Bézier, path input)      Cairo, FreeType, the PNG encoder
//   libsplice-rsvg.so     svg_size, render_svg (SVG input)             librsvg (GLib, GIO), Cairo, …
//   libsplice-poppler.so  pdf_size, render_pdf, join_pdf (PDF)         poppler-glib, Cairo, …
//
// `splice convert` loads none of them, so it starts like a bare C++ process;
// rendering a curve to PNG loads Cairo's libraries but no GLib, librsvg,
// poppler or fontconfig start-up.
//
// graphics() is a table of function pointers whose entries load their module
// on first use (throwing Error(70) naming every path tried when it cannot)
// and forward to the module's own table (formats/graphics/modules.hpp). Every
// module entry catches its own exceptions and reports failure as a Status
// (exit code + one-line message), so no exception crosses the boundary; the
// calls below rethrow it as Error on this side. Each module's table has its
// own `version` and `size`, checked when it is loaded.
//
// Each module is looked for, in order, in: $SPLICE_GRAPHICS_MODULE (a
// directory, or the path of a file in it; tests, odd installs), the
// directory of /proc/self/exe (the build tree), the installed LIBDIR/splice/
// relative to it (../lib/splice/ by default, so an installed tree can move),
// and the configured install directory (CMAKE_INSTALL_FULL_LIBDIR/splice, for
// other programs linking splice::formats).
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

enum class RenderFormat { png, pdf, ps, eps, svg };
inline constexpr Choice<RenderFormat> kRenderFormats[] = {
    {"png", RenderFormat::png}, {"pdf", RenderFormat::pdf}, {"ps", RenderFormat::ps}, {"eps", RenderFormat::eps}, {"svg", RenderFormat::svg}};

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
};

struct GraphicsStatus {
    int code = 0;  // 0 ok, else an exit status (65, 70, …)
    std::string message;
    std::optional<SettingNote> setting;  // set: the message is a SettingError's
};

struct VectorSize {
    double width = 0, height = 0;  // px at the given dpi
};

struct GraphicsApi {
    int version;
    std::size_t size;
    // Draws a scene; `bytes` receives the whole file (PNG, PDF, PS, EPS or SVG).
    GraphicsStatus (*render_scene)(const Scene& scene, const RenderTarget& target, std::string& bytes);
    // The natural size of an SVG (librsvg's intrinsic size in px at the target's dpi).
    GraphicsStatus (*svg_size)(const std::string& data, const std::string& name, const RenderTarget& target,
                               VectorSize& size);
    // Renders an SVG document with rsvg_handle_render_document into the canvas.
    GraphicsStatus (*render_svg)(const std::string& data, const std::string& name, const RenderTarget& target,
                                 std::string& bytes);
    // The first page's size of a PDF (poppler), in px at dpi.
    GraphicsStatus (*pdf_size)(const std::string& data, const std::string& name, double dpi, VectorSize& size);
    GraphicsStatus (*render_pdf)(const std::string& data, const std::string& name, const RenderTarget& target,
                                 std::string& bytes);
    // Decodes a PNG defensively (signature, CRCs, header and size limits
    // before any pixel memory). Invalid data: 65.
    GraphicsStatus (*decode_png)(const std::string& data, const std::string& name, long long max_pixels, Image& image);
    GraphicsStatus (*encode_png)(const Image& image, double dpi, std::string& bytes);
    // "cairo 1.16.0, librsvg 2.54.7, poppler 22.12.0, libpng 1.6.39, libdeflate 1.14"
    // (graphics_versions().libraries: loads every module).
    const char* (*versions)();
    // One PDF of the first pages of `pdfs`, in order, each at its own size
    // (poppler draws each page onto a Cairo PDF page: vectors stay vectors).
    GraphicsStatus (*join_pdf)(const std::vector<std::string>& pdfs, long long source_date_epoch, std::string& bytes);
};

constexpr int kGraphicsApiVersion = 2;  // 2: RenderTarget::png_compression

// Refuses, with Error(65) "NAME: cannot draw: …" (a SettingError for dpi or
// size when one of them is the cause), a target whose
// user-to-device transform Cairo cannot use: a scale (px per user unit,
// times 72/dpi pt per px on PDF/PS pages) that is not finite or whose square
// is 0 or infinite (not invertible), or a frame corner that lands at an
// infinite offset. `view` is the region drawn, in user units (the scene's
// frame; {0, 0, w, h} for SVG and PDF input). Call it before drawing, so
// that 70 is left to real internal errors.
void check_drawable(const RenderTarget& target, const Frame& view, const std::string& name);

// The table of the calls below; each entry loads its module once (thread-safe)
// on first use, and throws Error(70) when it cannot.
const GraphicsApi& graphics();

// The graphics libraries in use, read from each module's own
// splice_<name>_versions symbol (formats/graphics/modules.hpp), and the
// modules' paths; for `splice --version` (which loads every module). Throws
// Error(70) naming every path tried when a module cannot be loaded.
struct GraphicsModuleVersions {
    std::string file;       // "libsplice-cairo.so"
    std::string path;       // the path it was loaded from
    std::string libraries;  // its own library first: "cairo 1.16.0, FreeType 2.12.1, libpng 1.6.39, libdeflate 1.14"
};
struct GraphicsVersions {
    // The made-with line: "cairo 1.16.0, librsvg 2.54.7, poppler 22.12.0, libpng 1.6.39, libdeflate 1.14"
    std::string libraries;
    std::vector<GraphicsModuleVersions> modules;  // cairo, rsvg, poppler, png
};
GraphicsVersions graphics_versions();

// The calls, with a failed Status rethrown as Error.
std::string render_scene(const Scene& scene, const RenderTarget& target);
VectorSize svg_size(const std::string& data, const std::string& name, const RenderTarget& target);
std::string render_svg(const std::string& data, const std::string& name, const RenderTarget& target);
VectorSize pdf_size(const std::string& data, const std::string& name, double dpi);
std::string render_pdf(const std::string& data, const std::string& name, const RenderTarget& target);
Image decode_png(const std::string& data, const std::string& name, long long max_pixels = 100'000'000);
std::string encode_png(const Image& image, double dpi = 96);
std::string join_pdf(const std::vector<std::string>& pdfs, long long source_date_epoch = -1);

}  // namespace splice::formats
