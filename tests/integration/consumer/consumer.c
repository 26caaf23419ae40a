/* Consumer check (C99, through topogrid.h): the same room with a pillar as consumer.cpp, one
 * call; exit 0 only when the graph has a cycle around the pillar. */
#include <stdint.h>
#include <stdio.h>

#include "topogrid.h"

#define W 40
#define H 20
static int8_t cells[W * H];
static uint64_t ws_storage[TOPOGRID_WORDS(TOPOGRID_WORKSPACE_BYTES_INT8(W, H))];
static uint64_t pool_storage[TOPOGRID_WORDS(TOPOGRID_GRAPH_POOL_BYTES_FOR_GRID(W, H))];

int main(void) {
  topogrid_grid grid;
  topogrid_params p;
  topogrid_workspace ws;
  topogrid_graph g;
  topogrid_status s;
  int32_t x, y;
  for (y = 0; y < H; ++y)
    for (x = 0; x < W; ++x) {
      const int wall = x == 0 || y == 0 || x == W - 1 || y == H - 1;
      const int pillar = x >= 18 && x <= 21 && y >= 8 && y <= 11;
      cells[y * W + x] = (int8_t)((wall || pillar) ? 100 : 0);
    }
  grid.cells = cells;
  grid.width = W;
  grid.height = H;
  grid.stride = 0;
  grid.cell_type = TOPOGRID_CELLS_INT8;
  topogrid_default_params(&p);
  p.origin_x = 5;
  p.origin_y = 5;
  p.range_px = 40;
  p.robot_radius_half_px = 2;
  s = topogrid_run(&grid, &p, TOPOGRID_INT8, ws_storage, sizeof ws_storage, pool_storage, sizeof pool_storage,
                   &ws, &g);
  printf("consumer_c: %s, %u vertices, %u edges, %u cycles\n", topogrid_status_name(s),
         (unsigned)g.vertex_count, (unsigned)g.edge_count, (unsigned)g.cycles);
  return s == TOPOGRID_OK && g.cycles >= 1 ? 0 : 1;
}
