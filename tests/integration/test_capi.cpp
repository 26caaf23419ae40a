// The C API against the C++ API it wraps: same skeleton and graph bit for bit, the sizing
// macros equal to the functions, and the refusals (null, misaligned or small storage,
// out-of-order stages, full pools).
#include <CppUTest/TestHarness.h>
#include <stdint.h>
#include <string.h>

#include <vector>

#include "drawn_grid.h"
#include "graph_fixture.h"
#include "topogrid.h"
#include "topogrid/graph.h"

namespace {

using topogrid_test::drawn_grid;

// Two rooms joined by a door, a pillar in the larger one: a graph with a cycle.
drawn_grid two_rooms() {
  drawn_grid g(80, 50);
  g.box(0, 0, 79, 49);
  g.rect(40, 0, 41, 49, topogrid_test::kWall);
  g.rect(40, 20, 41, 28, topogrid_test::kFree);
  g.rect(15, 20, 22, 27, topogrid_test::kWall);
  g.rect(60, 5, 60, 5, topogrid_test::kUnknown);
  return g;
}

topogrid_grid c_grid(const drawn_grid& g) {
  topogrid_grid c;
  c.cells = g.cells.data();
  c.width = g.width;
  c.height = g.height;
  c.stride = 0;
  c.cell_type = TOPOGRID_CELLS_INT8;
  return c;
}

topogrid_params c_params() {
  topogrid_params p;
  topogrid_default_params(&p);
  p.origin_x = 8;
  p.origin_y = 8;
  p.range_px = 80;
  p.robot_radius_half_px = 4;
  return p;
}

// The same run through the C++ API, with pools as the C API would carve for `bytes`.
struct cpp_run {
  topogrid_test::owned_workspace<int16_t> ws{80, 50};
  topogrid_test::owned_pools pools;
  topogrid::graph_result result;
  topogrid::status status;

  cpp_run(const drawn_grid& g, const topogrid_pool_sizes& s)
      : pools(s.vertices, s.edges, s.pixels, s.vertex_pixels, s.queue) {
    status = topogrid::extract_skeleton(g.view(), topogrid_test::params_at(8, 8, 80, 4), ws.ws);
    if (status == topogrid::status::ok)
      status = topogrid::build_graph(ws.ws, topogrid::graph_params(), pools.view(), result);
  }
};

struct c_storage {
  std::vector<uint64_t> ws, pools;
  c_storage(size_t ws_bytes, size_t pool_bytes)
      : ws(TOPOGRID_WORDS(ws_bytes)), pools(TOPOGRID_WORDS(pool_bytes)) {}
};

}  // namespace

TEST_GROUP(capi){};

TEST(capi, sizing_macros_equal_the_functions_and_the_cpp_sizes) {
  CHECK_EQUAL(topogrid::workspace_bytes<int16_t>(300, 200), TOPOGRID_WORKSPACE_BYTES_INT16(300, 200));
  CHECK_EQUAL(topogrid::workspace_bytes<int8_t>(300, 200), TOPOGRID_WORKSPACE_BYTES_INT8(300, 200));
  CHECK_EQUAL(TOPOGRID_WORKSPACE_BYTES_INT16(300, 200), topogrid_workspace_bytes(TOPOGRID_INT16, 300, 200));
  CHECK_EQUAL(TOPOGRID_WORKSPACE_BYTES_INT8(300, 200), topogrid_workspace_bytes(TOPOGRID_INT8, 300, 200));
  CHECK_EQUAL(topogrid::graph_pool_bytes(7, 11, 13, 17, 19), TOPOGRID_GRAPH_POOL_BYTES(7, 11, 13, 17, 19));
  const topogrid_pool_sizes s = topogrid_pool_sizes_for_grid(300, 200);
  CHECK_EQUAL(TOPOGRID_POOL_VERTICES_FOR_GRID(300, 200), s.vertices);
  CHECK_EQUAL(TOPOGRID_POOL_QUEUE_FOR_GRID(300, 200), s.queue);
  CHECK_EQUAL(TOPOGRID_GRAPH_POOL_BYTES_FOR_GRID(300, 200),
              topogrid_graph_pool_bytes(s.vertices, s.edges, s.pixels, s.vertex_pixels, s.queue));
}

TEST(capi, pool_sizes_for_bytes_fit_the_bytes) {
  for (size_t bytes = 512; bytes < 200000; bytes = bytes * 3 + 17) {
    const topogrid_pool_sizes s = topogrid_pool_sizes_for_bytes(80, 50, bytes);
    CHECK(topogrid_graph_pool_bytes(s.vertices, s.edges, s.pixels, s.vertex_pixels, s.queue) <= bytes);
  }
  const topogrid_pool_sizes exact =
      topogrid_pool_sizes_for_bytes(80, 50, TOPOGRID_GRAPH_POOL_BYTES_FOR_GRID(80, 50));
  CHECK_EQUAL(TOPOGRID_POOL_VERTICES_FOR_GRID(80, 50), exact.vertices);
}

TEST(capi, one_call_gives_the_cpp_graph_bit_for_bit) {
  const drawn_grid g = two_rooms();
  const topogrid_grid grid = c_grid(g);
  const topogrid_params p = c_params();
  c_storage st(TOPOGRID_WORKSPACE_BYTES_INT16(80, 50), TOPOGRID_GRAPH_POOL_BYTES_FOR_GRID(80, 50));
  topogrid_workspace ws;
  topogrid_graph graph;
  const topogrid_status s = topogrid_run(&grid, &p, TOPOGRID_INT16, st.ws.data(), st.ws.size() * 8,
                                         st.pools.data(), st.pools.size() * 8, &ws, &graph);
  STRCMP_EQUAL("ok", topogrid_status_name(s));

  const cpp_run ref(g, topogrid_pool_sizes_for_bytes(80, 50, st.pools.size() * 8));
  CHECK(ref.status == topogrid::status::ok);
  CHECK(ref.result.cycles >= 1);
  CHECK_EQUAL(ref.ws.ws.reached, ws.reached);
  CHECK_EQUAL(ref.ws.ws.edges, ws.edge_pixels);
  CHECK_EQUAL(ref.result.vertex_count, graph.vertex_count);
  CHECK_EQUAL(ref.result.edge_count, graph.edge_count);
  CHECK_EQUAL(ref.result.pixel_count, graph.pixel_count);
  CHECK_EQUAL(ref.result.cycles, graph.cycles);
  CHECK_EQUAL(ref.result.loops_kept, graph.loops_kept);
  MEMCMP_EQUAL(ref.pools.vertices.data(), graph.vertices, graph.vertex_count * sizeof(topogrid_vertex));
  MEMCMP_EQUAL(ref.pools.edges.data(), graph.edges, graph.edge_count * sizeof(topogrid_edge));
  MEMCMP_EQUAL(ref.pools.pixels.data(), graph.pixels, graph.pixel_count * sizeof(topogrid_pixel));
  for (int32_t y = 0; y < 50; ++y)
    for (int32_t x = 0; x < 80; ++x) CHECK_EQUAL(ref.ws.ws.flags_at(x, y), topogrid_pixel_flags(&ws, x, y));
}

TEST(capi, stage_calls_equal_the_one_call_in_int8_mode) {
  const drawn_grid g = two_rooms();
  const topogrid_grid grid = c_grid(g);
  const topogrid_params p = c_params();
  c_storage one(TOPOGRID_WORKSPACE_BYTES_INT8(80, 50), 40000),
      staged(TOPOGRID_WORKSPACE_BYTES_INT8(80, 50), 40000);
  topogrid_workspace ws1, ws2;
  topogrid_graph g1, g2;
  CHECK_EQUAL(TOPOGRID_OK, topogrid_run(&grid, &p, TOPOGRID_INT8, one.ws.data(), one.ws.size() * 8,
                                        one.pools.data(), 40000, &ws1, &g1));
  CHECK_EQUAL(TOPOGRID_OK,
              topogrid_workspace_init(&ws2, TOPOGRID_INT8, staged.ws.data(), staged.ws.size() * 8, 80, 50));
  CHECK_EQUAL(TOPOGRID_NOT_READY, topogrid_edge_test(&ws2, &p));
  CHECK_EQUAL(TOPOGRID_OK, topogrid_wavefront(&grid, &p, &ws2));
  CHECK_EQUAL(TOPOGRID_OK, topogrid_vector_distance_map(&ws2));
  CHECK_EQUAL(TOPOGRID_OK, topogrid_edge_test(&ws2, &p));
  CHECK_EQUAL(TOPOGRID_OK, topogrid_build_graph(&ws2, &p, staged.pools.data(), 40000, nullptr, &g2));
  CHECK_EQUAL(g1.vertex_count, g2.vertex_count);
  CHECK_EQUAL(g1.edge_count, g2.edge_count);
  CHECK(g1.vertex_count > 0);
  MEMCMP_EQUAL(g1.edges, g2.edges, g1.edge_count * sizeof(topogrid_edge));
  MEMCMP_EQUAL(one.ws.data(), staged.ws.data(), TOPOGRID_WORKSPACE_BYTES_INT8(80, 50));
}

TEST(capi, refuses_bad_storage_and_arguments) {
  const drawn_grid g = two_rooms();
  const topogrid_grid grid = c_grid(g);
  topogrid_params p = c_params();
  c_storage st(TOPOGRID_WORKSPACE_BYTES_INT16(80, 50), 4096);
  topogrid_workspace ws;
  topogrid_graph graph;
  unsigned char* misaligned = reinterpret_cast<unsigned char*>(st.ws.data()) + 2;
  CHECK_EQUAL(TOPOGRID_BAD_ARGUMENT, topogrid_workspace_init(&ws, TOPOGRID_INT16, misaligned, 1000, 80, 50));
  CHECK_EQUAL(TOPOGRID_BAD_ARGUMENT, topogrid_workspace_init(&ws, TOPOGRID_INT16, nullptr, 1000, 80, 50));
  CHECK_EQUAL(TOPOGRID_BAD_ARGUMENT, topogrid_workspace_init(&ws, static_cast<topogrid_mode>(12),
                                                             st.ws.data(), st.ws.size() * 8, 80, 50));
  CHECK_EQUAL(TOPOGRID_BUFFER_TOO_SMALL, topogrid_run(&grid, &p, TOPOGRID_INT16, st.ws.data(),
                                                      st.ws.size() * 8 - 6, nullptr, 0, &ws, nullptr));
  CHECK_EQUAL(TOPOGRID_BAD_ARGUMENT, topogrid_vector_distance_map(&ws));  // its init failed: no storage
  CHECK_EQUAL(TOPOGRID_BAD_ARGUMENT, topogrid_run(nullptr, &p, TOPOGRID_INT16, st.ws.data(), st.ws.size() * 8,
                                                  nullptr, 0, &ws, nullptr));
  p.origin_x = 0;  // a wall
  p.origin_y = 0;
  CHECK_EQUAL(TOPOGRID_ORIGIN_OCCUPIED, topogrid_run(&grid, &p, TOPOGRID_INT16, st.ws.data(),
                                                     st.ws.size() * 8, nullptr, 0, &ws, nullptr));
  p = c_params();
  CHECK_EQUAL(TOPOGRID_OK, topogrid_run(&grid, &p, TOPOGRID_INT16, st.ws.data(), st.ws.size() * 8, nullptr, 0,
                                        &ws, nullptr));
  CHECK_EQUAL(TOPOGRID_BUFFER_TOO_SMALL, topogrid_build_graph(&ws, &p, st.pools.data(), 16, nullptr, &graph));
}

TEST(capi, full_pools_give_a_valid_truncated_graph) {
  const drawn_grid g = two_rooms();
  const topogrid_grid grid = c_grid(g);
  const topogrid_params p = c_params();
  c_storage st(TOPOGRID_WORKSPACE_BYTES_INT16(80, 50), 8192);
  topogrid_workspace ws;
  topogrid_graph graph;
  const topogrid_pool_sizes tiny = {3, 2, 20, 64, 256};
  CHECK_EQUAL(TOPOGRID_OK, topogrid_run(&grid, &p, TOPOGRID_INT16, st.ws.data(), st.ws.size() * 8, nullptr, 0,
                                        &ws, nullptr));
  CHECK_EQUAL(TOPOGRID_TRUNCATED, topogrid_build_graph(&ws, &p, st.pools.data(), 8192, &tiny, &graph));
  CHECK_EQUAL(1, graph.truncated);
  CHECK(graph.vertex_count <= 3 && graph.edge_count <= 2 && graph.pixel_count <= 20);
  for (uint32_t i = 0; i < graph.edge_count; ++i) {
    CHECK(graph.edges[i].a < graph.vertex_count && graph.edges[i].b < graph.vertex_count);
    CHECK(graph.edges[i].first_pixel + graph.edges[i].pixel_count <= graph.pixel_count);
  }
}

TEST(capi, status_names) {
  STRCMP_EQUAL("ok", topogrid_status_name(TOPOGRID_OK));
  STRCMP_EQUAL("truncated", topogrid_status_name(TOPOGRID_TRUNCATED));
  STRCMP_EQUAL("not_ready", topogrid_status_name(TOPOGRID_NOT_READY));
  STRCMP_EQUAL("unknown_status", topogrid_status_name(1000));
  STRCMP_EQUAL("unknown_status", topogrid_status_name(5));
}
