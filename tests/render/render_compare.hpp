// Rendering equivalence for SVG input: librsvg renders the original and
// splice's converted output onto same-size Cairo surfaces and the pixels are
// compared. librsvg is linked into this test binary only; the splice binary
// never loads it.
#pragma once

#include <cairo.h>
#include <librsvg/rsvg.h>

#include <cstdlib>
#include <memory>
#include <optional>
#include <string>

namespace test {

struct Image {
    int width = 0, height = 0;
    std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> surface{nullptr, cairo_surface_destroy};
};

// Renders SVG text onto a width × height ARGB surface (white background);
// nullopt (with the message in *error) when librsvg refuses the document.
inline std::optional<Image> render_svg(const std::string& svg, int width, int height, std::string* error = nullptr) {
    GError* err = nullptr;
    RsvgHandle* h = rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &err);
    if (!h) {
        if (error) *error = err ? err->message : "unknown librsvg error";
        if (err) g_error_free(err);
        return std::nullopt;
    }
    rsvg_handle_set_dpi(h, 96);  // CSS's 96 px per inch, as rsvg-convert and splice use
    Image img;
    img.width = width;
    img.height = height;
    img.surface.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height));
    cairo_t* cr = cairo_create(img.surface.get());
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    RsvgRectangle vp{0, 0, static_cast<double>(width), static_cast<double>(height)};
    gboolean ok = rsvg_handle_render_document(h, cr, &vp, &err);
    cairo_destroy(cr);
    g_object_unref(h);
    if (!ok) {
        if (error) *error = err ? err->message : "unknown librsvg error";
        if (err) g_error_free(err);
        return std::nullopt;
    }
    cairo_surface_flush(img.surface.get());
    return img;
}

// Loads a PNG (nullopt when unreadable), drawn over white like render_svg.
inline std::optional<Image> load_png(const std::string& path) {
    cairo_surface_t* png = cairo_image_surface_create_from_png(path.c_str());
    if (cairo_surface_status(png) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(png);
        return std::nullopt;
    }
    Image img;
    img.width = cairo_image_surface_get_width(png);
    img.height = cairo_image_surface_get_height(png);
    img.surface.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, img.width, img.height));
    cairo_t* cr = cairo_create(img.surface.get());
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_set_source_surface(cr, png, 0, 0);
    cairo_paint(cr);
    cairo_destroy(cr);
    cairo_surface_destroy(png);
    cairo_surface_flush(img.surface.get());
    return img;
}

struct Diff {
    long long differing = 0;  // pixels whose largest channel difference exceeds the threshold
    int max_channel = 0;      // the largest channel difference seen (0-255)
};

inline Diff diff_images(const Image& a, const Image& b, int threshold) {
    Diff d;
    const unsigned char* pa = cairo_image_surface_get_data(a.surface.get());
    const unsigned char* pb = cairo_image_surface_get_data(b.surface.get());
    int sa = cairo_image_surface_get_stride(a.surface.get()), sb = cairo_image_surface_get_stride(b.surface.get());
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            int m = 0;
            for (int c = 0; c < 4; ++c) m = std::max(m, std::abs(pa[y * sa + 4 * x + c] - pb[y * sb + 4 * x + c]));
            d.max_channel = std::max(d.max_channel, m);
            if (m > threshold) ++d.differing;
        }
    }
    return d;
}

}  // namespace test
