# splice::formats — readers and writers. It links lib/, pugixml (the SVG
# reader's XML parser) and libfmt's header-only Dragonbox (number.cpp), and no
# graphics library, so `splice convert` starts
# without Cairo, librsvg, GLib or fontconfig; those back ends live in the
# graphics module (graphics/), loaded at run time by render, compare and golden.
add_library(splice_formats STATIC
  src/color.cpp
  src/curve_driver.cpp
  src/document.cpp
  src/depfile.cpp
  src/graphics_loader.cpp
  src/image_diff.cpp
  src/scene.cpp
  src/errors.cpp
  src/files.cpp
  src/input.cpp
  src/number.cpp
  src/output.cpp
  src/path_data.cpp
  src/pts_reader.cpp
  src/svg_document.cpp
  src/svg_reader.cpp
  src/svg_rewrite.cpp
  src/svg_shapes.cpp
  src/svg_sinks.cpp
  src/svg_values.cpp
  src/svg_walk.cpp
  src/text.cpp
  src/report.cpp
  src/shapes.cpp
  src/writers.cpp
  src/bezier_reader.cpp
  src/reports.cpp
  src/xml_prepare.cpp  # one reading of XML for pugixml and librsvg
)
add_library(splice::formats ALIAS splice_formats)
# Dragonbox's full power-of-ten table: fewer instructions per number than the compressed one.
set_source_files_properties(src/number.cpp PROPERTIES COMPILE_DEFINITIONS FMT_USE_FULL_CACHE_DRAGONBOX=1)
target_include_directories(splice_formats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(splice_formats PUBLIC cxx_std_20)
target_link_libraries(splice_formats PUBLIC splice::curves PRIVATE pugixml::pugixml fmt::fmt-header-only splice_warnings)

add_subdirectory(graphics)
