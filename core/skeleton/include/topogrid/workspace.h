#ifndef TOPOGRID_WORKSPACE_H
#define TOPOGRID_WORKSPACE_H
// Per-pixel state of steps 3-5: exactly three integers per pixel (docs/design.md, "The workspace").
//
//   dx, dy  the vector from the pixel to its nearest seed (step 4); during step 3 the same two
//           integers hold the links of the wavefront's span stack, so it needs no queue.
//   flags   what the pixel is (reached, seed, edge, ...), plus bits the graph module uses.
//
// The integer type T is int16_t (default: any grid up to 32767 px a side) or int8_t (three
// bytes per pixel; the zone the wavefront can reach must fit in a 128 x 128 box).
#include <stddef.h>
#include <stdint.h>

#include "topogrid/simd.h"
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

// Bits of the flags word (the list is in topogrid/codes.h, shared with the C API). The core
// owns bits 0-3 (bit 3 is unused by it: build_graph's passage pass marks its pixels with it
// during a run and clears it again); the graph module owns 4-7.
namespace flag {
#define TOPOGRID_CPP_FLAG(name, NAME, value) constexpr uint8_t name = value;
TOPOGRID_FLAG_LIST(TOPOGRID_CPP_FLAG)
#undef TOPOGRID_CPP_FLAG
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

// a * b, or SIZE_MAX when the product does not fit in size_t (32 bits on the MCU targets).
// A size that saturates is larger than any buffer, so a check `needed <= bytes` refuses it
// instead of accepting a wrapped, small number.
constexpr size_t size_mul(size_t a, size_t b) {
  return (a != 0 && b > SIZE_MAX / a) ? SIZE_MAX : a * b;
}
// a + b, or SIZE_MAX when the sum does not fit (SIZE_MAX stays SIZE_MAX).
constexpr size_t size_add(size_t a, size_t b) {
  return b > SIZE_MAX - a ? SIZE_MAX : a + b;
}

// Bytes of workspace a w x h grid needs in the mode of T (to declare a static buffer);
// SIZE_MAX when that does not fit in size_t.
template <typename T>
constexpr size_t workspace_bytes(size_t width, size_t height) {
  return size_mul(size_mul(width, height), sizeof(cell<T>));
}

// The zone box: every pixel the wavefront may touch lies in [x0, x1] x [y0, y1] (inclusive).
// Cells outside the box are never read or written by steps 3-5.
struct zone_box {
  int32_t x0, y0, x1, y1;
  bool contains(int32_t x, int32_t y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
  int32_t width() const { return x1 - x0 + 1; }
  int32_t height() const { return y1 - y0 + 1; }
};

template <typename T>
class workspace;

// What steps 3-5 leave in a workspace for the next step to read: the zone box, the origin, the
// counts, D of the last edge test and the last completed step. The C API keeps a copy in its
// struct between calls.
struct workspace_state {
  zone_box box = {0, 0, -1, -1};  // set by step 3; empty before it
  int32_t origin_x = 0;           // the wavefront origin, set by step 3
  int32_t origin_y = 0;
  uint32_t reached = 0;  // counts left by steps 3 and 5
  uint32_t seeds = 0;
  uint32_t edges = 0;
  uint32_t robot_radius_half_px = 0;  // D that step 5 ran with: build_graph's robot leaf rule reads it
  uint8_t stage = 0;  // last completed step (3, 4 or 5), so out-of-order calls are refused
  simd_level simd = simd_level::automatic;  // the level step 3 resolved: steps 4-10 run at it
  simd_level ran[3] = {simd_level::automatic, simd_level::automatic,
                       simd_level::automatic};  // the level of the variant steps 3, 4 and 5 ran
};

namespace detail {
template <typename T>
struct workspace_access;  // the stages' write access (core/skeleton/internal), not for callers
}  // namespace detail

// Binds caller-owned storage (storage_cells cells) to a width x height grid and resets every
// count and the stage. Fails with bad_argument (null storage), bad_size or buffer_too_small
// rather than overrun; a failed init leaves the workspace unbound, so every stage refuses it.
template <typename T>
status workspace_init(workspace<T>& ws, cell<T>* storage, size_t storage_cells, int32_t width,
                      int32_t height);

// What every stage works on: the caller's storage, the grid size, and the state each stage
// leaves for the next one. Capacity-erased (the owning static_workspace<T, W, H> is one), so
// the algorithms take no size templates.
//
// Everything is private and read through accessors: only workspace_init binds the storage and
// the size, and only the stages write the state. A stage still starts with check(), so a state
// restored from outside (the C API's struct, which its caller can write) is refused with a
// status, never followed outside the storage.
template <typename T>
class workspace {
 public:
  workspace() = default;

  int32_t width() const { return width_; }  // the grid, as bound by workspace_init
  int32_t height() const { return height_; }
  const zone_box& box() const { return state_.box; }
  int32_t origin_x() const { return state_.origin_x; }
  int32_t origin_y() const { return state_.origin_y; }
  uint32_t reached() const { return state_.reached; }
  uint32_t seeds() const { return state_.seeds; }
  uint32_t edges() const { return state_.edges; }
  uint32_t robot_radius_half_px() const { return state_.robot_radius_half_px; }
  uint8_t stage() const { return state_.stage; }
  const workspace_state& state() const { return state_; }

  // Cells the storage holds (at least width * height once bound).
  size_t capacity() const { return capacity_; }
  cell<T>* data() { return cells_; }
  const cell<T>* data() const { return cells_; }

  // The first thing every stage does: bad_argument when no storage is bound, bad_size when
  // the size or the box no longer match what the storage was bound for. ok otherwise: then
  // every pixel of the box lies inside the storage.
  status check() const {
    if (cells_ == nullptr) return status::bad_argument;
    if (width_ != bound_width_ || height_ != bound_height_) return status::bad_size;
    const zone_box& b = state_.box;
    const bool empty = b.x1 < b.x0 && b.y1 < b.y0;
    const bool inside =
        b.x0 >= 0 && b.y0 >= 0 && b.x0 <= b.x1 && b.y0 <= b.y1 && b.x1 < width_ && b.y1 < height_;
    return empty || inside ? status::ok : status::bad_size;
  }

  cell<T>& at(int32_t x, int32_t y) {
    return cells_[static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x)];
  }
  const cell<T>& at(int32_t x, int32_t y) const {
    return cells_[static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x)];
  }
  // Flags of any pixel of the grid; 0 outside the zone box, whose cells hold stale data.
  uint8_t flags_at(int32_t x, int32_t y) const {
    return state_.box.contains(x, y) ? static_cast<uint8_t>(at(x, y).flags) : 0;
  }
  // Whether the pixel holds a vector (from step 4 on: before it, dx and dy may hold the span stack's links).
  // Seeds hold (0, 0); a reached pixel may hold none (see the README: a zone without seeds).
  bool has_vector(int32_t x, int32_t y) const {
    return state_.stage >= 4 && state_.box.contains(x, y) && at(x, y).dx != coord_traits<T>::none;
  }

 private:
  friend status workspace_init<T>(workspace<T>&, cell<T>*, size_t, int32_t, int32_t);
  friend struct detail::workspace_access<T>;
  cell<T>* cells_ = nullptr;
  size_t capacity_ = 0;
  int32_t width_ = 0;
  int32_t height_ = 0;
  int32_t bound_width_ = 0;  // width and height at workspace_init: what capacity_ was checked for
  int32_t bound_height_ = 0;
  workspace_state state_;
};

// A workspace that owns its storage, for firmware that knows its grid size at compile time. It
// is the workspace (as etl::vector<T, N> is an etl::ivector<T>): pass it to every stage; the
// state stays with the storage. Not copyable (a copy would point at the other's storage).
//   static topogrid::static_workspace<int16_t, 300, 300> ws;   // 540 000 bytes of .bss
//   topogrid::extract_skeleton(grid, params, ws);
template <typename T, int32_t W, int32_t H>
class static_workspace : public workspace<T> {
  static_assert(W > 0 && H > 0 && W <= max_side && H <= max_side, "grid side out of range");

 public:
  static constexpr size_t cells = static_cast<size_t>(W) * static_cast<size_t>(H);
  static_workspace() { workspace_init<T>(*this, storage_, cells, W, H); }
  static_workspace(const static_workspace&) = delete;
  static_workspace& operator=(const static_workspace&) = delete;

 private:
  cell<T> storage_[cells];
};

}  // namespace topogrid

#endif
