// The wasm module's run under node (the V8 of chromium, without the page): CPU time (user +
// system, process.cpuUsage) and wall time of opening a PGM map and of four runs, the first of
// them in V8's baseline code (WebAssembly code is tiered up while it runs). For
// bench/web/run-web-bench.sh; docs/benchmarks.md.
// With WARM.pgm, two runs of it (D = 4 px) come first, as the page's worker warms up.
//   node --no-experimental-fetch bench/web/node_bench.mjs build/wasm/site/topogrid.js MAP.pgm D_PX [WARM.pgm]
import fs from "node:fs";
import {createRequire} from "node:module";
import path from "node:path";

const [modulePath, mapPath, radius, warmPath] = process.argv.slice(2);
const createTopogrid = createRequire(import.meta.url)(path.resolve(modulePath));
const m = await createTopogrid();
const str = (s) => {
  const n = m.lengthBytesUTF8(s) + 1, p = m._malloc(n);
  m.stringToUTF8(s, p, n);
  return p;
};
// A file's bytes in the module's memory, as the page's worker hands a PGM over.
const bytesOf = (file) => {
  const b = fs.readFileSync(file), p = m._malloc(b.length);
  m.HEAPU8.set(b, p);
  return [p, b.length];
};
const timed = (f) => {
  const c = process.cpuUsage(), t = performance.now();
  const rc = f();
  const d = process.cpuUsage(c);
  return {rc, wall: performance.now() - t, cpu: (d.user + d.system) / 1000};
};
if (warmPath) {
  const [p, n] = bytesOf(warmPath);
  const w = timed(() => {
    m._tgw_load_pgm(str("warm-up.pgm"), p, n, 0, 0, 0.65, 0.196);
    for (let i = 0; i < 2; ++i) m._tgw_run(str("warm-up"), 4, NaN, NaN, 1, -1, -1, 0, -1, -1, 0);
    return 0;
  });
  console.log(`node warm-up ${path.basename(warmPath)} x 2: wall ${w.wall.toFixed(0)} ms cpu ${w.cpu.toFixed(0)} ms`);
}
const name = path.basename(mapPath);
const [p, n] = bytesOf(mapPath);
const open = timed(() => m._tgw_load_pgm(str(name), p, n, 0, 0, 0.65, 0.196));
console.log(`node ${name} open: wall ${open.wall.toFixed(0)} ms cpu ${open.cpu.toFixed(0)} ms`);
for (let i = 0; i < 4; ++i) {
  const r = timed(() => m._tgw_run(str(name), Number(radius), NaN, NaN, 0, -1, -1, 0, -1, -1, 0));
  console.log(`node ${name} run ${i + 1}: rc ${r.rc} wall ${r.wall.toFixed(0)} ms cpu ${r.cpu.toFixed(0)} ms steps (us) ` +
              m.UTF8ToString(m._tgw_text(5)));
}
