// libsplice-rsvg.so: SVG input through librsvg (modules.hpp), PNG drawn by
// tiles.hpp (in bands where exact), the vector formats on surface.hpp's pages.
// Loaded only for SVG input: librsvg brings GLib, GIO, Pango, HarfBuzz and
// fontconfig (about 50 libraries).
#include <librsvg/rsvg.h>
#include <libdeflate.h>

#include <cmath>
#include <memory>
#include <string>

#include "gobject.hpp"
#include "modules.hpp"
#include "surface.hpp"
#include "tiles.hpp"

namespace sf = splice::formats;

namespace {

using namespace sf::graphics;  // the shared pieces (surface.hpp, tiles.hpp, guarded.hpp)

// librsvg's XML errors in splice's words, "NAME:LINE:COL: XML: …" (render
// has read the document with splice's reader first, so few reach here: a
// namespace prefix never declared, say). libxml2 words a location "error
// code=201 (3) in (null):2:9: …" or "… on line 2 column 1 of data: …";
// anything else stays "NAME: invalid SVG: …".
std::string xml_message(const std::string& m, const std::string& name) {
    auto digits = [&](std::size_t at, std::size_t& end) {
        end = at;
        while (end < m.size() && m[end] >= '0' && m[end] <= '9') ++end;
        return m.substr(at, end - at);
    };
    std::size_t end = 0;
    if (auto at = m.find(" in (null):"); at != std::string::npos) {
        std::string line = digits(at + 11, end);
        if (!line.empty() && end < m.size() && m[end] == ':') {
            std::string col = digits(end + 1, end);
            if (!col.empty() && m.compare(end, 2, ": ") == 0)
                return name + ":" + line + ":" + col + ": XML: " + m.substr(end + 2);
        }
    }
    if (auto at = m.find(" on line "); at != std::string::npos) {
        std::string line = digits(at + 9, end);
        if (!line.empty() && m.compare(end, 8, " column ") == 0) {
            std::string col = digits(end + 8, end);
            if (!col.empty() && m.compare(end, 10, " of data: ") == 0)
                return name + ":" + line + ":" + col + ": XML: " + m.substr(end + 10);
        }
    }
    return name + ": invalid SVG: " + m;
}

// Unlimited (rsvg-convert -u): RSVG_HANDLE_FLAG_UNLIMITED, which lets
// libxml2 read huge documents (XML_PARSE_HUGE: text nodes and attribute
// values over 10 MB). Entities never reach librsvg (prepare_xml expands them
// within its own bound), so this lifts nothing else.
std::unique_ptr<RsvgHandle, GObjectDeleter> load_svg(const std::string& data, const std::string& name,
                                                     const sf::RenderTarget& t) {
    GError* e = nullptr;
    std::unique_ptr<GInputStream, GObjectDeleter> in(g_memory_input_stream_new_from_data(data.data(),
                                                                                         static_cast<gssize>(data.size()), nullptr));
    RsvgHandle* h = rsvg_handle_new_from_stream_sync(in.get(), nullptr,
                                                     t.unlimited ? RSVG_HANDLE_FLAG_UNLIMITED : RSVG_HANDLE_FLAGS_NONE,
                                                     nullptr, &e);
    if (!h) fail(65, xml_message(take(e), name));
    std::unique_ptr<RsvgHandle, GObjectDeleter> handle(h);
    rsvg_handle_set_dpi_x_y(h, t.dpi, t.y_dpi());
    if (!t.stylesheet.empty()) {
#if LIBRSVG_CHECK_VERSION(2, 48, 0)
        if (!rsvg_handle_set_stylesheet(h, reinterpret_cast<const guint8*>(t.stylesheet.data()), t.stylesheet.size(), &e))
            fail(65, name + ": the stylesheet (--stylesheet) cannot be used: " + take(e));
#else
        fail(69, "--stylesheet needs librsvg 2.48 or later (this splice was built with " LIBRSVG_VERSION ")");
#endif
    }
    return handle;
}

// rsvg-convert's -i: "#id", the '#' added when the user left it out.
std::string element_of(const sf::RenderTarget& t) {
    return t.export_id.empty() || t.export_id[0] == '#' ? t.export_id : "#" + t.export_id;
}

// The element, or Error(65) naming it: librsvg's calls would only say false.
void require_element(RsvgHandle* h, const std::string& id, const std::string& name) {
    if (!rsvg_handle_has_sub(h, id.c_str()))
        fail(65, name + ": no element with id \"" + id.substr(1) + "\" (--export-id)");
}

void svg_size_impl(const std::string& data, const std::string& name, const sf::RenderTarget& t, sf::VectorSize& size) {
    auto h = load_svg(data, name, t);
    double w = 0, ht = 0;
    if (std::string id = element_of(t); !id.empty()) {
        // As rsvg-convert -i: the element's ink box, as if drawn alone.
        require_element(h.get(), id, name);
        RsvgRectangle ink, logical;
        GError* e = nullptr;
        if (!rsvg_handle_get_geometry_for_element(h.get(), id.c_str(), &ink, &logical, &e))
            fail(65, name + ": cannot measure \"" + id.substr(1) + "\": " + take(e));
        if (!(ink.width > 0 && ink.height > 0))
            fail(65, name + ": the element \"" + id.substr(1) + "\" draws nothing (its box is empty)");
        size = {ink.width, ink.height};
        return;
    }
    if (!rsvg_handle_get_intrinsic_size_in_pixels(h.get(), &w, &ht)) {
        gboolean has_w, has_h, has_vb;
        RsvgLength lw, lh;
        RsvgRectangle vb;
        rsvg_handle_get_intrinsic_dimensions(h.get(), &has_w, &lw, &has_h, &lh, &has_vb, &vb);
        if (!has_vb) fail(65, name + ": the SVG has no size (no width/height in absolute units and no viewBox)");
        w = vb.width;
        ht = vb.height;
    }
    if (!(w > 0 && ht > 0)) fail(65, name + ": the SVG's size is empty");
    size = {w, ht};
}

void render_svg_impl(const std::string& data, const std::string& name, const sf::RenderTarget& t, std::string& out) {
    auto h = load_svg(data, name, t);
    // As rsvg-convert: the natural size's viewport, scaled to the canvas
    // (x and y separately when stretched).
    // -i: the element alone, its ink box fitted to the viewport.
    RsvgRectangle viewport{0, 0, t.canvas.width / t.canvas.scale, t.canvas.height / t.canvas.scale_y};
    const std::string id = element_of(t);
    if (!id.empty()) require_element(h.get(), id, name);
    auto draw = [&](RsvgHandle* handle, cairo_t* cr) {
        cairo_translate(cr, t.page.left, t.page.top);  // on a page (rsvg-convert --left/--top); else 0
        cairo_scale(cr, t.canvas.scale, t.canvas.scale_y);
        GError* e = nullptr;
        bool ok = id.empty() ? rsvg_handle_render_document(handle, cr, &viewport, &e)
                             : rsvg_handle_render_element(handle, cr, id.c_str(), &viewport, &e);
        if (!ok) fail(65, name + ": cannot render: " + take(e));
        check_cairo(cairo_status(cr), "drawing");
    };
    if (t.format == sf::RenderFormat::png) {  // in bands, each worker its own handle (tiles.hpp)
        namespace gm = sf::graphics;
        // A page's size in whole pixels, rounded up as rsvg-convert does.
        const int w = t.page.width > 0 ? static_cast<int>(std::ceil(t.page.width)) : t.canvas.px_width;
        const int ht = t.page.width > 0 ? static_cast<int>(std::ceil(t.page.height)) : t.canvas.px_height;
        const int rows = gm::svg_needs_one_surface(data) ? ht : gm::band_rows(w, ht);
        gm::render_png_banded(
            w, ht, rows, gm::band_workers((ht + rows - 1) / rows),
            [&](int worker) -> gm::BandPainter {
                std::shared_ptr<RsvgHandle> mine(worker == 0 ? static_cast<RsvgHandle*>(g_object_ref(h.get()))
                                                             : load_svg(data, name, t).release(),
                                                 g_object_unref);
                return [&, mine](cairo_t* cr) {
                    gm::paint_background(cr, t, w, ht);
                    draw(mine.get(), cr);
                };
            },
            t.dpi, t.png_compression, out);
        return;
    }
    Page page(t, out);
    Context ctx = context_for(page, t);
    draw(h.get(), ctx.get());
    ctx.reset();
    page.finish(t);
}

const sf::graphics::RsvgTable kTable = {
    sf::graphics::kRsvgTableVersion,
    sizeof(sf::graphics::RsvgTable),
    [](const std::string& d, const std::string& n, const sf::RenderTarget& t, sf::VectorSize& v) {
        return guarded([&] { svg_size_impl(d, n, t, v); });
    },
    [](const std::string& d, const std::string& n, const sf::RenderTarget& t, std::string& b) {
        return guarded([&] { render_svg_impl(d, n, t, b); });
    },
};

}  // namespace

const sf::graphics::RsvgTable* splice_rsvg_v1() { return &kTable; }

// The libraries run with (the loaded ones, not the headers'; libdeflate has no
// run-time version): librsvg, Cairo, and the PNG writer's libdeflate.
const char* splice_rsvg_versions() {
    static const std::string v = "librsvg " + std::to_string(rsvg_major_version) + "." +
                                 std::to_string(rsvg_minor_version) + "." + std::to_string(rsvg_micro_version) +
                                 ", cairo " + cairo_version_string() +
                                 ", libdeflate " LIBDEFLATE_VERSION_STRING;
    return v.c_str();
}
