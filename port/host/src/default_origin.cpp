// The default wavefront origin (default_origin.h): a search in growing boxes around the centre.
#include "topogrid_host/default_origin.h"

#include <stddef.h>
#include <stdint.h>

#include <vector>

namespace topogrid_host {
namespace {

// The free pixel nearest the centre among those that pass a test, searched in growing boxes
// around the centre instead of over the whole grid: a box's best pixel is the grid's best when
// every pixel outside the box is strictly farther (then no tie outside can come first in raster
// order either). Distances are in doubled coordinates, so the centre of an even side is exact.
// `passes(x, y, box)` answers for pixels of the box it was prepared for.
struct origin_search {
  const int8_t* cells;
  int32_t width, height;
  const topogrid::binarize_params& b;

  bool blocked(int32_t x, int32_t y) const {
    const int8_t v = cells[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
    return topogrid::is_occupied(v, b) || (b.has_unknown && v == b.unknown_value);
  }

  // k < 0: any pixel the policy counts free; k >= 0: the (2k+1) x (2k+1) square is all known-free.
  bool find(int32_t k, int32_t& ox, int32_t& oy) const {
    for (int64_t reach = 2 * int64_t(k > 0 ? k : 0) + 16;; reach *= 2) {
      const int32_t x0 = clamp((width - 1) / 2 - reach, width), x1 = clamp(width / 2 + reach, width);
      const int32_t y0 = clamp((height - 1) / 2 - reach, height), y1 = clamp(height / 2 + reach, height);
      int64_t best = 0;
      const bool found = best_in_box(k, x0, y0, x1, y1, best, ox, oy);
      // The nearest pixel outside the box, side by side (a side at the grid's border has none).
      int64_t outside = INT64_MAX;
      auto side = [&](bool present, int64_t doubled) {
        if (present && doubled * doubled < outside) outside = doubled * doubled;
      };
      side(x0 > 0, (width - 1) - 2 * int64_t(x0 - 1));
      side(x1 < width - 1, 2 * int64_t(x1 + 1) - (width - 1));
      side(y0 > 0, (height - 1) - 2 * int64_t(y0 - 1));
      side(y1 < height - 1, 2 * int64_t(y1 + 1) - (height - 1));
      if (outside == INT64_MAX) return found;  // the box is the whole grid
      if (found && best < outside) return true;
    }
  }

  static int32_t clamp(int64_t v, int32_t side) {
    return static_cast<int32_t>(v < 0 ? 0 : v > side - 1 ? side - 1 : v);
  }

  bool best_in_box(int32_t k, int32_t x0, int32_t y0, int32_t x1, int32_t y1, int64_t& best, int32_t& ox,
                   int32_t& oy) const {
    // A summed-area table of blocked() over the box and the k pixels around it tells in O(1)
    // whether a square is all known-free. Its rows are made as the scan reaches them and only
    // the 2k + 2 a square reads are kept (a ring), so the table stays small and in the cache
    // instead of a fresh buffer of the box's size (megabytes of page faults on a large map).
    const int32_t r = k > 0 ? k : 0;
    const int32_t wx0 = clamp(int64_t(x0) - r, width), wx1 = clamp(int64_t(x1) + r, width);
    const int32_t wy0 = clamp(int64_t(y0) - r, height), wy1 = clamp(int64_t(y1) + r, height);
    const size_t w1 = static_cast<size_t>(wx1 - wx0) + 2;
    const size_t rows = static_cast<size_t>(wy1 - wy0) + 2;  // table rows 0 (zeros) .. wy1 - wy0 + 1
    const size_t ring = k >= 0 ? (2 * size_t(r) + 2 < rows ? 2 * size_t(r) + 2 : rows) : 0;
    std::vector<uint32_t> sat(ring * w1, 0);
    size_t made = 1;  // table rows below `made` are in the ring (row 0: the zeros assign left)
    auto table_row = [&](size_t j) { return &sat[(j % ring) * w1]; };
    auto make_rows_to = [&](size_t last) {
      for (; made <= last; ++made) {
        uint32_t* const out = table_row(made);
        const uint32_t* const above = table_row(made - 1);
        const int32_t y = wy0 + static_cast<int32_t>(made) - 1;
        uint32_t run = 0;
        out[0] = 0;
        for (int32_t x = wx0; x <= wx1; ++x) {
          const size_t i = static_cast<size_t>(x - wx0);
          run += blocked(x, y) ? 1u : 0u;
          out[i + 1] = above[i + 1] + run;
        }
      }
    };
    const uint32_t* b0_row = nullptr;
    const uint32_t* b1_row = nullptr;
    auto square_is_free = [&](int32_t x, int32_t y) {
      if (x - k < 0 || y - k < 0 || x + k >= width || y + k >= height) return false;
      const size_t a0 = static_cast<size_t>(x - k - wx0), a1 = static_cast<size_t>(x + k + 1 - wx0);
      return b1_row[a1] - b0_row[a1] - b1_row[a0] + b0_row[a0] == 0;
    };
    bool found = false;
    for (int32_t y = y0; y <= y1; ++y) {
      if (k >= 0) {
        if (y - k < 0 || y + k >= height) continue;  // no square of this row fits in the grid
        const size_t b0 = static_cast<size_t>(y - k - wy0), b1 = static_cast<size_t>(y + k + 1 - wy0);
        make_rows_to(b1);
        b0_row = table_row(b0);
        b1_row = table_row(b1);
      }
      for (int32_t x = x0; x <= x1; ++x) {
        const bool ok =
            k >= 0
                ? square_is_free(x, y)
                : !topogrid::is_occupied(
                      cells[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)], b);
        if (!ok) continue;
        const int64_t dx = 2 * int64_t(x) - (width - 1), dy = 2 * int64_t(y) - (height - 1);
        const int64_t d = dx * dx + dy * dy;
        if (!found || d < best) {
          found = true;
          best = d;
          ox = x;
          oy = y;
        }
      }
    }
    return found;
  }
};

}  // namespace

bool default_origin(const int8_t* cells, int32_t width, int32_t height, const topogrid::binarize_params& b,
                    int32_t half_side, int32_t& ox, int32_t& oy) {
  // The robot's square first, then a single known-free pixel, then any pixel counted free.
  const origin_search search{cells, width, height, b};
  return search.find(half_side, ox, oy) || search.find(0, ox, oy) || search.find(-1, ox, oy);
}

}  // namespace topogrid_host
