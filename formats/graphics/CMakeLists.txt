# The graphics code (graphics.hpp; docs/graphics.md). One deployment:
#
#   into splice::formats, called directly      Cairo, FreeType, libpng, libdeflate
#     graphics.cpp       graphics.hpp's calls
#     draw_scene.cpp, stroke.cpp   scenes drawn with Cairo
#     png_decode.cpp     the PNG reader
#     module_loader.cpp  dlopen() of the two modules below
#   into splice::formats and into both modules (splice_graphics_shared, PIC)
#     surface.cpp        vector pages (PDF, PS, EPS, SVG)
#     tiles.cpp          every PNG Cairo draws (in bands where exact)
#     png_encode.cpp, deflate_parts.cpp, inflate_walk.cpp   the PNG writer
#   modules, dlopen()ed on first need (modules.hpp), built next to the binary
#     libsplice-rsvg.so     rsvg.cpp     librsvg (GLib, GIO, …), Cairo
#     libsplice-poppler.so  poppler.cpp  poppler-glib, Cairo
#
# splice::formats links the graphics libraries shared; the splice binary links
# their static archives instead where SPLICE_STATIC_GRAPHICS finds them
# (cmd/CMakeLists.txt): the same code, another link line.
# GLOBAL: the tests that include the internal headers link it too.
pkg_check_modules(SPLICE_GRAPHICS_LIBS REQUIRED IMPORTED_TARGET GLOBAL
  cairo cairo-ft cairo-pdf cairo-ps cairo-svg freetype2 fontconfig libpng libdeflate)
pkg_check_modules(RSVG_MODULE_DEPS REQUIRED IMPORTED_TARGET GLOBAL librsvg-2.0)  # GLOBAL: unit_tiles links it
pkg_check_modules(POPPLER_MODULE_DEPS REQUIRED IMPORTED_TARGET poppler-glib)

add_library(splice_graphics_shared OBJECT
  surface.cpp tiles.cpp png_encode.cpp deflate_parts.cpp inflate_walk.cpp)
set_target_properties(splice_graphics_shared PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_compile_features(splice_graphics_shared PUBLIC cxx_std_20)
# Headers only from formats/ and lib/ (the structs of the boundary); no code.
target_include_directories(splice_graphics_shared PUBLIC
  ${PROJECT_SOURCE_DIR}/formats/include ${PROJECT_SOURCE_DIR}/lib/include)
target_link_libraries(splice_graphics_shared PUBLIC PkgConfig::SPLICE_GRAPHICS_LIBS PRIVATE splice_warnings)

target_sources(splice_formats PRIVATE
  graphics.cpp draw_scene.cpp stroke.cpp png_decode.cpp module_loader.cpp
  $<TARGET_OBJECTS:splice_graphics_shared>)
target_link_libraries(splice_formats PRIVATE PkgConfig::SPLICE_GRAPHICS_LIBS ${CMAKE_DL_LIBS})

# Installed in LIBDIR/splice/, a private directory (dlopen()ed modules, no
# soname, no headers). Their dependencies outside the system directories stay
# found (the link path as RPATH). librsvg (HarfBuzz) and poppler load
# libstdc++.so themselves: the modules link it shared.
function(splice_graphics_module target file)
  add_library(${target} MODULE ${ARGN})
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${file}
    PREFIX lib
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
    INSTALL_RPATH_USE_LINK_PATH ON
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  target_link_libraries(${target} PRIVATE splice_graphics_shared splice_warnings)
  # -z now: the module's own symbols are bound when it loads, so a librsvg
  # without a function splice calls fails the dlopen() with the loader's
  # message; the loader asks for RTLD_LAZY, so the libraries below the module
  # (X11, xcb, …) bind their functions on first call as in any program
  # (module_loader.cpp).
  target_link_options(${target} PRIVATE -Wl,--as-needed -Wl,-O1 -Wl,-z,now)
  if(NOT SPLICE_FUZZ)
    # clang's sanitizer runtimes live in the executable, so a fuzz build's module
    # has undefined sanitizer symbols by design; everywhere else none are allowed.
    target_link_options(${target} PRIVATE -Wl,--no-undefined)
  endif()
  install(TARGETS ${target} LIBRARY DESTINATION ${SPLICE_MODULE_INSTALL_DIR})
endfunction()

splice_graphics_module(splice_rsvg_module splice-rsvg rsvg.cpp)
target_link_libraries(splice_rsvg_module PRIVATE PkgConfig::RSVG_MODULE_DEPS)

splice_graphics_module(splice_poppler_module splice-poppler poppler.cpp)
target_link_libraries(splice_poppler_module PRIVATE PkgConfig::POPPLER_MODULE_DEPS)

# The modules render and golden may load: what the tests and the binary depend on.
add_custom_target(splice_graphics)
add_dependencies(splice_graphics splice_rsvg_module splice_poppler_module)
