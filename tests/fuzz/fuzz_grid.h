#ifndef TOPOGRID_FUZZ_GRID_H
#define TOPOGRID_FUZZ_GRID_H
// The grid and parameters of the pipeline fuzz targets (fuzz_core.cpp, fuzz_graph.cpp),
// decoded from the fuzzer's bytes.
//
// Layout: one option byte (below), width-1 and height-1 (modulo 200), the stride padding when
// padded, the log-odds threshold unless occupancy, then origin, range, D and L (one byte each,
// within their ranges; "wild": origin and range 16-bit signed, D and L now and then at 65535),
// then the grid, row-major: one bit per pixel (1 = occupied), or one byte per pixel taken as
// the cell value. Missing bytes are free pixels.
#include <stddef.h>
#include <stdint.h>

#include <vector>

#include "fuzz_support.h"
#include "topogrid/steps.h"

namespace topogrid_fuzz {

constexpr int32_t max_fuzz_side = 200;

// Option bits.
constexpr uint8_t opt_all_occupied = 0x01;  // step 3'
constexpr uint8_t opt_occupancy = 0x02;     // OccupancyGrid binarization (else log-odds)
constexpr uint8_t opt_unknown_occ = 0x04;   // unknown cells occupied
constexpr uint8_t opt_egvg = 0x08;          // an L for the Extended GVG
constexpr uint8_t opt_byte_cells = 0x10;    // one byte per pixel (else one bit)
constexpr uint8_t opt_wild = 0x20;          // parameters at and beyond their limits
constexpr uint8_t opt_padded = 0x40;        // a row stride wider than the grid
constexpr uint8_t opt_scaled16 = 0x80;      // log-odds: int16 cells and threshold times 256

struct fuzz_case {
  int32_t width = 1, height = 1, stride = 0;
  bool scaled16 = false;
  topogrid::skeleton_params params;
  std::vector<int8_t> cells8;    // height * row_stride() cells, the int8 input
  std::vector<int16_t> cells16;  // the same values widened (or scaled, with the threshold)
  int32_t row_stride() const { return stride ? stride : width; }
  int8_t value(int32_t x, int32_t y) const { return cells8[size_t(y) * size_t(row_stride()) + size_t(x)]; }
  // The binarization of the int16 input (the threshold scaled with the cells).
  topogrid::skeleton_params params16() const {
    topogrid::skeleton_params p = params;
    if (scaled16) p.binarize.threshold = int16_t(p.binarize.threshold * 256);
    return p;
  }
};

// Step 2 as status.h and grid.h document it, written again for the model.
inline bool model_occupied(int32_t v, const topogrid::binarize_params& b) {
  if (b.has_unknown && v == b.unknown_value) return b.unknown == topogrid::unknown_policy::occupied;
  return v > b.threshold;
}

inline void decode_case(uint8_t opt, byte_reader& in, fuzz_case& c) {
  using namespace topogrid;
  const bool occupancy = opt & opt_occupancy, egvg = opt & opt_egvg;
  c.scaled16 = (opt & opt_scaled16) && !occupancy;
  c.width = 1 + in.u8() % max_fuzz_side;
  c.height = 1 + in.u8() % max_fuzz_side;
  c.stride = (opt & opt_padded) ? c.width + 1 + in.u8() % 3 : 0;
  skeleton_params& p = c.params;
  p.all_occupied = opt & opt_all_occupied;
  p.binarize = occupancy ? occupancy_grid_binarization((opt & opt_unknown_occ) ? unknown_policy::occupied
                                                                               : unknown_policy::free)
                         : log_odds_binarization(int8_t(in.u8()));
  if (opt & opt_wild) {
    p.origin_x = int16_t(in.u16());
    p.origin_y = int16_t(in.u16());
    p.range_px = int16_t(in.u16());
    p.robot_radius_half_px = in.u8() < 128 ? in.u8() : 65530u + in.u8() % 12;
    p.egvg_distance_half_px = egvg ? (in.u8() < 200 ? in.u8() : 65530u + in.u8() % 12) : 0;
  } else {
    p.origin_x = in.u8() % c.width;
    p.origin_y = in.u8() % c.height;
    p.range_px = 1 + in.u8();
    p.robot_radius_half_px = 2 + in.u8() % 40;
    p.egvg_distance_half_px = egvg ? in.u8() % 80 : 0;
  }
  const int32_t stride = c.row_stride();
  const size_t n = size_t(stride) * size_t(c.height);
  const int8_t occupied_value = occupancy ? 100 : 127;
  c.cells8.assign(n, occupancy ? 0 : -127);
  for (int32_t y = 0; y < c.height; ++y)
    for (int32_t x = 0; x < stride; ++x) {
      int8_t& v = c.cells8[size_t(y) * size_t(stride) + size_t(x)];
      if (x >= c.width) {
        v = occupied_value;  // padding, never read: walls there would show as extra seeds
        continue;
      }
      const size_t i = size_t(y) * size_t(c.width) + size_t(x);
      if (opt & opt_byte_cells) {
        if (i < in.rest_size()) v = int8_t(in.rest()[i]);
      } else if (i / 8 < in.rest_size() && ((in.rest()[i / 8] >> (i % 8)) & 1)) {
        v = occupied_value;
      }
    }
  c.cells16.resize(n);
  for (size_t i = 0; i < n; ++i) c.cells16[i] = int16_t(c.scaled16 ? c.cells8[i] * 256 : c.cells8[i]);
}

template <typename V>
topogrid::grid_view<V> view_of(const fuzz_case& c, const std::vector<V>& cells) {
  topogrid::grid_view<V> g;
  g.cells = cells.data();
  g.width = c.width;
  g.height = c.height;
  g.stride = c.stride;
  return g;
}

}  // namespace topogrid_fuzz

#endif
