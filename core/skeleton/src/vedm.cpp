// Step 4: Danielsson's 8-neighbour vector Euclidean distance map (8SSEDT), raster passes over
// the zone box. Only reached pixels are updated; seeds are fixed at (0, 0); candidates come
// only from pixels that already hold a vector, so nothing propagates through pixels the
// wavefront did not reach.
//
// Order (the HLS kernel follows it exactly; with strict-less replacement it fixes the result):
//   forward,  rows top to bottom:  left to right from W, NW, N, NE; then right to left from E
//   backward, rows bottom to top:  right to left from E, SW, S, SE; then left to right from W
//
// One forward and one backward pass follow every path that goes down and then up; a zone that
// is concave where its boundary holds no seed (the range circle, the grid border) can need a
// path that goes up and then down again. So the pair of passes is repeated while it leaves a
// reached pixel without a vector and gave at least one pixel its first vector: with a seed in
// the zone every reached pixel then has a vector (a pair gives a vector to every pixel
// next to one that has one, so each repeat makes progress; a zone without seeds stops after
// the first pair). On the bundled
// maps one pair almost always suffices, and counting the pixels it left costs one add per
// reached pixel in the last sweep.
//
// Each row is swept twice. The neighbour along the sweep is the pixel just finished, so its
// vector and squared norm stay in registers and the candidate's norm is updated, not
// recomputed: this serial chain is what bounds the speed of the pass.
#include "topogrid/detail/workspace_access.h"
#include "topogrid/steps.h"
#include "topogrid/vedm_kernel.h"

// The Cortex-M4/M7 DSP path for the other row's candidates in int16 mode (arm_simd.h says when):
// a cell's (dx, dy) is one 32-bit word, a candidate is one SADD16 and its squared norm one
// SMUAD. Same candidates, same order, same strict compare, so the same vectors as the plain
// path, which stays for every other target and mode.
#include "simd/arm_simd.h"

// x86-64 hosts prepare the other row's candidates in int16 mode four pixels at a time with
// SSE2, their baseline (prepare_sse2), and the chain-only sweeps the same way (their own norms
// and keys); -DTOPOGRID_VEDM_SSE2=0 selects the plain path, which every other target and mode
// uses.
#if !defined(TOPOGRID_VEDM_SSE2)
#if defined(__SSE2__)
#define TOPOGRID_VEDM_SSE2 1
#else
#define TOPOGRID_VEDM_SSE2 0
#endif
#endif
// With GCC or Clang, x86-64 hosts with AVX2 run the same passes compiled for AVX2, with the
// interior runs prepared eight pixels at a time (passes_avx2, prepare_avx2), chosen at run time
// (use_avx2): the SSE2 code stays the baseline for every x86-64 CPU. The environment variable
// TOPOGRID_VEDM_BASELINE or -DTOPOGRID_VEDM_AVX2=0 keeps to the SSE2 code.
#if !defined(TOPOGRID_VEDM_AVX2)
#if TOPOGRID_VEDM_SSE2 && defined(__GNUC__) && defined(__x86_64__)
#define TOPOGRID_VEDM_AVX2 1
#else
#define TOPOGRID_VEDM_AVX2 0
#endif
#endif
#if TOPOGRID_VEDM_SSE2
#include "simd/sse2_cells.h"
#endif
#if TOPOGRID_VEDM_AVX2
#include "simd/avx2_cells.h"
#endif
#if TOPOGRID_USE_ARM_SIMD32
#include <string.h>
#endif

namespace topogrid {
namespace {

// Pixels prepared ahead of the chain at a time: enough for the loop to pipeline, small enough
// for the stack of the smallest targets (16 bytes each).
constexpr int32_t run_length = 16;

// A pixel's value before the serial chain of its sweep: its vector (the first minimum of the
// pixel's own vector and, in sweeps with another row, that row's three candidates) and the key
// the chain's candidate must beat. The chain comes between the pixel's own vector and the
// other row's candidates in the candidate order, so with strict-less replacement it wins
// against the own vector only when shorter and against the other row's best also when equal:
// key = 2 n2, plus 1 when the other row's candidate won. n2 <= 2 * 32766^2 < 2^31, so the key
// fits in uint32. Fixed pixels (seeds and pixels not reached) have key 0, which nothing beats.
struct pending {
  int32_t x, y;  // the vector, or (none, none)
  uint32_t n2;   // UINT32_MAX without a vector
  uint32_t key;  // UINT32_MAX for a reached pixel without a vector
};

template <typename T>
TOPOGRID_ALWAYS_INLINE best_vector load(const cell<T>& c) {
  best_vector b;
  const bool has = c.dx != coord_traits<T>::none;
  b.x = c.dx;
  b.y = c.dy;
  b.n2 = has ? norm2(c.dx, c.dy) : UINT32_MAX;
  return b;
}

template <typename T>
TOPOGRID_ALWAYS_INLINE void take(best_vector& b, const cell<T>& n, int32_t ox, int32_t oy) {
  if (n.dx != coord_traits<T>::none) relax(b, n.dx, n.dy, ox, oy);
}

#if TOPOGRID_USE_ARM_SIMD32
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

// The first minimum of the three candidates of the other row (offset oy) at o[-1], o[0], o[1];
// `left`, `right`: whether o[-1], o[1] exist.
template <int32_t oy>
TOPOGRID_ALWAYS_INLINE best_vector other_row_best(const cell<int16_t>* o, bool left, bool right) {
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
#endif

// The row-parallel part of a sweep for n pixels from c in direction dir: nothing here depends
// on the serial chain, so it runs ahead of it, in a loop the compiler can unroll, schedule and
// (on hosts) vectorise. `other` points at the cell of the row above or below (offset oy) in
// c's column, or is unused without has_other. i is c's column, for the row's two ends.
// `fresh`: the first sweep of the first pair, where a reached pixel's dx, dy still hold step
// 3's links (or an earlier run's vectors) and count as no vector.
// `edges`: the run holds the row's first or last pixel, whose other-row neighbour at -1 or +1
// does not exist; the other runs skip those tests.
template <bool fresh, bool has_other, bool edges, int32_t dir, int32_t oy, typename T>
TOPOGRID_ALWAYS_INLINE void prepare(const cell<T>* c, const cell<T>* other, int32_t i, int32_t last,
                                    int32_t n, pending* out) {
  const T none = coord_traits<T>::none;
  for (int32_t k = 0; k < n; ++k, i += dir) {
    const cell<T>& cur = c[static_cast<ptrdiff_t>(k) * dir];
    const cell<T>* o = other + static_cast<ptrdiff_t>(k) * dir;
    const bool reached = (cur.flags & flag::reached) != 0;
    best_vector own;
    if (fresh && reached) {
      own.x = own.y = none;
      own.n2 = UINT32_MAX;
    } else {
      own = load(cur);
    }
    bool from_other = false;
    if (has_other && reached) {
      best_vector u;
#if TOPOGRID_USE_ARM_SIMD32
      if constexpr (sizeof(T) == 2) {
        u = other_row_best<oy>(o, !edges || i > 0, !edges || i < last);
      } else
#endif
      {
        u.x = u.y = none;
        u.n2 = UINT32_MAX;
        if (!edges || i > 0) take(u, o[-1], -1, oy);
        take(u, o[0], 0, oy);
        if (!edges || i < last) take(u, o[1], 1, oy);
      }
      from_other = u.n2 < own.n2;
      if (from_other) own = u;
    }
    pending& p = out[k];
    p.x = own.x;
    p.y = own.y;
    p.n2 = own.n2;
    const uint32_t key = own.n2 == UINT32_MAX ? UINT32_MAX : 2u * own.n2 + (from_other ? 1u : 0u);
    p.key = reached ? key : 0u;
  }
}

#if TOPOGRID_VEDM_SSE2
using sse2::cell_words;
using sse2::select;
using sse2::u16x8;
using sse2::u32x4;

// The pending values of a run in int16 mode on SSE2 hosts, as arrays (the vector code stores
// four pixels of one field at a time), in column order from the run's leftmost column. With
// the key and the vector, the chain's state when the pixel keeps that value (chain_state).
struct pending_columns {
  uint32_t xy[run_length];  // the vector as chain_state::xy
  uint32_t key[run_length];
  uint32_t next[run_length], next_step[run_length];  // chain_state::candidate, step
};

// The chain after a pixel: `candidate`, the key of the next pixel's chain candidate, and
// `step`, what the candidate after that adds when the next pixel takes its candidate. After a
// pixel whose final vector is (x, y), candidate = 2 |(x + ox, y)|^2 = 2 |(x, y)|^2 + 2 + 4 ox x
// and step = 2 |(x + 2 ox, y)|^2 - candidate = 6 + 4 ox x (modulo 2^32, as the norms); a pixel
// that takes its candidate gives candidate + step and step + 4. Both depend only on the pixel's
// value, so for a pixel that keeps its prepared value they are prepared too, and a pixel's
// serial path is a compare and selects. Without a vector the candidate is UINT32_MAX, which
// beats no key (the plain path's n2 == UINT32_MAX test): that state lasts one pixel, since the
// chain then loses and takes the next pixel's prepared state.
// xy: the vector as one word, the cell's (dx, dy) word with the top bit of dx flipped (dx +
// 32768 in the low half, dy in the high half). Moving it along the row is then one add to the
// word: the low half neither carries nor borrows, as dx + 32768 is 1 .. 65534 for every real
// vector (|dx| <= 32766) and only (none, none), 0 there, never moves (it never wins). Back in
// the cell it is one flip and one 32-bit store.
struct chain_state {
  uint32_t xy;
  uint32_t candidate, step;
};
constexpr uint32_t dx_top_bit = 0x8000u;

// The n2 of each lane, or INT32_MAX where none_mask: the compares are signed (SSE2 has no
// unsigned ones), and every real n2 is below INT32_MAX, so they order as the plain path's
// uint32 norms with UINT32_MAX for none.
TOPOGRID_ALWAYS_INLINE __m128i norm2_or_max(__m128i words, __m128i none_mask) {
  return _mm_or_si128(_mm_andnot_si128(none_mask, _mm_madd_epi16(words, words)),
                      _mm_srli_epi32(none_mask, 1));
}

// The lanes moved by (ox, oy): dx + ox in the low half, dy + oy in the high half.
TOPOGRID_ALWAYS_INLINE __m128i moved(__m128i words, int32_t ox, int32_t oy) {
  const uint32_t offset = (static_cast<uint32_t>(oy) << 16) | (static_cast<uint32_t>(ox) & 0xFFFFu);
  return (__m128i)((u16x8)words + (u16x8)_mm_set1_epi32(static_cast<int32_t>(offset)));
}

// 2 + 4 ox x for each lane's 4 x (the candidate's increment over the pixel's key), plus `plus`.
TOPOGRID_ALWAYS_INLINE __m128i chain_steps(__m128i four_x, int32_t ox, uint32_t plus) {
  const u32x4 base = {2u + plus, 2u + plus, 2u + plus, 2u + plus}, x4 = (u32x4)four_x;
  return (__m128i)(ox > 0 ? base + x4 : base - x4);
}

// Four words just stored one by one: assembled from four loads, since one 16-byte load of
// them waits for the stores to retire (no store forwarding), which measured slower.
TOPOGRID_ALWAYS_INLINE __m128i load4(const uint32_t* p) {
  return _mm_set_epi32(static_cast<int32_t>(p[3]), static_cast<int32_t>(p[2]), static_cast<int32_t>(p[1]),
                       static_cast<int32_t>(p[0]));
}

TOPOGRID_ALWAYS_INLINE void store4(void* p, __m128i v) {
  _mm_storeu_si128(static_cast<__m128i*>(p), v);
}

// The other row's words at columns k - 1, k, k + 1 of the four pixels from the cell o (column
// k), which cell_words reads from two loads: o[-1..2] and o[1..4].
TOPOGRID_ALWAYS_INLINE void other_words(const cell<int16_t>* o, __m128i* words) {
  words[0] = cell_words<false>(o - 1, nullptr);
  words[2] = cell_words<false>(o + 1, nullptr);
  words[1] = _mm_castps_si128(
      _mm_shuffle_ps(_mm_castsi128_ps(words[0]), _mm_castsi128_ps(words[2]), _MM_SHUFFLE(2, 1, 2, 1)));
}

// prepare() in int16 mode on SSE2 hosts (the x86-64 baseline) for the n pixels from c (column
// i, the run's leftmost) to the right, four at a time: a cell's (dx, dy) is one 32-bit lane, a
// candidate one PADDW and its squared norm one PMADDWD, as in the Cortex-M DSP path
// (other_row_best). The same candidates, order and strict compares give the same values as
// prepare(); vectors stay within +-32766, so no candidate's PADDW wraps. A run of run_length
// pixels whose other-row neighbours all exist loads the cells straight (cell_words); the
// others, at most two a row, copy them out one by one.
template <bool fresh, bool has_other, int32_t dir, int32_t oy>
TOPOGRID_ALWAYS_INLINE void prepare_sse2(const cell<int16_t>* c, const cell<int16_t>* other, int32_t i,
                                         int32_t last, int32_t n, pending_columns& out) {
  constexpr uint32_t none_word = 0x80008000u;  // (none, none)
  const bool straight = n == run_length && (!has_other || (i > 0 && i + n <= last));
  const __m128i low_half = _mm_set1_epi32(0xFFFF), low_none = _mm_set1_epi32(0x8000);
  const __m128i reached_bit = _mm_set1_epi32(flag::reached), int32_max = _mm_set1_epi32(INT32_MAX);
  const __m128i real_n2_max = _mm_set1_epi32(2 * 32766 * 32766);
  for (int32_t j = 0; j < n; j += 4) {  // whole vectors: the lanes past n give values nobody reads
    __m128i w, f, u[3];
    if (straight) {
      w = cell_words<true>(c + j, &f);
      if (has_other) other_words(other + j, u);
    } else {
      // The words copied out one by one (the lanes past n give values nobody reads); `up` is the
      // other row from column i + j - 1, with none beyond the row's ends.
      uint32_t own[4] = {}, flags[4] = {}, up[6] = {};
      for (int32_t k = 0; k < 4 && j + k < n; ++k) {
        __builtin_memcpy(&own[k], &c[j + k], sizeof own[k]);
        flags[k] = c[j + k].flags;
      }
      w = load4(own);
      f = load4(flags);
      if (has_other) {
        for (int32_t k = 0; k < 6; ++k) {
          const int32_t column = i + j - 1 + k;
          up[k] = none_word;
          if (column >= 0 && column <= last) __builtin_memcpy(&up[k], &other[j - 1 + k], sizeof up[k]);
        }
        for (int32_t ox = -1; ox <= 1; ++ox) u[ox + 1] = load4(up + 1 + ox);
      }
    }
    const __m128i reached = _mm_cmpeq_epi32(_mm_and_si128(f, reached_bit), reached_bit);
    if (fresh) w = select(reached, _mm_set1_epi32(static_cast<int32_t>(none_word)), w);
    __m128i n2 = norm2_or_max(w, _mm_cmpeq_epi32(_mm_and_si128(w, low_half), low_none));
    __m128i from_other = _mm_setzero_si128();
    if (has_other) {
      // A candidate from a cell without a vector, (none + ox, none + oy) in wrapping lanes, has
      // both components at least 32767 in size, so its PMADDWD is at least 2 * 32767^2 (and below
      // 2^31); a real one, from the pixel to a seed in the box, at most 2 * 32766^2. So those
      // candidates lose to every real one and need no mask; without a real one the best is none.
      // Every such norm is below INT32_MAX, so the first candidate is the first best as it is.
      __m128i best = moved(u[0], -1, oy);
      __m128i best_n2 = _mm_madd_epi16(best, best);
      for (int32_t ox = 0; ox <= 1; ++ox) {
        const __m128i v = moved(u[ox + 1], ox, oy);
        const __m128i v_n2 = _mm_madd_epi16(v, v);
        const __m128i better = _mm_cmpgt_epi32(best_n2, v_n2);
        best = select(better, v, best);
        best_n2 = select(better, v_n2, best_n2);
      }
      best_n2 = _mm_or_si128(best_n2, _mm_srli_epi32(_mm_cmpgt_epi32(best_n2, real_n2_max), 1));
      from_other = _mm_and_si128(reached, _mm_cmpgt_epi32(n2, best_n2));
      w = select(from_other, best, w);
      n2 = select(from_other, best_n2, n2);
    }
    const __m128i lacks = _mm_cmpeq_epi32(n2, int32_max), twice = _mm_slli_epi32(n2, 1);
    // key = 2 n2 + 1 where from_other (2 n2 is even), all ones without a vector, 0 if fixed
    const __m128i key = _mm_or_si128(_mm_or_si128(twice, _mm_srli_epi32(from_other, 31)), lacks);
    // 4 dx, sign-extended: dx moved to the high half, then down by 14 (the low bits shift in 0)
    const __m128i four_x = _mm_srai_epi32(_mm_slli_epi32(w, 16), 14);
    store4(out.xy + j, _mm_xor_si128(w, _mm_set1_epi32(dx_top_bit)));
    store4(out.key + j, _mm_and_si128(key, reached));
    // without a vector the candidate is all ones
    store4(out.next + j, _mm_or_si128((__m128i)((u32x4)twice + (u32x4)chain_steps(four_x, -dir, 0)), lacks));
    store4(out.next_step + j, chain_steps(four_x, -dir, 4));
  }
}

#if TOPOGRID_VEDM_AVX2
using avx2::cell_words8;
using avx2::store8;
using avx2::u16x16;
using avx2::u32x8;

// prepare_sse2 for a run of run_length pixels whose other-row neighbours all exist, eight
// pixels at a time: the same lane operations in 256-bit registers, so the same values. They are
// written out again rather than shared with prepare_sse2 through a template: GCC refuses to
// inline AVX2 operations into a function compiled without AVX2, which such a template would be.
template <bool fresh, bool has_other, int32_t dir, int32_t oy>
TOPOGRID_AVX2 inline void prepare_avx2(const cell<int16_t>* c, const cell<int16_t>* other,
                                       pending_columns& out) {
  const __m256i low_half = _mm256_set1_epi32(0xFFFF), low_none = _mm256_set1_epi32(0x8000);
  const __m256i reached_bit = _mm256_set1_epi32(flag::reached), int32_max = _mm256_set1_epi32(INT32_MAX);
  const __m256i real_n2_max = _mm256_set1_epi32(2 * 32766 * 32766);
  const u32x8 two = {2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u}, six = two + 4u;
  for (int32_t j = 0; j < run_length; j += 8) {
    __m256i f;
    __m256i w = cell_words8<true>(c + j, &f);
    const __m256i reached = _mm256_cmpeq_epi32(_mm256_and_si256(f, reached_bit), reached_bit);
    if (fresh) w = _mm256_blendv_epi8(w, _mm256_set1_epi32(static_cast<int32_t>(0x80008000u)), reached);
    const __m256i none = _mm256_cmpeq_epi32(_mm256_and_si256(w, low_half), low_none);
    __m256i n2 =
        _mm256_or_si256(_mm256_andnot_si256(none, _mm256_madd_epi16(w, w)), _mm256_srli_epi32(none, 1));
    __m256i from_other = _mm256_setzero_si256();
    if (has_other) {
      __m256i u[3];
      u[0] = cell_words8<false>(other + j - 1, nullptr);
      u[2] = cell_words8<false>(other + j + 1, nullptr);
      u[1] = _mm256_castps_si256(
          _mm256_shuffle_ps(_mm256_castsi256_ps(u[0]), _mm256_castsi256_ps(u[2]), _MM_SHUFFLE(2, 1, 2, 1)));
      const uint32_t left_offset = (static_cast<uint32_t>(oy) << 16) | 0xFFFFu;  // (-1, oy)
      __m256i best = (__m256i)((u16x16)u[0] + (u16x16)_mm256_set1_epi32(static_cast<int32_t>(left_offset)));
      __m256i best_n2 = _mm256_madd_epi16(best, best);
      for (int32_t ox = 0; ox <= 1; ++ox) {  // as in prepare_sse2
        const uint32_t offset = (static_cast<uint32_t>(oy) << 16) | (static_cast<uint32_t>(ox) & 0xFFFFu);
        const __m256i v =
            (__m256i)((u16x16)u[ox + 1] + (u16x16)_mm256_set1_epi32(static_cast<int32_t>(offset)));
        const __m256i v_n2 = _mm256_madd_epi16(v, v);
        const __m256i better = _mm256_cmpgt_epi32(best_n2, v_n2);
        best = _mm256_blendv_epi8(best, v, better);
        best_n2 = _mm256_blendv_epi8(best_n2, v_n2, better);
      }
      best_n2 = _mm256_or_si256(best_n2, _mm256_srli_epi32(_mm256_cmpgt_epi32(best_n2, real_n2_max), 1));
      from_other = _mm256_and_si256(reached, _mm256_cmpgt_epi32(n2, best_n2));
      w = _mm256_blendv_epi8(w, best, from_other);
      n2 = _mm256_blendv_epi8(n2, best_n2, from_other);
    }
    const __m256i lacks = _mm256_cmpeq_epi32(n2, int32_max), twice = _mm256_slli_epi32(n2, 1);
    const __m256i key = _mm256_or_si256(_mm256_or_si256(twice, _mm256_srli_epi32(from_other, 31)), lacks);
    // 4 dx, sign-extended: dx moved to the high half, then down by 14 (the low bits shift in 0)
    // 2 + 4 ox x and 6 + 4 ox x, ox = -dir (chain_steps)
    const u32x8 x4 = (u32x8)_mm256_srai_epi32(_mm256_slli_epi32(w, 16), 14);
    const u32x8 step = dir < 0 ? two + x4 : two - x4, next_step = dir < 0 ? six + x4 : six - x4;
    store8(out.xy + j, _mm256_xor_si256(w, _mm256_set1_epi32(dx_top_bit)));
    store8(out.key + j, _mm256_and_si256(key, reached));
    store8(out.next + j, _mm256_or_si256((__m256i)((u32x8)twice + step), lacks));
    store8(out.next_step + j, (__m256i)next_step);
  }
}
#endif

// The serial chain over the n prepared pixels from c in direction dir (c is the run's
// leftmost pixel when dir > 0, its rightmost otherwise), as chain_run, in the key domain of
// chain_state: the candidate is at hand, so the serial path is the compare. GCC makes branches
// of the selects here; masks instead measured slower.
// `kept`: a pixel that loses to the chain keeps the vector its cell holds (the chain-only
// sweeps), so only the pixels the chain wins are written.
template <bool count, bool kept, int32_t dir>
TOPOGRID_ALWAYS_INLINE uint32_t chain_columns(cell<int16_t>* c, int32_t n, const pending_columns& in,
                                              chain_state& state) {
  chain_state s = state;
  uint32_t missing = 0;
  for (int32_t k = 0; k < n; ++k) {
    const int32_t j = dir > 0 ? k : n - 1 - k;
    const bool wins = s.candidate < in.key[j];
    // a reached pixel without a vector keeps none unless the chain brings one
    if (count) missing += in.key[j] == UINT32_MAX && !wins;
    const uint32_t candidate = s.candidate + s.step;
    s.candidate = wins ? candidate : in.next[j];
    s.step = wins ? s.step + 4u : in.next_step[j];
    s.xy = wins ? s.xy - static_cast<uint32_t>(dir) : in.xy[j];
    if (!kept || wins) {
      const uint32_t word = s.xy ^ dx_top_bit;
      __builtin_memcpy(&c[static_cast<ptrdiff_t>(k) * dir], &word, sizeof word);  // dx, dy
    }
  }
  state = s;
  return missing;
}

// sweep() in int16 mode on SSE2 hosts, and without has_other also chain_sweep().
template <bool fresh, bool has_other, bool count, int32_t dir, int32_t oy, bool wide>
uint32_t sweep_sse2(cell<int16_t>* row, int32_t last, const cell<int16_t>* other) {
  pending_columns run;
  chain_state chain;  // no vector: the word of (none, none), dx's top bit flipped
  chain.xy = 0x80008000u ^ dx_top_bit;
  chain.candidate = UINT32_MAX;
  chain.step = 0;
  uint32_t missing = 0;
  int32_t done = 0;
  constexpr bool kept = !fresh && !has_other;  // a chain-only sweep: see chain_columns
  // Full runs, then the shorter last one in their own loop: a constant trip count, so the chain
  // unrolls without exit tests (with one call for both, GCC merged them and kept the tests).
  for (; last + 1 - done >= run_length; done += run_length) {
    const int32_t left = dir > 0 ? done : last + 1 - done - run_length;  // the run's leftmost column
    cell<int16_t>* const first = row + (dir > 0 ? left : left + run_length - 1);
#if TOPOGRID_VEDM_AVX2
    if (wide && (!has_other || (left > 0 && left + run_length <= last))) {
      prepare_avx2<fresh, has_other, dir, oy>(row + left, other + left, run);
    } else
#endif
    {
      prepare_sse2<fresh, has_other, dir, oy>(row + left, other + left, left, last, run_length, run);
    }
    missing += chain_columns<count, kept, dir>(first, run_length, run, chain);
  }
  const int32_t n = last + 1 - done;
  if (n > 0) {
    const int32_t left = dir > 0 ? done : 0;
    prepare_sse2<fresh, has_other, dir, oy>(row + left, other + left, left, last, n, run);
    missing += chain_columns<count, kept, dir>(row + (dir > 0 ? left : n - 1), n, run, chain);
  }
  return missing;
}
#endif

// The serial chain over n prepared pixels from c: the previous pixel's final vector, moved by
// one pixel along the row, against each prepared value. Writes the results.
template <int32_t dir, typename T>
TOPOGRID_ALWAYS_INLINE void chain_run(cell<T>* c, int32_t n, const pending* in, best_vector& chain) {
  constexpr int32_t ox = -dir;
  int32_t x = chain.x, y = chain.y;
  uint32_t n2 = chain.n2;
  for (int32_t k = 0; k < n; ++k) {
    const pending& p = in[k];
    // |(x + ox, y)|^2 = |(x, y)|^2 + 2 ox x + 1, exact modulo 2^32; meaningless without a vector.
    const uint32_t cn = n2 + 1u + static_cast<uint32_t>(2 * ox * x);
    const uint32_t ck = n2 == UINT32_MAX ? UINT32_MAX : 2u * cn;
    const bool wins = ck < p.key;
    x = wins ? x + ox : p.x;
    y = wins ? y : p.y;
    n2 = wins ? cn : p.n2;
    c[static_cast<ptrdiff_t>(k) * dir].dx =
        static_cast<T>(x);  // |x| < box width <= coord_traits<T>::max_box, or none
    c[static_cast<ptrdiff_t>(k) * dir].dy = static_cast<T>(y);
  }
  chain.x = x;
  chain.y = y;
  chain.n2 = n2;
}

// A sweep with the chain as the only candidate (the second sweep of each row): the pixel's own
// vector is at hand, so there is nothing to prepare ahead and the chain runs straight through.
// On SSE2 hosts in int16 mode the own norms and keys are still prepared ahead, four at a time,
// and the chain left with an add, a compare and selects (sweep_sse2).
template <bool count, int32_t dir, bool wide, typename T>
uint32_t chain_sweep(cell<T>* row, int32_t last) {
#if TOPOGRID_VEDM_SSE2
  if constexpr (sizeof(T) == 2) return sweep_sse2<false, false, count, dir, 0, wide>(row, last, row);
#endif
  constexpr int32_t ox = -dir;
  const T none = coord_traits<T>::none;
  int32_t x = none, y = none;
  uint32_t n2 = UINT32_MAX, missing = 0;
  for (int32_t i = dir > 0 ? 0 : last, k = 0; k <= last; ++k, i += dir) {
    cell<T>* const c = row + i;
    const int32_t own_x = c->dx, own_y = c->dy;
    const bool reached = (c->flags & flag::reached) != 0, has = own_x != none;
    const uint32_t own_n2 = has ? norm2(own_x, own_y) : UINT32_MAX;
    const uint32_t key = reached ? (has ? 2u * own_n2 : UINT32_MAX) : 0u;
    const uint32_t cn = n2 + 1u + static_cast<uint32_t>(2 * ox * x);
    const uint32_t ck = n2 == UINT32_MAX ? UINT32_MAX : 2u * cn;
    const bool wins = ck < key;
    x = wins ? x + ox : own_x;
    y = wins ? y : own_y;
    n2 = wins ? cn : own_n2;
    c->dx = static_cast<T>(x);
    c->dy = static_cast<T>(y);
    if (count) missing += key == UINT32_MAX && n2 == UINT32_MAX;
  }
  return missing;
}

// One sweep along a row of last + 1 pixels, in direction dir (+1 left to right, -1 right to
// left), with another row: candidates, in order, the pixel's own vector, the previous pixel of
// the sweep (offset -dir, 0), then, with has_other, the pixels of the row `other` (offset oy:
// the row above or below) at offsets -1, 0, +1.
template <bool fresh, bool has_other, int32_t dir, int32_t oy, bool wide, typename T>
void sweep(cell<T>* row, int32_t last, const cell<T>* other) {
#if TOPOGRID_VEDM_SSE2
  if constexpr (sizeof(T) == 2) {
    sweep_sse2<fresh, has_other, false, dir, oy, wide>(row, last, other);
    return;
  }
#endif
  pending run[run_length];
  best_vector chain;  // the previous pixel's final vector
  chain.x = chain.y = coord_traits<T>::none;
  chain.n2 = UINT32_MAX;
  for (int32_t done = 0; done <= last;) {
    const int32_t n = last + 1 - done < run_length ? last + 1 - done : run_length;
    const int32_t i0 = dir > 0 ? done : last - done;
    if (done == 0 || done + n > last) {
      prepare<fresh, has_other, true, dir, oy>(row + i0, other + i0, i0, last, n, run);
    } else {
      prepare<fresh, has_other, false, dir, oy>(row + i0, other + i0, i0, last, n, run);
    }
    chain_run<dir>(row + i0, n, run, chain);
    done += n;
  }
}

// The passes of step 4 over the checked workspace.
template <bool wide, typename T>
void passes(workspace<T>& ws) {
  const zone_box& box = ws.box();
  const int32_t last = box.width() - 1;
  // Bounded: every repeat gives at least one of the ws.reached() pixels its first vector.
  for (uint32_t missing_before = ws.reached(), pair = 0;; ++pair) {
    for (int32_t y = box.y0; y <= box.y1; ++y) {
      cell<T>* row = &ws.at(box.x0, y);
      if (pair == 0) {
        if (y > box.y0) {
          sweep<true, true, +1, -1, wide>(row, last, row - ws.width());
        } else {
          sweep<true, false, +1, -1, wide>(row, last, row);
        }
      } else if (y > box.y0) {
        sweep<false, true, +1, -1, wide>(row, last, row - ws.width());
      } else {
        sweep<false, false, +1, -1, wide>(row, last, row);
      }
      chain_sweep<false, -1, wide>(row, last);
    }
    uint32_t missing = 0;
    for (int32_t y = box.y1; y >= box.y0; --y) {
      cell<T>* row = &ws.at(box.x0, y);
      if (y < box.y1) {
        sweep<false, true, -1, 1, wide>(row, last, row + ws.width());
      } else {
        sweep<false, false, -1, 1, wide>(row, last, row);
      }
      missing += chain_sweep<true, +1, wide>(row, last);
    }
    if (missing == 0 || missing == missing_before) break;
    missing_before = missing;
  }
}

#if TOPOGRID_VEDM_AVX2
// The same passes, with every sweep inlined (flatten) and so compiled for AVX2: the SSE2 code
// in three-operand VEX form.
__attribute__((target("avx2"), flatten)) void passes_avx2(workspace<int16_t>& ws) {
  passes<true>(ws);
}

#endif

}  // namespace

template <typename T>
status vector_distance_map(workspace<T>& ws) {
  const status bound = ws.check();
  if (bound != status::ok) return bound;
  if (ws.stage() < 3) return status::not_ready;
#if TOPOGRID_VEDM_AVX2
  if constexpr (sizeof(T) == 2) {
    if (sse2::use_avx2()) {
      passes_avx2(ws);
      detail::state_of(ws).stage = 4;
      return status::ok;
    }
  }
#endif
  passes<false>(ws);
  detail::state_of(ws).stage = 4;
  return status::ok;
}

template status vector_distance_map<int16_t>(workspace<int16_t>&);
template status vector_distance_map<int8_t>(workspace<int8_t>&);

}  // namespace topogrid
