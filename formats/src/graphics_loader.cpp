// Loads the graphics modules (../graphics/modules.hpp), each on first need.
// Kept out of `namespace splice` at file scope where <dlfcn.h>/<unistd.h> are
// included (see COMMON notes on <fcntl.h>).
#include <dlfcn.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <mutex>
#include <string>
#include <vector>

#include <splice/formats/errors.hpp>
#include <splice/formats/graphics.hpp>
#include <splice/formats/number.hpp>

#include "../graphics/modules.hpp"

namespace splice::formats {
namespace {

// The running binary's path ("" when /proc cannot say).
std::string exe_path() {
    std::vector<char> buf(4096);
    ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
    return n > 0 ? std::string(buf.data(), static_cast<std::size_t>(n)) : std::string();
}

std::string exe_dir() {
    std::string p = exe_path();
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

namespace gm = graphics_module;

// One module: its file, its symbols, its table's version and size, and who needs it.
struct ModuleSpec {
    const char* file;
    const char* table;
    const char* versions;
    int version;
    std::size_t size;
    const char* needed_by;
};

constexpr ModuleSpec kPng{"libsplice-png.so", "splice_png_v1", "splice_png_versions", gm::kPngTableVersion,
                          sizeof(gm::PngTable), "compare and golden need it"};
constexpr ModuleSpec kCairo{"libsplice-cairo.so", "splice_cairo_v1", "splice_cairo_versions", gm::kCairoTableVersion,
                            sizeof(gm::CairoTable), "render needs it to draw curves"};
constexpr ModuleSpec kRsvg{"libsplice-rsvg.so", "splice_rsvg_v1", "splice_rsvg_versions", gm::kRsvgTableVersion,
                           sizeof(gm::RsvgTable), "render needs it for SVG input"};
constexpr ModuleSpec kPoppler{"libsplice-poppler.so", "splice_poppler_v1", "splice_poppler_versions",
                              gm::kPopplerTableVersion, sizeof(gm::PopplerTable),
                              "render needs it for PDF input and for joining pages"};

// The directories to look in, in order (graphics.hpp): $SPLICE_GRAPHICS_MODULE
// (a directory, or a file whose directory is meant); beside the binary (the
// build tree); the installed layout relative to the binary; the configured
// install directory (for other programs linking splice::formats).
std::vector<std::string> module_dirs() {
    std::vector<std::string> c;
    auto add = [&c](std::string dir) {
        for (const auto& p : c)
            if (p == dir) return;
        c.push_back(std::move(dir));
    };
    if (const char* env = std::getenv("SPLICE_GRAPHICS_MODULE"); env && *env) {
        std::string e = env;
        struct stat st{};
        if (stat(env, &st) != 0 || !S_ISDIR(st.st_mode)) {
            auto slash = e.rfind('/');
            e = slash == std::string::npos ? "." : e.substr(0, slash);
        }
        add(e);
    }
    std::string dir = exe_dir();
    add(dir);
    add(dir + "/" SPLICE_MODULE_RELDIR);
#ifdef SPLICE_MODULE_DIR
    add(SPLICE_MODULE_DIR);
#endif
    return c;
}

struct Module {
    void* handle;
    std::string path;
};

// The first candidate that dlopen()s; Error(70) naming every path tried and why.
// The modules are linked with -z now, so one whose libraries lack a symbol it
// calls fails here, with this message, rather than in the middle of a drawing.
// RTLD_LAZY for the rest: the libraries the module pulls in (Cairo's X11 and
// xcb stack) bind their own functions on first call, as they do in any
// program, instead of all at load (1.5 M of a 10-point render's 13.6 M
// instructions went to binding functions of theirs that are never called).
Module open_module(const ModuleSpec& spec) {
    // Once per process, at the first module's load (setenv is not thread-safe:
    // render -j may load two modules at once).
    static std::once_flag isolated;
    std::call_once(isolated, isolate_glib);
    std::string errors;
    for (const auto& dir : module_dirs()) {
        std::string path = dir + "/" + spec.file;
        if (void* h = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL)) return {h, path};
        const char* e = dlerror();
        std::string why = e ? e : "cannot be loaded";
        // dlerror() usually starts with the path; say it once.
        if (why.rfind(path + ": ", 0) == 0) why.erase(0, path.size() + 2);
        errors += (errors.empty() ? "" : "; ") + path + " (" + why + ")";
    }
    throw Error(kExitSoftware, std::string("cannot load the graphics module ") + spec.file + " (" + spec.needed_by +
                                   "); tried " + errors +
                                   "; set SPLICE_GRAPHICS_MODULE to the directory that holds it");
}

// The modules a program carries in itself. The splice binary links the Cairo
// and PNG modules' objects in, with their libraries' static archives
// (cmd/CMakeLists.txt, SPLICE_BUILTIN_GRAPHICS): a render of a curve or a
// compare then maps no shared library at all. Weak references: in any other
// program linking splice::formats they are null and the modules are dlopen()ed.
}  // namespace
}  // namespace splice::formats
#pragma weak splice_cairo_v1
#pragma weak splice_cairo_versions
#pragma weak splice_png_v1
#pragma weak splice_png_versions
namespace splice::formats {
namespace {

struct Builtin {
    const void* table;
    const char* (*versions)();
};
Builtin builtin(const ModuleSpec& spec) {
    if (&spec == &kCairo && splice_cairo_v1 && splice_cairo_versions) return {splice_cairo_v1(), splice_cairo_versions};
    if (&spec == &kPng && splice_png_v1 && splice_png_versions) return {splice_png_v1(), splice_png_versions};
    return {nullptr, nullptr};
}

// "built into /usr/bin/splice": where --version says a built-in module lives.
std::string builtin_path() {
    std::string p = exe_path();
    return "built into " + (p.empty() ? std::string("splice") : p);
}

template <class Table>
const Table* load(const ModuleSpec& spec) {
    if (Builtin b = builtin(spec); b.table) {
        const auto* t = static_cast<const Table*>(b.table);
        if (t->version != spec.version || t->size != spec.size)
            throw Error(kExitSoftware, builtin_path() + ": " + spec.file + " of another version (rebuild splice)");
        return t;
    }
    Module m = open_module(spec);
    using Entry = const Table* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(m.handle, spec.table));
    const Table* t = entry ? entry() : nullptr;
    if (!t || t->version != spec.version || t->size != spec.size)
        throw Error(kExitSoftware, m.path + ": not a splice graphics module of this version (rebuild splice)");
    return t;
}

// Each module once per process, on its first call (thread-safe; a failed
// load throws, and the next call tries again).
template <class Table>
const Table& module(const ModuleSpec& spec) {
    static std::once_flag once;
    static const Table* table = nullptr;
    std::call_once(once, [&] { table = load<Table>(spec); });
    return *table;
}
const gm::PngTable& png_module() { return module<gm::PngTable>(kPng); }
const gm::CairoTable& cairo_module() { return module<gm::CairoTable>(kCairo); }
const gm::RsvgTable& rsvg_module() { return module<gm::RsvgTable>(kRsvg); }
const gm::PopplerTable& poppler_module() { return module<gm::PopplerTable>(kPoppler); }

// One module's libraries, from its versions symbol (any table version).
GraphicsModuleVersions module_versions(const ModuleSpec& spec) {
    if (Builtin b = builtin(spec); b.versions) return {spec.file, builtin_path(), b.versions()};
    Module m = open_module(spec);
    using Entry = const char* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(m.handle, spec.versions));
    if (!entry) throw Error(kExitSoftware, m.path + ": not a splice graphics module of this version (rebuild splice)");
    return {spec.file, m.path, entry()};
}

// The modules in the order of the made-with line: "cairo …, librsvg …, poppler …, libpng …, libdeflate …".
constexpr const ModuleSpec* kAll[] = {&kCairo, &kRsvg, &kPoppler, &kPng};

// The made-with line: each drawing module's own library (the first of its
// list), then the PNG module's libraries.
std::string made_with(const std::vector<GraphicsModuleVersions>& modules) {
    std::string v;
    for (const auto& m : modules) {
        std::string own = m.file == std::string(kPng.file) ? m.libraries : m.libraries.substr(0, m.libraries.find(", "));
        v += (v.empty() ? "" : ", ") + own;
    }
    return v;
}

// graphics()'s table: each entry loads its module on first use (an Error(70)
// naming the paths tried when it cannot), then calls it.
GraphicsStatus facade_render_scene(const Scene& s, const RenderTarget& t, std::string& b) {
    return cairo_module().render_scene(s, t, b);
}
GraphicsStatus facade_svg_size(const std::string& d, const std::string& n, const RenderTarget& t, VectorSize& v) {
    return rsvg_module().svg_size(d, n, t, v);
}
GraphicsStatus facade_render_svg(const std::string& d, const std::string& n, const RenderTarget& t, std::string& b) {
    return rsvg_module().render_svg(d, n, t, b);
}
GraphicsStatus facade_pdf_size(const std::string& d, const std::string& n, double dpi, VectorSize& v) {
    return poppler_module().pdf_size(d, n, dpi, v);
}
GraphicsStatus facade_render_pdf(const std::string& d, const std::string& n, const RenderTarget& t, std::string& b) {
    return poppler_module().render_pdf(d, n, t, b);
}
GraphicsStatus facade_decode_png(const std::string& d, const std::string& n, long long max, Image& im) {
    return png_module().decode_png(d, n, max, im);
}
GraphicsStatus facade_encode_png(const Image& im, double dpi, std::string& b) {
    return png_module().encode_png(im, dpi, b);
}
const char* facade_versions() {
    static std::once_flag once;
    static std::string v;
    std::call_once(once, [] { v = graphics_versions().libraries; });
    return v.c_str();
}
GraphicsStatus facade_join_pdf(const std::vector<std::string>& p, long long epoch, std::string& b) {
    return poppler_module().join_pdf(p, epoch, b);
}

constexpr GraphicsApi kFacade = {
    kGraphicsApiVersion, sizeof(GraphicsApi), facade_render_scene, facade_svg_size, facade_render_svg,
    facade_pdf_size,     facade_render_pdf,   facade_decode_png,   facade_encode_png, facade_versions,
    facade_join_pdf,
};

void check(const GraphicsStatus& s) {
    if (s.code != 0 && s.setting) throw SettingError(s.code, s.message, *s.setting);
    if (s.code != 0) throw Error(s.code, s.message);
}

}  // namespace

void check_drawable(const RenderTarget& t, const Frame& view, const std::string& name) {
    const std::string cannot = name + ": cannot draw: ";
    const std::string dpi = number_string(t.dpi);
    // Cairo inverts every transformation it is given: a scale k is usable
    // when k is finite and k² neither underflows to 0 nor overflows.
    auto usable = [](double k) { return std::isfinite(k) && k > 0 && std::isfinite(k * k) && k * k > 0; };
    bool page = t.format == RenderFormat::pdf || t.format == RenderFormat::ps || t.format == RenderFormat::eps;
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

const GraphicsApi& graphics() { return kFacade; }

GraphicsVersions graphics_versions() {
    GraphicsVersions v;
    for (const ModuleSpec* spec : kAll) v.modules.push_back(module_versions(*spec));
    v.libraries = made_with(v.modules);
    return v;
}

std::string render_scene(const Scene& scene, const RenderTarget& target) {
    std::string b;
    check(kFacade.render_scene(scene, target, b));
    return b;
}
VectorSize svg_size(const std::string& data, const std::string& name, const RenderTarget& target) {
    VectorSize v;
    check(kFacade.svg_size(data, name, target, v));
    return v;
}
std::string render_svg(const std::string& data, const std::string& name, const RenderTarget& target) {
    std::string b;
    check(kFacade.render_svg(data, name, target, b));
    return b;
}
VectorSize pdf_size(const std::string& data, const std::string& name, double dpi) {
    VectorSize v;
    check(kFacade.pdf_size(data, name, dpi, v));
    return v;
}
std::string render_pdf(const std::string& data, const std::string& name, const RenderTarget& target) {
    std::string b;
    check(kFacade.render_pdf(data, name, target, b));
    return b;
}
Image decode_png(const std::string& data, const std::string& name, long long max_pixels) {
    Image im;
    check(kFacade.decode_png(data, name, max_pixels, im));
    return im;
}
std::string encode_png(const Image& image, double dpi) {
    std::string b;
    check(kFacade.encode_png(image, dpi, b));
    return b;
}
std::string join_pdf(const std::vector<std::string>& pdfs, long long source_date_epoch) {
    std::string b;
    check(kFacade.join_pdf(pdfs, source_date_epoch, b));
    return b;
}

}  // namespace splice::formats
