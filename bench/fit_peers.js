// The peers of `splice fit` for bench/fit_compare: npm fit-curve (Schneider's
// algorithm) and paper.js Path.simplify, run on a file of points.
//   node fit_peers.js fitcurve|paper POINTS PARAM closed|open RUNS
// Writes the cubics as Bézier text (8 numbers a line) on stdout and the
// median fit time in seconds on stderr. fit-curve's PARAM is its squared
// error; paper's is simplify's tolerance. fit-curve has no closed curves: a
// loop is given with its first point repeated at the end.
'use strict';
const fs = require('fs');
const [method, file, param, closedArg, runsArg] = process.argv.slice(2);
const closed = closedArg === 'closed';
const runs = Number(runsArg || 5);
const pts = fs.readFileSync(file, 'utf8').split('\n').filter((l) => l.trim()).map((l) => l.trim().split(/\s+/).map(Number));
let fit;
if (method === 'fitcurve') {
    const fitCurve = require('fit-curve');
    fit = () => fitCurve(closed ? pts.concat([pts[0]]) : pts, Number(param)).map((c) => c.flat());
} else {
    const paper = require('paper/dist/paper-core.js');
    paper.setup(new paper.Size(1000, 1000));
    fit = () => {
        const path = new paper.Path({ segments: pts, closed, insert: false });
        path.simplify(Number(param));
        return path.curves.map((c) => c.getValues());
    };
}
let out, times = [];
for (let i = 0; i < runs; ++i) {
    const t0 = process.hrtime.bigint();
    out = fit();
    times.push(Number(process.hrtime.bigint() - t0) / 1e9);
}
times.sort((a, b) => a - b);
process.stdout.write(out.map((c) => c.join(' ')).join('\n') + '\n');
process.stderr.write(times[Math.floor(times.length / 2)] + '\n');
