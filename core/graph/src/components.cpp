// Step 6: which skeleton components the graph is built from (graph_params::keep).
#include "internal.h"

namespace topogrid {
namespace graph_detail {
namespace {

// The graph module's bits, cleared of the previous run's values by step 6's pass.
constexpr uint8_t graph_bits = flag::graph_vertex | flag::graph_zone | flag::graph_mark | flag::graph_keep;

}  // namespace

// Flood fill through 8-connected edge pixels lacking `bit`, setting it. The queue is a ring:
// it only holds the front of the fill. If the ring is full, the pixels it cannot take stay
// unmarked (they will look like another component) and the result is marked truncated. The ring
// wraps by a compare, not a division (none in hardware on Cortex-M0+, and this loop runs twice
// per skeleton pixel). With clear, the fill runs through the pixels that have `bit` and clears it.
// The bit and the direction are template arguments, so that the loop tests neither.
template <typename T>
template <uint8_t bit, bool clear>
typename builder<T>::component builder<T>::fill(int32_t sx, int32_t sy) {
  component comp = {0, 0xFFFFFFFFu};
  graph_queue_item* const q = pools_.queue;
  const uint32_t cap = pools_.max_queue;
  const grid_view v = view();
  const int32_t origin_x = ws_.origin_x, origin_y = ws_.origin_y;
  uint32_t head = 0, tail = 0, size = 0, peak = 0;
  // `bit` moved to bit 7 of each byte (see edge7 in internal.h).
  constexpr uint32_t shift = bit == 0x80u ? 0 : bit == 0x40u ? 1 : bit == 0x20u ? 2 : bit == 0x10u ? 3 : 99;
  static_assert(shift < 4, "fill takes one of the graph module's bits (4-7)");
  auto push = [&](int32_t x, int32_t y, cell<T>& c) {
    if (size == cap) {
      res_.truncated = true;
      return;
    }
    c.flags = clear ? static_cast<flags_t>(c.flags & static_cast<flags_t>(~bit)) : static_cast<flags_t>(c.flags | bit);
    q[tail] = graph_queue_item{static_cast<uint16_t>(x), static_cast<uint16_t>(y), 0};
    tail = tail + 1u == cap ? 0u : tail + 1u;
    ++size;
    if (size > peak) peak = size;
  };
  push(sx, sy, ws_.at(sx, sy));
  while (size != 0) {
    const graph_queue_item it = q[head];
    head = head + 1u == cap ? 0u : head + 1u;
    --size;
    ++comp.pixels;
    const int32_t ox = static_cast<int32_t>(it.x) - origin_x;
    const int32_t oy = static_cast<int32_t>(it.y) - origin_y;
    const uint32_t d2 = static_cast<uint32_t>(ox * ox + oy * oy);
    if (d2 < comp.nearest2) comp.nearest2 = d2;
    uint32_t lo = 0, hi = 0;
    cell<T>* here = nullptr;
    const bool inner = neighbour_words(v, it.x, it.y, lo, hi, here);
    // Edge pixels without `bit`, or with it when clearing.
    const uint32_t has_lo = lo << shift, has_hi = hi << shift;
    const uint32_t m0 = clear ? high_bits(edge7(lo) & has_lo, edge7(hi) & has_hi)
                              : high_bits(edge7(lo) & ~has_lo, edge7(hi) & ~has_hi);
    for (uint32_t m = m0; m != 0; m &= m - 1u) {
      const int k = lowest_bit(m);
      const int32_t nx = it.x + n8_dx[k], ny = it.y + n8_dy[k];
      push(nx, ny, inner ? here[n8_offset_[k]] : v.cells[ptrdiff_t(ny) * v.width + nx]);
    }
  }
  note_queue(peak);
  return comp;
}

template <typename T>
void builder<T>::keep_components() {
  int32_t best_x = -1, best_y = -1;
  component best = {0, 0xFFFFFFFFu};
  const bool all = params_.keep == keep_mode::all;
  // Clears the previous run's vertices, zones and keep bits on the way.
  constexpr uint8_t stale = graph_bits & static_cast<uint8_t>(~flag::graph_mark);
  skeleton_box_ = zone_box{ws_.box.x1 + 1, ws_.box.y1 + 1, ws_.box.x0 - 1, ws_.box.y0 - 1};
  edge_list_count_ = 0;
  list_in_pixel_pool_ = pools_.edge_list == nullptr;
  list_ = list_in_pixel_pool_ ? pools_.pixels : pools_.edge_list;
  list_capacity_ = list_in_pixel_pool_ ? pools_.max_pixels : pools_.max_edge_list;
  edge_list_complete_ = list_ != nullptr;
  // Each component's first pixel (key) and size, in the vertex-pixel pool (free until step 8;
  // not counted in vertex_pixels_used: too small a pool only takes the slower way below).
  graph_vertex_pixel* const starts = pools_.vertex_pixels;
  uint32_t start_count = 0;
  scan(ws_.box, stale, flag::edge, flag::edge, [&](int32_t x, int32_t y, cell<T>& cl) {
    if (list_ != nullptr && edge_list_count_ < list_capacity_)
      list_[edge_list_count_++] = graph_pixel{static_cast<uint16_t>(x), static_cast<uint16_t>(y)};
    else
      edge_list_complete_ = false;
    if (x < skeleton_box_.x0) skeleton_box_.x0 = x;
    if (x > skeleton_box_.x1) skeleton_box_.x1 = x;
    if (y < skeleton_box_.y0) skeleton_box_.y0 = y;
    skeleton_box_.y1 = y;
    if (all) {
      cl.flags = static_cast<flags_t>(cl.flags | flag::graph_keep);
      ++res_.kept_pixels;
    }
    if (cl.flags & flag::graph_mark) return;
    const component c = fill<flag::graph_mark, false>(x, y);
    ++res_.skeleton_components;
    if (start_count < pools_.max_vertex_pixels) starts[start_count] = graph_vertex_pixel{key(x, y), c.pixels};
    ++start_count;
    const bool better =
        params_.keep == keep_mode::largest ? c.pixels > best.pixels : c.nearest2 < best.nearest2;
    if (best_x < 0 || better) {
      best = c;
      best_x = x;
      best_y = y;
    }
  });
  if (all || best_x < 0) return;
  // The kept component is most of the skeleton, as a rule: then every edge pixel of the list
  // takes the keep bit, and fills clear it again from the other components, which are smaller
  // than a second fill of the kept one. Without truncation the fills met every edge pixel once,
  // so the other components hold the rest of the list, and a fill from a component's first pixel
  // repeats its first fill's flood (same queue peak).
  const uint32_t others = edge_list_count_ - best.pixels;
  if (!res_.truncated && edge_list_complete_ && start_count <= pools_.max_vertex_pixels && others < best.pixels) {
    for (uint32_t i = 0; i < edge_list_count_; ++i)
      set(list_[i].x, list_[i].y, flag::graph_keep);
    const uint32_t best_key = key(best_x, best_y);
    for (uint32_t i = 0; i < start_count; ++i)
      if (starts[i].key != best_key) fill<flag::graph_keep, true>(key_x(starts[i].key), key_y(starts[i].key));
    res_.kept_pixels = best.pixels;
    return;
  }
  res_.kept_pixels = fill<flag::graph_keep, false>(best_x, best_y).pixels;
  // Step 7's pass clears the marks of these fills.
}

template void builder<int16_t>::keep_components();
template void builder<int8_t>::keep_components();

}  // namespace graph_detail
}  // namespace topogrid
