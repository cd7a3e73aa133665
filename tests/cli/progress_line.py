#!/usr/bin/python3
"""The progress line of a long `splice fit` or `splice offset` (issue 21), as batches
draw it: through a pseudo-terminal the run draws `[====>   ] DONE/TOTAL` and erases
it at the end; with --quiet on a terminal, or with stderr in a file, nothing; the
output is the same all three ways.

The inputs are long ones: fit, 300,000 noisy points (bench/fit_inputs.py's seeded
walk, about 1 s of CPU); offset, 2,000 random cubics in a box
(tests/hostile/offset/random-cubics-2000.svg, about 4e6 crossings of its raw offset,
quadratic before issue 21; --quiet runs a quarter of it). SPLICE_PROGRESS_AFTER=0
draws from the first tick (200 ms) instead of after a second, so nothing here
depends on the machine's speed beyond a run lasting a fifth of a second.

usage: progress_line.py SPLICE SOURCE_DIR fit|offset
"""
import os
import pty
import re
import subprocess
import sys
import tempfile

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what, file=sys.stderr)


def on_pty(cmd, env):
    """Runs cmd with stdin, stdout and stderr on a new terminal; returns (status, bytes seen)."""
    pid, fd = pty.fork()
    if pid == 0:
        os.execve(cmd[0], cmd, env)
    seen = b""
    while True:
        try:
            data = os.read(fd, 65536)
        except OSError:  # EIO: the child closed the terminal
            break
        if not data:
            break
        seen += data
    os.close(fd)
    _, status = os.waitpid(pid, 0)
    return os.waitstatus_to_exitcode(status), seen


def inputs(what, source, tmp):
    """(command and options, long input, input for --quiet, least TOTAL on the bar, output suffix)."""
    if what == "fit":
        sys.path.insert(0, os.path.join(source, "bench"))
        import fit_inputs

        data = os.path.join(tmp, "walk.txt")
        with open(data, "w") as f:
            f.write(fit_inputs.noisy_points(300_000))
        return ["fit", "--tolerance", "0.2", "--to", "path"], data, data, 300_000, ".path"
    big = os.path.join(source, "tests/hostile/offset/random-cubics-2000.svg")
    with open(big) as f:
        svg = f.read()
    cut = [m.start() for m in re.finditer(" C ", svg)][500]
    quarter = os.path.join(tmp, "quarter.svg")
    with open(quarter, "w") as f:
        f.write(svg[:cut] + '"/></svg>\n')
    return ["offset", "--distance", "2", "--tolerance", "0.01"], big, quarter, 2000, ".svg"


def main(argv):
    splice, source, what = argv[1], argv[2], argv[3]
    env = dict(os.environ, SPLICE_PROGRESS_AFTER="0")
    bar = re.compile(rb"\r\[[=> ]{24}\] (\d+)/(\d+) ")
    with tempfile.TemporaryDirectory() as tmp:
        command, big, short, least, suffix = inputs(what, source, tmp)
        run = lambda src, out, *more: [splice, command[0], src, *command[1:], *more, "-o", out]

        # On a terminal: the line is drawn, then erased; the output is whole.
        a = os.path.join(tmp, "a" + suffix)
        status, seen = on_pty(run(big, a), env)
        check(status == 0, f"{what} on a terminal exits 0 (got {status}: {seen[-300:]!r})")
        bars = bar.findall(seen)
        check(bars != [], f"a progress line on the terminal (saw {seen[:200]!r})")
        for done, total in bars:
            check(int(done) <= int(total) and int(total) >= least, f"progress {done}/{total}: not the input's size")
        check(seen.endswith(b"\r\033[K"), f"the line is erased at the end (saw {seen[-40:]!r})")
        with open(a) as f:
            text = f.read()
        check(text.strip() != "" and (suffix != ".svg" or text.rstrip().endswith("</svg>")), "a whole output written")

        # stderr in a file: no line, the same output.
        b = os.path.join(tmp, "b" + suffix)
        with open(os.path.join(tmp, "err"), "w+") as err:
            r = subprocess.run(run(big, b), env=env, stdin=subprocess.DEVNULL, stderr=err, timeout=300)
            err.seek(0)
            said = err.read()
        check(r.returncode == 0, f"{what} with stderr in a file exits 0 (got {r.returncode})")
        check(said == "", f"nothing on stderr when it is a file (got {said[:200]!r})")
        with open(b) as f:
            check(f.read() == text, "the same output with and without the progress line")

        # --quiet on a terminal: no line.
        q = os.path.join(tmp, "q" + suffix)
        status, seen = on_pty(run(short, q, "--quiet"), env)
        check(status == 0, f"{what} --quiet exits 0 (got {status}: {seen[-300:]!r})")
        check(b"[" not in seen, f"no progress line with --quiet (saw {seen[:200]!r})")
        if short == big:
            with open(q) as f:
                check(f.read() == text, "the same output with --quiet")
    if failures:
        print(f"{len(failures)} check(s) failed", file=sys.stderr)
        return 1
    print(f"{what} progress: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
