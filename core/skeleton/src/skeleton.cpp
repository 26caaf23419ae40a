// Steps 3-5 in one call (topogrid/steps.h). Not in step 5's folder: the stack bound's checker
// (tests/rules/stack_depth.py) takes the functions there that nothing calls for the variants
// of step 5's table.
#include "topogrid/steps.h"

namespace topogrid {

template <typename T, typename V>
status extract_skeleton(const grid_view<V>& grid, const skeleton_params& params, workspace<T>& ws) {
  status s = wavefront(grid, params, ws);
  if (s != status::ok) return s;
  s = vector_distance_map(ws);
  if (s != status::ok) return s;
  return edge_test(ws, params);
}

template status extract_skeleton<int16_t, int8_t>(const grid_view<int8_t>&, const skeleton_params&,
                                                  workspace<int16_t>&);
template status extract_skeleton<int16_t, int16_t>(const grid_view<int16_t>&, const skeleton_params&,
                                                   workspace<int16_t>&);
template status extract_skeleton<int8_t, int8_t>(const grid_view<int8_t>&, const skeleton_params&,
                                                 workspace<int8_t>&);
template status extract_skeleton<int8_t, int16_t>(const grid_view<int16_t>&, const skeleton_params&,
                                                  workspace<int8_t>&);

}  // namespace topogrid
