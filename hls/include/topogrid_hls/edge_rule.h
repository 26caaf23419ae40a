#ifndef TOPOGRID_HLS_EDGE_RULE_H
#define TOPOGRID_HLS_EDGE_RULE_H
// Step 5's per-pixel rule (the edge test) as the HLS kernel applies it, on the frame's vec16
// words: each test is the core's own (core/skeleton/internal/topogrid/edge_rule.h, what every
// variant of core/skeleton/src/edge/ applies), so the kernel and the core share one statement
// of the rule. Integer arithmetic only:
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
//     the right one when equal) reaches m_min2, and the vector at the midpoint of the two seeds
//     (rounded half up) is outside the box, has no vector, or has |a|^2 >= mp_min2.
#include <stdint.h>

#include "topogrid/edge_rule.h"
#include "topogrid/vedm_kernel.h"
#include "topogrid_hls/vedm_hls.h"

namespace topogrid_hls {

using topogrid::edge_limits;

// d_half, l_half: the core's robot_radius_half_px (2 .. 65535) and egvg_distance_half_px.
inline edge_limits make_edge_limits(uint32_t d_half, uint32_t l_half) {
#pragma HLS INLINE
  return topogrid::edge_limits_for(d_half, l_half);
}

inline topogrid::edge_vector as_edge_vector(vec16 v) {
#pragma HLS INLINE
  topogrid::edge_vector e = {has_vector(v), v.dx, v.dy};
  return e;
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
  const topogrid::edge_vector cv = as_edge_vector(c);
  if (lim.egvg) {
    if (topogrid::beyond_egvg(cv, lim.l2_floor)) return false;
    bool boundary = false;
  NEIGHBOURS:
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) {
#pragma HLS UNROLL
        if ((r != 1 || k != 1) && topogrid::beyond_egvg(as_edge_vector(win[r][k]), lim.l2_floor)) boundary = true;
      }
    if (boundary) return true;
  }
  const vec16 right = win[1][2], below = win[2][1];
  const uint32_t mr2 = topogrid::jump2(cv, as_edge_vector(right)), md2 = topogrid::jump2(cv, as_edge_vector(below));
  const bool along_x = topogrid::jump_along_x(mr2, md2);
  if ((along_x ? mr2 : md2) < lim.m_min2) return false;  // also when that neighbour is outside
  const vec16 n = along_x ? right : below;
  const int32_t ax = topogrid::seeds_midpoint(x + c.dx, x + (along_x ? 1 : 0) + n.dx);
  const int32_t ay = topogrid::seeds_midpoint(y + c.dy, y + (along_x ? 0 : 1) + n.dy);
  if (ax < 0 || ay < 0 || ax >= w || ay >= h) return true;
  return topogrid::passage_clear(as_edge_vector(at(ax, ay)), lim.mp_min2);
}

}  // namespace topogrid_hls

#endif
