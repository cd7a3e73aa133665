# libsplice-graphics.so — Cairo, librsvg, poppler, FreeType and libpng behind
# one dlopen()ed boundary (see formats/include/splice/formats/graphics.hpp),
# built next to the splice binary, where the loader looks for it.
pkg_check_modules(GRAPHICS_DEPS REQUIRED IMPORTED_TARGET cairo cairo-ft cairo-pdf cairo-ps cairo-svg
                  librsvg-2.0 poppler-glib freetype2 libpng)
add_library(splice_graphics MODULE graphics.cpp)
set_target_properties(splice_graphics PROPERTIES
  OUTPUT_NAME splice-graphics
  PREFIX lib
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
# Headers only from formats/ and lib/ (the structs of the boundary); no code.
target_include_directories(splice_graphics PRIVATE
  ${PROJECT_SOURCE_DIR}/formats/include ${PROJECT_SOURCE_DIR}/lib/include)
target_link_libraries(splice_graphics PRIVATE PkgConfig::GRAPHICS_DEPS splice_warnings)
target_link_options(splice_graphics PRIVATE -Wl,--as-needed)
if(NOT SPLICE_FUZZ)
  # clang's sanitizer runtimes live in the executable, so a fuzz build's module
  # has undefined sanitizer symbols by design; everywhere else none are allowed.
  target_link_options(splice_graphics PRIVATE -Wl,--no-undefined)
endif()
