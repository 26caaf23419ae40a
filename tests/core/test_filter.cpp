// Step 1: median hot-pixel removal and binomial smoothing.
#include <CppUTest/TestHarness.h>

#include "drawn_grid.h"
#include "status_equal.h"

using namespace topogrid;
using namespace topogrid_test;

TEST_GROUP(Filter){};

TEST(Filter, MedianRemovesAHotPixelAndKeepsAWall) {
  drawn_grid g(20, 20, -50);
  g.at(5, 5) = 100;            // a hot pixel
  g.rect(12, 0, 14, 19, 100);  // a wall three pixels thick
  std::vector<int8_t> out(g.cells.size());
  STATUS_EQUAL(status::ok, median_filter(g.view(), out.data(), 3));
  LONGS_EQUAL(-50, out[5 * 20 + 5]);
  LONGS_EQUAL(100, out[10 * 20 + 13]);
  LONGS_EQUAL(100, out[10 * 20 + 12]);
  LONGS_EQUAL(-50, out[10 * 20 + 11]);
  STATUS_EQUAL(status::bad_argument, median_filter(g.view(), out.data(), 4));
}

TEST(Filter, BinomialSmoothingSpreadsAnImpulseByTheKernelWeights) {
  drawn_grid g(9, 9, 0);
  g.at(4, 4) = 64;
  std::vector<int8_t> out(g.cells.size());
  STATUS_EQUAL(status::ok, binomial_smooth(g.view(), out.data(), 3, log_odds_binarization()));
  LONGS_EQUAL(16, out[4 * 9 + 4]);  // 64 * 4/16
  LONGS_EQUAL(8, out[4 * 9 + 5]);   // 64 * 2/16
  LONGS_EQUAL(4, out[3 * 9 + 3]);   // 64 * 1/16
  LONGS_EQUAL(0, out[2 * 9 + 4]);
}

TEST(Filter, SmoothingLeavesUnknownCellsAlone) {
  drawn_grid g(9, 9, 0);
  g.rect(0, 0, 8, 3, kUnknown);
  g.at(4, 5) = 100;
  std::vector<int8_t> out(g.cells.size());
  STATUS_EQUAL(status::ok, binomial_smooth(g.view(), out.data(), 3, occupancy_grid_binarization()));
  LONGS_EQUAL(kUnknown, out[2 * 9 + 4]);
  // (4,4) sees 6 known cells (weights 2+4+2 + 1+2+1 = 12) of which (4,5), weight 2, is 100.
  LONGS_EQUAL(17, out[4 * 9 + 4]);
}
