// Step 3 (wavefront) and step 3' (every occupied pixel a seed): the entry. It checks the
// parameters, sets the box and the origin, resolves the variant level for steps 3-10, and runs
// the variant of step 3 the level selects (span_fill.h; the specification is wavefront_plain.cpp).
#include "topogrid/detail/variant_levels.h"
#include "topogrid/detail/variants.h"
#include "topogrid/steps.h"
#include "wavefront/span_fill.h"

namespace topogrid {
namespace {

using step3::max32;
using step3::min32;

// The variants of step 3 this build holds, best first, ending with the specification.
template <typename T, typename V>
constexpr detail::variant<step3::variant_fns<T, V>> step3_variants[] = {
#if TOPOGRID_VARIANT_SSE2
    {simd_level::sse2, {step3::clear_box_sse2<T>, step3::fill_sse2<T, V>, step3::mark_all_occupied<T, V>}},
#endif
    {simd_level::plain, {step3::clear_box<T>, step3::fill<T, V>, step3::mark_all_occupied<T, V>}},
};

template <typename T, typename V>
const detail::variant<step3::variant_fns<T, V>>& step3_variant(simd_level level) {
  return detail::variant_for(step3_variants<T, V>, level);
}

}  // namespace

template <typename T>
status check_params(int32_t width, int32_t height, const skeleton_params& p) {
  if (width < 1 || height < 1 || width > max_side || height > max_side) return status::bad_size;
  if (p.origin_x < 0 || p.origin_y < 0 || p.origin_x >= width || p.origin_y >= height)
    return status::origin_outside;
  if (p.range_px < 1 || p.range_px > max_side) return status::bad_range;
  if (p.robot_radius_half_px < 2 || p.robot_radius_half_px > max_half_px) return status::bad_robot_radius;
  if (p.egvg_distance_half_px > max_half_px) return status::bad_range;
  if (simd_resolve(p.simd) == simd_level::automatic) return status::bad_argument;
  const int32_t reach = p.range_px + 1;  // seeds lie one pixel beyond the range
  const int32_t bw = min32(width - 1, p.origin_x + reach) - max32(0, p.origin_x - reach) + 1;
  const int32_t bh = min32(height - 1, p.origin_y + reach) - max32(0, p.origin_y - reach) + 1;
  if (bw > coord_traits<T>::max_box || bh > coord_traits<T>::max_box) return status::zone_too_large;
  return status::ok;
}

template <typename T, typename V>
status wavefront(const grid_view<V>& grid, const skeleton_params& p, workspace<T>& ws) {
  workspace_state& state = detail::state_of(ws);
  state.stage = 0;
  state.reached = state.seeds = state.edges = 0;
  state.box = zone_box{0, 0, -1, -1};  // step 3 sets the box: an old one is no reason to refuse
  const status bound = ws.check();
  if (bound != status::ok) return bound;
  if (grid.cells == nullptr || !grid.stride_fits()) return status::bad_argument;
  if (grid.width != ws.width() || grid.height != ws.height()) return status::bad_size;
  const status s = check_params<T>(ws.width(), ws.height(), p);
  if (s != status::ok) return s;
  const int32_t reach = p.range_px + 1;
  state.box.x0 = max32(0, p.origin_x - reach);
  state.box.y0 = max32(0, p.origin_y - reach);
  state.box.x1 = min32(ws.width() - 1, p.origin_x + reach);
  state.box.y1 = min32(ws.height() - 1, p.origin_y + reach);
  state.origin_x = p.origin_x;
  state.origin_y = p.origin_y;
  state.simd = simd_resolve(p.simd);
  const detail::variant<step3::variant_fns<T, V>>& variant = step3_variant<T, V>(state.simd);
  state.ran[0] = variant.level;
  variant.run.clear_box(ws);
  if (p.all_occupied) {
    variant.run.mark_all_occupied(grid, p, ws);
  } else {
    if (is_occupied(grid.at(p.origin_x, p.origin_y), p.binarize)) return status::origin_occupied;
    variant.run.fill(grid, p, ws);
  }
  state.stage = 3;
  return status::ok;
}

template status wavefront<int16_t, int8_t>(const grid_view<int8_t>&, const skeleton_params&,
                                           workspace<int16_t>&);
template status wavefront<int16_t, int16_t>(const grid_view<int16_t>&, const skeleton_params&,
                                            workspace<int16_t>&);
template status wavefront<int8_t, int8_t>(const grid_view<int8_t>&, const skeleton_params&,
                                          workspace<int8_t>&);
template status wavefront<int8_t, int16_t>(const grid_view<int16_t>&, const skeleton_params&,
                                           workspace<int8_t>&);
template status check_params<int16_t>(int32_t, int32_t, const skeleton_params&);
template status check_params<int8_t>(int32_t, int32_t, const skeleton_params&);

template <typename T, typename V>
uint32_t detail::wavefront_levels() {
  return detail::levels_of(step3_variants<T, V>);
}

template uint32_t detail::wavefront_levels<int16_t, int8_t>();
template uint32_t detail::wavefront_levels<int16_t, int16_t>();
template uint32_t detail::wavefront_levels<int8_t, int8_t>();
template uint32_t detail::wavefront_levels<int8_t, int16_t>();

}  // namespace topogrid
