// Step 4, Cortex-M4/M7 DSP variant (int16 mode): the portable row sweeps (vedm_rows.h) with the
// other row's candidates taken as packed words. A cell's (dx, dy) is one 32-bit word, a candidate
// one SADD16 and its squared norm one SMUAD: the same candidates, order and strict compare, so
// the same vectors.
#include "simd/arm_simd.h"
#include "vedm/vedm_rows.h"

namespace topogrid {
namespace detail {
namespace {

template <int32_t ox, int32_t oy>
TOPOGRID_ALWAYS_INLINE void take_packed(uint32_t& best, uint32_t& best_n2, const cell<int16_t>& n) {
  uint32_t w;
  __builtin_memcpy(&w, &n, sizeof w);  // dx in the low half, dy in the high half (a builtin: -ffreestanding)
  constexpr uint32_t offset = (static_cast<uint32_t>(oy) << 16) | (static_cast<uint32_t>(ox) & 0xFFFFu);
  const uint32_t v =
      static_cast<uint32_t>(__sadd16(static_cast<int16x2_t>(w), static_cast<int16x2_t>(offset)));
  const uint32_t n2 = static_cast<uint32_t>(__smuad(static_cast<int16x2_t>(v), static_cast<int16x2_t>(v)));
  const bool better = (w & 0xFFFFu) != 0x8000u && n2 < best_n2;  // no vector: dx == none
  best = better ? v : best;
  best_n2 = better ? n2 : best_n2;
}

struct packed_other_row {
  static constexpr bool packed = true;
  template <int32_t oy, typename T>
  static TOPOGRID_ALWAYS_INLINE best_vector best(const cell<T>* o, bool left, bool right) {
    uint32_t best = 0x80008000u, best_n2 = UINT32_MAX;
    if (left) take_packed<-1, oy>(best, best_n2, o[-1]);
    take_packed<0, oy>(best, best_n2, o[0]);
    if (right) take_packed<1, oy>(best, best_n2, o[1]);
    best_vector u;
    u.x = static_cast<int16_t>(best & 0xFFFFu);
    u.y = static_cast<int16_t>(best >> 16);
    u.n2 = best_n2;
    return u;
  }
};

}  // namespace

void vedm_arm_dsp(workspace<int16_t>& ws) {
  vedm_passes<vedm_rows::rows<int16_t, packed_other_row>>(ws);
}

}  // namespace detail
}  // namespace topogrid
