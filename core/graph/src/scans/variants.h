#ifndef TOPOGRID_GRAPH_SCANS_VARIANTS_H
#define TOPOGRID_GRAPH_SCANS_VARIANTS_H
// The variants of the graph module's scans, best first, ending with the plain specification
// (scans/plain.h), and the one lookup of the level they run at (build_graph, by the level step 3
// resolved: workspace_state::simd).
//
// A variant looks at a chunk of an int16 row: from column x on, whole blocks of eight cells up to
// x1, at most scan_chunk_cells of them. It returns how many cells it covered, a multiple of eight
// (0 when fewer than eight are left: the plain specification takes the rest of the row), and sets
// bit i % 32 of hits[i / 32] for the cells x + i that carry one of `bits` (at least those; the
// other bits of the words it covered are 0). The builder's scan (internal.h) then visits the set
// bits in order, so the variant runs over the empty cells, most of a box, with one call per chunk,
// and the visits stay inline in the scan. A chunk's bits are found before its cells are visited,
// and that gives the plain specification's result too: no visit gives a later cell of its row a
// bit that would make the pass select or clear it. Steps 6 and 9 set bits on edge pixels only,
// which carry `edge`, one of the bits those passes scan for (step 9's zones also go to other
// cells, which no pass selects); step 7 sets graph_vertex, which its pass neither clears nor needs
// (it selects edge and graph_keep); step 8's collection and the final clear set none.
// int8 cells (3 bytes) have no variant: their scans run the plain specification at every level.
#include <stddef.h>
#include <stdint.h>

#include "topogrid/detail/variants.h"
#include "topogrid/workspace.h"

namespace topogrid {
namespace graph_detail {

// Cells per chunk: a 64-byte array of hit bits in the scan's frame (hosts only: the targets have
// no variant), one call per 512 cells.
constexpr int32_t scan_chunk_cells = 512;
using chunk_scan_fn = int32_t (*)(const cell<int16_t>* row, int32_t x, int32_t x1, uint8_t bits,
                                  uint32_t* hits);

// In scans/scans_sse2.cpp: eight cells per 16-byte compare (SSE2, the x86-64 baseline).
int32_t sse2_chunk_hits(const cell<int16_t>* row, int32_t x, int32_t x1, uint8_t bits, uint32_t* hits);

// run = nullptr: the plain specification, inline in the scan.
inline constexpr detail::variant<chunk_scan_fn> scan_variants[] = {
#if TOPOGRID_VARIANT_SSE2
    {simd_level::sse2, sse2_chunk_hits},
#endif
    {simd_level::plain, nullptr},
};

// Whether the build holds a variant besides the plain specification: without one, the scans
// compile to the plain loop alone (no test of the variant, no code for it).
constexpr bool scan_has_variants = sizeof(scan_variants) / sizeof(scan_variants[0]) > 1;

// The table of a workspace of T: int8 cells have the plain specification alone.
inline constexpr detail::variant<chunk_scan_fn> scan_plain_only[] = {{simd_level::plain, nullptr}};

template <typename T>
constexpr const auto& scan_table() {
  if constexpr (sizeof(T) == 2) {
    return scan_variants;
  } else {
    return scan_plain_only;
  }
}

// The variant the scans of a workspace of T run at `level`.
template <typename T>
const detail::variant<chunk_scan_fn>& scan_variant_for(simd_level level) {
  return detail::variant_for(scan_table<T>(), level);
}

}  // namespace graph_detail
}  // namespace topogrid

#endif  // TOPOGRID_GRAPH_SCANS_VARIANTS_H
