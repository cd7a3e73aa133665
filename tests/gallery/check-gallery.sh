#!/bin/sh
# The gallery (examples/figures): `make -j` in a fresh copy builds every
# figure with this build's splice, a second `make` has nothing to do, and
# each picture equals the one committed beside its source (which the README
# shows), so the gallery cannot drift from what splice draws.
#   check-gallery.sh SPLICE SOURCE_DIR
set -eu
splice=$1
src=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/splice-gallery-XXXXXX")
trap 'rm -rf "$work"' EXIT
cp "$src/Makefile" "$src"/*.pts "$work/"
make -s -C "$work" -j2 SPLICE="$splice" >/dev/null
if ! make -q -C "$work" SPLICE="$splice"; then
    echo "gallery: a second make would rebuild something" >&2
    exit 1
fi
status=0
for f in "$src"/*.png; do
    name=$(basename "$f")
    if [ ! -f "$work/$name" ]; then
        echo "gallery: $name is committed but the Makefile does not make it" >&2
        status=1
        continue
    fi
    if ! "$splice" compare "$work/$name" "$f" >/dev/null; then
        echo "gallery: $name differs from the committed picture (make -C examples/figures clean all, look, commit)" >&2
        status=1
    fi
done
for f in "$work"/*.png; do
    [ -f "$src/$(basename "$f")" ] || { echo "gallery: $(basename "$f") is made but not committed" >&2; status=1; }
done
exit $status
