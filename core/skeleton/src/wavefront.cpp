// Step 3 (wavefront) and step 3' (every occupied pixel a seed).
#include "topogrid/detail/workspace_access.h"
#include "topogrid/steps.h"
#include "topogrid/vedm_kernel.h"  // TOPOGRID_ALWAYS_INLINE

// x86 hosts find the end of a run of free or occupied cells 16 int8 cells at a time with SSE2
// (run_end), and write and count int16 cells eight at a time (store_cells, count_seeds); every
// other target, int16 grids and int8 cells use the plain loops.
#if defined(__SSE2__)
#include <emmintrin.h>
#define TOPOGRID_WAVEFRONT_SSE2 1
#else
#define TOPOGRID_WAVEFRONT_SSE2 0
#endif

namespace topogrid {
namespace {

inline int32_t max32(int32_t a, int32_t b) {
  return a > b ? a : b;
}
inline int32_t min32(int32_t a, int32_t b) {
  return a < b ? a : b;
}

// Cells are cleared and filled 12 bytes at a time, as three words of a pattern of cells held in
// registers (cells are 6 or 3 bytes): three word stores instead of three narrow stores per
// cell. Aligned words from a 4-byte boundary on, so that targets without unaligned stores
// (Cortex-M0+, RV32) do not fall back to bytes; x86 stores words anywhere, and its compiler
// then merges the copies into wider stores.
#if defined(__x86_64__) || defined(__i386__)
constexpr bool unaligned_words = true;
#else
constexpr bool unaligned_words = false;
#endif

// Hosts prefetch the rows a filled span will scan (span_fill::prefetch_row): their grids outgrow
// the caches. The microcontrollers' zones fit in their memory, which has no cache to fill
// (Cortex-M0+/M4, RV32) or a small one; a prefetch there is an instruction for nothing.
#if defined(__x86_64__) || defined(__i386__) || defined(__aarch64__)
#define TOPOGRID_WAVEFRONT_HOST 1
#else
#define TOPOGRID_WAVEFRONT_HOST 0
#endif
constexpr bool prefetch_rows = TOPOGRID_WAVEFRONT_HOST;

// Hosts inline a neighbour row's scan at both its calls (span_fill::run): as one function it
// costs the maze about 7% more instructions in step 3, for the registers saved around each call.
// The microcontrollers keep one copy, which halves the code of step 3.
#if TOPOGRID_WAVEFRONT_HOST
#define TOPOGRID_WAVEFRONT_SCAN_INLINE TOPOGRID_ALWAYS_INLINE
#else
#define TOPOGRID_WAVEFRONT_SCAN_INLINE
#endif

// Hosts compile the span fill twice, with the free test of grids where the unknown value flips
// it and with the single compare of all others (span_fill's `flips`); the microcontrollers keep
// one copy of the code, the general one.
constexpr bool specialize_free_test = prefetch_rows;

// Writes `pattern` into every cell of [c, stop): 12 bytes at a time as three words held in
// registers (see above).
template <typename T>
void fill_cells(cell<T>* c, cell<T>* const stop, const cell<T>& pattern) {
  constexpr int32_t group = 12 / static_cast<int32_t>(sizeof(cell<T>));
  static_assert(group * sizeof(cell<T>) == 12, "two int16 cells or four int8 cells");
  cell<T> cells[group];
  for (cell<T>& each : cells) each = pattern;
  uint32_t w0, w1, w2;  // builtins: -ffreestanding
  __builtin_memcpy(&w0, reinterpret_cast<const unsigned char*>(cells), 4);
  __builtin_memcpy(&w1, reinterpret_cast<const unsigned char*>(cells) + 4, 4);
  __builtin_memcpy(&w2, reinterpret_cast<const unsigned char*>(cells) + 8, 4);
  // At most one int16 cell (2-byte aligned) or three int8 cells up to the boundary.
  while (!unaligned_words && c != stop && (reinterpret_cast<uintptr_t>(c) & 3u) != 0) *c++ = pattern;
  for (cell<T>* const end = c + (stop - c) / group * group; c != end; c += group) {
    unsigned char* bytes = unaligned_words ? reinterpret_cast<unsigned char*>(c)
                                           : static_cast<unsigned char*>(__builtin_assume_aligned(c, 4));
    __builtin_memcpy(bytes, &w0, 4);
    __builtin_memcpy(bytes + 4, &w1, 4);
    __builtin_memcpy(bytes + 8, &w2, 4);
  }
  while (c != stop) *c++ = pattern;
}

#if TOPOGRID_WAVEFRONT_SSE2
// Eight int16 cells, 48 bytes, as three 16-byte registers (store_cells).
struct eight_cells {
  __m128i lo, mid, hi;
};

// Cells (dx, none, reached), the rest of a filled span (span_fill::fill_span): dx in the 16-bit
// lanes 0, 3, 6, .. of the 24 (the masks), none and reached between them.
inline eight_cells filled_cells(int16_t dx) {
  constexpr int16_t z = 0, no = coord_traits<int16_t>::none, re = flag::reached, m = -1;
  const __m128i d = _mm_set1_epi16(dx);
  return {_mm_or_si128(_mm_and_si128(d, _mm_setr_epi16(m, z, z, m, z, z, m, z)),
                       _mm_setr_epi16(z, no, re, z, no, re, z, no)),
          _mm_or_si128(_mm_and_si128(d, _mm_setr_epi16(z, m, z, z, m, z, z, m)),
                       _mm_setr_epi16(re, z, no, re, z, no, re, z)),
          _mm_or_si128(_mm_and_si128(d, _mm_setr_epi16(z, z, m, z, z, m, z, z)),
                       _mm_setr_epi16(no, re, z, no, re, z, no, re))};
}

// Seeds (0, 0, seed).
inline eight_cells seed_cells() {
  constexpr int16_t z = 0, se = flag::seed;
  return {_mm_setr_epi16(z, z, se, z, z, se, z, z), _mm_setr_epi16(se, z, z, se, z, z, se, z),
          _mm_setr_epi16(z, se, z, z, se, z, z, se)};
}

// Cleared cells (none, none, 0), as clear_box leaves the box.
inline eight_cells cleared_cells() {
  constexpr int16_t no = coord_traits<int16_t>::none, z = 0;
  return {_mm_setr_epi16(no, no, z, no, no, z, no, no), _mm_setr_epi16(z, no, no, z, no, no, z, no),
          _mm_setr_epi16(no, z, no, no, z, no, no, z)};
}

// Writes n cells from c on, each `one`, whose eight copies are `eight`. The span fill writes
// runs of a few dozen cells, once per span and per run of seeds, so the pattern is built in
// registers (fill_cells goes through the stack) and the last 48 or 24 bytes overlap the ones
// before them instead of a loop for the rest.
inline void store_cells(cell<int16_t>* c, int32_t n, const eight_cells& eight, const cell<int16_t>& one) {
  if (n >= 8) {
    cell<int16_t>* const last = c + (n - 8);
    for (; c + 8 < last; c += 16) {  // two groups a round: fewer loop instructions per store
      __m128i* const out = reinterpret_cast<__m128i*>(c);
      _mm_storeu_si128(out, eight.lo);
      _mm_storeu_si128(out + 1, eight.mid);
      _mm_storeu_si128(out + 2, eight.hi);
      _mm_storeu_si128(out + 3, eight.lo);
      _mm_storeu_si128(out + 4, eight.mid);
      _mm_storeu_si128(out + 5, eight.hi);
    }
    if (c < last) {
      __m128i* const out = reinterpret_cast<__m128i*>(c);
      _mm_storeu_si128(out, eight.lo);
      _mm_storeu_si128(out + 1, eight.mid);
      _mm_storeu_si128(out + 2, eight.hi);
    }
    __m128i* const out = reinterpret_cast<__m128i*>(last);
    _mm_storeu_si128(out, eight.lo);
    _mm_storeu_si128(out + 1, eight.mid);
    _mm_storeu_si128(out + 2, eight.hi);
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

typedef uint16_t u16x8 __attribute__((vector_size(16)));  // lane adds (see sse2_cells.h)

// How many of the n cells from c on are seeds, where every flags word is 0 or seed: their seed
// bits summed eight cells a time in 16-bit lanes (a lane gains at most 3 seeds per group, and a
// run is at most a row of a box, under 32768 cells).
inline int32_t count_seeds(const cell<int16_t>* c, int32_t n) {
  constexpr int16_t z = 0, se = flag::seed;
  const __m128i m0 = _mm_setr_epi16(z, z, se, z, z, se, z, z), m1 = _mm_setr_epi16(se, z, z, se, z, z, se, z);
  const __m128i m2 = _mm_setr_epi16(z, se, z, z, se, z, z, se);
  u16x8 sum = {0, 0, 0, 0, 0, 0, 0, 0};
  int32_t k = 0;
  for (; k + 8 <= n; k += 8) {
    const __m128i* const in = reinterpret_cast<const __m128i*>(c + k);
    sum += reinterpret_cast<u16x8>(_mm_and_si128(_mm_loadu_si128(in), m0));
    sum += reinterpret_cast<u16x8>(_mm_and_si128(_mm_loadu_si128(in + 1), m1));
    sum += reinterpret_cast<u16x8>(_mm_and_si128(_mm_loadu_si128(in + 2), m2));
  }
  int32_t seeds = 0;
  for (int lane = 0; lane < 8; ++lane) seeds += sum[lane];
  for (; k < n; ++k) seeds += c[k].flags;
  return seeds / flag::seed;
}
#endif

template <typename T>
void clear_box(workspace<T>& ws) {
  cell<T> cleared;
  cleared.dx = coord_traits<T>::none;
  cleared.dy = coord_traits<T>::none;
  cleared.flags = 0;
  for (int32_t y = ws.box().y0; y <= ws.box().y1; ++y) {
    cell<T>* c = &ws.at(ws.box().x0, y);
#if TOPOGRID_WAVEFRONT_SSE2
    if constexpr (sizeof(T) == 2) {
      store_cells(c, ws.box().width(), cleared_cells(), cleared);
    } else
#endif
    {
      fill_cells(c, c + ws.box().width(), cleared);
    }
  }
}

// The last column of the run of cells like the one at column x, up to hi: free ones (<= threshold)
// when `occupied` is false, else occupied ones (free_test without a flip).
template <bool occupied, typename V>
inline int32_t run_end(const V* cells, int32_t x, int32_t hi, int32_t threshold) {
  int32_t j = x + 1;
#if TOPOGRID_WAVEFRONT_SSE2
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
#endif
  while (j <= hi && (cells[j] > threshold) == occupied) ++j;
  return j - 1;
}

// The first column of the run of free cells (<= threshold) that holds column x (free), down to lo:
// run_end<false> to the left.
template <typename V>
inline int32_t free_run_start(const V* cells, int32_t x, int32_t lo, int32_t threshold) {
  int32_t j = x - 1;
#if TOPOGRID_WAVEFRONT_SSE2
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
#endif
  while (j >= lo && cells[j] <= threshold) --j;
  return j + 1;
}

template <typename T>
inline void mark_seed(cell<T>& c, uint32_t& seeds) {
  c.flags = static_cast<typename coord_traits<T>::flags_type>(c.flags | flag::seed);
  c.dx = 0;
  c.dy = 0;
  ++seeds;
}

// floor(sqrt(v)) for v >= 0, bit by bit (no float in the core).
inline int32_t isqrt(int32_t v) {
  uint32_t x = static_cast<uint32_t>(v), root = 0;
  for (uint32_t bit = 1u << 30; bit != 0; bit >>= 2) {
    if (x >= root + bit) {
      x -= root + bit;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
  }
  return static_cast<int32_t>(root);
}

// The columns of each row inside the range disk, clipped to the box.
class range_disk {
 public:
  range_disk(const skeleton_params& p, const zone_box& box)
      : ox_(p.origin_x), oy_(p.origin_y), r2_(p.range_px * p.range_px), box_(box), whole_rows_(holds_box()) {}

  // lo > hi when the row has none. The span fill asks for rows y - 1 and y + 1 around the rows
  // it pops, so the last answers are kept, one per row modulo 4 (distinct for three
  // consecutive rows), and the square root is taken about once per row.
  void columns(int32_t y, int32_t& lo, int32_t& hi) {
    if (whole_rows_) {
      lo = box_.x0;
      hi = box_.x1;
      return;
    }
    const uint32_t k = static_cast<uint32_t>(y) & 3u;
    if (row_[k] != y) {
      row_[k] = y;
      const int32_t ddy = y - oy_, rest = r2_ - ddy * ddy;
      const int32_t half = rest < 0 ? -1 : isqrt(rest);  // no columns: lo > hi
      lo_[k] = rest < 0 ? box_.x1 + 1 : max32(ox_ - half, box_.x0);
      hi_[k] = rest < 0 ? box_.x0 - 1 : min32(ox_ + half, box_.x1);
    }
    lo = lo_[k];
    hi = hi_[k];
  }

 private:
  // True when the disk holds the whole box (the range covers the grid, as by default): then
  // every row's columns are the box's, with no square root per row.
  bool holds_box() const {
    const uint32_t fx = static_cast<uint32_t>(max32(ox_ - box_.x0, box_.x1 - ox_));
    const uint32_t fy = static_cast<uint32_t>(max32(oy_ - box_.y0, box_.y1 - oy_));
    return fx * fx + fy * fy <= static_cast<uint32_t>(r2_);  // both sides below 2^31
  }

  int32_t ox_, oy_, r2_;
  zone_box box_;
  bool whole_rows_;
  int32_t row_[4] = {-1, -1, -1, -1};  // rows are >= 0
  int32_t lo_[4] = {0, 0, 0, 0};
  int32_t hi_[4] = {0, 0, 0, 0};
};

// Step 2's test as one compare and one equality: free when v <= threshold, except that the
// unknown value flips that answer when its policy disagrees with the threshold (flip_ then
// holds it; otherwise a value no cell has). Same answers as is_occupied for every cell value.
class free_test {
 public:
  explicit free_test(const binarize_params& b)
      : threshold_(b.threshold),
        flip_(b.has_unknown && (b.unknown == unknown_policy::occupied) != (b.unknown_value > b.threshold)
                  ? b.unknown_value
                  : INT32_MIN) {}
  bool operator()(int32_t v) const { return (v <= threshold_) != (v == flip_); }
  bool flips() const { return flip_ != INT32_MIN; }
  int32_t threshold() const { return threshold_; }

 private:
  int32_t threshold_;
  int32_t flip_;
};

// Step 3 as a span flood fill. The reached set is the 4-connected free component of the origin
// inside the range disk, which does not depend on the order of the visits; filling whole
// spans reads and writes the rows in raster order, where a breadth-first FIFO in L1 rings hops
// between rows at every pixel.
//
// A span is a maximal run of free, in-range pixels of one row. Spans are filled whole, so a
// row's reached pixels are always whole spans: a free, in-range pixel that is not reached
// starts a span nobody has filled. Filled spans wait on a stack linked through the dx, dy words
// of their leftmost pixel (relative to the box, so the link fits in T), one link per span: no
// queue beyond the three integers per pixel. Every other pixel of the span holds its last
// column (relative to the box) in dx, so that neither popping a span nor meeting a filled one
// in a neighbour row scans for its end; a span of one pixel stores its link's y as -1 - y
// instead (the bottom of the stack has dx none and its dy carries only that sign). Popping a span marks
// the pixels just before and after it as seeds (if occupied) and scans the rows above and below it (one
// column wider on each side, for the diagonal neighbours) once: it fills the spans it finds there and
// marks the occupied pixels as seeds, which are thereby exactly the occupied 8-neighbours of reached
// pixels. Every filled span is popped, so a scan leaves the pixels just before and after a filled span
// to that span's pop; marking a seed sooner or later changes neither it nor the count, and the order of
// the fills, which sets the links, stays that of the free pixels met.
//
// `flips`: whether the grid's unknown value may flip the free test (free_test::flips); without
// it, a pixel is free when its value is <= the threshold, one compare.
template <typename T, typename V, bool flips>
class span_fill {
 public:
  span_fill(const grid_view<V>& grid, const skeleton_params& p, workspace<T>& ws)
      : p_(p),
        ws_(ws),
        free_(p.binarize),
        disk_(p, ws.box()),
        box_(ws.box()),
        grid_cells_(grid.cells),
        stride_(grid.stride ? grid.stride : grid.width),
        cells_(ws.data()),
        width_(static_cast<size_t>(ws.width())),
        row_bytes_(width_ * sizeof(cell<T>)),
        grid_row_bytes_(static_cast<uintptr_t>(stride_) * sizeof(V)) {}

  void run() {
    int32_t lo = 0, hi = 0;
    disk_.columns(p_.origin_y, lo, hi);
    fill_span(p_.origin_x, p_.origin_y, row_at(p_.origin_y), grid_row(p_.origin_y), lo, hi, -1);
    const int32_t x0 = box_.x0, y0 = box_.y0;
    while (has_top_) {
      const int32_t y = top_y_, a = top_x_;
      cell<T>* row = row_at(y);
      const int32_t link_x = row[a].dx, link_y = row[a].dy;
      const int32_t b = link_y < 0 ? a : x0 + row[a + 1].dx;
      has_top_ = link_x != coord_traits<T>::none;
      top_x_ = x0 + link_x;
      top_y_ = y0 + (link_y < 0 ? -1 - link_y : link_y);
      const V* cells = grid_row(y);
      if (a > x0) seed_if_occupied(row[a - 1], cells[a - 1]);
      if (b < box_.x1) seed_if_occupied(row[b + 1], cells[b + 1]);
      if (y > y0) scan_neighbour_row(y - 1, row - width_, cells - stride_, a, b, -1);
      if (y < box_.y1) scan_neighbour_row(y + 1, row + width_, cells + stride_, a, b, 1);
    }
    detail::state_of(ws_).reached += reached_;
    detail::state_of(ws_).seeds += seeds_;
  }

 private:
  bool is_free(int32_t v) const { return flips ? free_(v) : v <= free_.threshold(); }
  const V* grid_row(int32_t y) const { return grid_cells_ + y * stride_; }
  cell<T>* row_at(int32_t y) const { return cells_ + static_cast<size_t>(y) * width_; }

  void seed_if_occupied(cell<T>& c, V v) {
    if (!(c.flags & (flag::reached | flag::seed)) && !is_free(v)) mark_seed(c, seeds_);
  }

  // Fills the span of row y (its cells `row`, its grid values `cells`) through the free, unreached
  // pixel x (lo <= x <= hi) and pushes it. Returns its last column. dir (-1 or 1): the span was
  // found from row y - dir (the origin's: -1).
  int32_t fill_span(int32_t x, int32_t y, cell<T>* row, const V* cells, int32_t lo, int32_t hi, int32_t dir) {
    int32_t l = x;
    if (flips && free_.flips()) {
      while (l > lo && free_(cells[l - 1])) --l;
    } else if (l > lo && cells[l - 1] <= free_.threshold()) {  // rare on the maze, long on open maps
      l = free_run_start(cells, l - 1, lo, free_.threshold());
    }
    int32_t r = x;
    if (flips && free_.flips()) {
      while (r < hi && is_free(cells[r + 1])) ++r;
    } else {
      r = run_end<false>(cells, x, hi, free_.threshold());  // the common case: one compare per pixel
    }
    reached_ += static_cast<uint32_t>(r - l + 1);
    // The link to the span below it on the stack (none: the bottom), relative to the box.
    const int32_t link_y = has_top_ ? top_y_ - box_.y0 : 0;
    row[l].flags = flag::reached;
    row[l].dx = has_top_ ? static_cast<T>(top_x_ - box_.x0) : coord_traits<T>::none;
    row[l].dy = static_cast<T>(r > l ? link_y : -1 - link_y);
    // The rest of the span: reached, its last column in dx, dy as clear_box left it (nothing
    // writes a free pixel before its span is filled).
    cell<T> filled;
    filled.dx = static_cast<T>(r - box_.x0);
    filled.dy = coord_traits<T>::none;
    filled.flags = flag::reached;
#if TOPOGRID_WAVEFRONT_SSE2
    if constexpr (sizeof(T) == 2) {
      store_cells(row + l + 1, r - l, filled_cells(filled.dx), filled);
    } else
#endif
    {
      fill_cells(row + l + 1, row + r + 1, filled);
    }
    // Popping the span scans its rows above and below, which are rarely in cache by then on
    // a large grid: the fill follows corridors across it. Row y - dir, the one the span was
    // found from, row y + dir and row y + 3 dir: along a corridor the depth first fill pops one
    // row after the other, too soon for a prefetch of the next row only to arrive, and row
    // y + 2 dir was the previous span's y + 3 dir (step 3 on the 4000x4000 maze: rows y - 1,
    // y + 1 only cost about a fifth less than no prefetch, these about a fifth less again).
    if (prefetch_rows) {
      // The first three 64-byte lines of cells from column l - 1 (past them the hardware
      // prefetcher follows the scan), the same columns in each row.
      constexpr int32_t line_cells = 64 / static_cast<int32_t>(sizeof(cell<T>));
      const int32_t from = l > 0 ? l - 1 : l;
      const int32_t more_lines = (min32(r + 1, l + 3 * line_cells) - from) / line_cells;  // 0 .. 3
      // The lines' offsets; a short span prefetches its last line more than once instead of
      // a loop with a branch per line.
      const uintptr_t last = static_cast<uintptr_t>(more_lines) * line_bytes;
      const line_offsets lines{last < line_bytes ? last : line_bytes,
                               last < 2 * line_bytes ? last : 2 * line_bytes, last};
      const uintptr_t at = reinterpret_cast<uintptr_t>(row + from),
                      grid_at = reinterpret_cast<uintptr_t>(cells + l);
      prefetch_row(-dir, at, grid_at, lines);
      prefetch_row(dir, at, grid_at, lines);
      prefetch_row(3 * dir, at, grid_at, lines);
    }
    has_top_ = true;
    top_x_ = l;
    top_y_ = y;
    return r;
  }

  // Bytes from a span's first prefetched line to its second, third and fourth (fill_span).
  struct line_offsets {
    uintptr_t second, third, fourth;
  };
  static constexpr uintptr_t line_bytes = 64 / sizeof(cell<T>) * sizeof(cell<T>);

  // A prefetch of address `at`, an integer (see prefetch_row). clang-tidy's concern about an
  // integer made a pointer, what the compiler may assume it points to, means nothing to a
  // prefetch, which reads and writes nothing.
  static TOPOGRID_ALWAYS_INLINE void prefetch_at(uintptr_t at) {
    __builtin_prefetch(reinterpret_cast<const void*>(at));  // NOLINT(performance-no-int-to-ptr)
  }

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

  // The last column of the filled span that holds pixel x of `row`.
  int32_t span_end(const cell<T>* row, int32_t x) const {
    const bool leftmost = x == box_.x0 || !(row[x - 1].flags & flag::reached);
    if (!leftmost) return box_.x0 + row[x].dx;
    return row[x].dy < 0 ? x : box_.x0 + row[x + 1].dx;
  }

  // Marks the run of occupied pixels of a row from column x (occupied, not a seed) on, up to x1,
  // as seeds and returns its last column. Occupied pixels are never reached, so their flags are
  // 0 or seed (found from another row already: not counted again), and a seed holds (0, 0).
  int32_t seed_run(cell<T>* row, const V* cells, int32_t x, int32_t x1) {
    int32_t e = x;
    if (x == x1 || is_free(cells[x + 1])) {
      // e == x
    } else if (flips && free_.flips()) {
      while (e < x1 && !is_free(cells[e + 1])) ++e;
    } else {
      e = run_end<true>(cells, x, x1, free_.threshold());
    }
    if (e == x) {  // the most common run: the pixel next to a span's end
      mark_seed(row[x], seeds_);
      return x;
    }
    cell<T> seed;
    seed.dx = 0;
    seed.dy = 0;
    seed.flags = flag::seed;
#if TOPOGRID_WAVEFRONT_SSE2
    if constexpr (sizeof(T) == 2) {
      seeds_ += static_cast<uint32_t>(e - x + 1 - count_seeds(row + x, e - x + 1));
      store_cells(row + x, e - x + 1, seed_cells(), seed);
    } else
#endif
    {
      uint32_t fresh = 0;
      for (int32_t k = x; k <= e; ++k) fresh += row[k].flags == 0 ? 1u : 0u;
      seeds_ += fresh;
      fill_cells(row + x, row + e + 1, seed);
    }
    return e;
  }

  // Row ny (its cells `row`, its grid values `cells`) next to the span [a, b]: fills the spans
  // that touch it from above or below and marks the occupied pixels next to it (columns a - 1
  // .. b + 1) as seeds. A span met there that is filled already (the one this span was found
  // from, often) is skipped whole, with the pixels next to it (see above).
  TOPOGRID_WAVEFRONT_SCAN_INLINE void scan_neighbour_row(int32_t ny, cell<T>* row, const V* cells, int32_t a,
                                                         int32_t b, int32_t dir) {
    const int32_t x1 = b < box_.x1 ? b + 1 : b;
    int32_t x0 = a;
    if (row[a].flags & flag::reached) {
      // Pixel a - 1 is then in that span or next to it, its pop's (run), as is the pixel after
      // it. The common case along a corridor: the span reaches past b, nothing to scan.
      x0 = span_end(row, a) + 2;
      if (x0 > x1) return;
    }
    int32_t lo = 0, hi = 0;
    disk_.columns(ny, lo, hi);
    if (x0 == a) {
      if (a >= lo && a <= hi && is_free(cells[a])) {
        // Pixel a starts a span: a - 1 is then likewise that span's. The other common case along
        // a corridor: the span filled reaches past b.
        x0 = fill_span(a, ny, row, cells, lo, hi, dir) + 2;
        if (x0 > x1) return;
      } else if (a > box_.x0) {
        x0 = a - 1;
      }
    }
    const int32_t fill_lo = max32(a, lo), fill_hi = min32(b, hi);  // where a free pixel starts a span
    for (int32_t x = x0; x <= x1; ++x) {
      const uint32_t f = row[x].flags;
      if (f & flag::reached) {
        x = span_end(row, x) + 1;  // the pixel after a span is its own pop's (run)
      } else if (f & flag::seed) {
        continue;
      } else if (!is_free(cells[x])) {
        x = seed_run(row, cells, x, x1);
      } else if (x >= fill_lo && x <= fill_hi) {
        x = fill_span(x, ny, row, cells, lo, hi, dir) + 1;
      }
    }
  }

  const skeleton_params& p_;
  workspace<T>& ws_;
  const free_test free_;
  range_disk disk_;
  // Copies of the workspace's box, rows and counts: the counts' stores would otherwise make
  // the compiler reload the others (same integer type) after every seed.
  const zone_box box_;
  const V* const grid_cells_;
  const int32_t stride_;
  cell<T>* const cells_;
  const size_t width_;
  const uintptr_t row_bytes_, grid_row_bytes_;  // from one row to the next (prefetch_row)
  uint32_t reached_ = 0, seeds_ = 0;
  bool has_top_ = false;
  int32_t top_x_ = 0, top_y_ = 0;
};

// Step 3': row by row, over each row's columns inside the range disk.
template <typename T, typename V>
void mark_all_occupied(const grid_view<V>& grid, const skeleton_params& p, workspace<T>& ws) {
  const free_test free_cell(p.binarize);
  range_disk disk(p, ws.box());
  const int32_t stride = grid.stride ? grid.stride : grid.width;
  uint32_t reached = 0, seeds = 0;
  for (int32_t y = ws.box().y0; y <= ws.box().y1; ++y) {
    int32_t lo = 0, hi = 0;
    disk.columns(y, lo, hi);
    const V* cells = grid.cells + y * stride;
    cell<T>* row = &ws.at(0, y);
    for (int32_t x = lo; x <= hi; ++x) {
      if (free_cell(cells[x])) {
        row[x].flags = flag::reached;
        ++reached;
      } else {
        row[x].flags = flag::seed;  // the box was cleared: no other bit is set
        row[x].dx = 0;
        row[x].dy = 0;
        ++seeds;
      }
    }
  }
  detail::state_of(ws).reached = reached;
  detail::state_of(ws).seeds = seeds;
}

}  // namespace

template <typename T>
status check_params(int32_t width, int32_t height, const skeleton_params& p) {
  if (width < 1 || height < 1 || width > max_side || height > max_side) return status::bad_size;
  if (p.origin_x < 0 || p.origin_y < 0 || p.origin_x >= width || p.origin_y >= height)
    return status::origin_outside;
  if (p.range_px < 1 || p.range_px > max_side) return status::bad_range;
  if (p.robot_radius_half_px < 2 || p.robot_radius_half_px > max_half_px) return status::bad_robot_radius;
  if (p.egvg_distance_half_px > max_half_px) return status::bad_range;
  if (simd_resolve(p.simd) == simd_level::automatic) return status::bad_argument;
  const int32_t reach = p.range_px + 1;  // seeds lie one pixel beyond the range
  const int32_t bw = min32(width - 1, p.origin_x + reach) - max32(0, p.origin_x - reach) + 1;
  const int32_t bh = min32(height - 1, p.origin_y + reach) - max32(0, p.origin_y - reach) + 1;
  if (bw > coord_traits<T>::max_box || bh > coord_traits<T>::max_box) return status::zone_too_large;
  return status::ok;
}

template <typename T, typename V>
status wavefront(const grid_view<V>& grid, const skeleton_params& p, workspace<T>& ws) {
  workspace_state& state = detail::state_of(ws);
  state.stage = 0;
  state.reached = state.seeds = state.edges = 0;
  state.box = zone_box{0, 0, -1, -1};  // step 3 sets the box: an old one is no reason to refuse
  const status bound = ws.check();
  if (bound != status::ok) return bound;
  if (grid.cells == nullptr || !grid.stride_fits()) return status::bad_argument;
  if (grid.width != ws.width() || grid.height != ws.height()) return status::bad_size;
  const status s = check_params<T>(ws.width(), ws.height(), p);
  if (s != status::ok) return s;
  const int32_t reach = p.range_px + 1;
  state.box.x0 = max32(0, p.origin_x - reach);
  state.box.y0 = max32(0, p.origin_y - reach);
  state.box.x1 = min32(ws.width() - 1, p.origin_x + reach);
  state.box.y1 = min32(ws.height() - 1, p.origin_y + reach);
  state.origin_x = p.origin_x;
  state.origin_y = p.origin_y;
  state.simd = simd_resolve(p.simd);
  clear_box(ws);
  if (p.all_occupied) {
    mark_all_occupied(grid, p, ws);
  } else {
    if (is_occupied(grid.at(p.origin_x, p.origin_y), p.binarize)) return status::origin_occupied;
    if (!specialize_free_test || free_test(p.binarize).flips()) {
      span_fill<T, V, true>(grid, p, ws).run();
    } else if constexpr (specialize_free_test) {
      span_fill<T, V, false>(grid, p, ws).run();
    }
  }
  state.stage = 3;
  return status::ok;
}

template status wavefront<int16_t, int8_t>(const grid_view<int8_t>&, const skeleton_params&,
                                           workspace<int16_t>&);
template status wavefront<int16_t, int16_t>(const grid_view<int16_t>&, const skeleton_params&,
                                            workspace<int16_t>&);
template status wavefront<int8_t, int8_t>(const grid_view<int8_t>&, const skeleton_params&,
                                          workspace<int8_t>&);
template status wavefront<int8_t, int16_t>(const grid_view<int16_t>&, const skeleton_params&,
                                           workspace<int8_t>&);
template status check_params<int16_t>(int32_t, int32_t, const skeleton_params&);
template status check_params<int8_t>(int32_t, int32_t, const skeleton_params&);

}  // namespace topogrid
