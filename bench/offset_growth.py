#!/usr/bin/python3
"""How offset's work grows with its input: CPU seconds (/usr/bin/time -f %U) of
`splice offset` on seeded inputs of 1e3, 1e4, 1e5 cubics, and the ratio per 10×
(linear: 10×; the target of issue 21 is ≤ 15× from 1e4 to 1e5).

usage: bench/offset_growth.py SPLICE [--sizes 1e3,1e4,1e5] [--kinds random,curly] [--work DIR]
                              [--write-only] [-- EXTRA OFFSET OPTIONS]

Inputs, one SVG path each (a chain: every cubic starts where the last ended):
  random  cubics with random control points in one fixed 1000 × 1000 box (seed 21): the chain
          crosses itself about n² times and is tight at many places;
  curly   a random walk of cubics, turns of ±0.6 rad per 3 units (seed 20261225), as
          bench/suite.py's walk with a larger turn (both from bench/fit_inputs.py).
The offset options default to `--distance 2 --tolerance 0.01` (as bench/RESULTS.md's rows).
--write-only writes the inputs into --work and prints their paths (for other benches and tests).
"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fit_inputs  # noqa: E402  (the seeded generators, one for every bench)


def random_cubics(path, n, seed=21):
    fit_inputs.write("box", n, path, seed)


def curly_walk(path, n, seed=fit_inputs.SEED):
    fit_inputs.write("curly", n, path, seed)


KINDS = {"random": random_cubics, "curly": curly_walk}


def cpu_seconds(cmd):
    r = subprocess.run(["/usr/bin/time", "-f", "%U"] + cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                       text=True)
    if r.returncode != 0:
        sys.exit(f"offset_growth: {' '.join(cmd)} failed ({r.returncode}): {r.stderr.strip()}")
    return float(r.stderr.strip().splitlines()[-1])


def main(argv):
    if len(argv) < 2 or argv[1].startswith("-"):
        sys.exit(__doc__)
    splice, args = argv[1], argv[2:]
    extra = ["--distance", "2", "--tolerance", "0.01"]
    if "--" in args:
        extra = args[args.index("--") + 1:]
        args = args[:args.index("--")]
    opt = {"--sizes": "1e3,1e4,1e5", "--kinds": "random,curly", "--work": None}
    write_only = "--write-only" in args
    args = [a for a in args if a != "--write-only"]
    for i in range(0, len(args), 2):
        if args[i] not in opt or i + 1 >= len(args):
            sys.exit(__doc__)
        opt[args[i]] = args[i + 1]
    work = opt["--work"] or tempfile.mkdtemp(prefix="splice-offset-growth-")
    os.makedirs(work, exist_ok=True)
    sizes = opt["--sizes"].split(",")
    print(f"splice offset {' '.join(extra)}: CPU seconds (/usr/bin/time -f %U)")
    for kind in opt["--kinds"].split(","):
        times = []
        for k in sizes:
            path = os.path.join(work, f"{kind}_{k}.svg")
            KINDS[kind](path, int(float(k)))
            if write_only:
                print(path)
                continue
            times.append(cpu_seconds([splice, "offset", path, *extra, "-o", os.path.join(work, "out.svg")]))
            print(f"  {kind} {k}: {times[-1]:.2f} s", flush=True)
        if len(times) > 1:
            ratios = ", ".join(f"{b / a:.1f}×" if a > 0 else "—" for a, b in zip(times, times[1:]))
            print(f"  {kind}: ratio per step {ratios}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
