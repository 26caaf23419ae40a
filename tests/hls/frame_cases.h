#ifndef TOPOGRID_TESTS_HLS_FRAME_CASES_H
#define TOPOGRID_TESTS_HLS_FRAME_CASES_H
// Frames for checking the HLS kernel and the RTL against the core: each case is the zone box
// of one core run (step 3 then step 4, int16 mode), given as the kernel's input (the class of
// every pixel) and the core's vectors. Shared by the C-simulation test and the Verilator bench.
#include <stdint.h>

#include <string>
#include <vector>

namespace hls_check {

struct frame_case {
  std::string name;
  int w = 0;
  int h = 0;
  std::vector<uint8_t> classes;  // flags & 3 per pixel, rows top to bottom
  std::vector<int16_t> dx, dy;   // the core's vectors, same order (the kernel's output order);
                                 // -32768 = no vector
  int pairs = 0;                 // pairs of passes step 4 needs (one-bit model, frame_cases.cpp)
  // Step 5 on the same zone: the core's edge_test with D = robot_half and L = egvg_half (half
  // pixels, 0: no Extended GVG rule), chosen per case; edge[i] = the pixel's flag::edge.
  uint32_t robot_half = 2;
  uint32_t egvg_half = 0;
  std::vector<uint8_t> edge;
};

// A random log-odds grid of at most max_w x max_h cells with the given occupied share (percent),
// through step 3' (all_occupied) or the wavefront from a random free origin. With exact_size
// the grid is max_w x max_h and the range covers it, so the zone box is the whole grid.
frame_case random_case(uint32_t seed, int max_w, int max_h, int occupied_percent, bool all_occupied,
                       bool exact_size = false);

// A free grid with one wall pixel just outside the range circle, below the origin: one pair
// of passes leaves most of such a zone without a vector, so step 4 repeats it.
frame_case single_seed_case(uint32_t seed, int max_w, int max_h);

// A w x h crop of a P5 PGM map (0 occupied, 205 unknown, 254 free; unknown is free), the
// wavefront started at the free pixel nearest the crop's centre (step 3' if there is none).
// Returns false when the file cannot be read or the crop does not fit.
bool map_crop_case(const std::string& pgm_path, int x0, int y0, int w, int h, frame_case& out);

// The standard set: random grids of every shape up to max_w x max_h, plus crops of every map
// in maps_dir, plus 24 single-seed cases. `random_count` random cases.
std::vector<frame_case> standard_cases(int max_w, int max_h, int random_count, const std::string& maps_dir);

}  // namespace hls_check

#endif
