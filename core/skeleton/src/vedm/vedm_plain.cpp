// Step 4's specification: each pixel relaxed by its candidates one at a time, in the order of
// vedm_passes.h. Every target without a faster variant runs it, and every variant is held to
// it bit for bit (tests/variants).
#include "topogrid/vedm_kernel.h"
#include "vedm/vedm_passes.h"

namespace topogrid {
namespace detail {
namespace {

// A neighbour n at offset (ox, oy) from the pixel offers V(n) + (ox, oy), the vector from the
// pixel to n's seed, when n holds a vector.
template <typename T>
void consider(best_vector& best, const cell<T>& n, int32_t ox, int32_t oy) {
  if (n.dx != coord_traits<T>::none) relax(best, n.dx, n.dy, ox, oy);
}

template <typename T>
struct plain_rows {
  template <bool fresh, bool has_other, int32_t dir, int32_t oy>
  static void sweep(cell<T>* row, int32_t last, const cell<T>* other) {
    for (int32_t k = 0, i = dir > 0 ? 0 : last; k <= last; ++k, i += dir) {
      cell<T>& c = row[i];
      if ((c.flags & flag::reached) == 0) continue;  // seeds and pixels not reached are fixed
      best_vector best = {coord_traits<T>::none, coord_traits<T>::none, UINT32_MAX};
      if (!fresh) consider(best, c, 0, 0);
      if (k > 0) consider(best, row[i - dir], -dir, 0);  // the pixel this sweep just finished
      if (has_other) {
        for (int32_t ox = -1; ox <= 1; ++ox) {
          if (i + ox >= 0 && i + ox <= last) consider(best, other[i + ox], ox, oy);
        }
      }
      // Every candidate is the vector to a seed in the box: it fits T (coord_traits::max_box).
      c.dx = static_cast<T>(best.x);
      c.dy = static_cast<T>(best.y);
    }
  }

  template <bool count, int32_t dir>
  static uint32_t chain_sweep(cell<T>* row, int32_t last) {
    sweep<false, false, dir, 0>(row, last, row);
    uint32_t missing = 0;
    if (count) {
      for (int32_t i = 0; i <= last; ++i) {
        missing += (row[i].flags & flag::reached) != 0 && row[i].dx == coord_traits<T>::none;
      }
    }
    return missing;
  }
};

}  // namespace

template <typename T>
void vedm_plain(workspace<T>& ws) {
  vedm_passes<plain_rows<T>>(ws);
}

template void vedm_plain<int16_t>(workspace<int16_t>&);
template void vedm_plain<int8_t>(workspace<int8_t>&);

}  // namespace detail
}  // namespace topogrid
