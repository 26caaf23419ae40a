// Step 5: which reached pixels lie on an edge a robot of size D can traverse. The entry: checks
// the arguments, picks the variant (edge_variants.h) for the level step 3 resolved, runs it.
#include "edge/edge_variants.h"
#include "topogrid/detail/variant_levels.h"
#include "topogrid/detail/variants.h"
#include "topogrid/detail/workspace_access.h"
#include "topogrid/steps.h"

namespace topogrid {
namespace {

// The variants this build holds, best first, ending with the specification (cmake/
// topogrid_variants.cmake decides which files are built). SSE2 and AVX2 exist for int16 only.
const detail::variant<edge::rows_fn<int16_t>> rows_int16[] = {
#if TOPOGRID_VARIANT_AVX2
    {simd_level::avx2, edge::rows_avx2},
#endif
#if TOPOGRID_VARIANT_SSE2
    {simd_level::sse2, edge::rows_sse2},
#endif
#if TOPOGRID_VARIANT_ARM_DSP
    {simd_level::arm_dsp, edge::rows_arm_dsp<int16_t>},
#endif
#if TOPOGRID_VARIANT_PORTABLE && !TOPOGRID_VARIANT_ARM_DSP
    // (a target with the DSP variant runs it always, in both modes: the portable one would only
    // take flash)
    {simd_level::portable, edge::rows_portable<int16_t>},
#endif
    {simd_level::plain, edge::rows_plain<int16_t>}};

const detail::variant<edge::rows_fn<int8_t>> rows_int8[] = {
#if TOPOGRID_VARIANT_ARM_DSP
    {simd_level::arm_dsp, edge::rows_arm_dsp<int8_t>},
#endif
#if TOPOGRID_VARIANT_PORTABLE && !TOPOGRID_VARIANT_ARM_DSP
    {simd_level::portable, edge::rows_portable<int8_t>},
#endif
    {simd_level::plain, edge::rows_plain<int8_t>}};

const detail::variant<edge::rows_fn<int16_t>>& variant_of(const workspace<int16_t>& ws) {
  return detail::variant_for(rows_int16, ws.state().simd);
}
const detail::variant<edge::rows_fn<int8_t>>& variant_of(const workspace<int8_t>& ws) {
  return detail::variant_for(rows_int8, ws.state().simd);
}

}  // namespace

template <typename T>
status edge_test(workspace<T>& ws, const skeleton_params& p) {
  const status bound = ws.check();
  if (bound != status::ok) return bound;
  if (ws.stage() < 4) return status::not_ready;
  if (p.robot_radius_half_px < 2 || p.robot_radius_half_px > max_half_px) return status::bad_robot_radius;
  if (p.egvg_distance_half_px > max_half_px) return status::bad_range;
  const edge_limits lim = edge_limits_for(p.robot_radius_half_px, p.egvg_distance_half_px);
  // A state step 3 did not leave (drawn by hand) holds simd_level::automatic: the specification.
  const auto& variant = variant_of(ws);
  workspace_state& state = detail::state_of(ws);
  state.robot_radius_half_px = p.robot_radius_half_px;  // for build_graph's dead-end rule
  state.edges = variant.run(ws, lim);
  state.ran[2] = variant.level;
  state.stage = 5;
  return status::ok;
}

template status edge_test<int16_t>(workspace<int16_t>&, const skeleton_params&);
template status edge_test<int8_t>(workspace<int8_t>&, const skeleton_params&);

template <typename T>
uint32_t detail::edge_levels() {
  return sizeof(T) == 2 ? detail::levels_of(rows_int16) : detail::levels_of(rows_int8);
}

template uint32_t detail::edge_levels<int16_t>();
template uint32_t detail::edge_levels<int8_t>();

}  // namespace topogrid
