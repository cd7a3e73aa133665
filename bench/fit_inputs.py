#!/usr/bin/python3
"""Seeded inputs for the growth rows of `splice fit` and `splice offset` (bench/suite.py,
bench/offset_growth.py, bench/RESULTS.md).

usage: bench/fit_inputs.py KIND N OUT [--seed S]
  box     an SVG path of N cubics whose control points are random in one fixed
          1000 × 1000 box (each starts where the last ended): the path crosses
          itself about N² times, so any global nearest-point search gets denser
          as N grows
  curly   an SVG path of N cubics on a random walk turning up to ±0.6 rad per
          3 units (loops and self-crossings, local density fixed)
  noisy   N points, one "x y" a line: a walk with unit steps turning up to
          ±0.05 rad a step, plus Gaussian noise of σ 0.05 (for --continuity c2)

Python's random.Random(seed) (Mersenne Twister) is stable across versions, so
the same KIND N seed gives the same bytes everywhere.
"""
import math
import random
import sys

SEED = 20261225


def box_svg(n, seed=SEED, side=1000.0):
    rng = random.Random(seed)
    x, y = rng.uniform(0, side), rng.uniform(0, side)
    parts = [f"M {x:.3f} {y:.3f}"]
    for _ in range(n):
        parts.append("C " + " ".join(f"{rng.uniform(0, side):.3f} {rng.uniform(0, side):.3f}" for _ in range(3)))
    return '<svg xmlns="http://www.w3.org/2000/svg"><path d="' + " ".join(parts) + '"/></svg>\n'


def walk_svg(n, seed=SEED, turn=0.6, step=3.0):
    """A walk of cubics; `turn` is the largest turn per control point."""
    rng = random.Random(seed)
    x = y = a = 0.0
    parts = ["M 0 0"]
    for _ in range(n):
        q = []
        for _ in range(3):
            a += (rng.random() - 0.5) * 2 * turn
            x += step * math.cos(a)
            y += step * math.sin(a)
            q.append(f"{x:.3f} {y:.3f}")
        parts.append("C " + " ".join(q))
    return '<svg xmlns="http://www.w3.org/2000/svg"><path d="' + " ".join(parts) + '"/></svg>\n'


def noisy_points(n, seed=SEED, sigma=0.05):
    rng = random.Random(seed)
    x = y = a = 0.0
    out = []
    for _ in range(n):
        a += (rng.random() - 0.5) * 0.1
        x += math.cos(a)
        y += math.sin(a)
        out.append(f"{x + rng.gauss(0, sigma):.4f} {y + rng.gauss(0, sigma):.4f}\n")
    return "".join(out)


KINDS = {"box": box_svg, "curly": walk_svg, "noisy": noisy_points}


def write(kind, n, path, seed=SEED):
    with open(path, "w") as f:
        f.write(KINDS[kind](n, seed))


def main(argv):
    args = argv[1:]
    seed = SEED
    if "--seed" in args:
        i = args.index("--seed")
        seed = int(args[i + 1])
        del args[i:i + 2]
    if len(args) != 3 or args[0] not in KINDS:
        print(__doc__, file=sys.stderr)
        return 64
    write(args[0], int(float(args[1])), args[2], seed)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
