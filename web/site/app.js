// The page (docs/web.md): the controls, the worker that runs the command line's pipeline
// (worker.js), and the picture: the map with the reached zone, seeds and skeleton as the
// command line paints them (port/host/src/pictures.cpp), the graph drawn over it, the legend
// and a scale bar, zoom and pan, hover details. Hooks for scripts: window.topogrid.
"use strict";

const $ = (id) => document.getElementById(id);

// The command line's picture colours (port/host/src/pictures.cpp).
const COLOURS = {
  free: [245, 245, 245], unknown: [175, 175, 175], occupied: [35, 35, 35], reached: [205, 225, 250],
  seeds: [235, 130, 30], skeleton: [250, 165, 200], kept: [225, 70, 150], edge: [150, 0, 20],
  origin: [0, 150, 60], ink: [0, 0, 0], paper: [255, 255, 255],
  degree: [[120, 120, 120], [250, 200, 0], [0, 170, 0], [0, 90, 255], [170, 0, 210]],
};
const rgb = (c) => `rgb(${c[0]},${c[1]},${c[2]})`;

const hooks = {
  lastResult: null,   // the graph JSON text of the last run (the command line's bytes)
  lastError: null,    // the last error line, as the command line prints it
  notes: "",          // the command line's stderr notes of the last run
  state: "loading",   // loading | idle | running | done | error
  runs: 0,            // completed runs (results or errors)
  cancelled: 0,       // runs cancelled by a newer setting (their worker replaced)
  command: "",        // the equivalent command line
  timings: {},        // ms: open (decode), run (in the worker), picture (its pixels, in the worker),
                      //     firstDraw (open -> first drawn graph), cycle (the last setting's run
                      //     request -> its graph drawn)
  steps: null,        // the last run's per-step times, microseconds (origin, wavefront, vedm, ...)
  lastGeojson: null,  // the last route GeoJSON downloaded (#download-geojson), the command line's bytes
  legend: [],         // legend swatches: {label, colour [r, g, b], x, y} in #legend's pixels
  view: null,         // {scale, tx, ty}: screen = map * scale + t
};
window.topogrid = hooks;

let worker = null, workerBusy = false, workerHasMap = false;
let files = null, mapInfo = null, result = null, mapCanvas = null;
let requestId = 0, openStartedAt = 0, runStartedAt = 0, firstDrawPending = false, runTimer = 0;
let origin = null;  // the clicked pixel [x, y], or null for the default
const view = {scale: 1, tx: 0, ty: 0};
let fitted = true;  // the view is the whole map (no zoom or pan since): it follows a resize

function setStatus(text) {
  $("status").textContent = text;
}

function showError(line) {
  hooks.lastError = line;
  $("error").textContent = line ? "topogrid: " + line : "";
}

// ---- the worker ----

// The module, compiled once for every worker the page starts: V8 keeps one copy of its code
// for all of them, so the optimised code that the first worker's warm-up (worker.js) and runs
// made also serves a worker that replaces a cancelled run. A server that does not send
// application/wasm only costs the streaming compile.
const compiledModule = (async () => {
  try {
    return await WebAssembly.compileStreaming(fetch("topogrid.wasm"));
  } catch (e) {
    return WebAssembly.compile(await (await fetch("topogrid.wasm")).arrayBuffer());
  }
})();

// The first worker warms the module up while the visitor picks a map (worker.js).
function startWorker(warmUp) {
  if (worker) worker.terminate();
  worker = new Worker(warmUp ? "worker.js?warm-up" : "worker.js");
  const w = worker;
  compiledModule.then((module) => w.postMessage({type: "module", module}), () => w.postMessage({type: "module"}));
  workerBusy = false;
  workerHasMap = false;
  worker.onmessage = (e) => onWorkerMessage(e.data);
  worker.onerror = (e) => {
    showError("the page's worker failed: " + (e.message || "unknown error"));
    hooks.state = "error";
  };
}

function onWorkerMessage(msg) {
  if (msg.id !== requestId) return;  // a reply to a request since replaced
  if (msg.type === "geojson") {
    onGeojson(msg);
    return;
  }
  if (msg.type === "opened") {
    mapInfo = msg.map;
    hooks.timings.open = msg.map.openMs;
    workerHasMap = true;
    describeMap();
    return;
  }
  workerBusy = false;
  hooks.runs += 1;
  if (msg.type === "error") {
    showError(msg.error);
    hooks.state = "error";
    setStatus("Failed.");
    if (!workerHasMap) { mapInfo = null; result = null; draw(); drawLegend(); }
    return;
  }
  onResult(msg);
}

// A YAML map's lengths are metres, a plain image's pixels: a change of kind resets D to a
// value that means something in the new unit (0.2 m, 5 px).
let openedKind = "yaml";
function adaptRadius(kind) {
  if (kind === openedKind) return;
  openedKind = kind;
  const metres = kind === "yaml" && !$("px").checked;
  const radius = $("robot-radius"), slider = $("robot-radius-slider");
  slider.max = metres ? "1" : "50";
  slider.step = metres ? "0.01" : "0.5";
  radius.step = slider.step;
  radius.value = slider.value = metres ? "0.2" : "5";
  $("robot-radius-unit").textContent = metres ? "m" : "px";
}

// Opens the map in a fresh worker, then runs it with the current settings.
function openFiles(list) {
  adaptRadius(list.some((f) => /\.ya?ml$/i.test(f.name)) ? "yaml" : "image");
  files = list;
  mapInfo = null;
  result = null;
  origin = null;
  mapCanvas = null;
  openStartedAt = performance.now();
  firstDrawPending = true;
  hooks.timings = {};
  showError("");
  // An idle worker (started with the page, its module compiled and, after runs, optimised) opens
  // the new map; a busy one is replaced.
  if (!worker || workerBusy) startWorker();
  workerHasMap = false;
  runNow(true);
}

function readSettings() {
  const num = (id) => {
    const text = $(id).value.trim();
    return text === "" ? NaN : Number(text);
  };
  return {
    robotRadius: num("robot-radius"), egvg: num("egvg"), range: num("range"), px: $("px").checked,
    leaves: Number($("leaves").value), merge: Number($("merge").value), unknown: Number($("unknown").value),
    allOccupied: $("step3").value === "1", originX: origin ? origin[0] : -1, originY: origin ? origin[1] : -1,
  };
}

// The command line that computes the same graph (run in the map's folder).
function commandLine(s) {
  const name = files && files.length ? (files.find((f) => /\.ya?ml$/i.test(f.name)) || files[0]).name : "MAP";
  const args = ["topogrid", name, "-r", String(s.robotRadius)];
  if (!Number.isNaN(s.range)) args.push("--range", String(s.range));
  if (!Number.isNaN(s.egvg)) args.push("--egvg", String(s.egvg));
  if (s.px) args.push("--px");
  if (s.originX >= 0) args.push("--origin", s.originX + "," + s.originY);
  if (s.leaves) args.push("--leaves", "paper");
  if (s.merge >= 0) args.push(s.merge ? "--merge" : "--no-merge");
  if (s.unknown >= 0) args.push("--unknown", s.unknown ? "occupied" : "free");
  if (s.allOccupied) args.push("--all-occupied");
  args.push("-o", "graph.json");
  return args.join(" ");
}

function scheduleRun() {
  clearTimeout(runTimer);
  runTimer = setTimeout(() => runNow(false), 120);
}

// A new setting cancels a stale run: a busy worker is replaced by a fresh one, which opens the
// map again (the files stay in this page) before it runs.
function runNow(fresh) {
  if (!files) return;
  if (workerBusy && !fresh) {
    hooks.cancelled += 1;
    startWorker();
  }
  const s = readSettings();
  hooks.command = commandLine(s);
  $("command").textContent = hooks.command;
  requestId += 1;
  if (!workerHasMap) worker.postMessage({type: "open", id: requestId, files});
  worker.postMessage(Object.assign({type: "run", id: requestId}, s));
  workerBusy = true;
  $("download-geojson").disabled = true;  // until this run's route can be asked for
  runStartedAt = performance.now();
  hooks.state = "running";
  setStatus("Running...");
}

function describeMap() {
  const m = mapInfo;
  const world = m.resolution !== undefined;
  $("map-info").textContent = `${m.name}: ${m.width} x ${m.height} px` +
    (world ? `, ${m.resolution} m/px (${(m.width * m.resolution).toFixed(1)} x ${(m.height * m.resolution).toFixed(1)} m)` : "");
  $("robot-radius-unit").textContent = world && !$("px").checked ? "m" : "px";
}

// ---- results ----

function onResult(msg) {
  result = {graph: JSON.parse(msg.json), json: msg.json, nodelink: msg.nodelink, graphml: msg.graphml,
            times: msg.times, width: msg.width, height: msg.height};
  hooks.lastResult = msg.json;
  hooks.notes = msg.notes;
  hooks.timings.run = msg.runMs;
  hooks.timings.picture = msg.pictureMs;
  showError("");
  $("notes").textContent = msg.notes;
  const canvas = document.createElement("canvas");
  canvas.width = msg.width;
  canvas.height = msg.height;
  canvas.getContext("2d").putImageData(new ImageData(new Uint8ClampedArray(msg.rgba), msg.width, msg.height), 0, 0);
  worker.postMessage({type: "spare", rgba: msg.rgba}, [msg.rgba]);  // drawn: the worker's for the next picture
  const fitNeeded = !mapCanvas || mapCanvas.width !== msg.width || mapCanvas.height !== msg.height;
  mapCanvas = canvas;
  buildHoverIndex();
  drawLegend();  // first: its height sets the view's
  if (fitNeeded) {
    fit();
    drawLegend();  // again: its scale bar is the new zoom's
  }
  draw();
  showTimes(msg);
  for (const id of ["download-json", "download-nodelink", "download-graphml", "download-png"]) $(id).disabled = false;
  // The route needs metres (docs/ros.md): a map with a resolution.
  const world = mapInfo && mapInfo.resolution !== undefined;
  $("download-geojson").disabled = !world;
  $("download-geojson").title = world ? "" : "needs a map with a resolution (a map_server YAML)";
  const o = result.graph.origin_px;
  $("origin-text").textContent = `(${o[0]}, ${o[1]})` + (result.graph.origin_default ? " default" : "");
  if (firstDrawPending) {
    firstDrawPending = false;
    hooks.timings.firstDraw = performance.now() - openStartedAt;
  }
  hooks.timings.cycle = performance.now() - runStartedAt;
  hooks.steps = msg.times;
  hooks.state = "done";
  const g = result.graph;
  setStatus(`${g.vertices.length} vertices, ${g.edges.length} edges (status ${g.status}).`);
}

function showTimes(msg) {
  const t = msg.times;
  const rows = [["origin", t.origin], ["step 1 (filter)", t.filter], ["step 3 (wavefront)", t.wavefront],
                ["step 4 (vEDM)", t.vedm], ["step 5 (edges)", t.edges], ["steps 6-10 (graph)", t.graph],
                ["writing the outputs", t.writing]];
  const table = $("times");
  table.textContent = "";
  const add = (label, ms) => {
    const tr = table.insertRow();
    tr.insertCell().textContent = label;
    tr.insertCell().textContent = ms.toFixed(1) + " ms";
  };
  if (hooks.timings.open !== undefined) add("opening the map", hooks.timings.open);
  for (const [label, us] of rows) if (us) add(label, us / 1000);
  add("whole run in the worker", msg.runMs);
  add("the picture's pixels (worker)", msg.pictureMs);
}

// ---- drawing ----

function fit() {
  const vp = $("viewport");
  if (!mapCanvas) return;
  const s = Math.min(vp.clientWidth / mapCanvas.width, vp.clientHeight / mapCanvas.height);
  view.scale = s > 0 ? s : 1;
  view.tx = (vp.clientWidth - mapCanvas.width * view.scale) / 2;
  view.ty = (vp.clientHeight - mapCanvas.height * view.scale) / 2;
  fitted = true;
}

function resizeCanvas(canvas, w, h) {
  const dpr = window.devicePixelRatio || 1;
  if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
  }
  const ctx = canvas.getContext("2d");
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  return ctx;
}

// Map pixel (integer at the centre) -> screen.
const sx = (x) => (x + 0.5) * view.scale + view.tx;
const sy = (y) => (y + 0.5) * view.scale + view.ty;

// Redraws at the next frame (a pan or hover asks many times a frame).
let drawPending = false;
function drawSoon() {
  if (drawPending) return;
  drawPending = true;
  requestAnimationFrame(() => {
    drawPending = false;
    draw();
  });
}

function draw() {
  hooks.view = {scale: view.scale, tx: view.tx, ty: view.ty};
  const vp = $("viewport");
  const ctx = resizeCanvas($("view"), vp.clientWidth, vp.clientHeight);
  ctx.fillStyle = rgb(COLOURS.paper);
  ctx.fillRect(0, 0, vp.clientWidth, vp.clientHeight);
  if (!mapCanvas) return;
  ctx.imageSmoothingEnabled = false;
  ctx.drawImage(mapCanvas, view.tx, view.ty, mapCanvas.width * view.scale, mapCanvas.height * view.scale);
  if (!result) return;
  const g = result.graph;
  // Sizes as the command line's picture at `scale` picture pixels a map pixel, within 1..4.
  const s = Math.max(1, Math.min(4, view.scale));
  // The range: a circle when it does not cover the whole map.
  const range = g.params.range_px;
  if (range < Math.hypot(g.width, g.height)) {
    ctx.setLineDash([6, 4]);
    ctx.strokeStyle = rgb(COLOURS.origin);
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.arc(sx(g.origin_px[0]), sy(g.origin_px[1]), range * view.scale, 0, 2 * Math.PI);
    ctx.stroke();
    ctx.setLineDash([]);
  }
  ctx.strokeStyle = rgb(COLOURS.edge);
  ctx.lineWidth = 0.6 * s + 0.6;
  ctx.lineJoin = "round";
  ctx.lineCap = "round";
  // Only what the view shows; zoomed out, every k-th pixel of an edge (k map pixels a screen
  // pixel), which a 4000 x 4000 map's hundreds of thousands of edge pixels need to pan smoothly.
  const [vx0, vy0] = [-view.tx / view.scale - 1, -view.ty / view.scale - 1];
  const [vx1, vy1] = [(vp.clientWidth - view.tx) / view.scale + 1, (vp.clientHeight - view.ty) / view.scale + 1];
  const visible = (box) => !box || (box[2] >= vx0 && box[0] <= vx1 && box[3] >= vy0 && box[1] <= vy1);
  const stride = Math.max(1, Math.floor(1 / view.scale));
  ctx.beginPath();
  for (const e of g.edges) {
    if (!visible(e.box)) continue;
    const a = g.vertices[e.a], b = g.vertices[e.b];
    ctx.moveTo(sx(a.x), sy(a.y));
    for (let i = 0; i < e.pixels.length; i += stride) ctx.lineTo(sx(e.pixels[i][0]), sy(e.pixels[i][1]));
    ctx.lineTo(sx(b.x), sy(b.y));
  }
  ctx.stroke();
  const radius = 1.5 + s;
  ctx.lineWidth = 1;
  for (const v of g.vertices) {
    if (v.x < vx0 || v.x > vx1 || v.y < vy0 || v.y > vy1) continue;
    ctx.beginPath();
    ctx.arc(sx(v.x), sy(v.y), radius, 0, 2 * Math.PI);
    ctx.fillStyle = rgb(COLOURS.degree[Math.min(v.degree, 4)]);
    ctx.fill();
    ctx.strokeStyle = rgb(COLOURS.ink);
    ctx.stroke();
  }
  if (hoverItem) highlight(ctx, hoverItem, radius);
  const ox = sx(g.origin_px[0]), oy = sy(g.origin_px[1]), arm = 4 * s + 3;
  ctx.beginPath();
  ctx.moveTo(ox - arm, oy);
  ctx.lineTo(ox + arm, oy);
  ctx.moveTo(ox, oy - arm);
  ctx.lineTo(ox, oy + arm);
  ctx.lineCap = "butt";
  ctx.strokeStyle = "#fff";
  ctx.lineWidth = 5;
  ctx.stroke();
  ctx.strokeStyle = rgb(COLOURS.origin);
  ctx.lineWidth = 3;
  ctx.stroke();
  drawScaleBar(ctx, vp.clientWidth, vp.clientHeight);
}

function highlight(ctx, item, radius) {
  const g = result.graph;
  ctx.strokeStyle = "rgba(0, 200, 255, 0.9)";
  ctx.lineWidth = 3;
  ctx.beginPath();
  if (item.kind === "vertex") {
    ctx.arc(sx(item.v.x), sy(item.v.y), radius + 3, 0, 2 * Math.PI);
  } else {
    const a = g.vertices[item.e.a], b = g.vertices[item.e.b];
    ctx.moveTo(sx(a.x), sy(a.y));
    for (const p of item.e.pixels) ctx.lineTo(sx(p[0]), sy(p[1]));
    ctx.lineTo(sx(b.x), sy(b.y));
  }
  ctx.stroke();
}

// pictures.cpp's nice_length: 5, 2 or 1 times a power of ten, at most `limit`.
function niceLength(limit) {
  const p = Math.pow(10, Math.floor(Math.log10(limit)));
  for (const m of [5, 2, 1]) if (m * p <= limit) return m * p;
  return p;
}

function scaleBar(widthPx) {
  const g = result.graph;
  const world = g.resolution !== null;
  const unitPx = world ? view.scale / g.resolution : view.scale;  // screen px per metre (or map px)
  const units = niceLength(widthPx / 4 / unitPx);
  const label = (units >= 1 ? units.toFixed(0) : String(Number(units.toPrecision(6)))) + (world ? " m" : " px");
  return {px: units * unitPx, label};
}

// A scale bar of the view, bottom left, as the legend's (a quarter of the width at most).
function drawScaleBar(ctx, w, h) {
  const bar = scaleBar(w);
  const x0 = 10, y0 = h - 14;
  ctx.fillStyle = "rgba(255,255,255,0.8)";
  ctx.fillRect(x0 - 6, y0 - 14, bar.px + 80, 24);
  ctx.fillStyle = rgb(COLOURS.ink);
  ctx.fillRect(x0, y0, Math.round(bar.px), 4);
  ctx.fillRect(x0, y0 - 5, 2, 9);
  ctx.fillRect(x0 + Math.round(bar.px) - 2, y0 - 5, 2, 9);
  ctx.font = "12px sans-serif";
  ctx.fillText(bar.label, x0 + Math.round(bar.px) + 7, y0 + 5);
}

// pictures.cpp's legend: every colour with the counts, the robot's size, and a scale bar.
function legendEntries(g) {
  const byDegree = [0, 0, 0, 0, 0];
  for (const v of g.vertices) byDegree[Math.min(v.degree, 4)] += 1;
  const e = [
    ["square", COLOURS.free, "free"], ["square", COLOURS.unknown, "unknown"], ["square", COLOURS.occupied, "occupied"],
    ["square", COLOURS.reached, "reached zone"], ["square", COLOURS.seeds, "seeds"],
    ["square", COLOURS.skeleton, "skeleton"], ["square", COLOURS.kept, "kept skeleton"],
    ["line", COLOURS.edge, `graph edges (${g.edges.length})`],
  ];
  if (byDegree[0]) e.push(["disk", COLOURS.degree[0], `degree 0 (${byDegree[0]})`]);
  for (let d = 1; d <= 4; ++d) e.push(["disk", COLOURS.degree[d], `degree ${d === 4 ? "4+" : d} (${byDegree[d]})`]);
  e.push(["cross", COLOURS.origin, "origin"]);
  return e;
}

function drawLegend() {
  const canvas = $("legend");
  const width = canvas.clientWidth || 600;
  const font = width >= 900 ? 15 : 12, row = font * 1.6, pad = font * 0.6;
  hooks.legend = [];
  if (!result) {
    resizeCanvas(canvas, width, 1);
    canvas.style.height = "0px";
    return;
  }
  const g = result.graph;
  const measure = canvas.getContext("2d");
  measure.font = font + "px sans-serif";
  const entries = legendEntries(g);
  let x = pad, y = pad + row;
  const at = [];
  for (const [, , label] of entries) {
    const w = font + font * 0.5 + measure.measureText(label).width + font * 1.2;
    if (x + w > width - pad && x > pad) { x = pad; y += row; }
    at.push([x, y]);
    x += w;
  }
  const height = Math.ceil(y + 2 * row + pad);
  canvas.style.height = height + "px";
  const ctx = resizeCanvas(canvas, width, height);
  ctx.fillStyle = rgb(COLOURS.paper);
  ctx.fillRect(0, 0, width, height);
  ctx.font = font + "px sans-serif";
  ctx.fillStyle = rgb(COLOURS.ink);
  const robot = g.params.robot_radius_px;
  ctx.fillText(g.resolution !== null
    ? `robot radius D = ${(robot * g.resolution).toFixed(2)} m (${robot.toFixed(1)} px), ${Number(g.resolution.toPrecision(3))} m/px`
    : `robot radius D = ${robot.toFixed(1)} px`, pad, pad + font * 0.85);
  entries.forEach(([kind, colour, label], i) => {
    const [ex, ey] = at[i];
    const s = font, cy = ey + s / 2;
    ctx.fillStyle = rgb(colour);
    if (kind === "square") {
      ctx.fillRect(Math.floor(ex), Math.floor(ey), s, s);
      ctx.strokeStyle = "rgb(90,90,90)";
      ctx.lineWidth = 1;
      ctx.strokeRect(Math.floor(ex) + 0.5, Math.floor(ey) + 0.5, s - 1, s - 1);
    } else if (kind === "line") {
      ctx.fillRect(Math.floor(ex), Math.floor(cy) - 1, s, 3);
    } else if (kind === "disk") {
      ctx.beginPath();
      ctx.arc(ex + s / 2, cy, s / 2, 0, 2 * Math.PI);
      ctx.fill();
      ctx.strokeStyle = rgb(COLOURS.ink);
      ctx.lineWidth = 1;
      ctx.stroke();
    } else {
      ctx.fillRect(Math.floor(ex), Math.floor(cy) - 1, s, 3);
      ctx.fillRect(Math.floor(ex + s / 2) - 1, Math.floor(ey), 3, s);
    }
    ctx.fillStyle = rgb(COLOURS.ink);
    ctx.fillText(label, ex + s * 1.5, ey + s * 0.85);
    // The swatch's centre, for scripts that check the colours (a disk's and a square's centre
    // hold the colour itself).
    hooks.legend.push({label, colour, x: Math.floor(ex) + s / 2, y: kind === "square" ? Math.floor(ey) + s / 2 : cy});
  });
  const bar = scaleBar(width);
  const x0 = Math.floor(pad), y0 = Math.floor(y + row + font * 0.6);
  ctx.fillStyle = rgb(COLOURS.ink);
  ctx.fillRect(x0, y0, Math.round(bar.px), 4);
  ctx.fillRect(x0, y0 - 5, 2, 9);
  ctx.fillRect(x0 + Math.round(bar.px) - 2, y0 - 5, 2, 9);
  ctx.fillText(bar.label + " (at this zoom)", x0 + Math.round(bar.px) + font * 0.6, y0 + 5);
}

// ---- hover: the vertex or edge under the pointer ----

let hoverIndex = null, hoverItem = null;
const CELL = 32;  // map pixels a bucket side

// Buckets of CELL x CELL map pixels: the vertices in each, and the edges that pass through it
// (each edge once a bucket); an edge's bounding box for the drawing's culling.
function buildHoverIndex() {
  const g = result.graph;
  const cols = Math.ceil(g.width / CELL) || 1;
  const vertices = new Map(), edges = new Map();
  const put = (map, k, i) => {
    let list = map.get(k);
    if (!list) map.set(k, (list = []));
    if (list[list.length - 1] !== i) list.push(i);
  };
  const key = (x, y) => Math.floor(y / CELL) * cols + Math.floor(x / CELL);
  g.vertices.forEach((v, i) => put(vertices, key(v.x, v.y), i));
  g.edges.forEach((e, i) => {
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (const p of e.pixels) {
      put(edges, key(p[0], p[1]), i);
      if (p[0] < x0) x0 = p[0];
      if (p[0] > x1) x1 = p[0];
      if (p[1] < y0) y0 = p[1];
      if (p[1] > y1) y1 = p[1];
    }
    for (const v of [g.vertices[e.a], g.vertices[e.b]]) {
      x0 = Math.min(x0, v.x); x1 = Math.max(x1, v.x); y0 = Math.min(y0, v.y); y1 = Math.max(y1, v.y);
    }
    e.box = [x0, y0, x1, y1];
  });
  hoverIndex = {cols, vertices, edges};
}

function itemAt(mx, my) {
  if (!hoverIndex) return null;
  const g = result.graph;
  const x = (mx - view.tx) / view.scale - 0.5, y = (my - view.ty) / view.scale - 0.5;
  const reach = Math.max(6 / view.scale, 1.5);  // 6 screen pixels, or 1.5 map pixels
  let best = null, bestD = Infinity;
  const consider = (d, item) => {
    if (d < bestD) { bestD = d; best = item; }
  };
  const c0 = Math.floor((x - reach) / CELL), c1 = Math.floor((x + reach) / CELL);
  const r0 = Math.floor((y - reach) / CELL), r1 = Math.floor((y + reach) / CELL);
  const seen = new Set();
  for (let r = r0; r <= r1; ++r) {
    for (let c = c0; c <= c1; ++c) {
      if (c < 0 || c >= hoverIndex.cols) continue;
      const k = r * hoverIndex.cols + c;
      // Vertices win over the edge pixels beside them.
      for (const i of hoverIndex.vertices.get(k) || []) {
        const v = g.vertices[i];
        consider(Math.hypot(v.x - x, v.y - y) - reach, {kind: "vertex", v});
      }
      for (const i of hoverIndex.edges.get(k) || []) {
        if (seen.has(i)) continue;
        seen.add(i);
        const e = g.edges[i];
        for (const p of e.pixels) consider(Math.hypot(p[0] - x, p[1] - y), {kind: "edge", e});
      }
    }
  }
  return bestD <= reach ? best : null;
}

function describe(item) {
  const g = result.graph, world = g.resolution !== null;
  const m = (px, metres) => (world ? `${metres} m (${px} px)` : `${px} px`);
  if (item.kind === "vertex") {
    const v = item.v;
    return `vertex ${v.id}\ndegree ${v.degree}\nclearance ${m(v.clearance_px, v.clearance_m)}` +
           `\nat (${v.x}, ${v.y}) px` + (world ? `, (${v.wx}, ${v.wy}) m` : "");
  }
  const e = item.e;
  return `edge ${e.id}: vertex ${e.a} - vertex ${e.b}\nlength ${m(e.length_px, e.length_m)}` +
         `\nmin clearance ${m(e.min_clearance_px, e.min_clearance_m)}`;
}

// ---- interaction ----

function zoomAt(factor, mx, my) {
  const s = Math.max(0.01, Math.min(64, view.scale * factor));
  view.tx = mx - ((mx - view.tx) * s) / view.scale;
  view.ty = my - ((my - view.ty) * s) / view.scale;
  view.scale = s;
  fitted = false;
  draw();
  drawLegend();
}

function setupViewport() {
  const vp = $("viewport");
  let drag = null;
  vp.addEventListener("wheel", (e) => {
    e.preventDefault();
    const r = vp.getBoundingClientRect();
    zoomAt(Math.pow(1.0015, -e.deltaY), e.clientX - r.left, e.clientY - r.top);
  }, {passive: false});
  vp.addEventListener("pointerdown", (e) => {
    if (e.button !== 0 || e.target !== $("view")) return;  // not the zoom buttons
    drag = {x: e.clientX, y: e.clientY, tx: view.tx, ty: view.ty, moved: false};
    vp.setPointerCapture(e.pointerId);
  });
  vp.addEventListener("pointermove", (e) => {
    const r = vp.getBoundingClientRect();
    if (drag) {
      const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
      if (Math.abs(dx) + Math.abs(dy) > 4) drag.moved = true;
      if (drag.moved) {
        vp.classList.add("dragging");
        view.tx = drag.tx + dx;
        view.ty = drag.ty + dy;
        fitted = false;
        drawSoon();
      }
      return;
    }
    const item = result ? itemAt(e.clientX - r.left, e.clientY - r.top) : null;
    const tip = $("hover");
    if (item !== hoverItem) { hoverItem = item; drawSoon(); }
    if (item) {
      tip.hidden = false;
      tip.textContent = describe(item);
      tip.style.left = e.clientX - r.left + 14 + "px";
      tip.style.top = e.clientY - r.top + 14 + "px";
    } else {
      tip.hidden = true;
    }
  });
  vp.addEventListener("pointerup", (e) => {
    vp.classList.remove("dragging");
    if (drag && !drag.moved && mapCanvas) {
      // A click: the robot stands on that pixel.
      const r = vp.getBoundingClientRect();
      const x = Math.floor((e.clientX - r.left - view.tx) / view.scale);
      const y = Math.floor((e.clientY - r.top - view.ty) / view.scale);
      if (x >= 0 && y >= 0 && x < mapCanvas.width && y < mapCanvas.height) {
        origin = [x, y];
        $("origin-text").textContent = `(${x}, ${y}) clicked`;
        runNow(false);
      }
    }
    drag = null;
  });
  $("zoom-in").onclick = () => zoomAt(1.5, vp.clientWidth / 2, vp.clientHeight / 2);
  $("zoom-out").onclick = () => zoomAt(1 / 1.5, vp.clientWidth / 2, vp.clientHeight / 2);
  $("zoom-fit").onclick = () => { fit(); draw(); drawLegend(); };
  new ResizeObserver(() => {
    if (fitted) fit();
    draw();
  }).observe(vp);
  window.addEventListener("resize", () => drawLegend());
}

async function readFiles(list) {
  return Promise.all(Array.from(list).map(async (f) => ({name: f.name, buffer: await f.arrayBuffer()})));
}

function download(name, data, type) {
  const url = URL.createObjectURL(data instanceof Blob ? data : new Blob([data], {type}));
  const a = document.createElement("a");
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

// The worker makes the route of its last run, which is the one shown (requests are answered in
// order, and a newer run changes requestId, so a stale answer is dropped).
function requestGeojson() {
  if (!result || workerBusy) return;
  worker.postMessage({type: "geojson", id: requestId, cost: $("geojson-cost").checked});
}

function onGeojson(msg) {
  if (msg.error) {
    showError(msg.error);
    return;
  }
  hooks.lastGeojson = msg.geojson;
  download(baseName() + ".geojson", msg.geojson, "application/geo+json");
}

function baseName() {
  return mapInfo ? mapInfo.name.replace(/\.[^.]*$/, "") : "map";
}

// The view and its legend in one PNG.
function viewPng() {
  const a = $("view"), b = $("legend");
  const out = document.createElement("canvas");
  out.width = Math.max(a.width, b.width);
  out.height = a.height + b.height;
  const ctx = out.getContext("2d");
  ctx.fillStyle = "#fff";
  ctx.fillRect(0, 0, out.width, out.height);
  ctx.drawImage(a, 0, 0);
  ctx.drawImage(b, 0, a.height);
  return new Promise((resolve) => out.toBlob(resolve, "image/png"));
}

function setup() {
  $("map-files").addEventListener("change", async (e) => {
    if (e.target.files.length) openFiles(await readFiles(e.target.files));
    e.target.value = "";  // so that picking the same files again (after editing them) reopens them
  });
  document.addEventListener("dragover", (e) => { e.preventDefault(); document.body.classList.add("drop-target"); });
  document.addEventListener("dragleave", (e) => { if (!e.relatedTarget) document.body.classList.remove("drop-target"); });
  document.addEventListener("drop", async (e) => {
    e.preventDefault();
    document.body.classList.remove("drop-target");
    if (e.dataTransfer.files.length) openFiles(await readFiles(e.dataTransfer.files));
  });
  $("open-example").onclick = async () => {
    const names = ["aws_small_house.yaml", "aws_small_house.pgm"];
    const list = await Promise.all(names.map(async (name) => ({name, buffer: await (await fetch("examples/" + name)).arrayBuffer()})));
    openFiles(list);
  };
  const radius = $("robot-radius"), slider = $("robot-radius-slider");
  radius.addEventListener("input", () => { slider.value = radius.value; scheduleRun(); });
  slider.addEventListener("input", () => { radius.value = slider.value; scheduleRun(); });
  for (const id of ["egvg", "range"]) $(id).addEventListener("input", scheduleRun);
  for (const id of ["leaves", "merge", "unknown", "step3"]) $(id).addEventListener("change", () => runNow(false));
  $("px").addEventListener("change", () => { if (mapInfo) describeMap(); runNow(false); });
  $("origin-reset").onclick = () => { origin = null; runNow(false); };
  $("download-json").onclick = () => download(baseName() + ".json", result.json, "application/json");
  $("download-nodelink").onclick = () => download(baseName() + ".nodelink.json", result.nodelink, "application/json");
  $("download-graphml").onclick = () => download(baseName() + ".graphml", result.graphml, "application/xml");
  $("download-png").onclick = async () => download(baseName() + ".png", await viewPng(), "image/png");
  $("download-geojson").onclick = requestGeojson;
  setupViewport();
  startWorker(true);  // the module compiles and warms up while the visitor picks a map
  draw();
  hooks.state = "idle";
  setStatus("Open a map to begin.");
}

setup();
