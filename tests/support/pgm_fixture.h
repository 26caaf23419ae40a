#ifndef TOPOGRID_TESTS_PGM_FIXTURE_H
#define TOPOGRID_TESTS_PGM_FIXTURE_H
// Test support: the bundled real maps as OccupancyGrid cells. The maps are 8-bit P5 PGMs
// written by map_saver (0 occupied, 205 unknown, 254 free; willow_garage has other greys), so
// map_server's trinary rule with the standard thresholds applies: v <= 89 occupied, v > 205 free.
// This is a fixture reader for files the project ships, not the product's map reader
// (port/host), which handles every format and rejects malformed files.
#include <stdint.h>
#include <stdio.h>

#include <string>
#include <vector>

#include "drawn_grid.h"

#ifndef TOPOGRID_TEST_DATA_DIR
#error "TOPOGRID_TEST_DATA_DIR must name tests/data"
#endif

namespace topogrid_test {

inline std::string bundled_map_path(const char* name) {
  return std::string(TOPOGRID_TEST_DATA_DIR) + "/maps/" + name + ".pgm";
}

inline const char* const kBundledMaps[] = {"aws_small_house", "tb3_world",  "nav2_depot",   "nav2_warehouse",
                                           "intel_lab",       "aces3_austin", "mit_csail", "willow_garage"};

// Returns false when the file cannot be read as an 8-bit P5 PGM.
inline bool load_bundled_map(const char* name, drawn_grid& out) {
  FILE* f = fopen(bundled_map_path(name).c_str(), "rb");
  if (!f) return false;
  // Header: "P5", then width, height, maxval, each possibly preceded by '#' comment lines.
  int fields[3] = {0, 0, 0};
  bool header = fgetc(f) == 'P' && fgetc(f) == '5';
  for (int i = 0; header && i < 3; ++i) {
    int c = fgetc(f);
    while (c == '#' || c == ' ' || c == '\n' || c == '\r' || c == '\t') {
      if (c == '#')
        while (c != '\n' && c != EOF) c = fgetc(f);
      c = fgetc(f);
    }
    ungetc(c, f);
    header = fscanf(f, "%d", &fields[i]) == 1;
  }
  const int w = fields[0], h = fields[1], maxval = fields[2];
  header = header && fgetc(f) != EOF;  // the single white-space byte before the raster
  if (!header || w <= 0 || h <= 0 || maxval != 255) {
    fclose(f);
    return false;
  }
  std::vector<unsigned char> raw(static_cast<size_t>(w) * static_cast<size_t>(h));
  const bool complete = fread(raw.data(), 1, raw.size(), f) == raw.size();
  fclose(f);
  if (!complete) return false;
  out = drawn_grid(w, h);
  for (size_t i = 0; i < raw.size(); ++i)
    out.cells[i] = raw[i] <= 89 ? kWall : (raw[i] > 205 ? kFree : kUnknown);
  return true;
}

// The free pixel nearest the grid centre (the command line's default origin).
inline bool central_free_pixel(const drawn_grid& g, int32_t& ox, int32_t& oy) {
  long best = -1;
  for (int32_t y = 0; y < g.height; ++y)
    for (int32_t x = 0; x < g.width; ++x) {
      if (g.cells[static_cast<size_t>(y) * static_cast<size_t>(g.width) + static_cast<size_t>(x)] != kFree) continue;
      const long ddx = x - g.width / 2, ddy = y - g.height / 2, d = ddx * ddx + ddy * ddy;
      if (best < 0 || d < best) {
        best = d;
        ox = x;
        oy = y;
      }
    }
  return best >= 0;
}

}  // namespace topogrid_test

#endif
