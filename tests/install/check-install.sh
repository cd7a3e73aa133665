#!/bin/sh
# Packaging cannot rot: install the built tree into a temporary prefix, build
# examples/library against it (find_package, then pkg-config), run it, and run
# the installed splice from there (the graphics module found from the binary's
# own place, the man page and completions in place).
#
#   check-install.sh BUILD_DIR SOURCE_DIR CMAKE CXX LIBDIR [LAUNCHER [FLAGS]]
# FLAGS: what the installed libraries need from their users' compile and link
# (a sanitizer build's -fsanitize=…; empty otherwise).
set -eu
build=$1 src=$2 cmake=$3 cxx=$4 libdir=$5 launcher=${6:-} flags_extra=${7:-}

tmp=$(mktemp -d "$build/install-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM
prefix=$tmp/prefix
fail() { echo "install test: $*" >&2; exit 1; }

"$cmake" --install "$build" --prefix "$prefix" >"$tmp/install.log" || { cat "$tmp/install.log" >&2; fail "cmake --install failed"; }

for f in bin/splice "$libdir/splice/libsplice-png.so" "$libdir/splice/libsplice-cairo.so" \
         "$libdir/splice/libsplice-rsvg.so" "$libdir/splice/libsplice-poppler.so" "$libdir/libsplice-curves.a" "$libdir/libsplice-formats.a" \
         include/splice/basis.hpp include/splice/formats/number.hpp \
         "$libdir/cmake/splice/spliceConfig.cmake" "$libdir/cmake/splice/spliceConfigVersion.cmake" \
         "$libdir/cmake/splice/spliceTargets.cmake" "$libdir/pkgconfig/splice.pc" \
         share/man/man1/splice.1 share/bash-completion/completions/splice \
         share/fish/vendor_completions.d/splice.fish share/doc/splice/README.md share/doc/splice/docs/pts.md; do
    [ -f "$prefix/$f" ] || fail "not installed: $f"
done

# zsh: site-functions, or vendor-completions under /usr (cmd/CMakeLists.txt).
zsh_completion=$(ls "$prefix"/share/zsh/*/_splice 2>/dev/null | head -n 1)
[ -n "$zsh_completion" ] || fail "not installed: share/zsh/.../_splice"

# The points every check converts: the library example and the installed CLI must agree.
printf '0 0\n1 2\n3 1\n4 3\n6 0\n7 2.5\n' >"$tmp/points.txt"
"$prefix/bin/splice" convert --to bezier --basis catmull-rom <"$tmp/points.txt" >"$tmp/want.txt"
[ "$(wc -l <"$tmp/want.txt")" -eq 5 ] || fail "splice convert: expected 5 segments, got: $(cat "$tmp/want.txt")"

# find_package(splice) from the prefix; the same compiler (and ccache) as this build.
set -- -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Release
[ -n "$launcher" ] && set -- "$@" -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"
[ -n "$flags_extra" ] && set -- "$@" -DCMAKE_CXX_FLAGS="$flags_extra" -DCMAKE_EXE_LINKER_FLAGS="$flags_extra"
"$cmake" -S "$src/examples/library" -B "$tmp/example" "$@" >"$tmp/configure.log" 2>&1 ||
    { cat "$tmp/configure.log" >&2; fail "examples/library does not configure against the install"; }
"$cmake" --build "$tmp/example" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log" >&2; fail "examples/library does not build"; }
"$tmp/example/catmull_rom" <"$tmp/points.txt" >"$tmp/got.txt" || fail "examples/library failed"
cmp -s "$tmp/want.txt" "$tmp/got.txt" ||
    fail "examples/library (find_package) differs from splice convert --to bezier: $(diff "$tmp/want.txt" "$tmp/got.txt")"

# splice.pc: the same program with the flags pkg-config gives.
if command -v pkg-config >/dev/null; then
    flags=$(PKG_CONFIG_PATH="$prefix/$libdir/pkgconfig" pkg-config --cflags --libs splice) || fail "pkg-config splice failed"
    # shellcheck disable=SC2086 # the flags are words
    $launcher "$cxx" $flags_extra "$src/examples/library/main.cpp" -o "$tmp/catmull_rom_pc" $flags || fail "cannot build with: $flags"
    "$tmp/catmull_rom_pc" <"$tmp/points.txt" | cmp -s "$tmp/want.txt" - || fail "the pkg-config build differs"
fi

# The installed binary finds the installed modules beside its own tree (not the build's).
env -u SPLICE_GRAPHICS_MODULE "$prefix/bin/splice" --version >"$tmp/version.txt" || fail "splice --version failed"
head -n 1 "$tmp/version.txt" | grep -q '^splice [0-9][0-9.]*$' || fail "--version's first line: $(head -n 1 "$tmp/version.txt")"
grep -q "^graphics: cairo .*, librsvg .*, poppler .*, libpng " "$tmp/version.txt" || fail "--version: $(cat "$tmp/version.txt")"
# (The Cairo and PNG modules may be built into the binary: cmd/CMakeLists.txt.)
for m in png cairo rsvg poppler; do
    case $m in png) own=libpng ;; cairo) own=cairo ;; *) own=lib ;; esac
    grep -q "^module: $prefix/bin/.*/libsplice-$m\.so (" "$tmp/version.txt" ||
        { [ $own != lib ] && grep -q "^module: built into $prefix/bin/splice ($own " "$tmp/version.txt"; } ||
        fail "--version: the $m module is not the installed one: $(cat "$tmp/version.txt")"
done
env -u SPLICE_GRAPHICS_MODULE "$prefix/bin/splice" render "$tmp/points.txt" -o "$tmp/points.png" || fail "installed splice render failed"
[ "$(od -An -c -N4 "$tmp/points.png" | tr -d ' ')" = '211PNG' ] || fail "render did not write a PNG"
env -u SPLICE_GRAPHICS_MODULE "$prefix/bin/splice" compare "$tmp/points.png" "$tmp/points.png" >/dev/null ||
    fail "installed splice compare failed"

# A copy with no module near it: --version still names splice's version and says
# a module is missing; render of an SVG (librsvg's module is never built in)
# fails with 70 naming the paths tried. (Skipped when the configured install
# directory holds the modules: the copy then finds those.)
mkdir "$tmp/lonely" && cp "$prefix/bin/splice" "$tmp/lonely/"
env -u SPLICE_GRAPHICS_MODULE "$tmp/lonely/splice" --version >"$tmp/lonely.txt" || fail "--version without the module failed"
if grep -q '^graphics: module missing' "$tmp/lonely.txt"; then
    head -n 1 "$tmp/lonely.txt" | grep -q '^splice [0-9][0-9.]*$' || fail "--version's first line without the module"
    grep -qF "$tmp/lonely/../" "$tmp/lonely.txt" || fail "--version does not name the paths tried: $(cat "$tmp/lonely.txt")"
    code=0
    env -u SPLICE_GRAPHICS_MODULE "$tmp/lonely/splice" render "$src/golden/inputs/figure.svg" -o "$tmp/lonely.png" 2>"$tmp/lonely.err" || code=$?
    [ "$code" -eq 70 ] || fail "render without the module: exit $code, expected 70"
    grep -qF "tried $tmp/lonely/libsplice-rsvg.so" "$tmp/lonely.err" || fail "render's error does not name the paths: $(cat "$tmp/lonely.err")"
    [ ! -e "$tmp/lonely.png" ] || fail "render without the module wrote an output"
fi

# The man page and completions are the installed binary's own.
"$prefix/bin/splice" --generate man | cmp -s - "$prefix/share/man/man1/splice.1" || fail "the installed man page is stale"
grep -q '^\.TH SPLICE 1' "$prefix/share/man/man1/splice.1" || fail "splice.1 has no .TH"
bash -c '. "$1"; complete -p splice' sh "$prefix/share/bash-completion/completions/splice" | grep -q -- '-F _splice splice' ||
    fail "the bash completion does not register"
if command -v zsh >/dev/null; then zsh -n "$zsh_completion" || fail "_splice: zsh syntax"; fi
if command -v fish >/dev/null; then fish -n "$prefix/share/fish/vendor_completions.d/splice.fish" || fail "splice.fish: fish syntax"; fi
echo "install test: ok ($prefix)"
