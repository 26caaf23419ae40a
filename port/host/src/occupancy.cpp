// Image pixels -> OccupancyGrid values, Nav2 map_io semantics (see map.h for the rule).
#include <math.h>

#include "topogrid/grid.h"
#include "topogrid_host/map.h"

namespace topogrid_host {

const char* map_mode_name(map_mode m) {
  switch (m) {
    case map_mode::trinary:
      return "trinary";
    case map_mode::scale:
      return "scale";
    case map_mode::raw:
      return "raw";
  }
  return "trinary";
}

namespace {

constexpr int8_t unknown = topogrid::occupancy_unknown, free_cell = topogrid::occupancy_free,
                 occupied = topogrid::occupancy_occupied;

// The pixel as the sum of the channels Nav2 averages, over `den` = count * maxval.
struct shade_sum {
  uint64_t sum;
  uint64_t den;
};

shade_sum shade_of(const uint16_t* px, const image& img, bool fold_alpha) {
  const bool colour = img.channels >= 3;
  uint64_t sum =
      colour ? uint64_t(px[0]) + px[1] + px[2] : uint64_t(px[0]) * 3u;  // grey = three equal channels
  uint64_t count = 3;
  if (fold_alpha && img.has_alpha()) {
    sum += px[img.channels - 1];  // alpha, opaque = maxval
    count = 4;
  }
  return {sum, count * img.maxval};
}

int8_t interpret(const shade_sum& s, bool opaque, const map_interpretation& how) {
  if (how.mode == map_mode::raw) {
    // round(shade * 255), half up (all values are positive).
    const uint64_t v = (s.sum * 255u * 2u + s.den) / (2u * s.den);
    return v <= 100 ? static_cast<int8_t>(v) : unknown;
  }
  if (how.mode == map_mode::scale && !opaque) return unknown;
  const uint64_t occ_num = how.negate ? s.sum : s.den - s.sum;
  const double scaled = static_cast<double>(occ_num);
  const double den = static_cast<double>(s.den);
  if (how.occupied_thresh * den < scaled) return occupied;
  if (scaled < how.free_thresh * den) return free_cell;
  if (how.mode == map_mode::trinary) return unknown;
  const double occ = scaled / den;
  const double v = rint((occ - how.free_thresh) / (how.occupied_thresh - how.free_thresh) * 100.0);
  return static_cast<int8_t>(v < 0 ? 0 : v > 100 ? 100 : v);
}

}  // namespace

std::vector<int8_t> image_to_occupancy(const image& img, const map_interpretation& how) {
  std::vector<int8_t> cells(static_cast<size_t>(img.width) * static_cast<size_t>(img.height));
  const bool fold_alpha = how.mode == map_mode::trinary;
  for (int32_t y = 0; y < img.height; ++y) {
    for (int32_t x = 0; x < img.width; ++x) {
      const uint16_t* px = img.pixel(x, y);
      const bool opaque = !img.has_alpha() || px[img.channels - 1] == img.maxval;
      cells[static_cast<size_t>(y) * static_cast<size_t>(img.width) + static_cast<size_t>(x)] =
          interpret(shade_of(px, img, fold_alpha), opaque, how);
    }
  }
  return cells;
}

world_point occupancy_map::pixel_to_world(double col, double row) const {
  const double res = resolution.value_or(1.0);
  return {origin_x + (col + 0.5) * res, origin_y + (static_cast<double>(height) - row - 0.5) * res};
}

void occupancy_map::world_to_pixel(double wx, double wy, int64_t& col, int64_t& row) const {
  const double res = resolution.value_or(1.0);
  col = static_cast<int64_t>(floor((wx - origin_x) / res));
  row = static_cast<int64_t>(height) - 1 - static_cast<int64_t>(floor((wy - origin_y) / res));
}

}  // namespace topogrid_host
