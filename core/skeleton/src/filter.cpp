// Step 1 (optional): hot-pixel removal and smoothing of the raw grid, integer only.
#include "topogrid/steps.h"

namespace topogrid {
namespace {

inline int32_t clamp_index(int32_t i, int32_t n) {
  return i < 0 ? 0 : (i >= n ? n - 1 : i);
}

template <typename V>
status check_filter_args(const grid_view<V>& src, const V* dst, int32_t k) {
  if (src.cells == nullptr || dst == nullptr || !src.stride_fits()) return status::bad_argument;
  if (src.width < 1 || src.height < 1 || src.width > max_side || src.height > max_side)
    return status::bad_size;
  if (k != 3 && k != 5) return status::bad_argument;
  return status::ok;
}

}  // namespace

template <typename V>
status median_filter(const grid_view<V>& src, V* dst, int32_t k) {
  const status s = check_filter_args(src, dst, k);
  if (s != status::ok) return s;
  const int32_t h = k / 2;
  int32_t window[25];
  for (int32_t y = 0; y < src.height; ++y) {
    for (int32_t x = 0; x < src.width; ++x) {
      int32_t n = 0;
      for (int32_t j = -h; j <= h; ++j) {
        for (int32_t i = -h; i <= h; ++i) {
          // Insertion into the sorted window: at most 25 values, so this beats a histogram.
          const int32_t v = src.at(clamp_index(x + i, src.width), clamp_index(y + j, src.height));
          int32_t m = n++;
          while (m > 0 && window[m - 1] > v) {
            window[m] = window[m - 1];
            --m;
          }
          window[m] = v;
        }
      }
      dst[y * src.width + x] = static_cast<V>(window[n / 2]);
    }
  }
  return status::ok;
}

template <typename V>
status binomial_smooth(const grid_view<V>& src, V* dst, int32_t k, const binarize_params& b) {
  const status s = check_filter_args(src, dst, k);
  if (s != status::ok) return s;
  static const int32_t w3[3] = {1, 2, 1};
  static const int32_t w5[5] = {1, 4, 6, 4, 1};
  const int32_t* w = k == 3 ? w3 : w5;
  const int32_t h = k / 2;
  for (int32_t y = 0; y < src.height; ++y) {
    for (int32_t x = 0; x < src.width; ++x) {
      const int32_t centre = src.at(x, y);
      if (b.has_unknown && centre == b.unknown_value) {
        dst[y * src.width + x] = static_cast<V>(centre);
        continue;
      }
      int32_t sum = 0, weight = 0;
      for (int32_t j = -h; j <= h; ++j) {
        for (int32_t i = -h; i <= h; ++i) {
          const int32_t v = src.at(clamp_index(x + i, src.width), clamp_index(y + j, src.height));
          if (b.has_unknown && v == b.unknown_value) continue;
          const int32_t wij = w[i + h] * w[j + h];
          sum += wij * v;
          weight += wij;
        }
      }
      // Round half away from zero, so a symmetric input stays symmetric.
      const int32_t q = sum >= 0 ? (sum + weight / 2) / weight : -((-sum + weight / 2) / weight);
      dst[y * src.width + x] = static_cast<V>(q);
    }
  }
  return status::ok;
}

template status median_filter<int8_t>(const grid_view<int8_t>&, int8_t*, int32_t);
template status median_filter<int16_t>(const grid_view<int16_t>&, int16_t*, int32_t);
template status binomial_smooth<int8_t>(const grid_view<int8_t>&, int8_t*, int32_t, const binarize_params&);
template status binomial_smooth<int16_t>(const grid_view<int16_t>&, int16_t*, int32_t,
                                         const binarize_params&);

}  // namespace topogrid
