// Step 2: the threshold rule and the unknown policy.
#include <CppUTest/TestHarness.h>

#include "drawn_grid.h"
#include "status_equal.h"

using namespace topogrid;
using namespace topogrid_test;

TEST_GROUP(Binarize){};

TEST(Binarize, LogOddsAboveThresholdIsOccupied) {
  const binarize_params b = log_odds_binarization();
  CHECK_FALSE(is_occupied(0, b));  // p = 0.5 is not occupied: "above is occupied"
  CHECK_TRUE(is_occupied(1, b));
  CHECK_FALSE(is_occupied(-1, b));  // -1 is plain log-odds here, not "unknown"
  CHECK_TRUE(is_occupied(127, b));
  CHECK_FALSE(is_occupied(-128, b));
}

TEST(Binarize, ThresholdMovesTheBoundary) {
  const binarize_params b = log_odds_binarization(40);
  CHECK_FALSE(is_occupied(40, b));
  CHECK_TRUE(is_occupied(41, b));
  const binarize_params n = log_odds_binarization(-10);
  CHECK_TRUE(is_occupied(-9, n));
  CHECK_FALSE(is_occupied(-10, n));
}

TEST(Binarize, OccupancyGridUnknownFollowsPolicy) {
  const binarize_params as_free = occupancy_grid_binarization(unknown_policy::free);
  const binarize_params as_wall = occupancy_grid_binarization(unknown_policy::occupied);
  CHECK_FALSE(is_occupied(-1, as_free));
  CHECK_TRUE(is_occupied(-1, as_wall));
  CHECK_FALSE(is_occupied(50, as_free));
  CHECK_TRUE(is_occupied(51, as_free));
  CHECK_TRUE(is_occupied(100, as_wall));
  CHECK_FALSE(is_occupied(0, as_wall));
}

TEST(Binarize, UnknownPolicyDecidesWhatTheWavefrontCrosses) {
  // A room whose only door is an unknown strip: free policy walks through it, occupied stops.
  drawn_grid g(40, 20);
  g.box(0, 0, 39, 19);
  g.rect(20, 1, 20, 18, kWall);
  g.rect(20, 8, 20, 10, kUnknown);
  for (unknown_policy policy : {unknown_policy::free, unknown_policy::occupied}) {
    owned_workspace<int16_t> w(g.width, g.height);
    skeleton_params p = params_at(5, 10, 100, 4);
    p.binarize = occupancy_grid_binarization(policy);
    STATUS_EQUAL(status::ok, wavefront(g.view(), p, w.ws));
    const bool crossed = (w.ws.flags_at(30, 10) & flag::reached) != 0;
    CHECK_EQUAL(policy == unknown_policy::free, crossed);
  }
}
