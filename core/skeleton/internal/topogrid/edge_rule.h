#ifndef TOPOGRID_EDGE_RULE_H
#define TOPOGRID_EDGE_RULE_H
// The per-pixel rule of step 5 on plain integers, shared by every variant of the core's edge
// test (core/skeleton/src/edge/) and by the HLS kernel in hls/, so that all of them give the
// same edges bit for bit. Nothing here knows the workspace: the caller reads the vectors.
//
// A pixel c at (x, y) with a vector V(c) (it was reached and has a nearest seed) lies on an edge
// a robot of radius D can traverse when, with n its right neighbour (x + 1, y) or its lower one
// (x, y + 1), whichever has the larger jump M = |V(n) - V(c)| (the right one on a tie):
//   M >= 2D   the two nearest obstacles are at least a robot's width apart, and
//   M' >= D   the average pixel a, the midpoint of the two seeds c + V(c) and n + V(n) (rounded
//             half up), is at least D from its own nearest obstacle: M' = |V(a)|.
// With the Extended GVG (L > 0) two rules come first: |V(c)| > L, never an edge; else, when one
// of the eight neighbours has |V| > L, always an edge.
// A neighbour outside the zone box or without a vector gives no evidence of an edge (its jump
// is 0); an average pixel outside the box or without a vector gives none against one (M'
// passes). Every comparison is on squares, in uint32.
#include <stdint.h>

#include "topogrid/vedm_kernel.h"

namespace topogrid {

// The thresholds of the test, squared.
struct edge_limits {
  uint32_t m_min2;    // M >= 2D  <=>  M^2 >= m_min2
  uint32_t mp_min2;   // M' >= D  <=>  M'^2 >= mp_min2
  uint32_t l2_floor;  // |V| > L  <=>  |V|^2 > l2_floor
  bool egvg;          // L given (the Extended GVG)
};

// From D and L in half pixels (skeleton_params: D in 2 .. 65535, L in 0 .. 65535, 0 for no
// Extended GVG), so every square fits in uint32.
inline edge_limits edge_limits_for(uint32_t robot_radius_half_px, uint32_t egvg_distance_half_px) {
  // D in half pixels is 2D in whole pixels, the robot's diameter: M >= 2D <=> M^2 >= diameter^2,
  // M' >= D <=> M'^2 >= ceil(diameter^2 / 4).
  const uint32_t robot_diameter_px = robot_radius_half_px;
  edge_limits lim;
  lim.m_min2 = robot_diameter_px * robot_diameter_px;
  lim.mp_min2 = lim.m_min2 / 4u + ((lim.m_min2 % 4u) != 0u ? 1u : 0u);
  lim.egvg = egvg_distance_half_px != 0;
  // L in half pixels, halved and squared, rounded down: |V|^2 > floor(L^2) <=> |V| > L
  lim.l2_floor = lim.egvg ? (egvg_distance_half_px * egvg_distance_half_px) / 4u : 0u;
  return lim;
}

// A pixel's vector as the rule reads it: valid is false outside the zone box and for a pixel
// without a vector.
struct edge_vector {
  bool valid;
  int32_t x, y;
};

// M^2 = |V(n) - V(c)|^2 for a pixel c with a vector; 0 when n has none.
TOPOGRID_ALWAYS_INLINE uint32_t jump2(const edge_vector& c, const edge_vector& n) {
  return n.valid ? norm2(n.x - c.x, n.y - c.y) : 0u;
}

// Which neighbour the test follows: the right one when its jump is at least the lower one's.
TOPOGRID_ALWAYS_INLINE bool jump_along_x(uint32_t right_jump2, uint32_t lower_jump2) {
  return right_jump2 >= lower_jump2;
}

// One coordinate of the average pixel: the midpoint of the two seeds' coordinates, rounded
// half up. The shift is arithmetic (floor) on every compiler the project uses, so the frame
// (grid or zone box) does not matter.
TOPOGRID_ALWAYS_INLINE int32_t seeds_midpoint(int32_t s0, int32_t s1) {
  return (s0 + s1 + 1) >> 1;
}

// M' >= D, given the average pixel's vector.
TOPOGRID_ALWAYS_INLINE bool passage_clear(const edge_vector& average, uint32_t mp_min2) {
  return !(average.valid && norm2(average.x, average.y) < mp_min2);
}

// |V| > L, for the Extended GVG's two rules (false for a pixel without a vector).
TOPOGRID_ALWAYS_INLINE bool beyond_egvg(const edge_vector& v, uint32_t l2_floor) {
  return v.valid && norm2(v.x, v.y) > l2_floor;
}

}  // namespace topogrid

#endif
