#ifndef TOPOGRID_GRAPH_INTERNAL_H
#define TOPOGRID_GRAPH_INTERNAL_H
// Shared by the graph module's sources, not installed: the builder that runs steps 6-10 over one
// workspace, its pixel helpers and the constants more than one step uses. Each step's member
// functions live in their own file (components.cpp: step 6, vertices.cpp: step 7, clusters.cpp:
// step 8, segments.cpp: step 9, graph.cpp: step 10 and build_graph; passages.cpp: robot mode's
// passages before step 6), each of which instantiates them for int16_t and int8_t cells.
//
// "Skeleton pixel" = an edge pixel (flag::edge) of the kept component(s) (flag::graph_keep).
#include <stddef.h>
#include <stdint.h>

#include "cluster_work.h"
#include "features.h"
#include "topogrid/graph.h"

#include "scans/plain.h"
#include "scans/variants.h"

namespace topogrid {

struct edge_limits;  // step 5's rule (topogrid/edge_rule.h), read by passages.cpp
struct edge_vector;

namespace graph_detail {

constexpr uint32_t none_id = 0xFFFFFFFFu;
// The 8 neighbours, in the order of neighbour_words' bytes and of the neighbour masks' bits.
constexpr int8_t n8_dx[8] = {-1, 0, 1, -1, 1, -1, 0, 1};
constexpr int8_t n8_dy[8] = {-1, -1, -1, 0, 0, 1, 1, 1};

// The index of the lowest set bit of every nonzero byte (k[0] unused).
struct lowest_bit_table {
  uint8_t k[256];
  constexpr lowest_bit_table() : k() {
    for (uint32_t m = 1; m < 256; ++m) {
      uint8_t b = 0;
      while (!((m >> b) & 1u)) ++b;
      k[m] = b;
    }
  }
};
inline constexpr lowest_bit_table lowest_bits{};

// The number of set bits of every byte (step 7's test on the plane's blocks counts steps along its
// contour: a loop over the bits took a branch per bit, and some targets have no popcount
// instruction).
struct bit_count_table {
  uint8_t n[256];
  constexpr bit_count_table() : n() {
    for (uint32_t m = 1; m < 256; ++m) n[m] = static_cast<uint8_t>(n[m >> 1] + (m & 1u));
  }
};
inline constexpr bit_count_table bit_counts{};

inline uint32_t isqrt64(uint64_t v) {
  uint64_t r = 0;
  uint64_t bit = uint64_t(1) << 62;
  while (bit > v) bit >>= 2;
  while (bit != 0) {
    if (v >= r + bit) {
      v -= r + bit;
      r = (r >> 1) + bit;
    } else {
      r >>= 1;
    }
    bit >>= 2;
  }
  return static_cast<uint32_t>(r);
}

// Sorts work entries by key (heapsort: no recursion, no extra storage). In clusters.cpp.
void sort_by_key(graph_vertex_pixel* a, uint32_t n);

// The scans' variant, held by the builder only when the build has one besides the plain
// specification (an empty base otherwise: the builder lives in build_graph's frame, the deepest
// stack of the module on the targets, tests/rules).
template <bool held>
struct scan_variant_slot {
  chunk_scan_fn chunk_hits_ = nullptr;  // scans/variants.h; nullptr: the plain specification
};
template <>
struct scan_variant_slot<false> {};

// fill_next (segments.cpp): inline into each of step 9's fills on 64-bit hosts, one function on the
// 32-bit targets (builder::grow).
#if UINTPTR_MAX > 0xFFFFFFFFu
#define TOPOGRID_GRAPH_FILL_STEP __attribute__((always_inline)) inline
#else
#define TOPOGRID_GRAPH_FILL_STEP __attribute__((noinline))
#endif

// A flag of the builder that a build may hold as constant false: with `held` false it reads false
// whatever is assigned to it, so the compiler leaves out the code it guards (the paths of a
// build's left-out features, and the planes on the 32-bit targets) with no test at the guards.
template <bool held>
class build_flag {
 public:
  build_flag& operator=(bool v) {
    on_ = v;
    return *this;
  }
  operator bool() const { return on_; }  // NOLINT(google-explicit-constructor): read as a bool

 private:
  bool on_ = false;
};
template <>
class build_flag<false> {
 public:
  build_flag& operator=(bool) { return *this; }
  constexpr operator bool() const { return false; }  // NOLINT(google-explicit-constructor)
};

struct touched_set;      // segments.cpp
struct fragment_window;  // graph.cpp

template <typename T>
class builder : private scan_variant_slot<scan_has_variants> {
 public:
  // `scans`: the variant build_graph looked up for the level the workspace runs at.
  builder(workspace<T>& ws, const graph_params& params, const graph_pools& pools, graph_result& res,
          const detail::variant<chunk_scan_fn>& scans)
      : ws_(ws), params_(params), pools_(pools), res_(res) {
    for (int k = 0; k < 8; ++k) n8_offset_[k] = ptrdiff_t(n8_dy[k]) * ws.width() + n8_dx[k];
    if constexpr (scan_has_variants) this->chunk_hits_ = scans.run;
    static_cast<void>(scans);
  }

  // Bits 4-7 are cleared as the scans pass (graph_mark is always clear between two runs: the
  // core's step 3 starts from zero flags, and every run ends by clearing it). A run makes one
  // pass over the zone box (step 6) and four over the skeleton (steps 7, 8, 9 and the final clear
  // of graph_mark): over step 6's list of edge pixels when pools.edge_list holds them all, else
  // over the skeleton's bounding box (without pools.edge_list, steps 7 and 8 still visit a list
  // step 6 wrote in the pixel pool, when it holds them all). In graph.cpp.
  void run();

 private:
  using flags_t = typename coord_traits<T>::flags_type;

  workspace<T>& ws_;
  const graph_params& params_;
  const graph_pools& pools_;
  graph_result& res_;
  ptrdiff_t n8_offset_[8];  // cell offset of neighbour k (n8 order), for the floods' pushes
  uint32_t vertex_pixel_count_ = 0;  // step 7's pixels in pools.vertex_pixels (before centres)
  uint32_t lookup_count_ = 0;        // entries sorted for cluster_at (vertex pixels + centres)
  // The bounding box of all edge pixels (step 6). Every later pass looks only at edge pixels (or
  // clears bits that only edge pixels carry), so it scans this box rather than the whole zone.
  zone_box skeleton_box_ = {0, 0, -1, -1};
  // Step 6's list of the edge pixels: pools.edge_list, or, when the caller gave none, the pixel
  // pool (free until step 9, which then scans the box again).
  graph_pixel* list_ = nullptr;
  uint32_t list_capacity_ = 0;
  uint32_t edge_list_count_ = 0;     // entries of list_ step 6 wrote
  build_flag<has_edge_list> list_in_pixel_pool_;
  build_flag<has_edge_list> edge_list_complete_;  // every edge pixel is in it (and still held)
  // The mark plane of steps 6 and 7 (plane() below), when plane_on_: one bit per pixel of the
  // skeleton box widened by plane_margin on every side, rows of plane_row_bits_ bits (one spare
  // word, for the windows), in the edges pool, which is free until step 9 writes the first
  // edge. Off when there is no complete list to fill it from or it does not fit; the steps then
  // read the cells' flags (same output). The floods of step 6 and the contours of step 7 read 3
  // or 5 rows around a pixel: in the plane a row is an eighth of a grid row of 6-byte cells (on
  // large grids those rows miss every cache level). Packed beside the flags above: the builder
  // lives in build_graph's frame, the deepest stack of the module on the targets (tests/rules).
  // Only where a miss costs: on 64-bit hosts, whose caches the planes are for. The 32-bit targets
  // (Cortex-M, rv32) read their SRAM at one speed anywhere, so a plane would only add the
  // instructions that clear and fill it (and their flags below are constant false: no plane code
  // in their images).
  static constexpr bool use_planes = sizeof(void*) >= 8;
  build_flag<use_planes> plane_on_;
  // A second plane of the same shape after it, when the pool holds both: the vertex pixels step
  // 7 found, so that step 8 collects them without reading every kept pixel's cell again.
  build_flag<use_planes> vertex_plane_on_;
  uint32_t plane_row_bits_ = 0;
  static constexpr int32_t plane_margin = 2;  // step 7's contour reaches 2 px
  // Hosts prefetch the cells step 9's fill and the passes along the list will read (see
  // grow and prefetch_listed): on large grids those cells miss every cache level, and
  // a fill waits for each miss before it knows its next pixel. The targets' SRAM has no cache to
  // fill (Cortex-M0+/M4, rv32), and there the calls compile to nothing.
#if defined(__x86_64__) || defined(__i386__) || defined(__aarch64__)
  static constexpr bool prefetch_cells = true;
#else
  static constexpr bool prefetch_cells = false;
#endif
  // How far ahead: pixels along a fill's step, entries along the list (measured on maze-4000,
  // docs/graph.md: 5 px and 16 entries were no better; one cell instead of three rows was worse).
  static constexpr int32_t prefetch_step_px = 3;
  static constexpr uint32_t prefetch_list_entries = 32;
  // The 32-bit targets, where flash is scarce and a call costs a few instructions: the floods
  // have one instance there (fill, grow).
  static constexpr bool one_fill_instance = sizeof(void*) < 8;

  // ---- pixel helpers ----
  uint8_t flags(int32_t x, int32_t y) const { return ws_.flags_at(x, y); }
  void set(int32_t x, int32_t y, uint8_t bits) {
    cell<T>& c = ws_.at(x, y);
    c.flags = static_cast<flags_t>(c.flags | bits);
  }
  void unset(int32_t x, int32_t y, uint8_t bits) {
    cell<T>& c = ws_.at(x, y);
    c.flags = static_cast<flags_t>(c.flags & static_cast<flags_t>(~bits));
  }
  bool skeleton(int32_t x, int32_t y) const {
    return (flags(x, y) & (flag::edge | flag::graph_keep)) == (flag::edge | flag::graph_keep);
  }
  // The grid's storage and width, copied into a flood's locals: the floods store 32-bit queue
  // entries, which the compiler must assume may alias the workspace's fields, so it reloaded
  // them for every pixel popped. (Not the box: on Cortex-M4 its copy spilled to the stack of
  // step 9's deepest chain, tests/rules.)
  struct grid_view {
    cell<T>* cells;
    ptrdiff_t width;
  };
  grid_view view() const { return grid_view{&ws_.at(0, 0), ptrdiff_t(ws_.width())}; }

  // The low bytes of the flags of the 8 neighbours of (x, y), 0 outside the box, packed four to
  // a word: byte k of `lo` is neighbour k (n8 order), byte k of `hi` neighbour 4 + k. Away from
  // the box border by pointer offsets (the flood fills of steps 6 and 9 spend their time here).
  // The words let one pass of shifts test all eight neighbours at once (masks below). True when
  // all eight lie inside the box (then n8_offset_ reaches them from `here`, the cell (x, y)).
  bool neighbour_words(const grid_view& v, int32_t x, int32_t y, uint32_t& lo, uint32_t& hi,
                       cell<T>*& here) const {
    const zone_box& b = ws_.box();
    auto f = [](const cell<T>& c) { return static_cast<uint32_t>(static_cast<uint8_t>(c.flags)); };
    here = v.cells + (ptrdiff_t(y) * v.width + x);
    if (x > b.x0 && x < b.x1 && y > b.y0 && y < b.y1) {
      const cell<T>* p = here;
      const cell<T>* up = p - v.width;
      const cell<T>* down = p + v.width;
      lo = f(up[-1]) | f(up[0]) << 8 | f(up[1]) << 16 | f(p[-1]) << 24;
      hi = f(p[1]) | f(down[-1]) << 8 | f(down[0]) << 16 | f(down[1]) << 24;
      return true;
    }
    uint32_t w[2] = {0, 0};
    for (int k = 0; k < 8; ++k) w[k / 4] |= static_cast<uint32_t>(flags(x + n8_dx[k], y + n8_dy[k])) << (8 * (k % 4));
    lo = w[0];
    hi = w[1];
    return false;
  }
  // Bit k of the result = bit 7 of byte k of lo (k < 4) or of byte k - 4 of hi. The bytes' bit 7
  // moved to bits 0, 8, 16, 24, one multiplication puts them side by side at bits 28-31 (every
  // partial product lands on its own bit, so nothing carries).
  static uint32_t high_bits(uint32_t w) {  // the four bits of one word, at bits 0-3
    constexpr uint32_t ones = 0x01010101u, spread = 0x10204080u;
    return (((w >> 7) & ones) * spread) >> 28;
  }
  static uint32_t high_bits(uint32_t lo, uint32_t hi) { return high_bits(lo) | high_bits(hi) << 4; }
  // The flag bits of each byte moved to bit 7 (bit 7 of `w << (7 - b)` is bit b of the same
  // byte; the other bits are left for high_bits to drop).
  static uint32_t skeleton7(uint32_t w) { return w & (w << 5); }  // graph_keep (7) and edge (2)
  static uint32_t edge7(uint32_t w) { return w << 5; }
  static uint32_t vertex_or_zone7(uint32_t w) { return (w << 3) | (w << 2); }  // bits 4, 5
  static uint32_t mark7(uint32_t w) { return w << 1; }                         // bit 6
  // The 8 neighbours (n8 order, one bit each) that are skeleton pixels in a vertex or zone.
  static uint32_t touch_mask(uint32_t lo, uint32_t hi) {
    return high_bits(skeleton7(lo) & vertex_or_zone7(lo), skeleton7(hi) & vertex_or_zone7(hi));
  }
  // ... that are free pixels of step 9's segments: skeleton, not vertex, zone nor marked.
  static uint32_t free_segment_mask(uint32_t lo, uint32_t hi) {
    return high_bits(skeleton7(lo) & ~(vertex_or_zone7(lo) | mark7(lo)),
                     skeleton7(hi) & ~(vertex_or_zone7(hi) | mark7(hi)));
  }
  // Both masks at once, as step 9's fill needs them for every pixel: touch_mask in bits 0-7,
  // free_segment_mask in bits 8-15. On 64-bit hosts the eight bytes are one word: each shift and
  // mask once, and one multiplication gathers the eight bits (bit 7 of byte k moves to bit
  // 56 + k; as in high_bits, no partial products collide).
  static uint32_t segment_masks(uint32_t lo, uint32_t hi) {
    if (sizeof(void*) >= 8) {
      const uint64_t w = lo | uint64_t(hi) << 32;
      const uint64_t skeleton = w & (w << 5), vertex_or_zone = (w << 3) | (w << 2), mark = w << 1;
      auto gather = [](uint64_t b) {
        constexpr uint64_t ones = 0x0101010101010101u, spread = 0x0102040810204080u;
        return static_cast<uint32_t>((((b >> 7) & ones) * spread) >> 56);
      };
      return gather(skeleton & vertex_or_zone) | gather(skeleton & ~(vertex_or_zone | mark)) << 8;
    }
    return touch_mask(lo, hi) | free_segment_mask(lo, hi) << 8;
  }
  // Index of the lowest set bit of a nonzero 8-bit mask (a table: some targets' ctz is a library
  // call, and the floods take one per pixel they push).
  static int lowest_bit(uint32_t m) { return lowest_bits.k[m & 0xFFu]; }
  // ... of a nonzero word, a byte at a time.
  static uint32_t lowest_set(uint32_t w) {
    uint32_t low = 0;
    while (!((w >> low) & 0xFFu)) low += 8u;
    return low + static_cast<uint32_t>(lowest_bit(w >> low));
  }

  uint32_t clearance2(int32_t x, int32_t y) const { return clearance2_of(ws_.at(x, y)); }
  static uint32_t clearance2_of(const cell<T>& c) {
    if (c.dx == coord_traits<T>::none) return 0;
    const int32_t dx = c.dx;
    const int32_t dy = c.dy;
    return static_cast<uint32_t>(dx * dx + dy * dy);
  }
  uint32_t key(int32_t x, int32_t y) const {
    return static_cast<uint32_t>(y) * static_cast<uint32_t>(ws_.width()) + static_cast<uint32_t>(x);
  }
  int32_t key_x(uint32_t k) const { return static_cast<int32_t>(k % static_cast<uint32_t>(ws_.width())); }
  int32_t key_y(uint32_t k) const { return static_cast<int32_t>(k / static_cast<uint32_t>(ws_.width())); }

  // One pass over the zone box, row by row: clears the bits `clear` of every cell, then calls
  // f(x, y, cell) for the cells whose flags masked by `mask` equal `want`. The whole-box passes
  // are most of the module's time on large maps, so the loop is kept tight (row pointers, the
  // test inline, f only for the few cells it selects).
  // One cell of scan and scan_skeleton: clears the bits `clear`, then tells whether the flags
  // masked by `mask` equal `want`. Stored only when a bit goes: a fresh workspace has none, and
  // a pass that writes every cell dirties the whole grid's cache lines (twice the memory traffic
  // on large grids).
  static bool clear_and_select(cell<T>& c, uint8_t clear, uint8_t mask, uint8_t want) {
    flags_t fl = c.flags;
    if (fl & clear) {
      fl = static_cast<flags_t>(fl & static_cast<flags_t>(~static_cast<flags_t>(clear)));
      c.flags = fl;
    }
    return (fl & mask) == want;
  }

  template <typename F>
  void scan(const zone_box& box, uint8_t clear, uint8_t mask, uint8_t want, F f) {
    // Every caller selects cells with a bit set (want != 0, inside mask), so a cell with none of
    // `mask | clear` needs nothing: most cells, which the row scans skip (scans/plain.h).
    const flags_t any = static_cast<flags_t>(mask | clear);
    const int32_t x0 = box.x0, x1 = box.x1;
    auto visit = [&](cell<T>& c, int32_t x, int32_t y) {
      if (clear_and_select(c, clear, mask, want)) f(x, y, c);
    };
    for (int32_t y = box.y0; y <= box.y1; ++y) {
      cell<T>* row = &ws_.at(0, y);
      int32_t x = x0;
      if constexpr (scan_has_variants && sizeof(T) == 2) {
        if (this->chunk_hits_ != nullptr)
          x = scan_chunks(this->chunk_hits_, row, y, x, x1, static_cast<uint8_t>(any), visit);
      }
      plain_scan_row(row, y, x, x1, any, visit);
    }
  }
  // The row's chunks as a variant finds them (scans/variants.h), visited in order, up to where it
  // leaves the row to the plain specification; returns that column.
  template <typename Visit>
  static int32_t scan_chunks(chunk_scan_fn chunk_hits, cell<int16_t>* row, int32_t y, int32_t x, int32_t x1,
                             uint8_t bits, Visit& visit) {
    uint32_t hits[scan_chunk_cells / 32];
    for (;;) {
      const int32_t n = chunk_hits(row, x, x1, bits, hits);
      if (n == 0) return x;
      for (int32_t w = 0; 32 * w < n; ++w) {
        // __builtin_ctz: hosts only (the targets have no variant), one instruction there.
        for (uint32_t m = hits[w]; m != 0; m &= m - 1u) {
          const int32_t cx = x + 32 * w + __builtin_ctz(m);
          visit(row[cx], cx, y);
        }
      }
      x += n;
    }
  }

  // The same over the skeleton: the edge pixels of step 6's list when it holds them all (in
  // raster order, so f sees the cells in the order and state a scan of the box would), else a scan
  // of skeleton_box_. Only for bits and selections that only edge pixels carry.
  template <typename F>
  void scan_skeleton(uint8_t clear, uint8_t mask, uint8_t want, F f) {
    if (!edge_list_complete_) {
      scan(skeleton_box_, clear, mask, want, f);
      return;
    }
    for (uint32_t i = 0; i < edge_list_count_; ++i) {
      prefetch_listed(i);
      const graph_pixel p = list_[i];
      cell<T>& c = ws_.at(p.x, p.y);
      if (clear_and_select(c, clear, mask, want)) f(int32_t(p.x), int32_t(p.y), c);
    }
  }

  // The cell of list entry i + prefetch_list_entries, for writing (the passes along the list
  // set or clear its bits).
  void prefetch_listed(uint32_t i) const {
    if (prefetch_cells && i + prefetch_list_entries < edge_list_count_) {
      const graph_pixel p = list_[i + prefetch_list_entries];
      __builtin_prefetch(&ws_.at(p.x, p.y), 1);
    }
  }
  // f(entry) for each entry of step 6's list in order, the cell prefetch_list_entries entries
  // ahead prefetched as prefetch_listed does, its bound test out of the loop, and the list in
  // locals (f's stores to the cells could alias the builder's fields).
  template <typename F>
  void for_listed(F f) const {
    const graph_pixel* const list = list_;
    const uint32_t count = edge_list_count_;
    const grid_view v = view();
    uint32_t i = 0;
    if (prefetch_cells)
      for (; i + prefetch_list_entries < count; ++i) {
        const graph_pixel p = list[i + prefetch_list_entries];
        __builtin_prefetch(v.cells + (ptrdiff_t(p.y) * v.width + p.x), 1);
        f(list[i]);
      }
    for (; i < count; ++i) f(list[i]);
  }
  void clear_bits(uint8_t bits) {
    if (!edge_list_complete_) {
      scan(skeleton_box_, bits, 0, 1, [](int32_t, int32_t, cell<T>&) {});  // selects no cell
      return;
    }
    const grid_view v = view();
    for_listed([&](const graph_pixel& p) {
      clear_and_select(v.cells[ptrdiff_t(p.y) * v.width + p.x], bits, 0, 1);  // selects no cell
    });
  }

  // pools.clusters as the module's work elements (cluster_work.h).
  cluster_work* work() const { return reinterpret_cast<cluster_work*>(pools_.clusters); }

  void note_queue(uint32_t n) {
    if (n > res_.queue_used) res_.queue_used = n;
  }

  // ---- the mark plane (components.cpp) ----
  // The edges pool's storage taken as words (graph_edge's members are uint32_t: the same type).
  uint32_t* plane() const { return reinterpret_cast<uint32_t*>(pools_.edges); }
  uint32_t plane_words() const {
    return (plane_row_bits_ >> 5) * static_cast<uint32_t>(skeleton_box_.height() + 2 * plane_margin);
  }
  uint32_t* vertex_plane() const { return plane() + plane_words(); }
  uint32_t plane_bit(int32_t x, int32_t y) const {
    return static_cast<uint32_t>(y - skeleton_box_.y0 + plane_margin) * plane_row_bits_ +
           static_cast<uint32_t>(x - skeleton_box_.x0 + plane_margin);
  }
  bool plane_has(uint32_t bit) const { return (plane()[bit >> 5] >> (bit & 31u)) & 1u; }
  void plane_set(uint32_t bit) { plane()[bit >> 5] |= 1u << (bit & 31u); }
  void plane_unset(uint32_t bit) { plane()[bit >> 5] &= ~(1u << (bit & 31u)); }
  void plane_toggle(uint32_t bit) { plane()[bit >> 5] ^= 1u << (bit & 31u); }
  // The plane's bits from `bit` on, in the low bits (at least 32 of them) of the row `w` points
  // into (plane_row_bits_ is a multiple of 32, so every row's window shares `bit`'s shift).
  static uint32_t plane_window(const uint32_t* w, uint32_t bit) {
    const uint32_t s = bit & 31u;
    return (w[0] >> s) | ((w[1] << 1) << (31u - s));
  }
  // The bits from `bit` on, in the low bits (at least 25 of them), of the plane row `words`
  // words after bit's own (a multiple of the row's stride). On a little-endian host the plane's
  // bit i is bit i % 8 of byte i / 8, so a row takes one unaligned load from that byte (its 4
  // bytes end inside the word after the bit's, the row's spare word at the last) instead of
  // plane_window's two words and three shifts: the floods and the contours take 8 rows per
  // skeleton pixel.
  static uint32_t plane_row(const uint32_t* plane, ptrdiff_t words, uint32_t bit) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    uint32_t v;
    __builtin_memcpy(&v, reinterpret_cast<const unsigned char*>(plane + words) + (bit >> 3), sizeof v);
    return v >> (bit & 7u);
#else
    return plane_window(plane + words + (bit >> 5), bit);
#endif
  }
  // `width` bits from `bit` on of each of `rows` rows from `first_row` rows below bit's own (rows
  // of `stride` words), row first_row + r in byte r.
  template <int first_row, int rows, uint32_t width>
  static uint64_t plane_rows(const uint32_t* plane, ptrdiff_t stride, uint32_t bit) {
    static_assert(width <= 8u && rows <= 8, "a row's bits fill at most its byte");
    uint64_t out = 0;
    for (int r = 0; r < rows; ++r)
      out |= uint64_t(plane_row(plane, (first_row + r) * stride, bit) & ((1u << width) - 1u)) << (8 * r);
    return out;
  }
  // The 8 neighbours of the pixel at `bit` whose bits are set, one bit each in n8 order.
  static uint32_t plane_neighbours(const uint32_t* plane, ptrdiff_t stride, uint32_t bit) {
    const uint32_t b = bit - 1u;
    const uint32_t top = plane_row(plane, -stride, b) & 7u;
    const uint32_t mid = plane_row(plane, 0, b);
    const uint32_t bottom = plane_row(plane, stride, b) & 7u;
    return top | (mid & 1u) << 3 | (mid & 4u) << 2 | bottom << 5;
  }
  bool make_plane();
  // Clears the plane, then sets the bits of the listed pixels (and copies it to the vertex
  // plane's room, when there is one); reload_plane sets them again in the clear plane.
  void load_plane();
  void reload_plane();
  // Flips the bits of the listed pixels.
  void toggle_plane();

  // ---- robot mode, before step 6: passages step 5's M' cut (passages.cpp) ----
  static constexpr uint32_t passage_min_px = 2;  // the longest path joined is max(2D, this) px
  bool join_passages();
  void unjoin_passages();
  void join_from_tip(int32_t x, int32_t y, const edge_limits& lim, uint32_t& joined);
  bool add_joined_pixels(uint32_t joined);
  bool search_cut(int32_t x, int32_t y, const edge_limits& lim, uint32_t& tail);
  bool mark_near_tip(uint32_t tip, uint32_t& tail);
  bool cut_by_midpoint(int32_t x, int32_t y, const edge_limits& lim) const;
  edge_vector rule_vector(int32_t x, int32_t y) const;
  bool push_passage_item(uint32_t& tail, int32_t x, int32_t y, uint32_t from);
  bool passage_tip(const grid_view& v, int32_t x, int32_t y) const;

  // ---- step 6 (components.cpp) ----
  struct component {
    uint32_t pixels;
    uint32_t nearest2;
  };

  template <typename Neighbours, typename Take>
  component flood(int32_t sx, int32_t sy, Neighbours neighbours, Take take);
  // Step 6's flood over the cells through edge pixels lacking `bit`, setting it (with clear:
  // having it, clearing it). On hosts the bit and the direction are template arguments, so that
  // the loop tests neither; on the 32-bit targets one instance takes them as values (three
  // copies of the flood cost more flash there than the masks cost time).
  template <uint8_t Bit, bool Clear>
  struct fixed_fill_bits {
    static constexpr uint8_t bit = Bit;
    static constexpr bool clear = Clear;
  };
  struct fill_bits {
    uint8_t bit;
    bool clear;
  };
  template <typename Bits>
  component fill_cells(int32_t sx, int32_t sy, Bits bits);
  template <uint8_t bit, bool clear>
  component fill(int32_t sx, int32_t sy) {
    static_assert(bit == 0x80u || bit == 0x40u || bit == 0x20u || bit == 0x10u,
                  "fill takes one of the graph module's bits (4-7)");
    if constexpr (one_fill_instance) {
      return fill_cells(sx, sy, fill_bits{bit, clear});
    } else {
      return fill_cells(sx, sy, fixed_fill_bits<bit, clear>{});
    }
  }
  component plane_fill(int32_t sx, int32_t sy);
  void keep_components();
  void list_edge_pixels();
  struct plane_marks;
  struct cell_marks;
  template <typename Marks>
  void keep_marked(Marks marks);

  // ---- step 7 (vertices.cpp) ----
  void read_around(int32_t x, int32_t y, const cell<T>& c, uint32_t& ring, uint32_t& n8) const;
  static uint64_t plane_block(const uint32_t* plane, ptrdiff_t stride, uint32_t bit);
  static bool block_vertex(uint64_t block, bool& wide);
  static bool two_bits(uint32_t v);
  static bool seven_of_eight(uint32_t v);
  void detect_vertices();

  // ---- step 8 (clusters.cpp) ----
  uint32_t find_key(uint32_t k, uint32_t n) const;
  void mark_zone(int32_t x, int32_t y);
  void cluster_vertices();
  uint32_t collect_vertex_pixels();
  void join_close_pixels(uint32_t n);
  uint32_t number_clusters(uint32_t n);
  uint32_t place_centres(uint32_t n, uint32_t clusters, bool& shared_key);
  void unreached_centre_clearances(uint32_t n, uint32_t clusters);
  void sort_lookup(uint32_t n, uint32_t total, bool shared_key);
  // Cluster of a vertex or zone pixel (used by step 9).
  uint32_t cluster_at(int32_t x, int32_t y) const;

  // ---- step 9 (segments.cpp) ----
  template <typename F>
  void for_touched(int32_t x, int32_t y, F f) const;
  template <typename F>
  void for_touched(int32_t x, int32_t y, uint32_t touching, F f) const;
  bool touches(int32_t x, int32_t y, uint32_t cluster) const;
  // Breadth-first fill of one segment from the first `sources` items already in the queue
  // (marked, parent = themselves): visit(i, touching) for each item popped whose neighbours lie
  // in a vertex or zone (touching: which ones, touch_mask), or for every item popped with
  // every_item. Returns the segment's size, or none_id if the queue is full. The fill itself is
  // fill_next, which runs from one visit to the next: inline on hosts (the fills take a step per
  // segment pixel), one function on the 32-bit targets (four inline copies cost more flash there
  // than the calls, one per visit, cost time), with no call through a pointer (tests/rules
  // bounds the stack).
  struct fill_cursor {
    graph_queue_item* queue;
    uint32_t capacity;
    grid_view view;  // in the cursor, not reloaded after each store to the queue
    uint32_t head;
    uint32_t tail;
    bool every_item;
    bool full;
  };
  uint32_t fill_next(fill_cursor& f);
  template <typename Visit>
  uint32_t grow(uint32_t sources, Visit visit, bool every_item = false) {
    fill_cursor f = {pools_.queue, pools_.max_queue, view(), 0, sources, every_item, false};
    for (uint32_t step = fill_next(f); step != 0; step = fill_next(f)) visit(f.head - 1u, step & 0xFFu);
    if (f.full) return none_id;
    note_queue(f.tail);
    return f.tail;
  }
  void extract_edges();
  void trace_segment(int32_t x, int32_t y);
  uint32_t fill_segment(int32_t x, int32_t y, touched_set& touched, bool parents_kept);
  uint32_t pass2_sources(uint32_t a, uint32_t size, uint32_t& first_source);
  template <typename IsEnd, typename Blocked>
  uint32_t loop_chain(uint32_t size, IsEnd is_end, Blocked blocked, uint32_t& far_end);
  bool split_loop(uint32_t a, uint32_t far_end, uint32_t count, const graph_pixel* new_a);
  bool keep_loop(uint32_t a, uint32_t size);
  bool keep_ring(uint32_t size);
  uint32_t add_chain_vertex(const graph_pixel& p);
  // The pixel holding the centre of vertex v (centres are never negative).
  graph_pixel centre_pixel(uint32_t v) const {
    const int32_t half = int32_t(graph_q4_one / 2), one = int32_t(graph_q4_one);
    return graph_pixel{static_cast<uint16_t>((pools_.vertices[v].x_q4 + half) / one),
                       static_cast<uint16_t>((pools_.vertices[v].y_q4 + half) / one)};
  }
  static uint32_t join_count(const graph_pixel& c, const graph_pixel& p);
  void store_join(const graph_pixel& c, const graph_pixel& p, uint32_t count, bool from_centre);
  uint32_t centre_gap_q4(uint32_t v, const graph_pixel& p) const;
  uint32_t store_chain(uint32_t end, uint32_t count);
  void add_stored_edge(uint32_t a, uint32_t b, uint32_t first, uint32_t count, uint32_t segment,
                       uint32_t segment_count);
  void add_edge(uint32_t a, uint32_t b, uint32_t end);

  // ---- step 10 (graph.cpp) ----
  void count_degrees();
  uint32_t other_end(uint32_t edge, uint32_t v) const {
    const graph_edge& e = pools_.edges[edge];
    return e.a == v ? e.b : e.a;
  }
  uint32_t walk_dead_end(uint32_t tip, uint32_t& length_q4, bool remove);
  bool judge_dead_end(uint32_t tip);
  bool place_tip(uint32_t tip);
  void drop_chain_before(uint32_t tip, uint32_t best_edge);
  void measure_cut_chain(graph_edge& ed, uint32_t tip);
  void prune_leaves();
  uint32_t component_root(uint32_t v);
  void drop_fragments();
  bool reaches_longer_component(uint32_t p, uint32_t root);
  bool mark_fragment_targets(const fragment_window& win, const graph_pixel& c, int32_t radius, uint32_t root);
  void drop_removed();
  void append_chain(const graph_edge& e, uint32_t from);
  bool merge_at(uint32_t v);
  void merge_degree2();
  void compact_pixels();
  void count_components();
  void finish_graph();
};

}  // namespace graph_detail
}  // namespace topogrid

#endif  // TOPOGRID_GRAPH_INTERNAL_H
