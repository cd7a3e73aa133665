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
        html = os.path.join(WORK, name + ".html")
        with open(html, "w") as f:
            f.write(f"<!doctype html><html><body style='margin:0;background:white'>"
                    f"<img src='{name}.svg' style='display:block'></body></html>")
        cases.append((name, png, "file://" + os.path.abspath(html), width, height))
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
                print(f"{browser:8} {name:13} {width}x{height}: {verdict}")
                if r.returncode != 0:
                    failures.append(f"{browser} {name}: {verdict}")
    finally:
        firefox.close()
    for f in failures:
        print("FAIL " + f)
    sys.exit(1 if failures else 0)


main()
