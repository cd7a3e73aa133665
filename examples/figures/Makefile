# The lecture notes' figures, rebuilt from the .pts sources in this folder.
#
#   make -j                          # with ../../build/splice
#   make -j SPLICE=/usr/bin/splice   # with another binary
#   make clean
#
# Every figure depends on its source and on the binary, so a second `make`
# does nothing until one of them changes. splice writes each output
# atomically: an interrupted run never leaves a half-written figure that make
# would take as up to date.

SPLICE ?= ../../build/splice
W      ?= 480

FIGURES := de-casteljau.png bernstein.png continuity.png catmull-rom-0.5.png catmull-rom-1.5.png \
           bspline.png closed-loops.png flatness-0.5.svg flatness-0.1.svg flatness-0.02.svg \
           flatness-0.5.png flatness-0.1.png flatness-0.02.png circle.bez circle.png \
           circle-error.data circle-error.png nurbs-circle.png theta.png \
           fit.data fit.png offsets.svg offsets.png outline.svg outline.png waves.png waves-dark.png bernstein-tikz.tex bernstein-tikz.png

.PHONY: all clean
.DELETE_ON_ERROR:

all: $(FIGURES)

de-casteljau.png: de-casteljau.pts $(SPLICE)
	$(SPLICE) render $< -o $@ -w $(W) --show casteljau=0.5,points

bernstein.png: bernstein.pts $(SPLICE)
	$(SPLICE) render $< -o $@ -w $(W) -h 320 --show axes,grid

# The same plot for LaTeX: render -f tikz as a whole document, set by pdflatex
# (the tick labels in Computer Modern, LaTeX's font), the page rasterised again.
bernstein-tikz.tex: bernstein.pts $(SPLICE)
	$(SPLICE) render $< -o $@ -w $(W) -h 320 --show axes,grid --tikz-document

bernstein-tikz.png: bernstein-tikz.tex $(SPLICE)
	pdflatex -interaction=nonstopmode -halt-on-error -no-shell-escape $< > bernstein-tikz.latex-out || { cat bernstein-tikz.latex-out >&2; exit 1; }
	$(SPLICE) render bernstein-tikz.pdf -o $@ -w $(W) -h 320
	rm -f bernstein-tikz.pdf bernstein-tikz.aux bernstein-tikz.log bernstein-tikz.latex-out

continuity.png: continuity.pts $(SPLICE)
	$(SPLICE) render $< -o $@ -w $(W) --show points,polygon,joints

catmull-rom-%.png: catmull-rom.pts $(SPLICE)
	$(SPLICE) render $< -o $@ -w $(W) --tension $* --show points

bspline.png: bspline.pts $(SPLICE)
	$(SPLICE) render $< -o $@ -w $(W) --show points,polygon,hull

closed-loops.png: closed-loops.pts $(SPLICE)
	$(SPLICE) render $< -o $@ -w $(W) --show points

# Flattening: the polyline at each tolerance, written as SVG, then rendered.
flatness-%.svg: flatness.pts $(SPLICE)
	$(SPLICE) flatten $< --flatness $* --to svg -o $@

flatness-%.png: flatness-%.svg $(SPLICE)
	$(SPLICE) render $< -o $@ -w $(W)

# The 4-cubic circle (kappa = 0.5523) and its radial error, sampled along the
# cubics: (r - 1) in units of 1e-4 r against the angle in degrees.
circle.bez: $(SPLICE)
	$(SPLICE) convert --circle 0,0,1 --to bezier -o $@

circle.png: circle.bez $(SPLICE)
	$(SPLICE) render $< -o $@ -w $(W) --show points,polygon

circle-error.data: circle.bez $(SPLICE)
	$(SPLICE) sample $< --count 721 -o $@.xy
	awk 'BEGIN { print "# radial error of the 4-cubic circle: angle (deg), (r - 1) / 1e-4"; \
	    print "basis bezier-spline"; print "degree 1"; print "y-up"; pi = atan2(0, -1) } \
	    { a = atan2($$2, $$1) * 180 / pi; if (a < 0) a += 360; if (NR > 1 && a < last - 180) a += 360; \
	      last = a; printf "%.6f %.6f\n", a, (sqrt($$1 * $$1 + $$2 * $$2) - 1) * 1e4 }' $@.xy > $@.tmp
	mv $@.tmp $@ && rm -f $@.xy

circle-error.png: circle-error.data $(SPLICE)
	$(SPLICE) render $< -o $@ -w 600 -h 300 --show axes,grid

nurbs-circle.png: nurbs-circle.pts $(SPLICE)
	$(SPLICE) render $< -o $@ -w $(W) --show points,polygon

theta.png: theta.pts $(SPLICE)
	$(SPLICE) render $< -o $@ -w 600 -h 400 --show axes,grid,points,polygon

# A titled plot: the title, axis titles, a note and the curves' names are in
# the file; the legend and matplotlib's colours are asked for here. The dark
# one is the same on black: axes, labels and legend follow the background.
waves.png: waves.pts $(SPLICE)
	$(SPLICE) render $< -o $@ -w $(W) -h 320 --show axes,grid,legend --palette tab10

waves-dark.png: waves.pts $(SPLICE)
	$(SPLICE) render $< -o $@ -w $(W) -h 320 --show axes,grid,legend --palette tab10 -b black

# splice fit: the noisy spiral (grey polyline through the 200 samples) and the
# few cubics within 0.08 of it (red), read back from fit's own .pts output.
fit.data: spiral.pts $(SPLICE)
	$(SPLICE) fit $< --tolerance 0.08 --to pts -o $@.fit
	{ echo "y-up"; echo "curve data"; echo "basis bezier-spline"; echo "degree 1"; echo "stroke #808080"; \
	  echo "stroke-width 0.03"; grep -E '^[-0-9.]' $<; echo "curve fit"; echo "stroke #d62728"; echo "stroke-width 0.05"; \
	  grep -vE '^(#|curve|$$)' $@.fit; } > $@.tmp
	mv $@.tmp $@ && rm -f $@.fit

fit.png: fit.data $(SPLICE)
	$(SPLICE) render $< -o $@ -w $(W)

# splice offset: the Catmull-Rom curve (black) and its parallel curves at
# D = +-0.3 and +-0.6 (blue; D > 0 left of travel), as one SVG of path data.
OFFSET_SVG_OPEN := <svg xmlns="http://www.w3.org/2000/svg" width="480" height="330" viewBox="-1 -1 8 5.5"><g fill="none" stroke-width="0.04" stroke-linecap="round" transform="matrix(1 0 0 -1 0 3.5)">

offsets.svg: catmull-rom.pts $(SPLICE)
	{ echo '$(OFFSET_SVG_OPEN)'; \
	  for d in -0.6 -0.3 0.3 0.6; do \
	    printf '<path stroke="#1f77b4" d="%s"/>\n' "$$($(SPLICE) offset $< --distance $$d --tolerance 0.001 --to path)"; done; \
	  printf '<path stroke="#000000" stroke-width="0.06" d="%s"/>\n' "$$($(SPLICE) convert $< --to path)"; \
	  echo '</g></svg>'; } > $@.tmp
	mv $@.tmp $@

# --outline: the stroke of width 0.8 with round joins and caps as a filled
# outline (translucent), the curve it outlines on top.
outline.svg: catmull-rom.pts $(SPLICE)
	{ echo '$(OFFSET_SVG_OPEN)'; \
	  printf '<path fill="#ff7f0e" fill-opacity="0.45" stroke="#ff7f0e" stroke-width="0.02" d="%s"/>\n' \
	    "$$($(SPLICE) offset $< --distance 0.4 --outline --join round --cap round --tolerance 0.001 --to path)"; \
	  printf '<path stroke="#000000" d="%s"/>\n' "$$($(SPLICE) convert $< --to path)"; \
	  echo '</g></svg>'; } > $@.tmp
	mv $@.tmp $@

offsets.png outline.png: %.png: %.svg $(SPLICE)
	$(SPLICE) render $< -o $@

clean:
	rm -f $(FIGURES) *.tmp *.fit *.xy *.aux *.log *.latex-out bernstein-tikz.pdf
