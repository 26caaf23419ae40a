// Step 3's SSE2 variant, for x86-64 hosts (SSE2 is their baseline: no flags of its own). The
// span fill of span_fill.h with lanes that find the end of a run of int8 cells 16 at a time,
// write and count int16 cells eight at a time, and prefetch the rows a filled span will scan; the
// fill is compiled twice, with the free test of grids where the unknown value flips it and with
// the single compare of all others. Step 3' is the specification's.
#include <emmintrin.h>

#include "simd/sse2_cells.h"  // sse2::u16x8
#include "wavefront/span_fill.h"

namespace topogrid {
namespace step3 {
namespace {

// Eight int16 cells, 48 bytes, as three 16-byte registers (store_cells).
struct eight_cells {
  __m128i lo, mid, hi;
};

// Eight copies of cell c: dx in the 16-bit lanes 0, 3, 6, .. of the 24, dy and flags after it.
// Built from masks, which the compiler folds into constants where a word is one (a seed, a
// cleared cell, the flags and dy of a filled span).
inline eight_cells eight_of(const cell<int16_t>& c) {
  constexpr int16_t z = 0, m = -1;
  const __m128i dx = _mm_set1_epi16(c.dx), dy = _mm_set1_epi16(c.dy);
  const __m128i f = _mm_set1_epi16(static_cast<int16_t>(c.flags));
  const __m128i m0 = _mm_setr_epi16(m, z, z, m, z, z, m, z), m1 = _mm_setr_epi16(z, m, z, z, m, z, z, m);
  const __m128i m2 = _mm_setr_epi16(z, z, m, z, z, m, z, z);
  const auto lanes = [&](__m128i for_dx, __m128i for_dy, __m128i for_f) {
    return _mm_or_si128(_mm_or_si128(_mm_and_si128(dx, for_dx), _mm_and_si128(dy, for_dy)),
                        _mm_and_si128(f, for_f));
  };
  return {lanes(m0, m1, m2), lanes(m1, m2, m0), lanes(m2, m0, m1)};
}

// Three 16-byte stores of `eight` at c.
TOPOGRID_ALWAYS_INLINE void store_eight(cell<int16_t>* c, const eight_cells& eight) {
  __m128i* const out = reinterpret_cast<__m128i*>(c);
  _mm_storeu_si128(out, eight.lo);
  _mm_storeu_si128(out + 1, eight.mid);
  _mm_storeu_si128(out + 2, eight.hi);
}

// Writes n cells from c on, each `one`. The span fill writes runs of a few dozen cells, once per
// span and per run of seeds, so the pattern is built in registers (fill_cells goes through the
// stack) and the last 48 or 24 bytes overlap the ones before them instead of a loop for the rest.
inline void store_cells(cell<int16_t>* c, int32_t n, const cell<int16_t>& one) {
  const eight_cells eight = eight_of(one);
  if (n >= 8) {
    cell<int16_t>* const last = c + (n - 8);
    for (; c + 8 < last; c += 16) {  // two groups a round: fewer loop instructions per store
      store_eight(c, eight);
      store_eight(c + 8, eight);
    }
    if (c < last) store_eight(c, eight);
    store_eight(last, eight);
  } else if (n >= 4) {  // four cells, 24 bytes, at c and at c + n - 4
    __m128i* const first = reinterpret_cast<__m128i*>(c);
    __m128i* const last = reinterpret_cast<__m128i*>(c + (n - 4));
    _mm_storeu_si128(first, eight.lo);
    _mm_storel_epi64(first + 1, eight.mid);
    _mm_storeu_si128(last, eight.lo);
    _mm_storel_epi64(last + 1, eight.mid);
  } else {
    for (int32_t k = 0; k < n; ++k) c[k] = one;
  }
}

// How many of the n cells from c on are seeds, where every flags word is 0 or seed: their seed
// bits summed eight cells a time in 16-bit lanes (a lane gains at most 3 seeds per group, and a
// run is at most a row of a box, under 32768 cells).
inline int32_t count_seeds(const cell<int16_t>* c, int32_t n) {
  constexpr int16_t z = 0, se = flag::seed;
  const __m128i m0 = _mm_setr_epi16(z, z, se, z, z, se, z, z), m1 = _mm_setr_epi16(se, z, z, se, z, z, se, z);
  const __m128i m2 = _mm_setr_epi16(z, se, z, z, se, z, z, se);
  sse2::u16x8 sum = {0, 0, 0, 0, 0, 0, 0, 0};
  int32_t k = 0;
  for (; k + 8 <= n; k += 8) {
    const __m128i* const in = reinterpret_cast<const __m128i*>(c + k);
    sum += reinterpret_cast<sse2::u16x8>(_mm_and_si128(_mm_loadu_si128(in), m0));
    sum += reinterpret_cast<sse2::u16x8>(_mm_and_si128(_mm_loadu_si128(in + 1), m1));
    sum += reinterpret_cast<sse2::u16x8>(_mm_and_si128(_mm_loadu_si128(in + 2), m2));
  }
  int32_t seeds = 0;
  for (int lane = 0; lane < 8; ++lane) seeds += sum[lane];
  for (; k < n; ++k) seeds += c[k].flags;
  return seeds / flag::seed;
}

// A prefetch of address `at`, an integer (see sse2_lanes::prefetch_row). clang-tidy's concern
// about an integer made a pointer, what the compiler may assume it points to, means nothing to a
// prefetch, which reads and writes nothing.
TOPOGRID_ALWAYS_INLINE void prefetch_at(uintptr_t at) {
  __builtin_prefetch(reinterpret_cast<const void*>(at));  // NOLINT(performance-no-int-to-ptr)
}

// Runs of cells: int16 cells eight at a time; int8 cells in words anywhere (x86 stores them
// unaligned). Per workspace type only, as plain_cells.
template <typename T>
struct sse2_cells {
  static void store(cell<T>* c, int32_t n, const cell<T>& pattern) {
    if constexpr (sizeof(T) == 2) {
      store_cells(c, n, pattern);
    } else {
      plain_cells<T, true>::store(c, n, pattern);
    }
  }

  static uint32_t seed_run(cell<T>* c, int32_t n) {
    if constexpr (sizeof(T) == 2) {
      const uint32_t fresh = static_cast<uint32_t>(n - count_seeds(c, n));
      store_cells(c, n, seed_cell<T>());
      return fresh;
    } else {
      return plain_cells<T, true>::seed_run(c, n);
    }
  }
};

template <typename T, typename V>
struct sse2_lanes : plain_lanes<T, V> {
  sse2_lanes(uintptr_t row_bytes, uintptr_t grid_row_bytes)
      : plain_lanes<T, V>(row_bytes, grid_row_bytes),
        row_bytes_(row_bytes),
        grid_row_bytes_(grid_row_bytes) {}

  static void store(cell<T>* c, int32_t n, const cell<T>& pattern) { sse2_cells<T>::store(c, n, pattern); }
  static uint32_t seed_run(cell<T>* c, int32_t n) { return sse2_cells<T>::seed_run(c, n); }

  // plain_lanes::run_end, 16 int8 cells at a time.
  template <bool occupied>
  static int32_t run_end(const V* cells, int32_t x, int32_t hi, int32_t threshold) {
    int32_t j = x + 1;
    if constexpr (sizeof(V) == 1) {
      if (threshold >= -128 && threshold <= 127) {  // else one answer for every int8 value: the loop
        const __m128i limit = _mm_set1_epi8(static_cast<char>(threshold));
        for (; j + 16 <= hi + 1; j += 16) {
          const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(cells + j));
          const unsigned above =
              static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpgt_epi8(v, limit)));  // one bit a cell
          const unsigned unlike = occupied ? ~above & 0xFFFFu : above;
          if (unlike != 0) return j + __builtin_ctz(unlike) - 1;
        }
      }
    }
    while (j <= hi && (cells[j] > threshold) == occupied) ++j;
    return j - 1;
  }

  // plain_lanes::free_run_start, 16 int8 cells at a time.
  static int32_t free_run_start(const V* cells, int32_t x, int32_t lo, int32_t threshold) {
    int32_t j = x - 1;
    if constexpr (sizeof(V) == 1) {
      if (threshold >= -128 && threshold <= 127) {  // else one answer for every int8 value: the loop
        const __m128i limit = _mm_set1_epi8(static_cast<char>(threshold));
        for (; j - 15 >= lo; j -= 16) {  // cells j - 15 .. j, bit k for cell j - 15 + k
          const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(cells + j - 15));
          const unsigned occupied = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpgt_epi8(v, limit)));
          if (occupied != 0) return j - 15 + (31 - __builtin_clz(occupied)) + 1;
        }
      }
    }
    while (j >= lo && cells[j] <= threshold) --j;
    return j + 1;
  }

  // Popping the span scans its rows above and below, which are rarely in cache by then on a
  // large grid: the fill follows corridors across it. Row y - dir, the one the span was found
  // from, row y + dir and row y + 3 dir: along a corridor the depth first fill pops one row
  // after the other, too soon for a prefetch of the next row only to arrive, and row y + 2 dir
  // was the previous span's y + 3 dir (docs/benchmarks.md has the measurements).
  TOPOGRID_ALWAYS_INLINE void filled(const cell<T>* row, const V* cells, int32_t l, int32_t r,
                                     int32_t dir) const {
    // The first three 64-byte lines of cells from column l - 1 (past them the hardware
    // prefetcher follows the scan), the same columns in each row.
    constexpr int32_t line_cells = 64 / static_cast<int32_t>(sizeof(cell<T>));
    const int32_t from = l > 0 ? l - 1 : l;
    const int32_t more_lines = (min32(r + 1, l + 3 * line_cells) - from) / line_cells;  // 0 .. 3
    // The lines' offsets; a short span prefetches its last line more than once instead of a
    // loop with a branch per line.
    const uintptr_t last = static_cast<uintptr_t>(more_lines) * line_bytes;
    const line_offsets lines{last < line_bytes ? last : line_bytes,
                             last < 2 * line_bytes ? last : 2 * line_bytes, last};
    const uintptr_t at = reinterpret_cast<uintptr_t>(row + from),
                    grid_at = reinterpret_cast<uintptr_t>(cells + l);
    prefetch_row(-dir, at, grid_at, lines);
    prefetch_row(dir, at, grid_at, lines);
    prefetch_row(3 * dir, at, grid_at, lines);
  }

  // Hosts inline a neighbour row's scan at both its calls: one function costs the registers
  // saved around each call.
  static constexpr bool inline_scan = true;

 private:
  // Bytes from a span's first prefetched line to its second, third and fourth (filled).
  struct line_offsets {
    uintptr_t second, third, fourth;
  };
  static constexpr uintptr_t line_bytes = 64 / sizeof(cell<T>) * sizeof(cell<T>);

  // The row `rows` rows from the span's: four lines of cells from address `at` moved by that
  // many rows, and the grid's line at grid_at moved likewise. That row may lie outside the box,
  // or the grid: a prefetch never faults, and the addresses are integers (unsigned, so a move up
  // wraps as it should), where a pointer outside the rows would be undefined. No row test: one
  // prefetch of a row outside the box costs less than the test in every span. It must stay
  // inlined: a called function of prefetches alone looks free of effects to GCC, which drops the call.
  TOPOGRID_ALWAYS_INLINE void prefetch_row(int32_t rows, uintptr_t at, uintptr_t grid_at,
                                           const line_offsets& lines) const {
    const uintptr_t first = at + static_cast<uintptr_t>(rows) * row_bytes_;
    prefetch_at(first);
    prefetch_at(first + lines.second);
    prefetch_at(first + lines.third);
    prefetch_at(first + lines.fourth);
    prefetch_at(grid_at + static_cast<uintptr_t>(rows) * grid_row_bytes_);
  }

  const uintptr_t row_bytes_, grid_row_bytes_;  // from one row to the next
};

}  // namespace

template <typename T>
void clear_box_sse2(workspace<T>& ws) {
  clear_rows<T, sse2_cells<T>>(ws);
}

template <typename T, typename V>
void fill_sse2(const grid_view<V>& grid, const skeleton_params& p, workspace<T>& ws) {
  if (free_test(p.binarize).flips()) {
    span_fill<T, V, sse2_lanes<T, V>, true>(grid, p, ws).run();
  } else {
    span_fill<T, V, sse2_lanes<T, V>, false>(grid, p, ws).run();
  }
}

template void clear_box_sse2<int16_t>(workspace<int16_t>&);
template void clear_box_sse2<int8_t>(workspace<int8_t>&);
template void fill_sse2<int16_t, int8_t>(const grid_view<int8_t>&, const skeleton_params&,
                                         workspace<int16_t>&);
template void fill_sse2<int16_t, int16_t>(const grid_view<int16_t>&, const skeleton_params&,
                                          workspace<int16_t>&);
template void fill_sse2<int8_t, int8_t>(const grid_view<int8_t>&, const skeleton_params&, workspace<int8_t>&);
template void fill_sse2<int8_t, int16_t>(const grid_view<int16_t>&, const skeleton_params&,
                                         workspace<int8_t>&);

}  // namespace step3
}  // namespace topogrid
