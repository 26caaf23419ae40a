// The default origin (pipeline.h) searched in growing boxes must choose the very pixel a search
// of the whole grid chooses: checked against a plain whole-grid model on random grids whose
// free pixels are near the centre, far from it, on its row, or missing.
#include <random>

#include "topogrid/grid.h"
#include "topogrid_host/pipeline.h"

// CppUTest last: its leak-checking macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

namespace {

// Every pixel in raster order, nearest to the centre in doubled coordinates, first one on ties.
bool model_origin(const std::vector<int8_t>& cells, int32_t w, int32_t h, const topogrid::binarize_params& b,
                  int32_t k, int32_t& ox, int32_t& oy) {
  auto at = [&](int32_t x, int32_t y) {
    return cells[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)];
  };
  auto known_free = [&](int32_t x, int32_t y) {
    const int8_t v = at(x, y);
    return !topogrid::is_occupied(v, b) && !(b.has_unknown && v == b.unknown_value);
  };
  for (int pass = 0; pass < 3; ++pass) {
    bool found = false;
    int64_t best = 0;
    for (int32_t y = 0; y < h; ++y)
      for (int32_t x = 0; x < w; ++x) {
        bool ok = true;
        if (pass == 2) {
          ok = !topogrid::is_occupied(at(x, y), b);
        } else {
          const int32_t r = pass == 0 ? k : 0;
          ok = x - r >= 0 && y - r >= 0 && x + r < w && y + r < h;
          for (int32_t j = y - r; ok && j <= y + r; ++j)
            for (int32_t i = x - r; ok && i <= x + r; ++i) ok = known_free(i, j);
        }
        if (!ok) continue;
        const int64_t dx = 2 * int64_t(x) - (w - 1), dy = 2 * int64_t(y) - (h - 1);
        if (!found || dx * dx + dy * dy < best) {
          found = true;
          best = dx * dx + dy * dy;
          ox = x;
          oy = y;
        }
      }
    if (found) return true;
  }
  return false;
}

}  // namespace

TEST_GROUP(DefaultOrigin){};

TEST(DefaultOrigin, SameChoiceAsAWholeGridSearch) {
  std::mt19937 rng(12345);
  int found = 0;
  for (int round = 0; round < 400; ++round) {
    const topogrid::binarize_params b = topogrid::occupancy_grid_binarization(
        round % 8 < 4 ? topogrid::unknown_policy::free : topogrid::unknown_policy::occupied);
    const int32_t w = 1 + static_cast<int32_t>(rng() % 120), h = 1 + static_cast<int32_t>(rng() % 120);
    // Mostly small squares (the ring of table rows is then shorter than the box), some wider
    // than half the box (the ring is the whole table).
    const int32_t k = static_cast<int32_t>(round % 10 == 9 ? 20 + rng() % 40 : rng() % 4);
    // Mostly walls, with free pixels of a density that moves the answer near or far.
    const uint32_t free_per_mille = (round % 4 == 0)   ? 0
                                    : (round % 4 == 1) ? 5
                                    : (round % 4 == 2) ? 200
                                                       : 900;
    std::vector<int8_t> cells(static_cast<size_t>(w) * static_cast<size_t>(h));
    for (int8_t& c : cells) {
      const uint32_t r = rng() % 1000;
      c = r < free_per_mille        ? topogrid::occupancy_free
          : r < free_per_mille + 30 ? topogrid::occupancy_unknown
                                    : topogrid::occupancy_occupied;
    }
    int32_t ax = -1, ay = -1, bx = -1, by = -1;
    const bool a = topogrid_host::default_origin(cells, w, h, b, k, ax, ay);
    const bool m = model_origin(cells, w, h, b, k, bx, by);
    LONGS_EQUAL(m, a);
    if (!m) continue;
    ++found;
    LONGS_EQUAL(bx, ax);
    LONGS_EQUAL(by, ay);
  }
  CHECK(found > 200);
}
