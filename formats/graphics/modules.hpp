// The two graphics modules and their loader (internal: shared by the modules
// and module_loader.cpp; not installed). librsvg and poppler bring GLib, GIO,
// Pango, HarfBuzz and fontconfig (about 50 libraries): they live in shared
// modules, each loaded with dlopen() the first time a call needs it, so that
// no other command maps any of them:
//
//   libsplice-rsvg.so     svg_size, render_svg (SVG input)          rsvg.cpp
//   libsplice-poppler.so  pdf_size, render_pdf, join_pdf (PDF)      poppler.cpp
//
// Each draws with the shared Cairo its library brings, on the surfaces of
// surface.cpp, and writes PNG through tiles.cpp and png_encode.cpp: the same
// code as the splice binary's, compiled into each module.
//
// Each module exports two C symbols: splice_<name>_v1, its table (its
// `version` and `size` checked when loaded), and splice_<name>_versions, the
// libraries it runs with (own library first: "librsvg 2.54.7, cairo 1.16.0,
// libdeflate 1.14"), read by `splice --version` even from a module whose
// table is of another version. Every entry catches its own exceptions and
// reports failure as a GraphicsStatus (guarded.hpp): a module has its own
// libstdc++, and no exception crosses into the binary.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <splice/formats/graphics.hpp>

#include "guarded.hpp"

namespace splice::formats::graphics {

struct RsvgTable {
    int version;
    std::size_t size;
    GraphicsStatus (*svg_size)(const std::string& data, const std::string& name, const RenderTarget& target,
                               VectorSize& size);
    GraphicsStatus (*render_svg)(const std::string& data, const std::string& name, const RenderTarget& target,
                                 std::string& bytes);
};
constexpr int kRsvgTableVersion = 2;  // 2: RenderTarget has export_id, stylesheet, page

struct PopplerTable {
    int version;
    std::size_t size;
    GraphicsStatus (*pdf_size)(const std::string& data, const std::string& name, double dpi, VectorSize& size);
    GraphicsStatus (*render_pdf)(const std::string& data, const std::string& name, const RenderTarget& target,
                                 std::string& bytes);
    GraphicsStatus (*join_pdf)(const std::vector<std::string>& pdfs, long long source_date_epoch, std::string& bytes);
};
constexpr int kPopplerTableVersion = 2;  // 2: RenderTarget grew (export_id, stylesheet, page)

// The loader (module_loader.cpp). Each module is loaded once per process, on
// its first call (thread-safe; a failed load throws, and the next call tries
// again); Error(70) naming every path tried when it cannot be (graphics.hpp
// says where it looks).
const RsvgTable& rsvg_module();
const PopplerTable& poppler_module();
// A module's file, path and libraries, from its versions symbol (loads it).
GraphicsModuleVersions rsvg_versions();
GraphicsModuleVersions poppler_versions();

}  // namespace splice::formats::graphics

#define SPLICE_MODULE_EXPORT extern "C" __attribute__((visibility("default")))

// The entries (defined by each module).
SPLICE_MODULE_EXPORT const splice::formats::graphics::RsvgTable* splice_rsvg_v1();
SPLICE_MODULE_EXPORT const char* splice_rsvg_versions();
SPLICE_MODULE_EXPORT const splice::formats::graphics::PopplerTable* splice_poppler_v1();
SPLICE_MODULE_EXPORT const char* splice_poppler_versions();
