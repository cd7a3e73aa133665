# splice::formats — readers and writers, and the graphics calls (graphics/,
# which adds its sources here). It links lib/, pugixml (the SVG reader's XML
# parser), libfmt's header-only Dragonbox (number.cpp), Cairo, FreeType, libpng
# and libdeflate; librsvg and poppler are never linked: they live in the two
# graphics modules, loaded at run time for SVG and PDF input only.
add_library(splice_formats STATIC
  src/color.cpp
  src/length.cpp
  src/curve_driver.cpp
  src/document.cpp
  src/depfile.cpp
  src/image_diff.cpp
  src/scene.cpp
  src/axes.cpp
  src/canvas.cpp
  src/figure.cpp
  src/errors.cpp
  src/files.cpp
  src/input.cpp
  src/include_files.cpp
  src/include_system.cpp
  src/number.cpp
  src/output.cpp
  src/path_data.cpp
  src/min_path.cpp
  src/pts_reader.cpp
  src/pts_figure.cpp
  src/pts_directives.cpp
  src/handler_thread.cpp
  src/text.cpp
  src/verbose_report.cpp
  src/shapes.cpp
  src/writers.cpp
  src/tikz.cpp  # render -f tikz: the Scene as TeX
  src/bezier_reader.cpp
  src/analysis_writers.cpp
  src/animation_writers.cpp
  src/line_index.cpp
  # SVG input, one file per seam (svg_internal.hpp is what they share)
  src/svg/xml_prepare.cpp  # one reading of XML for pugixml and librsvg
  src/svg/svg_document.cpp
  src/svg/svg_values.cpp
  src/svg/svg_geometry.cpp
  src/svg/svg_shapes.cpp
  src/svg/svg_sinks.cpp
  src/svg/svg_reader.cpp
  src/svg/svg_rewrite.cpp
  src/svg/svg_short.cpp
  src/svg/svg_short_tree.cpp
  src/svg/svg_images.cpp
)
add_library(splice::formats ALIAS splice_formats)
# Dragonbox's full power-of-ten table: fewer instructions per number than the compressed one.
set_source_files_properties(src/number.cpp PROPERTIES COMPILE_DEFINITIONS FMT_USE_FULL_CACHE_DRAGONBOX=1)
target_include_directories(splice_formats PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(splice_formats PUBLIC cxx_std_20)
# fmt is header-only (compiled into number.cpp) and the warning flags are this
# build's own: neither is a dependency of the installed static library. pugixml is
# (libpugixml.so at link time): the CMake package finds it, splice.pc requires it.
target_link_libraries(splice_formats PUBLIC splice::curves
  PRIVATE pugixml::pugixml $<BUILD_INTERFACE:fmt::fmt-header-only> $<BUILD_INTERFACE:splice_warnings>)

# Where the graphics modules are installed, and where the loader looks for them:
# SPLICE_MODULE_RELDIR from the binary's own directory (/proc/self/exe), so an
# installed tree works wherever it is moved or installed to (`cmake --install
# --prefix`); the configured absolute directory as the last resort (programs
# linking splice::formats live in other directories).
set(SPLICE_MODULE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/splice)
file(RELATIVE_PATH SPLICE_MODULE_RELDIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/splice)
set(SPLICE_MODULE_DEFINITIONS
  SPLICE_MODULE_RELDIR="${SPLICE_MODULE_RELDIR}" SPLICE_MODULE_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/splice")
set(SPLICE_MODULE_DEFINITIONS ${SPLICE_MODULE_DEFINITIONS} PARENT_SCOPE)  # cmd/generate.cpp: the man page's FILES
set_property(SOURCE graphics/module_loader.cpp APPEND PROPERTY COMPILE_DEFINITIONS ${SPLICE_MODULE_DEFINITIONS})

set_target_properties(splice_formats PROPERTIES OUTPUT_NAME splice-formats EXPORT_NAME formats)
install(TARGETS splice_formats EXPORT spliceTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/splice DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")

add_subdirectory(graphics)
