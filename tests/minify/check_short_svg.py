#!/usr/bin/env python3
"""The short document of `convert --max-error` for SVG input, through the real binary.

Usage: check_short_svg.py SPLICE CASES_DIR [CONFORMANCE_DIR]

For every SVG of CASES_DIR (committed hostile cases) and of CONFORMANCE_DIR's
shapes/ and structure/ (resvg's tests beside the project; skipped when absent):
convert --max-error TOL (TOL = 1e-4 of the viewBox's larger side, as
bench/minify_peers.py uses at least), then
  1. the output is well-formed XML;
  2. `splice distance ORIG MIN --max-distance TOL` passes (every curve within
     TOL, an independent check of the geometry);
  3. `splice render` (librsvg) of both gives the same PNG within the stated
     limits: a pixel counts as different when a channel differs by more than
     CHANNEL (anti-aliased edges shift by at most TOL); at most PIXELS differ;
  4. it is not larger than the input;
and, without --max-error, the output is the same as before this mode existed
(the XML declaration and comments are still there: the exact mode is untouched).
Then the hostile cases' own expectations (ids used by <use>/url(), CSS,
inherited values, xml:space, text content, editors' data) are checked.
"""
import os, re, subprocess, sys, tempfile
import xml.dom.minidom

CHANNEL = 64   # largest channel difference of an edge pixel that still counts as equal
PIXELS = 40    # differing pixels allowed per picture (of 40 000 at 200×200)

splice, cases = sys.argv[1], sys.argv[2]
conf = sys.argv[3] if len(sys.argv) > 3 else ""
tmp = tempfile.mkdtemp(prefix="splice-short-svg-")
fails = []


def run(*cmd):
    return subprocess.run(list(cmd), capture_output=True, text=True)


def tol_of(path):
    m = re.search(r'viewBox="([^"]*)"', open(path, encoding="utf-8").read())
    side = max(float(x) for x in m.group(1).replace(",", " ").split()[2:]) if m else 100
    return f"{1e-4 * side:.3g}"


def check(path):
    name = os.path.basename(path)
    tol = tol_of(path)
    out = os.path.join(tmp, name)
    r = run(splice, "convert", "--max-error", tol, path, "-o", out)
    if r.returncode != 0:
        fails.append(f"{path}: convert --max-error failed: {r.stderr.strip()}")
        return None
    text = open(out, encoding="utf-8").read()
    try:
        xml.dom.minidom.parseString(text.encode("utf-8"))
    except Exception as e:
        fails.append(f"{path}: output is not well-formed XML: {e}")
    d = run(splice, "distance", path, out, "--max-distance", tol)
    if d.returncode != 0 and "no curves" not in d.stderr:
        fails.append(f"{path}: distance above TOL {tol}: {d.stdout.strip()[-160:]} {d.stderr.strip()[-160:]}")
    a, b = os.path.join(tmp, "a.png"), os.path.join(tmp, "b.png")
    ra, rb = run(splice, "render", path, "-o", a), run(splice, "render", out, "-o", b)
    if (ra.returncode == 0) != (rb.returncode == 0):
        fails.append(f"{path}: render of the original {'worked' if ra.returncode == 0 else 'failed'}, "
                     f"of the short one not: {rb.stderr.strip()}")
    elif ra.returncode == 0:
        limits = ["--channel-tolerance", str(CHANNEL), "--max-diff-pixels", str(PIXELS)]
        c = run(splice, "compare", b, a, *limits)
        if c.returncode != 0:
            # Where the exact conversion already reads the input otherwise than
            # librsvg (invalid data), the short one must match the exact one.
            x, xa = os.path.join(tmp, "exact-" + name), os.path.join(tmp, "x.png")
            if run(splice, "convert", path, "-o", x).returncode == 0 and run(splice, "render", x, "-o", xa).returncode == 0 \
                    and run(splice, "compare", xa, a, *limits).returncode != 0:
                print(f"NOTE: {path}: the exact conversion already renders otherwise than the original; "
                      "the short one is compared with it")
                c = run(splice, "compare", b, xa, *limits)
        if c.returncode != 0:
            fails.append(f"{path}: renders differ beyond {PIXELS} pixels (channel tolerance {CHANNEL}): {c.stdout.strip()}")
    if os.path.getsize(out) > os.path.getsize(path):
        fails.append(f"{path}: short output ({os.path.getsize(out)} B) larger than the input ({os.path.getsize(path)} B)")
    return text


inputs = sorted(os.path.join(cases, f) for f in os.listdir(cases) if f.endswith(".svg"))
if conf and os.path.isdir(conf):
    for sub in ("shapes", "structure"):
        for root, _, files in sorted(os.walk(os.path.join(conf, sub))):
            inputs += [os.path.join(root, f) for f in sorted(files) if f.endswith(".svg")]
else:
    print(f"conformance SVGs absent ({conf or 'not given'}): only the committed cases")
short = {}
for p in inputs:
    short[p] = check(p)

# The exact mode is untouched: declaration, comments and ids as they were.
e = os.path.join(tmp, "exact.svg")
editor = os.path.join(cases, "editor.svg")
if run(splice, "convert", editor, "-o", e).returncode != 0:
    fails.append("editor.svg: exact convert failed")
else:
    t = open(e, encoding="utf-8").read()
    for want in ('<?xml version="1.0" encoding="UTF-8"?>', "<!-- Created with Inkscape", "<metadata", 'id="path10"'):
        if want not in t:
            fails.append(f"editor.svg: the exact output lost {want!r}")


def expect(case, ok, what):
    text = short.get(os.path.join(cases, case))
    if text is not None and not ok(text):
        fails.append(f"{case}: {what}: {text}")


# ids: kept when used (href, url(), CSS), dropped otherwise.
expect("use-and-gradient.svg", lambda t: all(f'id="{i}"' in t for i in ("base", "grad", "dot")), "a used id was dropped")
expect("use-and-gradient.svg", lambda t: 'id="unused"' not in t and 'id="uses"' not in t and 'id="e"' not in t,
       "an id nothing refers to stayed")
# What a <use> draws keeps its initial values (they override the <use>'s).
expect("use-and-gradient.svg", lambda t: re.search(r'<circle id="dot" fill="#000" stroke-width="1"', t), "the used circle lost its own fill or stroke-width")
expect("use-and-gradient.svg", lambda t: 'stop-color="red"' in t and 'stop-color="#00f"' in t and 'stroke="#000"' in t,
       "colours not in their shortest form")
expect("use-and-gradient.svg", lambda t: "<ellipse" in t and "<?xml" not in t and "<!--" not in t, "ellipse not kept, or declaration/comment left")
# Inherited: a child's initial value overriding its parent's stays; one that overrides nothing goes.
expect("inherit.svg", lambda t: '<path fill="#000" stroke="none"' in t, "the child's fill/stroke over its parent's were dropped")
expect("inherit.svg", lambda t: 'stroke-width="1" stroke-linejoin="miter"' in t, "the child's stroke-width/linejoin over its parent's were dropped")
expect("inherit.svg", lambda t: '<circle visibility="visible"' in t, "visibility=visible inside a hidden group was dropped")
expect("inherit.svg", lambda t: re.search(r'<g style="fill: orange"><path fill="#000"', t), "fill over a style-set fill dropped")
expect("inherit.svg", lambda t: 'opacity="1"' not in t and 'display="inline"' not in t and 'fill-rule' not in t and
       'stroke-width="1.0"' not in t and '<path stroke="#000" d="M5 195' in t, "initial values that override nothing stayed")
# CSS: ids, element names and initial values all stay.
expect("style.svg", lambda t: 'id="a"' in t and 'id="c"' in t and "<style>" in t, "ids or the sheet lost under CSS")
expect("style.svg", lambda t: t.count("<rect") == 2 and t.count('fill="#000"') == 3 and t.count("<g") == 2,
       "shapes, groups or initial values changed under CSS selectors")
# Text: content and xml:space regions as they were.
# title/desc: read with their ends trimmed (accessible names, tooltips); inside, and under xml:space="preserve", as they are.
expect("text-space.svg", lambda t: "<title>Text  content and xml:space</title>" in t and
       "<desc>Whitespace in text, title and desc is content.</desc>" in t and
       '<desc xml:space="preserve">  preserved  </desc>' in t, "title/desc text changed beyond its ends")
expect("text-space.svg", lambda t: ">Hello <tspan" in t and "</tspan> world<" in t and ">  two   spaces  <" in t and
       "<g xml:space=\"preserve\">\n    <text" in t and "> a <tspan> b </tspan> c <" in t and "<![CDATA[<cdata> & text]]>" in t,
       "text content or preserved whitespace changed")
# Editors' data, metadata, namespaces, comments, processing instructions: gone.
expect("editor.svg", lambda t: not re.search(r"inkscape|sodipodi|metadata|rdf|xmlns:dc|xmlns:cc|xmlns:svg|<\?|<!--|<defs|version=", t),
       "editor data, metadata, unused namespaces, PIs or comments left")
expect("editor.svg", lambda t: "<circle" in t and "<rect" in t and 'ry="10"' in t, "circle or rounded rect not kept as elements")
# Structure: <switch>'s and <clipPath>'s groups stay; bare groups, empty groups go; a filtered empty group stays.
expect("structure.svg", lambda t: "<switch><g><circle" in t and 'clip-path="url(#clip)"><path' in t and 'filter="url(#f)"' in t and
       t.count("<g") == 4 and "<title>a rect with a child</title></path>" in t, "groups collapsed wrongly, or a shape's child kept")

# Shapes: an auto radius resolved as SVG 2 says; one radius for both axes is a <circle>.
expect("shapes-auto.svg", lambda t: '<circle fill="green" cx="30" cy="30" r="20"/>' in t and
       '<circle fill="olive" cx="80" cy="30" r="20"/>' in t and '<circle fill="navy" cx="130" cy="30" r="20"/>' in t,
       "an ellipse with one radius (negative, missing or equal) is not the circle it draws")
expect("shapes-auto.svg", lambda t: '<ellipse fill="teal" cx="170" cy="30" rx="30" ry="15"/>' in t and
       '<ellipse fill="purple" cx="25%" cy="40%" rx="10%"/>' in t and '<ellipse fill="maroon" cx="100" cy="80" rx="10" ry="10"><animate' in t,
       "an auto radius under a non-uniform scale, a percentage or an animated ellipse written wrongly")
expect("shapes-auto.svg", lambda t: '<rect fill="green" x="10" y="100" width="40" height="40" ry="8"/>' in t and
       '<rect fill="olive" x="60" y="100" width="40" height="20" ry="20"/>' in t and '<path fill="navy" d="M110 100' in t and
       'rx="10" ry="20"' in t and '<path fill="gray"' in t, "rect corners not resolved (negative, auto, clamped, scaled)")

# A shape's written transform: shortest numbers within what is left of TOL; exact under markers.
expect("transform-round.svg", lambda t: 'transform="matrix(1 0 -1 1 100 0)"' in t and 'transform="translate(1e+05)"' in t and
       'transform="matrix(1 0 0.33333 1 -50 0)"' in t and 'transform="matrix(1 0 -1.0000000000349063 1 180 0)"' in t,
       "a written transform not shortened within TOL, or shortened under markers")
# A shape whose children are all left out is closed at once.
expect("shapes-auto.svg", lambda t: re.search(r'<path fill="lime" d="[^"]*"/>', t), "a shape whose children are left out not closed at once")

# Straight runs: one line; spikes and marked vertices stay; no M after Z where the pen already is.
expect("lines.svg", lambda t: 'd="M10 10H90V90"' in t and 'd="M10 100l50 50"' in t and 'd="M120 20h60-30"' in t and
       'd="M120 60h30 30"' in t, "a straight run not one line, or a spike or marked vertex merged")
expect("lines.svg", lambda t: 'd="M120 100v20l20-20Zl60 60H120"' in t and 'v20ZH10"' in t, "a move to where Z left the pen written")
expect("lines.svg", lambda t: 'd="M150 190Zm15 0Z"' in t and 'stroke="red"' not in t, "a Z of no length kept with butt caps, or dropped with round ones")

# Groups: one child takes the group's inherited attributes; children's common ones go to the group.
expect("groups.svg", lambda t: '<path fill="green" font-size="10" d=' in t and '<g font-size="10"><path font-size="2em"' in t and
       '<g fill="olive"><title>olive</title>' in t and '<g opacity=".5">' in t, "a group given to its child wrongly, or kept needlessly")
expect("groups.svg", lambda t: '<g fill="none" stroke-width="6" stroke-linecap="round"><path stroke="green" d=' in t and
       '<g fill="none"><path stroke="green" stroke-width="6"' in t, "children's common attributes not on the group, or a rescaled stroke-width moved")
expect("groups.svg", lambda t: '<g fill="purple"><path id="r"' in t and '<switch><g fill="gray">' in t,
       "what a <use> draws, or a <switch>'s child, changed")
expect("groups.svg", lambda t: 'x="20"' not in t and '<path fill="lime"' in t, "x/y/width on a group kept")

# Drawn larger (a <use>'s scale, a nested viewBox, a written group transform): TOL divided by it.
expect("turned.svg", lambda t: '<rect transform="rotate(-15 140 40)" x="110" y="20" width="60" height="40" ry="8"/>' in t and
       re.search(r'<circle transform="[^"]*" cx="50" cy="140" r="12.5"/>', t),
       "a shape under its own transform baked into a longer path instead of kept as the element with it")
expect("scaled.svg", lambda t: t.count('d="M.1.1H.7173V.75"') == 3, "a shape drawn larger than its units not given TOL over that scale")

for f in fails:
    print("FAIL:", f)
print(f"{len(inputs)} SVGs checked, {len(fails)} failures")
sys.exit(1 if fails else 0)
