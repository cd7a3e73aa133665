// The calls of graphics.hpp: scenes and PNG straight into the code linked
// in (draw_scene.cpp, png_encode.cpp, png_decode.cpp), SVG and PDF through
// their modules (module_loader.cpp); every failure rethrown as Error.
#include <cmath>
#include <string>
#include <vector>

#include <splice/formats/errors.hpp>
#include <splice/formats/graphics.hpp>
#include <splice/formats/number.hpp>

#include "draw_scene.hpp"
#include "guarded.hpp"
#include "modules.hpp"
#include "png_codec.hpp"

namespace splice::formats {
namespace {

void check(const GraphicsStatus& s) {
    if (s.code != 0 && s.setting) throw SettingError(s.code, s.message, *s.setting);
    if (s.code != 0) throw Error(s.code, s.message);
}

// The made-with line: each drawing library (the first of each list), then the PNG codec's.
std::string made_with(const GraphicsVersions& v) {
    std::string line = v.linked.substr(0, v.linked.find(", "));
    for (const auto& m : v.modules) line += ", " + m.libraries.substr(0, m.libraries.find(", "));
    return line + ", " + png::versions();
}

}  // namespace

void check_drawable(const RenderTarget& t, const Frame& view, const std::string& name) {
    const std::string cannot = name + ": cannot draw: ";
    const std::string dpi = number_string(t.dpi);
    // Cairo inverts every transformation it is given: a scale k is usable
    // when k is finite and k² neither underflows to 0 nor overflows.
    auto usable = [](double k) { return std::isfinite(k) && k > 0 && std::isfinite(k * k) && k * k > 0; };
    bool page = t.format == RenderFormat::pdf || t.format == RenderFormat::ps || t.format == RenderFormat::eps ||
                t.format == RenderFormat::tikz;  // TikZ is in bp, as a PDF page
    double unit = page ? 72.0 / t.dpi : 1.0;
    if (!usable(unit))
        throw SettingError(kExitData, Setting::dpi, dpi,
                           {cannot, Setting::dpi, " " + dpi + " makes a pixel " + number_string(unit) +
                                                      " pt on the page, beyond what Cairo can scale (try a dpi near 96)"});
    // A PNG records the resolution as whole pixels per metre in 32 bits.
    if (t.format == RenderFormat::png && !(t.dpi / 0.0254 < 4294967295.0))
        throw SettingError(kExitData, Setting::dpi, dpi,
                           {cannot, Setting::dpi, " " + dpi + " is more than a PNG can record (at most 109 million dpi)"});
    double k = t.canvas.scale * unit;
    if (!usable(t.canvas.scale) || !usable(t.canvas.scale_y) || !usable(k) || !usable(t.canvas.scale_y * unit)) {
        std::string scaled = cannot + "the picture would be scaled by " + number_string(t.canvas.scale) + " px per unit";
        std::string beyond = ", beyond what Cairo can invert (choose another ";
        if (page)
            throw SettingError(kExitData, Setting::size, number_string(t.canvas.scale),
                               {scaled + " (" + number_string(k) + " pt per unit at ", Setting::dpi, " " + dpi + ")" + beyond,
                                Setting::size, ")"});
        throw SettingError(kExitData, Setting::size, number_string(t.canvas.scale), {scaled + beyond, Setting::size, ")"});
    }
    for (double corner : {view.x, view.y, view.y + view.height})
        if (!std::isfinite(corner * k))
            throw Error(kExitData, cannot + "the frame's corner " + number_string(corner) +
                                       " lands at an infinite device offset at scale " + number_string(k));
}

GraphicsVersions graphics_versions() {
    GraphicsVersions v;
    v.linked = graphics::cairo_versions() + ", " + png::versions();
    v.modules = {graphics::rsvg_versions(), graphics::poppler_versions()};
    v.libraries = made_with(v);
    return v;
}

std::string render_scene(const Scene& scene, const RenderTarget& target) {
    std::string b;
    check(graphics::guarded([&] { graphics::draw_scene(scene, target, b); }));
    return b;
}
VectorSize svg_size(const std::string& data, const std::string& name, const RenderTarget& target) {
    VectorSize v;
    check(graphics::rsvg_module().svg_size(data, name, target, v));
    return v;
}
std::string render_svg(const std::string& data, const std::string& name, const RenderTarget& target) {
    std::string b;
    check(graphics::rsvg_module().render_svg(data, name, target, b));
    return b;
}
VectorSize pdf_size(const std::string& data, const std::string& name, double dpi) {
    VectorSize v;
    check(graphics::poppler_module().pdf_size(data, name, dpi, v));
    return v;
}
std::string render_pdf(const std::string& data, const std::string& name, const RenderTarget& target) {
    std::string b;
    check(graphics::poppler_module().render_pdf(data, name, target, b));
    return b;
}
Image decode_png(const std::string& data, const std::string& name, long long max_pixels) {
    Image im;
    check(png::decode(data, name, max_pixels, im));
    return im;
}
std::string encode_png(const Image& image, double dpi) {
    std::string b;
    check(png::encode(image, dpi, kDefaultPngCompression, b));
    return b;
}
std::string join_pdf(const std::vector<std::string>& pdfs, long long source_date_epoch) {
    std::string b;
    check(graphics::poppler_module().join_pdf(pdfs, source_date_epoch, b));
    return b;
}

}  // namespace splice::formats
