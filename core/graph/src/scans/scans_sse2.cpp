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
namespace {

struct block_masks {
  __m128i m0, m1, m2;
};

// The cells of the block at c that carry one of the bits (bit k: cell k).
inline uint32_t block_hits(const cell<int16_t>* c, const block_masks& m) {
  const __m128i* p = reinterpret_cast<const __m128i*>(c);
  const __m128i any = _mm_or_si128(
      _mm_or_si128(_mm_and_si128(_mm_loadu_si128(p), m.m0), _mm_and_si128(_mm_loadu_si128(p + 1), m.m1)),
      _mm_and_si128(_mm_loadu_si128(p + 2), m.m2));
  const uint32_t zero_bytes =
      static_cast<uint32_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(any, _mm_setzero_si128())));
  if (zero_bytes == 0xFFFFu) return 0;  // the odd bytes are masked to 0: all 16 are, no cell has a bit
  const uint32_t found = ~zero_bytes & 0x5555u;
  return sse2_scan_cells.cells[(found | found >> 7) & 0xFFu];
}

}  // namespace

int32_t sse2_chunk_hits(const cell<int16_t>* row, int32_t x, int32_t x1, uint8_t bits, uint32_t* hits) {
  static_assert(sizeof(cell<int16_t>) == 6 && offsetof(cell<int16_t>, flags) == 4, "int16 cell layout");
  static_assert(scan_chunk_cells % 32 == 0, "a chunk fills whole words of hits");
  const int32_t left = (x1 + 1 - x) / 8 * 8;
  const int32_t n = left < scan_chunk_cells ? left : scan_chunk_cells;
  const char b = static_cast<char>(bits);
  const block_masks m = {_mm_setr_epi8(0, 0, 0, 0, b, 0, 0, 0, 0, 0, b, 0, 0, 0, 0, 0),
                         _mm_setr_epi8(b, 0, 0, 0, 0, 0, b, 0, 0, 0, 0, 0, b, 0, 0, 0),
                         _mm_setr_epi8(0, 0, b, 0, 0, 0, 0, 0, b, 0, 0, 0, 0, 0, b, 0)};
  const cell<int16_t>* c = row + x;
  // Four blocks to a word, the word built in a register and stored once.
  int32_t w = 0;
  for (; 32 * w + 32 <= n; ++w, c += 32)
    hits[w] = block_hits(c, m) | block_hits(c + 8, m) << 8 | block_hits(c + 16, m) << 16 |
              block_hits(c + 24, m) << 24;
  if (32 * w < n) {
    uint32_t word = 0;
    for (int32_t k = 0; 32 * w + 8 * k < n; ++k) word |= block_hits(c + static_cast<ptrdiff_t>(8 * k), m) << (8 * k);
    hits[w] = word;
  }
  return n;
}

}  // namespace graph_detail
}  // namespace topogrid
