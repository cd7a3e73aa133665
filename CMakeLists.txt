# 3.21: PROJECT_IS_TOP_LEVEL (the default of SPLICE_BUILD_TESTS). Debian 12 ships 3.25.
cmake_minimum_required(VERSION 3.21)
project(splice VERSION 0.2.0 LANGUAGES CXX)

# Build type: Release unless told otherwise (the Makefile passes it too).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# C++20 is a usage requirement of the targets (target_compile_features in
# lib/, formats/, cmd/ and tests/), not a global setting; no GNU extensions.
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# ccache, when installed, makes repeated and parallel-worktree builds cheap; the
# build does not need it (CI's clean machine has none). SPLICE_CCACHE=OFF opts out.
option(SPLICE_CCACHE "Compile through ccache when it is installed" ON)
if(SPLICE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(SPLICE_CCACHE_PROGRAM ccache)
  if(SPLICE_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${SPLICE_CCACHE_PROGRAM})
  endif()
endif()

option(SPLICE_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(SPLICE_WERROR "Treat warnings as errors" OFF)
option(SPLICE_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPLICE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(SPLICE_BUILD_BENCH "Build the benchmarks in bench/ (`make bench` turns it on)" OFF)
# How the splice binary is linked (cmd/CMakeLists.txt; docs/graphics.md): the
# same code in every build, these only change its link line, for start-up.
option(SPLICE_STATIC_GRAPHICS
  "Link the splice binary with the static archives of Cairo, pixman, fontconfig, FreeType, libpng, zlib, expat, brotli and libdeflate (the shared libraries when one is missing)" ON)
option(SPLICE_STATIC_LIBSTDCXX
  "Link the splice binary with -static-libstdc++ and pugixml's archive (not in sanitizer or fuzz builds)" ON)
option(SPLICE_NO_PIE "Link the splice binary without PIE, with static libstdc++ only" ON)

if(SPLICE_FUZZ)
  # Coverage instrumentation and sanitizers everywhere; fuzz targets add libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
elseif(SPLICE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

add_library(splice_warnings INTERFACE)
target_compile_options(splice_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)
# GCC 12 warns -Wrestrict inside libstdc++'s own std::string concatenation at -O2
# (a false positive, GCC bug 105329, fixed in GCC 13): off there, so a build with
# warnings as errors (.ci/run) fails only on warnings about our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(splice_warnings INTERFACE -Wno-restrict)
endif()
if(SPLICE_WERROR)
  target_compile_options(splice_warnings INTERFACE -Werror)
endif()

# Debian packages: libcairo2-dev librsvg2-dev libcli11-dev doctest-dev libpugixml-dev (see the Makefile).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0)
find_package(CLI11 CONFIG REQUIRED)
find_package(pugixml REQUIRED)  # libpugixml-dev: SVG input
find_package(fmt 9 CONFIG REQUIRED)  # libfmt-dev: Dragonbox digits for shortest numbers (header-only)

# Install directories (bin, lib, include, share/man, ...): used by the install rules of every directory.
include(GNUInstallDirs)

add_subdirectory(lib)
add_subdirectory(formats)
add_subdirectory(cmd)
if(SPLICE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(SPLICE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(SPLICE_BUILD_TESTS)
  find_package(doctest CONFIG REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

# --- Install: the CMake package and pkg-config ---------------------------------
# The targets install themselves (lib/, formats/, formats/graphics/, cmd/);
# here the package users find them with: find_package(splice) giving
# splice::curves and splice::formats, and splice.pc. See docs/install.md.
include(CMakePackageConfigHelpers)
set(SPLICE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/splice)
install(EXPORT spliceTargets NAMESPACE splice:: DESTINATION ${SPLICE_CMAKE_DIR})
configure_package_config_file(cmake/spliceConfig.cmake.in ${PROJECT_BINARY_DIR}/spliceConfig.cmake
  INSTALL_DESTINATION ${SPLICE_CMAKE_DIR})
# 0.x: a new minor version may change the API, so only the same minor matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/spliceConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/spliceConfig.cmake ${PROJECT_BINARY_DIR}/spliceConfigVersion.cmake
  DESTINATION ${SPLICE_CMAKE_DIR})
# pkg-config: the prefix found from the .pc file's own place (${pcfiledir}), so
# `cmake --install --prefix` elsewhere stays right.
file(RELATIVE_PATH SPLICE_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
configure_file(cmake/splice.pc.in ${PROJECT_BINARY_DIR}/splice.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/splice.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The reference (docs/, linked from the README and named by the man page) in
# share/doc/splice, laid out as in the repository so the README's links hold.
install(FILES README.md CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")
