add_executable(splice
  main.cpp
  convert.cpp
  sample.cpp
  info.cpp
  flatten.cpp
  distance.cpp
)
target_link_libraries(splice PRIVATE splice::formats CLI11::CLI11 splice_warnings)
set_target_properties(splice PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
