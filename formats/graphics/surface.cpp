// Cairo surfaces for the vector formats (surface.hpp).
#include "surface.hpp"

#include <cairo-pdf.h>
#include <cairo-ps.h>
#include <cairo-svg.h>

#include <ctime>

namespace sf = splice::formats;

namespace splice::formats::graphics {

void check_cairo(cairo_status_t s, const char* what) {
    if (s != CAIRO_STATUS_SUCCESS) fail(70, std::string("Cairo failed (") + what + "): " + cairo_status_to_string(s));
}

namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
    try {
        static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
        return CAIRO_STATUS_SUCCESS;
    } catch (...) {
        return CAIRO_STATUS_NO_MEMORY;
    }
}

// ------------------------------------------------------------ surfaces ----

// "D:YYYYMMDDHHMMSS" pieces of SOURCE_DATE_EPOCH in UTC.
bool utc(long long epoch, std::tm& tm) {
    std::time_t t = static_cast<std::time_t>(epoch);
    return gmtime_r(&t, &tm) != nullptr;
}

}  // namespace

Page::Page(const sf::RenderTarget& t, std::string& out) : bytes(&out), format(t.format) {
    switch (t.format) {
    case sf::RenderFormat::png:
        fail(70, "internal error: a PNG is drawn by render_png, not on a page");
    case sf::RenderFormat::tikz:
        fail(70, "internal error: TikZ is written by write_tikz, not drawn on a page");
    case sf::RenderFormat::pdf:
        unit = 72.0 / t.dpi;
        unit_y = 72.0 / t.y_dpi();
        surface.reset(cairo_pdf_surface_create_for_stream(append, &out, t.surface_width() * unit, t.surface_height() * unit_y));
        check_cairo(cairo_surface_status(surface.get()), "PDF surface");
        set_pdf_dates(t.source_date_epoch);
        break;
    case sf::RenderFormat::ps:
    case sf::RenderFormat::eps:
        unit = 72.0 / t.dpi;
        unit_y = 72.0 / t.y_dpi();
        surface.reset(cairo_ps_surface_create_for_stream(append, &out, t.surface_width() * unit, t.surface_height() * unit_y));
        check_cairo(cairo_surface_status(surface.get()), "PostScript surface");
        if (t.format == sf::RenderFormat::eps) cairo_ps_surface_set_eps(surface.get(), 1);
        break;
    case sf::RenderFormat::svg:
        surface.reset(cairo_svg_surface_create_for_stream(append, &out, t.surface_width(), t.surface_height()));
        check_cairo(cairo_surface_status(surface.get()), "SVG surface");
        cairo_svg_surface_restrict_to_version(surface.get(), CAIRO_SVG_VERSION_1_1);
        cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
        break;
    }
    check_cairo(cairo_surface_status(surface.get()), "surface");
    cairo_surface_set_fallback_resolution(surface.get(), t.dpi, t.y_dpi());
}

void Page::set_pdf_dates(long long epoch) {
    std::tm tm{};
    if (epoch < 0 || !utc(epoch, tm)) {
        // No date at all: cairo writes the current time unless told a value.
        cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, "");
        cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_MOD_DATE, "");
        return;
    }
    char iso[32];
    std::strftime(iso, sizeof iso, "%Y-%m-%dT%H:%M:%SZ", &tm);
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, iso);
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_MOD_DATE, iso);
}

void Page::finish(const sf::RenderTarget& t) {
    cairo_surface_flush(surface.get());
    check_cairo(cairo_surface_status(surface.get()), "drawing");
    cairo_surface_finish(surface.get());
    check_cairo(cairo_surface_status(surface.get()), "writing");
    if (format == sf::RenderFormat::ps || format == sf::RenderFormat::eps) fix_ps_date(t.source_date_epoch);
}

void Page::fix_ps_date(long long epoch) {
    const std::string key = "%%CreationDate: ";
    auto at = bytes->find(key);
    if (at == std::string::npos) return;
    auto end = bytes->find('\n', at);
    if (end == std::string::npos) return;
    std::tm tm{};
    if (epoch >= 0 && utc(epoch, tm)) {
        char buf[64];
        std::strftime(buf, sizeof buf, "%a %b %e %H:%M:%S %Y", &tm);
        bytes->replace(at, end - at, key + buf);
    } else {
        bytes->erase(at, end - at + 1);
    }
}

void paint_background(cairo_t* cr, const sf::RenderTarget& t, double width, double height) {
    if (t.background.a <= 0) return;
    cairo_save(cr);
    cairo_set_source_rgba(cr, t.background.r, t.background.g, t.background.b, t.background.a);
    cairo_rectangle(cr, 0, 0, width, height);
    cairo_fill(cr);
    cairo_restore(cr);
}

Context context_for(Page& page, const sf::RenderTarget& t) {
    Context cr(cairo_create(page.surface.get()));
    check_cairo(cairo_status(cr.get()), "context");
    cairo_scale(cr.get(), page.unit, page.unit_y);
    paint_background(cr.get(), t, t.surface_width(), t.surface_height());
    return cr;
}

}  // namespace splice::formats::graphics
