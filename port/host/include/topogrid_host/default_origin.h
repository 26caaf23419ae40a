#ifndef TOPOGRID_HOST_DEFAULT_ORIGIN_H
#define TOPOGRID_HOST_DEFAULT_ORIGIN_H
// The wavefront origin the host chooses when the user gives none (docs/design.md, "Defaults by
// input kind"); default_origin.cpp searches for it.
#include <stdint.h>

#include <vector>

#include "topogrid/grid.h"

namespace topogrid_host {

// The default origin: the free pixel nearest the grid centre where the robot fits, i.e. whose
// (2k+1) x (2k+1) square (k = D rounded up) is all known free (0..50), so that a speck of
// free noise in a wall is not chosen; failing that, the known-free pixel nearest the centre;
// failing that, any pixel the unknown policy counts free. Ties: first in raster order.
// False when no pixel is free.
bool default_origin(const int8_t* cells, int32_t width, int32_t height, const topogrid::binarize_params& b,
                    int32_t half_side, int32_t& x, int32_t& y);
inline bool default_origin(const std::vector<int8_t>& cells, int32_t width, int32_t height,
                           const topogrid::binarize_params& b, int32_t half_side, int32_t& x, int32_t& y) {
  return default_origin(cells.data(), width, height, b, half_side, x, y);
}

}  // namespace topogrid_host

#endif
