#!/usr/bin/python3
"""offset of 2,000 random cubics in a box finishes (tests/hostile/offset/random-cubics-2000.svg,
made by bench/offset_growth.py: about 4e6 crossings of its raw offset, quadratic before issue 21),
and a long offset shows the progress line on a terminal only: through a pty it draws
`[====>   ] done/2000`; with stderr in a file, or with --quiet, nothing. SPLICE_PROGRESS_AFTER=0
draws from the first tick (200 ms) instead of after a second, so nothing here depends on the
machine's speed beyond a run lasting a fifth of a second (this one takes about two).

usage: offset_progress.py SPLICE SOURCE_DIR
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


def main(argv):
    splice, source = argv[1], argv[2]
    big = os.path.join(source, "tests/hostile/offset/random-cubics-2000.svg")
    env = dict(os.environ, SPLICE_PROGRESS_AFTER="0")
    bar = re.compile(rb"\r\[[=> ]{24}\] \d+/2000 ")
    with tempfile.TemporaryDirectory() as tmp:
        opts = ["--distance", "2", "--tolerance", "0.01"]
        # On a terminal: the line is drawn, then erased; the output is whole.
        a = os.path.join(tmp, "a.svg")
        status, seen = on_pty([splice, "offset", big, *opts, "-o", a], env)
        check(status == 0, f"offset on a terminal exits 0 (got {status}: {seen[-300:]!r})")
        check(bar.search(seen) is not None, f"a progress line on the terminal (saw {seen[:200]!r})")
        check(seen.endswith(b"\r\033[K"), f"the line is erased at the end (saw {seen[-40:]!r})")
        with open(a) as f:
            text = f.read()
        check(text.startswith("<") and "<path" in text and text.rstrip().endswith("</svg>"), "a whole SVG written")

        # stderr in a file: no line, the same output.
        b = os.path.join(tmp, "b.svg")
        with open(os.path.join(tmp, "err"), "w+") as err:
            r = subprocess.run([splice, "offset", big, *opts, "-o", b], env=env, stderr=err, timeout=300)
            err.seek(0)
            said = err.read()
        check(r.returncode == 0, f"offset with stderr in a file exits 0 (got {r.returncode})")
        check(said == "", f"nothing on stderr when it is a file (got {said[:200]!r})")
        with open(b) as f:
            check(f.read() == text, "the same output with and without the progress line")

        # --quiet on a terminal: no line (a quarter of the input, still a few ticks long here).
        with open(big) as f:
            svg = f.read()
        cut = [m.start() for m in re.finditer(" C ", svg)][500]
        half = os.path.join(tmp, "half.svg")
        with open(half, "w") as f:
            f.write(svg[:cut] + '"/></svg>\n')
        status, seen = on_pty([splice, "offset", half, *opts, "--quiet", "-o", os.path.join(tmp, "q.svg")], env)
        check(status == 0, f"offset --quiet exits 0 (got {status}: {seen[-300:]!r})")
        check(b"[" not in seen, f"no progress line with --quiet (saw {seen[:200]!r})")
    if failures:
        print(f"{len(failures)} check(s) failed", file=sys.stderr)
        return 1
    print("offset progress: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
