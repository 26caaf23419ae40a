// Step 4: Danielsson's 8-neighbour vector Euclidean distance map (8SSEDT), raster passes over
// the zone box. Only reached pixels are updated; seeds are fixed at (0, 0); candidates come
// only from pixels that already hold a vector, so nothing propagates through pixels the
// wavefront did not reach.
//
// Order (the HLS kernel follows it exactly; with strict-less replacement it fixes the result):
//   forward,  rows top to bottom:  left to right from W, NW, N, NE; then right to left from E
//   backward, rows bottom to top:  right to left from E, SW, S, SE; then left to right from W
//
// One forward and one backward pass follow every path that goes down and then up; a zone that
// is concave where its boundary holds no seed (the range circle, the grid border) can need a
// path that goes up and then down again. So the pair of passes is repeated while it leaves a
// reached pixel without a vector and gave at least one pixel its first vector: with a seed in
// the zone every reached pixel then has a vector (a pair gives a vector to every pixel
// next to one that has one, so each repeat makes progress; a zone without seeds stops after
// the first pair). On the bundled
// maps one pair almost always suffices, and counting the pixels it left costs one add per
// reached pixel in the last sweep.
//
// Each row is swept twice. The neighbour along the sweep is the pixel just finished, so its
// vector and squared norm stay in registers and the candidate's norm is updated, not
// recomputed: this serial chain is what bounds the speed of the pass.
#include "topogrid/steps.h"
#include "topogrid/vedm_kernel.h"

namespace topogrid {
namespace {

template <typename T>
inline best_vector load(const cell<T>& c) {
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

template <typename T>
inline void take(best_vector& b, const cell<T>& n, int32_t ox, int32_t oy) {
  if (n.dx != coord_traits<T>::none) relax(b, n.dx, n.dy, ox, oy);
}

// One sweep along a row, in direction dir (+1 left to right, -1 right to left). Candidates, in
// order: the previous pixel of the sweep (offset -dir, 0), then, when `other` is a row above
// or below (offset oy), its pixels at offsets -1, 0, +1. With `count`, returns the reached
// pixels it left without a vector (the last sweep of a pair; the others skip the count).
template <bool count, typename T>
uint32_t sweep(cell<T>* row, int32_t last, int32_t dir, const cell<T>* other, int32_t oy) {
  uint32_t missing = 0;
  best_vector chain;  // the previous pixel's final vector
  chain.x = chain.y = 0;
  chain.n2 = UINT32_MAX;
  const int32_t ox = -dir;
  const int32_t end = dir > 0 ? last + 1 : -1;
  for (int32_t i = dir > 0 ? 0 : last; i != end; i += dir) {
    cell<T>& c = row[i];
    if (!(c.flags & flag::reached)) {  // a seed or an unreached pixel: fixed, passes on its own
      chain = load(c);
      continue;
    }
    best_vector b = load(c);
    if (chain.n2 != UINT32_MAX) relax_along_row(b, chain, ox);
    if (other) {
      if (i > 0) take(b, other[i - 1], -1, oy);
      take(b, other[i], 0, oy);
      if (i < last) take(b, other[i + 1], 1, oy);
    }
    if (b.n2 != UINT32_MAX) {
      c.dx = static_cast<T>(b.x);  // |b.x| < box width <= coord_traits<T>::max_box
      c.dy = static_cast<T>(b.y);
    }
    if (count) missing += b.n2 == UINT32_MAX;
    chain = b;
  }
  return missing;
}

// Step 3 left seeds at (0, 0) and every other pixel of the box at none, except the reached
// pixels, whose dx, dy may hold the span stack's links (or, on a second call, last run's vectors).
template <typename T>
void init(workspace<T>& ws) {
  const T none = coord_traits<T>::none;
  for (int32_t y = ws.box.y0; y <= ws.box.y1; ++y) {
    cell<T>* row = &ws.at(ws.box.x0, y);
    for (int32_t i = 0, n = ws.box.width(); i < n; ++i) {
      if (!(row[i].flags & flag::reached)) continue;
      row[i].dx = none;
      row[i].dy = none;
    }
  }
}

}  // namespace

template <typename T>
status vector_distance_map(workspace<T>& ws) {
  if (ws.cells == nullptr) return status::bad_argument;
  if (ws.stage < 3) return status::not_ready;
  init(ws);
  const zone_box& box = ws.box;
  const int32_t last = box.width() - 1;
  // Bounded: every repeat gives at least one of the ws.reached pixels its first vector.
  for (uint32_t missing_before = ws.reached;;) {
    for (int32_t y = box.y0; y <= box.y1; ++y) {
      cell<T>* row = &ws.at(box.x0, y);
      sweep<false>(row, last, +1, y > box.y0 ? row - ws.width : nullptr, -1);
      sweep<false, T>(row, last, -1, nullptr, 0);
    }
    uint32_t missing = 0;
    for (int32_t y = box.y1; y >= box.y0; --y) {
      cell<T>* row = &ws.at(box.x0, y);
      sweep<false>(row, last, -1, y < box.y1 ? row + ws.width : nullptr, 1);
      missing += sweep<true, T>(row, last, +1, nullptr, 0);
    }
    if (missing == 0 || missing == missing_before) break;
    missing_before = missing;
  }
  ws.stage = 4;
  return status::ok;
}

template status vector_distance_map<int16_t>(workspace<int16_t>&);
template status vector_distance_map<int8_t>(workspace<int8_t>&);

}  // namespace topogrid
