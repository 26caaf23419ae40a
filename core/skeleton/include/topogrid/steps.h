#ifndef TOPOGRID_STEPS_H
#define TOPOGRID_STEPS_H
// Steps 1-5 of the paper, one function per step, each returning a status.
//
//   step 1  median_filter, binomial_smooth    optional, on the raw grid, out of place
//   step 2  binarization                      on the fly inside step 3 (grid.h)
//   step 3  wavefront (or step 3' when params.all_occupied)
//   step 4  vector_distance_map               Danielsson's 8-neighbour vEDM, raster passes
//   step 5  edge_test                         M >= 2D, M' >= D, and the Extended GVG rule
//
// extract_skeleton runs steps 3-5. Every function is instantiated for T = int16_t / int8_t
// (the workspace mode) and V = int8_t / int16_t (the input cell type).
#include "topogrid/grid.h"
#include "topogrid/params.h"
#include "topogrid/status.h"
#include "topogrid/workspace.h"

namespace topogrid {

// Step 1: k x k median (k = 3 or 5), borders replicated. `dst` holds width*height values.
template <typename V>
status median_filter(const grid_view<V>& src, V* dst, int32_t k);

// Step 1: k x k binomial smoothing (k = 3: 1 2 1; k = 5: 1 4 6 4 1), rounded to nearest,
// borders replicated. Unknown cells (value `unknown_value`) are left as they are and do not
// contribute to their neighbours, when `b.has_unknown`.
template <typename V>
status binomial_smooth(const grid_view<V>& src, V* dst, int32_t k, const binarize_params& b);

// Step 3 / 3'. Validates every parameter and sets the zone box, then marks the reached free
// pixels and the seeds. The wavefront reaches what a breadth-first search through
// 4-neighbours would (the growing L1 rings of the paper in open space; it never slips
// diagonally between two occupied pixels that touch at a corner), limited to
// dx^2 + dy^2 <= r^2, as a span flood fill in raster order; the occupied 8-neighbours of
// reached pixels become seeds. Its stack of spans lives in the dx, dy words.
template <typename T, typename V>
status wavefront(const grid_view<V>& grid, const skeleton_params& params, workspace<T>& ws);

// Step 4, over the zone box: seeds get (0, 0); reached pixels the vector to their nearest
// seed (every one of them, when the zone holds a seed); pixels not reached keep
// coord_traits<T>::none.
template <typename T>
status vector_distance_map(workspace<T>& ws);

// Step 5: sets flag::edge on the reached pixels that pass the edge test. Can be called again
// with another robot radius or L without recomputing steps 3-4.
template <typename T>
status edge_test(workspace<T>& ws, const skeleton_params& params);

// Steps 3, 4 and 5.
template <typename T, typename V>
status extract_skeleton(const grid_view<V>& grid, const skeleton_params& params, workspace<T>& ws);

// Checks the parameters alone (the first thing step 3 does), e.g. before filling a grid.
template <typename T>
status check_params(int32_t width, int32_t height, const skeleton_params& params);

}  // namespace topogrid

#endif
