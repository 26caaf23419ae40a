#ifndef TOPOGRID_EDGE_CELLS_H
#define TOPOGRID_EDGE_CELLS_H
// Step 5's rule (topogrid/edge_rule.h) on the workspace's cells, for the specification
// (edge_plain.cpp) and the variants. Everything here is inlined where it is used: the AVX2
// variant's file is compiled with -mavx2, and an out-of-line copy of a shared function made
// there could be the one the linker keeps for every caller.
#include "topogrid/edge_rule.h"
#include "topogrid/workspace.h"

namespace topogrid {
namespace edge {

template <typename T>
TOPOGRID_ALWAYS_INLINE edge_vector vector_of(const cell<T>& c) {
  return edge_vector{c.dx != coord_traits<T>::none, c.dx, c.dy};  // none: not reached, or no seed
}

// The vector of any pixel: none outside the zone box, whose cells hold stale data.
template <typename T>
TOPOGRID_ALWAYS_INLINE edge_vector vector_at(const workspace<T>& ws, int32_t x, int32_t y) {
  if (!ws.box().contains(x, y)) return edge_vector{false, 0, 0};
  return vector_of(ws.at(x, y));
}

// Whether step 5 tests the pixel at all: reached, with a nearest seed.
template <typename T>
TOPOGRID_ALWAYS_INLINE bool has_vector(const cell<T>& c) {
  return (c.flags & flag::reached) && c.dx != coord_traits<T>::none;
}

template <typename T>
TOPOGRID_ALWAYS_INLINE typename coord_traits<T>::flags_type with_edge(typename coord_traits<T>::flags_type f,
                                                                      bool edge) {
  return static_cast<typename coord_traits<T>::flags_type>((f & ~flag::edge) | (edge ? flag::edge : 0u));
}

// M' >= D for a pixel c at (x, y) whose jump M to its neighbour n (the right one when along_x,
// else the lower one) passed.
template <typename T>
TOPOGRID_ALWAYS_INLINE bool passage_fits(const workspace<T>& ws, int32_t x, int32_t y, const cell<T>& c,
                                         const cell<T>& n, bool along_x, uint32_t mp_min2) {
  const int32_t nx = along_x ? x + 1 : x, ny = along_x ? y : y + 1;
  const edge_vector average =
      vector_at(ws, seeds_midpoint(x + c.dx, nx + n.dx), seeds_midpoint(y + c.dy, ny + n.dy));
  return passage_clear(average, mp_min2);
}

}  // namespace edge
}  // namespace topogrid

#endif
