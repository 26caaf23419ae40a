// The memory a run holds and the --max-memory budget (pipeline.h); the default budget, read
// from the machine, is machine_memory.cpp's.
#include <stdint.h>

#include "topogrid_host/pipeline.h"

namespace topogrid_host {

namespace {

uint64_t pixels(int32_t width, int32_t height) {
  return uint64_t(width > 0 ? width : 0) * uint64_t(height > 0 ? height : 0);
}

}  // namespace

uint64_t pipeline_memory_bytes(int32_t width, int32_t height, const run_settings& s) {
  const uint64_t px = pixels(width, height);
  uint64_t bytes = px * (sizeof(int8_t) + sizeof(topogrid::cell<int16_t>));  // cells, workspace
  if (s.median || s.smooth) bytes += 2 * px;                                 // filtered grid, scratch
  return bytes;
}

uint64_t output_memory_bytes(int32_t width, int32_t height, const cli_options& o) {
  const uint64_t px = pixels(width, height);
  uint64_t bytes = 0;
  if (!o.vedm_path.empty()) bytes += 4 * px;  // the dump, 2 x int16 per pixel
  // Pictures: RGB at up to 4 picture pixels per map pixel on small maps (pictures.cpp), then
  // the PNG (at worst a little over the raw bytes) and, for the SVG, its base64.
  const int32_t side = width > height ? width : height;
  const uint64_t scale = side > 0 && 1200 / side >= 4 ? 4 : side > 0 && 1200 / side > 1 ? 1200 / side : 1;
  const uint64_t rgb = 3 * px * scale * scale;
  if (!o.png_path.empty()) bytes += 2 * rgb + (rgb >> 6);
  if (!o.svg_path.empty()) bytes += 2 * rgb + (rgb >> 6) + (rgb * 4) / 3;
  return bytes;
}

uint64_t run_memory_bytes(int32_t width, int32_t height, const cli_options& o) {
  return pipeline_memory_bytes(width, height, o) + output_memory_bytes(width, height, o);
}

uint64_t max_memory_bytes(const run_settings& o) {
  return o.max_memory_bytes ? o.max_memory_bytes : default_max_memory_bytes();
}

}  // namespace topogrid_host
