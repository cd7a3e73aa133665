// libsplice-poppler.so: PDF input (render_pdf, pdf_size) and joining pages
// (join_pdf) through poppler-glib (modules.hpp); PNG drawn by tiles.hpp's
// render_png, the vector formats on surface.hpp's pages. Loaded only when a
// PDF is read.
#include <cairo-pdf.h>
#include <libdeflate.h>
#include <poppler.h>

#include <memory>
#include <string>
#include <vector>

#include "gobject.hpp"
#include "modules.hpp"
#include "surface.hpp"
#include "tiles.hpp"

namespace sf = splice::formats;

namespace {

using namespace sf::graphics;  // the shared pieces (surface.hpp, tiles.hpp, guarded.hpp)

std::unique_ptr<PopplerDocument, GObjectDeleter> load_pdf(const std::string& data, const std::string& name) {
    GBytes* bytes = g_bytes_new(data.data(), data.size());
    GError* e = nullptr;
    PopplerDocument* d = poppler_document_new_from_bytes(bytes, nullptr, &e);
    g_bytes_unref(bytes);
    if (!d) fail(65, name + ": invalid PDF: " + take(e));
    std::unique_ptr<PopplerDocument, GObjectDeleter> doc(d);
    if (poppler_document_get_n_pages(d) < 1) fail(65, name + ": the PDF has no pages");
    return doc;
}

void pdf_size_impl(const std::string& data, const std::string& name, double dpi, sf::VectorSize& size) {
    auto doc = load_pdf(data, name);
    std::unique_ptr<PopplerPage, GObjectDeleter> page(poppler_document_get_page(doc.get(), 0));
    double w = 0, h = 0;
    poppler_page_get_size(page.get(), &w, &h);
    size = {w * dpi / 72, h * dpi / 72};
}

void render_pdf_impl(const std::string& data, const std::string& name, const sf::RenderTarget& t, std::string& out) {
    auto doc = load_pdf(data, name);
    std::unique_ptr<PopplerPage, GObjectDeleter> pp(poppler_document_get_page(doc.get(), 0));
    auto draw = [&](cairo_t* cr) {
        // pt → px, then the canvas scale
        cairo_scale(cr, t.canvas.scale * t.dpi / 72, t.canvas.scale_y * t.dpi / 72);
        poppler_page_render(pp.get(), cr);
        check_cairo(cairo_status(cr), "drawing");
    };
    if (t.format == sf::RenderFormat::png) return render_png(t, draw, out);
    Page page(t, out);
    Context ctx = context_for(page, t);
    draw(ctx.get());
    ctx.reset();
    page.finish(t);
}

void join_pdf_impl(const std::vector<std::string>& pdfs, long long epoch, std::string& out) {
    if (pdfs.empty()) fail(70, "no pages to join");
    std::unique_ptr<Page> page;
    sf::RenderTarget t;
    t.format = sf::RenderFormat::pdf;
    t.dpi = 72;  // 1 unit = 1 pt: poppler's page sizes as they are
    t.source_date_epoch = epoch;
    for (std::size_t i = 0; i < pdfs.size(); ++i) {
        auto doc = load_pdf(pdfs[i], "page " + std::to_string(i + 1));
        std::unique_ptr<PopplerPage, GObjectDeleter> pp(poppler_document_get_page(doc.get(), 0));
        double w = 0, h = 0;
        poppler_page_get_size(pp.get(), &w, &h);
        if (!page) {
            t.canvas.width = w;
            t.canvas.height = h;
            page = std::make_unique<Page>(t, out);
        }
        cairo_pdf_surface_set_size(page->surface.get(), w, h);
        Context ctx(cairo_create(page->surface.get()));
        poppler_page_render_for_printing(pp.get(), ctx.get());
        cairo_show_page(ctx.get());
        check_cairo(cairo_status(ctx.get()), "drawing");
    }
    page->finish(t);
}

const sf::graphics::PopplerTable kTable = {
    sf::graphics::kPopplerTableVersion,
    sizeof(sf::graphics::PopplerTable),
    [](const std::string& d, const std::string& n, double dpi, sf::VectorSize& v) {
        return guarded([&] { pdf_size_impl(d, n, dpi, v); });
    },
    [](const std::string& d, const std::string& n, const sf::RenderTarget& t, std::string& b) {
        return guarded([&] { render_pdf_impl(d, n, t, b); });
    },
    [](const std::vector<std::string>& p, long long epoch, std::string& b) {
        return guarded([&] { join_pdf_impl(p, epoch, b); });
    },
};

}  // namespace

const sf::graphics::PopplerTable* splice_poppler_v1() { return &kTable; }

// The libraries run with: poppler, Cairo, and the PNG writer's libdeflate.
const char* splice_poppler_versions() {
    static const std::string v = std::string("poppler ") + poppler_get_version() + ", cairo " + cairo_version_string() +
                                 ", libdeflate " LIBDEFLATE_VERSION_STRING;
    return v.c_str();
}
