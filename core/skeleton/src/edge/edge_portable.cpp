// Step 5, the portable variant: the interior of each row by interior_row on portable_lanes
// (edge_rows.h), the rest by the specification.
#include "edge/edge_rows.h"

namespace topogrid {
namespace edge {
namespace {

// Out of line: the row loop then has the registers to itself.
template <typename T>
TOPOGRID_NOINLINE uint32_t portable_row(const workspace<T>& ws, int32_t y, cell<T>* row, const cell<T>* below,
                                        int32_t last, const edge_limits& lim) {
  return interior_row<portable_lanes<T>>(ws, y, row, below, 0, last, lim);
}

}  // namespace

template <typename T>
uint32_t rows_portable(workspace<T>& ws, const edge_limits& lim) {
  return rows_with(ws, lim, portable_row<T>);
}

template uint32_t rows_portable<int16_t>(workspace<int16_t>&, const edge_limits&);
template uint32_t rows_portable<int8_t>(workspace<int8_t>&, const edge_limits&);

}  // namespace edge
}  // namespace topogrid
