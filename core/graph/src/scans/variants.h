#ifndef TOPOGRID_GRAPH_SCANS_VARIANTS_H
#define TOPOGRID_GRAPH_SCANS_VARIANTS_H
// The variants of the graph module's scans, best first, ending with the plain specification
// (scans/plain.h), and the one lookup of the level they run at (build_graph, by the level step 3
// resolved: workspace_state::simd).
//
// A variant finds, along an int16 row, the next block of eight cells of which some carry one of
// `bits`: it returns the block's first column and sets `cells` (bit k: cell k of the block, at
// least the cells that carry a bit), or, once fewer than eight cells are left before x1, returns
// the first column left with `cells` = 0; the plain specification takes the rest of the row.
// The builder's scan calls it once per such block, so the variant runs over the empty cells,
// most of a box, and the visits stay inline in the scan. int8 cells (3 bytes) have none: their
// scans run the plain specification at every level.
#include <stddef.h>
#include <stdint.h>

#include "topogrid/detail/variants.h"
#include "topogrid/workspace.h"

namespace topogrid {
namespace graph_detail {

using block_scan_fn = int32_t (*)(const cell<int16_t>* row, int32_t x, int32_t x1, uint8_t bits, uint32_t& cells);

// In scans/sse2.cpp: eight cells per 16-byte compare (SSE2, the x86-64 baseline).
int32_t sse2_next_block(const cell<int16_t>* row, int32_t x, int32_t x1, uint8_t bits, uint32_t& cells);

// run = nullptr: the plain specification, inline in the scan.
inline constexpr detail::variant<block_scan_fn> scan_variants[] = {
#if TOPOGRID_VARIANT_SSE2
    {simd_level::sse2, sse2_next_block},
#endif
    {simd_level::plain, nullptr},
};

// Whether the build holds a variant besides the plain specification: without one, the scans
// compile to the plain loop alone (no test of the variant, no code for it).
constexpr bool scan_has_variants = sizeof(scan_variants) / sizeof(scan_variants[0]) > 1;

// The variant the scans of a workspace of T run at `level`.
template <typename T>
const detail::variant<block_scan_fn>& scan_variant_for(simd_level level) {
  static constexpr detail::variant<block_scan_fn> plain_only[] = {{simd_level::plain, nullptr}};
  if constexpr (sizeof(T) == 2) {
    return detail::variant_for(scan_variants, level);
  } else {
    (void)level;
    return plain_only[0];
  }
}

}  // namespace graph_detail
}  // namespace topogrid

#endif  // TOPOGRID_GRAPH_SCANS_VARIANTS_H
