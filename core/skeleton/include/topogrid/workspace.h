#ifndef TOPOGRID_WORKSPACE_H
#define TOPOGRID_WORKSPACE_H
// Per-pixel state of steps 3-5: exactly three integers per pixel (design.md).
//
//   dx, dy  the vector from the pixel to its nearest seed (step 4); during step 3 the same two
//           integers hold the links of the wavefront's span stack, so it needs no queue.
//   flags   what the pixel is (reached, seed, edge, ...), plus bits the graph module uses.
//
// The integer type T is int16_t (default: any grid up to 32767 px a side) or int8_t (three
// bytes per pixel; the zone the wavefront can reach must fit in a 128 x 128 box).
#include <stddef.h>
#include <stdint.h>

#include "topogrid/status.h"

namespace topogrid {

template <typename T>
struct coord_traits;

template <>
struct coord_traits<int16_t> {
  using flags_type = uint16_t;
  static constexpr int16_t none = -32768;    // "no vector yet" / end of the span stack
  static constexpr int32_t max_box = 32767;  // widest zone box: vectors stay within +-32766
};

template <>
struct coord_traits<int8_t> {
  using flags_type = uint8_t;
  static constexpr int8_t none = -128;
  static constexpr int32_t max_box = 128;  // vectors stay within +-127
};

// The largest grid side any mode accepts; coordinates are then always exact in int32.
constexpr int32_t max_side = 32767;

// Bits of the flags word. The core owns bits 0-3 (bit 3 is unused); the graph module owns 4-7.
namespace flag {
constexpr uint8_t reached = 1u << 0;       // free pixel reached by the wavefront: it gets a vector
constexpr uint8_t seed = 1u << 1;          // occupied pixel next to the reached zone: vector (0, 0)
constexpr uint8_t edge = 1u << 2;          // skeleton edge pixel (step 5)
constexpr uint8_t graph_vertex = 1u << 4;  // steps 7-8
constexpr uint8_t graph_zone = 1u << 5;    // step 8: inside a vertex cluster's zone
constexpr uint8_t graph_mark = 1u << 6;    // scratch for the graph module's scans
constexpr uint8_t graph_keep = 1u << 7;    // step 6: in the kept skeleton component
constexpr uint8_t core_mask = 0x0Fu;
}  // namespace flag

template <typename T>
struct cell {
  T dx;
  T dy;
  typename coord_traits<T>::flags_type flags;
};

static_assert(sizeof(cell<int16_t>) == 6, "int16 mode: three 16-bit integers per pixel");
static_assert(sizeof(cell<int8_t>) == 3, "int8 mode: three bytes per pixel");

// Bytes of workspace a w x h grid needs in the mode of T (to declare a static buffer).
template <typename T>
constexpr size_t workspace_bytes(size_t width, size_t height) {
  return width * height * sizeof(cell<T>);
}

// The zone box: every pixel the wavefront may touch lies in [x0, x1] x [y0, y1] (inclusive).
// Cells outside the box are never read or written by steps 3-5.
struct zone_box {
  int32_t x0, y0, x1, y1;
  bool contains(int32_t x, int32_t y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
  int32_t width() const { return x1 - x0 + 1; }
  int32_t height() const { return y1 - y0 + 1; }
};

// What the caller's workspace looks like to every stage: storage, grid size, and the state
// the stages leave for the next one. Capacity-erased, so algorithms take no size templates.
template <typename T>
struct workspace {
  cell<T>* cells = nullptr;
  size_t capacity = 0;  // cells available in the storage
  int32_t width = 0;
  int32_t height = 0;
  zone_box box = {0, 0, -1, -1};
  int32_t origin_x = 0;
  int32_t origin_y = 0;
  uint32_t reached = 0;  // counts left by steps 3 and 5
  uint32_t seeds = 0;
  uint32_t edges = 0;
  uint8_t stage = 0;  // last completed step (3, 4 or 5), so out-of-order calls are refused

  cell<T>& at(int32_t x, int32_t y) {
    return cells[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
  }
  const cell<T>& at(int32_t x, int32_t y) const {
    return cells[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
  }
  // Flags of any pixel of the grid; 0 outside the zone box, whose cells hold stale data.
  uint8_t flags_at(int32_t x, int32_t y) const {
    return box.contains(x, y) ? static_cast<uint8_t>(at(x, y).flags) : 0;
  }
  // Whether the pixel holds a vector (from step 4 on: before it, dx and dy may hold the span stack's links).
  // Seeds hold (0, 0); a reached pixel may hold none (see the README: a zone without seeds).
  bool has_vector(int32_t x, int32_t y) const {
    return stage >= 4 && box.contains(x, y) && at(x, y).dx != coord_traits<T>::none;
  }
};

// Binds caller-owned storage to a grid size. Fails with buffer_too_small rather than overrun.
template <typename T>
status workspace_init(workspace<T>& ws, cell<T>* storage, size_t storage_cells, int32_t width,
                      int32_t height);

// A workspace that owns its storage, for firmware that knows its grid size at compile time:
//   static topogrid::static_workspace<int16_t, 300, 300> ws;   // 540 000 bytes of .bss
template <typename T, int32_t W, int32_t H>
struct static_workspace {
  static_assert(W > 0 && H > 0 && W <= max_side && H <= max_side, "grid side out of range");
  cell<T> storage[static_cast<size_t>(W) * static_cast<size_t>(H)];
  workspace<T> view() {
    workspace<T> ws;
    workspace_init(ws, storage, static_cast<size_t>(W) * static_cast<size_t>(H), W, H);
    return ws;
  }
};

}  // namespace topogrid

#endif
