# libFuzzer targets (configure with CXX=clang++ -DSPLICE_FUZZ=ON; `make fuzz`).
# Each target is one file defining LLVMFuzzerTestOneInput; its seed corpus is
# tests/fuzz/corpus/<name>/ and is replayed by ctest in the normal build.
function(add_splice_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE splice::formats)
endfunction()

add_splice_fuzzer(pts)
add_splice_fuzzer(path_data)
add_splice_fuzzer(svg)
add_splice_fuzzer(png)  # the PNG decoder is splice::formats' own (formats/graphics/png_decode.cpp)
add_splice_fuzzer(xml_prepare)
add_splice_fuzzer(depfile)  # the make rules of --depfile, read back as make reads them
add_splice_fuzzer(include_files)  # include resolution over a fake file system
