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
  explicit vedm_pass(workspace<T>& ws) : ws_(ws), box_(ws.box) {}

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
      const bool up = y > box_.y0;
      for (int32_t x = box_.x0; x <= box_.x1; ++x) {
        if (!updatable(x, y)) continue;
        best_vector b = current(x, y);
        if (x > box_.x0) take(b, x - 1, y, -1, 0);
        if (up) {
          if (x > box_.x0) take(b, x - 1, y - 1, -1, -1);
          take(b, x, y - 1, 0, -1);
          if (x < box_.x1) take(b, x + 1, y - 1, 1, -1);
        }
        store(x, y, b);
      }
      for (int32_t x = box_.x1 - 1; x >= box_.x0; --x) {
        if (!updatable(x, y)) continue;
        best_vector b = current(x, y);
        take(b, x + 1, y, 1, 0);
        store(x, y, b);
      }
    }
  }

  void backward() {
    for (int32_t y = box_.y1; y >= box_.y0; --y) {
      const bool down = y < box_.y1;
      for (int32_t x = box_.x1; x >= box_.x0; --x) {
        if (!updatable(x, y)) continue;
        best_vector b = current(x, y);
        if (x < box_.x1) take(b, x + 1, y, 1, 0);
        if (down) {
          if (x > box_.x0) take(b, x - 1, y + 1, -1, 1);
          take(b, x, y + 1, 0, 1);
          if (x < box_.x1) take(b, x + 1, y + 1, 1, 1);
        }
        store(x, y, b);
      }
      for (int32_t x = box_.x0 + 1; x <= box_.x1; ++x) {
        if (!updatable(x, y)) continue;
        best_vector b = current(x, y);
        take(b, x - 1, y, -1, 0);
        store(x, y, b);
      }
    }
  }

 private:
  bool updatable(int32_t x, int32_t y) const { return (ws_.at(x, y).flags & flag::reached) != 0; }

  best_vector current(int32_t x, int32_t y) const {
    const cell<T>& c = ws_.at(x, y);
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

  void take(best_vector& b, int32_t nx, int32_t ny, int32_t ox, int32_t oy) const {
    const cell<T>& n = ws_.at(nx, ny);
    if (n.dx == coord_traits<T>::none) return;
    relax(b, n.dx, n.dy, ox, oy);
  }

  void store(int32_t x, int32_t y, const best_vector& b) {
    if (b.n2 == UINT32_MAX) return;
    cell<T>& c = ws_.at(x, y);
    c.dx = static_cast<T>(b.x);  // |b.x| < box width <= coord_traits<T>::max_box
    c.dy = static_cast<T>(b.y);
  }

  workspace<T>& ws_;
  const zone_box box_;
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
