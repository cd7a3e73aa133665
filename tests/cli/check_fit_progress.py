#!/usr/bin/python3
"""splice fit draws its progress line on a terminal, as batches do (issue 21):
a fit long enough to pass the line's first second (300,000 noisy points, about
1 s of CPU) is run with stderr on a pseudo-terminal, with --quiet on another,
and with stderr a file, the three at once. Only the first shows
`[====>   ] DONE/TOTAL`; all three write the same fit. Nothing here is timed: the line is drawn from the
first second on, and the input takes longer than that.

usage: check_fit_progress.py SPLICE
"""
import math
import os
import random
import re
import select
import subprocess
import sys
import tempfile

BAR = re.compile(rb"\r\[[=> ]{24}\] (\d+)/(\d+)  [0-9.]+/s  ETA ")


def points(path, n=300_000, seed=20261225):
    """bench/fit_inputs.py's noisy walk: unit steps turning up to ±0.05 rad, noise σ 0.05."""
    rng = random.Random(seed)
    x = y = a = 0.0
    with open(path, "w") as f:
        for _ in range(n):
            a += (rng.random() - 0.5) * 0.1
            x += math.cos(a)
            y += math.sin(a)
            f.write(f"{x + rng.gauss(0, 0.05):.4f} {y + rng.gauss(0, 0.05):.4f}\n")


def start_on_terminal(argv):
    """Starts argv with stderr on a new pseudo-terminal (stdout, stdin not); returns (process, master fd)."""
    master, slave = os.openpty()
    proc = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    return proc, master


def drain(fds):
    """Everything written to the terminals until their processes close them."""
    got = {fd: b"" for fd in fds}
    live = set(fds)
    while live:
        ready, _, _ = select.select(list(live), [], [])
        for fd in ready:
            try:
                chunk = os.read(fd, 65536)
            except OSError:  # EIO: the process closed the terminal
                chunk = b""
            if chunk:
                got[fd] += chunk
            else:
                live.discard(fd)
                os.close(fd)
    return got


def main(argv):
    splice = argv[1]
    failures = []
    with tempfile.TemporaryDirectory() as d:
        data = os.path.join(d, "walk.txt")
        points(data)
        base = [splice, "fit", data, "--tolerance", "0.2", "--to", "path", "-o"]
        # The three runs at once (the same long input each): the terminal, --quiet on a terminal, a file.
        term, term_fd = start_on_terminal(base + [os.path.join(d, "a.path")])
        quiet, quiet_fd = start_on_terminal(base + [os.path.join(d, "q.path"), "--quiet"])
        with open(os.path.join(d, "err.txt"), "wb") as err:
            logged_run = subprocess.Popen(base + [os.path.join(d, "f.path")], stdin=subprocess.DEVNULL, stderr=err)
            got = drain([term_fd, quiet_fd])
            statuses = [term.wait(), quiet.wait(), logged_run.wait()]

        shown, hushed = got[term_fd], got[quiet_fd]
        bars = BAR.findall(shown)
        if statuses[0] != 0:
            failures.append(f"on a terminal: exit {statuses[0]}: {shown[-300:]!r}")
        if not bars:
            failures.append(f"on a terminal: no progress line in {shown[-300:]!r}")
        for done, total in bars:
            if int(done) > int(total) or int(total) < 300_000:
                failures.append(f"progress {done}/{total}: not points of the input")
        if not shown.endswith(b"\r\x1b[K"):
            failures.append(f"on a terminal: the line is not erased at the end: {shown[-60:]!r}")
        if statuses[1] != 0 or hushed:
            failures.append(f"--quiet on a terminal: exit {statuses[1]}, wrote {hushed[:200]!r}")
        logged = open(os.path.join(d, "err.txt"), "rb").read()
        if statuses[2] != 0 or logged:
            failures.append(f"stderr a file: exit {statuses[2]}, wrote {logged[:200]!r}")

        outs = [open(os.path.join(d, n), "rb").read() for n in ("a.path", "q.path", "f.path")]
        if not outs[0] or outs.count(outs[0]) != 3:
            failures.append("the three runs wrote different fits (or none)")
    for f in failures:
        print("FAIL:", f)
    print("ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
