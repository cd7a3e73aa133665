add_executable(splice
  main.cpp
  curve_options.cpp
  compare.cpp
  convert.cpp
  golden.cpp
  golden_runner.cpp
  spawn.cpp
  render.cpp
  render_options.cpp
  sample.cpp
  info.cpp
  flatten.cpp
  distance.cpp
  offset.cpp
)
target_compile_features(splice PRIVATE cxx_std_20)
target_link_libraries(splice PRIVATE splice::formats CLI11::CLI11 splice_warnings)
# The version lives once, in the top-level project(); --version prints it.
target_compile_definitions(splice PRIVATE SPLICE_VERSION="${PROJECT_VERSION}")
set_target_properties(splice PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# render/compare/golden load libsplice-graphics.so at run time; build it with the binary.
add_dependencies(splice splice_graphics)
