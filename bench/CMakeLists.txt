# Benchmarks (run by `make bench` through bench/run); never part of the tests.
add_executable(flatten_bench flatten_bench.cpp)
target_link_libraries(flatten_bench PRIVATE splice::curves splice_warnings)
