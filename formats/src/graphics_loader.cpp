// Loads libsplice-graphics.so. Kept out of `namespace splice` at file scope
// where <dlfcn.h>/<unistd.h> are included (see COMMON notes on <fcntl.h>).
#include <dlfcn.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <mutex>
#include <string>
#include <vector>

#include <splice/formats/errors.hpp>
#include <splice/formats/graphics.hpp>
#include <splice/formats/number.hpp>

namespace splice::formats {
namespace {

std::string exe_dir() {
    std::vector<char> buf(4096);
    ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
    if (n <= 0) return ".";
    std::string p(buf.data(), static_cast<std::size_t>(n));
    auto slash = p.rfind('/');
    return slash == std::string::npos ? "." : p.substr(0, slash);
}

// GLib's GIO would otherwise load GVfs modules and talk to D-Bus (and, for
// URIs, the network) on behalf of librsvg and poppler. splice reads only the
// bytes it was given: keep GIO local and quiet before any GLib code runs.
void isolate_glib() {
    setenv("GIO_USE_VFS", "local", 1);
    setenv("GIO_USE_VOLUME_MONITOR", "unix", 1);
    setenv("GSETTINGS_BACKEND", "memory", 1);
    setenv("GIO_MODULE_DIR", "/nonexistent", 1);
    unsetenv("DBUS_SESSION_BUS_ADDRESS");
}

#ifndef SPLICE_MODULE_RELDIR
#define SPLICE_MODULE_RELDIR "../lib/splice"
#endif

constexpr const char* kModuleFile = "libsplice-graphics.so";

// The places to look, in order (graphics.hpp): $SPLICE_GRAPHICS_MODULE; beside
// the binary (the build tree); the installed layout relative to the binary;
// the configured install directory (for other programs linking splice::formats).
std::vector<std::string> module_candidates() {
    std::vector<std::string> c;
    if (const char* env = std::getenv("SPLICE_GRAPHICS_MODULE"); env && *env) c.emplace_back(env);
    std::string dir = exe_dir();
    auto add = [&c](std::string path) {
        for (const auto& p : c)
            if (p == path) return;
        c.push_back(std::move(path));
    };
    add(dir + "/" + kModuleFile);
    add(dir + "/" SPLICE_MODULE_RELDIR "/" + kModuleFile);
#ifdef SPLICE_MODULE_DIR
    add(std::string(SPLICE_MODULE_DIR "/") + kModuleFile);
#endif
    return c;
}

struct Module {
    void* handle;
    std::string path;
};

// The first candidate that dlopen()s; Error(70) naming every path tried and why.
Module open_module() {
    isolate_glib();
    std::string errors;
    for (const auto& path : module_candidates()) {
        if (void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) return {h, path};
        const char* e = dlerror();
        std::string why = e ? e : "cannot be loaded";
        // dlerror() usually starts with the path; say it once.
        if (why.rfind(path + ": ", 0) == 0) why.erase(0, path.size() + 2);
        errors += (errors.empty() ? "" : "; ") + path + " (" + why + ")";
    }
    throw Error(kExitSoftware, std::string("cannot load the graphics module ") + kModuleFile +
                                   " (render, compare and golden need it); tried " + errors +
                                   "; set SPLICE_GRAPHICS_MODULE to its path");
}

const GraphicsApi* load() {
    Module m = open_module();
    using Entry = const GraphicsApi* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(m.handle, "splice_graphics_v1"));
    const GraphicsApi* api = entry ? entry() : nullptr;
    if (!api || api->version != kGraphicsApiVersion || api->size != sizeof(GraphicsApi))
        throw Error(kExitSoftware, m.path + ": not a splice graphics module of this version (rebuild splice)");
    return api;
}

void check(const GraphicsStatus& s) {
    if (s.code != 0) throw Error(s.code, s.message);
}

}  // namespace

void check_drawable(const RenderTarget& t, const Frame& view, const std::string& name) {
    auto shortest = [](double v) {
        char buf[kMaxNumberChars];
        return std::string(buf, format_number(buf, v, 0));
    };
    auto cannot = [&](const std::string& why) { throw Error(kExitData, name + ": cannot draw: " + why); };
    // Cairo inverts every transformation it is given: a scale k is usable
    // when k is finite and k² neither underflows to 0 nor overflows.
    auto usable = [](double k) { return std::isfinite(k) && k > 0 && std::isfinite(k * k) && k * k > 0; };
    bool page = t.format == RenderFormat::pdf || t.format == RenderFormat::ps || t.format == RenderFormat::eps;
    double unit = page ? 72.0 / t.dpi : 1.0;
    if (!usable(unit))
        cannot("--dpi " + shortest(t.dpi) + " makes a pixel " + shortest(unit) +
               " pt on the page, beyond what Cairo can scale (try a dpi near 96)");
    // A PNG records the resolution as whole pixels per metre in 32 bits.
    if (t.format == RenderFormat::png && !(t.dpi / 0.0254 < 4294967295.0))
        cannot("--dpi " + shortest(t.dpi) + " is more than a PNG can record (at most 109 million dpi)");
    double k = t.canvas.scale * unit;
    if (!usable(t.canvas.scale) || !usable(t.canvas.scale_y) || !usable(k) || !usable(t.canvas.scale_y * unit))
        cannot("the picture would be scaled by " + shortest(t.canvas.scale) + " px per unit" +
               (page ? " (" + shortest(k) + " pt per unit at --dpi " + shortest(t.dpi) + ")" : std::string()) +
               ", beyond what Cairo can invert (choose another --width, --height or --zoom)");
    for (double corner : {view.x, view.y, view.y + view.height})
        if (!std::isfinite(corner * k))
            cannot("the frame's corner " + shortest(corner) + " lands at an infinite device offset at scale " +
                   shortest(k));
}

const GraphicsApi& graphics() {
    static std::once_flag once;
    static const GraphicsApi* api = nullptr;
    std::call_once(once, [] { api = load(); });
    return *api;
}

GraphicsVersions graphics_versions() {
    Module m = open_module();
    using Entry = const char* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(m.handle, "splice_graphics_versions"));
    if (!entry) throw Error(kExitSoftware, m.path + ": not a splice graphics module of this version (rebuild splice)");
    return {entry(), m.path};
}

std::string render_scene(const Scene& scene, const RenderTarget& target) {
    std::string b;
    check(graphics().render_scene(scene, target, b));
    return b;
}
VectorSize svg_size(const std::string& data, const std::string& name, const RenderTarget& target) {
    VectorSize v;
    check(graphics().svg_size(data, name, target, v));
    return v;
}
std::string render_svg(const std::string& data, const std::string& name, const RenderTarget& target) {
    std::string b;
    check(graphics().render_svg(data, name, target, b));
    return b;
}
VectorSize pdf_size(const std::string& data, const std::string& name, double dpi) {
    VectorSize v;
    check(graphics().pdf_size(data, name, dpi, v));
    return v;
}
std::string render_pdf(const std::string& data, const std::string& name, const RenderTarget& target) {
    std::string b;
    check(graphics().render_pdf(data, name, target, b));
    return b;
}
Image decode_png(const std::string& data, const std::string& name, long long max_pixels) {
    Image im;
    check(graphics().decode_png(data, name, max_pixels, im));
    return im;
}
std::string encode_png(const Image& image, double dpi) {
    std::string b;
    check(graphics().encode_png(image, dpi, b));
    return b;
}
std::string join_pdf(const std::vector<std::string>& pdfs, long long source_date_epoch) {
    std::string b;
    check(graphics().join_pdf(pdfs, source_date_epoch, b));
    return b;
}

}  // namespace splice::formats
