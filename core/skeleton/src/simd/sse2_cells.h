#ifndef TOPOGRID_SSE2_CELLS_H
#define TOPOGRID_SSE2_CELLS_H
// SSE2 helpers for the int16 loops on x86-64 hosts (their baseline): lane selects and
// arithmetic, and a cell's (dx, dy) as one 32-bit lane, loaded four cells at a time. Included
// only by the SSE2 and AVX2 variant files (docs/design.md, "How the core is organised").
#include <emmintrin.h>

#include "topogrid/vedm_kernel.h"
#include "topogrid/workspace.h"

namespace topogrid {
namespace sse2 {

// The lanes of `when` where mask, else those of `otherwise`.
TOPOGRID_ALWAYS_INLINE __m128i select(__m128i mask, __m128i when, __m128i otherwise) {
  return _mm_or_si128(_mm_and_si128(mask, when), _mm_andnot_si128(mask, otherwise));
}

// Lane arithmetic as GCC / Clang vector operations, which wrap in unsigned lanes: they compile
// to PADDW, PADDD, PSUBD, and clang-tidy 14 reports those intrinsics without a location (so a
// NOLINT cannot mark them).
typedef uint16_t u16x8 __attribute__((vector_size(16)));
typedef uint32_t u32x4 __attribute__((vector_size(16)));

// The 32-bit lanes a[ia], b[ib] (in lanes 0 and 2), as SHUFPS picks them.
template <int ia, int ib>
TOPOGRID_ALWAYS_INLINE __m128i pick(__m128i a, __m128i b) {
  return _mm_castps_si128(
      _mm_shuffle_ps(_mm_castsi128_ps(a), _mm_castsi128_ps(b), _MM_SHUFFLE(ib, ib, ia, ia)));
}

// Lanes 0 and 2 of a, then of b.
TOPOGRID_ALWAYS_INLINE __m128i even_lanes(__m128i a, __m128i b) {
  return _mm_castps_si128(_mm_shuffle_ps(_mm_castsi128_ps(a), _mm_castsi128_ps(b), _MM_SHUFFLE(2, 0, 2, 0)));
}

// The (dx, dy) words of four cells, and with flags their flags in the low halves of *flags, from
// the 16 bytes a at the first cell, b 8 bytes on, and both moved by 16 bits (a1, b1). Cell k's
// word starts at 16-bit offset 3 k, so it is a 32-bit lane of one of them, and so is its flags
// word.
template <bool flags_too>
TOPOGRID_ALWAYS_INLINE __m128i words_of(__m128i a, __m128i a1, __m128i b, __m128i b1, __m128i* flags) {
  // a: dx0 dy0 | f0 dx1 | dy1 f1 | dx2 dy2    b: dy1 f1 | dx2 dy2 | f2 dx3 | dy3 f3
  if (flags_too) *flags = even_lanes(pick<1, 2>(a, a1), pick<2, 3>(b, b1));
  return even_lanes(pick<0, 1>(a, a1), pick<1, 2>(b, b1));
}

TOPOGRID_ALWAYS_INLINE __m128i load16(const cell<int16_t>* p, int bytes) {
  return _mm_loadu_si128(reinterpret_cast<const __m128i*>(reinterpret_cast<const unsigned char*>(p) + bytes));
}

// The (dx, dy) words of the four cells p[0..3], and with flags their flags, loaded straight from
// those 24 bytes (two overlapping loads, bytes 0..15 and 8..23, each also moved by 16 bits with
// PSRLDQ: SSE2 has no byte shuffle, and copying the words out one by one costs about six
// instructions a pixel).
template <bool flags_too>
TOPOGRID_ALWAYS_INLINE __m128i cell_words(const cell<int16_t>* p, __m128i* flags) {
  const __m128i a = load16(p, 0), b = load16(p, 8);
  const __m128i a1 = _mm_srli_si128(a, 2), b1 = _mm_srli_si128(b, 2);
  return words_of<flags_too>(a, a1, b, b1, flags);
}

// The words of p[0..3] from four loads instead (a1 and b1 from memory, reaching two bytes past
// p[3]), where those bytes exist: no shifts, and no copies for them.
TOPOGRID_ALWAYS_INLINE __m128i cell_words_reaching_past(const cell<int16_t>* p) {
  return words_of<false>(load16(p, 0), load16(p, 2), load16(p, 8), load16(p, 10), nullptr);
}

}  // namespace sse2
}  // namespace topogrid

#endif
