// topogrid in C++ firmware: the workspace and the graph pools are static objects whose sizes
// are template arguments, so the linker map shows the whole memory budget; the skeleton
// (steps 3-5) and the graph (steps 6-10) are one call each. The graph (every vertex and
// edge), the memory used and the cycle count around the two calls are printed through the
// port API.
//
// On QEMU the cycle counter reads 0 (QEMU does not model DWT CYCCNT); the tick count is then
// the one to read: under -icount it counts guest instructions (see port/include/topogrid/port.h).
#include <stdint.h>

#include "../common/floor_plan.h"
#include "../common/print.h"
#include "topogrid/graph.h"
#include "topogrid/port.h"
#include "topogrid/steps.h"
#include "topogrid/workspace.h"

namespace {

int8_t g_cells[FLOOR_PLAN_W * FLOOR_PLAN_H];
topogrid::static_workspace<int16_t, FLOOR_PLAN_W, FLOOR_PLAN_H> g_workspace;  // 6 bytes per pixel
topogrid::static_graph_pools<64, 128, 1024, 256, 512> g_pools;

void print_field(const char* name, uint32_t value) {
  topogrid_port_write(name);
  print_u32(value);
}

}  // namespace

int main() {
  topogrid_port_init();
  floor_plan_draw(g_cells);

  topogrid::grid_view<int8_t> grid;
  grid.cells = g_cells;
  grid.width = FLOOR_PLAN_W;
  grid.height = FLOOR_PLAN_H;

  topogrid::skeleton_params params;
  params.origin_x = FLOOR_PLAN_ORIGIN_X;
  params.origin_y = FLOOR_PLAN_ORIGIN_Y;
  params.range_px = 96;
  params.robot_radius_half_px = 4;  // robot radius D = 2 px, in half pixels
  params.binarize = topogrid::occupancy_grid_binarization();

  topogrid::graph_params graph_params;  // robot leaf rule: dead ends judged by step 5's D
  topogrid::graph_result graph;

  const uint32_t cycles0 = topogrid_port_cycles();
  const uint32_t ticks0 = topogrid_port_ticks();
  topogrid::status s = topogrid::extract_skeleton(grid, params, g_workspace);
  if (s == topogrid::status::ok) s = topogrid::build_graph(g_workspace, graph_params, g_pools, graph);
  const uint32_t ticks = topogrid_port_ticks() - ticks0;
  const uint32_t cycles = topogrid_port_cycles() - cycles0;

  topogrid_port_write("status ");
  topogrid_port_write(topogrid::status_name(s));
  print_field("\ngraph: vertices ", graph.vertex_count);
  print_field(" edges ", graph.edge_count);
  print_field(" cycles ", graph.cycles);
  topogrid_port_write("\n");
  for (uint32_t i = 0; i < graph.vertex_count; ++i) {
    const topogrid::graph_vertex& v = g_pools.vertices[i];
    print_vertex(i, v.x_q4, v.y_q4, v.degree, v.clearance2);
  }
  for (uint32_t i = 0; i < graph.edge_count; ++i) {
    const topogrid::graph_edge& e = g_pools.edges[i];
    print_edge(e.a, e.b, e.length_q4, e.min_clearance2);
  }
  print_field("memory: workspace ", static_cast<uint32_t>(sizeof(g_workspace)));
  print_field(" bytes, pools ", static_cast<uint32_t>(decltype(g_pools)::bytes));
  print_field(" bytes, stack used ", topogrid_port_stack_used());
  print_field(" bytes\ntime: cpu cycles ", cycles);
  print_field(" (0: no cycle counter), ticks ", ticks);
  print_field(" at ", topogrid_port_tick_hz());
  topogrid_port_write(" Hz\n");
  const bool ok = topogrid::succeeded(s) && graph.vertex_count > 0;  // ok, or truncated
  topogrid_port_write(ok ? "example ok\n" : "example FAILED\n");
  return ok ? 0 : 1;
}
