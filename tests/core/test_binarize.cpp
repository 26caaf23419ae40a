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

// Steps 3 and 3' test cells with a precomputed form of step 2's rule (wavefront.cpp); it must
// give is_occupied's answer for every int8 value, threshold, unknown value and policy. A row
// [free, v, free] from the left: the right end is reached through v exactly when v is free.
TEST(Binarize, WavefrontCrossesExactlyTheCellsIsOccupiedCallsFree) {
  for (const int16_t threshold : {-128, -1, 0, 50, 126}) {
    for (const bool has_unknown : {false, true}) {
      for (const int16_t unknown_value : {-1, 60}) {
        for (const unknown_policy policy : {unknown_policy::free, unknown_policy::occupied}) {
          binarize_params b = log_odds_binarization(threshold);
          b.has_unknown = has_unknown;
          b.unknown_value = unknown_value;
          b.unknown = policy;
          for (int32_t v = -128; v <= 127; ++v) {
            drawn_grid g(3, 1, -128);
            g.at(1, 0) = static_cast<int8_t>(v);
            if (is_occupied(-128, b)) continue;  // no free ends to start from
            for (const bool all_occupied : {false, true}) {
              owned_workspace<int16_t> w(g.width, g.height);
              skeleton_params p = params_at(0, 0, 10, 4);
              p.binarize = b;
              p.all_occupied = all_occupied;
              STATUS_EQUAL(status::ok, wavefront(g.view(), p, w.ws));
              const bool free = !is_occupied(v, b);
              CHECK_EQUAL(free, (w.ws.flags_at(1, 0) & flag::reached) != 0);
              if (!all_occupied) CHECK_EQUAL(free, (w.ws.flags_at(2, 0) & flag::reached) != 0);
            }
          }
        }
      }
    }
  }
}
