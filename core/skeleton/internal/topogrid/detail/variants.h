#ifndef TOPOGRID_DETAIL_VARIANTS_H
#define TOPOGRID_DETAIL_VARIANTS_H
// The dispatch of a step: a table of the variants this build holds, best first, ending with the
// plain specification. The level comes resolved from step 3 (workspace_state::simd), so a step
// looks its variant up in a few compares, once per call: no CPU check and no environment here
// (simd_available in dispatch/simd_level.cpp is the only CPU check).
//
// Which variants a build holds is decided by CMake (cmake/topogrid_variants.cmake), which
// defines TOPOGRID_VARIANT_PORTABLE, _ARM_DSP, _SSE2 and _AVX2 to 0 or 1 and compiles each
// variant file with its own flags; a table lists an entry under the same macro.
#include <stddef.h>
#include <stdint.h>

#include "topogrid/simd.h"

namespace topogrid {
namespace detail {

template <typename Fn>
struct variant {
  simd_level level;
  Fn run;
};

// The best variant of the table at or below `level`: the last entry, the specification, when
// none above it qualifies.
template <typename Fn, size_t N>
const variant<Fn>& variant_for(const variant<Fn> (&table)[N], simd_level level) {
  for (size_t i = 0; i + 1 < N; ++i) {
    if (static_cast<uint8_t>(table[i].level) <= static_cast<uint8_t>(level)) return table[i];
  }
  return table[N - 1];
}

// Bit 1 << level of every entry of a table: the levels it has a variant at (variant_levels.h).
template <typename Fn, size_t N>
constexpr uint32_t levels_of(const variant<Fn> (&table)[N]) {
  uint32_t levels = 0;
  for (size_t i = 0; i < N; ++i) levels |= 1u << static_cast<uint8_t>(table[i].level);
  return levels;
}

}  // namespace detail
}  // namespace topogrid

#endif
