// The SSE2 variant of the graph module's scans (scans/variants.h states what it returns): eight
// int16 cells per step, their flags' low bytes masked and compared in one 16-byte register.
// Compiled only where cmake/topogrid_variants.cmake holds the SSE2 level (x86-64, whose
// baseline it is: no compile option of its own).
#include <emmintrin.h>
#include <stddef.h>
#include <stdint.h>

#include "variants.h"

namespace topogrid {
namespace graph_detail {
namespace {

// The cells (bit k: cell k of eight) whose bytes of the or-ed vector below are nonzero, for
// v = those even bytes folded into 8 bits: bit j of v is byte j for even j, byte 7 + j for odd j.
struct sse2_scan_table {
  uint8_t cells[256];
  constexpr sse2_scan_table() : cells() {
    constexpr uint8_t cell_at_even[8] = {2, 5, 0, 3, 6, 1, 4, 7};  // byte 2i holds cell cell_at_even[i]
    for (uint32_t v = 0; v < 256; ++v) {
      uint32_t m = 0;
      for (uint32_t j = 0; j < 8; ++j)
        if ((v >> j) & 1u) m |= 1u << cell_at_even[(j % 2u == 0u ? j : 7u + j) / 2u];
      cells[v] = static_cast<uint8_t>(m);
    }
  }
};
constexpr sse2_scan_table sse2_scan_cells{};

}  // namespace

// Cell k of 48 bytes keeps its flags' low byte at byte 6k + 4: bytes 4 and 10 of the first 16,
// 0, 6 and 12 of the next, 2, 8 and 14 of the last, so the three masked there and or-ed hold the
// eight at distinct even bytes.
int32_t sse2_next_block(const cell<int16_t>* row, int32_t x, int32_t x1, uint8_t bits, uint32_t& cells) {
  static_assert(sizeof(cell<int16_t>) == 6 && offsetof(cell<int16_t>, flags) == 4, "int16 cell layout");
  const char b = static_cast<char>(bits);
  const __m128i m0 = _mm_setr_epi8(0, 0, 0, 0, b, 0, 0, 0, 0, 0, b, 0, 0, 0, 0, 0);
  const __m128i m1 = _mm_setr_epi8(b, 0, 0, 0, 0, 0, b, 0, 0, 0, 0, 0, b, 0, 0, 0);
  const __m128i m2 = _mm_setr_epi8(0, 0, b, 0, 0, 0, 0, 0, b, 0, 0, 0, 0, 0, b, 0);
  const __m128i zero = _mm_setzero_si128();
  for (; x + 7 <= x1; x += 8) {
    const __m128i* p = reinterpret_cast<const __m128i*>(row + x);
    const __m128i any = _mm_or_si128(
        _mm_or_si128(_mm_and_si128(_mm_loadu_si128(p), m0), _mm_and_si128(_mm_loadu_si128(p + 1), m1)),
        _mm_and_si128(_mm_loadu_si128(p + 2), m2));
    const uint32_t hits = ~static_cast<uint32_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(any, zero))) & 0x5555u;
    if (hits == 0) continue;
    cells = sse2_scan_cells.cells[(hits | hits >> 7) & 0xFFu];
    return x;
  }
  cells = 0;
  return x;
}

}  // namespace graph_detail
}  // namespace topogrid
