// Step 4: Danielsson's 8-neighbour vector Euclidean distance map (8SSEDT), two raster passes
// over the zone box. Only reached pixels are updated; seeds are fixed at (0, 0); candidates
// come only from pixels that already hold a vector, so nothing propagates through pixels the
// wavefront did not reach.
//
// Order (the HLS kernel follows it exactly):
//   forward,  rows top to bottom:  left to right from W, NW, N, NE; then right to left from E
//   backward, rows bottom to top:  right to left from E, SW, S, SE; then left to right from W
#include "topogrid/steps.h"
#include "topogrid/vedm_kernel.h"

namespace topogrid {
namespace {

template <typename T>
class vedm_pass {
 public:
  explicit vedm_pass(workspace<T>& ws) : ws_(ws), box_(ws.box), last_(ws.box.width() - 1) {}

  void init() {
    const T none = coord_traits<T>::none;
    for (int32_t y = box_.y0; y <= box_.y1; ++y) {
      cell<T>* row = &ws_.at(box_.x0, y);
      for (int32_t i = 0, n = box_.width(); i < n; ++i) {
        const bool seed = (row[i].flags & flag::seed) != 0;
        row[i].dx = seed ? 0 : none;
        row[i].dy = seed ? 0 : none;
      }
    }
  }

  void forward() {
    for (int32_t y = box_.y0; y <= box_.y1; ++y) {
      cell<T>* row = &ws_.at(box_.x0, y);
      const cell<T>* up = y > box_.y0 ? &ws_.at(box_.x0, y - 1) : nullptr;
      // Left to right from W, NW, N, NE (the first and last columns lack some of them).
      for (int32_t i = 0; i <= last_; ++i) {
        if (!(row[i].flags & flag::reached)) continue;
        best_vector b = current(row[i]);
        if (i > 0) take(b, row[i - 1], -1, 0);
        if (up) {
          if (i > 0) take(b, up[i - 1], -1, -1);
          take(b, up[i], 0, -1);
          if (i < last_) take(b, up[i + 1], 1, -1);
        }
        store(row[i], b);
      }
      // Right to left from E.
      for (int32_t i = last_ - 1; i >= 0; --i) {
        if (!(row[i].flags & flag::reached)) continue;
        best_vector b = current(row[i]);
        take(b, row[i + 1], 1, 0);
        store(row[i], b);
      }
    }
  }

  void backward() {
    for (int32_t y = box_.y1; y >= box_.y0; --y) {
      cell<T>* row = &ws_.at(box_.x0, y);
      const cell<T>* down = y < box_.y1 ? &ws_.at(box_.x0, y + 1) : nullptr;
      // Right to left from E, SW, S, SE.
      for (int32_t i = last_; i >= 0; --i) {
        if (!(row[i].flags & flag::reached)) continue;
        best_vector b = current(row[i]);
        if (i < last_) take(b, row[i + 1], 1, 0);
        if (down) {
          if (i > 0) take(b, down[i - 1], -1, 1);
          take(b, down[i], 0, 1);
          if (i < last_) take(b, down[i + 1], 1, 1);
        }
        store(row[i], b);
      }
      // Left to right from W.
      for (int32_t i = 1; i <= last_; ++i) {
        if (!(row[i].flags & flag::reached)) continue;
        best_vector b = current(row[i]);
        take(b, row[i - 1], -1, 0);
        store(row[i], b);
      }
    }
  }

 private:
  static best_vector current(const cell<T>& c) {
    best_vector b;
    if (c.dx == coord_traits<T>::none) {
      b.x = b.y = 0;
      b.n2 = UINT32_MAX;
    } else {
      b.x = c.dx;
      b.y = c.dy;
      b.n2 = norm2(c.dx, c.dy);
    }
    return b;
  }

  static void take(best_vector& b, const cell<T>& n, int32_t ox, int32_t oy) {
    if (n.dx == coord_traits<T>::none) return;
    relax(b, n.dx, n.dy, ox, oy);
  }

  static void store(cell<T>& c, const best_vector& b) {
    if (b.n2 == UINT32_MAX) return;
    c.dx = static_cast<T>(b.x);  // |b.x| < box width <= coord_traits<T>::max_box
    c.dy = static_cast<T>(b.y);
  }

  workspace<T>& ws_;
  const zone_box box_;
  const int32_t last_;  // index of the box's last column within a row
};

}  // namespace

template <typename T>
status vector_distance_map(workspace<T>& ws) {
  if (ws.cells == nullptr) return status::bad_argument;
  if (ws.stage < 3) return status::not_ready;
  vedm_pass<T> pass(ws);
  pass.init();
  pass.forward();
  pass.backward();
  ws.stage = 4;
  return status::ok;
}

template status vector_distance_map<int16_t>(workspace<int16_t>&);
template status vector_distance_map<int8_t>(workspace<int8_t>&);

}  // namespace topogrid
