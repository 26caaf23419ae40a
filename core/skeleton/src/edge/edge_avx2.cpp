// Step 5 on x86-64 with AVX2, int16 mode: the interior of each row eight pixels at a time, then
// the SSE2 loop (edge_sse2_rows.h) for the columns left, the rest by the specification. This
// file alone is compiled with -mavx2 (cmake/topogrid_variants.cmake), which is what
// simd_available(avx2) checks; the SSE2 code it inlines is then in VEX form.
#include "edge/edge_sse2_rows.h"
#include "simd/avx2_cells.h"

namespace topogrid {
namespace edge {
namespace {

// sse2_interior_row's test eight pixels at a time in 256-bit lanes: their words, their right
// neighbours' and their lower ones' gathered straight from the cells (avx2::cell_words8), the
// same jump norms against M^2 and edge bits; each half of eight that holds doubtful or edge
// pixels goes to test_doubtful. The columns left go to sse2_interior_row.
uint32_t interior(const workspace<int16_t>& ws, int32_t y, cell<int16_t>* row, const cell<int16_t>* below,
                  int32_t last, const edge_limits& lim) {
  uint32_t edges = 0;
  int32_t i = 0;
  if (last >= 15) {
    const sse2_row r = make_sse2_row(ws, y, lim);
    const __m256i threshold = _mm256_broadcastsi128_si256(r.threshold);
    const __m256i edge_bit = _mm256_set1_epi32(flag::edge);
    const ptrdiff_t stride = below - row;
    // c[8], the last right neighbour, is at most column last
    for (; i + 8 <= last; i += 8) {
      cell<int16_t>* const c = row + i;
      __m256i flags;
      const __m256i own = avx2::cell_words8<true>(c, &flags);
      const __m256i right = avx2::cell_words8<false>(c + 1, nullptr);
      const __m256i lower = avx2::cell_words8<false>(c + stride, nullptr);
      const __m256i jr = (__m256i)((avx2::u16x16)right - (avx2::u16x16)own);
      const __m256i jd = (__m256i)((avx2::u16x16)lower - (avx2::u16x16)own);
      const __m256i passes = _mm256_or_si256(_mm256_cmpgt_epi32(_mm256_madd_epi16(jr, jr), threshold),
                                             _mm256_cmpgt_epi32(_mm256_madd_epi16(jd, jd), threshold));
      const __m256i with_edge = _mm256_cmpeq_epi32(_mm256_and_si256(flags, edge_bit), edge_bit);
      // bits 1 + 4 k of each half (as sse2_interior_row's)
      const uint32_t doubtful = static_cast<uint32_t>(_mm256_movemask_epi8(passes)) & 0x22222222u;
      const uint32_t edged = static_cast<uint32_t>(_mm256_movemask_epi8(with_edge)) & 0x22222222u;
      const uint32_t low = (doubtful | edged) & 0xFFFFu, high = (doubtful | edged) >> 16;
      if (low != 0)
        edges += test_doubtful(r, i, c, _mm256_castsi256_si128(own), _mm256_castsi256_si128(right),
                               _mm256_castsi256_si128(lower), low);
      if (high != 0)
        edges += test_doubtful(r, i + 4, c + 4, _mm256_extracti128_si256(own, 1),
                               _mm256_extracti128_si256(right, 1), _mm256_extracti128_si256(lower, 1), high);
    }
  }
  return edges + sse2_interior_row(ws, y, row, below, i, last, lim);
}

}  // namespace

uint32_t rows_avx2(workspace<int16_t>& ws, const edge_limits& lim) {
  return rows_with(ws, lim, interior);
}

}  // namespace edge
}  // namespace topogrid
