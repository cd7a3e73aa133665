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
           circle-error.data circle-error.png nurbs-circle.png theta.png

.PHONY: all clean
.DELETE_ON_ERROR:

all: $(FIGURES)

de-casteljau.png: de-casteljau.pts $(SPLICE)
	$(SPLICE) render $< -o $@ -w $(W) --show casteljau=0.5,points

bernstein.png: bernstein.pts $(SPLICE)
	$(SPLICE) render $< -o $@ -w $(W) -h 320 --show axes,grid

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

clean:
	rm -f $(FIGURES)
