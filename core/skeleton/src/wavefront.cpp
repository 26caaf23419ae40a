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

// Step 3 as a span flood fill. The reached set is the 4-connected free component of the origin
// inside the range disk, which does not depend on the order of the visits; filling whole
// spans reads and writes the rows in raster order, where a breadth-first FIFO in L1 rings hops
// between rows at every pixel.
//
// A span is a maximal run of free, in-range pixels of one row. Spans are filled whole, so a
// row's reached pixels are always whole spans: a free, in-range pixel that is not reached
// starts a span nobody has filled. Filled spans wait on a stack linked through the dx, dy words
// of their leftmost pixel (relative to the box, so the link fits in T), one link per span: no
// queue beyond the three integers per pixel. Popping a span scans the rows above and below it
// (one column wider on each side, for the diagonal neighbours) once: it fills the spans it
// finds there and marks the occupied pixels as seeds, which are thereby exactly the occupied
// 8-neighbours of reached pixels.
template <typename T, typename V>
class span_fill {
 public:
  span_fill(const grid_view<V>& grid, const skeleton_params& p, workspace<T>& ws)
      : grid_(grid),
        p_(p),
        ws_(ws),
        r2_(p.range_px * p.range_px),
        stride_(grid.stride ? grid.stride : grid.width) {}

  void run() {
    int32_t lo = 0, hi = 0;
    disk_columns(p_.origin_y, lo, hi);
    fill_span(p_.origin_x, p_.origin_y, lo, hi);
    while (has_top_) {
      const int32_t y = top_y_, a = top_x_;
      cell<T>* row = &ws_.at(0, y);
      has_top_ = row[a].dx != coord_traits<T>::none;
      top_x_ = ws_.box.x0 + row[a].dx;
      top_y_ = ws_.box.y0 + row[a].dy;
      int32_t b = a;
      while (b < ws_.box.x1 && (row[b + 1].flags & flag::reached)) ++b;
      const V* cells = grid_row(y);
      if (a > ws_.box.x0) seed_if_occupied(row[a - 1], cells[a - 1]);
      if (b < ws_.box.x1) seed_if_occupied(row[b + 1], cells[b + 1]);
      if (y > ws_.box.y0) scan_neighbour_row(y - 1, a, b);
      if (y < ws_.box.y1) scan_neighbour_row(y + 1, a, b);
    }
  }

 private:
  const V* grid_row(int32_t y) const { return grid_.cells + y * stride_; }
  bool free_cell(V v) const { return !is_occupied(v, p_.binarize); }

  // The columns of row y inside the range disk, clipped to the box; lo > hi when none.
  void disk_columns(int32_t y, int32_t& lo, int32_t& hi) const {
    const int32_t ddy = y - p_.origin_y, rest = r2_ - ddy * ddy;
    if (rest < 0) {
      lo = 1;
      hi = 0;
      return;
    }
    const int32_t half = isqrt(rest);
    lo = p_.origin_x - half > ws_.box.x0 ? p_.origin_x - half : ws_.box.x0;
    hi = p_.origin_x + half < ws_.box.x1 ? p_.origin_x + half : ws_.box.x1;
  }

  void seed_if_occupied(cell<T>& c, V v) {
    if (!(c.flags & (flag::reached | flag::seed)) && !free_cell(v)) mark_seed(c, ws_);
  }

  // Fills the span of row y through the free, unreached pixel x (lo <= x <= hi) and pushes it.
  // Returns its last column.
  int32_t fill_span(int32_t x, int32_t y, int32_t lo, int32_t hi) {
    const V* cells = grid_row(y);
    cell<T>* row = &ws_.at(0, y);
    int32_t l = x, r = x;
    while (l > lo && free_cell(cells[l - 1])) --l;
    while (r < hi && free_cell(cells[r + 1])) ++r;
    for (int32_t i = l; i <= r; ++i) row[i].flags = flag::reached;
    ws_.reached += static_cast<uint32_t>(r - l + 1);
    // The link to the span below it on the stack (none: the bottom), relative to the box.
    row[l].dx = has_top_ ? static_cast<T>(top_x_ - ws_.box.x0) : coord_traits<T>::none;
    row[l].dy = has_top_ ? static_cast<T>(top_y_ - ws_.box.y0) : coord_traits<T>::none;
    has_top_ = true;
    top_x_ = l;
    top_y_ = y;
    return r;
  }

  // Row ny next to the span [a, b]: fills the spans that touch it from above or below and
  // marks the occupied pixels next to it (columns a - 1 .. b + 1) as seeds.
  void scan_neighbour_row(int32_t ny, int32_t a, int32_t b) {
    int32_t lo = 0, hi = 0;
    disk_columns(ny, lo, hi);
    const V* cells = grid_row(ny);
    cell<T>* row = &ws_.at(0, ny);
    const int32_t x0 = a > ws_.box.x0 ? a - 1 : a, x1 = b < ws_.box.x1 ? b + 1 : b;
    for (int32_t x = x0; x <= x1; ++x) {
      if (row[x].flags & (flag::reached | flag::seed)) continue;
      if (!free_cell(cells[x])) {
        mark_seed(row[x], ws_);
      } else if (x >= a && x <= b && x >= lo && x <= hi) {
        x = fill_span(x, ny, lo, hi);
      }
    }
  }

  const grid_view<V>& grid_;
  const skeleton_params& p_;
  workspace<T>& ws_;
  const int32_t r2_;
  const int32_t stride_;
  bool has_top_ = false;
  int32_t top_x_ = 0, top_y_ = 0;
};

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
    span_fill<T, V>(grid, p, ws).run();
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
