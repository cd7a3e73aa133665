# Benchmarks: speed is measured here, never by tests. `make bench` runs them.
add_executable(splice_bench_path path_data_bench.cpp)
target_link_libraries(splice_bench_path PRIVATE splice::formats splice_warnings)
set_target_properties(splice_bench_path PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Benchmarks (run by `make bench` through bench/run); never part of the tests.
add_executable(flatten_bench flatten_bench.cpp)
target_link_libraries(flatten_bench PRIVATE splice::curves splice_warnings)
# PNG writers and readers side by side (the graphics module's codec linked in, and libspng, libpng).
pkg_check_modules(PNG_BENCH_DEPS REQUIRED IMPORTED_TARGET spng libpng)
add_executable(png_bench png_bench.cpp)
target_link_libraries(png_bench PRIVATE splice_graphics_objects PkgConfig::PNG_BENCH_DEPS splice_warnings)
