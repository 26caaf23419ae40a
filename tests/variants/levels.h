#ifndef TOPOGRID_TESTS_LEVELS_H
#define TOPOGRID_TESTS_LEVELS_H
// Test support for the variant suites: the levels this build and CPU run, which variant a step
// runs at a level (docs/design.md, "How the core is organised": a step without a variant at a
// level runs its best one below it), the graph parameters the build accepts, and the suite's size.
//
// Which levels a step has a variant at comes from the core's own dispatch tables
// (topogrid/detail/variant_levels.h), never from a list here: a variant added to a table is
// tested with no test edit.
#include <stdint.h>

#include <vector>

#include "topogrid/detail/variant_levels.h"
#include "topogrid/graph.h"
#include "topogrid/simd.h"

// The largest side of the random grids, in pixels. A host runs them up to 300 px; a board's
// build of the suite passes a smaller side so that its cases fit the board's RAM
// (tests/variants/CMakeLists.txt), and a case's side is then at most this.
#ifndef TOPOGRID_VARIANT_TESTS_MAX_SIDE
#define TOPOGRID_VARIANT_TESTS_MAX_SIDE 300
#endif
// Whether the suite runs the bundled maps (tests/data/maps, read through the host port): on a
// host only (a board has neither the files nor the RAM).
#ifndef TOPOGRID_VARIANT_TESTS_BUNDLED_MAPS
#define TOPOGRID_VARIANT_TESTS_BUNDLED_MAPS 1
#endif

namespace topogrid_test {

// `side` (px), or the suite's largest side when that is smaller: at the default size every
// random case is the one it always was.
inline int32_t side_at_most(int32_t side) {
  return side < TOPOGRID_VARIANT_TESTS_MAX_SIDE ? side : TOPOGRID_VARIANT_TESTS_MAX_SIDE;
}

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

// `p` as the graph module of this build takes it: what a feature the build leaves out asked for
// (TOPOGRID_GRAPH_* OFF, cmake/topogrid_graph_features.cmake, passed here by
// tests/variants/CMakeLists.txt) replaced by what every build holds, which such a build would
// otherwise refuse with unsupported.
inline topogrid::graph_params held_graph_params(topogrid::graph_params p) {
#if defined(TOPOGRID_GRAPH_ROBOT_LEAVES) && !TOPOGRID_GRAPH_ROBOT_LEAVES
  p.leaves = topogrid::leaf_rule::paper;
#endif
#if defined(TOPOGRID_GRAPH_MERGE) && !TOPOGRID_GRAPH_MERGE
  p.merge_degree2 = false;
#endif
#if defined(TOPOGRID_GRAPH_LOOPS) && !TOPOGRID_GRAPH_LOOPS
  p.loop_min_chain = topogrid::graph_no_loops;
#endif
  return p;
}

inline bool holds(uint32_t levels, topogrid::simd_level level) {
  return (levels >> static_cast<uint8_t>(level) & 1u) != 0;
}

// The variant a step runs at `level` (automatic: the level it resolves to), when the step's
// table holds `levels` (bit 1 << level, from variant_levels.h): the best of them at or below it.
inline topogrid::simd_level expected_variant(topogrid::simd_level level, uint32_t levels) {
  const topogrid::simd_level resolved = topogrid::simd_resolve(level);
  topogrid::simd_level best = topogrid::simd_level::plain;
  for (uint8_t l = static_cast<uint8_t>(best) + 1; l <= static_cast<uint8_t>(resolved); ++l) {
    const topogrid::simd_level h = static_cast<topogrid::simd_level>(l);
    if (holds(levels, h) && topogrid::simd_available(h)) best = h;
  }
  return best;
}

}  // namespace topogrid_test

#endif
