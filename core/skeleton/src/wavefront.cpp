// Step 3 (wavefront) and step 3' (every occupied pixel a seed).
#include "topogrid/steps.h"

namespace topogrid {
namespace {

inline int32_t max32(int32_t a, int32_t b) {
  return a > b ? a : b;
}
inline int32_t min32(int32_t a, int32_t b) {
  return a < b ? a : b;
}

template <typename T>
void clear_box(workspace<T>& ws) {
  const T none = coord_traits<T>::none;
  for (int32_t y = ws.box.y0; y <= ws.box.y1; ++y) {
    cell<T>* row = &ws.at(ws.box.x0, y);
    for (int32_t i = 0, n = ws.box.width(); i < n; ++i) {
      row[i].dx = none;
      row[i].dy = none;
      row[i].flags = 0;
    }
  }
}

template <typename T>
inline void mark_seed(cell<T>& c, workspace<T>& ws) {
  c.flags = static_cast<typename coord_traits<T>::flags_type>(c.flags | flag::seed);
  c.dx = 0;
  c.dy = 0;
  ++ws.seeds;
}

// Appends the free pixel (nx, ny) to the FIFO when it is new and inside the range disk.
// Occupied pixels are left for mark_seeds: they never enter the FIFO.
template <typename T, typename V>
inline void visit(const grid_view<V>& grid, const skeleton_params& p, workspace<T>& ws, int32_t nx,
                  int32_t ny, int32_t& tx, int32_t& ty) {
  cell<T>& n = ws.at(nx, ny);
  if (n.flags & flag::reached) return;
  const int32_t ddx = nx - p.origin_x, ddy = ny - p.origin_y;
  if (ddx * ddx + ddy * ddy > p.range_px * p.range_px) return;
  if (is_occupied(grid.at(nx, ny), p.binarize)) return;
  n.flags = flag::reached;
  n.dx = coord_traits<T>::none;
  cell<T>& tail = ws.at(tx, ty);
  tail.dx = static_cast<T>(nx - ws.box.x0);  // the link, relative to the box: fits in T
  tail.dy = static_cast<T>(ny - ws.box.y0);
  tx = nx;
  ty = ny;
  ++ws.reached;
}

// Breadth-first through 4-neighbours: in open space its passes are the growing L1 rings.
template <typename T, typename V>
void breadth_first(const grid_view<V>& grid, const skeleton_params& p, workspace<T>& ws) {
  const zone_box& box = ws.box;
  int32_t hx = p.origin_x, hy = p.origin_y;  // FIFO head
  int32_t tx = hx, ty = hy;                  // FIFO tail
  ws.at(hx, hy).flags = flag::reached;
  ws.reached = 1;
  for (;;) {
    // The box holds the grid's part of the range disk plus one pixel, so these tests are the
    // grid border's.
    if (hx < box.x1) visit(grid, p, ws, hx + 1, hy, tx, ty);
    if (hx > box.x0) visit(grid, p, ws, hx - 1, hy, tx, ty);
    if (hy < box.y1) visit(grid, p, ws, hx, hy + 1, tx, ty);
    if (hy > box.y0) visit(grid, p, ws, hx, hy - 1, tx, ty);
    // Pop only now: while the head is also the tail, its link is written above.
    const cell<T>& head = ws.at(hx, hy);
    if (head.dx == coord_traits<T>::none) break;
    const int32_t next_x = box.x0 + head.dx, next_y = box.y0 + head.dy;
    hx = next_x;
    hy = next_y;
  }
}

// The seeds: occupied pixels with a reached 8-neighbour, found by one raster pass over the box
// (cheaper than testing the 8 neighbours of every pixel the FIFO pops).
template <typename T, typename V>
void mark_seeds(const grid_view<V>& grid, const skeleton_params& p, workspace<T>& ws) {
  const zone_box& box = ws.box;
  for (int32_t y = box.y0; y <= box.y1; ++y) {
    const int32_t ya = y > box.y0 ? y - 1 : y, yb = y < box.y1 ? y + 1 : y;
    for (int32_t x = box.x0; x <= box.x1; ++x) {
      cell<T>& c = ws.at(x, y);
      if (c.flags & flag::reached) continue;
      const int32_t xa = x > box.x0 ? x - 1 : x, xb = x < box.x1 ? x + 1 : x;
      bool next_to_zone = false;
      for (int32_t j = ya; j <= yb && !next_to_zone; ++j)
        for (int32_t i = xa; i <= xb; ++i)
          if (ws.at(i, j).flags & flag::reached) {
            next_to_zone = true;
            break;
          }
      if (next_to_zone && is_occupied(grid.at(x, y), p.binarize)) mark_seed(c, ws);
    }
  }
}

template <typename T, typename V>
void mark_all_occupied(const grid_view<V>& grid, const skeleton_params& p, workspace<T>& ws) {
  const int32_t r2 = p.range_px * p.range_px;
  for (int32_t y = ws.box.y0; y <= ws.box.y1; ++y) {
    const int32_t ddy = y - p.origin_y;
    for (int32_t x = ws.box.x0; x <= ws.box.x1; ++x) {
      const int32_t ddx = x - p.origin_x;
      if (ddx * ddx + ddy * ddy > r2) continue;
      cell<T>& c = ws.at(x, y);
      if (is_occupied(grid.at(x, y), p.binarize)) {
        mark_seed(c, ws);
      } else {
        c.flags = flag::reached;
        ++ws.reached;
      }
    }
  }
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
  const int32_t reach = p.range_px + 1;  // seeds lie one pixel beyond the range
  const int32_t bw = min32(width - 1, p.origin_x + reach) - max32(0, p.origin_x - reach) + 1;
  const int32_t bh = min32(height - 1, p.origin_y + reach) - max32(0, p.origin_y - reach) + 1;
  if (bw > coord_traits<T>::max_box || bh > coord_traits<T>::max_box) return status::zone_too_large;
  return status::ok;
}

template <typename T, typename V>
status wavefront(const grid_view<V>& grid, const skeleton_params& p, workspace<T>& ws) {
  ws.stage = 0;
  ws.reached = ws.seeds = ws.edges = 0;
  ws.box = zone_box{0, 0, -1, -1};  // step 3 sets the box: an old one is no reason to refuse
  const status bound = ws.check();
  if (bound != status::ok) return bound;
  if (grid.cells == nullptr || !grid.stride_fits()) return status::bad_argument;
  if (grid.width != ws.width || grid.height != ws.height) return status::bad_size;
  const status s = check_params<T>(ws.width, ws.height, p);
  if (s != status::ok) return s;
  const int32_t reach = p.range_px + 1;
  ws.box.x0 = max32(0, p.origin_x - reach);
  ws.box.y0 = max32(0, p.origin_y - reach);
  ws.box.x1 = min32(ws.width - 1, p.origin_x + reach);
  ws.box.y1 = min32(ws.height - 1, p.origin_y + reach);
  ws.origin_x = p.origin_x;
  ws.origin_y = p.origin_y;
  clear_box(ws);
  if (p.all_occupied) {
    mark_all_occupied(grid, p, ws);
  } else {
    if (is_occupied(grid.at(p.origin_x, p.origin_y), p.binarize)) return status::origin_occupied;
    breadth_first(grid, p, ws);
    mark_seeds(grid, p, ws);
  }
  ws.stage = 3;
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
