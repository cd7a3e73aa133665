#!/bin/sh
# convert --max-error through the real binary: for each input, the output is
# smaller than the exact output and an INDEPENDENT check (`splice distance`,
# not the writer's own measurement) finds every path within TOL.
# Usage: check-max-error.sh SPLICE FIGURES_DIR
set -u
splice=$1
figures=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }

# A path-heavy SVG: arcs, rects, circles, transforms, relative and smooth
# commands, many subpaths.
awk 'BEGIN {
  print "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 400 400\">";
  for (i = 0; i < 40; i++) {
    printf "<path transform=\"rotate(%d 200 200)\" d=\"M%.6f %.6f c10.123456 -20.654321 30.111111 5.5 40.987654 0 s20.333333 10 30.121212 -5 a15.5 10.25 30 0 1 20.5 12.75 h10.333 v-7.777 l3.14159 2.71828z\"/>\n", i * 9, 100 + i * 3.3333333, 50 + i * 7.7777777;
  }
  for (i = 0; i < 20; i++) printf "<circle cx=\"%.7f\" cy=\"%.7f\" r=\"%.5f\"/><rect x=\"%.3f\" y=\"%.3f\" width=\"10.5\" height=\"7.25\" rx=\"2\"/>\n", 20 + i * 17.123, 300 + i, 3 + i / 7, 10 + i * 19, 360;
  print "</svg>" }' > "$tmp/heavy.svg"

as_svg() {
  echo '<svg xmlns="http://www.w3.org/2000/svg">'
  while IFS= read -r d; do echo "<path d=\"$d\"/>"; done < "$1"
  echo '</svg>'
}

check() {  # NAME INPUT TOL FORMAT
  name=$1 in=$2 tol=$3 to=$4
  "$splice" convert --to "$to" "$in" -o "$tmp/$name.exact.$to" 2>/dev/null || { bad "$name: exact convert failed"; return; }
  if ! "$splice" convert --to "$to" --max-error "$tol" -v "$in" -o "$tmp/$name.min.$to" 2>"$tmp/$name.err"; then
    bad "$name: convert --max-error $tol failed: $(cat "$tmp/$name.err")"; return
  fi
  grep -q "worst measured distance" "$tmp/$name.err" || bad "$name: -v did not report the worst distance: $(cat "$tmp/$name.err")"
  # The exact output is the reference: every path of the minified output
  # within TOL of it. Path data (one `d` per line) goes in an SVG for `distance`.
  # An SVG input is its own reference: its arcs are the true arcs (`distance`
  # measures them so), the exact output has their 90° pieces.
  x=$tmp/$name.exact.$to y=$tmp/$name.min.$to
  if [ "$to" = path ]; then
    as_svg "$x" > "$x.svg"; as_svg "$y" > "$y.svg"; x=$x.svg y=$y.svg
  fi
  case $in in *.svg) x=$in ;; esac
  if ! "$splice" distance "$x" "$y" --max-distance "$tol" >"$tmp/$name.dist" 2>&1; then
    bad "$name ($to, $tol): splice distance says above TOL: $(cat "$tmp/$name.dist")"
  fi
  e=$(wc -c < "$tmp/$name.exact.$to") m=$(wc -c < "$tmp/$name.min.$to")
  [ "$m" -lt "$e" ] || bad "$name ($to, $tol): $m bytes, not fewer than the exact $e"
}

for f in "$figures"/*.pts; do
  b=$(basename "$f" .pts)
  check "$b" "$f" 0.01 svg
  check "$b-fine" "$f" 1e-6 path
done
check heavy "$tmp/heavy.svg" 0.05 svg
check heavy-path "$tmp/heavy.svg" 0.001 path

# Empty and degenerate path data: the degenerate ones that draw (a closed
# point with round caps, a line) are written, and nothing is reported as
# infinite. Since the short document (SVG input), paths of moves alone draw
# nothing and are left out, unless markers or a reference can make them draw
# (the second file); so is the Z of a closed point unstroked or with butt caps.
printf '<svg xmlns="http://www.w3.org/2000/svg"><path d=""/><path d="M1 1"/><path d="M0 0Z l5.123 5"/><path d="M2 2 3 3"/><path d="M4 4Z" stroke="#000" stroke-linecap="round"/></svg>' > "$tmp/edge.svg"
"$splice" convert --max-error 0.01 -v "$tmp/edge.svg" -o "$tmp/edge.min.svg" 2>"$tmp/edge.err" || bad "edge: $(cat "$tmp/edge.err")"
[ "$(grep -o '<path' "$tmp/edge.min.svg" | wc -l)" -eq 3 ] || bad "edge: not the 3 paths that draw: $(cat "$tmp/edge.min.svg")"
grep -q 'd="M0 0 5.12 5"' "$tmp/edge.min.svg" && grep -q 'd="M2 2 3 3"' "$tmp/edge.min.svg" && grep -q 'd="M4 4Z"' "$tmp/edge.min.svg" ||
    bad "edge: a path that draws was lost, or an unstroked closed point kept its Z: $(cat "$tmp/edge.min.svg")"
printf '<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"><marker id="m"><path d="M0 0H1"/></marker><path d="M1 1" marker-start="url(#m)"/><g marker-end="url(#m)"><path d="M3 3"/></g><path id="p" d="M2 2"/><use xlink:href="#p"/></svg>' > "$tmp/edge2.svg"
"$splice" convert --max-error 0.01 "$tmp/edge2.svg" -o "$tmp/edge2.min.svg" || bad "edge2: convert failed"
[ "$(grep -o '<path' "$tmp/edge2.min.svg" | wc -l)" -eq 4 ] || bad "edge2: a path with markers or an id in use was lost: $(cat "$tmp/edge2.min.svg")"
! grep -q 'inf\|written exactly' "$tmp/edge.err" || bad "edge: $(cat "$tmp/edge.err")"
"$splice" distance "$tmp/edge.svg" "$tmp/edge.min.svg" --max-distance 0.01 >/dev/null 2>&1 || bad "edge: distance above TOL"

# The short SVG: no XML declaration, padding, <g> or transform (a y-up
# figure's flip is in the coordinates; catmull-rom is y-up), and still within
# TOL of the exact output (checked above for every figure).
m=$tmp/catmull-rom.min.svg
! grep -q '<?xml\|<g\|transform=\|   ' "$m" || bad "short SVG has a declaration, group, transform or padding: $(cat "$m")"
grep -q 'viewBox="' "$m" && grep -q 'width="512"' "$m" || bad "short SVG lost its size or viewBox: $(cat "$m")"
# The default pen: shortened, but within 1/200 of the exact output's.
for f in "$figures"/*.pts; do
  b=$(basename "$f" .pts)
  pa=$(grep -o 'stroke-width="[^"]*"' "$tmp/$b.exact.svg" | head -1 | tr -cd '0-9.e-')
  pb=$(grep -o 'stroke-width="[^"]*"' "$tmp/$b.min.svg" | head -1 | tr -cd '0-9.e-')
  awk -v a="$pa" -v b="$pb" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(a > 0 && d <= a / 200 * 1.000001) }' ||
    bad "$b: pen $pb is not within 1/200 of $pa"
done

# The short SVG draws the same picture (librsvg, `splice render`): at a TOL of
# 1/50 px the PNGs of the exact and the short SVG are equal but for a few
# anti-aliased edge pixels; a figure whose curves mostly share a colour (hoisted
# onto <svg>) beside one drawn in the default black, which must then say so.
printf 'basis bezier\ncurve a\nstroke #d62728\n0 0\n1 2\n2 2\n3 0\ncurve b\nstroke #d62728\n0 1\n1 3\n2 3\n3 1\ncurve c\n0 2\n1 4\n2 4\n3 2\n' > "$tmp/mixed.pts"
for f in "$tmp/mixed.pts" "$figures"/*.pts; do
  b=$(basename "$f" .pts)
  "$splice" convert "$f" -o "$tmp/$b.look.svg" && "$splice" convert --max-error 0.02px "$f" -o "$tmp/$b.look.min.svg" &&
    "$splice" render "$tmp/$b.look.svg" -o "$tmp/$b.look.png" && "$splice" render "$tmp/$b.look.min.svg" -o "$tmp/$b.look.min.png" ||
    { bad "$b: convert or render failed"; continue; }
  "$splice" compare "$tmp/$b.look.min.png" "$tmp/$b.look.png" --threshold 0.1 --ignore-antialiasing --max-diff-pixels 8 >"$tmp/$b.look.txt" ||
    bad "$b: the short SVG draws another picture: $(cat "$tmp/$b.look.txt")"
done
grep -q '<path id="c" stroke="#000"' "$tmp/mixed.look.min.svg" && grep -q '<svg [^>]*stroke="#d62728"' "$tmp/mixed.look.min.svg" ||
  bad "mixed strokes: the shared one is not on <svg> or the black one lost its colour: $(cat "$tmp/mixed.look.min.svg")"

# Shorthands through the real binary, each with the independent check and
# fewer bytes than the exact output: S (reflected control), H and V, a cubic
# within TOL of its chord written as a line, implicit repeats. (The cubics
# before H are no quadratics: p3 - 3p2 + 3p1 - p0 is far from 0.)
printf '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 20 20"><path d="M0 0C1 2 2 1 3 0S5-2 6 0H10V5C11 5.0001 12 4.9999 13 5L14 6L15 7"/></svg>' > "$tmp/short.svg"
check short "$tmp/short.svg" 0.001 svg
d=$(grep -o ' d="[^"]*"' "$tmp/short.min.svg")
case $d in *[Ss]*) ;; *) bad "no S in $d" ;; esac
case $d in *[Hh]*) ;; *) bad "no H in $d" ;; esac
case $d in *[Vv]*) ;; *) bad "no V in $d" ;; esac
[ "$(printf '%s' "$d" | tr -cd 'Cc' | wc -c)" -eq 1 ] || bad "the near-straight cubic is not a line: $d"
[ "$(printf '%s' "$d" | tr -cd 'Ll' | wc -c)" -eq 1 ] || bad "repeated L not implicit: $d"

# Q and T: cubics that are quadratics (degree-elevated), the second one's
# control the reflection of the first's; and one only near a quadratic
# (its third difference 0.003: within √3/36·0.003 = 0.00014 of the
# quadratic, TOL 0.001) written as q; the same beyond TOL (third difference
# 0.3: its midpoint quadratic 0.014 away, 14 TOL) not.
printf '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 20 20"><path d="M0 0C1 1 2 1 3 0S5-1 6 0"/><path d="M0 10C2 12 4 12.001 6 10"/><path d="M0 15C2 17 4 17.1 6 15"/></svg>' > "$tmp/quad.svg"
check quad "$tmp/quad.svg" 0.001 svg
nth_d() { grep -o ' d="[^"]*"' "$1" | sed -n "$2p"; }
d=$(nth_d "$tmp/quad.min.svg" 1)
case $d in *[Qq]*[Tt]*) ;; *) bad "quadratic and its reflection not Q and T: $d" ;; esac
d=$(nth_d "$tmp/quad.min.svg" 2)
case $d in *[Qq]*) ;; *) bad "cubic within TOL of a quadratic not written as Q: $d" ;; esac
d=$(nth_d "$tmp/quad.min.svg" 3)
case $d in *[Qq]*) bad "cubic 0.014 from any quadratic written as Q at TOL 0.001: $d" ;; esac

# A: four standard cubics of a circle are 2.7253e-4·r off the true circle,
# and the arc's bound is taken against the true arc (not a reader's cubics
# of it): at TOL 3e-4 the unit circle is written with arcs, at 1e-4 (no
# circle is that near all four cubics) not; a circle of radius 80 read from
# SVG at TOL 0.05 (0.0218 off) with arcs too.
check arc "$figures/nurbs-circle.pts" 3e-4 svg
d=$(grep -o ' d="[^"]*"' "$tmp/arc.min.svg")
case $d in *[Aa]*) ;; *) bad "circle at TOL 3e-4 not written with arcs: $d" ;; esac
# Arc flags packed (a flag is one character: nothing separates it from what follows).
case $d in *[Aa]1\ 1\ 0\ [01][01]*) ;; *) bad "arc flags not packed: $d" ;; esac
check arc-refused "$figures/nurbs-circle.pts" 1e-4 svg
d=$(grep -o ' d="[^"]*"' "$tmp/arc-refused.min.svg")
case $d in *[Aa]*) bad "circle at TOL 1e-4 written with arcs: $d" ;; esac
# (As a <path>: a <circle> element stays one in the short document, shorter still.)
printf '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 200"><circle cx="100" cy="100" r="80"/></svg>' > "$tmp/circle-element.svg"
"$splice" convert --to path "$tmp/circle-element.svg" -o "$tmp/circle.path"
as_svg "$tmp/circle.path" > "$tmp/circle.svg"
check circle "$tmp/circle.svg" 0.05 svg
d=$(grep -o ' d="[^"]*"' "$tmp/circle.min.svg")
case $d in *[Aa]*) ;; *) bad "circle r=80 at TOL 0.05 not written with arcs: $d" ;; esac

# An elliptic arc of the input is written back as one `A` with its own numbers
# (the same arc: nothing added to the distance) when the segment before it
# ends exactly where it starts; that segment's other numbers stay short.
printf '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 120 120"><path d="M0.123456 0.654321C10.1234567 20.7654321 30.55555 5.4444 40.987654 10.123456A25.5 12.25 30 0 1 80.5 40.75L100.0001 50.0001a7.25 3.5 -15 1 0 -10 10"/></svg>' > "$tmp/ellipse.svg"
check ellipse "$tmp/ellipse.svg" 0.01 svg
d=$(grep -o ' d="[^"]*"' "$tmp/ellipse.min.svg")
case $d in *[Aa]25.5\ 12.25\ 30\ 01*) ;; *) bad "the input arc is not written as itself: $d" ;; esac
case $d in *[Aa]7.25\ 3.5-15\ 10*) ;; *) bad "the second input arc is not written as itself: $d" ;; esac
case $d in *10.1234567*|*30.55555*) bad "the cubic before the arc kept all its control digits: $d" ;; esac

# Through a transform baked into the coordinates: a rotation keeps the arc an
# arc (its axis turned, proved against the input's cubics), a skew does not
# keep the input's arc.
# The skew on a group is baked into the path; on the path itself it is kept
# as written when that is shorter, the arc then exactly the input's.
printf '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100"><path transform="rotate(30 50 50)" d="M10 10A20 10 0 0 1 60 30"/><g transform="skewX(20)"><path d="M10 10A20 10 0 0 1 60 30"/></g><path transform="skewX(20)" d="M10 10A20 10 0 0 1 60 30"/></svg>' > "$tmp/arc-turned.svg"
check arc-turned "$tmp/arc-turned.svg" 0.001 svg
d1=$(nth_d "$tmp/arc-turned.min.svg" 1) d2=$(nth_d "$tmp/arc-turned.min.svg" 2)
case $d1 in *[Aa]20\ 10\ 30\ 01*) ;; *) bad "the rotated arc is not an arc turned by 30 degrees: $d1" ;; esac
# (A skewed ellipse is another ellipse: its cubics may be found to be one,
# with other radii and axis, but not written with the input's own.)
case $d2 in *[Aa]20\ 10\ 0*) bad "the skewed arc is written with the input's radii and axis: $d2" ;; esac
grep -q '<path transform="skewX(20)" d="M10 10A20 10 0 0160 30"/>' "$tmp/arc-turned.min.svg" ||
    bad "the path's own skew not kept as written (shorter than baked): $(cat "$tmp/arc-turned.min.svg")"

# Elliptic arcs among cubics: the four standard cubics of an ellipse (40 × 20,
# turned 30°) at TOL 0.02 are written with an `A` of radii 20 and 40 (the
# conic through them), proved against the true arc; `splice distance` above
# checks it against the cubics.
printf '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100"><path d="M84.64101615 70 C79.11816865 79.56585247 59.13170494 78.36620307 40 67.32050808 C20.86829506 56.27481308 9.83613635 39.56585247 15.35898385 30 C20.88183135 20.43414753 40.86829506 21.63379693 60 32.67949192 C79.13170494 43.72518692 90.16386365 60.43414753 84.64101615 70"/></svg>' > "$tmp/ellipse-cubics.svg"
check ellipse-cubics "$tmp/ellipse-cubics.svg" 0.02 svg
d=$(nth_d "$tmp/ellipse-cubics.min.svg" 1)
case $d in *[Aa]2*\ 4*-6*) ;; *) bad "the ellipse's cubics are not written with an elliptic arc: $d" ;; esac

# TOL with a unit: 0.1px is a tenth of a pixel at the picture's size (width
# px over the viewBox width), checked in input units by `splice distance`.
"$splice" convert --max-error 0.1px "$figures/spiral.pts" -o "$tmp/px.svg" || bad "--max-error 0.1px failed"
px_tol=$(sed -n 's/.*width="\([0-9.]*\)".*viewBox="[^ ]* [^ ]* \([0-9.]*\) .*/\1 \2/p' "$tmp/px.svg" | awk '{ printf "%.9g", 0.1 * $2 / $1 }')
"$splice" convert "$figures/spiral.pts" -o "$tmp/px.exact.svg"
"$splice" distance "$tmp/px.exact.svg" "$tmp/px.svg" --max-distance "$px_tol" >/dev/null 2>&1 || bad "0.1px: distance above $px_tol"
"$splice" convert --max-error "$px_tol" "$figures/spiral.pts" -o "$tmp/px.units.svg"
[ "$(wc -c < "$tmp/px.svg")" -eq "$(wc -c < "$tmp/px.units.svg")" ] || bad "0.1px is not the same as $px_tol input units"
"$splice" convert --max-error 0.1mm "$figures/spiral.pts" -o "$tmp/mm.svg" || bad "--max-error 0.1mm failed"
[ "$(wc -c < "$tmp/mm.svg")" -lt "$(wc -c < "$tmp/px.svg")" ] || bad "0.1mm (0.38px) is not smaller than 0.1px"
for to in path; do
  "$splice" convert --to $to --max-error 0.1px "$figures/spiral.pts" >/dev/null 2>"$tmp/u.err"
  [ $? -eq 64 ] && grep -q "picture's size" "$tmp/u.err" || bad "--to $to --max-error 0.1px not refused: $(cat "$tmp/u.err")"
done
"$splice" convert --max-error 0.1px "$tmp/short.svg" -o "$tmp/u.svg" 2>"$tmp/u.err"
[ $? -eq 64 ] && [ ! -e "$tmp/u.svg" ] || bad "SVG input with --max-error 0.1px not refused: $(cat "$tmp/u.err")"
"$splice" convert --max-error 0.1furlong "$figures/spiral.pts" -o "$tmp/u.svg" 2>"$tmp/u.err"
[ $? -eq 64 ] && grep -q "px, pt, mm, cm or in" "$tmp/u.err" || bad "bad unit not refused: $(cat "$tmp/u.err")"

# A coarser tolerance writes fewer bytes.
a=$(wc -c < "$tmp/spiral.min.svg")
"$splice" convert --max-error 0.1 "$figures/spiral.pts" -o "$tmp/coarse.svg" || bad "spiral 0.1 failed"
[ "$(wc -c < "$tmp/coarse.svg")" -lt "$a" ] || bad "TOL 0.1 is not smaller than TOL 0.01"

# Without --max-error the output stays exact: absolute M/C only, every digit.
"$splice" convert --to path "$figures/spiral.pts" -o "$tmp/plain.path"
! grep -q '[csSlhvHV]' "$tmp/plain.path" || bad "output without --max-error has shorthands"
grep -q '0.5019' "$tmp/plain.path" || bad "output without --max-error lost digits"

# Refusals: formats without path data, non-positive or non-finite TOL.
"$splice" convert --to bezier --max-error 0.1 "$figures/spiral.pts" >/dev/null 2>"$tmp/r.err"
[ $? -eq 64 ] && grep -q "max-error applies to svg and path" "$tmp/r.err" || bad "--to bezier --max-error not refused: $(cat "$tmp/r.err")"
for v in 0 -1 nan inf; do
  "$splice" convert --max-error "$v" "$figures/spiral.pts" >/dev/null 2>&1
  rc=$?
  [ $rc -ne 0 ] && [ $rc -ne 70 ] || bad "--max-error $v: exit $rc"
done
[ $fail -eq 0 ] && echo "max-error: all checks passed"
exit $fail
