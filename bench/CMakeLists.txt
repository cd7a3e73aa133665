# Benchmarks: speed is measured here, never by tests. `make bench` runs them.
add_executable(splice_bench_path path_data_bench.cpp)
target_link_libraries(splice_bench_path PRIVATE splice::formats splice_warnings)
set_target_properties(splice_bench_path PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Benchmarks (run by `make bench` through bench/run); never part of the tests.
add_executable(flatten_bench flatten_bench.cpp)
target_link_libraries(flatten_bench PRIVATE splice::curves splice_warnings)
# splice fit against npm fit-curve and paper.js (bench/fit_compare): corpus and measure.
add_executable(fit_bench fit_bench.cpp)
target_link_libraries(fit_bench PRIVATE splice::curves splice_warnings)
set_target_properties(fit_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
find_package(Freetype QUIET)
if(FREETYPE_FOUND)
  target_link_libraries(fit_bench PRIVATE Freetype::Freetype)
  target_compile_definitions(fit_bench PRIVATE SPLICE_BENCH_FREETYPE)
endif()
# PNG writers and readers side by side (splice::formats' codec, and libspng, libpng).
pkg_check_modules(PNG_BENCH_DEPS REQUIRED IMPORTED_TARGET spng libpng)
add_executable(png_bench png_bench.cpp)
target_link_libraries(png_bench PRIVATE splice::formats PkgConfig::PNG_BENCH_DEPS splice_warnings)
