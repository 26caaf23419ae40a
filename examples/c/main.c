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

  port_init();
  floor_plan_draw(grid_cells);
  grid.cells = grid_cells;
  grid.width = FLOOR_PLAN_W;
  grid.height = FLOOR_PLAN_H;
  grid.stride = 0;
  grid.cell_type = TOPOGRID_CELLS_INT8;

  topogrid_default_params(&params); /* OccupancyGrid cells, unknown = free, keep nearest */
  params.origin_x = FLOOR_PLAN_ORIGIN_X;
  params.origin_y = FLOOR_PLAN_ORIGIN_Y;
  params.range_px = 96;
  params.robot_half_px = 4; /* robot size D = 2 px */

  status = topogrid_run(&grid, &params, TOPOGRID_INT16, workspace_storage, sizeof workspace_storage,
                        pool_storage, sizeof pool_storage, &ws, &graph);
  port_write("status ");
  port_write(topogrid_status_name(status));
  port_write("\n");
  if (status != TOPOGRID_OK && status != TOPOGRID_TRUNCATED) return 1;

  port_write("skeleton: reached ");
  print_u32(ws.reached);
  port_write(" pixels, ");
  print_u32(ws.edge_pixels);
  port_write(" edge pixels\ngraph: ");
  print_u32(graph.vertex_count);
  port_write(" vertices, ");
  print_u32(graph.edge_count);
  port_write(" edges, ");
  print_u32(graph.cycles);
  port_write(" cycles\n");
  for (i = 0; i < graph.vertex_count; ++i) {
    const topogrid_vertex* v = &graph.vertices[i];
    port_write("vertex ");
    print_u32(i);
    port_write(" at ");
    print_q4(v->x_q4);
    port_write(",");
    print_q4(v->y_q4);
    port_write(" degree ");
    print_u32(v->degree);
    port_write(" clearance^2 ");
    print_u32(v->clearance2);
    port_write("\n");
  }
  for (i = 0; i < graph.edge_count; ++i) {
    const topogrid_edge* e = &graph.edges[i];
    port_write("edge ");
    print_u32(e->a);
    port_write("-");
    print_u32(e->b);
    port_write(" length ");
    print_q4((int32_t)e->length_q4);
    port_write(" min clearance^2 ");
    print_u32(e->min_clearance2);
    port_write("\n");
  }
  port_write(graph.vertex_count > 0 ? "example ok\n" : "example FAILED: empty graph\n");
  return graph.vertex_count > 0 ? 0 : 1;
}
