// A PNG decoder for the page's worker (docs/web.md): the samples exactly as the command line's
// libpng reading gives them (port/host/src/png.cpp: palette -> RGB, grey below 8 bits -> 8
// bits, tRNS -> alpha, 16 bits kept, no gamma applied), so that a PNG map gives the same cells
// as on the command line. The browser inflates (DecompressionStream); a canvas would apply
// colour management and drop 16-bit precision.
"use strict";

const PNG_SIGNATURE = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];

// bytes (Uint8Array) -> {width, height, channels, maxval, samples (Uint16Array)}; throws an
// Error whose message is the problem, without the file name. checkSize(width, height) answers
// "" or the size problem (the module's check_image_size) before the raster is allocated.
async function decodePng(bytes, checkSize) {
  for (let i = 0; i < 8; ++i) if (bytes[i] !== PNG_SIGNATURE[i]) throw new Error("not a PNG file");
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let pos = 8, header = null, palette = null, trns = null;
  const idat = [];
  while (pos + 8 <= bytes.length) {
    const length = view.getUint32(pos);
    const type = String.fromCharCode(bytes[pos + 4], bytes[pos + 5], bytes[pos + 6], bytes[pos + 7]);
    const data = bytes.subarray(pos + 8, pos + 8 + length);
    if (data.length < length) throw new Error("malformed PNG: truncated chunk " + type);
    if (type === "IHDR") {
      header = {width: view.getUint32(pos + 8), height: view.getUint32(pos + 12), depth: data[8], colour: data[9],
                interlace: data[12]};
    } else if (type === "PLTE") {
      palette = data;
    } else if (type === "tRNS") {
      trns = data;
    } else if (type === "IDAT") {
      idat.push(data);
    } else if (type === "IEND") {
      break;
    }
    pos += 12 + length;
  }
  if (!header) throw new Error("malformed PNG: no IHDR");
  const {width, height, depth, colour} = header;
  const perPixel = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[colour];
  if (!perPixel) throw new Error("malformed PNG: colour type " + colour);
  if (colour === 3 && !palette) throw new Error("malformed PNG: palette image without PLTE");
  const sizeProblem = checkSize(width, height);
  if (sizeProblem) throw new Error(sizeProblem);

  const stream = new Blob(idat).stream().pipeThrough(new DecompressionStream("deflate"));
  let raw;
  try {
    raw = new Uint8Array(await new Response(stream).arrayBuffer());
  } catch (e) {
    throw new Error("malformed PNG: " + (e && e.message ? e.message : "bad compressed data"));
  }

  // Channels after expansion, as libpng's png_set_expand leaves them.
  const hasTrns = trns !== null && (colour === 0 || colour === 2 || colour === 3);
  const channels = colour === 3 ? (hasTrns ? 4 : 3) : perPixel + (hasTrns ? 1 : 0);
  const maxval = depth === 16 ? 65535 : 255;
  const samples = new Uint16Array(width * height * channels);
  const bitsPerPixel = perPixel * depth;
  const passes = header.interlace
    ? [[0, 0, 8, 8], [4, 0, 8, 8], [0, 4, 4, 8], [2, 0, 4, 4], [0, 2, 2, 4], [1, 0, 2, 2], [0, 1, 1, 2]]
    : [[0, 0, 1, 1]];
  let offset = 0;
  for (const [x0, y0, dx, dy] of passes) {
    const pw = Math.ceil((width - x0) / dx), ph = Math.ceil((height - y0) / dy);
    if (pw <= 0 || ph <= 0) continue;
    const rowBytes = Math.ceil((pw * bitsPerPixel) / 8);
    const bpp = Math.max(1, bitsPerPixel >> 3);
    let previous = new Uint8Array(rowBytes);
    for (let r = 0; r < ph; ++r) {
      if (offset + 1 + rowBytes > raw.length) throw new Error("malformed PNG: not enough image data");
      const filter = raw[offset];
      const row = raw.slice(offset + 1, offset + 1 + rowBytes);
      offset += 1 + rowBytes;
      unfilter(filter, row, previous, bpp);
      previous = row;
      const y = y0 + r * dy;
      for (let c = 0; c < pw; ++c) {
        const x = x0 + c * dx;
        putPixel(samples, (y * width + x) * channels, row, c, header, palette, trns, hasTrns, perPixel);
      }
    }
  }
  return {width, height, channels, maxval, samples};
}

function unfilter(filter, row, previous, bpp) {
  const n = row.length;
  switch (filter) {
    case 0: break;
    case 1: for (let i = bpp; i < n; ++i) row[i] = (row[i] + row[i - bpp]) & 255; break;
    case 2: for (let i = 0; i < n; ++i) row[i] = (row[i] + previous[i]) & 255; break;
    case 3:
      for (let i = 0; i < n; ++i) row[i] = (row[i] + (((i >= bpp ? row[i - bpp] : 0) + previous[i]) >> 1)) & 255;
      break;
    case 4:
      for (let i = 0; i < n; ++i) {
        const a = i >= bpp ? row[i - bpp] : 0, b = previous[i], c = i >= bpp ? previous[i - bpp] : 0;
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        row[i] = (row[i] + (pa <= pb && pa <= pc ? a : pb <= pc ? b : c)) & 255;
      }
      break;
    default: throw new Error("malformed PNG: unknown filter type " + filter);
  }
}

// Sample `k` of pixel `c` of a row at the image's bit depth.
function sampleAt(row, c, k, perPixel, depth) {
  const index = c * perPixel + k;
  if (depth === 16) return (row[2 * index] << 8) | row[2 * index + 1];
  if (depth === 8) return row[index];
  const bit = index * depth;
  return (row[bit >> 3] >> (8 - depth - (bit & 7))) & ((1 << depth) - 1);
}

function putPixel(out, at, row, c, h, palette, trns, hasTrns, perPixel) {
  const depth = h.depth;
  if (h.colour === 3) {
    const i = sampleAt(row, c, 0, 1, depth);
    out[at] = palette[3 * i]; out[at + 1] = palette[3 * i + 1]; out[at + 2] = palette[3 * i + 2];
    if (hasTrns) out[at + 3] = i < trns.length ? trns[i] : 255;
    return;
  }
  // Grey below 8 bits is scaled to 8 (libpng's expand: 0..2^d-1 -> 0..255).
  const scale = depth < 8 ? 255 / ((1 << depth) - 1) : 1;
  let opaque = true;
  for (let k = 0; k < perPixel; ++k) out[at + k] = sampleAt(row, c, k, perPixel, depth) * scale;
  if (hasTrns) {
    const tv = new DataView(trns.buffer, trns.byteOffset, trns.byteLength);
    if (h.colour === 0) {
      opaque = sampleAt(row, c, 0, 1, depth) !== tv.getUint16(0);
    } else {
      opaque = !(sampleAt(row, c, 0, 3, depth) === tv.getUint16(0) && sampleAt(row, c, 1, 3, depth) === tv.getUint16(2) &&
                 sampleAt(row, c, 2, 3, depth) === tv.getUint16(4));
    }
    out[at + perPixel] = opaque ? (depth === 16 ? 65535 : 255) : 0;
  }
}
