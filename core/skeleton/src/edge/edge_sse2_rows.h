#ifndef TOPOGRID_EDGE_SSE2_ROWS_H
#define TOPOGRID_EDGE_SSE2_ROWS_H
// The SSE2 loop of step 5's int16 rows, shared by the SSE2 variant and the AVX2 one (which ends
// its rows with it, compiled in its own file with -mavx2 so that it runs in VEX form: legacy
// SSE code run with the upper halves of the 256-bit registers in use pays for every
// instruction). Inlined into each (see edge_cells.h).
#include "edge/edge_rows.h"
#include "simd/sse2_cells.h"

namespace topogrid {
namespace edge {

// |V(n) - V(c)|^2 of each lane, from the words of n and c (PSUBW, PMADDWD). The lanes cannot
// wrap where both hold a vector, as on the Cortex-M (edge_arm_dsp.cpp).
TOPOGRID_ALWAYS_INLINE __m128i jump_norms(__m128i n, __m128i c) {
  const __m128i j = (__m128i)((sse2::u16x8)n - (sse2::u16x8)c);
  return _mm_madd_epi16(j, j);
}

// What test_doubtful needs of a row besides its pixels, made once per row.
struct sse2_row {
  __m128i threshold;      // M^2 - 1 in each lane (jumps' norms are below 2^31)
  __m128i place;          // lane k: (k, y - box.y0)
  __m128i box_limits;     // (box width - 1, box height - 1)
  __m128i cells_per_row;  // (1, ws.width()): PMADDWD of (ox, oy) with it is the offset in cells
  uint32_t mp_min2;
};

// The test without the Extended GVG rule, as the specification's, of the pixels c[k] (k = 0..3)
// of a row's interior from column i of the box whose bit 1 + 4 k is set in `doubtful` (those
// sse2_interior_row cannot rule out), given the four pixels' words and their right and lower
// neighbours': the jumps, the direction, the average pixel (passage_fits) and whether it lies in
// the box in vector lanes, the rest pixel by pixel. Sets or clears their flag::edge; returns
// the edges found.
TOPOGRID_ALWAYS_INLINE uint32_t doubtful_pixels(const sse2_row& r, int32_t i, cell<int16_t>* c, __m128i own,
                                                __m128i right, __m128i lower, uint32_t doubtful) {
  using sse2::select;
  using sse2::u16x8;
  // jump2: 0 to a neighbour without a vector (dx none, in the high half after the shift)
  const __m128i none_dx = _mm_set1_epi32(INT32_MIN);
  const __m128i mr2 =
      _mm_andnot_si128(_mm_cmpeq_epi32(_mm_slli_epi32(right, 16), none_dx), jump_norms(right, own));
  const __m128i md2 =
      _mm_andnot_si128(_mm_cmpeq_epi32(_mm_slli_epi32(lower, 16), none_dx), jump_norms(lower, own));
  const __m128i along_y = _mm_cmpgt_epi32(md2, mr2);  // along_x: mr2 >= md2
  const uint32_t passes =
      static_cast<uint32_t>(_mm_movemask_epi8(_mm_cmpgt_epi32(select(along_y, md2, mr2), r.threshold)));
  // The average pixel relative to c: the midpoint of V(c) and V(n) + (n - c), the vectors to the
  // two seeds, rounded half up: PAVGW's (a + b + 1) >> 1, on the lanes biased to unsigned.
  const __m128i step = select(along_y, _mm_set1_epi32(1 << 16), _mm_set1_epi32(1));
  const __m128i to_s1 = (__m128i)((u16x8)select(along_y, lower, right) + (u16x8)step);
  const __m128i bias = _mm_set1_epi16(INT16_MIN);
  const __m128i average =
      _mm_xor_si128(_mm_avg_epu16(_mm_xor_si128(own, bias), _mm_xor_si128(to_s1, bias)), bias);
  // Its place in the box, in 16-bit lanes that saturate (the box is at most 32767 wide and high,
  // so a clamped lane is outside as the exact one is), and its offset from c in cells,
  // oy * width + ox (|oy| * width < 2^30).
  const __m128i place = _mm_adds_epi16(
      average, (__m128i)((u16x8)r.place + (u16x8)_mm_set1_epi32(i)));  // i < 2^15: the low halves
  const uint32_t outside = static_cast<uint32_t>(_mm_movemask_epi8(
      _mm_or_si128(_mm_cmpgt_epi16(_mm_setzero_si128(), place), _mm_cmpgt_epi16(place, r.box_limits))));
  int32_t offsets[4];
  _mm_storeu_si128(reinterpret_cast<__m128i*>(offsets), _mm_madd_epi16(average, r.cells_per_row));
  uint32_t edges = 0;
  for (; doubtful != 0; doubtful &= doubtful - 1u) {
    const int32_t k = __builtin_ctz(doubtful) >> 2;
    cell<int16_t>& p = c[k];
    bool edge = false;
    if ((passes & doubtful & (0u - doubtful)) != 0 && has_vector(p)) {
      edge = true;  // outside the zone there is no evidence against the passage
      if (((outside >> (4 * k)) & 0xFu) == 0) edge = passage_clear(vector_of((&p)[offsets[k]]), r.mp_min2);
    }
    p.flags = with_edge<int16_t>(p.flags, edge);
    edges += edge ? 1u : 0u;
  }
  return edges;
}

// doubtful_pixels out of line, so that the row loops keep their registers for the pixels that
// fail (most). Static: each variant file has its own copy, compiled with its flags (the AVX2
// loops need theirs in VEX form, as legacy SSE code run with the upper halves of the 256-bit
// registers in use pays for every instruction), and the compiler, seeing the one definition,
// keeps the caller's vector registers live across the call.
static TOPOGRID_NOINLINE uint32_t test_doubtful(const sse2_row& r, int32_t i, cell<int16_t>* c, __m128i own,
                                                __m128i right, __m128i lower, uint32_t doubtful) {
  return doubtful_pixels(r, i, c, own, right, lower, doubtful);
}

TOPOGRID_ALWAYS_INLINE sse2_row make_sse2_row(const workspace<int16_t>& ws, int32_t y,
                                              const edge_limits& lim) {
  sse2_row r;
  const uint32_t m_min2_less1 = lim.m_min2 - 1u;  // INT32_MAX: no jump reaches M
  r.threshold = _mm_set1_epi32(m_min2_less1 < INT32_MAX ? static_cast<int32_t>(m_min2_less1) : INT32_MAX);
  const uint32_t line = static_cast<uint32_t>(y - ws.box().y0) << 16;
  r.place = _mm_setr_epi32(static_cast<int32_t>(line), static_cast<int32_t>(line | 1u),
                           static_cast<int32_t>(line | 2u), static_cast<int32_t>(line | 3u));
  r.box_limits = _mm_set1_epi32(static_cast<int32_t>(static_cast<uint32_t>(ws.box().height() - 1) << 16 |
                                                     static_cast<uint32_t>(ws.box().width() - 1)));
  r.cells_per_row = _mm_set1_epi32(static_cast<int32_t>(static_cast<uint32_t>(ws.width()) << 16 | 1u));
  r.mp_min2 = lim.mp_min2;
  return r;
}

// The interior of an int16 row from column `first` of the box on, four pixels c[0..3] at a
// time: their words (sse2::cell_words), the right neighbours' (the next four's words moved by a
// lane), the lower ones', the two jumps' squared norms (jump_norms) against M^2, and the edge
// bits of their flags. This test only rules pixels out: those whose jumps both fail and whose
// flags hold no edge bit would keep the flags they have, so they are not written (most pixels:
// their cache lines stay clean); test_doubtful decides the others exactly. The neighbours
// without a vector and the pixel's own vector and reached bit are left to it, as they make few
// pixels doubtful: (none - none) is 0; a seed's jump to or from none is -32768 in both halves,
// whose PMADDWD wraps to a negative number; a seed's (0, 0) is within one pixel of a reached
// neighbour's vector, below M; and a reached pixel with a vector is next to one without only
// at the edge of step 3's range disk. The columns left (fewer than four) go to interior_row.
TOPOGRID_ALWAYS_INLINE uint32_t sse2_interior_row(const workspace<int16_t>& ws, int32_t y, cell<int16_t>* row,
                                                  const cell<int16_t>* below, int32_t first, int32_t last,
                                                  const edge_limits& lim) {
  uint32_t edges = 0;
  int32_t i = first;
  if (last - first >= 7) {
    const sse2_row r = make_sse2_row(ws, y, lim);
    // flag::edge in the flags words of cells 0 and 1 read from byte 4 of cell 0 as one 64-bit
    // word (bytes 0-1 and 6-7), and of cells 2 and 3 from byte 16
    constexpr uint64_t edge_bits = static_cast<uint64_t>(flag::edge) * ((uint64_t{1} << 48) | 1u);
    const ptrdiff_t stride = below - row;
    __m128i own = sse2::cell_words<false>(row + first, nullptr);
    // The four pixels from c, and the four after them for their right neighbours' words.
    cell<int16_t>* c = row + first;
    const int32_t groups = (last - first - 3) / 4;  // the last group's next four end at column last at most
    for (cell<int16_t>* const end = c + static_cast<ptrdiff_t>(groups) * 4; c != end; c += 4) {
      const __m128i next = sse2::cell_words_reaching_past(c + 4);  // the next row follows
      const __m128i ends = _mm_castps_si128(_mm_shuffle_ps(_mm_castsi128_ps(own), _mm_castsi128_ps(next),
                                                           _MM_SHUFFLE(0, 0, 3, 3)));  // own 3, 3, next 0, 0
      const __m128i right = _mm_castps_si128(
          _mm_shuffle_ps(_mm_castsi128_ps(own), _mm_castsi128_ps(ends), _MM_SHUFFLE(2, 0, 2, 1)));
      const __m128i lower = sse2::cell_words_reaching_past(c + stride);  // c[stride + 4] exists
      const __m128i passes = _mm_or_si128(_mm_cmpgt_epi32(jump_norms(right, own), r.threshold),
                                          _mm_cmpgt_epi32(jump_norms(lower, own), r.threshold));
      // the sign bits of the lanes' low halves: bits 1, 5, 9, 13
      const uint32_t doubtful = static_cast<uint32_t>(_mm_movemask_epi8(passes)) & 0x2222u;
      uint64_t flags01, flags23;
      __builtin_memcpy(&flags01, reinterpret_cast<const unsigned char*>(c) + 4, sizeof flags01);
      __builtin_memcpy(&flags23, reinterpret_cast<const unsigned char*>(c) + 16, sizeof flags23);
      const bool has_edges = ((flags01 | flags23) & edge_bits) != 0;
      if (doubtful != 0 || has_edges) {
        // the edge bits at the pixels' bits: cell 0's bit 2 to bit 1, cell 1's bit 50 to 5, ...
        const uint64_t e01 = flags01 & edge_bits, e23 = flags23 & edge_bits;
        const uint32_t with_edges = has_edges ? static_cast<uint32_t>(((e01 >> 1) & 0x2u) | (e01 >> 45) |
                                                                      ((e23 << 7) & 0x200u) | (e23 >> 37))
                                              : 0u;
        edges += test_doubtful(r, static_cast<int32_t>(c - row), c, own, right, lower, doubtful | with_edges);
      }
      own = next;
    }
    i = static_cast<int32_t>(c - row);
  }
  return edges + interior_row<portable_lanes<int16_t>>(ws, y, row, below, i, last, lim);
}

}  // namespace edge
}  // namespace topogrid

#endif
