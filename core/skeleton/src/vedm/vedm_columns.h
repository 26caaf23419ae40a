#ifndef TOPOGRID_VEDM_COLUMNS_H
#define TOPOGRID_VEDM_COLUMNS_H
// The row sweeps of step 4 on x86-64 hosts, int16 mode (the SSE2 and AVX2 variants): the same
// candidates in the same order as the specification (vedm_plain.cpp), so the same vectors.
//
// As in vedm_rows.h, what does not depend on the serial chain along the row is prepared ahead,
// here four pixels at a time with SSE2 (prepare_sse2; the AVX2 variant prepares eight at a time
// where it can, vedm_avx2.cpp): a cell's (dx, dy) is one 32-bit lane, a candidate one PADDW
// and its squared norm one PMADDWD. The chain then runs in the key domain of chain_state, where
// a pixel's serial path is one compare and selects.
#include "simd/sse2_cells.h"
#include "vedm/vedm_passes.h"

namespace topogrid {
namespace detail {
namespace vedm_columns {

using sse2::cell_words;
using sse2::select;
using sse2::u16x8;
using sse2::u32x4;

// Pixels prepared ahead of the chain at a time.
constexpr int32_t run_length = 16;

// The pending values of a run, as arrays (the vector code stores four pixels of one field at a
// time), in column order from the run's leftmost column. With the key and the vector, the
// chain's state when the pixel keeps that value (chain_state).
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
// beats no key (the specification's "no candidate"): that state lasts one pixel, since the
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
constexpr uint32_t none_word = 0x80008000u;  // the cell word of (none, none)

// Four words just stored one by one: assembled from four loads, since one 16-byte load of
// them waits for the stores to retire (no store forwarding).
TOPOGRID_ALWAYS_INLINE __m128i load4(const uint32_t* p) {
  return _mm_set_epi32(static_cast<int32_t>(p[3]), static_cast<int32_t>(p[2]), static_cast<int32_t>(p[1]),
                       static_cast<int32_t>(p[0]));
}

// The other row's words at columns k - 1, k, k + 1 of the four pixels from the cell o (column
// k), which cell_words reads from two loads: o[-1..2] and o[1..4].
TOPOGRID_ALWAYS_INLINE void other_words(const cell<int16_t>* o, __m128i* words) {
  words[0] = cell_words<false>(o - 1, nullptr);
  words[2] = cell_words<false>(o + 1, nullptr);
  words[1] = _mm_castps_si128(
      _mm_shuffle_ps(_mm_castsi128_ps(words[0]), _mm_castsi128_ps(words[2]), _MM_SHUFFLE(2, 1, 2, 1)));
}

// The lane operations the preparation needs, four 32-bit lanes wide (the AVX2 variant has the
// same eight wide), so that one preparation serves both widths.
struct lanes4 {
  using v = __m128i;
  static constexpr int32_t width = 4;
  static TOPOGRID_ALWAYS_INLINE v set1(uint32_t x) { return _mm_set1_epi32(static_cast<int32_t>(x)); }
  static TOPOGRID_ALWAYS_INLINE v zero() { return _mm_setzero_si128(); }
  static TOPOGRID_ALWAYS_INLINE v and_(v a, v b) { return _mm_and_si128(a, b); }
  static TOPOGRID_ALWAYS_INLINE v andnot(v a, v b) { return _mm_andnot_si128(a, b); }
  static TOPOGRID_ALWAYS_INLINE v or_(v a, v b) { return _mm_or_si128(a, b); }
  static TOPOGRID_ALWAYS_INLINE v xor_(v a, v b) { return _mm_xor_si128(a, b); }
  static TOPOGRID_ALWAYS_INLINE v eq32(v a, v b) { return _mm_cmpeq_epi32(a, b); }
  static TOPOGRID_ALWAYS_INLINE v gt32(v a, v b) { return _mm_cmpgt_epi32(a, b); }
  static TOPOGRID_ALWAYS_INLINE v madd16(v a, v b) { return _mm_madd_epi16(a, b); }
  template <int bits>
  static TOPOGRID_ALWAYS_INLINE v shr32(v a) { return _mm_srli_epi32(a, bits); }
  template <int bits>
  static TOPOGRID_ALWAYS_INLINE v shl32(v a) { return _mm_slli_epi32(a, bits); }
  template <int bits>
  static TOPOGRID_ALWAYS_INLINE v sar32(v a) { return _mm_srai_epi32(a, bits); }
  static TOPOGRID_ALWAYS_INLINE v select(v mask, v when, v otherwise) { return sse2::select(mask, when, otherwise); }
  static TOPOGRID_ALWAYS_INLINE v add16(v a, v b) { return (v)((u16x8)a + (u16x8)b); }
  static TOPOGRID_ALWAYS_INLINE v add32(v a, v b) { return (v)((u32x4)a + (u32x4)b); }
  static TOPOGRID_ALWAYS_INLINE v sub32(v a, v b) { return (v)((u32x4)a - (u32x4)b); }
  static TOPOGRID_ALWAYS_INLINE void store(uint32_t* p, v x) { _mm_storeu_si128(reinterpret_cast<v*>(p), x); }
};

// The lanes moved by (ox, oy): dx + ox in the low half, dy + oy in the high half.
template <typename L>
TOPOGRID_ALWAYS_INLINE typename L::v moved(typename L::v words, int32_t ox, int32_t oy) {
  return L::add16(words, L::set1((static_cast<uint32_t>(oy) << 16) | (static_cast<uint32_t>(ox) & 0xFFFFu)));
}

// 2 + 4 ox x for each lane's 4 x (the candidate's increment over the pixel's key), plus `plus`.
template <typename L>
TOPOGRID_ALWAYS_INLINE typename L::v chain_steps(typename L::v four_x, int32_t ox, uint32_t plus) {
  const typename L::v base = L::set1(2u + plus);
  return ox > 0 ? L::add32(base, four_x) : L::sub32(base, four_x);
}

// The prepared values of L::width pixels from their words w, flags f (in the low halves) and the
// other row's words u[0..2] at offsets -1, 0, +1, stored at column j of `out`.
template <typename L, bool fresh, bool has_other, int32_t dir, int32_t oy>
TOPOGRID_ALWAYS_INLINE void prepare_lanes(typename L::v w, typename L::v f, const typename L::v* u,
                                          pending_columns& out, int32_t j) {
  using v = typename L::v;
  const v reached_bit = L::set1(flag::reached), int32_max = L::set1(INT32_MAX);
  const v reached = L::eq32(L::and_(f, reached_bit), reached_bit);
  if (fresh) w = L::select(reached, L::set1(none_word), w);
  // The n2 of each lane, or INT32_MAX without a vector: the compares are signed (SSE2 has no
  // unsigned ones), and every real n2 is below INT32_MAX, so they order as the
  // specification's uint32 norms with UINT32_MAX for none.
  const v none = L::eq32(L::and_(w, L::set1(0xFFFFu)), L::set1(0x8000u));
  v n2 = L::or_(L::andnot(none, L::madd16(w, w)), L::template shr32<1>(none));
  v from_other = L::zero();
  if (has_other) {
    // A candidate from a cell without a vector, (none + ox, none + oy) in wrapping lanes, has
    // both components at least 32767 in size, so its PMADDWD is at least 2 * 32767^2 (and below
    // 2^31); a real one, from the pixel to a seed in the box, at most 2 * 32766^2. So those
    // candidates lose to every real one and need no mask; without a real one the best is none.
    // Every such norm is below INT32_MAX, so the first candidate is the first best as it is.
    v best = moved<L>(u[0], -1, oy);
    v best_n2 = L::madd16(best, best);
    for (int32_t ox = 0; ox <= 1; ++ox) {
      const v c = moved<L>(u[ox + 1], ox, oy);
      const v c_n2 = L::madd16(c, c);
      const v better = L::gt32(best_n2, c_n2);
      best = L::select(better, c, best);
      best_n2 = L::select(better, c_n2, best_n2);
    }
    best_n2 = L::or_(best_n2, L::template shr32<1>(L::gt32(best_n2, L::set1(2u * 32766u * 32766u))));
    from_other = L::and_(reached, L::gt32(n2, best_n2));
    w = L::select(from_other, best, w);
    n2 = L::select(from_other, best_n2, n2);
  }
  const v lacks = L::eq32(n2, int32_max), twice = L::template shl32<1>(n2);
  // key = 2 n2 + 1 where from_other (2 n2 is even), all ones without a vector, 0 if fixed
  const v key = L::or_(L::or_(twice, L::template shr32<31>(from_other)), lacks);
  // 4 dx, sign-extended: dx moved to the high half, then down by 14 (the low bits shift in 0)
  const v four_x = L::template sar32<14>(L::template shl32<16>(w));
  L::store(out.xy + j, L::xor_(w, L::set1(dx_top_bit)));
  L::store(out.key + j, L::and_(key, reached));
  // without a vector the candidate is all ones
  L::store(out.next + j, L::or_(L::add32(twice, chain_steps<L>(four_x, -dir, 0)), lacks));
  L::store(out.next_step + j, chain_steps<L>(four_x, -dir, 4));
}

// The prepared values for n pixels from c (column i, the run's leftmost) to the right, four at
// a time. A run of run_length pixels whose other-row neighbours all exist loads the cells
// straight (cell_words); the others, at most two a row, copy them out one by one. Vectors stay
// within +-32766, so no candidate's PADDW wraps.
template <bool fresh, bool has_other, int32_t dir, int32_t oy>
TOPOGRID_ALWAYS_INLINE void prepare_sse2(const cell<int16_t>* c, const cell<int16_t>* other, int32_t i,
                                         int32_t last, int32_t n, pending_columns& out) {
  const bool straight = n == run_length && (!has_other || (i > 0 && i + n <= last));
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
    prepare_lanes<lanes4, fresh, has_other, dir, oy>(w, f, u, out, j);
  }
}

// The serial chain over the n prepared pixels from c in direction dir (c is the run's
// leftmost pixel when dir > 0, its rightmost otherwise), in the key domain of chain_state: the
// candidate is at hand, so the serial path is the compare. GCC makes branches of the selects
// here; masks instead measured slower.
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

// The preparation of the SSE2 variant: every run four pixels at a time.
struct sse2_runs {
  template <bool fresh, bool has_other, int32_t dir, int32_t oy>
  static TOPOGRID_ALWAYS_INLINE void prepare_full(const cell<int16_t>* c, const cell<int16_t>* other,
                                                  int32_t left, int32_t last, pending_columns& out) {
    prepare_sse2<fresh, has_other, dir, oy>(c, other, left, last, run_length, out);
  }
};

// The sweeps of vedm_passes.h. Runs prepares the full runs (prepare_full: sse2_runs, or the
// AVX2 variant's); the row's shorter last run is always prepared by prepare_sse2.
template <typename Runs>
struct columns {
  template <bool fresh, bool has_other, bool count, int32_t dir, int32_t oy>
  static uint32_t run_sweep(cell<int16_t>* row, int32_t last, const cell<int16_t>* other) {
    pending_columns run;
    chain_state chain;  // no vector: the word of (none, none), dx's top bit flipped
    chain.xy = none_word ^ dx_top_bit;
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
      Runs::template prepare_full<fresh, has_other, dir, oy>(row + left, other + left, left, last, run);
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

  template <bool fresh, bool has_other, int32_t dir, int32_t oy>
  static void sweep(cell<int16_t>* row, int32_t last, const cell<int16_t>* other) {
    run_sweep<fresh, has_other, false, dir, oy>(row, last, other);
  }

  // The own norms and keys are still prepared ahead, four at a time, and the chain left with an
  // add, a compare and selects.
  template <bool count, int32_t dir>
  static uint32_t chain_sweep(cell<int16_t>* row, int32_t last) {
    return run_sweep<false, false, count, dir, 0>(row, last, row);
  }
};

}  // namespace vedm_columns
}  // namespace detail
}  // namespace topogrid

#endif
