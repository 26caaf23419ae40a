/* topogrid from C: a static workspace and static pools sized by the macros of topogrid.h,
 * one call for the whole pipeline, the graph printed through the port API.
 * Builds with -std=c99 -Wall -Wextra -Werror, for a host and for the boards of port/. */
#include <stdint.h>

#include "../common/floor_plan.h"
#include "../common/print.h"
#include "topogrid.h"
#include "topogrid/port.h"

static int8_t grid_cells[FLOOR_PLAN_W * FLOOR_PLAN_H];
static uint64_t workspace_storage[TOPOGRID_WORDS(TOPOGRID_WORKSPACE_BYTES_INT16(FLOOR_PLAN_W, FLOOR_PLAN_H))];
static uint64_t pool_storage[TOPOGRID_WORDS(TOPOGRID_GRAPH_POOL_BYTES_FOR_GRID(FLOOR_PLAN_W, FLOOR_PLAN_H))];

int main(void) {
  topogrid_grid grid;
  topogrid_params params;
  topogrid_workspace ws;
  topogrid_graph graph;
  topogrid_status status;
  uint32_t i;

  topogrid_port_init();
  floor_plan_draw(grid_cells);
  grid.cells = grid_cells;
  grid.width = FLOOR_PLAN_W;
  grid.height = FLOOR_PLAN_H;
  grid.stride = 0;
  grid.cell_type = TOPOGRID_CELLS_INT8;

  /* OccupancyGrid cells, unknown = free, keep nearest; dead ends judged by the robot radius
   * (TOPOGRID_LEAVES_ROBOT, as in C++; TOPOGRID_LEAVES_PAPER keeps the paper's every one),
   * no merging, the C++ library's graph thresholds. */
  topogrid_default_params(&params);
  params.origin_x = FLOOR_PLAN_ORIGIN_X;
  params.origin_y = FLOOR_PLAN_ORIGIN_Y;
  params.range_px = 96;
  params.robot_radius_half_px = 4; /* robot radius D = 2 px, in half pixels (steps 5 and 10) */

  status = topogrid_run(&grid, &params, TOPOGRID_INT16, workspace_storage, sizeof workspace_storage,
                        pool_storage, sizeof pool_storage, &ws, &graph);
  topogrid_port_write("status ");
  topogrid_port_write(topogrid_status_name(status));
  topogrid_port_write("\n");
  if (status < 0) return 1; /* TOPOGRID_TRUNCATED (> 0) is a usable, incomplete graph */

  topogrid_port_write("skeleton: reached ");
  print_u32(ws.reached);
  topogrid_port_write(" pixels, ");
  print_u32(ws.edge_pixels);
  topogrid_port_write(" edge pixels\ngraph: ");
  print_u32(graph.vertex_count);
  topogrid_port_write(" vertices, ");
  print_u32(graph.edge_count);
  topogrid_port_write(" edges, ");
  print_u32(graph.cycles);
  topogrid_port_write(" cycles, ");
  print_u32(graph.pruned_leaves);
  topogrid_port_write(" dead ends dropped\n");
  for (i = 0; i < graph.vertex_count; ++i) {
    const topogrid_vertex* v = &graph.vertices[i];
    topogrid_port_write("vertex ");
    print_u32(i);
    topogrid_port_write(" at ");
    print_q4(v->x_q4);
    topogrid_port_write(",");
    print_q4(v->y_q4);
    topogrid_port_write(" degree ");
    print_u32(v->degree);
    topogrid_port_write(" clearance^2 ");
    print_u32(v->clearance2);
    topogrid_port_write("\n");
  }
  for (i = 0; i < graph.edge_count; ++i) {
    const topogrid_edge* e = &graph.edges[i];
    topogrid_port_write("edge ");
    print_u32(e->a);
    topogrid_port_write("-");
    print_u32(e->b);
    topogrid_port_write(" length ");
    print_q4((int32_t)e->length_q4);
    topogrid_port_write(" min clearance^2 ");
    print_u32(e->min_clearance2);
    topogrid_port_write("\n");
  }
  topogrid_port_write(graph.vertex_count > 0 ? "example ok\n" : "example FAILED: empty graph\n");
  return graph.vertex_count > 0 ? 0 : 1;
}
