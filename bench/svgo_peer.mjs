// svgo's default preset on one SVG, in-process: writes the result to OUT and
// prints the median seconds of RUNS optimize() calls (node start-up excluded).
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
times.sort((a, b) => a - b);
console.log(times[Math.floor(times.length / 2)]);
