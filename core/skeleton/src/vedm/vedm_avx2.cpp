// Step 4, AVX2 variant (x86-64 hosts whose CPU has AVX2, int16 mode; this file alone is compiled
// with -mavx2, cmake/topogrid_variants.cmake): the column sweeps of vedm_columns.h, with every
// full run whose other-row neighbours all exist prepared eight pixels at a time by the same lane
// code as the SSE2 variant's (prepare_lanes) in 256-bit registers, so the same values. The rest
// is the SSE2 code, compiled here in three-operand VEX form.
#include "simd/avx2_cells.h"
#include "vedm/vedm_columns.h"

namespace topogrid {
namespace detail {
namespace {

using avx2::cell_words8;
using avx2::u16x16;
using avx2::u32x8;

struct lanes8 {
  using v = __m256i;
  static constexpr int32_t width = 8;
  static TOPOGRID_ALWAYS_INLINE v set1(uint32_t x) { return _mm256_set1_epi32(static_cast<int32_t>(x)); }
  static TOPOGRID_ALWAYS_INLINE v zero() { return _mm256_setzero_si256(); }
  static TOPOGRID_ALWAYS_INLINE v and_(v a, v b) { return _mm256_and_si256(a, b); }
  static TOPOGRID_ALWAYS_INLINE v andnot(v a, v b) { return _mm256_andnot_si256(a, b); }
  static TOPOGRID_ALWAYS_INLINE v or_(v a, v b) { return _mm256_or_si256(a, b); }
  static TOPOGRID_ALWAYS_INLINE v xor_(v a, v b) { return _mm256_xor_si256(a, b); }
  static TOPOGRID_ALWAYS_INLINE v eq32(v a, v b) { return _mm256_cmpeq_epi32(a, b); }
  static TOPOGRID_ALWAYS_INLINE v gt32(v a, v b) { return _mm256_cmpgt_epi32(a, b); }
  static TOPOGRID_ALWAYS_INLINE v madd16(v a, v b) { return _mm256_madd_epi16(a, b); }
  template <int bits>
  static TOPOGRID_ALWAYS_INLINE v shr32(v a) { return _mm256_srli_epi32(a, bits); }
  template <int bits>
  static TOPOGRID_ALWAYS_INLINE v shl32(v a) { return _mm256_slli_epi32(a, bits); }
  template <int bits>
  static TOPOGRID_ALWAYS_INLINE v sar32(v a) { return _mm256_srai_epi32(a, bits); }
  // VPBLENDVB: one instruction where SSE2 needs three.
  static TOPOGRID_ALWAYS_INLINE v select(v mask, v when, v otherwise) { return _mm256_blendv_epi8(otherwise, when, mask); }
  static TOPOGRID_ALWAYS_INLINE v add16(v a, v b) { return (v)((u16x16)a + (u16x16)b); }
  static TOPOGRID_ALWAYS_INLINE v add32(v a, v b) { return (v)((u32x8)a + (u32x8)b); }
  static TOPOGRID_ALWAYS_INLINE v sub32(v a, v b) { return (v)((u32x8)a - (u32x8)b); }
  static TOPOGRID_ALWAYS_INLINE void store(uint32_t* p, v x) { _mm256_storeu_si256(reinterpret_cast<v*>(p), x); }
};

struct avx2_runs {
  template <bool fresh, bool has_other, int32_t dir, int32_t oy>
  static TOPOGRID_ALWAYS_INLINE void prepare_full(const cell<int16_t>* c, const cell<int16_t>* other,
                                                  int32_t left, int32_t last,
                                                  vedm_columns::pending_columns& out) {
    if (has_other && (left == 0 || left + vedm_columns::run_length > last)) {
      // a run at the row's end: an other-row neighbour is missing
      vedm_columns::prepare_sse2<fresh, has_other, dir, oy>(c, other, left, last, vedm_columns::run_length, out);
      return;
    }
    for (int32_t j = 0; j < vedm_columns::run_length; j += lanes8::width) {
      __m256i f, u[3];
      const __m256i w = cell_words8<true>(c + j, &f);
      if (has_other) {
        u[0] = cell_words8<false>(other + j - 1, nullptr);
        u[2] = cell_words8<false>(other + j + 1, nullptr);
        u[1] = _mm256_castps_si256(
            _mm256_shuffle_ps(_mm256_castsi256_ps(u[0]), _mm256_castsi256_ps(u[2]), _MM_SHUFFLE(2, 1, 2, 1)));
      }
      vedm_columns::prepare_lanes<lanes8, fresh, has_other, dir, oy>(w, f, u, out, j);
    }
  }
};

}  // namespace

// Every sweep inlined into the passes, as measured fastest (flatten: this file holds nothing else).
__attribute__((flatten)) void vedm_avx2(workspace<int16_t>& ws) {
  vedm_passes<vedm_columns::columns<avx2_runs>>(ws);
}

}  // namespace detail
}  // namespace topogrid
