#ifndef TOPOGRID_TESTS_PGM_FIXTURE_H
#define TOPOGRID_TESTS_PGM_FIXTURE_H
// Test support: the bundled real maps as OccupancyGrid cells (-1, 0, 100), read by port/host.
#include <stdint.h>

#include <string>
#include <vector>

#include "drawn_grid.h"
#include "topogrid_host/map.h"

#ifndef TOPOGRID_TEST_DATA_DIR
#error "TOPOGRID_TEST_DATA_DIR must name tests/data"
#endif

namespace topogrid_test {

inline std::string bundled_map_path(const char* name) {
  return std::string(TOPOGRID_TEST_DATA_DIR) + "/maps/" + name + ".pgm";
}

inline const char* const kBundledMaps[] = {"aws_small_house", "tb3_world",    "nav2_depot", "nav2_warehouse",
                                           "intel_lab",       "aces3_austin", "mit_csail",  "willow_garage"};

// Reads the map through the host port's reader (plain-image defaults: map_saver's thresholds,
// trinary), so the tests see the cells the command line sees. False when it cannot be read.
inline bool load_bundled_map(const char* name, drawn_grid& out) {
  const topogrid_host::result<topogrid_host::occupancy_map> map =
      topogrid_host::read_plain_image_map(bundled_map_path(name));
  if (!map.ok()) return false;
  out = drawn_grid(map.value.width, map.value.height);
  out.cells = map.value.cells;
  return true;
}

// The free pixel nearest the grid centre (the command line's default origin).
inline bool central_free_pixel(const drawn_grid& g, int32_t& ox, int32_t& oy) {
  long best = -1;
  for (int32_t y = 0; y < g.height; ++y)
    for (int32_t x = 0; x < g.width; ++x) {
      if (g.cells[static_cast<size_t>(y) * static_cast<size_t>(g.width) + static_cast<size_t>(x)] != kFree)
        continue;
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
