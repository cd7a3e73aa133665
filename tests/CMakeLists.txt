# One doctest executable per area; ctest runs each.
add_library(splice_test_main OBJECT test_main.cpp)
target_link_libraries(splice_test_main PUBLIC doctest::doctest)

function(add_splice_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE splice_test_main splice::formats doctest::doctest splice_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    SPLICE_BINARY="$<TARGET_FILE:splice>"
    SPLICE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

add_splice_test(unit_bezier unit/test_bezier.cpp)
add_splice_test(unit_basis unit/test_basis.cpp)
add_splice_test(unit_pts_reader unit/test_pts_reader.cpp)
add_splice_test(unit_writers unit/test_writers.cpp)
add_splice_test(unit_bases_more unit/test_bases_more.cpp)
add_splice_test(unit_pts_bases unit/test_pts_bases.cpp)
add_splice_test(unit_layering unit/test_layering.cpp)
add_splice_test(cli_convert cli/test_convert.cpp)
add_dependencies(cli_convert splice)
add_splice_test(cli_convert_bases cli/test_convert_bases.cpp)
add_dependencies(cli_convert_bases splice)
