#!/usr/bin/python3
"""The benchmark table (bench/RESULTS.md): splice against its peers (or a floor) in the
same run, on the corpus of gen_corpus.py; prints medians, the ratio to the
peer, the target and whether it holds.  Absolute times on a shared machine
drift, so every target is a ratio measured here, now.

usage: bench/suite.py BUILD_DIR [--corpus DIR] [--work DIR] [--quick] [--runs N] [--only WORD]
  BUILD_DIR   holds splice, the graphics modules (libsplice-rsvg.so, libsplice-poppler.so), bench/flatten_bench
  --corpus    corpus directory (made by bench/gen_corpus.py when missing;
              default BUILD_DIR/bench-corpus)
  --work      scratch directory (default: a temporary one)
  --quick     1e6 instead of 1e7 points, no 1e6-cubic renders (minutes less)
  --only WORD only the rows of fit and offset against their input's size whose label holds
              WORD (e.g. `--only fit`, `--only offset`; no corpus needed), and flatten's end-to-end
              row when its label does (`--only optimal`: cubic_1e5.svg only)

Peers: rsvg-convert (Debian librsvg2-bin), numpy (python3-numpy), and the npm
packages @resvg/resvg-js, odiff-bin, pixelmatch, installed by this script
into BUILD_DIR/bench-npm/ with npm when npm is there; a missing peer is
reported with the command that installs it, and its rows are skipped.
Timing: hyperfine -N (warm-up 1) for medians, /usr/bin/time for peak RSS.
Needs Debian's python3 (numpy) and hyperfine.
"""
import json
import math
import glob
import random
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def have(cmd):
    return shutil.which(cmd) is not None


def sh(cmd, **kw):
    return subprocess.run(cmd, shell=isinstance(cmd, str), check=True, **kw)


def median_s(cmd, runs, work, ignore_failure=False, pipe=False):
    """Median wall seconds of a whole process (hyperfine -N)."""
    out = os.path.join(work, "hf.json")
    args = ["hyperfine", "-N", "--warmup", "1", "--runs", str(runs), "--export-json", out, "--style", "none"]
    if ignore_failure:
        args.append("-i")
    if pipe:
        args += ["--output", "pipe"]
    subprocess.run(args + [cmd], check=True, stdout=subprocess.DEVNULL)
    with open(out) as f:
        return json.load(f)["results"][0]["median"]


def peak_mib(cmd, pipe=False):
    """Peak RSS of one run (/usr/bin/time %M), stdout to a pipe when asked."""
    full = f"/usr/bin/time -f '%M' {cmd} 2>&1 >/dev/null" if not pipe else \
        f"/usr/bin/time -f '%M' sh -c '{cmd} | cat >/dev/null' 2>&1"
    r = subprocess.run(full, shell=True, capture_output=True, text=True)
    nums = re.findall(r"^(\d+)$", r.stdout, re.M)
    return int(nums[-1]) / 1024 if nums else float("nan")


def ensure_corpus(corpus, quick):
    need = ["figure.svg", "trivial.svg", "cubic_1e5.svg", "cubic_1e6.svg", "points_1e6.txt"]
    if not quick:
        need.append("points_1e7.txt")
    if all(os.path.exists(os.path.join(corpus, f)) for f in need):
        return
    args = ["/usr/bin/python3", os.path.join(HERE, "gen_corpus.py"), corpus]
    if quick:
        args.append("--small")
    print("making the corpus:", " ".join(args), flush=True)
    sh(args, stdout=subprocess.DEVNULL)


def svg_to_pts(svg, pts):
    """The cubics of a corpus cubic_*.svg as a bezier-spline .pts file."""
    if os.path.exists(pts):
        return
    d = re.search(r'<path[^>]*\sd="([^"]*)"', open(svg).read()).group(1)
    nums = d.replace("M", " ").replace("C", " ").split()
    with open(pts, "w") as f:
        f.write("basis bezier-spline\n")
        for i in range(0, len(nums) - 1, 2):
            f.write(f"{nums[i]} {nums[i + 1]}\n")


def npm_peers(build):
    """node_modules with resvg-js, odiff-bin and pixelmatch, or None."""
    prefix = os.path.join(build, "bench-npm")
    mods = os.path.join(prefix, "node_modules")
    want = ["@resvg/resvg-js", "odiff-bin", "pixelmatch"]
    if all(os.path.isdir(os.path.join(mods, w)) for w in want):
        return mods
    install = f"npm install --no-audit --no-fund --prefix {prefix} @resvg/resvg-js@2.6.2 odiff-bin@4 pixelmatch@5 pngjs@7"
    if have("npm") and have("node"):
        print("installing the npm peers:", install, flush=True)
        if subprocess.run(install, shell=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0:
            return mods
    print(f"skipped: npm peers not installed (apt-get install npm; {install})")
    return None


class Table:
    def __init__(self):
        self.rows = []

    def add(self, workload, ours, peer, ratio, target, ok):
        self.rows.append((workload, ours, peer, ratio, target, "pass" if ok else ("FAIL" if ok is not None else "-")))
        print(f"  {workload}: {ours} | {peer} | {ratio} | {target} | {self.rows[-1][5]}", flush=True)

    def skip(self, workload, why):
        self.rows.append((workload, "-", "-", "-", "-", "skipped: " + why))
        print(f"  {workload}: skipped: {why}", flush=True)

    def markdown(self):
        lines = ["| workload | splice | peer / floor | ratio | target | result |", "|---|---|---|---|---|---|"]
        lines += ["| " + " | ".join(r) + " |" for r in self.rows]
        return "\n".join(lines)


def growth_row(t, label, make, runs, w, only=None):
    """One row of the growth table: make(k) is the command at 1e4 and 1e5 pieces; the ratio of
    the median times against ≤ 15× (a quadratic part would make it near 100×)."""
    if only and only not in label:
        return
    a = median_s(make("1e4"), max(2, runs // 2), w)
    b = median_s(make("1e5"), max(1, runs // 5), w)
    t.add(label, f"{ms(a)} → {ms(b)}", "linear: 10×", f"{b / a:.1f}×", "≤ 15×", b / a <= 15)


def fit_growth_rows(t, splice, w, runs, only=None):
    """`fit` grows about linearly with its input: 1e4 and 1e5 pieces of bench/fit_inputs.py's
    seeded inputs (a curly walk of cubics, random cubics in one box, noisy points for c2), the
    ratio of the times (a quadratic part would make it near 100×; random cubics in a box made
    a global nearest-point search grow as n^1.4)."""
    sys.path.insert(0, HERE)
    import fit_inputs
    for k in ("1e4", "1e5"):
        n = int(float(k))
        fit_inputs.write("curly", n, f"{w}/curly_{k}.svg")
        fit_inputs.write("box", n, f"{w}/box_{k}.svg")
        fit_inputs.write("noisy", n, f"{w}/noisy_{k}.txt")
    for label, make in (
            ("`fit` of a curly walk of cubics (SVG), 1e4 → 1e5 cubics",
             lambda k: f"{splice} fit {w}/curly_{k}.svg --tolerance 0.5 -o {w}/fit.svg"),
            ("`fit --tolerance 5` of random cubics in a 1000² box, 1e4 → 1e5 cubics",
             lambda k: f"{splice} fit {w}/box_{k}.svg --tolerance 5 -o {w}/fit.svg"),
            ("`fit --continuity c2`, 1e4 → 1e5 noisy points",
             lambda k: f"{splice} fit {w}/noisy_{k}.txt --tolerance 0.2 --continuity c2 -o {w}/fit2.svg")):
        growth_row(t, label, make, runs, w, only)


def ms(s):
    return f"{s * 1e3:.1f} ms" if s < 1 else f"{s:.2f} s"


FLATTEN_END_TO_END = "`flatten --method optimal` end to end, cubic_1e5.svg at 3 decimals, flatness 0.1"


def flatten_end_to_end_row(t, splice, corpus, w, runs):
    """End to end, as the issue measured it: the corpus's cubic_1e5.svg (3 decimals, a small kink
    at every joint) as Bézier text, flattened at 0.1 by `splice flatten`, optimal against subdivide."""
    bez = f"{w}/c1e5.bez"
    sh(f"{splice} convert {corpus}/cubic_1e5.svg --to bezier -o {bez}")
    a = median_s(f"{splice} flatten {bez} --flatness 0.1 --method optimal -o {w}/flat.txt", 2 * runs, w)
    b = median_s(f"{splice} flatten {bez} --flatness 0.1 --method subdivide -o {w}/flat.txt", 2 * runs, w)
    t.add(FLATTEN_END_TO_END, ms(a), f"`--method subdivide` {ms(b)}", f"{a / b:.2f}×", "≤ 1.0× subdivide", a / b <= 1.0)


def growth_rows(t, splice, w, runs, only=None):
    """The rows of fit and offset against the size of their input (issue 21): 1e4 and 1e5
    pieces, the ratio of the times; `only`: the rows whose label holds that word."""
    # fit's rows on bench/fit_inputs.py's inputs; offset's on a smooth random walk of cubics as
    # an SVG path and on random cubics in a box (bench/offset_growth.py), the input whose
    # crossings made the old loop rule quadratic.
    fit_growth_rows(t, splice, w, runs, only)
    sys.path.insert(0, HERE)
    import fit_inputs
    for k in ("1e4", "1e5"):
        with open(f"{w}/walk_{k}.svg", "w") as f:
            f.write(fit_inputs.walk_svg(int(float(k)), turn=0.15))
        fit_inputs.write("box", int(float(k)), f"{w}/random_{k}.svg", seed=21)  # offset_growth.py's random
    for label, make in (
            ("`offset` of an SVG path, 1e4 → 1e5 cubics",
             lambda k: f"{splice} offset {w}/walk_{k}.svg --distance 4 --tolerance 0.01 -o {w}/off.svg"),
            ("`offset --outline --dash 2,1`, 1e4 → 1e5 cubics",
             lambda k: f"{splice} offset {w}/walk_{k}.svg --distance 1 --tolerance 0.01 --outline --dash 2,1 -o {w}/dash.svg"),
            ("`offset` of random cubics in a box (bench/offset_growth.py), 1e4 → 1e5 cubics",
             lambda k: f"{splice} offset {w}/random_{k}.svg --distance 2 --tolerance 0.01 -o {w}/off.svg")):
        growth_row(t, label, make, runs, w, only)


def main(argv):
    args = argv[1:]
    if not args or args[0].startswith("-"):
        print(__doc__)
        return 64
    build = os.path.abspath(args[0])
    opt = {"--corpus": os.path.join(build, "bench-corpus"), "--work": None, "--runs": "5", "--only": None}
    quick = "--quick" in args
    for k in opt:
        if k in args:
            opt[k] = args[args.index(k) + 1]
    runs = int(opt["--runs"])
    if not have("hyperfine"):
        print("skipped: the issue table needs hyperfine (apt-get install hyperfine)")
        return 0
    work = opt["--work"] or tempfile.mkdtemp(prefix="splice-suite-")
    os.makedirs(work, exist_ok=True)  # a --work folder that does not exist yet
    corpus = os.path.abspath(opt["--corpus"])
    splice = os.path.join(build, "splice")
    t = Table()
    w = work
    if opt["--only"]:  # only rows of the growth table, and flatten's end-to-end row
        growth_rows(t, splice, w, runs, opt["--only"])
        if opt["--only"] in FLATTEN_END_TO_END:  # needs only cubic_1e5.svg of the corpus
            if not os.path.exists(f"{corpus}/cubic_1e5.svg"):
                sh(["/usr/bin/python3", os.path.join(HERE, "gen_corpus.py"), corpus, "--small"])
            flatten_end_to_end_row(t, splice, corpus, w, runs)
        print()
        print(t.markdown())
        return 0
    ensure_corpus(corpus, quick)

    # start-up: convert a 10-point .pts to an SVG file, against a C++ hello world
    with open(os.path.join(w, "ten.pts"), "w") as f:
        f.write("".join(f"{i * 10} {(i * 37) % 23}\n" for i in range(10)))
    hello = os.path.join(w, "hello")
    with open(hello + ".cpp", "w") as f:
        f.write('#include <cstdio>\nint main() { std::puts("hello"); }\n')
    sh(["g++", "-O2", hello + ".cpp", "-o", hello])
    a = median_s(f"{splice} convert {w}/ten.pts -o {w}/ten.svg", 4 * runs, w)
    b = median_s(hello, 4 * runs, w)
    t.add("start-up: `convert` 10-point .pts → SVG file", ms(a), f"C++ hello world {ms(b)}", f"{a / b:.2f}×", "≤ 1.3×", a / b <= 1.3)

    # start-up: render the same to PNG, against rsvg-convert on a trivial SVG
    a = median_s(f"{splice} render {w}/ten.pts -o {w}/ten.png", 4 * runs, w)
    if have("rsvg-convert"):
        b = median_s(f"rsvg-convert -o {w}/trivial.png {corpus}/trivial.svg", 4 * runs, w)
        t.add("start-up: `render` 10-point .pts → PNG", ms(a), f"rsvg-convert trivial SVG {ms(b)}", f"{a / b:.2f}×", "≤ 0.5×", a / b <= 0.5)
    else:
        t.skip("start-up: `render` 10-point .pts → PNG", f"{ms(a)}; rsvg-convert missing (apt-get install librsvg2-bin)")

    # points → Catmull-Rom → path data, stdout a pipe, against the numpy script
    n = "1e6" if quick else "1e7"
    pts = f"{corpus}/points_{n}.txt"
    cmd = f"{splice} convert --basis catmull-rom {pts} --to path"
    a = median_s(cmd, max(1, runs // 2), w, pipe=True)
    mem = peak_mib(cmd, pipe=True)
    try:
        import numpy  # noqa: F401
        b = median_s(f"/usr/bin/python3 {HERE}/numpy_catmull.py {pts} {w}/np_out.txt", 1 if not quick else 3, w)
        t.add(f"{n} points Catmull-Rom → `--to path` (stdout a pipe)", f"{ms(a)}, {mem:.0f} MiB", f"numpy script {ms(b)}",
              f"{b / a:.1f}× faster", "≥ 12× numpy, ≤ 32 MiB", b / a >= 12 and mem <= 32)
    except ImportError:
        t.skip(f"{n} points Catmull-Rom → `--to path`", f"{ms(a)}, {mem:.0f} MiB; numpy missing (apt-get install python3-numpy)")

    # 1e6 cubics SVG (48 MB) → path data
    svg6 = f"{corpus}/cubic_1e6.svg"
    a = median_s(f"{splice} convert {svg6} --to path -o {w}/c6.path", max(1, runs // 2), w)
    rate = os.path.getsize(svg6) / a / 1e6
    t.add("1e6 cubics SVG (48 MB) → `--to path`", f"{rate:.0f} MB/s ({ms(a)})", "in-process parser ≈ 600 MB/s (path_data_bench)", "-",
          "≥ 150 MB/s end to end", rate >= 150)

    mods = npm_peers(build)
    resvg = f"{HERE}/js/resvg_render.js"

    def resvg_cmd(svg, out, width):
        return f"sh -c 'NODE_PATH={mods} exec node {resvg} {svg} {out} {width}'"

    # 1e5 (and 1e6) cubics → 1024² PNG, splice from .pts, resvg-js from the SVG
    for k, do in (("1e5", True), ("1e6", not quick)):
        label = f"{k} cubics → 1024² PNG (splice from .pts)"
        if not do:
            t.skip(label, "--quick")
            continue
        p = f"{w}/cubic_{k}.pts"
        svg_to_pts(f"{corpus}/cubic_{k}.svg", p)
        r = 3 if k == "1e5" else 2  # 1e6: one run was within noise of the peer (2026-12-17: 1.10× once, 0.84× over 3)
        cmd = f"{splice} render {p} -o {w}/c{k}.png --width 1024"
        a = median_s(cmd, r, w)
        mem = peak_mib(cmd)
        if not mods:
            t.skip(label, f"{ms(a)}, {mem:.0f} MiB; resvg-js missing")
            continue
        pc = resvg_cmd(f"{corpus}/cubic_{k}.svg", f"{w}/c{k}.resvg.png", 1024)
        b = median_s(pc, r, w)
        pm = peak_mib(pc)
        target = "≤ 1.0× resvg-js" + (", ≤ 200 MiB" if k == "1e6" else "")
        t.add(label, f"{ms(a)}, {mem:.0f} MiB", f"resvg-js {ms(b)}, {pm:.0f} MiB", f"{a / b:.2f}×", target,
              a / b <= 1.0 and (k == "1e5" or mem <= 200))

    # lecture figure → 4096² PNG
    fig = f"{corpus}/figure.svg"
    a = median_s(f"{splice} render {fig} -o {w}/fig.png --width 4096", runs, w)
    size = os.path.getsize(f"{w}/fig.png")
    peers = []
    if mods:
        b = median_s(resvg_cmd(fig, f"{w}/fig.resvg.png", 4096), runs, w)
        peers.append(f"resvg-js {ms(b)}")
    if have("rsvg-convert"):
        c = median_s(f"rsvg-convert -w 4096 -o {w}/fig.rsvg.png {fig}", runs, w)
        peers.append(f"rsvg-convert {ms(c)}")
    if mods:
        t.add("lecture figure (193 shapes) → 4096² PNG", f"{ms(a)} ({size / 1e6:.2f} MB)", ", ".join(peers),
              f"{a / b:.2f}× resvg-js", "≤ 0.5× resvg-js", a / b <= 0.5)
    else:
        t.skip("lecture figure → 4096² PNG", f"{ms(a)}; resvg-js missing")

    # compare two 4096² PNGs, writing a diff, against odiff (also writing one)
    odiff = os.path.join(mods, ".bin", "odiff") if mods else None
    if mods and os.path.exists(f"{w}/fig.resvg.png"):
        a = median_s(f"{splice} compare {w}/fig.png {w}/fig.resvg.png --diff {w}/d.png", runs, w, ignore_failure=True)
        b = median_s(f"{odiff} {w}/fig.png {w}/fig.resvg.png {w}/d.odiff.png", runs, w, ignore_failure=True)
        t.add("`compare` two 4096² PNGs, writing a diff", ms(a), f"odiff {ms(b)}", f"{a / b:.2f}×", "≤ 0.6× odiff", a / b <= 0.6)
    else:
        t.skip("`compare` two 4096² PNGs", "odiff-bin / resvg-js missing")

    # flattening, in process (bench/flatten_bench): optimal against the bound, halving's speed as the peer
    fb = os.path.join(build, "bench", "flatten_bench")
    if os.path.exists(fb):
        out = subprocess.run([fb, "100000"], capture_output=True, text=True, check=True).stdout
        rows = {(m.group(1), m.group(2)): m.groups() for m in
                re.finditer(r"^(\w+)\s+([\d.]+)\s+(\d+)\s+(\d+)\s+(\d+)\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)$", out, re.M)}
        o, s = rows[("optimal", "0.1")], rows[("subdivide", "0.1")]
        ratio, mseg, sub_ratio, sub_mseg = float(o[5]), float(o[9]), float(s[5]), float(s[9])
        t.add("`flatten --method optimal`, 1e5 cubics, tol 0.1 (in process)", f"{ratio:.3f}× bound, {mseg:.1f} M seg/s",
              f"recursive halving {sub_mseg:.1f} M seg/s at {sub_ratio:.2f}× the bound", f"{mseg / sub_mseg:.2f}× halving's speed",
              "≤ 1.10× bound at ≥ 25 M seg/s", ratio <= 1.10 and mseg >= 25)
        # The same chain rounded to 3 decimals, as a file written so: a small kink at every joint.
        out = subprocess.run([fb, "100000", "--round", "3"], capture_output=True, text=True, check=True).stdout
        rows = {(m.group(1), m.group(2)): m.groups() for m in
                re.finditer(r"^(\w+)\s+([\d.]+)\s+(\d+)\s+(\d+)\s+(\d+)\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)$", out, re.M)}
        o, s = rows[("optimal", "0.1")], rows[("subdivide", "0.1")]
        ratio, sub_ratio = float(o[5]), float(s[5])
        t.add("`flatten --method optimal`, the same chain rounded to 3 decimals", f"{ratio:.3f}× bound ({o[2]} segments)",
              f"recursive halving {sub_ratio:.2f}× the bound", f"{sub_ratio / ratio:.2f}× fewer", "≤ 1.10× bound", ratio <= 1.10)
    else:
        t.skip("flatten", f"{fb} not built (cmake -DSPLICE_BUILD_BENCH=ON)")

    flatten_end_to_end_row(t, splice, corpus, w, runs)

    # 1000 small figures: one batch `render *.pts -o DIR/ -j 2` against 1000 rsvg-convert runs
    # on the same figures as SVG (convert's, made beforehand, not timed).
    name = "1000 small figures → PNG in one `render -j 2`"
    if have("rsvg-convert"):
        figs = os.path.join(w, "figs")
        os.makedirs(figs, exist_ok=True)
        rng = random.Random(20261217)
        for i in range(1000):
            with open(os.path.join(figs, f"f{i:04d}.pts"), "w") as f:
                f.write("basis catmull-rom\n" + "".join(f"{rng.uniform(0, 6):.3f} {rng.uniform(0, 4):.3f}\n" for _ in range(8)))
        sh(f"{splice} convert {figs}/*.pts -o {figs}/", stdout=subprocess.DEVNULL)
        svgs = sorted(glob.glob(os.path.join(figs, "*.svg")))
        with open(os.path.join(w, "rsvg_loop.sh"), "w") as f:
            f.write("".join(f"rsvg-convert -o {w}/r.png {x}\n" for x in svgs))
        a = median_s(f"sh -c '{splice} render {figs}/*.pts -o {w}/batch/ -j 2'", max(2, runs // 2), w)
        b = median_s(f"sh {w}/rsvg_loop.sh", 2, w)
        t.add(name, f"{a:.2f} s", f"1000 rsvg-convert runs {b:.2f} s", f"{b / a:.1f}× faster", "≥ 5× faster", b / a >= 5)
    else:
        t.skip(name, "rsvg-convert missing (apt-get install librsvg2-bin)")

    growth_rows(t, splice, w, runs)

    print()
    print(t.markdown())
    if not opt["--work"]:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
