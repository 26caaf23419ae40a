#ifndef TOPOGRID_TESTS_VEDM_PAIRS_MODEL_H
#define TOPOGRID_TESTS_VEDM_PAIRS_MODEL_H
// Test support: step 4's passes on "has a vector" bits alone (the candidate structure of
// core/skeleton/src/vedm.cpp: a forward pass takes W, NW, N, NE, E; a backward pass E, SW, S,
// SE, W), to tell how many pairs of passes a zone needs and what one pair would leave.
#include <stdint.h>

#include <vector>

#include "topogrid/workspace.h"

namespace topogrid_test {

struct pairs_needed_result {
  int pairs = 0;              // pairs step 4 runs under its repeat rule
  long left_by_one_pair = 0;  // reached pixels one pair alone leaves without a vector
};

// `classes`: w * h flags (topogrid::flag::reached / seed), rows top to bottom.
inline pairs_needed_result pairs_needed(const std::vector<uint8_t>& classes, int32_t w, int32_t h) {
  std::vector<char> has(classes.size());
  auto idx = [w](int32_t x, int32_t y) {
    return static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x);
  };
  auto reached = [&](int32_t x, int32_t y) { return (classes[idx(x, y)] & topogrid::flag::reached) != 0; };
  long missing_before = 0;
  for (size_t i = 0; i < classes.size(); ++i) {
    has[i] = (classes[i] & topogrid::flag::seed) != 0;
    missing_before += (classes[i] & topogrid::flag::reached) != 0;
  }
  auto pass = [&](int32_t y0, int32_t y1, int32_t oy) {
    for (int32_t y = y0; y != y1 + oy; y += oy) {
      for (int32_t x = 0; x < w; ++x)
        for (int32_t i = -1; i <= 1; ++i)
          if (reached(x, y) && y - oy >= 0 && y - oy < h && x + i >= 0 && x + i < w &&
              has[idx(x + i, y - oy)])
            has[idx(x, y)] = 1;
      for (int32_t x = 1; x < w; ++x)
        if (reached(x, y) && has[idx(x - 1, y)]) has[idx(x, y)] = 1;
      for (int32_t x = w - 2; x >= 0; --x)
        if (reached(x, y) && has[idx(x + 1, y)]) has[idx(x, y)] = 1;
    }
  };
  pairs_needed_result r;
  for (;;) {
    pass(0, h - 1, 1);
    pass(h - 1, 0, -1);
    ++r.pairs;
    long missing = 0;
    for (int32_t y = 0; y < h; ++y)
      for (int32_t x = 0; x < w; ++x) missing += reached(x, y) && !has[idx(x, y)];
    if (r.pairs == 1) r.left_by_one_pair = missing;
    if (missing == 0 || missing == missing_before) break;
    missing_before = missing;
  }
  return r;
}

}  // namespace topogrid_test

#endif
