# splice::curves — the curve mathematics. No I/O, no graphics libraries.
add_library(splice_curves STATIC
  src/analysis.cpp
  src/animation.cpp
  src/arc.cpp
  src/basis.cpp
  src/bezier.cpp
  src/circle.cpp
  src/converters.cpp
  src/cubic_bezier.cpp
  src/distance.cpp
  src/fit_curve.cpp
  src/fit_points.cpp
  src/fit_points/greedy.cpp
  src/fit_points/one_cubic.cpp
  src/fit_points/polyline.cpp
  src/fit_points/spline.cpp
  src/flatten.cpp
  src/flatten_optimal.cpp
  src/frame.cpp
  src/interpolate.cpp
  src/nurbs.cpp
  src/offset/cubic.cpp
  src/offset/loops.cpp
  src/offset/stroke.cpp
  src/overlay.cpp
  src/quantize.cpp
  src/rational.cpp
)
add_library(splice::curves ALIAS splice_curves)
target_include_directories(splice_curves PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(splice_curves PUBLIC cxx_std_20)  # its headers are C++20, so are its users
# The warning flags are this build's business: not exported to users of the installed library.
target_link_libraries(splice_curves PRIVATE $<BUILD_INTERFACE:splice_warnings>)

# Installed as libsplice-curves.a, imported as splice::curves (find_package(splice), splice.pc).
set_target_properties(splice_curves PROPERTIES OUTPUT_NAME splice-curves EXPORT_NAME curves)
install(TARGETS splice_curves EXPORT spliceTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/splice DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
# flatten.cpp's and flatten_optimal.cpp's hot loops take square roots of values they know are not negative (or
# NaN, which they test for themselves) and never read errno: without errno, std::sqrt
# is one instruction instead of one plus a test and a call that is never taken.
set_source_files_properties(src/flatten.cpp src/flatten_optimal.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
