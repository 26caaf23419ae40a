#ifndef TOPOGRID_VEDM_PASSES_H
#define TOPOGRID_VEDM_PASSES_H
// Step 4's order of work, which every variant follows (the specification, vedm_plain.cpp, and
// the faster row sweeps of the other vedm_*.cpp): Danielsson's 8-neighbour vector Euclidean
// distance map (8SSEDT) as raster passes over the zone box.
//
//   forward,  rows top to bottom:  left to right from W, NW, N, NE; then right to left from E
//   backward, rows bottom to top:  right to left from E, SW, S, SE; then left to right from W
//
// Only reached pixels are updated; seeds are fixed at (0, 0); candidates come only from pixels
// that already hold a vector, so nothing propagates through pixels the wavefront did not reach.
// Each pixel takes the first shortest of its candidates in this order: its own vector, the
// pixel the sweep just finished, then the other row's three at offsets -1, 0, +1; with strict-less
// replacement that fixes the result (the HLS kernel in hls/ follows the same order).
//
// One forward and one backward pass follow every path that goes down and then up; a zone that
// is concave where its boundary holds no seed (the range circle, the grid border) can need a
// path that goes up and then down again. So the pair of passes is repeated while it leaves a
// reached pixel without a vector and gave at least one pixel its first vector: with a seed in
// the zone every reached pixel then has a vector (each repeat makes progress; a zone without
// seeds stops after the first pair).
#include "topogrid/workspace.h"

namespace topogrid {
namespace detail {

// Rows provides the two sweeps of a row (last + 1 pixels from `row`), in direction dir (+1 left
// to right, -1 right to left):
//   sweep<fresh, has_other, dir, oy>(row, last, other): candidates the own vector, the pixel
//     just finished, and with has_other the row `other` (offset oy: -1 above, +1 below). `fresh`:
//     the first sweep of all, where reached pixels' dx, dy still hold step 3's span stack.
//   chain_sweep<count, dir>(row, last): the own vector and the pixel just finished; with count,
//     returns how many reached pixels of the row still have no vector after it.
template <typename Rows, typename T>
void vedm_passes(workspace<T>& ws) {
  const zone_box& box = ws.box();
  const int32_t last = box.width() - 1;
  const int32_t width = ws.width();
  // Bounded: every repeat gives at least one of the reached pixels its first vector.
  for (uint32_t missing_before = ws.reached(), pair = 0;; ++pair) {
    for (int32_t y = box.y0; y <= box.y1; ++y) {
      cell<T>* row = &ws.at(box.x0, y);
      if (pair == 0) {
        if (y > box.y0) {
          Rows::template sweep<true, true, +1, -1>(row, last, row - width);
        } else {
          Rows::template sweep<true, false, +1, -1>(row, last, row);
        }
      } else if (y > box.y0) {
        Rows::template sweep<false, true, +1, -1>(row, last, row - width);
      } else {
        Rows::template sweep<false, false, +1, -1>(row, last, row);
      }
      Rows::template chain_sweep<false, -1>(row, last);
    }
    uint32_t missing = 0;
    for (int32_t y = box.y1; y >= box.y0; --y) {
      cell<T>* row = &ws.at(box.x0, y);
      if (y < box.y1) {
        Rows::template sweep<false, true, -1, 1>(row, last, row + width);
      } else {
        Rows::template sweep<false, false, -1, 1>(row, last, row);
      }
      missing += Rows::template chain_sweep<true, +1>(row, last);
    }
    if (missing == 0 || missing == missing_before) break;
    missing_before = missing;
  }
}

// The variants (one file each; vedm.cpp's tables say which a build holds).
template <typename T>
void vedm_plain(workspace<T>& ws);
template <typename T>
void vedm_portable(workspace<T>& ws);
void vedm_arm_dsp(workspace<int16_t>& ws);
void vedm_sse2(workspace<int16_t>& ws);
void vedm_avx2(workspace<int16_t>& ws);

}  // namespace detail
}  // namespace topogrid

#endif
