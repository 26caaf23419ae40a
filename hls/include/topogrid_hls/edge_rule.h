#ifndef TOPOGRID_HLS_EDGE_RULE_H
#define TOPOGRID_HLS_EDGE_RULE_H
// Step 5's per-pixel rule (the edge test), as the HLS kernel applies it: written here from
// core/skeleton/src/edge.cpp (edge_test, edge_at, passage_fits, on_egvg_boundary) until the core
// states it in a shared header. Integer arithmetic only, exactly the core's:
//
//   D = robot_radius_half_px (half pixels, so 2D in whole pixels), L = egvg_distance_half_px.
//   M >= 2D   <=>  M^2  >= D^2                 (m_min2)
//   M' >= D   <=>  M'^2 >= ceil(D^2 / 4)       (mp_min2)
//   |V| > L   <=>  |V|^2 > floor(L^2 / 4)      (l2_floor; the Extended GVG rule only when L != 0)
//
//   A pixel c at (x, y) with a vector that is reached (not a seed: seeds hold (0, 0), which no
//   reached pixel can hold) is an edge when
//   - L != 0, |c|^2 <= l2_floor and an 8-neighbour in the box has a vector with |n|^2 > l2_floor;
//   - else the larger of the squared jumps |V(r) - V(c)|^2 to the right neighbour r and
//     |V(b) - V(c)|^2 to the lower one b (0 for a neighbour outside the box or without a vector;
//     the right one when equal) reaches m_min2, and the vector at the midpoint of the two seeds,
//     ((2x + dx_c + dx_n + [n = r] + 1) >> 1, (2y + dy_c + dy_n + [n = b] + 1) >> 1), is outside
//     the box, has no vector, or has |a|^2 >= mp_min2.
#include <stdint.h>

#include "topogrid/vedm_kernel.h"
#include "topogrid_hls/vedm_hls.h"

namespace topogrid_hls {

struct edge_limits {
  uint32_t m_min2;
  uint32_t mp_min2;
  uint32_t l2_floor;
  bool egvg;
};

// d_half, l_half: the core's robot_radius_half_px (2 .. 65535) and egvg_distance_half_px.
inline edge_limits make_edge_limits(uint32_t d_half, uint32_t l_half) {
#pragma HLS INLINE
  edge_limits lim;
  lim.m_min2 = d_half * d_half;
  lim.mp_min2 = lim.m_min2 / 4u + ((lim.m_min2 % 4u) != 0u ? 1u : 0u);
  lim.egvg = l_half != 0;
  lim.l2_floor = lim.egvg ? (l_half * l_half) / 4u : 0u;
  return lim;
}

inline uint32_t norm2(vec16 v) {
#pragma HLS INLINE
  return topogrid::norm2(v.dx, v.dy);
}

// |V(n) - V(c)|^2, 0 when n has no vector
inline uint32_t jump2(vec16 c, vec16 n) {
#pragma HLS INLINE
  return has_vector(n) ? topogrid::norm2(n.dx - c.dx, n.dy - c.dy) : 0u;
}

// The rule for the pixel at (x, y) of a w x h box. win: its 3 x 3 neighbourhood (win[1][1] the
// pixel; rows top to bottom, columns left to right), no_vector() outside the box. at(ax, ay):
// the word at a pixel of the box (the midpoint; any pixel of the frame).
template <typename Lookup>
inline bool edge_pixel(const vec16 (&win)[3][3], int32_t x, int32_t y, int32_t w, int32_t h,
                       const edge_limits& lim, const Lookup& at) {
#pragma HLS INLINE
  const vec16 c = win[1][1];
  if (!has_vector(c) || (c.dx == 0 && c.dy == 0)) return false;  // no vector, or a seed
  if (lim.egvg) {
    if (norm2(c) > lim.l2_floor) return false;
    bool boundary = false;
  NEIGHBOURS:
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) {
#pragma HLS UNROLL
        if ((r != 1 || k != 1) && has_vector(win[r][k]) && norm2(win[r][k]) > lim.l2_floor) boundary = true;
      }
    if (boundary) return true;
  }
  const vec16 right = win[1][2], below = win[2][1];
  const uint32_t mr2 = jump2(c, right), md2 = jump2(c, below);
  const bool along_x = mr2 >= md2;
  if ((along_x ? mr2 : md2) < lim.m_min2) return false;  // also when that neighbour is outside
  const vec16 n = along_x ? right : below;
  const int32_t sx2 = 2 * x + c.dx + n.dx + (along_x ? 1 : 0);
  const int32_t sy2 = 2 * y + c.dy + n.dy + (along_x ? 0 : 1);
  const int32_t ax = (sx2 + 1) >> 1, ay = (sy2 + 1) >> 1;  // round half up
  if (ax < 0 || ay < 0 || ax >= w || ay >= h) return true;
  const vec16 a = at(ax, ay);
  return !(has_vector(a) && norm2(a) < lim.mp_min2);
}

}  // namespace topogrid_hls

#endif
