// Step 5: which reached pixels lie on an edge a robot of size D can traverse.
#include "topogrid/steps.h"
#include "topogrid/vedm_kernel.h"

namespace topogrid {
namespace {

struct vector_at {
  bool valid;
  int32_t x, y;
};

template <typename T>
inline vector_at vector_of(const cell<T>& c) {
  vector_at v = {c.dx != coord_traits<T>::none, c.dx, c.dy};  // none: not reached, or no seed
  return v;
}

template <typename T>
inline vector_at get(const workspace<T>& ws, int32_t x, int32_t y) {
  if (!ws.box.contains(x, y)) return vector_at{false, 0, 0};
  return vector_of(ws.at(x, y));
}

// Extended GVG: true when a neighbour's clearance exceeds L while this pixel's does not.
template <typename T>
inline bool on_egvg_boundary(const workspace<T>& ws, int32_t x, int32_t y, uint32_t l2_floor) {
  for (int32_t dy = -1; dy <= 1; ++dy) {
    for (int32_t dx = -1; dx <= 1; ++dx) {
      if (dx == 0 && dy == 0) continue;
      const vector_at n = get(ws, x + dx, y + dy);
      if (n.valid && norm2(n.x, n.y) > l2_floor) return true;
    }
  }
  return false;
}

}  // namespace

template <typename T>
status edge_test(workspace<T>& ws, const skeleton_params& p) {
  const status bound = ws.check();
  if (bound != status::ok) return bound;
  if (ws.stage < 4) return status::not_ready;
  if (p.robot_radius_half_px < 2 || p.robot_radius_half_px > max_half_px) return status::bad_robot_radius;
  if (p.egvg_distance_half_px > max_half_px) return status::bad_range;
  // robot_radius_half_px is D in half pixels, i.e. 2D in whole pixels, so
  // M >= 2D  <=>  M^2 >= diameter^2;  M' >= D  <=>  M'^2 >= ceil(diameter^2 / 4).
  const uint32_t robot_diameter_px = p.robot_radius_half_px;
  ws.robot_radius_half_px = p.robot_radius_half_px;  // for build_graph; before the loop, which p stays out of
  const uint32_t m_min2 = robot_diameter_px * robot_diameter_px;
  const uint32_t mp_min2 = m_min2 / 4u + ((m_min2 % 4u) != 0u ? 1u : 0u);
  const bool egvg = p.egvg_distance_half_px != 0;
  const uint32_t l2_floor =
      egvg ? (p.egvg_distance_half_px * p.egvg_distance_half_px) / 4u : 0u;  // |V| > L <=> |V|^2 > this
  uint32_t edges = 0;
  const vector_at missing = {false, 0, 0};
  const int32_t last = ws.box.width() - 1;
  for (int32_t y = ws.box.y0; y <= ws.box.y1; ++y) {
    cell<T>* row = &ws.at(ws.box.x0, y);
    const cell<T>* below = y < ws.box.y1 ? row + ws.width : nullptr;
    for (int32_t i = 0; i <= last; ++i) {
      const int32_t x = ws.box.x0 + i;
      cell<T>& c = row[i];
      c.flags = static_cast<typename coord_traits<T>::flags_type>(c.flags & ~flag::edge);
      if (!(c.flags & flag::reached)) continue;
      const vector_at v = vector_of(c);
      if (!v.valid) continue;
      if (egvg) {
        if (norm2(v.x, v.y) > l2_floor) continue;
        if (on_egvg_boundary(ws, x, y, l2_floor)) {
          c.flags = static_cast<typename coord_traits<T>::flags_type>(c.flags | flag::edge);
          ++edges;
          continue;
        }
      }
      // The biased Jacobian: differences to the right and lower neighbours (a missing
      // neighbour gives no evidence of an edge).
      const vector_at r = i < last ? vector_of(row[i + 1]) : missing;
      const vector_at d = below ? vector_of(below[i]) : missing;
      const uint32_t mr2 = r.valid ? norm2(r.x - v.x, r.y - v.y) : 0u;
      const uint32_t md2 = d.valid ? norm2(d.x - v.x, d.y - v.y) : 0u;
      const bool along_x = mr2 >= md2;
      if ((along_x ? mr2 : md2) < m_min2) continue;
      // The average pixel is the midpoint of the two seeds: s0 = p + V, s1 = n + V(n).
      const vector_at& n = along_x ? r : d;
      const int32_t sx2 = 2 * x + v.x + n.x + (along_x ? 1 : 0);
      const int32_t sy2 = 2 * y + v.y + n.y + (along_x ? 0 : 1);
      const vector_at a = get(ws, (sx2 + 1) >> 1, (sy2 + 1) >> 1);  // round half up
      // Outside the zone there is no evidence against the passage: the test passes.
      if (a.valid && norm2(a.x, a.y) < mp_min2) continue;
      c.flags = static_cast<typename coord_traits<T>::flags_type>(c.flags | flag::edge);
      ++edges;
    }
  }
  ws.edges = edges;
  ws.stage = 5;
  return status::ok;
}

template <typename T, typename V>
status extract_skeleton(const grid_view<V>& grid, const skeleton_params& params, workspace<T>& ws) {
  status s = wavefront(grid, params, ws);
  if (s != status::ok) return s;
  s = vector_distance_map(ws);
  if (s != status::ok) return s;
  return edge_test(ws, params);
}

template status edge_test<int16_t>(workspace<int16_t>&, const skeleton_params&);
template status edge_test<int8_t>(workspace<int8_t>&, const skeleton_params&);
template status extract_skeleton<int16_t, int8_t>(const grid_view<int8_t>&, const skeleton_params&,
                                                  workspace<int16_t>&);
template status extract_skeleton<int16_t, int16_t>(const grid_view<int16_t>&, const skeleton_params&,
                                                   workspace<int16_t>&);
template status extract_skeleton<int8_t, int8_t>(const grid_view<int8_t>&, const skeleton_params&,
                                                 workspace<int8_t>&);
template status extract_skeleton<int8_t, int16_t>(const grid_view<int16_t>&, const skeleton_params&,
                                                  workspace<int8_t>&);

}  // namespace topogrid
