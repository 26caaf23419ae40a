// The web page in a real browser (docs/web.md): serves build/wasm/site from a local HTTP
// server, loads it in Debian's headless chromium through playwright-core, and checks it
// against the command line:
//   - bundled maps opened through #map-files with D set in #robot-radius: the page's JSON
//     (window.topogrid.lastResult) equals `topogrid MAP -r D -o -` run in the map's folder,
//     byte for byte apart from the "generator" and "simd" fields; the same for a PNG of a map and for
//     --leaves paper;
//   - D changed while a run is going: the page ends with the new D's JSON, not the stale run's;
//   - a click on a second origin, with a short range: the JSON equals the command line's with
//     that --origin, and the reached zone differs from the first origin's;
//   - the Nav2 route GeoJSON (#download-geojson, with and without #geojson-cost): the downloaded
//     file equals what `topogrid MAP -r D --geojson FILE` writes, byte for byte; a graph without
//     edges gives the command line's error line, and a plain image offers no GeoJSON;
//   - the legend's swatches and the map's layers hold the command line's picture colours;
//   - broken inputs (a malformed YAML, a YAML without its origin, an image that does not
//     decode): the page's error line is the command line's stderr line.
//
//   node tests/web/browser_test.mjs --site DIR --cli TOPOGRID --maps DIR --npm DIR [--chromium PATH]
//        [--bench MAP.pgm ... [--rounds N]]   (instead of the checks: times of those maps, docs/benchmarks.md)
import {execFileSync, spawnSync} from "node:child_process";
import fs from "node:fs";
import http from "node:http";
import {createRequire} from "node:module";
import os from "node:os";
import path from "node:path";
import zlib from "node:zlib";

const args = {bench: []};
for (let i = 2; i < process.argv.length; i += 2) {
  const key = process.argv[i].replace(/^--/, "");
  if (key === "bench") args.bench.push(process.argv[i + 1]);
  else args[key] = process.argv[i + 1];
}
for (const k of ["site", "cli", "maps", "npm"]) {
  if (!args[k]) {
    console.error(`browser_test: --${k} is required`);
    process.exit(2);
  }
}
if (!fs.existsSync(args.cli)) {
  console.error(`browser_test: the command line ${args.cli} is missing (cmake --build build/host --target topogrid)`);
  process.exit(1);
}
const {chromium} = createRequire(path.join(path.resolve(args.npm), "package.json"))("playwright-core");
const executablePath = args.chromium || ["/usr/bin/chromium-headless-shell", "/usr/bin/chromium"].find((p) => fs.existsSync(p));

let failures = 0, checks = 0;
function check(ok, what, detail) {
  checks += 1;
  if (ok) {
    console.log("ok   " + what);
  } else {
    failures += 1;
    console.log("FAIL " + what + (detail ? "\n     " + detail : ""));
  }
}

// ---- the static server ----
const types = {".html": "text/html", ".js": "text/javascript", ".wasm": "application/wasm", ".css": "text/css"};
const server = http.createServer((req, res) => {
  const file = path.join(args.site, decodeURIComponent(new URL(req.url, "http://x").pathname).replace(/\/$/, "/index.html"));
  if (!file.startsWith(path.resolve(args.site)) || !fs.existsSync(file)) {
    res.writeHead(404);
    res.end();
    return;
  }
  res.writeHead(200, {"Content-Type": types[path.extname(file)] || "application/octet-stream"});
  fs.createReadStream(file).pipe(res);
});
await new Promise((r) => server.listen(0, "127.0.0.1", r));
args.site = path.resolve(args.site);
const url = `http://127.0.0.1:${server.address().port}/`;

// ---- the command line ----
const cli = path.resolve(args.cli);
function runCli(dir, argv) {
  const r = spawnSync(cli, argv, {cwd: dir, encoding: "utf8", maxBuffer: 1 << 30});
  return {stdout: r.stdout, stderr: r.stderr, status: r.status};
}
// The fields that name the generator: its version and the variant level it ran (the page's
// WebAssembly and the native command line run different levels, with the same output).
const withoutGenerator = (json) => json.replace(/"generator":"[^"]*"(,"simd":"[^"]*")?/, '"generator":""');

function firstDifference(a, b) {
  let i = 0;
  while (i < a.length && a[i] === b[i]) ++i;
  return `first difference at byte ${i}: page ...${JSON.stringify(a.slice(i, i + 80))} cli ...${JSON.stringify(b.slice(i, i + 80))}`;
}

// A grey 8-bit PNG of a P5 PGM (for the page's PNG decoder; the command line reads it with libpng).
function pgmToPng(pgm) {
  const text = pgm.toString("latin1");
  const m = text.match(/^P5\s+(?:#.*\s+)*(\d+)\s+(\d+)\s+(\d+)\s/);
  const [w, h] = [Number(m[1]), Number(m[2])];
  const pixels = pgm.subarray(m[0].length);
  const raw = Buffer.alloc((w + 1) * h);
  for (let y = 0; y < h; ++y) {
    raw[y * (w + 1)] = y % 2 ? 2 : 1;  // up and sub filters, alternately
    for (let x = 0; x < w; ++x) {
      const v = pixels[y * w + x];
      const left = x ? pixels[y * w + x - 1] : 0, up = y ? pixels[(y - 1) * w + x] : 0;
      raw[y * (w + 1) + 1 + x] = (v - (y % 2 ? up : left)) & 255;
    }
  }
  const chunk = (type, data) => {
    const b = Buffer.alloc(12 + data.length);
    b.writeUInt32BE(data.length, 0);
    b.write(type, 4, "latin1");
    data.copy(b, 8);
    b.writeUInt32BE(zlib.crc32(b.subarray(4, 8 + data.length)), 8 + data.length);
    return b;
  };
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(w, 0);
  ihdr.writeUInt32BE(h, 4);
  ihdr[8] = 8;  // depth; colour type 0 (grey), no interlace
  return Buffer.concat([Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]), chunk("IHDR", ihdr),
                        chunk("IDAT", zlib.deflateSync(raw)), chunk("IEND", Buffer.alloc(0))]);
}

// ---- the page ----
const browser = await chromium.launch({executablePath, headless: true, args: ["--no-sandbox"]});
let page = await browser.newPage({viewport: {width: 1280, height: 900}});
const consoleErrors = [];
page.on("pageerror", (e) => consoleErrors.push(String(e)));
await page.goto(url);
await page.waitForFunction(() => window.topogrid && window.topogrid.state === "idle");

// Sets the controls, opens `files` (absolute paths) and waits for the run; returns the hooks.
async function openAndRun(files, settings) {
  for (const [id, value] of Object.entries(settings)) {
    if (id === "leaves" || id === "merge" || id === "unknown" || id === "step3") await page.selectOption("#" + id, value);
    else await page.fill("#" + id, value);
  }
  const before = await page.evaluate(() => window.topogrid.runs);
  // The inputs' own runs are debounced: wait them out, then open the files.
  await page.waitForTimeout(200);
  await page.waitForFunction((n) => window.topogrid.state !== "running", before);
  const runsBefore = await page.evaluate(() => window.topogrid.runs);
  await page.setInputFiles("#map-files", files);
  return waitForRun(runsBefore);
}

async function waitForRun(runsBefore) {
  await page.waitForFunction((n) => window.topogrid.runs > n && window.topogrid.state !== "running", runsBefore,
                             {timeout: 240000});
  return page.evaluate(() => ({json: window.topogrid.lastResult, error: window.topogrid.lastError,
                               state: window.topogrid.state, timings: window.topogrid.timings,
                               errorText: document.getElementById("error").textContent}));
}

// The route GeoJSON as the page downloads it (#download-geojson), or the error line it shows.
async function pageGeojson(cost) {
  await page.setChecked("#geojson-cost", cost);
  const errorsBefore = await page.evaluate(() => window.topogrid.lastError);
  const download = page.waitForEvent("download", {timeout: 60000});
  await page.click("#download-geojson");
  const outcome = await Promise.race([
    download.then(async (d) => ({name: d.suggestedFilename(), text: fs.readFileSync(await d.path(), "utf8")})),
    page.waitForFunction((e) => window.topogrid.lastError && window.topogrid.lastError !== e, errorsBefore,
                         {timeout: 60000}).then(() => null)]);
  if (outcome) return outcome;
  download.catch(() => {});
  return {error: await page.evaluate(() => window.topogrid.lastError)};
}

// What `topogrid ... --geojson FILE` writes in `dir` (with the rest of argv), or its last stderr line.
function cliGeojson(dir, argv) {
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), "topogrid-geojson-"));
  const out = path.join(tmp, "route.geojson");
  const r = runCli(dir, [...argv, "--geojson", out]);
  const text = fs.existsSync(out) ? fs.readFileSync(out, "utf8") : null;
  fs.rmSync(tmp, {recursive: true, force: true});
  return {text, status: r.status, error: r.stderr.trim().split("\n").pop().replace(/^topogrid: /, "")};
}

const maps = path.resolve(args.maps);
async function runChecks() {
  const cases = [
    {map: "aws_small_house", radius: "0.2", extra: {}, cli: [], geojson: [false, true]},
    {map: "nav2_depot", radius: "0.25", extra: {}, cli: []},
    {map: "intel_lab", radius: "0.3", extra: {leaves: "1"}, cli: ["--leaves", "paper"], geojson: [true]},
  ];
  for (const c of cases) {
    const r = await openAndRun([path.join(maps, c.map + ".yaml"), path.join(maps, c.map + ".pgm")],
                               Object.assign({"robot-radius": c.radius, range: "", egvg: "", leaves: "0"}, c.extra));
    const ref = runCli(maps, [c.map + ".yaml", "-r", c.radius, ...c.cli, "-o", "-"]);
    const same = r.json && withoutGenerator(r.json) === withoutGenerator(ref.stdout);
    check(r.state === "done" && same, `${c.map}.yaml -r ${c.radius} ${c.cli.join(" ")}: the page's JSON is the command line's`,
          r.error || (r.json ? firstDifference(r.json, ref.stdout) : "no JSON"));
    if (c.map === "aws_small_house") console.log(`     opening to the first drawn graph: ${r.timings.firstDraw.toFixed(0)} ms`);
    for (const cost of c.geojson || []) {
      const argv = [c.map + ".yaml", "-r", c.radius, ...c.cli, ...(cost ? ["--geojson-cost"] : [])];
      const got = await pageGeojson(cost), want = cliGeojson(maps, argv);
      check(want.status === 0 && got.text === want.text && got.name === c.map + ".geojson",
            `${argv.join(" ")} --geojson: the page's download ${got.name} is the command line's file ` +
            `(${want.text ? want.text.length : 0} bytes)`,
            got.text ? firstDifference(got.text, want.text || "") : got.error);
    }
  }

  // No route to write: a robot that fits nowhere leaves no edges (the command line's error),
  // and a plain image has no metres (the page offers no GeoJSON).
  {
    const argv = ["aws_small_house.yaml", "-r", "5"];
    const r = await openAndRun([path.join(maps, "aws_small_house.yaml"), path.join(maps, "aws_small_house.pgm")],
                               {"robot-radius": "5", leaves: "0"});
    const got = r.state === "done" ? await pageGeojson(false) : {error: r.error};
    const want = cliGeojson(maps, argv);
    check(want.status === 1 && got.error === want.error, `${argv.join(" ")} --geojson: the page says "${got.error}"`,
          `the command line says "${want.error}"`);
    await openAndRun([path.join(maps, "nav2_depot.pgm")], {"robot-radius": "5"});
    const disabled = await page.evaluate(() => document.getElementById("download-geojson").disabled);
    const plain = cliGeojson(maps, ["nav2_depot.pgm", "-r", "5"]);
    check(disabled && plain.status === 1 && /needs a map with a resolution/.test(plain.error),
          "a plain image: no GeoJSON offered, as the command line refuses one", plain.error);
    // Back to a YAML map: a change of kind resets D (app.js, adaptRadius), which would race
    // with the setting of the next check.
    await openAndRun([path.join(maps, "aws_small_house.yaml"), path.join(maps, "aws_small_house.pgm")],
                     {"robot-radius": "0.2"});
  }

  // A new setting while a run is going: the page ends with the new setting's graph, never the
  // stale run's (which is cancelled when it has not ended by then: `cancelled` counts those).
  {
    await page.selectOption("#leaves", "0");
    const cancelledBefore = await page.evaluate(() => window.topogrid.cancelled);
    await page.setInputFiles("#map-files", [path.join(maps, "willow_garage.yaml"), path.join(maps, "willow_garage.pgm")]);
    await page.fill("#robot-radius", "0.35");
    await page.waitForFunction(() => window.topogrid.state === "done" && window.topogrid.command.includes(" -r 0.35 "),
                               null, {timeout: 240000});
    const json = await page.evaluate(() => window.topogrid.lastResult);
    const ref = runCli(maps, ["willow_garage.yaml", "-r", "0.35", "-o", "-"]);
    const cancelled = (await page.evaluate(() => window.topogrid.cancelled)) - cancelledBefore;
    check(withoutGenerator(json) === withoutGenerator(ref.stdout),
          `willow_garage.yaml, D changed to 0.35 during the run (${cancelled} run cancelled): the JSON is -r 0.35's`,
          firstDifference(json, ref.stdout));
  }

  // The colours: the legend's swatches, and the layers on the map as drawn.
  {
    const colours = await page.evaluate(() => {
      const canvas = document.getElementById("legend");
      const ctx = canvas.getContext("2d");
      const dpr = canvas.width / canvas.clientWidth;
      return window.topogrid.legend.map((e) => ({label: e.label, want: e.colour,
        got: Array.from(ctx.getImageData(Math.round(e.x * dpr), Math.round(e.y * dpr), 1, 1).data.slice(0, 3))}));
    });
    const wrong = colours.filter((c) => c.want.join() !== c.got.join());
    check(colours.length >= 13 && wrong.length === 0, `the legend's ${colours.length} swatches hold the command line's colours`,
          JSON.stringify(wrong));
    const expected = {"free": [245, 245, 245], "occupied": [35, 35, 35], "unknown": [175, 175, 175], "reached zone": [205, 225, 250],
                      "seeds": [235, 130, 30], "kept skeleton": [225, 70, 150]};
    const legendLabels = Object.fromEntries(colours.map((c) => [c.label, c.want.join()]));
    const names = Object.keys(expected).filter((k) => legendLabels[k] !== expected[k].join());
    check(names.length === 0, "the legend's colours are pictures.cpp's", names.join(", "));
    const onMap = await page.evaluate((want) => {
      const canvas = document.getElementById("view");
      const d = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height).data;
      const found = {};
      const keys = Object.fromEntries(Object.entries(want).map(([k, c]) => [c.join(), k]));
      for (let i = 0; i < d.length; i += 4) {
        const k = keys[d[i] + "," + d[i + 1] + "," + d[i + 2]];
        if (k) found[k] = (found[k] || 0) + 1;
      }
      return found;
    }, {"reached zone": [205, 225, 250], "seeds": [235, 130, 30], "kept skeleton": [225, 70, 150], "graph edges": [150, 0, 20]});
    check(["reached zone", "seeds", "kept skeleton", "graph edges"].every((k) => onMap[k] > 0),
          "the view shows the reached zone, seeds, kept skeleton and graph edges in their colours", JSON.stringify(onMap));
  }

  // A second origin, clicked, with a range of 4 m: the reached zone follows it as --origin says.
  {
    const dir = maps, name = "aws_small_house";
    let r = await openAndRun([path.join(dir, name + ".yaml"), path.join(dir, name + ".pgm")],
                             {"robot-radius": "0.2", range: "4", leaves: "0"});
    const first = JSON.parse(r.json);
    // The graph vertex farthest from the first origin: a free, reachable pixel elsewhere.
    const far = first.vertices.reduce((a, v) => (Math.hypot(v.x - first.origin_px[0], v.y - first.origin_px[1]) >
                                                  Math.hypot(a.x - first.origin_px[0], a.y - first.origin_px[1]) ? v : a));
    const [px, py] = [Math.round(far.x), Math.round(far.y)];
    const box = await page.locator("#viewport").boundingBox();
    const v = await page.evaluate(() => window.topogrid.view);
    const runsBefore = await page.evaluate(() => window.topogrid.runs);
    await page.mouse.click(box.x + (px + 0.5) * v.scale + v.tx, box.y + (py + 0.5) * v.scale + v.ty);
    r = await waitForRun(runsBefore);
    const second = r.json ? JSON.parse(r.json) : null;
    const ref = runCli(dir, [name + ".yaml", "-r", "0.2", "--range", "4", "--origin", `${px},${py}`, "-o", "-"]);
    check(second && second.origin_px.join() === `${px},${py}`, `the click put the robot on pixel (${px}, ${py})`,
          second ? "origin_px " + second.origin_px : r.error);
    check(second && withoutGenerator(r.json) === withoutGenerator(ref.stdout),
          `the clicked run's JSON is the command line's with --origin ${px},${py} --range 4`,
          r.json ? firstDifference(r.json, ref.stdout) : r.error);
    check(second && second.skeleton.reached !== first.skeleton.reached,
          `the reached zone changed: ${first.skeleton.reached} -> ${second ? second.skeleton.reached : "?"} pixels`);
    await page.click("#origin-reset");
    await page.fill("#range", "");
    await waitForRun(runsBefore + 1);
  }

  // A PNG map (its own decoder in the page; libpng on the command line).
  {
    const tmp = fs.mkdtempSync(path.join(os.tmpdir(), "topogrid-web-"));
    fs.writeFileSync(path.join(tmp, "depot.png"), pgmToPng(fs.readFileSync(path.join(maps, "nav2_depot.pgm"))));
    fs.writeFileSync(path.join(tmp, "depot.yaml"),
                     fs.readFileSync(path.join(maps, "nav2_depot.yaml"), "utf8").replace(/^image:.*$/m, "image: depot.png"));
    const r = await openAndRun([path.join(tmp, "depot.yaml"), path.join(tmp, "depot.png")], {"robot-radius": "0.25", range: ""});
    const ref = runCli(tmp, ["depot.yaml", "-r", "0.25", "-o", "-"]);
    check(r.state === "done" && withoutGenerator(r.json) === withoutGenerator(ref.stdout),
          "a PNG map: the page's JSON is the command line's", r.state === "done" ? firstDifference(r.json, ref.stdout) : r.error);

    // Errors, in the command line's words.
    const broken = {
      "bad.yaml": "image: bad.pgm\nresolution: [0.05\norigin: [0, 0, 0]\n",
      "no_origin.yaml": "image: depot.png\nresolution: 0.05\n",
      "garbage.yaml": "image: garbage.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n",
    };
    fs.writeFileSync(path.join(tmp, "garbage.pgm"), "P5\n10 10\n255\nnot enough bytes");
    for (const [name, text] of Object.entries(broken)) {
      fs.writeFileSync(path.join(tmp, name), text);
      const files = [path.join(tmp, name), path.join(tmp, name === "garbage.yaml" ? "garbage.pgm" : "depot.png")];
      const r2 = await openAndRun(files, {"robot-radius": "0.25"});
      const ref2 = runCli(tmp, [name, "-r", "0.25", "-o", "-"]);
      const line = ref2.stderr.trim().split("\n")[0];
      check(r2.state === "error" && r2.errorText === line && ref2.status === 1, `${name}: the page says "${r2.errorText}"`,
            `the command line says "${line}"`);
    }
    fs.rmSync(tmp, {recursive: true, force: true});
  }

  // A look at the page, for people: build/wasm/web-test.png.
  await page.setInputFiles("#map-files", [path.join(maps, "aws_small_house.yaml"), path.join(maps, "aws_small_house.pgm")]);
  await page.waitForFunction(() => window.topogrid.state === "done");
  await page.screenshot({path: path.join(path.dirname(args.site), "web-test.png")});

}

// Timings (docs/benchmarks.md), printed, never asserted: opening aws_small_house to its first
// drawn graph, three times; then, for each --bench map and each of --rounds rounds (3), in
// fresh pages:
//   - "at once": the map opened as soon as the page is ready (its worker's warm-up still going);
//   - "warm": three more runs of that page (D rewritten, the same value);
//   - "new worker": a run cancelled by a newer setting, whose fresh worker opens the map again;
//   - "after 3 s": a page given the few seconds a visitor takes to pick a file.
// Each with the worker's run (tgw_run: the steps and the three writers), the time from the
// files or the setting to the drawn graph, and the CPU time over that time (/proc; waiting for
// a core does not inflate it) of the worker's thread (opening the map, the run, the picture's
// pixels, sending the outputs) and of the whole renderer (the page's drawing and V8's compiler
// threads too).
function rendererTicks() {
  const root = process.pid;  // the browser is this script's child
  const parent = new Map();
  const renderers = [];
  const read = (file) => {
    const stat = fs.readFileSync(file, "utf8");
    return stat.slice(stat.lastIndexOf(")") + 2).split(" ");
  };
  for (const name of fs.readdirSync("/proc")) {
    if (!/^\d+$/.test(name)) continue;
    try {
      const f = read(`/proc/${name}/stat`);
      parent.set(Number(name), {ppid: Number(f[1]), ticks: Number(f[11]) + Number(f[12])});
      if (fs.readFileSync(`/proc/${name}/cmdline`, "utf8").includes("--type=renderer")) renderers.push(Number(name));
    } catch (e) {
      // a process that ended meanwhile
    }
  }
  const under = (pid) => {
    for (let p = pid; p > 1 && parent.has(p); p = parent.get(p).ppid) if (p === root) return true;
    return false;
  };
  const ticks = {total: 0, workers: new Map()};
  for (const pid of renderers.filter(under)) {
    ticks.total += parent.get(pid).ticks;
    for (const tid of fs.readdirSync(`/proc/${pid}/task`)) {
      try {
        if (!fs.readFileSync(`/proc/${pid}/task/${tid}/comm`, "utf8").startsWith("DedicatedWorker")) continue;
        const f = read(`/proc/${pid}/task/${tid}/stat`);
        ticks.workers.set(tid, Number(f[11]) + Number(f[12]));
      } catch (e) {
        // a thread that ended meanwhile
      }
    }
  }
  return ticks;
}

// CPU ms since `start` (rendererTicks()): the renderers' (a process that ended is not counted),
// and the workers' threads alive now (a worker that ended, a cancelled one, is not counted).
function cpuSince(start) {
  const now = rendererTicks();
  let worker = 0;
  for (const [tid, t] of now.workers) worker += t - (start.workers.get(tid) || 0);
  return {cpu: (now.total - start.total) * 10, workerCpu: worker * 10};  // 100 ticks a second
}

async function freshPage() {
  if (page) await page.close();
  page = await browser.newPage({viewport: {width: 1280, height: 900}});
  page.on("pageerror", (e) => consoleErrors.push(String(e)));
  await page.goto(url);
  await page.waitForFunction(() => window.topogrid && window.topogrid.state === "idle");
}

// One run started by `start` (files given, `opening`, or a setting changed; after `prepare`,
// untimed): {run, draw, cpu} in ms, draw from the page's files or setting to its drawn graph.
async function timedRun(start, prepare, opening) {
  const before = await page.evaluate(() => window.topogrid.runs);
  if (prepare) await prepare();
  const ticks = rendererTicks();
  await start();
  const r = await waitForRun(before);
  if (r.state !== "done") throw new Error("bench run failed: " + r.error);
  return Object.assign({run: r.timings.run, draw: opening ? r.timings.firstDraw : r.timings.cycle}, cpuSince(ticks));
}

async function runBench() {
  const draws = [];
  for (let i = 0; i < 3; ++i) {
    const r = await openAndRun([path.join(maps, "aws_small_house.yaml"), path.join(maps, "aws_small_house.pgm")],
                               {"robot-radius": i % 2 ? "0.2" : "0.20"});
    draws.push(r.timings.firstDraw);
  }
  console.log(`bench aws_small_house.yaml -r 0.2: open to first drawn graph ${draws.map((x) => x.toFixed(0)).join(", ")} ms`);
  const rounds = Number(args.rounds || 3);
  const median = (v) => {
    const s = v.slice().sort((x, y) => x - y);
    return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
  };
  const show = (x) => x.toFixed(0);
  for (const map of args.bench) {
    const name = path.basename(map);
    const samples = {"at once": [], "warm": [], "new worker": [], "after 3 s": []};
    const setRadius = (text) => () => page.fill("#robot-radius", text);
    for (let round = 0; round < rounds; ++round) {
      await freshPage();
      await page.fill("#robot-radius", "5");
      const open = () => page.setInputFiles("#map-files", [path.resolve(map)]);
      samples["at once"].push(await timedRun(open, null, true));
      for (const text of ["5.0", "5", "5.0"]) samples.warm.push(await timedRun(setRadius(text)));
      samples["new worker"].push(await timedRun(setRadius("5.0"), async () => {
        await page.fill("#robot-radius", "5");
        await page.waitForFunction(() => window.topogrid.state === "running");
        await page.waitForTimeout(300);  // the run has begun in the worker, and is cancelled
      }));
      await freshPage();
      await page.fill("#robot-radius", "5");
      await page.waitForTimeout(3000);
      samples["after 3 s"].push(await timedRun(open, null, true));
    }
    for (const [kind, list] of Object.entries(samples)) {
      const field = (key) => `${show(median(list.map((x) => x[key])))} (${list.map((x) => show(x[key])).join(", ")})`;
      console.log(`bench ${name} ${kind} (ms, median and all): run in the worker ${field("run")}; to the drawn graph ` +
                  `${field("draw")}; worker CPU ${field("workerCpu")}; renderer CPU ${field("cpu")}`);
    }
    const steps = await page.evaluate(() => JSON.stringify(window.topogrid.steps));
    console.log(`bench ${name}: last run's steps (us) ${steps}`);
  }
}

if (args.bench.length) await runBench();
else await runChecks();
check(consoleErrors.length === 0, "no uncaught error in the page", consoleErrors.join("; "));
await browser.close();
server.close();
console.log(`${checks - failures} of ${checks} checks passed`);
process.exit(failures ? 1 : 0);
