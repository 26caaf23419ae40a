// Step 5: which reached pixels lie on an edge a robot of size D can traverse.
#include "topogrid/detail/workspace_access.h"
#include "topogrid/steps.h"
#include "topogrid/vedm_kernel.h"

// The Cortex-M4/M7 DSP path of the interior loop (arm_simd.h), as in step 4: a jump is one
// SSUB16 (int8: SSUB8) and its squared norm one SMUAD. The lanes cannot wrap: V(n) - V(c) is
// the difference of two seeds in the box, minus the offset, so within +-32767 (int8: -128 ..
// 126, the box being at most 128 wide). Same norms, so the same edges as the plain path.
#include "simd/arm_simd.h"

// x86-64 hosts test the interior of a row in int16 mode four pixels at a time with SSE2, their
// baseline (sse2_interior_row), as step 4 prepares its candidates (vedm.cpp);
// -DTOPOGRID_EDGE_SSE2=0 selects the plain path, which every other target and mode uses.
#if !defined(TOPOGRID_EDGE_SSE2)
#if defined(__SSE2__)
#define TOPOGRID_EDGE_SSE2 1
#else
#define TOPOGRID_EDGE_SSE2 0
#endif
#endif
#if TOPOGRID_EDGE_SSE2
#include "simd/sse2_cells.h"
#endif
// On x86-64 hosts with AVX2 the rows run compiled for AVX2 (test_rows_avx2: eight pixels at a
// time, avx2_interior_row, and the rest of the SSE2 code in three-operand VEX form), chosen at
// run time as step 4 chooses (sse2::use_avx2); TOPOGRID_VEDM_BASELINE in the environment or
// -DTOPOGRID_EDGE_AVX2=0 keep to the SSE2 code.
#if !defined(TOPOGRID_EDGE_AVX2)
#if TOPOGRID_EDGE_SSE2 && defined(__GNUC__) && defined(__x86_64__)
#define TOPOGRID_EDGE_AVX2 1
#else
#define TOPOGRID_EDGE_AVX2 0
#endif
#endif
#if TOPOGRID_EDGE_AVX2
#include "simd/avx2_cells.h"
#endif

namespace topogrid {
namespace {

struct vector_at {
  bool valid;
  int32_t x, y;
};

template <typename T>
inline vector_at vector_of(const cell<T>& c) {
  vector_at v = {c.dx != coord_traits<T>::none, c.dx, c.dy};  // none: not reached, or no seed
  return v;
}

template <typename T>
inline vector_at get(const workspace<T>& ws, int32_t x, int32_t y) {
  if (!ws.box().contains(x, y)) return vector_at{false, 0, 0};
  return vector_of(ws.at(x, y));
}

// Extended GVG: true when a neighbour's clearance exceeds L while this pixel's does not.
template <typename T>
inline bool on_egvg_boundary(const workspace<T>& ws, int32_t x, int32_t y, uint32_t l2_floor) {
  for (int32_t dy = -1; dy <= 1; ++dy) {
    for (int32_t dx = -1; dx <= 1; ++dx) {
      if (dx == 0 && dy == 0) continue;
      const vector_at n = get(ws, x + dx, y + dy);
      if (n.valid && norm2(n.x, n.y) > l2_floor) return true;
    }
  }
  return false;
}

// |V(n) - V(c)|^2 for n the right or lower neighbour of c; 0 when n holds no vector (a missing
// neighbour gives no evidence of an edge).
template <typename T>
TOPOGRID_ALWAYS_INLINE uint32_t jump2(const cell<T>& c, const cell<T>& n) {
  return n.dx != coord_traits<T>::none ? norm2(n.dx - c.dx, n.dy - c.dy) : 0u;
}

template <typename T>
TOPOGRID_ALWAYS_INLINE bool has_vector(const cell<T>& c) {
  return (c.flags & flag::reached) && c.dx != coord_traits<T>::none;
}

template <typename T>
TOPOGRID_ALWAYS_INLINE typename coord_traits<T>::flags_type with_edge(typename coord_traits<T>::flags_type f,
                                                                      bool edge) {
  return static_cast<typename coord_traits<T>::flags_type>((f & ~flag::edge) | (edge ? flag::edge : 0u));
}

// norm2 in unsigned arithmetic, for differences that may involve `none` (up to 65534 in
// magnitude) and are then discarded: the same value as norm2 whenever both vectors exist.
TOPOGRID_ALWAYS_INLINE uint32_t wrapped_norm2(int32_t x, int32_t y) {
  return static_cast<uint32_t>(x) * static_cast<uint32_t>(x) +
         static_cast<uint32_t>(y) * static_cast<uint32_t>(y);
}

// The thresholds of the test, squared (see edge_test).
struct edge_limits {
  uint32_t m_min2;   // M^2 >= this
  uint32_t mp_min2;  // M'^2 >= this
  uint32_t l2_floor;
  bool egvg;
};

// The second half of the test, for a pixel c at (x, y) whose jump M to its neighbour n (the
// right one when along_x, else the lower one) passed: the average pixel is the midpoint of the
// two seeds, s0 = p + V, s1 = n + V(n), and its clearance M' must reach D. Outside the zone
// there is no evidence against the passage: the test passes.
template <typename T>
bool passage_fits(const workspace<T>& ws, int32_t x, int32_t y, const cell<T>& c, const cell<T>& n,
                  bool along_x, uint32_t mp_min2) {
  const int32_t sx2 = 2 * x + c.dx + n.dx + (along_x ? 1 : 0);
  const int32_t sy2 = 2 * y + c.dy + n.dy + (along_x ? 0 : 1);
  const vector_at a = get(ws, (sx2 + 1) >> 1, (sy2 + 1) >> 1);  // round half up
  return !(a.valid && norm2(a.x, a.y) < mp_min2);
}

// The test without the Extended GVG rule for a pixel with a vector, given the squared jumps to
// its right and lower neighbours (the biased Jacobian): the larger one must reach M.
template <typename T>
TOPOGRID_ALWAYS_INLINE bool jump_test(const workspace<T>& ws, int32_t x, int32_t y, const cell<T>& c,
                                      const cell<T>* right, const cell<T>* below, uint32_t mr2, uint32_t md2,
                                      const edge_limits& lim) {
  const bool along_x = mr2 >= md2;
  const cell<T>* n = along_x ? right : below;
  // A missing neighbour's jump is 0, below M: n is null only where the test fails anyway.
  if (n == nullptr || (along_x ? mr2 : md2) < lim.m_min2) return false;
  return passage_fits(ws, x, y, c, *n, along_x, lim.mp_min2);
}

// One pixel with the bounds checked: right or below is null beyond the box.
template <typename T>
bool edge_at(const workspace<T>& ws, int32_t x, int32_t y, const cell<T>& c, const cell<T>* right,
             const cell<T>* below, const edge_limits& lim) {
  if (!has_vector(c)) return false;
  if (lim.egvg) {
    if (norm2(c.dx, c.dy) > lim.l2_floor) return false;
    if (on_egvg_boundary(ws, x, y, lim.l2_floor)) return true;
  }
  const uint32_t mr2 = right ? jump2(c, *right) : 0u, md2 = below ? jump2(c, *below) : 0u;
  return jump_test(ws, x, y, c, right, below, mr2, md2, lim);
}

// The rest of the test for an interior pixel c of a row (below: the pixel under it) whose jump
// passed, out of line so that the loop over the row keeps its registers for the pixels that
// fail (most of them): sets or clears flag::edge, returns 1 for an edge.
template <typename T>
TOPOGRID_NOINLINE uint32_t mark_passage(const workspace<T>& ws, int32_t y, const cell<T>* row, cell<T>* c,
                                        const cell<T>* below, uint32_t mp_min2) {
  const uint32_t mr2 = jump2(*c, c[1]), md2 = jump2(*c, *below);
  const bool along_x = mr2 >= md2;
  const int32_t x = ws.box().x0 + static_cast<int32_t>(c - row);
  const bool edge = passage_fits(ws, x, y, *c, along_x ? c[1] : *below, along_x, mp_min2);
  c->flags = with_edge<T>(c->flags, edge);
  return edge ? 1u : 0u;
}

// The pixels of a row from column `first` (relative to the box) that have both neighbours (all
// but the last), without the Extended GVG rule and without bounds checks: most of them fail the
// jump test after three cells' loads and two squared norms, and the right neighbour's vector is
// the next pixel's own, so it stays in registers (the flags stores could alias it in memory).
// Returns the edges found.
template <typename T>
uint32_t plain_interior_row(const workspace<T>& ws, int32_t y, cell<T>* row, const cell<T>* below,
                            int32_t first, int32_t last, const edge_limits& lim) {
  using flags_type = typename coord_traits<T>::flags_type;
  constexpr int32_t none = coord_traits<T>::none;
  const uint32_t m_min2 = lim.m_min2, mp_min2 = lim.mp_min2;
  uint32_t edges = 0;
  cell<T>* c = row + first;
  const cell<T>* d = below + first;
  int32_t cx = c->dx, cy = c->dy;
  for (cell<T>* const end = row + last; c != end; ++c, ++d) {
    const int32_t rx = c[1].dx, ry = c[1].dy, bx = d->dx, by = d->dy;
    // Both norms unconditionally and selects, not branches: few live values stay in registers.
    const uint32_t nr2 = wrapped_norm2(rx - cx, ry - cy), nd2 = wrapped_norm2(bx - cx, by - cy);
    const uint32_t mr2 = rx != none ? nr2 : 0u, md2 = bx != none ? nd2 : 0u;
    const flags_type f = c->flags;
    if ((mr2 > md2 ? mr2 : md2) >= m_min2 && (f & flag::reached) && cx != none) {
      edges += mark_passage(ws, y, row, c, d, mp_min2);
    } else {
      c->flags = with_edge<T>(f, false);
    }
    cx = rx;
    cy = ry;
  }
  return edges;
}

#if TOPOGRID_USE_ARM_SIMD32
// A cell's (dx, dy) as one word: the low half holds dx, the next 16 (int16) or 8 (int8) bits dy.
TOPOGRID_ALWAYS_INLINE uint32_t vector_word(const cell<int16_t>& c) {
  uint32_t w;
  __builtin_memcpy(&w, &c, sizeof w);  // a builtin: -ffreestanding
  return w;
}
TOPOGRID_ALWAYS_INLINE uint32_t vector_word(const cell<int8_t>& c) {
  uint16_t h;
  __builtin_memcpy(&h, &c, sizeof h);
  return h;
}

// |V(n) - V(c)|^2 from the two words, without the check for none.
TOPOGRID_ALWAYS_INLINE uint32_t packed_jump2(uint32_t n, uint32_t c, int16_t) {
  const int16x2_t j = __ssub16(static_cast<int16x2_t>(n), static_cast<int16x2_t>(c));
  return static_cast<uint32_t>(__smuad(j, j));
}
TOPOGRID_ALWAYS_INLINE uint32_t packed_jump2(uint32_t n, uint32_t c, int8_t) {
  // The byte differences in bytes 0 and 1; copied to bytes 0 and 2, they widen to two halves.
  const uint32_t j = static_cast<uint32_t>(__ssub8(static_cast<int8x4_t>(n), static_cast<int8x4_t>(c)));
  const int16x2_t h = __sxtb16(static_cast<int8x4_t>(j | (j << 8)));
  return static_cast<uint32_t>(__smuad(h, h));
}

template <typename T>
TOPOGRID_ALWAYS_INLINE bool word_has_vector(uint32_t w) {
  constexpr uint32_t mask = (1u << (8u * sizeof(T))) - 1u;
  return (w & mask) != (static_cast<uint32_t>(coord_traits<T>::none) & mask);
}

// interior_row with the words: one load per neighbour, a jump one SSUB16 (int8: SSUB8 and a
// widening) and its squared norm one SMUAD.
template <typename T>
uint32_t packed_interior_row(const workspace<T>& ws, int32_t y, cell<T>* row, const cell<T>* below,
                             int32_t last, const edge_limits& lim) {
  using flags_type = typename coord_traits<T>::flags_type;
  const uint32_t m_min2 = lim.m_min2, mp_min2 = lim.mp_min2;
  uint32_t edges = 0;
  cell<T>* c = row;
  const cell<T>* d = below;
  uint32_t cw = vector_word(*c);
  for (cell<T>* const end = row + last; c != end; ++c, ++d) {
    const uint32_t rw = vector_word(c[1]), bw = vector_word(*d);
    const uint32_t nr2 = packed_jump2(rw, cw, T()), nd2 = packed_jump2(bw, cw, T());
    const uint32_t mr2 = word_has_vector<T>(rw) ? nr2 : 0u, md2 = word_has_vector<T>(bw) ? nd2 : 0u;
    const flags_type f = c->flags;
    if ((mr2 > md2 ? mr2 : md2) >= m_min2 && (f & flag::reached) && word_has_vector<T>(cw)) {
      edges += mark_passage(ws, y, row, c, d, mp_min2);
    } else {
      c->flags = with_edge<T>(f, false);
    }
    cw = rw;
  }
  return edges;
}
#endif

#if TOPOGRID_EDGE_SSE2
using sse2::select;
using sse2::u16x8;

// |V(n) - V(c)|^2 of each lane, from the words of n and c (PSUBW, PMADDWD). The lanes cannot
// wrap where both hold a vector, as on the Cortex-M (arm_simd.h).
TOPOGRID_ALWAYS_INLINE __m128i jump_norms(__m128i n, __m128i c) {
  const __m128i j = (__m128i)((u16x8)n - (u16x8)c);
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

// The test without the Extended GVG rule, as edge_at, of the pixels c[k] (k = 0..3) of a row's
// interior from column i of the box whose bit 1 + 4 k is set in `doubtful` (those
// sse2_interior_row cannot rule out), given the four pixels' words and their right and lower
// neighbours': the jumps, the direction, the average pixel (passage_fits) and whether it lies in
// the box in vector lanes, the rest pixel by pixel. Sets or clears their flag::edge; returns
// the edges found.
TOPOGRID_ALWAYS_INLINE uint32_t doubtful_pixels(const sse2_row& r, int32_t i, cell<int16_t>* c, __m128i own,
                                                __m128i right, __m128i lower, uint32_t doubtful) {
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
      if (((outside >> (4 * k)) & 0xFu) == 0) {
        const cell<int16_t>& a = (&p)[offsets[k]];
        edge = !(a.dx != coord_traits<int16_t>::none && norm2(a.dx, a.dy) < r.mp_min2);
      }
    }
    p.flags = with_edge<int16_t>(p.flags, edge);
    edges += edge ? 1u : 0u;
  }
  return edges;
}

// Out of line, so that the row loops keep their registers for the pixels that fail (most).
TOPOGRID_NOINLINE uint32_t test_doubtful(const sse2_row& r, int32_t i, cell<int16_t>* c, __m128i own,
                                         __m128i right, __m128i lower, uint32_t doubtful) {
  return doubtful_pixels(r, i, c, own, right, lower, doubtful);
}

// plain_interior_row in int16 mode on SSE2 hosts, four pixels c[0..3] at a time: their words
// (sse2::cell_words), the right neighbours' (the next four's words moved by a lane), the lower
// ones', the two jumps' squared norms (jump_norms) against M^2, and the edge bits of their
// flags. This test only rules pixels out: those whose jumps both fail and whose flags hold no
// edge bit would keep the flags they have, so they are not written (most pixels: their cache
// lines stay clean); test_doubtful decides the others exactly. The neighbours without a vector
// and the pixel's own vector and reached bit are left to it, as they make few pixels doubtful:
// (none - none) is 0; a seed's jump to or from none is -32768 in both halves, whose PMADDWD
// wraps to a negative number; a seed's (0, 0) is within one pixel of a reached neighbour's
// vector, below M; and a reached pixel with a vector is next to one without only at the edge of
// step 3's range disk.
sse2_row make_sse2_row(const workspace<int16_t>& ws, int32_t y, const edge_limits& lim) {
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

// From column `first` of the row on (avx2_interior_row does the columns before it).
uint32_t sse2_interior_row(const workspace<int16_t>& ws, int32_t y, cell<int16_t>* row,
                           const cell<int16_t>* below, int32_t first, int32_t last, const edge_limits& lim) {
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
  return edges + plain_interior_row(ws, y, row, below, i, last, lim);
}
#endif

#if TOPOGRID_EDGE_AVX2
// test_doubtful compiled for AVX2 (VEX forms). The row loop below leaves the upper halves of the
// 256-bit registers in use, and legacy SSE code run in that state pays for every instruction
// (measured: step 5 on maze-4000 took 3.3 times as long calling the SSE2 test_doubtful).
TOPOGRID_AVX2 TOPOGRID_NOINLINE uint32_t test_doubtful_avx2(const sse2_row& r, int32_t i, cell<int16_t>* c,
                                                            __m128i own, __m128i right, __m128i lower,
                                                            uint32_t doubtful) {
  return doubtful_pixels(r, i, c, own, right, lower, doubtful);
}

// sse2_interior_row's test eight pixels at a time in 256-bit lanes: their words, their right
// neighbours' and their lower ones' gathered straight from the cells (avx2::cell_words8), the
// same jump norms against M^2 and edge bits; each half of eight that holds doubtful or edge
// pixels goes to test_doubtful_avx2 (test_doubtful's body). The columns left go to
// sse2_interior_row.
TOPOGRID_AVX2 uint32_t avx2_interior_row(const workspace<int16_t>& ws, int32_t y, cell<int16_t>* row,
                                         const cell<int16_t>* below, int32_t last, const edge_limits& lim) {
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
        edges += test_doubtful_avx2(r, i, c, _mm256_castsi256_si128(own), _mm256_castsi256_si128(right),
                                    _mm256_castsi256_si128(lower), low);
      if (high != 0)
        edges +=
            test_doubtful_avx2(r, i + 4, c + 4, _mm256_extracti128_si256(own, 1),
                               _mm256_extracti128_si256(right, 1), _mm256_extracti128_si256(lower, 1), high);
    }
  }
  return edges + sse2_interior_row(ws, y, row, below, i, last, lim);
}
#endif

// wide: in test_rows_avx2 (the AVX2 build of the rows).
template <bool wide, typename T>
uint32_t interior_row(const workspace<T>& ws, int32_t y, cell<T>* row, const cell<T>* below, int32_t last,
                      const edge_limits& lim) {
#if TOPOGRID_USE_ARM_SIMD32
  return packed_interior_row(ws, y, row, below, last, lim);
#else
#if TOPOGRID_EDGE_AVX2
  if constexpr (wide && sizeof(T) == 2) return avx2_interior_row(ws, y, row, below, last, lim);
#endif
#if TOPOGRID_EDGE_SSE2
  if constexpr (sizeof(T) == 2) return sse2_interior_row(ws, y, row, below, 0, last, lim);
#endif
  return plain_interior_row(ws, y, row, below, 0, last, lim);
#endif
}

// One row of the box; `below` is null on its last row.
template <bool wide, typename T>
uint32_t test_row(workspace<T>& ws, int32_t y, const edge_limits& lim) {
  cell<T>* row = &ws.at(ws.box().x0, y);
  const cell<T>* below = y < ws.box().y1 ? row + ws.width() : nullptr;
  const int32_t last = ws.box().width() - 1;
  uint32_t edges = 0;
  int32_t i = 0;
  if (below && !lim.egvg) {
    edges = interior_row<wide>(ws, y, row, below, last, lim);
    i = last;
  }
  for (; i <= last; ++i) {
    cell<T>& c = row[i];
    const bool edge =
        edge_at(ws, ws.box().x0 + i, y, c, i < last ? row + i + 1 : nullptr, below ? below + i : nullptr, lim);
    c.flags = with_edge<T>(c.flags, edge);
    edges += edge ? 1u : 0u;
  }
  return edges;
}

template <bool wide, typename T>
uint32_t test_rows(workspace<T>& ws, const edge_limits& lim) {
  uint32_t edges = 0;
  for (int32_t y = ws.box().y0; y <= ws.box().y1; ++y) edges += test_row<wide>(ws, y, lim);
  return edges;
}

#if TOPOGRID_EDGE_AVX2
__attribute__((target("avx2,bmi,bmi2"), flatten)) uint32_t test_rows_avx2(workspace<int16_t>& ws,
                                                                          const edge_limits& lim) {
  return test_rows<true>(ws, lim);
}
#endif

}  // namespace

template <typename T>
status edge_test(workspace<T>& ws, const skeleton_params& p) {
  const status bound = ws.check();
  if (bound != status::ok) return bound;
  if (ws.stage() < 4) return status::not_ready;
  if (p.robot_radius_half_px < 2 || p.robot_radius_half_px > max_half_px) return status::bad_robot_radius;
  if (p.egvg_distance_half_px > max_half_px) return status::bad_range;
  // robot_radius_half_px is D in half pixels, i.e. 2D in whole pixels, so
  // M >= 2D  <=>  M^2 >= diameter^2;  M' >= D  <=>  M'^2 >= ceil(diameter^2 / 4).
  const uint32_t robot_diameter_px = p.robot_radius_half_px;
  detail::state_of(ws).robot_radius_half_px = p.robot_radius_half_px;  // for build_graph's dead-end rule
  edge_limits lim;
  lim.m_min2 = robot_diameter_px * robot_diameter_px;
  lim.mp_min2 = lim.m_min2 / 4u + ((lim.m_min2 % 4u) != 0u ? 1u : 0u);
  lim.egvg = p.egvg_distance_half_px != 0;
  lim.l2_floor =
      lim.egvg ? (p.egvg_distance_half_px * p.egvg_distance_half_px) / 4u : 0u;  // |V| > L <=> |V|^2 > this
  uint32_t edges = 0;
#if TOPOGRID_EDGE_AVX2
  if constexpr (sizeof(T) == 2)
    edges = sse2::use_avx2() ? test_rows_avx2(ws, lim) : test_rows<false>(ws, lim);
  else
#endif
    edges = test_rows<false>(ws, lim);
  detail::state_of(ws).edges = edges;
  detail::state_of(ws).stage = 5;
  return status::ok;
}

template <typename T, typename V>
status extract_skeleton(const grid_view<V>& grid, const skeleton_params& params, workspace<T>& ws) {
  status s = wavefront(grid, params, ws);
  if (s != status::ok) return s;
  s = vector_distance_map(ws);
  if (s != status::ok) return s;
  return edge_test(ws, params);
}

template status edge_test<int16_t>(workspace<int16_t>&, const skeleton_params&);
template status edge_test<int8_t>(workspace<int8_t>&, const skeleton_params&);
template status extract_skeleton<int16_t, int8_t>(const grid_view<int8_t>&, const skeleton_params&,
                                                  workspace<int16_t>&);
template status extract_skeleton<int16_t, int16_t>(const grid_view<int16_t>&, const skeleton_params&,
                                                   workspace<int16_t>&);
template status extract_skeleton<int8_t, int8_t>(const grid_view<int8_t>&, const skeleton_params&,
                                                 workspace<int8_t>&);
template status extract_skeleton<int8_t, int16_t>(const grid_view<int16_t>&, const skeleton_params&,
                                                  workspace<int8_t>&);

}  // namespace topogrid
