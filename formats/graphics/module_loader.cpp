// Loads the two graphics modules (modules.hpp), each on first need. The
// system headers are included at file scope, outside `namespace splice`.
#include <dlfcn.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <mutex>
#include <string>
#include <vector>

#include <splice/formats/errors.hpp>
#include <splice/formats/graphics.hpp>

#include "modules.hpp"

namespace splice::formats::graphics {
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

// One module: its file, its symbols, its table's version and size, and who needs it.
struct ModuleSpec {
    const char* file;
    const char* table;
    const char* versions;
    int version;
    std::size_t size;
    const char* needed_by;
};

constexpr ModuleSpec kRsvg{"libsplice-rsvg.so", "splice_rsvg_v1", "splice_rsvg_versions", kRsvgTableVersion,
                           sizeof(RsvgTable), "render needs it for SVG input"};
constexpr ModuleSpec kPoppler{"libsplice-poppler.so", "splice_poppler_v1", "splice_poppler_versions",
                              kPopplerTableVersion, sizeof(PopplerTable),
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
// xcb stack among them) bind their own functions on first call, as they do in
// any program, instead of binding at load the many that are never called.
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

template <class Table>
const Table* load(const ModuleSpec& spec) {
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

// One module's libraries, from its versions symbol (any table version).
GraphicsModuleVersions module_versions(const ModuleSpec& spec) {
    Module m = open_module(spec);
    using Entry = const char* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(m.handle, spec.versions));
    if (!entry) throw Error(kExitSoftware, m.path + ": not a splice graphics module of this version (rebuild splice)");
    return {spec.file, m.path, entry()};
}

}  // namespace

const RsvgTable& rsvg_module() { return module<RsvgTable>(kRsvg); }
const PopplerTable& poppler_module() { return module<PopplerTable>(kPoppler); }
GraphicsModuleVersions rsvg_versions() { return module_versions(kRsvg); }
GraphicsModuleVersions poppler_versions() { return module_versions(kPoppler); }

}  // namespace splice::formats::graphics
