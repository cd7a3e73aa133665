# The tests, by room: unit tests of lib/, of formats/, of the graphics code and
# of cmd/; CLI tests through the real binary; rendering against librsvg and the
# golden images; fuzz corpora replayed; the gallery; packaging. One ctest per
# line below (`ctest -N` lists them), each file named after what it tests
# (unit/test_distance.cpp: lib/include/splice/distance.hpp, ctest unit_distance).
#
# Helpers, one per kind of test:
#   add_splice_test(NAME FILE…)        a doctest executable run as one ctest
#   add_splice_cli_test(NAME FILE…)    the same, built after the splice binary it runs
#   add_fuzz_replay(NAME)              a fuzz target replaying tests/fuzz/corpus/NAME
#   add_splice_script_test(NAME SHELL SCRIPT ARGS…)  a shell script of tests/ (ARGS not empty)

# ---- helpers -----------------------------------------------------------------

add_library(splice_test_main OBJECT test_main.cpp)
target_link_libraries(splice_test_main PUBLIC doctest::doctest)
target_compile_features(splice_test_main PUBLIC cxx_std_20)

# A doctest executable linked like every test (no ctest entry of its own).
function(add_splice_test_executable name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE splice_test_main splice::formats doctest::doctest splice_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    SPLICE_BINARY="$<TARGET_FILE:splice>"
    SPLICE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

# The usual case: one executable, named after its file, run as one ctest.
function(add_splice_test name)
  add_splice_test_executable(${name} ${ARGN})
  add_test(NAME ${name} COMMAND ${name})
endfunction()

# A test that runs the splice binary (tests/support.hpp's test::run): the binary
# and the graphics modules it loads are built first.
function(add_splice_cli_test name)
  add_splice_test(${name} ${ARGN})
  add_dependencies(${name} splice)
  if(TARGET splice_graphics)
    add_dependencies(${name} splice_graphics)
  endif()
endfunction()

# Fuzz corpora replayed with the normal compiler: every saved input (seeds,
# and each crash or hang ever found) stays a regression test.
function(add_fuzz_replay name)
  add_executable(fuzz_replay_${name} fuzz/replay_main.cpp fuzz/fuzz_${name}.cpp)
  target_link_libraries(fuzz_replay_${name} PRIVATE splice::formats)
  add_test(NAME fuzz_replay_${name} COMMAND fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${name})
endfunction()

# A shell script of tests/ run by SHELL with ARGS (none of them empty: ${ARGN} drops those).
function(add_splice_script_test name shell script)
  add_test(NAME ${name} COMMAND ${shell} ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN})
endfunction()

# ---- unit tests of lib/ (splice::curves) --------------------------------------

add_splice_test(unit_layering unit/test_layering.cpp)  # lib/ includes nothing of formats/ or cmd/
add_splice_test(unit_bezier unit/test_bezier.cpp)
add_splice_test(unit_frame unit/test_frame.cpp)
add_splice_test(unit_analysis unit/test_analysis.cpp)
add_splice_test(unit_flatten unit/test_flatten.cpp)
add_splice_test(unit_distance unit/test_distance.cpp)
add_splice_test(unit_animation unit/test_animation.cpp)
add_splice_test(unit_quantize unit/test_quantize.cpp)
add_splice_test(unit_numeric unit/test_numeric.cpp)  # lib/src/numeric.hpp, an internal header
target_include_directories(unit_numeric PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
add_splice_test(unit_offset unit/test_offset.cpp)
add_splice_test(unit_fit_points unit/test_fit_points.cpp)
# The bases, one file per unit (helpers: unit/bases_support.hpp).
add_splice_test(unit_basis unit/test_basis.cpp)
add_splice_test(unit_basis_table unit/test_basis_table.cpp)
add_splice_test(unit_fit_curve unit/test_fit_curve.cpp)
add_splice_test(unit_interpolate unit/test_interpolate.cpp)
add_splice_test(unit_hermite unit/test_hermite.cpp)
add_splice_test(unit_nurbs unit/test_nurbs.cpp)
add_splice_test(unit_rational unit/test_rational.cpp)
add_splice_test(unit_circle unit/test_circle.cpp)

# ---- unit tests of formats/ (splice::formats) ---------------------------------

add_splice_test(unit_input unit/test_input.cpp)
add_splice_test(unit_text unit/test_text.cpp)
add_splice_test(unit_number unit/test_number.cpp)
add_splice_test(unit_writers unit/test_writers.cpp)
add_splice_test(unit_pts_reader unit/test_pts_reader.cpp)
add_splice_test(unit_include_files unit/test_include_files.cpp)  # the include policy over a fake file system
add_splice_test(unit_pts_plain unit/test_pts_plain.cpp)
add_splice_test(unit_pts_bases unit/test_pts_bases.cpp)
add_splice_test(unit_pts_threaded unit/test_pts_threaded.cpp)
add_splice_test(unit_bezier_reader unit/test_bezier_reader.cpp)
add_splice_test(unit_path_data unit/test_path_data.cpp)
add_splice_test(unit_xml_prepare unit/test_xml_prepare.cpp)
add_splice_test(unit_svg_reader unit/test_svg_reader.cpp)
add_splice_test(unit_image_diff unit/test_image_diff.cpp)
add_splice_test(unit_render_model unit/test_render_model.cpp)
add_splice_test(unit_tikz unit/test_tikz.cpp)

# ---- unit tests of the graphics code (formats/graphics/, in splice::formats)

add_splice_test(unit_png_codec unit/test_png_codec.cpp)
add_splice_test(unit_deflate_parts unit/test_deflate_parts.cpp)
add_splice_test(unit_stroke unit/test_stroke.cpp)  # long strokes in tiles against one stroke
add_splice_test(unit_tiles unit/test_tiles.cpp)
foreach(t unit_png_codec unit_deflate_parts unit_stroke unit_tiles)
  target_link_libraries(${t} PRIVATE PkgConfig::SPLICE_GRAPHICS_LIBS)  # their internal headers include Cairo's
endforeach()
target_link_libraries(unit_tiles PRIVATE PkgConfig::RSVG_MODULE_DEPS)

# ---- unit tests of cmd/ ---------------------------------------------------------

add_splice_test(unit_render_options unit/test_render_options.cpp ${PROJECT_SOURCE_DIR}/cmd/render_options.cpp)
target_include_directories(unit_render_options PRIVATE ${PROJECT_SOURCE_DIR}/cmd)

# ---- CLI tests: the real binary, one file per command or promise ------------------

add_splice_cli_test(cli_convert cli/test_convert.cpp)
add_splice_cli_test(cli_convert_bases cli/test_convert_bases.cpp)  # every example of docs/bases.md
add_splice_cli_test(cli_svg cli/test_svg.cpp)
add_splice_cli_test(cli_input cli/test_input.cpp)
add_splice_cli_test(cli_curve_options cli/test_curve_options.cpp)
add_splice_cli_test(cli_analysis cli/test_analysis_cli.cpp)
add_splice_cli_test(cli_fit cli/test_fit.cpp)
add_splice_cli_test(cli_fit_noise cli/test_fit_noise.cpp)  # "noise smaller than TOL makes no corner"
# fit's progress line on a terminal (a pseudo-terminal), not with --quiet nor into a file
add_splice_script_test(cli_fit_progress python3 cli/progress_line.py $<TARGET_FILE:splice> ${PROJECT_SOURCE_DIR} fit)
add_splice_cli_test(cli_offset cli/test_offset.cpp)
add_splice_cli_test(cli_render cli/test_render.cpp)
add_splice_cli_test(cli_tikz cli/test_tikz.cpp)  # render -f tikz, set by pdflatex, against the PNG
add_splice_cli_test(cli_render_text cli/test_render_text.cpp)
add_splice_cli_test(cli_figure_units cli/test_figure_units.cpp)
add_splice_cli_test(cli_rsvg_habits cli/test_rsvg_habits.cpp)
add_splice_cli_test(cli_graphics_modules cli/test_graphics_modules.cpp)
# How the binary is linked (cmd/CMakeLists.txt): what a render of a curve may map.
target_compile_definitions(cli_graphics_modules PRIVATE
  SPLICE_GRAPHICS_STATIC=$<BOOL:${SPLICE_GRAPHICS_STATIC}> SPLICE_LEAN_START=$<BOOL:${SPLICE_LEAN_START}>)
add_splice_cli_test(cli_compare cli/test_compare.cpp)
add_splice_cli_test(cli_golden cli/test_golden.cpp)
add_splice_cli_test(cli_batch cli/test_batch.cpp)
# Reliability: option checks, drawing limits, inputs never overwritten, one-line
# errors; hostile inputs (tests/hostile/); cleanup on fatal signals.
add_splice_cli_test(cli_option_checks cli/test_option_checks.cpp)
add_splice_cli_test(cli_hostile cli/test_hostile.cpp)
add_splice_cli_test(cli_hostile_svg_png cli/test_hostile_svg_png.cpp)
add_splice_cli_test(cli_hostile_fit_offset cli/test_hostile_fit_offset.cpp)  # fit/offset/flatten limits (tests/hostile/fit/)
# offset of 2,000 random cubics finishes; its progress line on a terminal only (a pty)
add_splice_script_test(cli_offset_progress python3 cli/progress_line.py $<TARGET_FILE:splice> ${PROJECT_SOURCE_DIR} offset)
add_splice_cli_test(cli_signals cli/test_signals.cpp)
# Outputs: never over what a run reads, committed with their depfile, no
# temporary left by a signal at any moment (a preloaded mkstemp sends it).
add_library(signal_after_mkstemp MODULE cli/signal_after_mkstemp.cpp)
target_link_libraries(signal_after_mkstemp PRIVATE ${CMAKE_DL_LIBS})
add_splice_cli_test(cli_hostile_outputs cli/test_hostile_outputs.cpp)
add_dependencies(cli_hostile_outputs signal_after_mkstemp)
target_compile_definitions(cli_hostile_outputs PRIVATE SPLICE_SIGNAL_SHIM="$<TARGET_FILE:signal_after_mkstemp>")

# ---- rendering: SVG conformance against librsvg, and the golden images ------------

# The resvg case needs ../shared/ (outside the repository): its own ctest, which
# exits 77 ("skipped") when the folder is absent, and fails then when CI is set;
# the environment variable SPLICE_CONFORMANCE_DIR overrides the folder.
set(SPLICE_CONFORMANCE_DIR "${PROJECT_SOURCE_DIR}/../shared/conformance" CACHE PATH
    "Folder holding resvg/ (the resvg shapes and transform tests); skipped when absent, failed when CI is set")
add_splice_test_executable(render_svg_conformance render/test_svg_conformance.cpp)
add_test(NAME render_svg_conformance COMMAND render_svg_conformance --test-case-exclude=resvg*)
add_test(NAME render_svg_conformance/resvg COMMAND render_svg_conformance --test-case=resvg*)
set_tests_properties(render_svg_conformance/resvg PROPERTIES SKIP_RETURN_CODE 77)
target_link_libraries(render_svg_conformance PRIVATE PkgConfig::RSVG PkgConfig::CAIRO)
target_compile_definitions(render_svg_conformance PRIVATE SPLICE_CONFORMANCE_DIR="${SPLICE_CONFORMANCE_DIR}")
add_dependencies(render_svg_conformance splice)

# Golden images: one ctest per case of golden/MANIFEST (ctest -R golden/NAME);
# actual images and diffs go to build/golden-out/, never into golden/.
set(SPLICE_GOLDEN_MANIFEST ${PROJECT_SOURCE_DIR}/golden/MANIFEST)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SPLICE_GOLDEN_MANIFEST})
file(STRINGS ${SPLICE_GOLDEN_MANIFEST} splice_golden_lines)
foreach(line IN LISTS splice_golden_lines)
  if(line MATCHES "^[ \t]*([a-z0-9._-]+)[ \t]")
    set(case ${CMAKE_MATCH_1})
    add_test(NAME golden/${case}
             COMMAND splice golden check ${SPLICE_GOLDEN_MANIFEST} --case ${case} --out ${PROJECT_BINARY_DIR}/golden-out)
  endif()
endforeach()

# ---- fuzz corpora, replayed ---------------------------------------------------------

add_fuzz_replay(pts)
add_fuzz_replay(path_data)
add_fuzz_replay(svg)
add_fuzz_replay(xml_prepare)
add_fuzz_replay(png)
add_fuzz_replay(depfile)
add_fuzz_replay(include_files)

# ---- the gallery of the README (examples/figures) ------------------------------------

# Made by make -j, then up to date, pictures as committed.
add_splice_script_test(gallery sh gallery/check-gallery.sh $<TARGET_FILE:splice> ${PROJECT_SOURCE_DIR}/examples/figures)
add_splice_script_test(max_error sh minify/check-max-error.sh $<TARGET_FILE:splice> ${PROJECT_SOURCE_DIR}/examples/figures)
add_splice_script_test(short_svg python3 minify/check_short_svg.py $<TARGET_FILE:splice> ${PROJECT_SOURCE_DIR}/tests/minify/short-svg
                       ${PROJECT_SOURCE_DIR}/../shared/conformance/resvg)

# ---- packaging: install, man page, completions (tests/install/) ------------------------

# Install into a temporary prefix, build examples/library against it, run it.
# A sanitizer build installs instrumented libraries: the example is built with the same flags.
set(splice_install_test_flags "")
if(SPLICE_SANITIZE)
  set(splice_install_test_flags "-fsanitize=address,undefined -fno-sanitize-recover=all")
endif()
# (add_test itself: the last two arguments may be empty, which a function's ${ARGN} would drop.)
add_test(NAME install COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/check-install.sh ${PROJECT_BINARY_DIR}
         ${PROJECT_SOURCE_DIR} ${CMAKE_COMMAND} ${CMAKE_CXX_COMPILER} ${CMAKE_INSTALL_LIBDIR} "${CMAKE_CXX_COMPILER_LAUNCHER}"
         "${splice_install_test_flags}")
# The bash completion and the man page (written by `splice --generate` after linking) have every command,
# option and choice of --help.
add_splice_script_test(completions bash install/check-completions.sh $<TARGET_FILE:splice>
         ${PROJECT_BINARY_DIR}/share/bash-completion/completions/splice ${PROJECT_BINARY_DIR}/share/man/man1/splice.1)

# ---- browsers: convert's output in headless Chromium and Firefox ESR (tests/browser/) ----
add_splice_script_test(browser_animation python3 browser/animation.py $<TARGET_FILE:splice> ${PROJECT_SOURCE_DIR}
                       ${CMAKE_CURRENT_BINARY_DIR}/browser-animation)
# convert's SVG screenshot in both browsers against render's PNG of the same figure.
add_splice_script_test(browser_svg_size python3 browser/svg_size.py $<TARGET_FILE:splice> ${PROJECT_SOURCE_DIR}/examples/figures
                       ${CMAKE_CURRENT_BINARY_DIR}/browser-svg-size)
