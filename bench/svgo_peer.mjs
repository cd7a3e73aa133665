// svgo's default preset on one SVG, in-process: writes the result to OUT and
// prints the seconds of the first optimize() call (what one `svgo in.svg` pays
// once node has started and svgo is imported: its code is not yet compiled
// by the JIT) and the median of RUNS calls (warm: svgo inside a long-running
// process, e.g. a bundler's plugin). Node's start-up and the import are not
// counted in either.
// Usage: node bench/svgo_peer.mjs NODE_MODULES IN OUT RUNS
import { readFileSync, writeFileSync } from "node:fs";
import { pathToFileURL } from "node:url";
import { join } from "node:path";
const [mods, input, output, runs] = process.argv.slice(2);
const { optimize } = await import(pathToFileURL(join(mods, "svgo", "lib", "svgo-node.js")).href);
const text = readFileSync(input, "utf8");
let out = "";
const times = [];
for (let i = 0; i < Number(runs); i++) {
  const t = process.hrtime.bigint();
  out = optimize(text, { path: input }).data;
  times.push(Number(process.hrtime.bigint() - t) / 1e9);
}
writeFileSync(output, out);
const first = times[0];
times.sort((a, b) => a - b);
console.log(first, times[Math.floor(times.length / 2)]);
