// Cairo surfaces and contexts for the vector formats (PDF, PS, EPS, SVG),
// shared by everything that draws with Cairo (draw_scene.cpp: scenes;
// rsvg.cpp: SVG; poppler.cpp: PDF). Internal; not installed. Vector surfaces
// write into the caller's bytes; PNG is drawn on image surfaces by
// render_png (tiles.hpp), never here.
#pragma once

#include <cairo.h>

#include <memory>
#include <string>

#include <splice/formats/graphics.hpp>

#include "guarded.hpp"

namespace splice::formats::graphics {

// Failure(70) "Cairo failed (WHAT): …" unless s is success.
void check_cairo(cairo_status_t s, const char* what);

struct SurfaceDeleter {
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
    void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

// One vector page for a target (not PNG), writing into `bytes`.
struct Page {
    Surface surface;
    std::string* bytes = nullptr;
    RenderFormat format;
    double unit = 1, unit_y = 1;  // device units per px (72/dpi for PDF/PS pages in pt)

    Page(const RenderTarget& t, std::string& out);
    void set_pdf_dates(long long epoch);
    // Finishes the surface: its last bytes are written.
    void finish(const RenderTarget& t);
    // Cairo 1.16 stamps PostScript with the current time; make it
    // SOURCE_DATE_EPOCH's, or drop the comment when that is unset.
    void fix_ps_date(long long epoch);
};

// The target's background over 0,0–width,height in cr's units (none when transparent).
void paint_background(cairo_t* cr, const RenderTarget& t, double width, double height);

// A context on the page, scaled to px, the background painted.
// (PNG: render_png's painter paints the background over px_width × px_height.)
Context context_for(Page& page, const RenderTarget& t);

}  // namespace splice::formats::graphics
