// Step 3's specification: what every target without a faster variant runs, and what every
// variant is held to (tests/variants/test_wavefront_variants.cpp). The span fill itself is
// span_fill.h, here with the plain lanes: one cell at a time, no prefetch, one copy of the code.
#include "wavefront/span_fill.h"

namespace topogrid {
namespace step3 {

// Every cell of the box to (none, none, 0): no flag, and no vector for step 4 to find.
template <typename T>
void clear_box(workspace<T>& ws) {
  clear_rows<T, plain_cells<T>>(ws);
}

// Step 3: the span fill from the origin (free, checked by the entry) over the cleared box.
template <typename T, typename V>
void fill(const grid_view<V>& grid, const skeleton_params& p, workspace<T>& ws) {
  span_fill<T, V, plain_lanes<T, V>, true>(grid, p, ws).run();
}

// Step 3': row by row, over each row's columns inside the range disk, every free pixel reached
// and every occupied one a seed.
template <typename T, typename V>
void mark_all_occupied(const grid_view<V>& grid, const skeleton_params& p, workspace<T>& ws) {
  const free_test free_cell(p.binarize);
  range_disk disk(p, ws.box());
  const int32_t stride = grid.stride ? grid.stride : grid.width;
  uint32_t reached = 0, seeds = 0;
  for (int32_t y = ws.box().y0; y <= ws.box().y1; ++y) {
    int32_t lo = 0, hi = 0;
    disk.columns(y, lo, hi);
    const V* cells = grid.cells + y * stride;
    cell<T>* row = &ws.at(0, y);
    for (int32_t x = lo; x <= hi; ++x) {
      if (free_cell(cells[x])) {
        row[x].flags = flag::reached;
        ++reached;
      } else {
        row[x].flags = flag::seed;  // the box was cleared: no other bit is set
        row[x].dx = 0;
        row[x].dy = 0;
        ++seeds;
      }
    }
  }
  detail::state_of(ws).reached = reached;
  detail::state_of(ws).seeds = seeds;
}

template void clear_box<int16_t>(workspace<int16_t>&);
template void clear_box<int8_t>(workspace<int8_t>&);
#define TOPOGRID_STEP3_PLAIN(T, V)                                                      \
  template void fill<T, V>(const grid_view<V>&, const skeleton_params&, workspace<T>&); \
  template void mark_all_occupied<T, V>(const grid_view<V>&, const skeleton_params&, workspace<T>&);
TOPOGRID_STEP3_PLAIN(int16_t, int8_t)
TOPOGRID_STEP3_PLAIN(int16_t, int16_t)
TOPOGRID_STEP3_PLAIN(int8_t, int8_t)
TOPOGRID_STEP3_PLAIN(int8_t, int16_t)
#undef TOPOGRID_STEP3_PLAIN

}  // namespace step3
}  // namespace topogrid
