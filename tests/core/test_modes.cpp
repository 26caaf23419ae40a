// int8 and int16 workspaces give the same result wherever both apply.
#include <CppUTest/TestHarness.h>

#include "drawn_grid.h"
#include "pgm_fixture.h"
#include "status_equal.h"

using namespace topogrid;
using namespace topogrid_test;

namespace {

void check_same(const drawn_grid& g, const skeleton_params& p) {
  owned_workspace<int16_t> wide(g.width, g.height);
  owned_workspace<int8_t> narrow(g.width, g.height);
  STATUS_EQUAL(status::ok, extract_skeleton(g.view(), p, wide.ws));
  STATUS_EQUAL(status::ok, extract_skeleton(g.view(), p, narrow.ws));
  LONGS_EQUAL(wide.ws.reached(), narrow.ws.reached());
  LONGS_EQUAL(wide.ws.seeds(), narrow.ws.seeds());
  LONGS_EQUAL(wide.ws.edges(), narrow.ws.edges());
  for (int32_t y = 0; y < g.height; ++y)
    for (int32_t x = 0; x < g.width; ++x) {
      LONGS_EQUAL(wide.ws.flags_at(x, y), narrow.ws.flags_at(x, y));
      CHECK_EQUAL(wide.ws.has_vector(x, y), narrow.ws.has_vector(x, y));
      if (!wide.ws.has_vector(x, y)) continue;
      const cell<int16_t>& a = wide.ws.at(x, y);
      const cell<int8_t>& b = narrow.ws.at(x, y);
      LONGS_EQUAL(a.dx, b.dx);
      LONGS_EQUAL(a.dy, b.dy);
    }
}

}  // namespace

TEST_GROUP(Modes){};

TEST(Modes, Int8AndInt16AgreeOnRandomGrids) {
  lcg rng = {7};
  for (int trial = 0; trial < 60; ++trial) {
    drawn_grid g(128, 120);
    g.scatter(rng, 3 + static_cast<uint32_t>(trial % 20));
    g.at(64, 60) = kFree;
    skeleton_params p = params_at(64, 60, 150, 4 + static_cast<uint32_t>(trial % 8));
    p.all_occupied = (trial % 3) == 0;
    p.egvg_distance_half_px = (trial % 4) == 0 ? 30 : 0;
    check_same(g, p);
  }
}

TEST(Modes, Int8AndInt16AgreeOnARealMapCrop) {
  drawn_grid map(1, 1);
  CHECK_TRUE(load_bundled_map("intel_lab", map));
  // 60 px range from an origin inside the map: the zone box is 123 px, inside int8's 128.
  int32_t ox = 0, oy = 0;
  CHECK_TRUE(central_free_pixel(map, ox, oy));
  check_same(map, params_at(ox, oy, 60, 8));
}

TEST(Modes, Int8RefusesAZoneWiderThan128Pixels) {
  drawn_grid g(300, 300);
  owned_workspace<int8_t> narrow(g.width, g.height);
  STATUS_EQUAL(status::zone_too_large, extract_skeleton(g.view(), params_at(150, 150, 64, 4), narrow.ws));
  STATUS_EQUAL(status::ok, extract_skeleton(g.view(), params_at(150, 150, 62, 4), narrow.ws));
  // At a corner the box is clipped by the grid, so a longer range fits.
  STATUS_EQUAL(status::ok, extract_skeleton(g.view(), params_at(0, 0, 126, 4), narrow.ws));
  STATUS_EQUAL(status::zone_too_large, extract_skeleton(g.view(), params_at(0, 0, 127, 4), narrow.ws));
}
