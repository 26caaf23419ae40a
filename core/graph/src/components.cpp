// Step 6: which skeleton components the graph is built from (graph_params::keep).
#include "internal.h"

namespace topogrid {
namespace graph_detail {
namespace {

// The graph module's bits, cleared of the previous run's values by step 6's pass.
constexpr uint8_t graph_bits = flag::graph_vertex | flag::graph_zone | flag::graph_mark | flag::graph_keep;

}  // namespace

// The breadth-first flood of fill and plane_fill from (sx, sy): neighbours(item) gives the 8
// neighbours (n8 order) it takes from the item popped, take(x, y, k, from) marks one it pushes
// (k < 0: the start, else neighbour k of the item `from` popped) and returns what the item keeps
// in `parent`
// (unused by step 6's floods otherwise). The queue is a ring: it only holds the front
// of the fill. If the ring is full, the pixels it cannot take stay unmarked (they will look like
// another component) and the result is marked truncated. The ring wraps by a compare, not a
// division (none in hardware on Cortex-M0+, and this loop runs twice per skeleton pixel).
template <typename T>
template <typename Neighbours, typename Take>
typename builder<T>::component builder<T>::flood(int32_t sx, int32_t sy, Neighbours neighbours, Take take) {
  component comp = {0, 0xFFFFFFFFu};
  graph_queue_item* const q = pools_.queue;
  const uint32_t cap = pools_.max_queue;
  const int32_t origin_x = ws_.origin_x(), origin_y = ws_.origin_y();
  uint32_t head = 0, tail = 0, size = 0, peak = 0;
  auto push = [&](int32_t x, int32_t y, int k, const graph_queue_item& from) {
    if (size == cap) {
      res_.truncated = true;
      return;
    }
    q[tail] = graph_queue_item{static_cast<uint16_t>(x), static_cast<uint16_t>(y), take(x, y, k, from)};
    tail = tail + 1u == cap ? 0u : tail + 1u;
    ++size;
    if (size > peak) peak = size;
  };
  push(sx, sy, -1, graph_queue_item{0, 0, 0});
  while (size != 0) {
    const graph_queue_item it = q[head];
    head = head + 1u == cap ? 0u : head + 1u;
    --size;
    ++comp.pixels;
    const int32_t ox = static_cast<int32_t>(it.x) - origin_x;
    const int32_t oy = static_cast<int32_t>(it.y) - origin_y;
    const uint32_t d2 = static_cast<uint32_t>(ox * ox + oy * oy);
    if (d2 < comp.nearest2) comp.nearest2 = d2;
    for (uint32_t m = neighbours(it); m != 0; m &= m - 1u) {
      const int k = lowest_bit(m);
      push(it.x + n8_dx[k], it.y + n8_dy[k], k, it);
    }
  }
  note_queue(peak);
  return comp;
}

// Flood fill through 8-connected edge pixels lacking the bit, setting it; with clear, through the
// pixels that have it, clearing it (fill in internal.h passes them).
template <typename T>
template <typename Bits>
typename builder<T>::component builder<T>::fill_cells(int32_t sx, int32_t sy, Bits bits) {
  const grid_view v = view();
  const uint8_t bit = bits.bit;
  const bool clear = bits.clear;
  // The bit moved to bit 7 of each byte (see edge7 in internal.h): bit 7 - shift is the bit.
  const uint32_t shift = bit == 0x80u ? 0u : bit == 0x40u ? 1u : bit == 0x20u ? 2u : 3u;
  // Edge pixels without the bit (their bit 7 after the shift, flipped), or with it when clearing.
  const uint32_t flip = clear ? 0u : 0xFFFFFFFFu;
  const flags_t keep_bits = static_cast<flags_t>(clear ? ~uint32_t(bit) : ~uint32_t(0));
  const flags_t set_bits = clear ? flags_t(0) : flags_t(bit);
  bool inner = false;
  cell<T>* here = nullptr;  // the pixel popped, when inner
  auto neighbours = [&](const graph_queue_item& it) {
    uint32_t lo = 0, hi = 0;
    inner = neighbour_words(v, it.x, it.y, lo, hi, here);
    return high_bits(edge7(lo) & ((lo << shift) ^ flip), edge7(hi) & ((hi << shift) ^ flip));
  };
  auto take = [&](int32_t x, int32_t y, int k, const graph_queue_item&) {
    cell<T>& c = k >= 0 && inner ? here[n8_offset_[k]] : v.cells[ptrdiff_t(y) * v.width + x];
    c.flags = static_cast<flags_t>((c.flags & keep_bits) | set_bits);
    return 0u;
  };
  return flood(sx, sy, neighbours, take);
}

// The plane's geometry for skeleton_box_; false when there is no complete list or the edges pool
// cannot hold it.
template <typename T>
bool builder<T>::make_plane() {
  plane_on_ = vertex_plane_on_ = false;
  if (!use_planes || !edge_list_complete_ || edge_list_count_ == 0 || pools_.edges == nullptr) return false;
  const uint32_t columns = static_cast<uint32_t>(skeleton_box_.width() + 2 * plane_margin);
  const uint32_t rows = static_cast<uint32_t>(skeleton_box_.height() + 2 * plane_margin);
  const uint32_t stride = (columns + 31u) / 32u + 1u;
  const uint64_t plane_bytes = uint64_t(stride) * rows * sizeof(uint32_t);
  const uint64_t room = uint64_t(pools_.max_edges) * sizeof(graph_edge);
  if (plane_bytes > room) return false;
  plane_row_bits_ = 32u * stride;
  plane_on_ = true;
  vertex_plane_on_ = 2u * plane_bytes <= room;
  return true;
}

template <typename T>
void builder<T>::load_plane() {
  uint32_t* const w = plane();
  const uint32_t n = plane_words();
  for (uint32_t i = 0; i < n; ++i) w[i] = 0;
  toggle_plane();
  if (vertex_plane_on_) {
    uint32_t* const saved = vertex_plane();
    for (uint32_t i = 0; i < n; ++i) saved[i] = w[i];
  }
}

// The floods of keep_components leave the plane clear (each listed pixel's bit went with the
// flood that took it or started from it), so the listed pixels' bits come back from the copy
// load_plane kept in the vertex plane's room (free until step 7), one pass of words, or else by
// toggling them.
template <typename T>
void builder<T>::reload_plane() {
  if (!vertex_plane_on_) {
    toggle_plane();
    return;
  }
  uint32_t* const w = plane();
  const uint32_t* const saved = vertex_plane();
  for (uint32_t i = 0, n = plane_words(); i < n; ++i) w[i] = saved[i];
}

template <typename T>
void builder<T>::toggle_plane() {
  // In locals: the stores to the plane's words could alias the builder's fields.
  uint32_t* const w = plane();
  const graph_pixel* const list = list_;
  const uint32_t count = edge_list_count_, row_bits = plane_row_bits_;
  const uint32_t origin_bit = plane_bit(0, 0);  // (x, y)'s bit is origin_bit + y row_bits + x (mod 2^32)
  for (uint32_t i = 0; i < count; ++i) {
    const uint32_t b = origin_bit + static_cast<uint32_t>(list[i].y) * row_bits + list[i].x;
    w[b >> 5] ^= 1u << (b & 31u);
  }
}

// fill over the plane's set bits, clearing them: the same pixels in the same order (the plane's
// set bits are the edge pixels the cells' test would take, and a push clears the bit where fill
// sets or clears the cell's), the same queue and truncation. The cells are not touched.
template <typename T>
typename builder<T>::component builder<T>::plane_fill(int32_t sx, int32_t sy) {
  // The plane and its geometry copied into the lambdas: read through the builder, they were
  // reloaded after every store of the flood (which could alias the builder's fields), and the
  // popped pixel's bit passed through memory.
  uint32_t* const words = plane();
  const uint32_t row_bits = plane_row_bits_;
  const ptrdiff_t stride = ptrdiff_t(row_bits >> 5);
  const uint32_t start = plane_bit(sx, sy);
  // The bit of the pixel popped is kept in its item.
  auto neighbours = [words, stride](const graph_queue_item& it) {
    return plane_neighbours(words, stride, it.parent);
  };
  auto take = [words, row_bits, start](int32_t, int32_t, int k, const graph_queue_item& from) {
    const uint32_t b =
        k < 0 ? start : from.parent + static_cast<uint32_t>(int32_t(n8_dy[k]) * int32_t(row_bits) + n8_dx[k]);
    words[b >> 5] &= ~(1u << (b & 31u));
    return b;
  };
  return flood(sx, sy, neighbours, take);
}

// Step 6's two ways to hold its marks: the plane's bits (plane_on_) or the cells' graph_mark and
// graph_keep bits. The floods first take each component in turn, from its first pixel in raster
// order, marking what they took; then the kept pixels are marked. keep_marked decides once which
// components are kept; these say how each way finds the components and marks the result.
//
// The plane: its set bits are the pixels no flood has taken yet, in raster order, so each next
// component starts at its first set bit; the floods clear the bits they take.
template <typename T>
struct builder<T>::plane_marks {
  builder& b;
  template <typename F>
  void for_each_component(F found) {
    const uint32_t* const w = b.plane();
    const int32_t x0 = b.skeleton_box_.x0 - plane_margin, y0 = b.skeleton_box_.y0 - plane_margin;
    for (uint32_t i = 0, n = b.plane_words(); i < n; ++i) {
      while (w[i] != 0) {
        const uint32_t bit = 32u * i + lowest_set(w[i]);
        const int32_t x = x0 + static_cast<int32_t>(bit % b.plane_row_bits_);
        const int32_t y = y0 + static_cast<int32_t>(bit / b.plane_row_bits_);
        found(x, y, b.plane_fill(x, y));
      }
    }
  }
  // Every listed pixel kept: the plane as load_plane made it (step 7 sets the cells' keep bits).
  void keep_listed() { b.reload_plane(); }
  void drop(int32_t x, int32_t y) { b.plane_fill(x, y); }
  // Only the component at (x, y) kept; returns its size. The flood clears its bits from the
  // listed ones, so the kept ones are what the flood took: the copy has them and the plane lost
  // them.
  uint32_t keep_only(int32_t x, int32_t y) {
    b.reload_plane();
    const uint32_t pixels = b.plane_fill(x, y).pixels;
    if (b.vertex_plane_on_) {
      uint32_t* const w = b.plane();
      const uint32_t* const saved = b.vertex_plane();
      for (uint32_t i = 0, n = b.plane_words(); i < n; ++i) w[i] ^= saved[i];
    } else {
      b.toggle_plane();
    }
    return pixels;
  }
};

// The cells: graph_mark for the pixels the floods took (step 7's pass clears them), graph_keep
// for the kept ones. The components are found along the list when it is complete, else by a scan
// of the zone box.
template <typename T>
struct builder<T>::cell_marks {
  builder& b;
  bool scan_kept;  // keep_mode::all: the listing scan set every edge pixel's keep bit
  template <typename F>
  void for_each_component(F found) {
    if (b.edge_list_complete_) {
      for (uint32_t i = 0; i < b.edge_list_count_; ++i) {
        const int32_t x = b.list_[i].x, y = b.list_[i].y;
        if (!(b.flags(x, y) & flag::graph_mark)) found(x, y, b.template fill<flag::graph_mark, false>(x, y));
      }
      return;
    }
    b.scan(b.ws_.box(), 0, flag::edge | flag::graph_mark, flag::edge, [&](int32_t x, int32_t y, cell<T>&) {
      found(x, y, b.template fill<flag::graph_mark, false>(x, y));
    });
  }
  void keep_listed() {
    if (scan_kept) return;
    for (uint32_t i = 0; i < b.edge_list_count_; ++i) b.set(b.list_[i].x, b.list_[i].y, flag::graph_keep);
  }
  void drop(int32_t x, int32_t y) { b.template fill<flag::graph_keep, true>(x, y); }
  uint32_t keep_only(int32_t x, int32_t y) { return b.template fill<flag::graph_keep, false>(x, y).pixels; }
};

template <typename T>
void builder<T>::keep_components() {
  list_edge_pixels();
  if (join_passages()) list_edge_pixels();  // robot mode (passages.cpp), when it could not list its pixels
  // With the plane, the floods leave its bits set exactly on the kept pixels, and step 7 sets
  // their keep bits in the cells as it visits them (one pass over those cells, not two).
  if (make_plane()) {
    load_plane();
    keep_marked(plane_marks{*this});
  } else {
    keep_marked(cell_marks{*this, params_.keep == keep_mode::all});
  }
}

// Step 6's pass over the zone box: clears the previous run's vertices, zones and keep bits, lists
// the edge pixels in raster order (when the list has room), finds their bounding box and, in
// keep_mode::all, sets their keep bits.
template <typename T>
void builder<T>::list_edge_pixels() {
  const bool all = params_.keep == keep_mode::all;
  constexpr uint8_t stale = graph_bits & static_cast<uint8_t>(~flag::graph_mark);
  skeleton_box_ = zone_box{ws_.box().x1 + 1, ws_.box().y1 + 1, ws_.box().x0 - 1, ws_.box().y0 - 1};
  edge_list_count_ = 0;
  list_in_pixel_pool_ = pools_.edge_list == nullptr;
  list_ = list_in_pixel_pool_ ? pools_.pixels : pools_.edge_list;
  list_capacity_ = list_in_pixel_pool_ ? pools_.max_pixels : pools_.max_edge_list;
  edge_list_complete_ = list_ != nullptr;
  // The list's count and the box in locals while the scan runs: as the builder's fields they were
  // loaded and stored again for every edge pixel.
  graph_pixel* const list = list_;
  const uint32_t capacity = has_edge_list && list != nullptr ? list_capacity_ : 0u;
  uint32_t edges = 0;
  zone_box box = skeleton_box_;
  scan(ws_.box(), stale, flag::edge, flag::edge, [&](int32_t x, int32_t y, cell<T>& cl) {
    if (edges < capacity) list[edges] = graph_pixel{static_cast<uint16_t>(x), static_cast<uint16_t>(y)};
    ++edges;
    box.x0 = x < box.x0 ? x : box.x0;
    box.x1 = x > box.x1 ? x : box.x1;
    if (y < box.y0) box.y0 = y;
    box.y1 = y;
    if (all) cl.flags = static_cast<flags_t>(cl.flags | flag::graph_keep);
  });
  skeleton_box_ = box;
  edge_list_count_ = edges < capacity ? edges : capacity;
  edge_list_complete_ = list != nullptr && edges <= capacity;
  if (all) res_.kept_pixels = edges;
}

// Which components are kept (graph_params::keep), marked through `marks`.
template <typename T>
template <typename Marks>
void builder<T>::keep_marked(Marks marks) {
  int32_t best_x = -1, best_y = -1;
  component best = {0, 0xFFFFFFFFu};
  const bool all = params_.keep == keep_mode::all;
  // Each component's first pixel (key) and size, in the vertex-pixel pool (free until step 8;
  // not counted in vertex_pixels_used: too small a pool only takes the slower way below).
  graph_vertex_pixel* const starts = pools_.vertex_pixels;
  uint32_t start_count = 0;
  marks.for_each_component([&](int32_t x, int32_t y, const component& c) {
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
  if (all) {
    marks.keep_listed();
    return;
  }
  if (best_x < 0) return;
  // The kept component is most of the skeleton, as a rule: then every edge pixel of the list
  // takes the keep bit, and fills clear it again from the other components, which are smaller
  // than a second fill of the kept one. Without truncation the fills met every edge pixel once,
  // so the other components hold the rest of the list, and a fill from a component's first pixel
  // repeats its first fill's flood (same queue peak).
  const uint32_t others = edge_list_count_ - best.pixels;
  if (!res_.truncated && edge_list_complete_ && start_count <= pools_.max_vertex_pixels && others < best.pixels) {
    marks.keep_listed();
    const uint32_t best_key = key(best_x, best_y);
    for (uint32_t i = 0; i < start_count; ++i)
      if (starts[i].key != best_key) marks.drop(key_x(starts[i].key), key_y(starts[i].key));
    res_.kept_pixels = best.pixels;
    return;
  }
  res_.kept_pixels = marks.keep_only(best_x, best_y);
  // Without the plane, step 7's pass clears the marks of the floods.
}

template void builder<int16_t>::keep_components();
template void builder<int8_t>::keep_components();

}  // namespace graph_detail
}  // namespace topogrid
