#ifndef TOPOGRID_PARAMS_H
#define TOPOGRID_PARAMS_H
// Parameters of steps 2-5. Lengths that may be fractional are in half pixels, so that the
// tests stay in integers (docs/design.md, "Units and coordinates").
#include <stdint.h>

#include "topogrid/grid.h"
#include "topogrid/simd.h"

namespace topogrid {

constexpr uint32_t max_half_px = 65535;  // largest 2D and 2L: squares stay within uint32

struct skeleton_params {
  int32_t origin_x = 0;  // wavefront origin (pixel); must be a free pixel of the grid
  int32_t origin_y = 0;
  int32_t range_px = 0;               // Euclidean range r in pixels (1 .. max_side)
  uint32_t robot_radius_half_px = 0;  // D, the robot radius, in half pixels (2 .. max_half_px)
  uint32_t egvg_distance_half_px =
      0;                      // L, the Extended GVG distance, in half pixels; 0 = plain GVG (L = infinity)
  bool all_occupied = false;  // step 3' instead of the wavefront
  binarize_params binarize;
  // The variant level steps 3-5 and the graph run at (topogrid/simd.h); every level gives the
  // same output. A level this build or CPU lacks is refused (bad_argument).
  simd_level simd = simd_level::automatic;
};

}  // namespace topogrid

#endif
