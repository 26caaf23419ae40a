// Step 5, the portable variant: the interior of each row by interior_row on portable_lanes
// (edge_rows.h), the rest by the specification.
#include "edge/edge_rows.h"

namespace topogrid {
namespace edge {

template <typename T>
uint32_t rows_portable(workspace<T>& ws, const edge_limits& lim) {
  return rows_with(
      ws, lim,
      [](const workspace<T>& w, int32_t y, cell<T>* row, const cell<T>* below, int32_t last,
         const edge_limits& l) { return interior_row<portable_lanes<T>>(w, y, row, below, 0, last, l); });
}

template uint32_t rows_portable<int16_t>(workspace<int16_t>&, const edge_limits&);
template uint32_t rows_portable<int8_t>(workspace<int8_t>&, const edge_limits&);

}  // namespace edge
}  // namespace topogrid
