#ifndef TOPOGRID_AVX2_CELLS_H
#define TOPOGRID_AVX2_CELLS_H
// AVX2 helpers for the int16 loops that x86-64 hosts with AVX2 run (simd_available(avx2)): a
// cell's (dx, dy) as one 32-bit lane, eight cells at a time. Included only by the AVX2 variant
// files, which alone are compiled with -mavx2 (cmake/topogrid_variants.cmake).
#include <immintrin.h>

#include "simd/sse2_cells.h"

namespace topogrid {
namespace avx2 {

// 16 bytes from `low` in the low 128-bit lane, 16 from `high` in the high one.
TOPOGRID_ALWAYS_INLINE __m256i load2(const unsigned char* low, const unsigned char* high) {
  return _mm256_inserti128_si256(
      _mm256_castsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(low))),
      _mm_loadu_si128(reinterpret_cast<const __m128i*>(high)), 1);
}

// As u16x8, u32x4 (clang-tidy reports these intrinsics too).
typedef uint16_t u16x16 __attribute__((vector_size(32)));
typedef uint32_t u32x8 __attribute__((vector_size(32)));

TOPOGRID_ALWAYS_INLINE void store8(void* p, __m256i v) {
  _mm256_storeu_si256(static_cast<__m256i*>(p), v);
}

// The (dx, dy) words of the eight cells p[0..7] (the low 128-bit lane holds p[0..3], the high
// one p[4..7]) and with flags_too their flags in the low halves of *flags: per lane, PSHUFB
// picks cells 0..2 (and the flags of 0 and 1) from bytes 0..15 and cell 3 (and the flags of 2
// and 3) from bytes 8..23 of the lane's four cells.
template <bool flags_too>
TOPOGRID_ALWAYS_INLINE __m256i cell_words8(const cell<int16_t>* p, __m256i* flags) {
  const unsigned char* bytes = reinterpret_cast<const unsigned char*>(p);
  const __m256i a = load2(bytes, bytes + 24), b = load2(bytes + 8, bytes + 32);
  const __m256i words_a = _mm256_setr_epi8(0, 1, 2, 3, 6, 7, 8, 9, 12, 13, 14, 15, -1, -1, -1, -1, 0, 1, 2, 3,
                                           6, 7, 8, 9, 12, 13, 14, 15, -1, -1, -1, -1);
  const __m256i words_b = _mm256_setr_epi8(-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 10, 11, 12, 13, -1,
                                           -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 10, 11, 12, 13);
  if (flags_too) {
    const __m256i flags_a = _mm256_setr_epi8(4, 5, -1, -1, 10, 11, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 4,
                                             5, -1, -1, 10, 11, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1);
    const __m256i flags_b = _mm256_setr_epi8(-1, -1, -1, -1, -1, -1, -1, -1, 8, 9, -1, -1, 14, 15, -1, -1, -1,
                                             -1, -1, -1, -1, -1, -1, -1, 8, 9, -1, -1, 14, 15, -1, -1);
    *flags = _mm256_or_si256(_mm256_shuffle_epi8(a, flags_a), _mm256_shuffle_epi8(b, flags_b));
  }
  return _mm256_or_si256(_mm256_shuffle_epi8(a, words_a), _mm256_shuffle_epi8(b, words_b));
}

}  // namespace avx2
}  // namespace topogrid

#endif
