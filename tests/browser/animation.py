#!/usr/bin/env python3
"""convert --to css|smil|waapi, played in a real browser.

For each animation curve (single cubics, a long generated chain, the
gallery's theta.pts) and each format, splice writes the animation; a page
runs it in headless Chromium and in headless Firefox ESR (driven over its
Marionette protocol, see Firefox below; `make test` installs both), seeks it
to many times
(Web Animations' currentTime, SMIL's setCurrentTime), reads the animated
value and writes it into the DOM; the values must agree with
`splice sample --function` at the same times:
  - exact formats (cubic-bezier(), keySplines, keyframes): within
    EXACT_TOL of the value range (what the browsers' readout resolves: computed
    styles keep 6 significant digits, SVG's animVal is a float);
  - linear(): within the --tolerance convert was given, plus the same readout.
Usage: animation.py SPLICE SOURCE_DIR WORK_DIR
"""
import json
import math
import os
import random
import re
import subprocess
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import browsers  # noqa: E402

SPLICE, SOURCE, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
EXACT_TOL = 2e-5   # of the value range
LINEAR_TOL = 0.05  # degrees, given to convert as --tolerance
failures = []


def run(args, **kw):
    return subprocess.run(args, check=True, capture_output=True, text=True, **kw)


def write(name, text):
    path = os.path.join(WORK, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def long_chain(n, seed):
    """A C1 chain of n cubics, x strictly increasing, θ a random walk."""
    rng = random.Random(seed)
    pts, t, v, slope = ["basis bezier-spline"], 0.0, 0.0, 0.0
    pts.append(f"{t} {v}")
    for _ in range(n):
        dt = rng.uniform(0.02, 0.1)
        nv = v + rng.uniform(-30, 30)
        nslope = rng.uniform(-300, 300)
        pts.append(f"{t + dt / 3} {v + slope * dt / 3}")
        pts.append(f"{t + 2 * dt / 3} {nv - nslope * dt / 3}")
        t, v, slope = t + dt, nv, nslope
        pts.append(f"{t} {v}")
    return "\n".join(pts) + "\n"


CURVES = {
    "ease": "basis bezier\n0 0\n0.42 0\n0.58 100\n1 100\n",
    "overshoot": "basis bezier\n0.5 10\n0.8 -40\n1.2 140\n2.5 100\n",
    # Monotone in t, but its time controls leave the unit square: no single
    # cubic-bezier() (css falls back to linear(); smil and waapi split it).
    "wide": "basis bezier\n0 0\n1.05 30\n0.95 70\n1 100\n",
    "level": "basis bezier\n0 20\n0.3 80\n0.7 -40\n1 20\n",
    "chain": long_chain(200, 7),
}


def inputs():
    for name, text in CURVES.items():  # named: each CSS animation needs its own @keyframes
        yield name, write(name + ".pts", f"curve {name}\n" + text)
    yield "theta", os.path.join(SOURCE, "examples/figures/theta.pts")


def times_of(path):
    """41 times over the curve's span of t, plus its keyframes' neighbours."""
    out = run([SPLICE, "convert", "--to", "bezier", path]).stdout.split()
    nums = [float(x) for x in out]
    xs = nums[0::8] + nums[6::8]
    t0, t1 = min(xs), max(xs)
    ts = [t0 + (t1 - t0) * i / 40 for i in range(41)]
    ends = sorted(set(nums[0::8] + nums[6::8]))
    for e in ends[1:-1][:20]:
        ts += [e - 1e-3 * (t1 - t0), e + 1e-3 * (t1 - t0)]
    return sorted(t for t in ts if t0 <= t <= t1)


def expected(path, ts):
    out = run([SPLICE, "sample", path, "--function", ",".join(repr(t) for t in ts)]).stdout
    vals = [float(l.split()[1]) for l in out.splitlines() if re.match(r"^[-0-9.]", l)]
    assert len(vals) == len(ts), (path, len(vals), len(ts))
    return vals


def page(fmt, cases):
    """One page per format: every case's animation, seeked to its times."""
    body, setup = [], []
    for i, c in enumerate(cases):
        if fmt == "css":
            ident = re.search(r"@keyframes (\S+)", c["text"]).group(1)
            body.append(f"<style>{c['text']}</style><div id='e{i}' class='{ident}'></div>")
        elif fmt == "smil":
            body.append(f"<svg id='s{i}' width='10' height='10'><rect id='e{i}' width='5' height='5'>{c['text']}</rect></svg>")
        else:
            body.append(f"<div id='e{i}'></div>")
            setup.append(f"wa[{i}] = {c['text'].strip()};")
    script = f"""
const cases = {json.dumps([c['times'] for c in cases])};
const fmt = {json.dumps(fmt)};
const wa = {{}};
{''.join(setup)}
function angle(el) {{
  if (fmt === 'smil') {{
    const l = el.transform.animVal;
    return l.numberOfItems ? l.getItem(0).angle : 0;
  }}
  const r = getComputedStyle(el).rotate;
  return r === 'none' ? 0 : parseFloat(r);
}}
async function main() {{
  const out = [];
  const anims = cases.map((ts, i) => {{
    const el = document.getElementById('e' + i);
    if (fmt === 'css') {{ const a = el.getAnimations()[0]; a.pause(); return a; }}
    if (fmt === 'waapi') {{
      const a = wa[i].animations[0];
      const anim = el.animate(a.keyframes, a.options); anim.pause(); return anim;
    }}
    document.getElementById('s' + i).pauseAnimations();
    return null;
  }});
  for (let i = 0; i < cases.length; ++i) {{
    const el = document.getElementById('e' + i), vals = [];
    for (const t of cases[i]) {{
      if (fmt === 'smil') {{
        document.getElementById('s' + i).setCurrentTime(t);
        await new Promise(r => setTimeout(r, 5));
      }} else anims[i].currentTime = t * 1000;
      vals.push(angle(el));
    }}
    out.push(vals);
  }}
  document.getElementById('result').textContent = JSON.stringify(out);
}}
window.addEventListener('load', () => main().catch(e => {{
  document.getElementById('result').textContent = 'ERROR ' + e;
}}));
"""
    return ("<!doctype html><html><body>" + "".join(body) +
            "<pre id='result'>pending</pre><script>" + script + "</script></body></html>")


def chromium_values(html_path):
    exe = browsers.chromium_exe()
    dom = subprocess.run(
        [exe, "--headless=new", "--no-sandbox", "--disable-gpu", "--virtual-time-budget=60000",
         "--dump-dom", "file://" + os.path.abspath(html_path)],
        capture_output=True, text=True, timeout=120).stdout
    m = re.search(r"<pre id=\"result\">(.*?)</pre>", dom, re.S)
    if not m or not m.group(1).startswith("["):
        raise RuntimeError("chromium: no result in the page: " + (m.group(1)[:200] if m else dom[-300:]))
    return json.loads(m.group(1))


def firefox_smil_times(text, ts):
    """The times Firefox's SMIL computes for seeks to ts: Gecko keeps SMIL
    clock values (begin, dur and setCurrentTime's argument) as whole
    milliseconds, so the animation is exact in Firefox only to 1 ms (measured:
    a seek to 0.5335 s and one to 0.53399 s read the same value, and dur
    12.1356 s plays as 12.136 s). The keySplines are checked at the times
    Firefox actually uses."""
    begin = float(re.search(r'begin="([-0-9.e]+)s"', text).group(1))
    dur = float(re.search(r'dur="([-0-9.e]+)s"', text).group(1))
    ms = lambda s: math.floor(s * 1000 + 0.5)
    out = []
    for t in ts:
        f = min(max((ms(t) - ms(begin)) / ms(dur), 0.0), 1.0)
        out.append(begin + f * dur)
    return out


def main():
    os.makedirs(WORK, exist_ok=True)
    cases = []
    for name, path in inputs():
        ts = times_of(path)
        vals = expected(path, ts)
        cases.append({"name": name, "path": path, "times": ts, "expected": vals,
                      "range": max(vals) - min(vals) or 1})
    worst = {}
    pages = {}
    for fmt in ("css", "smil", "waapi"):
        done = []
        for c in cases:
            args = [SPLICE, "convert", "--to", fmt, c["path"], "-v"]
            if fmt == "css":
                args += ["--tolerance", str(LINEAR_TOL)]
            r = run(args)
            done.append(dict(c, text=r.stdout, linear="linear(" in r.stdout, report=r.stderr.strip()))
        pages[fmt] = (write(f"anim-{fmt}.html", page(fmt, done)), done)
    firefox = browsers.Firefox(browsers.firefox_exe())
    try:
        for browser in ("chromium", "firefox"):
            for fmt, (html, done) in pages.items():
                got = chromium_values(html) if browser == "chromium" else firefox.values(html)
                for c, vals in zip(done, got):
                    if browser == "firefox" and fmt == "smil":
                        c = dict(c, expected=expected(c["path"], firefox_smil_times(c["text"], c["times"])))
                    allowed = EXACT_TOL * c["range"] + (LINEAR_TOL if c["linear"] else 0)
                    errs = [abs(a - b) for a, b in zip(vals, c["expected"])]
                    e = max(errs)
                    worst[(browser, fmt, c["name"])] = (e, allowed, len(errs))
                    if e > allowed or len(vals) != len(c["expected"]):
                        i = errs.index(e)
                        failures.append(f"{browser} {fmt} {c['name']}: |browser - sample| = {e:.3g} at t = "
                                        f"{c['times'][i]:.6g} (browser {vals[i]:.6g}, sample {c['expected'][i]:.6g}), "
                                        f"allowed {allowed:.3g}; {c['report']}")
    finally:
        firefox.close()
    for (browser, fmt, name), (e, allowed, n) in sorted(worst.items()):
        print(f"{browser:8} {fmt:5} {name:9} {n:3} times: worst {e:.2e} (allowed {allowed:.2e})")
    for f in failures:
        print("FAIL " + f)
    sys.exit(1 if failures else 0)


main()
