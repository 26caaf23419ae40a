#ifndef TOPOGRID_EDGE_ROWS_H
#define TOPOGRID_EDGE_ROWS_H
// What the fast variants of step 5 share: the walk over the rows, which gives each row's
// interior (every pixel but the last, on every row but the box's last) to the variant's loop
// and the rest to the specification, and the interior loop of the portable and Cortex-M DSP
// variants, which the SSE2 and AVX2 loops also end their rows with. Inlined into each
// variant's file (see edge_cells.h).
#include "edge/edge_cells.h"
#include "edge/edge_variants.h"

namespace topogrid {
namespace edge {

// The rest of the test for an interior pixel c of a row (below: the pixel under it) whose jump
// passed, out of line so that the loops over a row keep their registers for the pixels that
// fail (most of them): sets or clears flag::edge, returns 1 for an edge. Static: each variant
// file has its own copy, which the compiler sees whole, so the loop keeps its values in the
// registers the call leaves alone (and the AVX2 file's copy is compiled with its flags).
template <typename T>
static TOPOGRID_NOINLINE uint32_t mark_passage(const workspace<T>& ws, int32_t y, const cell<T>* row,
                                               cell<T>* c, const cell<T>* below, uint32_t mp_min2) {
  const edge_vector v = vector_of(*c);
  const bool along_x = jump_along_x(jump2(v, vector_of(c[1])), jump2(v, vector_of(*below)));
  const int32_t x = ws.box().x0 + static_cast<int32_t>(c - row);
  const bool edge = passage_fits(ws, x, y, *c, along_x ? c[1] : *below, along_x, mp_min2);
  c->flags = with_edge<T>(c->flags, edge);
  return edge ? 1u : 0u;
}

// The rows of the box. interior(ws, y, row, below, last, lim) tests the pixels row[0 .. last -
// 1] of a row that has one below, row[i] being the pixel at column box.x0 + i, and returns the
// edges found; the specification then does the box's last column and last row (two calls, not
// one a row). With the Extended GVG it does every pixel.
template <typename T, typename Interior>
TOPOGRID_ALWAYS_INLINE uint32_t rows_with(workspace<T>& ws, const edge_limits& lim, Interior interior) {
  const zone_box box = ws.box();
  if (lim.egvg) return part_plain(ws, box, lim);
  uint32_t edges = 0;
  for (int32_t y = box.y0; y < box.y1; ++y) {
    cell<T>* row = &ws.at(box.x0, y);
    edges += interior(ws, y, row, row + ws.width(), box.width() - 1, lim);
  }
  edges += part_plain(ws, zone_box{box.x1, box.y0, box.x1, box.y1 - 1}, lim);
  return edges + part_plain(ws, zone_box{box.x0, box.y1, box.x1, box.y1}, lim);
}

// How the interior loop reads the cells, portably: a cell's vector as two int32.
template <typename T>
struct portable_lanes {
  struct word {
    int32_t x, y;
  };
  static TOPOGRID_ALWAYS_INLINE word load(const cell<T>& c) { return word{c.dx, c.dy}; }
  static TOPOGRID_ALWAYS_INLINE bool has_vector(word w) { return w.x != coord_traits<T>::none; }
  // |V(n) - V(c)|^2 in unsigned arithmetic, for differences that may involve `none` (up to
  // 65534 in magnitude) and are then discarded: norm2 whenever both vectors exist.
  static TOPOGRID_ALWAYS_INLINE uint32_t jump2(word n, word c) {
    const uint32_t x = static_cast<uint32_t>(n.x - c.x), y = static_cast<uint32_t>(n.y - c.y);
    return x * x + y * y;
  }
};

// The interior loop, from column `first` of the row (relative to the box), reading the cells
// through Lanes (portable_lanes, or arm_dsp_lanes in edge_arm_dsp.cpp): most pixels fail the
// jump test after three cells' loads and two squared norms, and the right neighbour's vector
// is the next pixel's own, so it stays in registers (the flags stores could alias it in memory).
template <typename Lanes, typename T>
TOPOGRID_ALWAYS_INLINE uint32_t interior_row(const workspace<T>& ws, int32_t y, cell<T>* row,
                                             const cell<T>* below, int32_t first, int32_t last,
                                             const edge_limits& lim) {
  using flags_type = typename coord_traits<T>::flags_type;
  using word = typename Lanes::word;
  const uint32_t m_min2 = lim.m_min2, mp_min2 = lim.mp_min2;
  // M^2 >= m_min2 >= 4 (D is at least 1 px, edge_test checks), so a pixel whose neighbours
  // both lack a vector (both jumps 0) fails: told so, the compiler passes over such pixels (the
  // unreached ones around the range disk) without the rest of the test.
  if (m_min2 < 4u) __builtin_unreachable();
  uint32_t edges = 0;
  cell<T>* c = row + first;
  const cell<T>* d = below + first;
  word own = Lanes::load(*c);
  for (cell<T>* const end = row + last; c != end; ++c, ++d) {
    const word right = Lanes::load(c[1]), lower = Lanes::load(*d);
    // Both norms unconditionally and selects, not branches: few live values stay in registers.
    const uint32_t nr2 = Lanes::jump2(right, own), nd2 = Lanes::jump2(lower, own);
    const uint32_t mr2 = Lanes::has_vector(right) ? nr2 : 0u, md2 = Lanes::has_vector(lower) ? nd2 : 0u;
    const flags_type f = c->flags;
    if ((mr2 > md2 ? mr2 : md2) >= m_min2 && (f & flag::reached) && Lanes::has_vector(own)) {
      edges += mark_passage(ws, y, row, c, d, mp_min2);
    } else {
      c->flags = with_edge<T>(f, false);
    }
    own = right;
  }
  return edges;
}

}  // namespace edge
}  // namespace topogrid

#endif
