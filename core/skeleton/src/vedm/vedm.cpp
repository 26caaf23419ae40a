// Step 4's entry: the checks, then the variant the workspace's level selects (docs/design.md,
// "How the core is organised"). The algorithm is vedm_passes.h and vedm_plain.cpp.
#include "topogrid/detail/variant_levels.h"
#include "topogrid/detail/variants.h"
#include "topogrid/detail/workspace_access.h"
#include "topogrid/steps.h"
#include "vedm/vedm_passes.h"

namespace topogrid {
namespace {

template <typename T>
using vedm_variant = detail::variant<void (*)(workspace<T>&)>;

// Best first; the specification last.
const vedm_variant<int16_t> vedm_int16[] = {
#if TOPOGRID_VARIANT_AVX2
    {simd_level::avx2, detail::vedm_avx2},
#endif
#if TOPOGRID_VARIANT_SSE2
    {simd_level::sse2, detail::vedm_sse2},
#endif
#if TOPOGRID_VARIANT_ARM_DSP
    {simd_level::arm_dsp, detail::vedm_arm_dsp},
#endif
#if TOPOGRID_VARIANT_PORTABLE && !TOPOGRID_VARIANT_ARM_DSP
    // (a target with the DSP variant runs it always: the portable one would only take flash)
    {simd_level::portable, detail::vedm_portable<int16_t>},
#endif
    {simd_level::plain, detail::vedm_plain<int16_t>},
};

const vedm_variant<int8_t> vedm_int8[] = {
#if TOPOGRID_VARIANT_PORTABLE
    {simd_level::portable, detail::vedm_portable<int8_t>},
#endif
    {simd_level::plain, detail::vedm_plain<int8_t>},
};

const vedm_variant<int16_t>& variant_for(const workspace<int16_t>& ws) {
  return detail::variant_for(vedm_int16, ws.state().simd);
}
const vedm_variant<int8_t>& variant_for(const workspace<int8_t>& ws) {
  return detail::variant_for(vedm_int8, ws.state().simd);
}

}  // namespace

template <typename T>
status vector_distance_map(workspace<T>& ws) {
  const status bound = ws.check();
  if (bound != status::ok) return bound;
  if (ws.stage() < 3) return status::not_ready;
  const vedm_variant<T>& v = variant_for(ws);
  v.run(ws);
  workspace_state& state = detail::state_of(ws);
  state.ran[1] = v.level;
  state.stage = 4;
  return status::ok;
}

template status vector_distance_map<int16_t>(workspace<int16_t>&);
template status vector_distance_map<int8_t>(workspace<int8_t>&);

template <typename T>
uint32_t detail::vedm_levels() {
  return sizeof(T) == 2 ? detail::levels_of(vedm_int16) : detail::levels_of(vedm_int8);
}

template uint32_t detail::vedm_levels<int16_t>();
template uint32_t detail::vedm_levels<int8_t>();

}  // namespace topogrid
