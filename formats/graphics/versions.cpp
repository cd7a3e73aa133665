// The versions of the graphics libraries the module runs with: the ones the
// dynamic linker loaded (cairo_version_string, librsvg's rsvg_*_version
// variables, poppler_get_version, png_get_libpng_ver; libdeflate has no run-time
// version, so its header's), not the headers it was
// compiled against, so `splice --version` and golden's made-with line say
// what actually draws. Its own C symbol, looked up by name: `--version` reads
// it even from a module whose function table is of another version.
#include <cairo.h>
#include <librsvg/rsvg.h>
#include <poppler.h>

#include <string>

#include "png_codec.hpp"

extern "C" __attribute__((visibility("default"))) const char* splice_graphics_versions() {
    static const std::string v = std::string("cairo ") + cairo_version_string() + ", librsvg " +
                                 std::to_string(rsvg_major_version) + "." + std::to_string(rsvg_minor_version) + "." +
                                 std::to_string(rsvg_micro_version) + ", poppler " + poppler_get_version() +
                                 ", " + splice::formats::png::versions();  // libpng (run time), libdeflate
    return v.c_str();
}
