// Size arithmetic at the 32-bit wrap points, on the board itself: every size that does not fit
// in size_t must saturate at SIZE_MAX (so no buffer passes the check), and the stages must
// refuse a buffer that a wrapped size would have accepted. Before 0.2.0,
// graph_pool_bytes(82595525, 1, 1, 1, 1) was 48 on these targets and topogrid_build_graph took
// a 48-byte buffer for those capacities. Prints one line per check; exits 0 when all pass.
#include <stddef.h>
#include <stdint.h>

#include "topogrid.h"
#include "topogrid/graph.h"
#include "topogrid/port.h"
#include "topogrid/workspace.h"

static_assert(sizeof(size_t) == 4, "the wrap points below are those of a 32-bit size_t");
static_assert(topogrid::graph_pool_bytes(82595525, 1, 1, 1, 1) == SIZE_MAX, "the issue's case saturates");

namespace {

bool all_ok = true;

void check(bool ok, const char* what) {
  topogrid_port_write(ok ? "ok   " : "FAIL ");
  topogrid_port_write(what);
  topogrid_port_write("\n");
  all_ok = all_ok && ok;
}

// Run-time inputs: the checks below must not be folded away by the compiler.
volatile uint32_t g_vertices = 82595525;
volatile uint32_t g_side = 32767;

uint64_t g_small[6];  // 48 bytes, 8-byte aligned
uint64_t g_ws[TOPOGRID_WORDS(TOPOGRID_WORKSPACE_BYTES_INT16(8, 8))];
int8_t g_cells[8 * 8];

}  // namespace

int main() {
  topogrid_port_init();
  const uint32_t v = g_vertices;
  const size_t side = g_side;
  const size_t per_vertex = sizeof(topogrid::graph_vertex) + sizeof(topogrid::graph_cluster_work);  // 52
  check(topogrid::graph_pool_bytes(v, 1, 1, 1, 1) == SIZE_MAX,
        "graph_pool_bytes(82595525, 1, 1, 1, 1) saturates");
  check(topogrid_graph_pool_bytes(v, 1, 1, 1, 1) == SIZE_MAX, "topogrid_graph_pool_bytes saturates");
  check(TOPOGRID_GRAPH_POOL_BYTES(v, 1, 1, 1, 1) == 82595525ull * 52u + 44u, "the C macro counts in 64 bits");
  const size_t n = SIZE_MAX / per_vertex;
  check(topogrid::graph_pool_bytes(n, 0, 0, 0, 0) == n * per_vertex,
        "the last vertex count that fits is exact");
  check(topogrid::graph_pool_bytes(n + 1, 0, 0, 0, 0) == SIZE_MAX, "one more vertex saturates (product)");
  check(topogrid::graph_pool_bytes(n, 1, 0, 0, 0) == n * per_vertex + 24u, "a sum just below 4 GiB is exact");
  check(topogrid::graph_pool_bytes(n, 2, 0, 0, 0) == SIZE_MAX, "a sum past 4 GiB saturates (addition)");
  check(topogrid::workspace_bytes<int16_t>(side, side) == SIZE_MAX, "workspace_bytes<int16_t>(32767, 32767)");
  check(topogrid::workspace_bytes<int8_t>(side, side) == 32767u * 32767u * 3u,
        "workspace_bytes<int8_t> fits");
  check(topogrid_workspace_bytes(TOPOGRID_INT16, 32767, static_cast<int32_t>(side)) == SIZE_MAX,
        "topogrid_workspace_bytes(int16, 32767, 32767)");
  check(topogrid::graph_pool_bytes(topogrid::graph_pool_sizes_for_skeleton(0xFFFFFFFFu)) == SIZE_MAX,
        "pools for the largest skeleton saturate");

  topogrid::graph_pools pools;
  const topogrid::graph_pool_sizes wrap = {v, 1, 1, 1, 1};
  check(
      topogrid::carve_graph_pools(g_small, sizeof g_small, wrap, pools) == topogrid::status::buffer_too_small,
      "carve_graph_pools refuses 48 bytes for them");
  check(pools.vertices == nullptr, "and leaves the pools empty");

  // The C API on a real workspace after step 5.
  for (int i = 0; i < 64; ++i) g_cells[i] = (i < 8 || i >= 56 || i % 8 == 0 || i % 8 == 7) ? 100 : 0;
  topogrid_grid grid = {g_cells, 8, 8, 0, TOPOGRID_CELLS_INT8};
  topogrid_params p;
  topogrid_default_params(&p);
  p.origin_x = 3;
  p.origin_y = 3;
  p.range_px = 8;
  p.robot_radius_half_px = 2;
  topogrid_workspace ws;
  check(topogrid_run(&grid, &p, TOPOGRID_INT16, g_ws, sizeof g_ws, nullptr, 0, &ws, nullptr) == TOPOGRID_OK,
        "steps 3-5 on an 8 x 8 room");
  topogrid_graph graph;
  const topogrid_pool_sizes c_wrap = {v, 1, 1, 1, 1};
  check(topogrid_build_graph(&ws, &p, g_small, sizeof g_small, &c_wrap, &graph) == TOPOGRID_BUFFER_TOO_SMALL,
        "topogrid_build_graph refuses 48 bytes for 82595525 vertices");
  ws.width = 4000;  // changed after init: refused, never written
  check(topogrid_edge_test(&ws, &p) == TOPOGRID_BAD_SIZE, "a changed width is refused");

  topogrid_port_write(all_ok ? "sizes ok\n" : "sizes FAILED\n");
  return all_ok ? 0 : 1;
}
