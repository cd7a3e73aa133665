# A program using an installed splice through its CMake package:
#   cmake -S examples/library -B build-example -DCMAKE_PREFIX_PATH=/usr/local
#   cmake --build build-example && printf '0 0\n1 2\n3 1\n4 3\n' | build-example/catmull_rom
cmake_minimum_required(VERSION 3.21)
project(splice_library_example LANGUAGES CXX)

find_package(splice 0.2 REQUIRED)

add_executable(catmull_rom main.cpp)
# curves: the conversion; formats: the shortest round-tripping number format.
target_link_libraries(catmull_rom PRIVATE splice::curves splice::formats)
