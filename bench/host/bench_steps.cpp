// Per-step timings of steps 3, 4 and 5 on a crop of a bundled map, or on a synthetic square
// grid: median of repeated runs, in nanoseconds per pixel and in time-stamp-counter ticks per
// pixel (the TSC runs at a constant rate, which is the nominal clock, not the current one).
//   bench_steps MAP SIZE [REPEATS] [--all-occupied]      MAP: a bundled map name or "synthetic"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <x86intrin.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "drawn_grid.h"
#include "pgm_fixture.h"

using namespace topogrid;
using namespace topogrid_test;

namespace {

drawn_grid crop(const drawn_grid& map, int32_t size, int32_t cx, int32_t cy) {
  drawn_grid out(size, size, kUnknown);
  for (int32_t y = 0; y < size; ++y)
    for (int32_t x = 0; x < size; ++x) {
      const int32_t sx = cx - size / 2 + x, sy = cy - size / 2 + y;
      if (sx >= 0 && sy >= 0 && sx < map.width && sy < map.height) out.at(x, y) = map.cells[static_cast<size_t>(sy) * map.width + sx];
    }
  return out;
}

// Rooms and pillars tiled over any size, for the scaling runs.
drawn_grid synthetic(int32_t size) {
  drawn_grid g(size, size);
  g.box(0, 0, size - 1, size - 1);
  for (int32_t y = 40; y < size - 1; y += 40) g.rect(0, y, size - 1, y, kWall);
  for (int32_t x = 40; x < size - 1; x += 40) g.rect(x, 0, x, size - 1, kWall);
  for (int32_t y = 20; y < size; y += 40)
    for (int32_t x = 0; x < size; x += 40) {
      g.rect(x + 15, y - 1, x + 25, y + 1, kFree);  // doors
      g.rect(x - 1, y - 5, x + 1, y + 5, kFree);
      g.rect(x + 18, y + 8, x + 21, y + 11, kWall);  // a pillar per room
    }
  return g;
}

struct sample {
  double ns[3];
  uint64_t ticks[3];
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: bench_steps MAP|synthetic SIZE [REPEATS] [--all-occupied]\n");
    return 2;
  }
  const int32_t size = atoi(argv[2]);
  const int repeats = argc > 3 ? atoi(argv[3]) : 21;
  const bool all_occupied = argc > 4 && strcmp(argv[4], "--all-occupied") == 0;
  drawn_grid g(1, 1);
  if (strcmp(argv[1], "synthetic") == 0) {
    g = synthetic(size);
  } else {
    drawn_grid map(1, 1);
    if (!load_bundled_map(argv[1], map)) {
      fprintf(stderr, "bench_steps: cannot read bundled map %s\n", argv[1]);
      return 1;
    }
    int32_t cx = map.width / 2, cy = map.height / 2;
    central_free_pixel(map, cx, cy);
    g = crop(map, size, cx, cy);
  }
  int32_t ox = size / 2, oy = size / 2;
  if (!central_free_pixel(g, ox, oy)) return 1;
  owned_workspace<int16_t> w(g.width, g.height);
  skeleton_params p = params_at(ox, oy, size, 10);
  p.all_occupied = all_occupied;
  std::vector<sample> runs;
  for (int i = 0; i < repeats; ++i) {
    sample s;
    auto t0 = std::chrono::steady_clock::now();
    uint64_t c0 = __rdtsc();
    if (wavefront(g.view(), p, w.ws) != status::ok) return 1;
    auto t1 = std::chrono::steady_clock::now();
    uint64_t c1 = __rdtsc();
    vector_distance_map(w.ws);
    auto t2 = std::chrono::steady_clock::now();
    uint64_t c2 = __rdtsc();
    edge_test(w.ws, p);
    auto t3 = std::chrono::steady_clock::now();
    uint64_t c3 = __rdtsc();
    s.ns[0] = std::chrono::duration<double, std::nano>(t1 - t0).count();
    s.ns[1] = std::chrono::duration<double, std::nano>(t2 - t1).count();
    s.ns[2] = std::chrono::duration<double, std::nano>(t3 - t2).count();
    s.ticks[0] = c1 - c0;
    s.ticks[1] = c2 - c1;
    s.ticks[2] = c3 - c2;
    runs.push_back(s);
  }
  const double px = static_cast<double>(size) * size;
  printf("%s %dx%d %s: reached %u seeds %u edges %u\n", argv[1], size, size, all_occupied ? "step3'" : "step3",
         w.ws.reached, w.ws.seeds, w.ws.edges);
  const char* names[3] = {"step3", "step4", "step5"};
  double total_ns = 0, total_ticks = 0;
  for (int k = 0; k < 3; ++k) {
    std::vector<double> ns, tk;
    for (const sample& s : runs) {
      ns.push_back(s.ns[k]);
      tk.push_back(static_cast<double>(s.ticks[k]));
    }
    std::nth_element(ns.begin(), ns.begin() + ns.size() / 2, ns.end());
    std::nth_element(tk.begin(), tk.begin() + tk.size() / 2, tk.end());
    const double mns = ns[ns.size() / 2], mtk = tk[tk.size() / 2];
    total_ns += mns;
    total_ticks += mtk;
    printf("  %s  median %9.1f us  %6.2f ns/px  %6.2f ticks/px\n", names[k], mns / 1000, mns / px, mtk / px);
  }
  printf("  total  median %9.1f us  %6.2f ns/px  %6.2f ticks/px\n", total_ns / 1000, total_ns / px, total_ticks / px);
  return 0;
}
