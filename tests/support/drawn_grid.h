#ifndef TOPOGRID_TESTS_DRAWN_GRID_H
#define TOPOGRID_TESTS_DRAWN_GRID_H
// Test support: synthetic occupancy grids drawn with rectangles (OccupancyGrid values:
// 0 free, 100 occupied, -1 unknown), and the core run on them in either integer mode.
#include <stdint.h>

#include <vector>

#include "topogrid/detail/workspace_access.h"
#include "topogrid/steps.h"

namespace topogrid_test {

constexpr int8_t kFree = 0;
constexpr int8_t kWall = 100;
constexpr int8_t kUnknown = -1;

// A fixed linear congruential generator: random grids are the same on every run and machine.
struct lcg {
  uint32_t state;
  uint32_t next() { return state = state * 1664525u + 1013904223u; }
};

struct drawn_grid {
  int32_t width, height;
  std::vector<int8_t> cells;
  drawn_grid(int32_t w, int32_t h, int8_t fill = kFree)
      : width(w), height(h), cells(static_cast<size_t>(w) * static_cast<size_t>(h), fill) {}
  int8_t& at(int32_t x, int32_t y) {
    return cells[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
  }
  // Fills [x0, x1] x [y0, y1], inclusive, clipped to the grid.
  void rect(int32_t x0, int32_t y0, int32_t x1, int32_t y1, int8_t v) {
    for (int32_t y = y0 < 0 ? 0 : y0; y <= y1 && y < height; ++y)
      for (int32_t x = x0 < 0 ? 0 : x0; x <= x1 && x < width; ++x) at(x, y) = v;
  }
  // Occupies each cell with probability density / 256, frees the others.
  void scatter(lcg& rng, uint32_t density) {
    for (auto& c : cells) c = (rng.next() >> 24) < density ? kWall : kFree;
  }
  // A closed wall of thickness 1 around [x0, x1] x [y0, y1].
  void box(int32_t x0, int32_t y0, int32_t x1, int32_t y1, int8_t v = kWall) {
    rect(x0, y0, x1, y0, v);
    rect(x0, y1, x1, y1, v);
    rect(x0, y0, x0, y1, v);
    rect(x1, y0, x1, y1, v);
  }
  topogrid::grid_view<int8_t> view() const {
    topogrid::grid_view<int8_t> g;
    g.cells = cells.data();
    g.width = width;
    g.height = height;
    return g;
  }
};

// A workspace with its storage, in the mode of T.
template <typename T>
struct owned_workspace {
  std::vector<topogrid::cell<T>> storage;
  topogrid::workspace<T> ws;
  owned_workspace(int32_t w, int32_t h) : storage(static_cast<size_t>(w) * static_cast<size_t>(h)) {
    topogrid::workspace_init(ws, storage.data(), storage.size(), w, h);
  }
  // For a vector field or skeleton drawn by hand instead of the steps that make it: the state
  // those steps would leave (their box and the last step done).
  void assume_done(const topogrid::zone_box& box, uint8_t stage) {
    topogrid::workspace_state& s = topogrid::detail::state_of(ws);
    s.box = box;
    s.stage = stage;
  }
};

inline topogrid::skeleton_params params_at(int32_t ox, int32_t oy, int32_t range,
                                           uint32_t robot_radius_half_px) {
  topogrid::skeleton_params p;
  p.origin_x = ox;
  p.origin_y = oy;
  p.range_px = range;
  p.robot_radius_half_px = robot_radius_half_px;
  p.binarize = topogrid::occupancy_grid_binarization();
  return p;
}

template <typename T>
int count_flag(const topogrid::workspace<T>& ws, uint8_t f) {
  int n = 0;
  for (int32_t y = 0; y < ws.height(); ++y)
    for (int32_t x = 0; x < ws.width(); ++x)
      if (ws.flags_at(x, y) & f) ++n;
  return n;
}

}  // namespace topogrid_test

#endif
