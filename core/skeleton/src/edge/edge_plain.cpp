// Step 5, the specification: every pixel of the zone box tested by the rule as it is stated
// (topogrid/edge_rule.h), its neighbours read with the box checked. Every target without a
// faster variant runs it, and every variant is held to it (tests/variants).
#include "edge/edge_cells.h"
#include "edge/edge_variants.h"

namespace topogrid {
namespace edge {
namespace {

// The Extended GVG's second rule: one of the eight neighbours has |V| > L.
template <typename T>
bool on_egvg_boundary(const workspace<T>& ws, int32_t x, int32_t y, uint32_t l2_floor) {
  for (int32_t dy = -1; dy <= 1; ++dy) {
    for (int32_t dx = -1; dx <= 1; ++dx) {
      if ((dx != 0 || dy != 0) && beyond_egvg(vector_at(ws, x + dx, y + dy), l2_floor)) return true;
    }
  }
  return false;
}

// Whether the pixel at (x, y) lies on an edge.
template <typename T>
bool edge_at(const workspace<T>& ws, int32_t x, int32_t y, const edge_limits& lim) {
  const cell<T>& c = ws.at(x, y);
  if (!has_vector(c)) return false;
  const edge_vector v = vector_of(c);
  if (lim.egvg) {
    if (beyond_egvg(v, lim.l2_floor)) return false;
    if (on_egvg_boundary(ws, x, y, lim.l2_floor)) return true;
  }
  // M: the larger jump, to the right or the lower neighbour
  const uint32_t right2 = jump2(v, vector_at(ws, x + 1, y)), lower2 = jump2(v, vector_at(ws, x, y + 1));
  const bool along_x = jump_along_x(right2, lower2);
  if ((along_x ? right2 : lower2) < lim.m_min2) return false;  // a jump of 0: no such neighbour
  // M': the average pixel of the seeds of c and of that neighbour, which lies in the box
  return passage_fits(ws, x, y, c, along_x ? ws.at(x + 1, y) : ws.at(x, y + 1), along_x, lim.mp_min2);
}

}  // namespace

template <typename T>
uint32_t part_plain(workspace<T>& ws, const zone_box& part, const edge_limits& lim) {
  uint32_t edges = 0;
  for (int32_t y = part.y0; y <= part.y1; ++y) {
    for (int32_t x = part.x0; x <= part.x1; ++x) {
      const bool edge = edge_at(ws, x, y, lim);
      cell<T>& c = ws.at(x, y);
      c.flags = with_edge<T>(c.flags, edge);
      edges += edge ? 1u : 0u;
    }
  }
  return edges;
}

template <typename T>
uint32_t rows_plain(workspace<T>& ws, const edge_limits& lim) {
  return part_plain(ws, ws.box(), lim);
}

template uint32_t part_plain<int16_t>(workspace<int16_t>&, const zone_box&, const edge_limits&);
template uint32_t part_plain<int8_t>(workspace<int8_t>&, const zone_box&, const edge_limits&);
template uint32_t rows_plain<int16_t>(workspace<int16_t>&, const edge_limits&);
template uint32_t rows_plain<int8_t>(workspace<int8_t>&, const edge_limits&);

}  // namespace edge
}  // namespace topogrid
