# splice::curves — the curve mathematics. No I/O, no graphics libraries.
add_library(splice_curves STATIC
  src/arc.cpp
  src/basis.cpp
  src/circle.cpp
  src/converters.cpp
  src/fit.cpp
  src/interpolate.cpp
  src/nurbs.cpp
  src/rational.cpp
  src/bezier.cpp
  src/cubic_bezier.cpp
  src/frame.cpp
  src/overlay.cpp
)
add_library(splice::curves ALIAS splice_curves)
target_include_directories(splice_curves PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(splice_curves PUBLIC cxx_std_20)  # its headers are C++20, so are its users
target_link_libraries(splice_curves PRIVATE splice_warnings)
target_sources(splice_curves PRIVATE src/analysis.cpp src/flatten.cpp src/distance.cpp)
target_sources(splice_curves PRIVATE src/offset.cpp)
