#ifndef TOPOGRID_TESTS_LEVELS_H
#define TOPOGRID_TESTS_LEVELS_H
// Test support for the variant suites: the levels this build and CPU run, and which variant a
// step runs at a level (docs/design.md, "How the core is organised": a step without a variant
// at a level runs its best one below it).
#include <vector>

#include "topogrid/simd.h"

namespace topogrid_test {

// plain, portable, arm_dsp, sse2, avx2: those simd_available() says this build and CPU run.
inline std::vector<topogrid::simd_level> available_levels() {
  std::vector<topogrid::simd_level> levels;
  for (uint8_t l = static_cast<uint8_t>(topogrid::simd_level::plain); l < topogrid::simd_level_count; ++l) {
    if (topogrid::simd_available(static_cast<topogrid::simd_level>(l))) {
      levels.push_back(static_cast<topogrid::simd_level>(l));
    }
  }
  return levels;
}

// The best of a step's variants (`has`, the levels the step has in this mode) at or below `level`.
inline topogrid::simd_level expected_variant(topogrid::simd_level level,
                                             const std::vector<topogrid::simd_level>& has) {
  topogrid::simd_level best = topogrid::simd_level::plain;
  for (topogrid::simd_level h : has) {
    if (h <= level && h > best && topogrid::simd_available(h)) best = h;
  }
  return best;
}

}  // namespace topogrid_test

#endif
