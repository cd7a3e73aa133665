# splice::formats — readers and writers. Text formats here link nothing but
# lib/, so `splice convert` starts like a bare C++ process; the Cairo and
# librsvg back ends live behind their own boundary.
add_library(splice_formats STATIC
  src/document.cpp
  src/errors.cpp
  src/input.cpp
  src/number.cpp
  src/output.cpp
  src/pts_reader.cpp
  src/report.cpp
  src/shapes.cpp
  src/writers.cpp
)
add_library(splice::formats ALIAS splice_formats)
target_include_directories(splice_formats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(splice_formats PUBLIC splice::curves PRIVATE splice_warnings)
