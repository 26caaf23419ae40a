#ifndef TOPOGRID_GRID_H
#define TOPOGRID_GRID_H
// The input: a row-major occupancy grid the caller owns (row 0 at the top, x = column), read
// through step 2's binarization on the fly; no binary copy is ever stored.
//
// Cell values are log-odds (int8 or int16; occupied above the threshold, default 0) or
// nav_msgs/OccupancyGrid percentages (int8: -1 unknown, 0..100; threshold 50).
#include <stdint.h>

namespace topogrid {

// nav_msgs/OccupancyGrid values: -1 unknown, 0 (free) .. 100 (occupied), occupied above 50.
constexpr int8_t occupancy_unknown = -1;
constexpr int8_t occupancy_free = 0;
constexpr int8_t occupancy_occupied = 100;
constexpr int16_t occupancy_threshold_percent = 50;

template <typename V>
struct grid_view {
  const V* cells = nullptr;
  int32_t width = 0;
  int32_t height = 0;
  int32_t stride = 0;  // cells from one row to the next; 0 means width
  V at(int32_t x, int32_t y) const { return cells[y * (stride ? stride : width) + x]; }
  // False for a stride narrower than a row, or one that puts a row beyond int32 indexing
  // (at() would read outside the rows, or overflow): the stages refuse it (bad_argument).
  bool stride_fits() const {
    const int64_t s = stride ? stride : width;
    return s >= width && s * (height > 0 ? height - 1 : 0) + width <= INT32_MAX;
  }
};

enum class unknown_policy : uint8_t { free, occupied };

// Step 2. A cell is occupied when its value is above `threshold`; a cell equal to
// `unknown_value` (when `has_unknown`) follows `unknown` instead.
struct binarize_params {
  int16_t threshold = 0;
  bool has_unknown = false;
  int16_t unknown_value = occupancy_unknown;
  unknown_policy unknown = unknown_policy::free;
};

// Presets for the two encodings firmware meets most.
inline binarize_params log_odds_binarization(int16_t threshold = 0) {
  binarize_params b;
  b.threshold = threshold;
  return b;
}
inline binarize_params occupancy_grid_binarization(unknown_policy unknown = unknown_policy::free,
                                                   int16_t threshold_percent = occupancy_threshold_percent) {
  binarize_params b;
  b.threshold = threshold_percent;
  b.has_unknown = true;
  b.unknown_value = occupancy_unknown;
  b.unknown = unknown;
  return b;
}

inline bool is_occupied(int32_t value, const binarize_params& b) {
  if (b.has_unknown && value == b.unknown_value) return b.unknown == unknown_policy::occupied;
  return value > b.threshold;
}

}  // namespace topogrid

#endif
