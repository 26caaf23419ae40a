#ifndef TOPOGRID_GRAPH_SCANS_PLAIN_H
#define TOPOGRID_GRAPH_SCANS_PLAIN_H
// The plain specification of the graph module's scans: along one row of cells, left to right,
// the cells whose flags may carry one of the bits a pass clears or selects. The builder's scan
// (internal.h) runs it on every row of a box, after the faster variant of the build, when the
// level ran has one (scans/variants.h), has taken the columns it could.
//
// The contract every variant keeps: visit(row[x], x, y) is called in increasing x for every cell
// of [x, x1] that carries one of `bits`, and may be called for cells that carry none (visit tests
// the cell itself, builder::clear_and_select); a cell that carries none may be skipped. Since
// visit tests each cell again, skipping or not skipping such a cell never changes an output.
#include <stdint.h>

#include "topogrid/workspace.h"

namespace topogrid {
namespace graph_detail {

// visit is the scan's own (taken by reference, with the row's y passed along): a closure over the
// row and y made the callers keep them in memory at -Os, and step 9's chain, the deepest of the
// module on Cortex-M4, went past the stack bound of tests/rules.
template <typename T, typename Visit>
inline void plain_scan_row(cell<T>* row, int32_t y, int32_t x, int32_t x1,
                           typename coord_traits<T>::flags_type bits, Visit& visit) {
  // Four cells at a time: most cells of a box carry none of the bits, and one or of their
  // flags is cheaper than four tests.
  for (; x + 3 <= x1; x += 4) {
    if (!((row[x].flags | row[x + 1].flags | row[x + 2].flags | row[x + 3].flags) & bits)) continue;
    for (int32_t k = 0; k < 4; ++k) visit(row[x + k], x + k, y);
  }
  for (; x <= x1; ++x) visit(row[x], x, y);
}

}  // namespace graph_detail
}  // namespace topogrid

#endif  // TOPOGRID_GRAPH_SCANS_PLAIN_H
