// libsplice-rsvg.so: SVG input through librsvg (modules.hpp), PNG drawn by
// tiles.hpp (in bands where exact), the vector formats on surface.hpp's pages.
// Loaded only for SVG input: librsvg brings GLib, GIO, Pango, HarfBuzz and
// fontconfig (about 50 libraries).
#include <librsvg/rsvg.h>
#include <libdeflate.h>

#include <memory>
#include <string>

#include "gobject.hpp"
#include "modules.hpp"
#include "surface.hpp"
#include "tiles.hpp"

namespace sf = splice::formats;

namespace {

using namespace sf::graphics;  // the shared pieces (surface.hpp, tiles.hpp, guarded.hpp)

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
    if (!h) fail(65, name + ": invalid SVG: " + take(e));
    rsvg_handle_set_dpi_x_y(h, t.dpi, t.y_dpi());
    return std::unique_ptr<RsvgHandle, GObjectDeleter>(h);
}

void svg_size_impl(const std::string& data, const std::string& name, const sf::RenderTarget& t, sf::VectorSize& size) {
    auto h = load_svg(data, name, t);
    double w = 0, ht = 0;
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
    RsvgRectangle viewport{0, 0, t.canvas.width / t.canvas.scale, t.canvas.height / t.canvas.scale_y};
    auto draw = [&](RsvgHandle* handle, cairo_t* cr) {
        cairo_scale(cr, t.canvas.scale, t.canvas.scale_y);
        GError* e = nullptr;
        if (!rsvg_handle_render_document(handle, cr, &viewport, &e)) fail(65, name + ": cannot render: " + take(e));
        check_cairo(cairo_status(cr), "drawing");
    };
    if (t.format == sf::RenderFormat::png) {  // in bands, each worker its own handle (tiles.hpp)
        namespace gm = sf::graphics;
        const int w = t.canvas.px_width, ht = t.canvas.px_height;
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
