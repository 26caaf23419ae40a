#ifndef TOPOGRID_WAVEFRONT_SPAN_FILL_H
#define TOPOGRID_WAVEFRONT_SPAN_FILL_H
// Step 3, the span flood fill, as every variant runs it: the specification (wavefront_plain.cpp)
// instantiates it with plain_lanes, a faster variant (wavefront_sse2.cpp) with lanes of its own
// that find runs of cells and write cells faster, and may add prefetches. The lanes change how
// fast a run is found or written, never which cells are written or with what, so every variant
// leaves the same workspace, span stack words included (tests/variants/test_wavefront_variants.cpp).
//
// What the entry (wavefront.cpp) calls: step3::variant_fns, one set per variant.
#include "topogrid/detail/workspace_access.h"
#include "topogrid/grid.h"
#include "topogrid/params.h"
#include "topogrid/vedm_kernel.h"  // TOPOGRID_ALWAYS_INLINE
#include "topogrid/workspace.h"

namespace topogrid {
namespace step3 {

// A variant of step 3: clearing the box, the fill (step 3) and step 3'. The box is set and the
// parameters checked before any of them runs.
template <typename T, typename V>
struct variant_fns {
  void (*clear_box)(workspace<T>& ws);
  void (*fill)(const grid_view<V>& grid, const skeleton_params& p, workspace<T>& ws);
  void (*mark_all_occupied)(const grid_view<V>& grid, const skeleton_params& p, workspace<T>& ws);
};

// The specification (wavefront_plain.cpp).
template <typename T>
void clear_box(workspace<T>& ws);
template <typename T, typename V>
void fill(const grid_view<V>& grid, const skeleton_params& p, workspace<T>& ws);
template <typename T, typename V>
void mark_all_occupied(const grid_view<V>& grid, const skeleton_params& p, workspace<T>& ws);

// The SSE2 variant (wavefront_sse2.cpp): step 3' is the specification's.
template <typename T>
void clear_box_sse2(workspace<T>& ws);
template <typename T, typename V>
void fill_sse2(const grid_view<V>& grid, const skeleton_params& p, workspace<T>& ws);

// What the variants share, in each file's own copy: a file compiled with other flags than the
// specification's must not hand the linker its build of a shared inline function, and a fill
// called once is inlined into it whole, as with a static function.
namespace {

inline int32_t max32(int32_t a, int32_t b) {
  return a > b ? a : b;
}
inline int32_t min32(int32_t a, int32_t b) {
  return a < b ? a : b;
}

// Writes `pattern` into every cell of [c, stop), 12 bytes at a time as three words of a pattern
// of cells held in registers (cells are 6 or 3 bytes): three word stores instead of three narrow
// stores per cell. Aligned words from a 4-byte boundary on, so that targets without unaligned
// stores (Cortex-M0+, RV32) do not fall back to bytes; a variant for a target that stores words
// anywhere (x86) passes `unaligned`, and its compiler then merges the copies into wider stores.
template <bool unaligned, typename T>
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
  while (!unaligned && c != stop && (reinterpret_cast<uintptr_t>(c) & 3u) != 0) *c++ = pattern;
  for (cell<T>* const end = c + (stop - c) / group * group; c != end; c += group) {
    unsigned char* bytes = unaligned ? reinterpret_cast<unsigned char*>(c)
                                     : static_cast<unsigned char*>(__builtin_assume_aligned(c, 4));
    __builtin_memcpy(bytes, &w0, 4);
    __builtin_memcpy(bytes + 4, &w1, 4);
    __builtin_memcpy(bytes + 8, &w2, 4);
  }
  while (c != stop) *c++ = pattern;
}

// What clear_box leaves in every cell of the box, and what a seed holds.
template <typename T>
cell<T> cleared_cell() {
  cell<T> c;
  c.dx = coord_traits<T>::none;
  c.dy = coord_traits<T>::none;
  c.flags = 0;
  return c;
}
template <typename T>
cell<T> seed_cell() {
  cell<T> c;
  c.dx = 0;
  c.dy = 0;
  c.flags = flag::seed;
  return c;
}

// The specification's writes of runs of cells, which depend on the workspace type alone (one
// function per type, also for the stack check: the compiler would fold copies per grid type).
// `unaligned`: as fill_cells.
template <typename T, bool unaligned = false>
struct plain_cells {
  // Writes `pattern` into the n cells from c on.
  static void store(cell<T>* c, int32_t n, const cell<T>& pattern) {
    fill_cells<unaligned>(c, c + n, pattern);
  }

  // Makes the n cells from c on seeds, where every flags word is 0 or seed, and returns how many
  // were not seeds yet.
  static uint32_t seed_run(cell<T>* c, int32_t n) {
    uint32_t fresh = 0;
    for (int32_t k = 0; k < n; ++k) fresh += c[k].flags == 0 ? 1u : 0u;
    store(c, n, seed_cell<T>());
    return fresh;
  }
};

// The lanes of the specification: one cell at a time, in the loops of the algorithm, and no
// prefetch. A variant's lanes derive from these and replace what they speed up.
template <typename T, typename V>
struct plain_lanes : plain_cells<T> {
  plain_lanes(uintptr_t /*row_bytes*/, uintptr_t /*grid_row_bytes*/) {}

  // The last column of the run of cells like the one at column x, up to hi: free ones (<=
  // threshold) when `occupied` is false, else occupied ones (free_test without a flip).
  template <bool occupied>
  static int32_t run_end(const V* cells, int32_t x, int32_t hi, int32_t threshold) {
    int32_t j = x + 1;
    while (j <= hi && (cells[j] > threshold) == occupied) ++j;
    return j - 1;
  }

  // The first column of the run of free cells (<= threshold) that holds column x (free), down to
  // lo: run_end<false> to the left.
  static int32_t free_run_start(const V* cells, int32_t x, int32_t lo, int32_t threshold) {
    int32_t j = x - 1;
    while (j >= lo && cells[j] <= threshold) --j;
    return j + 1;
  }

  // Called after the span [l, r] of a row (its cells `row`, its grid values `cells`) is filled,
  // found from row y - dir: where a variant prefetches the rows the span's pop will scan.
  void filled(const cell<T>* /*row*/, const V* /*cells*/, int32_t /*l*/, int32_t /*r*/,
              int32_t /*dir*/) const {}

  // Whether the fill inlines a neighbour row's scan at both its calls (span_fill::scan_row): the
  // specification keeps one copy, half the code of step 3 on the microcontrollers.
  static constexpr bool inline_scan = false;
};

// Every cell of the box to (none, none, 0), a row at a time by Cells::store.
template <typename T, typename Cells>
void clear_rows(workspace<T>& ws) {
  for (int32_t y = ws.box().y0; y <= ws.box().y1; ++y) {
    Cells::store(&ws.at(ws.box().x0, y), ws.box().width(), cleared_cell<T>());
  }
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
// instead (the bottom of the stack has dx none and its dy carries only that sign). Popping a
// span marks the pixels just before and after it as seeds (if occupied) and scans the rows
// above and below it (one column wider on each side, for the diagonal neighbours) once: it
// fills the spans it finds there and marks the occupied pixels as seeds, which are thereby
// exactly the occupied 8-neighbours of reached pixels. Every filled span is popped, so a scan
// leaves the pixels just before and after a filled span to that span's pop; marking a seed
// sooner or later changes neither it nor the count, and the order of the fills, which sets
// the links, stays that of the free pixels met.
//
// `flips`: whether the grid's unknown value may flip the free test (free_test::flips); without
// it, a pixel is free when its value is <= the threshold, one compare. The specification
// passes true, which holds for every grid; a variant may compile the fill a second time with
// false for the grids where no value flips.
template <typename T, typename V, typename Lanes, bool flips>
class span_fill : private Lanes {
 public:
  span_fill(const grid_view<V>& grid, const skeleton_params& p, workspace<T>& ws)
      : Lanes(static_cast<uintptr_t>(ws.width()) * sizeof(cell<T>),
              static_cast<uintptr_t>(grid.stride ? grid.stride : grid.width) * sizeof(V)),
        p_(p),
        ws_(ws),
        free_(p.binarize),
        disk_(p, ws.box()),
        box_(ws.box()),
        grid_cells_(grid.cells),
        stride_(grid.stride ? grid.stride : grid.width),
        cells_(ws.data()),
        width_(static_cast<size_t>(ws.width())) {}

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
      if (Lanes::inline_scan) {
        if (y > y0) scan_row_body(y - 1, row - width_, cells - stride_, a, b, -1);
        if (y < box_.y1) scan_row_body(y + 1, row + width_, cells + stride_, a, b, 1);
      } else {
        if (y > y0) scan_row(y - 1, row - width_, cells - stride_, a, b, -1);
        if (y < box_.y1) scan_row(y + 1, row + width_, cells + stride_, a, b, 1);
      }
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
      l = Lanes::free_run_start(cells, l - 1, lo, free_.threshold());
    }
    int32_t r = x;
    if (flips && free_.flips()) {
      while (r < hi && is_free(cells[r + 1])) ++r;
    } else {
      r = Lanes::template run_end<false>(cells, x, hi, free_.threshold());  // one compare per pixel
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
    Lanes::store(row + l + 1, r - l, filled);
    Lanes::filled(row, cells, l, r, dir);
    has_top_ = true;
    top_x_ = l;
    top_y_ = y;
    return r;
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
      e = Lanes::template run_end<true>(cells, x, x1, free_.threshold());
    }
    if (e == x) {  // the most common run: the pixel next to a span's end
      mark_seed(row[x], seeds_);
      return x;
    }
    seeds_ += Lanes::seed_run(row + x, e - x + 1);
    return e;
  }

  // One copy of a neighbour row's scan for both its calls (Lanes::inline_scan false).
  void scan_row(int32_t ny, cell<T>* row, const V* cells, int32_t a, int32_t b, int32_t dir) {
    scan_row_body(ny, row, cells, a, b, dir);
  }

  // Row ny (its cells `row`, its grid values `cells`) next to the span [a, b]: fills the spans
  // that touch it from above or below and marks the occupied pixels next to it (columns a - 1
  // .. b + 1) as seeds. A span met there that is filled already (the one this span was found
  // from, often) is skipped whole, with the pixels next to it (see above).
  TOPOGRID_ALWAYS_INLINE void scan_row_body(int32_t ny, cell<T>* row, const V* cells, int32_t a, int32_t b,
                                            int32_t dir) {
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
  uint32_t reached_ = 0, seeds_ = 0;
  bool has_top_ = false;
  int32_t top_x_ = 0, top_y_ = 0;
};

}  // namespace
}  // namespace step3
}  // namespace topogrid

#endif
