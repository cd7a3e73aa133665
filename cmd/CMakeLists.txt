add_executable(splice
  main.cpp
  batch.cpp
  curve_options.cpp
  compare.cpp
  convert.cpp
  golden.cpp
  golden_manifest.cpp
  golden_report.cpp
  golden_runner.cpp
  messages.cpp
  output_names.cpp
  output_options.cpp
  progress.cpp
  spawn.cpp
  signals.cpp
  render.cpp
  render_options.cpp
  sample.cpp
  info.cpp
  flatten.cpp
  distance.cpp
  generate.cpp
  fit.cpp
  offset.cpp
)
target_compile_features(splice PRIVATE cxx_std_20)
target_link_libraries(splice PRIVATE splice::formats CLI11::CLI11 splice_warnings)
# Start-up: the link line (the options are declared in the top-level
# CMakeLists.txt; docs/graphics.md). libstdc++ linked in statically, so the
# dynamic linker has no C++ symbols to resolve at every start (most of a small
# convert's work; bench/RESULTS.md). The graphics modules keep their own
# libstdc++; nothing C++ crosses between them but std::string/std::vector
# arguments, whose layout is the same, and exceptions never do (the modules
# return statuses). libgcc stays shared: one unwinder for the whole process (a
# static one aborted when an exception left std::call_once, whose C frames
# unwind through libgcc_s).
set(splice_lean_start OFF)
if(SPLICE_STATIC_LIBSTDCXX AND NOT SPLICE_SANITIZE AND NOT SPLICE_FUZZ)
  # pugixml's static archive too (libpugixml.so would load libstdc++.so anyway);
  # --as-needed then drops the shared pugixml the formats library names.
  if(TARGET pugixml::static)
    target_link_libraries(splice PRIVATE pugixml::static)
  endif()
  target_link_options(splice PRIVATE -static-libstdc++)
  # Not position-independent, and unused sections dropped: a PIE applies some
  # 3,200 relative relocations (vtables, typeinfo, libstdc++'s tables) at every
  # start and faults their pages in; -no-pie has none of them and the binary is
  # a fifth smaller (bench/RESULTS.md).
  if(SPLICE_NO_PIE)
    target_link_options(splice PRIVATE -no-pie -Wl,--gc-sections -Wl,-O1)
  endif()
  set(splice_lean_start ON)
endif()
# Cairo, FreeType and libpng from their static archives (Debian's -dev
# packages ship them), in every build: drawing a curve or comparing PNGs then
# maps no shared library (loading Cairo's 25, X11 and xcb among them, was 40 %
# of a small render), and neither does any other command. Only what the
# drawing code calls is pulled from the archives (no X11). The archives come
# before the shared libraries splice::formats names, which --as-needed then
# drops. librsvg and poppler stay modules with their own shared Cairo: the
# binary exports none of the archives' symbols, so the two copies never meet.
# A missing archive leaves the shared libraries: the same code, dynamically linked.
set(SPLICE_GRAPHICS_STATIC OFF)
if(SPLICE_STATIC_GRAPHICS)
  set(splice_archives)
  set(splice_archives_missing)
  # In link order: Cairo, then what it calls, then what those call.
  foreach(lib cairo pixman-1 fontconfig freetype png16 z expat brotlidec brotlicommon deflate)
    find_library(SPLICE_ARCHIVE_${lib} NAMES lib${lib}.a)
    if(SPLICE_ARCHIVE_${lib})
      list(APPEND splice_archives ${SPLICE_ARCHIVE_${lib}})
    else()
      list(APPEND splice_archives_missing lib${lib}.a)
    endif()
  endforeach()
  if(splice_archives_missing)
    message(STATUS "splice: Cairo and libpng linked shared (no ${splice_archives_missing})")
  else()
    set(SPLICE_GRAPHICS_STATIC ON)
    target_link_libraries(splice PRIVATE -Wl,--start-group ${splice_archives} -Wl,--end-group m)
  endif()
endif()
target_link_options(splice PRIVATE -Wl,--as-needed)
# What the tests expect a render of a curve to map (tests/cli/test_graphics_modules.cpp):
# no graphics library when static, nothing but libc, libm and libgcc_s when lean too.
set(SPLICE_GRAPHICS_STATIC ${SPLICE_GRAPHICS_STATIC} PARENT_SCOPE)
if(SPLICE_GRAPHICS_STATIC AND splice_lean_start)
  set(SPLICE_LEAN_START ON PARENT_SCOPE)
else()
  set(SPLICE_LEAN_START OFF PARENT_SCOPE)
endif()

# The version lives once, in the top-level project(); --version prints it.
target_compile_definitions(splice PRIVATE SPLICE_VERSION="${PROJECT_VERSION}")
set_target_properties(splice PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# render and golden load the graphics modules (libsplice-rsvg.so, libsplice-poppler.so) at run time; build them with the binary.
add_dependencies(splice splice_graphics)

# --- Install (GNUInstallDirs) ---------------------------------------------------
# The modules' place (LIBDIR/splice, set in formats/CMakeLists.txt), for the man page's FILES.
set_property(SOURCE generate.cpp APPEND PROPERTY COMPILE_DEFINITIONS ${SPLICE_MODULE_DEFINITIONS})
# The man page points to the documents installed from docs/ (CMakeLists.txt at the top).
set_property(SOURCE generate.cpp APPEND PROPERTY COMPILE_DEFINITIONS SPLICE_DOC_DIR="${CMAKE_INSTALL_FULL_DOCDIR}")
# splice links no shared library of its own (the modules are dlopen()ed by path);
# dependencies outside the system directories stay found through the link path.
set_target_properties(splice PROPERTIES INSTALL_RPATH_USE_LINK_PATH ON)
install(TARGETS splice RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The man page and the completions, written by the binary itself from its
# option tables after every link (so they follow every option change), into
# build/share/ as they are installed. (Leak checks off: a sanitizer build's
# LeakSanitizer must not fail the build over a generator run.)
set(SPLICE_SHARE_DIR ${PROJECT_BINARY_DIR}/share)
set(splice_man ${SPLICE_SHARE_DIR}/man/man1/splice.1)
set(splice_bash ${SPLICE_SHARE_DIR}/bash-completion/completions/splice)
set(splice_zsh ${SPLICE_SHARE_DIR}/zsh/site-functions/_splice)
set(splice_fish ${SPLICE_SHARE_DIR}/fish/vendor_completions.d/splice.fish)
if(NOT CMAKE_CROSSCOMPILING)
  add_custom_command(TARGET splice POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SPLICE_SHARE_DIR}/man/man1 ${SPLICE_SHARE_DIR}/bash-completion/completions
            ${SPLICE_SHARE_DIR}/zsh/site-functions ${SPLICE_SHARE_DIR}/fish/vendor_completions.d
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:splice> --generate man ${splice_man}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:splice> --generate bash ${splice_bash}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:splice> --generate zsh ${splice_zsh}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:splice> --generate fish ${splice_fish}
    COMMENT "Writing the splice man page and shell completions"
    VERBATIM)
  install(FILES ${splice_man} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  install(FILES ${splice_bash} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
  # zsh's fpath holds /usr/local/share/zsh/site-functions; Debian's zsh reads
  # packages' completions from /usr/share/zsh/vendor-completions.
  # -DSPLICE_ZSH_COMPLETION_DIR=... chooses another.
  if(DEFINED SPLICE_ZSH_COMPLETION_DIR)
  elseif(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    set(SPLICE_ZSH_COMPLETION_DIR ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions)
  else()
    set(SPLICE_ZSH_COMPLETION_DIR ${CMAKE_INSTALL_DATADIR}/zsh/site-functions)
  endif()
  install(FILES ${splice_zsh} DESTINATION ${SPLICE_ZSH_COMPLETION_DIR})
  install(FILES ${splice_fish} DESTINATION ${CMAKE_INSTALL_DATADIR}/fish/vendor_completions.d)
endif()
