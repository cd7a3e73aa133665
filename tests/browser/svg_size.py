#!/usr/bin/env python3
"""convert's SVG drawn by real browsers is splice's own PNG.

For gallery figures, `splice convert` writes the SVG and `splice render` the
PNG at the SVG's natural size; headless Chromium and Firefox ESR show the SVG
in an <img> at its intrinsic size, and the screenshots must match the PNG up
to anti-aliasing (pixelmatch's defaults: YIQ threshold 0.1, anti-aliased pixels
ignored), within MAX_PIXELS. Browsers fit a fractional width or height into
whole pixels and shift the drawing by up to 0.4 px, so the SVG must also state
whole-pixel sizes and short viewBox numbers (issue 20: before whole-pixel sizes
Firefox differed in 660 pixels on continuity.pts).
The same for `convert --max-error` (issue 22): each figure's short SVG at a
tenth of a pixel, and an SVG drawing of arcs, circles and ellipses (its arcs
written with packed flags, `a1 1 0 01.5 2`) against librsvg's PNG of the
original: what svgo-style short SVG is for, the web, must draw it the same.
Usage: svg_size.py SPLICE FIGURES_DIR WORK_DIR
"""
import os
import re
import struct
import subprocess
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import browsers  # noqa: E402

SPLICE, FIGURES, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
FIGURES_TRIED = ["continuity", "closed-loops", "bspline", "nurbs-circle"]
MAX_PIXELS = 20  # measured: at most 7 in either browser (docs/convert.md)


def run(args, **kw):
    return subprocess.run(args, check=True, capture_output=True, text=True, **kw)


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    return struct.unpack(">II", head[16:24])


ARCS_SVG = """<svg xmlns="http://www.w3.org/2000/svg" width="240" height="160" viewBox="0 0 240 160">
<g fill="none" stroke="#000" stroke-width="2">
<path d="M20 40A30 20 0 0 1 80 40A30 20 0 1 0 80 70A25 25 0 0 0 20 70a15 15 0 1 1 30 10"/>
<path d="M110 20a40 25 30 0 1 60 30a40 25 30 1 0 -40 60a20 20 0 0 0 10 -30" stroke="#c00"/>
<circle cx="200" cy="45" r="28.5"/>
<ellipse cx="190" cy="120" rx="35" ry="18" transform="rotate(20 190 120)" stroke="#06c"/>
<rect x="20" y="105" width="70" height="40" rx="12" ry="8"/>
</g></svg>
"""


def page(name):
    html = os.path.join(WORK, name + ".html")
    with open(html, "w") as f:
        f.write(f"<!doctype html><html><body style='margin:0;background:white'>"
                f"<img src='{name}.svg' style='display:block'></body></html>")
    return "file://" + os.path.abspath(html)


def main():
    os.makedirs(WORK, exist_ok=True)
    failures = []
    cases = []
    for name in FIGURES_TRIED:
        src = os.path.join(FIGURES, name + ".pts")
        svg, png = os.path.join(WORK, name + ".svg"), os.path.join(WORK, name + ".png")
        run([SPLICE, "convert", src, "-o", svg], cwd=FIGURES)
        run([SPLICE, "render", src, "-b", "white", "-o", png], cwd=FIGURES)
        head = open(svg).read(600)
        w, h = (re.search(f'{k}="([^"]*)"', head).group(1) for k in ("width", "height"))
        view = re.search(r'viewBox="([^"]*)"', head).group(1)
        if not (w.isdigit() and h.isdigit()):
            failures.append(f"{name}: width/height not whole pixels: {w} x {h}")
        if any(len(v.lstrip("-").replace(".", "")) > 8 for v in view.split()):
            failures.append(f"{name}: viewBox numbers longer than 8 digits: {view}")
        width, height = png_size(png)
        if (str(width), str(height)) != (w, h):
            failures.append(f"{name}: PNG {width}x{height} but SVG {w}x{h}")
        cases.append((name, png, page(name), width, height))
        short = os.path.join(WORK, name + ".min.svg")
        run([SPLICE, "convert", src, "--max-error", "0.1px", "-o", short], cwd=FIGURES)
        cases.append((name + ".min", png, page(name + ".min"), width, height))
    # SVG input: arcs of every flag pair, turned, and the round shapes, at TOL 0.05 px.
    arcs = os.path.join(WORK, "arcs.svg")
    with open(arcs, "w") as f:
        f.write(ARCS_SVG)
    arcs_png, arcs_short = os.path.join(WORK, "arcs.png"), os.path.join(WORK, "arcs.min.svg")
    run([SPLICE, "render", arcs, "-b", "white", "-o", arcs_png])
    run([SPLICE, "convert", arcs, "--max-error", "0.05", "-o", arcs_short])
    data = " ".join(re.findall(r' d="([^"]*)"', open(arcs_short).read()))
    if not re.search(r"[Aa][^A-Za-z]*[01][01]", data):
        failures.append(f"arcs.min.svg: no arc with packed flags in its path data: {data[:120]}")
    cases.append(("arcs.min", arcs_png, page("arcs.min"), *png_size(arcs_png)))
    firefox = browsers.Firefox(browsers.firefox_exe())
    try:
        for name, png, url, width, height in cases:
            for browser in ("chromium", "firefox"):
                shot = os.path.join(WORK, f"{name}-{browser}.png")
                if browser == "chromium":
                    browsers.chromium_screenshot(url, width, height, shot)
                else:
                    firefox.screenshot(url, width, height, shot)
                r = subprocess.run([SPLICE, "compare", shot, png, "--threshold", "0.1", "--ignore-antialiasing",
                                    "--max-diff-pixels", str(MAX_PIXELS)], capture_output=True, text=True)
                verdict = (r.stdout + r.stderr).strip().splitlines()[0]
                print(f"{browser:8} {name:17} {width}x{height}: {verdict}")
                if r.returncode != 0:
                    failures.append(f"{browser} {name}: {verdict}")
    finally:
        firefox.close()
    for f in failures:
        print("FAIL " + f)
    sys.exit(1 if failures else 0)


main()
