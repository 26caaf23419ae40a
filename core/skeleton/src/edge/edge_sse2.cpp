// Step 5 on x86-64's baseline, SSE2, int16 mode: the interior of each row four pixels at a time
// (sse2_interior_row, edge_sse2_rows.h), the rest by the specification.
#include "edge/edge_sse2_rows.h"

namespace topogrid {
namespace edge {

uint32_t rows_sse2(workspace<int16_t>& ws, const edge_limits& lim) {
  return rows_with(
      ws, lim,
      [](const workspace<int16_t>& w, int32_t y, cell<int16_t>* row, const cell<int16_t>* below, int32_t last,
         const edge_limits& l) { return sse2_interior_row(w, y, row, below, 0, last, l); });
}

}  // namespace edge
}  // namespace topogrid
