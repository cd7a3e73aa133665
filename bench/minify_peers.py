#!/usr/bin/env python3
"""splice convert --max-error against svgo 4 (default preset) on the same SVG.

Usage: bench/minify_peers.py SPLICE_BINARY [BUILD_DIR]   (bench/run.d/55-minify)

For each input (the gallery figures as convert's exact SVG, and a path-heavy
SVG): svgo's output and its Hausdorff distance from the original (`splice
distance`); TOL = max(that distance, 1e-4 of the drawing's larger side),
rounded up to 3 significant digits;
splice convert --max-error TOL from the same original (the .pts for a figure,
the SVG itself otherwise), checked by `splice distance --max-distance TOL`.
Bytes of the whole file and of the `d` data alone, against the target
≤ 0.8× svgo's; time of one splice process (median of 5, its start-up counted)
against svgo's optimize() in-process, node's start-up and svgo's import not
counted: both svgo's first call (what one `svgo in.svg` pays beyond node's
start: svgo's code not yet compiled by the JIT) and its warm median of 5 (svgo
inside a long-running process). svgo missing: skipped with its install
command.
"""
import math, os, re, statistics, subprocess, sys, tempfile, time

here = os.path.dirname(os.path.abspath(__file__))
src = os.path.dirname(here)


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def timed(cmd):
    """Seconds of one run of cmd, as a shell or make runs it (spawn to exit)."""
    t = time.perf_counter()
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t


def d_bytes(path):
    return sum(len(m) for m in re.findall(r'\sd="([^"]*)"', open(path).read()))


def extent(svg):
    vb = re.search(r'viewBox="([^"]*)"', open(svg).read())
    if not vb:
        return 1.0
    v = [float(x) for x in vb.group(1).replace(",", " ").split()]
    return max(v[2], v[3])


def distance(a, b, splice):
    # JSON: the shortest number that reads back exactly (the text's 8 digits
    # may round below the distance itself)
    r = run([splice, "distance", a, b, "--json"])
    m = re.search(r'"distance": ([0-9.e+-]+)', r.stdout)
    return float(m.group(1)) if m else float("nan")


def ceil3(x):
    """x rounded up to 3 significant digits: a TOL a user would type, never below
    svgo's own distance (rounded to nearest, 1.414 became 1.41 and svgo's output
    failed it); at most 1 % above it."""
    step = 10 ** (math.floor(math.log10(x)) - 2)
    t = float(f"{math.ceil(x / step - 1e-9) * step:.3g}")
    while t < x:
        t = float(f"{t + step:.3g}")
    return t


def main(argv):
    splice = os.path.abspath(argv[1])
    build = argv[2] if len(argv) > 2 else os.path.join(src, "build")
    mods = os.path.join(build, "bench-npm", "node_modules")
    install = f"npm install --no-audit --no-fund --prefix {build}/bench-npm svgo@4"
    if not os.path.isdir(os.path.join(mods, "svgo")) or run(["node", "--version"]).returncode != 0:
        print(f"minify vs svgo: skipped (svgo missing: {install})")
        return 0
    work = tempfile.mkdtemp(prefix="splice-minify-")
    inputs = []
    figs = os.path.join(src, "examples", "figures")
    for f in sorted(os.listdir(figs)):
        if f.endswith(".pts"):
            name = f[:-4]
            svg = os.path.join(work, name + ".svg")
            if run([splice, "convert", os.path.join(figs, f), "-o", svg]).returncode == 0:
                inputs.append((name, svg, os.path.join(figs, f)))
    heavy = os.path.join(work, "heavy.svg")
    with open(heavy, "w") as h:
        h.write('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 1000 1000">\n')
        for i in range(300):
            h.write(f'<path transform="rotate({i * 1.2} 500 500)" d="M{100 + i * 1.3333333:.7f} {50 + i * 2.7777777:.7f} '
                    f'c10.123456 -20.654321 30.111111 5.5 40.987654 0 s20.333333 10 30.121212 -5 '
                    f'a15.5 10.25 30 0 1 20.5 12.75 h10.333 v-7.777 l3.14159 2.71828z"/>\n')
        h.write("</svg>\n")
    inputs.append(("heavy (300 paths, arcs, transforms)", heavy, heavy))
    # The conformance SVGs beside the project (../shared/conformance: resvg's
    # shapes and transform tests), when present.
    conf = os.path.join(os.path.dirname(src), "shared", "conformance", "resvg")
    for sub in ("shapes", "structure/transform"):
        top = os.path.join(conf, sub)
        if not os.path.isdir(top):
            continue
        for root, _, files in sorted(os.walk(top)):
            for f in sorted(files):
                if f.endswith(".svg"):
                    p = os.path.join(root, f)
                    inputs.append((os.path.relpath(p, conf), p, p))
    print("| input | TOL | splice bytes (d) | svgo bytes (d) | whole | d | splice distance | splice ms | svgo ms first / warm | time vs first / warm |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    fails = 0
    met = {"whole": 0, "d": 0, "time": 0, "warm": 0, "rows": 0}
    for name, svg, source in inputs:
        out_svgo = os.path.join(work, "o.svgo.svg")
        r = run(["node", os.path.join(here, "svgo_peer.mjs"), mods, svg, out_svgo, "5"])
        if r.returncode != 0:
            print(f"| {name} | svgo failed: {r.stderr.strip()[:80]} |")
            continue
        svgo_first, svgo_s = (float(x) for x in r.stdout.split())
        tol = max(distance(svg, out_svgo, splice), 1e-4 * extent(svg))
        tol = ceil3(tol) if tol > 0 else 1e-4
        out = os.path.join(work, "o.splice.svg")
        cmd = [splice, "convert", "--max-error", repr(tol), source, "-o", out]
        ok = run(cmd).returncode == 0
        times = [timed(cmd) for _ in range(5)]
        check = run([splice, "distance", svg, out, "--max-distance", repr(tol)])
        dist = distance(svg, out, splice)
        if not ok:
            print(f"| {name} | {tol:.3g} | splice failed: {run(cmd).stderr.strip()[:80]} |")
            continue
        sb, vb = os.path.getsize(out), os.path.getsize(out_svgo)
        sd, vd = d_bytes(out), d_bytes(out_svgo)
        sp = statistics.median(times)
        met["rows"] += 1
        met["whole"] += sb <= 0.8 * vb
        met["d"] += vd == 0 or sd <= 0.8 * vd
        met["time"] += sp <= svgo_first
        met["warm"] += sp <= svgo_s
        good = ok and check.returncode == 0
        fails += not good
        mark = lambda x, lim: f"{x:.2f}×" + ("" if x <= lim else " ✗")
        print(f"| {name} | {tol:.3g} | {sb} ({sd}) | {vb} ({vd}) | {mark(sb / vb, 0.8)} | {mark(sd / vd, 0.8) if vd else '-'} | "
              f"{dist:.3g}{'' if good else ' ✗ above TOL'} | {sp * 1e3:.1f} | {svgo_first * 1e3:.1f} / {svgo_s * 1e3:.1f} | "
              f"{mark(sp / svgo_first, 1.0)} / {mark(sp / svgo_s, 1.0)} |")
    floor = statistics.median(timed(["/bin/true"]) for _ in range(20))
    print("target: bytes ≤ 0.8× svgo (whole file and d), distance ≤ TOL, time ≤ 1.0× svgo")
    print(f"a process that does nothing (/bin/true), timed the same way as splice: {floor * 1e3:.2f} ms")
    print(f"met on {met['rows']} files: whole {met['whole']}, d {met['d']}, time vs svgo's first call {met['time']}, "
          f"vs its warm median {met['warm']}; "
          f"distance above TOL: {fails}")
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
