// Consumer check (C++): a 40 x 20 room with a pillar gives a skeleton and a graph with a cycle
// around the pillar. Exit 0 only then.
#include <stdint.h>
#include <stdio.h>

#include "topogrid/graph.h"
#include "topogrid/steps.h"

namespace {
constexpr int32_t W = 40, H = 20;
int8_t cells[W * H];
topogrid::static_workspace<int16_t, W, H> workspace;
topogrid::static_graph_pools<32, 64, 512, 128, 256> pools;
}  // namespace

int main() {
  for (int32_t y = 0; y < H; ++y)
    for (int32_t x = 0; x < W; ++x) {
      const bool wall = x == 0 || y == 0 || x == W - 1 || y == H - 1;
      const bool pillar = x >= 18 && x <= 21 && y >= 8 && y <= 11;
      cells[y * W + x] = (wall || pillar) ? 100 : 0;
    }
  topogrid::grid_view<int8_t> grid;
  grid.cells = cells;
  grid.width = W;
  grid.height = H;
  topogrid::skeleton_params p;
  p.origin_x = 5;
  p.origin_y = 5;
  p.range_px = 40;
  p.robot_radius_half_px = 2;
  p.binarize = topogrid::occupancy_grid_binarization();
  topogrid::status s = topogrid::extract_skeleton(grid, p, workspace);
  topogrid::graph_result r;
  if (s == topogrid::status::ok) s = topogrid::build_graph(workspace, topogrid::graph_params(), pools, r);
  printf("consumer_cpp: %s, %u vertices, %u edges, %u cycles\n", topogrid::status_name(s), r.vertex_count,
         r.edge_count, r.cycles);
  return s == topogrid::status::ok && r.cycles >= 1 ? 0 : 1;
}
