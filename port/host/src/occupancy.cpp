// Image pixels -> OccupancyGrid values, Nav2 map_io semantics (see map.h for the rule).
#include <math.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

// Scale mode's "not fully opaque -> unknown" is decided per pixel (occupancy_table::convert_row).
int8_t interpret(const shade_sum& s, const map_interpretation& how) {
  if (how.mode == map_mode::raw) {
    // round(shade * 255), half up (all values are positive).
    const uint64_t v = (s.sum * 255u * 2u + s.den) / (2u * s.den);
    return v <= 100 ? static_cast<int8_t>(v) : unknown;
  }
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

occupancy_table::occupancy_table(int32_t channels, uint32_t maxval, const map_interpretation& how)
    : channels_(channels),
      maxval_(maxval),
      fold_alpha_(how.mode == map_mode::trinary),
      scale_needs_opaque_(how.mode == map_mode::scale) {
  // Grey counts as three equal channels; in trinary mode alpha (opaque = maxval) is a fourth.
  const bool alpha = channels == 2 || channels == 4;
  const uint64_t count = (alpha && fold_alpha_) ? 4u : 3u;
  by_sum_.resize(static_cast<size_t>(count * maxval + 1));
  for (size_t sum = 0; sum < by_sum_.size(); ++sum)
    by_sum_[sum] = interpret(shade_sum{sum, count * maxval}, how);
  if (channels == 1 && maxval <= 255) {
    by_grey8_.assign(256, 0);  // samples above maxval are refused before conversion
    for (uint32_t v = 0; v <= maxval; ++v) by_grey8_[v] = by_sum_[3u * v];
    int runs = 0;
    for (uint32_t v = 0; v <= maxval && runs <= max_runs; ++v) {
      if (v > 0 && by_grey8_[v] == by_grey8_[v - 1]) continue;
      if (runs < max_runs) {
        run_first_[runs] = static_cast<uint8_t>(v);
        run_value_[runs] = by_grey8_[v];
      }
      ++runs;
    }
    run_count_ = runs <= max_runs ? runs : 0;
  }
}

bool occupancy_table::convert_grey8(const uint8_t* px, int32_t width, int8_t* cells) const {
  if (by_grey8_.empty()) return false;
  const int8_t* table = by_grey8_.data();
  int32_t x = 0;
#if defined(__SSE2__)
  if (run_count_ > 0) {
    // A sample is in run r when it is at least run r's first value: compared as signed bytes
    // after flipping the top bit (SSE2 has no unsigned byte compare). Samples above maxval were
    // refused before, so the last run reaches 255.
    const __m128i top_bit = _mm_set1_epi8(static_cast<char>(0x80));
    __m128i last_before[max_runs], value[max_runs];
    for (int r = 0; r < run_count_; ++r) {
      last_before[r] = _mm_set1_epi8(static_cast<char>((run_first_[r] - 1) ^ 0x80));
      value[r] = _mm_set1_epi8(run_value_[r]);
    }
    for (; x + 16 <= width; x += 16) {
      const __m128i v = _mm_xor_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(px + x)), top_bit);
      __m128i out = value[0];
      for (int r = 1; r < run_count_; ++r) {
        const __m128i in_run = _mm_cmpgt_epi8(v, last_before[r]);
        out = _mm_or_si128(_mm_and_si128(in_run, value[r]), _mm_andnot_si128(in_run, out));
      }
      _mm_storeu_si128(reinterpret_cast<__m128i*>(cells + x), out);
    }
  }
#endif
  // Eight look-ups an iteration: the loop's own counting was as much work as the look-ups.
  for (; x + 8 <= width; x += 8)
    for (int32_t k = 0; k < 8; ++k) cells[x + k] = table[px[x + k]];
  for (; x < width; ++x) cells[x] = table[px[x]];
  return true;
}

void occupancy_table::convert_row(const uint16_t* px, int32_t width, int8_t* cells) const {
  const int8_t* table = by_sum_.data();
  switch (channels_) {
    case 1:  // the common case: grey, a sum of three equal channels
      for (int32_t x = 0; x < width; ++x) cells[x] = table[3u * px[x]];
      return;
    case 2:
      for (int32_t x = 0; x < width; ++x, px += 2) {
        const uint32_t sum = 3u * px[0] + (fold_alpha_ ? px[1] : 0u);
        cells[x] = scale_needs_opaque_ && px[1] != maxval_ ? unknown : table[sum];
      }
      return;
    default:
      for (int32_t x = 0; x < width; ++x, px += channels_) {
        const bool alpha = channels_ == 4;
        const uint32_t sum = uint32_t(px[0]) + px[1] + px[2] + (alpha && fold_alpha_ ? px[3] : 0u);
        cells[x] = scale_needs_opaque_ && alpha && px[3] != maxval_ ? unknown : table[sum];
      }
      return;
  }
}

std::vector<int8_t> image_to_occupancy(const image& img, const map_interpretation& how) {
  std::vector<int8_t> cells(static_cast<size_t>(img.width) * static_cast<size_t>(img.height));
  const occupancy_table table(img.channels, img.maxval, how);
  for (int32_t y = 0; y < img.height; ++y)
    table.convert_row(img.pixel(0, y), img.width,
                      &cells[static_cast<size_t>(y) * static_cast<size_t>(img.width)]);
  return cells;
}

world_point occupancy_map::pixel_to_world(double col, double row) const {
  const double res = resolution.value_or(1.0);
  return {origin_x + (col + 0.5) * res, origin_y + (static_cast<double>(height) - row - 0.5) * res};
}

bool occupancy_map::world_to_pixel(double wx, double wy, int64_t& col, int64_t& row) const {
  const double res = resolution.value_or(1.0);
  const double c = floor((wx - origin_x) / res), r = floor((wy - origin_y) / res);
  // Checked before the conversion: a double far outside int64 (or NaN) has no pixel.
  constexpr double far = 1e15;
  if (!(c > -far && c < far && r > -far && r < far)) return false;
  col = static_cast<int64_t>(c);
  row = static_cast<int64_t>(height) - 1 - static_cast<int64_t>(r);
  return true;
}

}  // namespace topogrid_host
