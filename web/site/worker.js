// The page's Web Worker (docs/web.md): opens the map (a map_server YAML with its image, or a
// lone PGM/PNG), runs the command line's pipeline in the WebAssembly module and sends back the
// outputs and a picture of the map's pixels. The page starts a fresh worker to cancel a run.
"use strict";
importScripts("topogrid.js", "js-yaml.min.js", "png.js");

// The page compiles the module once and sends it to each worker ({type: "module"}, the first
// message; app.js), so a new worker instantiates the code the page already has. Without one
// (the page could not compile it), the loader fetches and compiles its own.
let receiveModule;
const modulePromise = new Promise((resolve) => {
  receiveModule = resolve;
}).then((compiled) => {
  if (!compiled) return createTopogrid();
  return createTopogrid({
    instantiateWasm(imports, receiveInstance) {
      WebAssembly.instantiate(compiled, imports).then((instance) => receiveInstance(instance, compiled), (e) => {
        setTimeout(() => {
          throw e;  // the page's worker.onerror shows it
        });
      });
      return {};
    },
  });
});

// V8 runs WebAssembly in baseline code until it has compiled the hot functions again,
// optimised, and a long call begun in baseline code stays there (step 4 on a 4000 x 4000 map
// takes twice as long): two runs of the bundled example, each with its picture, while the
// visitor picks a map give the first real run the optimised code (docs/benchmarks.md). Only the
// worker the page starts with warms up (worker.js?warm-up); one that replaces a cancelled run
// instantiates the same compiled module, whose optimised code V8 shares. A warm-up that fails
// changes nothing but the speed.
const warmedUp = modulePromise.then(async (m) => {
  if (!self.location.search.includes("warm-up")) return;
  try {
    const response = await fetch("examples/aws_small_house.pgm");
    if (!response.ok) return;
    const bytes = new Uint8Array(await response.arrayBuffer());
    withBytes(m, bytes, (p, n) => withString(m, "warm-up.pgm", (s) => m._tgw_load_pgm(s, p, n, 0, 0, 0.65, 0.196)));
    for (let i = 0; i < 2; ++i) {
      withString(m, "warm-up", (s) => m._tgw_run(s, 4, NaN, NaN, 1, -1, -1, 0, -1, -1, 0));
      picture(m, m._tgw_width(), m._tgw_height());
    }
  } catch (e) {
    // nothing to do: the runs that follow load their own map
  }
});
let map = null;  // {name, resolution?, origin?, width, height}
let failedOpen = -1;  // the request whose open failed: its run has nothing to run on

// One request at a time, in order: an open's PNG decoding awaits, and the run after it must wait.
let queue = Promise.resolve();
self.onmessage = (event) => {
  if (event.data.type === "module") receiveModule(event.data.module);
  else if (event.data.type === "spare") spare = event.data.rgba;
  else queue = queue.then(() => handle(event.data));
};

async function handle(request) {
  const m = await modulePromise;
  await warmedUp;
  try {
    if (request.type === "open") {
      map = null;
      failedOpen = request.id;
      const t0 = performance.now();
      map = await openMap(m, request.files);
      map.openMs = performance.now() - t0;
      failedOpen = -1;
      self.postMessage({type: "opened", id: request.id, map});
    } else if (request.type === "run" && request.id !== failedOpen) {
      run(m, request);
    } else if (request.type === "geojson") {
      geojson(m, request);
    }
  } catch (e) {
    self.postMessage({type: "error", id: request.id, error: e && e.message ? e.message : String(e)});
  }
}

function text(m, which) {
  return m.UTF8ToString(m._tgw_text(which), m._tgw_text_length(which));
}

function withString(m, s, f) {
  const n = m.lengthBytesUTF8(s) + 1;
  const p = m._malloc(n);
  m.stringToUTF8(s, p, n);
  try {
    return f(p);
  } finally {
    m._free(p);
  }
}

// `bytes` in the module's memory for the call f(pointer, length).
function withBytes(m, bytes, f) {
  const p = m._malloc(Math.max(bytes.length, 1));
  m.HEAPU8.set(bytes, p);
  try {
    return f(p, bytes.length);
  } finally {
    m._free(p);
  }
}

class MapError extends Error {}

const isYaml = (name) => /\.ya?ml$/i.test(name);
const isImage = (name) => /\.(pgm|png)$/i.test(name);
const baseName = (path) => path.slice(path.lastIndexOf("/") + 1);

async function openMap(m, files) {
  const yaml = files.find((f) => isYaml(f.name));
  if (yaml) return openYaml(m, yaml, files);
  const image = files.find((f) => isImage(f.name)) || files[0];
  if (!image) throw new MapError("no file given");
  // A plain image: read as the command line reads `topogrid NAME`, trinary, thresholds 0.65 / 0.196.
  await loadImage(m, image.name, image, {mode: 0, negate: 0, occupied: 0.65, free: 0.196}, "");
  return {name: image.name, width: m._tgw_width(), height: m._tgw_height()};
}

// Loads the image into the module's map; the error line as the command line's (with `prefix`
// before it for a YAML's image: "MAP.yaml: its image ").
async function loadImage(m, path, file, how, prefix) {
  const bytes = new Uint8Array(file.buffer);
  let rc;
  const isPng = bytes.length >= 2 && bytes[0] === 0x89 && bytes[1] === 0x50;
  if (/\.png$/i.test(path) || (!/\.pgm$/i.test(path) && isPng)) {
    let img;
    try {
      img = await decodePng(bytes, (w, h) => m.UTF8ToString(m._tgw_check_image_size(w, h)));
    } catch (e) {
      throw new MapError(prefix + path + ": " + e.message);
    }
    const p = m._malloc(img.samples.length * 2);
    m.HEAPU16.set(img.samples, p >> 1);
    rc = withString(m, path, (s) => m._tgw_load_samples(s, img.width, img.height, img.channels, img.maxval, p,
                                                      how.mode, how.negate, how.occupied, how.free));
    m._free(p);
  } else {
    rc = withBytes(m, bytes, (p, n) => withString(m, path, (s) => m._tgw_load_pgm(s, p, n, how.mode, how.negate,
                                                                                  how.occupied, how.free)));
  }
  if (rc !== 0) throw new MapError(prefix + text(m, 0));
}

// ---- the map_server YAML, checked as port/host/src/map_files.cpp checks it, in its words ----

// numbers.cpp's parse_decimal: an optional sign, digits with an optional fraction, an optional
// exponent; nothing else (no hex, inf, nan or padding).
function parseDecimal(s) {
  if (typeof s !== "string" || !/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(s)) return null;
  const v = Number(s);
  return Number.isFinite(v) ? v : null;
}

// printf's %g, for the numbers the messages quote.
function formatG(v) {
  if (v === 0) return "0";
  const exponent = Math.floor(Math.log10(Math.abs(v)));
  if (exponent < -4 || exponent >= 6) {
    const [mantissa, e] = v.toExponential(5).split("e");
    const ee = Number(e);
    return mantissa.replace(/\.?0+$/, "") + "e" + (ee < 0 ? "-" : "+") + String(Math.abs(ee)).padStart(2, "0");
  }
  return v.toFixed(Math.max(0, 5 - exponent)).replace(/(\.\d*?)0+$/, "$1").replace(/\.$/, "");
}

// yaml-cpp's null: an empty value, ~ or null.
const isNull = (n) => n === undefined || n === null || n === "~" || n === "null" || n === "Null" || n === "NULL";
const isScalar = (n) => typeof n === "string";

function numberOf(n, what) {
  const v = isScalar(n) ? parseDecimal(n) : null;
  if (v === null) throw new MapError(what + " is not a number");
  return v;
}

function numberField(doc, key, required, fallback) {
  if (isNull(doc[key])) {
    if (required) throw new MapError("missing '" + key + "'");
    return fallback;
  }
  return numberOf(doc[key], "'" + key + "'");
}

const YAML_TRUE = ["y", "Y", "yes", "Yes", "YES", "true", "True", "TRUE", "on", "On", "ON"];
const YAML_FALSE = ["n", "N", "no", "No", "NO", "false", "False", "FALSE", "off", "Off", "OFF"];

function negateField(doc) {
  const n = doc.negate;
  if (isNull(n)) return false;
  const v = isScalar(n) ? parseDecimal(n) : null;
  if (v !== null) {
    if (v !== 0 && v !== 1) throw new MapError("'negate' is neither 0/1 nor a bool");
    return v !== 0;
  }
  if (YAML_TRUE.includes(n)) return true;
  if (YAML_FALSE.includes(n)) return false;
  throw new MapError("'negate' is neither 0/1 nor a bool");
}

function modeField(doc) {
  const n = doc.mode;
  if (isNull(n)) return 0;
  if (!isScalar(n)) throw new MapError("'mode' is not a string");
  const modes = {trinary: 0, scale: 1, raw: 2};
  if (!(n in modes)) throw new MapError("unknown mode '" + n + "' (trinary, scale or raw)");
  return modes[n];
}

function parseYamlFields(source) {
  let doc;
  try {
    // The failsafe schema keeps every scalar as its text, as yaml-cpp hands it over.
    doc = jsyaml.load(source, {schema: jsyaml.FAILSAFE_SCHEMA});
  } catch (e) {
    const line = e.mark ? e.mark.line : 0;
    if (/duplicated mapping key/.test(e.reason || "")) {
      const key = (source.split("\n")[line] || "").match(/^\s*["']?([^:"']+?)["']?\s*:/);
      throw new MapError("duplicate key '" + (key ? key[1] : "?") + "'");
    }
    throw new MapError("malformed YAML (line " + (line + 1) + ")");
  }
  if (doc === null || typeof doc !== "object" || Array.isArray(doc))
    throw new MapError("not a map_server YAML (no key: value map)");
  if (isNull(doc.image)) throw new MapError("missing 'image'");
  if (!isScalar(doc.image)) throw new MapError("'image' is not a file name");
  if (doc.image === "") throw new MapError("'image' is empty");
  const resolution = numberField(doc, "resolution", true, 0);
  if (!(resolution > 0)) throw new MapError("'resolution' must be positive");
  if (resolution < 1e-6 || resolution > 1e4)
    throw new MapError("'resolution' " + formatG(resolution) + " is outside 1e-06 .. 10000 metres per pixel");
  if (isNull(doc.origin)) throw new MapError("missing 'origin'");
  if (!Array.isArray(doc.origin) || doc.origin.length !== 3) throw new MapError("'origin' must be [x, y, yaw]");
  const origin = ["x", "y", "yaw"].map((name, i) => {
    const what = "'origin' " + name;
    const v = numberOf(doc.origin[i], what);
    if (v < -1e9 || v > 1e9) throw new MapError(what + " " + formatG(v) + " is outside -1e+09 .. 1e+09");
    return v;
  });
  const occupied = numberField(doc, "occupied_thresh", false, 0.65);
  const free = numberField(doc, "free_thresh", false, 0.196);
  if (occupied < 0 || occupied > 1 || free < 0 || free > 1) throw new MapError("thresholds must lie in [0, 1]");
  if (free > occupied) throw new MapError("free_thresh is above occupied_thresh");
  const negate = negateField(doc) ? 1 : 0;
  const mode = modeField(doc);
  if (mode === 1 && !(free < occupied)) throw new MapError("scale mode needs free_thresh < occupied_thresh");
  return {image: doc.image, resolution, origin, how: {mode, negate, occupied, free}};
}

async function openYaml(m, yaml, files) {
  const source = new TextDecoder().decode(new Uint8Array(yaml.buffer));
  if (yaml.buffer.byteLength > 1 << 20)
    throw new MapError(yaml.name + ": holds " + yaml.buffer.byteLength + " bytes, more than a map_server YAML needs (1048576)");
  let fields;
  try {
    fields = parseYamlFields(source);
  } catch (e) {
    if (e instanceof MapError) throw new MapError(yaml.name + ": " + e.message);
    throw e;
  }
  // As the command line run in the YAML's folder: a relative image is "./NAME".
  const path = fields.image.startsWith("/") ? fields.image : "./" + fields.image;
  const image = files.find((f) => f !== yaml && f.name === baseName(fields.image));
  const prefix = yaml.name + ": its image ";
  if (!image) throw new MapError(prefix + path + ": no such file (open it together with the YAML)");
  await loadImage(m, path, image, fields.how, prefix);
  m._tgw_set_world(fields.resolution, fields.origin[0], fields.origin[1], fields.origin[2]);
  return {name: yaml.name, width: m._tgw_width(), height: m._tgw_height(), resolution: fields.resolution,
          origin: fields.origin};
}

// ---- one run ----

// The picture's colours (port/host/src/pictures.cpp): the map in grey, the reached zone tinted.
function mapGrey(v) {
  return v < 0 ? 175 : 245 - Math.trunc((v * 21) / 10);
}
const LAYER_COLOURS = [null, null, [235, 130, 30], [250, 165, 200], [225, 70, 150]];

// The palette of tgw_picture (web/src/topogrid_web.cpp): the map's grey by cell value (as a
// byte), the same tinted for the reached zone, then seeds, skeleton, kept skeleton; RGBA words,
// little-endian (0xAABBGGRR).
let palette = 0;
function paletteIn(m) {
  if (palette) return palette;
  const words = new Uint32Array(512 + 3);
  for (let v = -128; v < 128; ++v) {
    const g = mapGrey(v);
    words[v & 255] = 0xff000000 | (g << 16) | (g << 8) | g;
    words[256 + (v & 255)] = 0xff000000 | (((g + 255) >> 1) << 16) | (((g + 205) >> 1) << 8) | ((g + 165) >> 1);
  }
  LAYER_COLOURS.slice(2).forEach((c, i) => (words[512 + i] = 0xff000000 | (c[2] << 16) | (c[1] << 8) | c[0]));
  palette = m._malloc(words.byteLength);
  m.HEAPU32.set(words, palette >> 2);
  return palette;
}

// The last run's picture, in a buffer of its own (which goes to the page without a copy), made
// a band of rows at a time in a small buffer of the module's. The page gives the buffer back
// once drawn ({type: "spare"}): the next picture of the same size reuses it rather than
// touching a fresh 64 MB on a 4000 x 4000 map.
let band = {p: 0, words: 0};
let spare = null;
function picture(m, width, height) {
  const rows = Math.max(1, Math.min(height, Math.floor((1 << 20) / width)));
  if (band.words < rows * width) {
    if (band.p) m._free(band.p);
    band = {p: m._malloc(rows * width * 4), words: rows * width};
  }
  const bytes = width * height * 4;
  const rgba = spare && spare.byteLength === bytes ? new Uint8Array(spare) : new Uint8Array(bytes);
  spare = null;
  for (let y = 0; y < height; y += rows) {
    const y1 = Math.min(height, y + rows);
    if (m._tgw_picture_rows(paletteIn(m), y, y1, band.p) !== 0) throw new Error("no run to draw");
    rgba.set(m.HEAPU8.subarray(band.p, band.p + (y1 - y) * width * 4), y * width * 4);
  }
  return rgba;
}

function run(m, r) {
  if (!map) throw new MapError("no map opened");
  const t0 = performance.now();
  const rc = withString(m, map.name, (s) => m._tgw_run(s, r.robotRadius, r.range, r.egvg, r.px ? 1 : 0, r.originX,
                                                      r.originY, r.leaves, r.merge, r.unknown, r.allOccupied ? 1 : 0));
  const runMs = performance.now() - t0;
  if (rc !== 0) {
    self.postMessage({type: "error", id: r.id, error: text(m, 0)});
    return;
  }
  const t1 = performance.now();
  const rgba = picture(m, map.width, map.height);
  const pictureMs = performance.now() - t1;
  const result = {type: "result", id: r.id, json: text(m, 1), nodelink: text(m, 2), graphml: text(m, 3),
                  notes: text(m, 4), times: JSON.parse(text(m, 5)), runMs, pictureMs, width: map.width,
                  height: map.height, rgba: rgba.buffer};
  self.postMessage(result, [rgba.buffer]);
}

// The last run's Nav2 route graph, as `--geojson` writes it (made on demand: docs/web.md).
function geojson(m, r) {
  if (!map) throw new MapError("no map opened");
  const rc = withString(m, map.name, (s) => m._tgw_geojson(s, r.cost ? 1 : 0));
  if (rc !== 0) self.postMessage({type: "geojson", id: r.id, error: text(m, 0)});
  else self.postMessage({type: "geojson", id: r.id, geojson: text(m, 6)});
}
