// paperjs-offset on Bézier text: node peer.js INPUT.bezier DISTANCE offset|stroke RUNS OUT.bezier
// Prints "cubics N seconds S" (S: median in-process time of one call, node start-up excluded).
'use strict';
const fs = require('fs');
const paper = require('paper');
const { offset, offsetStroke } = require('paperjs-offset');

const [input, dist, mode, runs, out] = process.argv.slice(2);
paper.setup(new paper.Size(100, 100));

// Bézier text: one cubic a line, blank lines between curves; a cubic not
// starting where the last ended starts a subpath; closed when it ends at its start.
function readBezier(text) {
  const curves = [];
  let cur = [];
  for (const line of text.split('\n')) {
    const t = line.replace(/#.*/, '').trim();
    if (!t) { if (cur.length) curves.push(cur), cur = []; continue; }
    cur.push(t.split(/[\s,]+/).map(Number));
  }
  if (cur.length) curves.push(cur);
  return curves.map((segs) => {
    const subs = [];
    for (const s of segs) {
      const last = subs.length ? subs[subs.length - 1] : null;
      if (!last || last[last.length - 1][6] !== s[0] || last[last.length - 1][7] !== s[1]) subs.push([s]);
      else last.push(s);
    }
    return subs;
  });
}

function toPath(sub) {
  const first = sub[0], lastSeg = sub[sub.length - 1];
  const closed = lastSeg[6] === first[0] && lastSeg[7] === first[1];
  const path = new paper.Path({ insert: false });
  for (let i = 0; i < sub.length; i++) {
    const s = sub[i];
    const prev = i > 0 ? sub[i - 1] : closed ? lastSeg : null;
    const handleIn = prev ? [prev[4] - s[0], prev[5] - s[1]] : [0, 0];
    path.add(new paper.Segment([s[0], s[1]], handleIn, [s[2] - s[0], s[3] - s[1]]));
  }
  if (closed) path.closed = true;
  else path.add(new paper.Segment([lastSeg[6], lastSeg[7]], [lastSeg[4] - lastSeg[6], lastSeg[5] - lastSeg[7]], [0, 0]));
  return path;
}

function cubicsOf(item, acc) {
  if (item.children && item.className === 'CompoundPath') { for (const c of item.children) cubicsOf(c, acc); return acc; }
  for (const c of item.curves) {
    const p = c.points;  // [p1, h1, h2, p2] absolute
    acc.push([p[0].x, p[0].y, p[1].x, p[1].y, p[2].x, p[2].y, p[3].x, p[3].y]);
  }
  return acc;
}

const paths = readBezier(fs.readFileSync(input, 'utf8')).flat().map(toPath);
const d = Number(dist);
const times = [];
let results = [];
for (let r = 0; r < Number(runs); r++) {
  const t0 = process.hrtime.bigint();
  results = paths.map((p) => (mode === 'stroke' ? offsetStroke(p, d, { insert: false }) : offset(p, d, { insert: false })));
  times.push(Number(process.hrtime.bigint() - t0) / 1e9);
}
times.sort((a, b) => a - b);
const lines = [];
let n = 0;
for (const res of results) {
  const cs = cubicsOf(res, []);
  n += cs.length;
  // One curve per subpath: a blank line between them.
  lines.push(cs.map((c) => c.map((v) => v.toPrecision(17)).join(' ')).join('\n'));
}
fs.writeFileSync(out, lines.join('\n\n') + '\n');
console.log(`cubics ${n} seconds ${times[Math.floor(times.length / 2)]}`);
