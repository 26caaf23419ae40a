// Step 5 on Cortex-M4/M7 DSP instructions: interior_row (edge_rows.h) with a cell's (dx, dy)
// read as one word, a jump one SSUB16 (int8: SSUB8) and its squared norm one SMUAD.
// The lanes cannot wrap: V(n) - V(c) is the difference of two seeds in the box, minus the
// offset, so within +-32767 (int8: -128 .. 126, the box being at most 128 wide). Same norms,
// so the same edges as the specification.
#include "edge/edge_rows.h"
#include "simd/arm_simd.h"

namespace topogrid {
namespace edge {
namespace {

// How interior_row reads the cells here: a cell's (dx, dy) as one word, the low half dx, the
// next 16 (int16) or 8 (int8) bits dy.
template <typename T>
struct arm_dsp_lanes;

template <>
struct arm_dsp_lanes<int16_t> {
  using word = uint32_t;
  static TOPOGRID_ALWAYS_INLINE word load(const cell<int16_t>& c) {
    uint32_t w;
    __builtin_memcpy(&w, &c, sizeof w);  // a builtin: -ffreestanding
    return w;
  }
  // |V(n) - V(c)|^2 from the two words, without the check for none.
  static TOPOGRID_ALWAYS_INLINE uint32_t jump2(word n, word c) {
    const int16x2_t j = __ssub16(static_cast<int16x2_t>(n), static_cast<int16x2_t>(c));
    return static_cast<uint32_t>(__smuad(j, j));
  }
  static TOPOGRID_ALWAYS_INLINE bool has_vector(word w) {
    return (w & 0xFFFFu) != (static_cast<uint32_t>(coord_traits<int16_t>::none) & 0xFFFFu);
  }
};

template <>
struct arm_dsp_lanes<int8_t> {
  using word = uint32_t;
  static TOPOGRID_ALWAYS_INLINE word load(const cell<int8_t>& c) {
    uint16_t h;
    __builtin_memcpy(&h, &c, sizeof h);
    return h;
  }
  static TOPOGRID_ALWAYS_INLINE uint32_t jump2(word n, word c) {
    // The byte differences in bytes 0 and 1; copied to bytes 0 and 2, they widen to two halves.
    const uint32_t j = static_cast<uint32_t>(__ssub8(static_cast<int8x4_t>(n), static_cast<int8x4_t>(c)));
    const int16x2_t h = __sxtb16(static_cast<int8x4_t>(j | (j << 8)));
    return static_cast<uint32_t>(__smuad(h, h));
  }
  static TOPOGRID_ALWAYS_INLINE bool has_vector(word w) {
    return (w & 0xFFu) != (static_cast<uint32_t>(coord_traits<int8_t>::none) & 0xFFu);
  }
};

// Out of line, as portable_row (edge_portable.cpp): the row loop then has the registers to
// itself.
template <typename T>
TOPOGRID_NOINLINE uint32_t packed_interior_row(const workspace<T>& ws, int32_t y, cell<T>* row,
                                               const cell<T>* below, int32_t last, const edge_limits& lim) {
  return interior_row<arm_dsp_lanes<T>>(ws, y, row, below, 0, last, lim);
}

}  // namespace

template <typename T>
uint32_t rows_arm_dsp(workspace<T>& ws, const edge_limits& lim) {
  return rows_with(ws, lim, packed_interior_row<T>);
}

template uint32_t rows_arm_dsp<int16_t>(workspace<int16_t>&, const edge_limits&);
template uint32_t rows_arm_dsp<int8_t>(workspace<int8_t>&, const edge_limits&);

}  // namespace edge
}  // namespace topogrid
