// The C API against the C++ API it wraps: every function, every constant. The values are
// pinned (they are the ABI, docs/design.md "Status codes"); each stage's result equals the C++
// one bit for bit, each parameter field reaches the core (a variant that changes the output
// must change it the same way in C and C++), the refusals and the record layouts as a C
// compiler sees them.
#include <CppUTest/TestHarness.h>
#include <stdint.h>
#include <string.h>

#include <vector>

#include "drawn_grid.h"
#include "graph_fixture.h"
#include "layout_fields.h"
#include "status_equal.h"
#include "topogrid.h"
#include "topogrid/graph.h"

extern "C" {
extern const size_t topogrid_c_layout[];
extern const size_t topogrid_c_layout_count;
}

namespace {

using topogrid::status;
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

// A small room (the origin's) and, apart from it behind a solid wall, a large room with a
// pillar: step 6 keeps a different part for each keep mode.
drawn_grid apart_rooms() {
  drawn_grid g(90, 50);
  g.box(0, 0, 89, 49);
  g.rect(20, 0, 22, 49, topogrid_test::kWall);
  g.rect(50, 20, 60, 29, topogrid_test::kWall);
  g.rect(5, 30, 14, 34, topogrid_test::kUnknown);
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

// The C++ graph parameters of a C run: the library's defaults, as the command line sets them
// (C's defaults must be these). D is the workspace's, from step 5, on both sides.
topogrid::graph_params cpp_graph_params(topogrid::keep_mode keep, bool merge, topogrid::leaf_rule leaves) {
  topogrid::graph_params gp;
  gp.keep = keep;
  gp.merge_degree2 = merge;
  gp.leaves = leaves;
  return gp;
}

// Every count of graph_result against its C twin (the pointers are compared by the callers).
void same_counts(const topogrid::graph_result& cpp, const topogrid_graph& c) {
  LONGS_EQUAL(cpp.vertex_count, c.vertex_count);
  LONGS_EQUAL(cpp.edge_count, c.edge_count);
  LONGS_EQUAL(cpp.pixel_count, c.pixel_count);
  LONGS_EQUAL(cpp.components, c.components);
  LONGS_EQUAL(cpp.cycles, c.cycles);
  LONGS_EQUAL(cpp.skeleton_components, c.skeleton_components);
  LONGS_EQUAL(cpp.kept_pixels, c.kept_pixels);
  LONGS_EQUAL(cpp.vertex_pixels, c.vertex_pixels);
  LONGS_EQUAL(cpp.segments, c.segments);
  LONGS_EQUAL(cpp.pruned_dangling, c.pruned_dangling);
  LONGS_EQUAL(cpp.pruned_self_loops, c.pruned_self_loops);
  LONGS_EQUAL(cpp.loops_kept, c.loops_kept);
  LONGS_EQUAL(cpp.pruned_multi, c.pruned_multi);
  LONGS_EQUAL(cpp.pruned_leaves, c.pruned_leaves);
  LONGS_EQUAL(cpp.dropped_fragments, c.dropped_fragments);
  LONGS_EQUAL(cpp.joined_passages, c.joined_passages);
  LONGS_EQUAL(cpp.merged_vertices, c.merged_vertices);
  LONGS_EQUAL(cpp.vertices_used, c.vertices_used);
  LONGS_EQUAL(cpp.edges_used, c.edges_used);
  LONGS_EQUAL(cpp.pixels_used, c.pixels_used);
  LONGS_EQUAL(cpp.vertex_pixels_used, c.vertex_pixels_used);
  LONGS_EQUAL(cpp.queue_used, c.queue_used);
  LONGS_EQUAL(cpp.truncated ? 1 : 0, c.truncated);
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
      status = topogrid::build_graph(
          ws.ws, cpp_graph_params(topogrid::keep_mode::nearest, false, topogrid::leaf_rule::robot),
          pools.view(), result);
  }
};

struct c_storage {
  std::vector<uint64_t> ws, pools;
  c_storage(uint64_t ws_bytes, uint64_t pool_bytes)
      : ws(static_cast<size_t>(TOPOGRID_WORDS(ws_bytes))),
        pools(static_cast<size_t>(TOPOGRID_WORDS(pool_bytes))) {}
  size_t ws_bytes() const { return ws.size() * 8; }
  size_t pool_bytes() const { return pools.size() * 8; }
};

// Steps 3-5 through the C API (int16 mode), every pixel's flags and the counts.
struct c_skeleton {
  c_storage st;
  topogrid_workspace ws;
  topogrid_status status;
  c_skeleton(const topogrid_grid& grid, const topogrid_params& p)
      : st(TOPOGRID_WORKSPACE_BYTES_INT16(grid.width, grid.height), 0) {
    status = topogrid_run(&grid, &p, TOPOGRID_INT16, st.ws.data(), st.ws_bytes(), nullptr, 0, &ws, nullptr);
  }
};

// The C++ parameters a C user means by `p`, written out independently of the C API's code.
topogrid::skeleton_params cpp_params(const topogrid_params& p) {
  topogrid::skeleton_params s;
  s.origin_x = p.origin_x;
  s.origin_y = p.origin_y;
  s.range_px = p.range_px;
  s.robot_radius_half_px = p.robot_radius_half_px;
  s.egvg_distance_half_px = p.egvg_distance_half_px;
  s.all_occupied = p.all_occupied != 0;
  s.binarize.threshold = p.threshold;
  s.binarize.has_unknown = p.has_unknown != 0;
  s.binarize.unknown_value = p.unknown_value;
  s.binarize.unknown =
      p.unknown_policy == 1 ? topogrid::unknown_policy::occupied : topogrid::unknown_policy::free;
  return s;
}

// Fails unless the C run of `p` equals the C++ run pixel for pixel; returns the C flags.
template <typename V>
std::vector<uint8_t> same_skeleton(const topogrid_grid& grid, const topogrid::grid_view<V>& view,
                                   const topogrid_params& p) {
  c_skeleton c(grid, p);
  STATUS_EQUAL(TOPOGRID_OK, c.status);
  topogrid_test::owned_workspace<int16_t> ref(grid.width, grid.height);
  STATUS_EQUAL(status::ok, topogrid::extract_skeleton(view, cpp_params(p), ref.ws));
  LONGS_EQUAL(ref.ws.reached(), c.ws.reached);
  LONGS_EQUAL(ref.ws.seeds(), c.ws.seeds);
  LONGS_EQUAL(ref.ws.edges(), c.ws.edge_pixels);
  std::vector<uint8_t> flags;
  for (int32_t y = 0; y < grid.height; ++y)
    for (int32_t x = 0; x < grid.width; ++x) {
      flags.push_back(topogrid_pixel_flags(&c.ws, x, y));
      LONGS_EQUAL(ref.ws.flags_at(x, y), flags.back());
    }
  return flags;
}

// The graph of `p` through the C API and through the C++ API with `gp`.
struct both_graphs {
  topogrid_graph c;
  topogrid::graph_result cpp;
  std::vector<topogrid_vertex> c_vertices;
  std::vector<topogrid_edge> c_edges;
};

// Steps 3-5 with `skeleton_p`, then steps 6-10 with `p` (the one call when they are the same).
// Pools of `pool_bytes` (0: TOPOGRID_GRAPH_POOL_BYTES_FOR_GRID) on both sides; `expected` is
// the status both must return.
both_graphs same_graph_after(const drawn_grid& g, const topogrid_params& skeleton_p, const topogrid_params& p,
                             const topogrid::graph_params& gp, uint64_t pool_bytes = 0,
                             topogrid_status expected = TOPOGRID_OK) {
  const topogrid_grid grid = c_grid(g);
  c_storage st(TOPOGRID_WORKSPACE_BYTES_INT16(g.width, g.height),
               pool_bytes != 0 ? pool_bytes : TOPOGRID_GRAPH_POOL_BYTES_FOR_GRID(g.width, g.height));
  topogrid_workspace ws;
  both_graphs out;
  if (&skeleton_p == &p) {
    STATUS_EQUAL(expected, topogrid_run(&grid, &p, TOPOGRID_INT16, st.ws.data(), st.ws_bytes(),
                                        st.pools.data(), st.pool_bytes(), &ws, &out.c));
  } else {
    STATUS_EQUAL(TOPOGRID_OK, topogrid_run(&grid, &skeleton_p, TOPOGRID_INT16, st.ws.data(), st.ws_bytes(),
                                           nullptr, 0, &ws, nullptr));
    STATUS_EQUAL(expected, topogrid_build_graph(&ws, &p, st.pools.data(), st.pool_bytes(), nullptr, &out.c));
  }
  out.c_vertices.assign(out.c.vertices, out.c.vertices + out.c.vertex_count);
  out.c_edges.assign(out.c.edges, out.c.edges + out.c.edge_count);
  const topogrid_pool_sizes s = topogrid_pool_sizes_for_bytes(g.width, g.height, st.pool_bytes());
  topogrid_test::owned_workspace<int16_t> w(g.width, g.height);
  topogrid_test::owned_pools pools(s.vertices, s.edges, s.pixels, s.vertex_pixels, s.queue);
  STATUS_EQUAL(status::ok, topogrid::extract_skeleton(g.view(), cpp_params(skeleton_p), w.ws));
  STATUS_EQUAL(expected, static_cast<int>(topogrid::build_graph(w.ws, gp, pools.view(), out.cpp)));
  same_counts(out.cpp, out.c);
  MEMCMP_EQUAL(pools.vertices.data(), out.c.vertices, out.c.vertex_count * sizeof(topogrid_vertex));
  MEMCMP_EQUAL(pools.edges.data(), out.c.edges, out.c.edge_count * sizeof(topogrid_edge));
  MEMCMP_EQUAL(pools.pixels.data(), out.c.pixels, out.c.pixel_count * sizeof(topogrid_pixel));
  return out;
}

both_graphs same_graph(const drawn_grid& g, const topogrid_params& p, const topogrid::graph_params& gp,
                       uint64_t pool_bytes = 0, topogrid_status expected = TOPOGRID_OK) {
  return same_graph_after(g, p, p, gp, pool_bytes, expected);
}

}  // namespace

TEST_GROUP(capi){};

TEST(capi, status_values_and_names_are_the_abi) {
  // Pinned: a status code never changes value (firmware logs and other languages hold them).
  const struct {
    topogrid_status c;
    topogrid::status cpp;
    long value;
    const char* name;
  } codes[] = {
      {TOPOGRID_OK, status::ok, 0, "ok"},
      {TOPOGRID_TRUNCATED, status::truncated, 1, "truncated"},
      {TOPOGRID_BAD_SIZE, status::bad_size, -1, "bad_size"},
      {TOPOGRID_ORIGIN_OUTSIDE, status::origin_outside, -2, "origin_outside"},
      {TOPOGRID_ORIGIN_OCCUPIED, status::origin_occupied, -3, "origin_occupied"},
      {TOPOGRID_BAD_ROBOT_RADIUS, status::bad_robot_radius, -4, "bad_robot_radius"},
      {TOPOGRID_BAD_RANGE, status::bad_range, -5, "bad_range"},
      {TOPOGRID_BUFFER_TOO_SMALL, status::buffer_too_small, -6, "buffer_too_small"},
      {TOPOGRID_ZONE_TOO_LARGE, status::zone_too_large, -7, "zone_too_large"},
      {TOPOGRID_BAD_ARGUMENT, status::bad_argument, -8, "bad_argument"},
      {TOPOGRID_NOT_READY, status::not_ready, -10, "not_ready"},
      {TOPOGRID_UNSUPPORTED, status::unsupported, -11, "unsupported"},
  };
  for (const auto& k : codes) {
    LONGS_EQUAL_TEXT(k.value, k.c, k.name);
    LONGS_EQUAL_TEXT(k.value, static_cast<int>(k.cpp), k.name);
    STRCMP_EQUAL(k.name, topogrid_status_name(k.c));
    STRCMP_EQUAL(k.name, topogrid::status_name(k.cpp));
    CHECK_EQUAL_TEXT(k.value >= 0, topogrid::succeeded(k.cpp), k.name);
  }
  // Every value from -128 to 127 outside the list is unknown (the old truncated, -9, too).
  int known = 0;
  for (int v = -200; v <= 200; ++v)
    if (strcmp(topogrid_status_name(v), "unknown_status") != 0) ++known;
  LONGS_EQUAL(12, known);
  STRCMP_EQUAL("unknown_status", topogrid_status_name(-9));
  STRCMP_EQUAL("unknown_status", topogrid_status_name(1000));
}

TEST(capi, flag_values_are_the_abi) {
  LONGS_EQUAL(0x01, TOPOGRID_FLAG_REACHED);
  LONGS_EQUAL(0x02, TOPOGRID_FLAG_SEED);
  LONGS_EQUAL(0x04, TOPOGRID_FLAG_EDGE);
  LONGS_EQUAL(0x10, TOPOGRID_FLAG_GRAPH_VERTEX);
  LONGS_EQUAL(0x20, TOPOGRID_FLAG_GRAPH_ZONE);
  LONGS_EQUAL(0x40, TOPOGRID_FLAG_GRAPH_MARK);
  LONGS_EQUAL(0x80, TOPOGRID_FLAG_GRAPH_KEEP);
  LONGS_EQUAL(topogrid::flag::reached, TOPOGRID_FLAG_REACHED);
  LONGS_EQUAL(topogrid::flag::seed, TOPOGRID_FLAG_SEED);
  LONGS_EQUAL(topogrid::flag::edge, TOPOGRID_FLAG_EDGE);
  LONGS_EQUAL(topogrid::flag::graph_vertex, TOPOGRID_FLAG_GRAPH_VERTEX);
  LONGS_EQUAL(topogrid::flag::graph_zone, TOPOGRID_FLAG_GRAPH_ZONE);
  LONGS_EQUAL(topogrid::flag::graph_mark, TOPOGRID_FLAG_GRAPH_MARK);
  LONGS_EQUAL(topogrid::flag::graph_keep, TOPOGRID_FLAG_GRAPH_KEEP);
  LONGS_EQUAL(0, TOPOGRID_CELLS_INT8);
  LONGS_EQUAL(1, TOPOGRID_CELLS_INT16);
  LONGS_EQUAL(16, TOPOGRID_INT16);
  LONGS_EQUAL(8, TOPOGRID_INT8);
  LONGS_EQUAL(0, TOPOGRID_UNKNOWN_FREE);
  LONGS_EQUAL(1, TOPOGRID_UNKNOWN_OCCUPIED);
  LONGS_EQUAL(0, TOPOGRID_KEEP_ALL);
  LONGS_EQUAL(1, TOPOGRID_KEEP_NEAREST);
  LONGS_EQUAL(2, TOPOGRID_KEEP_LARGEST);
}

TEST(capi, the_flags_mean_what_they_say) {
  const drawn_grid g = two_rooms();
  const topogrid_grid grid = c_grid(g);
  const topogrid_params p = c_params();
  c_skeleton c(grid, p);
  STATUS_EQUAL(TOPOGRID_OK, c.status);
  LONGS_EQUAL(TOPOGRID_FLAG_REACHED, topogrid_pixel_flags(&c.ws, 2, 8) & ~TOPOGRID_FLAG_EDGE);  // free
  LONGS_EQUAL(TOPOGRID_FLAG_SEED, topogrid_pixel_flags(&c.ws, 0, 8));  // the wall next to it
  long reached = 0, seeds = 0, edges = 0;
  for (int32_t y = 0; y < 50; ++y)
    for (int32_t x = 0; x < 80; ++x) {
      const uint8_t f = topogrid_pixel_flags(&c.ws, x, y);
      reached += (f & TOPOGRID_FLAG_REACHED) != 0;
      seeds += (f & TOPOGRID_FLAG_SEED) != 0;
      edges += (f & TOPOGRID_FLAG_EDGE) != 0;
      if (f & TOPOGRID_FLAG_EDGE) CHECK(f & TOPOGRID_FLAG_REACHED);
      if (f & TOPOGRID_FLAG_SEED) LONGS_EQUAL(topogrid_test::kWall, g.cells[static_cast<size_t>(y * 80 + x)]);
    }
  LONGS_EQUAL(c.ws.reached, reached);
  LONGS_EQUAL(c.ws.seeds, seeds);
  LONGS_EQUAL(c.ws.edge_pixels, edges);
  CHECK(edges > 20);
  LONGS_EQUAL(0, topogrid_pixel_flags(&c.ws, -1, 0));
  LONGS_EQUAL(0, topogrid_pixel_flags(&c.ws, 80, 0));
  LONGS_EQUAL(0, topogrid_pixel_flags(nullptr, 8, 8));
}

TEST(capi, sizing_macros_equal_the_functions_and_the_cpp_sizes) {
  CHECK_EQUAL(topogrid::workspace_bytes<int16_t>(300, 200), TOPOGRID_WORKSPACE_BYTES_INT16(300, 200));
  CHECK_EQUAL(topogrid::workspace_bytes<int8_t>(300, 200), TOPOGRID_WORKSPACE_BYTES_INT8(300, 200));
  CHECK_EQUAL(TOPOGRID_WORKSPACE_BYTES_INT16(300, 200), topogrid_workspace_bytes(TOPOGRID_INT16, 300, 200));
  CHECK_EQUAL(TOPOGRID_WORKSPACE_BYTES_INT8(300, 200), topogrid_workspace_bytes(TOPOGRID_INT8, 300, 200));
  LONGS_EQUAL(0, topogrid_workspace_bytes(TOPOGRID_INT16, 0, 200));
  LONGS_EQUAL(0, topogrid_workspace_bytes(TOPOGRID_INT16, 300, -1));
  CHECK_EQUAL(topogrid::graph_pool_bytes(7, 11, 13, 17, 19), TOPOGRID_GRAPH_POOL_BYTES(7, 11, 13, 17, 19));
  CHECK_EQUAL(TOPOGRID_GRAPH_POOL_BYTES(7, 11, 13, 17, 19), topogrid_graph_pool_bytes(7, 11, 13, 17, 19));
  const topogrid_pool_sizes s = topogrid_pool_sizes_for_grid(300, 200);
  CHECK_EQUAL(TOPOGRID_POOL_VERTICES_FOR_GRID(300, 200), s.vertices);
  CHECK_EQUAL(TOPOGRID_POOL_EDGES_FOR_GRID(300, 200), s.edges);
  CHECK_EQUAL(TOPOGRID_POOL_PIXELS_FOR_GRID(300, 200), s.pixels);
  CHECK_EQUAL(TOPOGRID_POOL_VERTEX_PIXELS_FOR_GRID(300, 200), s.vertex_pixels);
  CHECK_EQUAL(TOPOGRID_POOL_QUEUE_FOR_GRID(300, 200), s.queue);
  CHECK_EQUAL(TOPOGRID_GRAPH_POOL_BYTES_FOR_GRID(300, 200),
              topogrid_graph_pool_bytes(s.vertices, s.edges, s.pixels, s.vertex_pixels, s.queue));
}

TEST(capi, sizes_past_size_t_saturate_and_are_refused) {
  // The case: on a 32-bit target these counts wrapped to 48 bytes. Every target must
  // ask for more than a 48-byte buffer holds (tests/target repeats this on the MCU presets).
  CHECK(topogrid_graph_pool_bytes(82595525, 1, 1, 1, 1) > 48);
  CHECK(TOPOGRID_GRAPH_POOL_BYTES(82595525, 1, 1, 1, 1) == 82595525ull * 52u + 44u);
  CHECK(topogrid::graph_pool_bytes(SIZE_MAX, 1, 1, 1, 1) == SIZE_MAX);
  CHECK(topogrid::graph_pool_bytes(1, 1, 1, 1, SIZE_MAX / 2) == SIZE_MAX);
  CHECK(topogrid::workspace_bytes<int16_t>(SIZE_MAX / 4, 2) == SIZE_MAX);
  CHECK(TOPOGRID_WORKSPACE_BYTES_INT16(32767, 32767) == 32767ull * 32767ull * 6u);
  const drawn_grid g = two_rooms();
  const topogrid_grid grid = c_grid(g);
  const topogrid_params p = c_params();
  c_skeleton c(grid, p);
  STATUS_EQUAL(TOPOGRID_OK, c.status);
  uint64_t small[6];
  topogrid_graph graph;
  const topogrid_pool_sizes wrap = {82595525, 1, 1, 1, 1};
  STATUS_EQUAL(TOPOGRID_BUFFER_TOO_SMALL,
               topogrid_build_graph(&c.ws, &p, small, sizeof small, &wrap, &graph));
  LONGS_EQUAL(0, graph.vertex_count);
}

TEST(capi, pool_sizes_for_bytes_fit_the_bytes) {
  for (size_t bytes = 512; bytes < 200000; bytes = bytes * 3 + 17) {
    const topogrid_pool_sizes s = topogrid_pool_sizes_for_bytes(80, 50, bytes);
    CHECK(topogrid_graph_pool_bytes(s.vertices, s.edges, s.pixels, s.vertex_pixels, s.queue) <= bytes);
  }
  const topogrid_pool_sizes exact =
      topogrid_pool_sizes_for_bytes(80, 50, TOPOGRID_GRAPH_POOL_BYTES_FOR_GRID(80, 50));
  CHECK_EQUAL(TOPOGRID_POOL_VERTICES_FOR_GRID(80, 50), exact.vertices);
  CHECK_EQUAL(TOPOGRID_POOL_QUEUE_FOR_GRID(80, 50), exact.queue);
}

TEST(capi, one_call_gives_the_cpp_graph_bit_for_bit) {
  const drawn_grid g = two_rooms();
  const topogrid_grid grid = c_grid(g);
  const topogrid_params p = c_params();
  c_storage st(TOPOGRID_WORKSPACE_BYTES_INT16(80, 50), TOPOGRID_GRAPH_POOL_BYTES_FOR_GRID(80, 50));
  topogrid_workspace ws;
  topogrid_graph graph;
  STATUS_EQUAL(TOPOGRID_OK, topogrid_run(&grid, &p, TOPOGRID_INT16, st.ws.data(), st.ws_bytes(),
                                         st.pools.data(), st.pool_bytes(), &ws, &graph));

  const cpp_run ref(g, topogrid_pool_sizes_for_bytes(80, 50, st.pool_bytes()));
  STATUS_EQUAL(status::ok, ref.status);
  CHECK(ref.result.cycles >= 1);
  CHECK_EQUAL(ref.ws.ws.reached(), ws.reached);
  CHECK_EQUAL(ref.ws.ws.seeds(), ws.seeds);
  CHECK_EQUAL(ref.ws.ws.edges(), ws.edge_pixels);
  CHECK_EQUAL(ref.ws.ws.box().x0, ws.box_x0);
  CHECK_EQUAL(ref.ws.ws.box().y1, ws.box_y1);
  same_counts(ref.result, graph);
  LONGS_EQUAL(0, graph.truncated);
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
  STATUS_EQUAL(TOPOGRID_OK, topogrid_run(&grid, &p, TOPOGRID_INT8, one.ws.data(), one.ws_bytes(),
                                         one.pools.data(), 40000, &ws1, &g1));
  STATUS_EQUAL(TOPOGRID_OK,
               topogrid_workspace_init(&ws2, TOPOGRID_INT8, staged.ws.data(), staged.ws_bytes(), 80, 50));
  STATUS_EQUAL(TOPOGRID_NOT_READY, topogrid_vector_distance_map(&ws2));
  STATUS_EQUAL(TOPOGRID_NOT_READY, topogrid_edge_test(&ws2, &p));
  STATUS_EQUAL(TOPOGRID_NOT_READY, topogrid_build_graph(&ws2, &p, staged.pools.data(), 40000, nullptr, &g2));
  STATUS_EQUAL(TOPOGRID_OK, topogrid_wavefront(&grid, &p, &ws2));
  STATUS_EQUAL(TOPOGRID_OK, topogrid_vector_distance_map(&ws2));
  STATUS_EQUAL(TOPOGRID_OK, topogrid_edge_test(&ws2, &p));
  STATUS_EQUAL(TOPOGRID_OK, topogrid_build_graph(&ws2, &p, staged.pools.data(), 40000, nullptr, &g2));
  CHECK_EQUAL(g1.vertex_count, g2.vertex_count);
  CHECK_EQUAL(g1.edge_count, g2.edge_count);
  CHECK(g1.vertex_count > 0);
  MEMCMP_EQUAL(g1.edges, g2.edges, g1.edge_count * sizeof(topogrid_edge));
  MEMCMP_EQUAL(one.ws.data(), staged.ws.data(), static_cast<size_t>(TOPOGRID_WORKSPACE_BYTES_INT8(80, 50)));
}

TEST(capi, every_parameter_field_reaches_the_core) {
  const drawn_grid g = two_rooms();
  const topogrid_grid grid = c_grid(g);
  const topogrid_params base = c_params();
  const std::vector<uint8_t> plain = same_skeleton(grid, g.view(), base);
  // Each variant must change the skeleton, and change it as the C++ API does.
  topogrid_params p = base;
  p.robot_radius_half_px = 12;
  CHECK(same_skeleton(grid, g.view(), p) != plain);
  p = base;
  p.egvg_distance_half_px = 8;
  CHECK(same_skeleton(grid, g.view(), p) != plain);
  p = base;
  p.range_px = 20;
  CHECK(same_skeleton(grid, g.view(), p) != plain);
  p = base;
  p.origin_x = 60;  // the other room: another zone box, so other stale cells read as 0
  p.origin_y = 40;
  CHECK(same_skeleton(grid, g.view(), p) != plain);
  p = base;
  p.all_occupied = 1;
  CHECK(same_skeleton(grid, g.view(), p) != plain);
  p = base;
  p.unknown_policy = TOPOGRID_UNKNOWN_OCCUPIED;  // the unknown cell at (60, 5) becomes a seed
  const std::vector<uint8_t> occ = same_skeleton(grid, g.view(), p);
  CHECK(occ != plain);
  CHECK(occ[5 * 80 + 60] & TOPOGRID_FLAG_SEED);
  CHECK((plain[5 * 80 + 60] & TOPOGRID_FLAG_SEED) == 0);
  p = base;
  p.threshold = 120;  // nothing is occupied: no seeds, no skeleton
  c_skeleton none(grid, p);
  STATUS_EQUAL(TOPOGRID_OK, none.status);
  LONGS_EQUAL(0, none.ws.seeds);
  p = base;
  p.has_unknown = 0;  // -1 is then an ordinary free value
  CHECK(same_skeleton(grid, g.view(), p) == plain);
  p.unknown_policy = TOPOGRID_UNKNOWN_OCCUPIED;
  CHECK(same_skeleton(grid, g.view(), p) == plain);
}

TEST(capi, log_odds_cells_in_int16) {
  // A log-odds int16 grid: occupied above 0, no unknown value.
  const drawn_grid g = two_rooms();
  std::vector<int16_t> cells(g.cells.size());
  for (size_t i = 0; i < cells.size(); ++i) cells[i] = g.cells[i] == topogrid_test::kWall ? 900 : -700;
  topogrid_grid grid = c_grid(g);
  grid.cells = cells.data();
  grid.cell_type = TOPOGRID_CELLS_INT16;
  topogrid_params p = c_params();
  topogrid_log_odds_params(&p);
  LONGS_EQUAL(0, p.threshold);
  LONGS_EQUAL(0, p.has_unknown);
  LONGS_EQUAL(0, p.origin_x);  // reset: the caller sets them
  LONGS_EQUAL(TOPOGRID_KEEP_NEAREST, p.keep);
  p.origin_x = 8;
  p.origin_y = 8;
  p.range_px = 80;
  p.robot_radius_half_px = 4;
  topogrid::grid_view<int16_t> view;
  view.cells = cells.data();
  view.width = g.width;
  view.height = g.height;
  const std::vector<uint8_t> flags = same_skeleton(grid, view, p);
  // The unknown cell (-1 in the int8 map, -700 here) is free either way: same as the int8 run.
  topogrid_params q = c_params();
  q.unknown_policy = TOPOGRID_UNKNOWN_FREE;
  CHECK(flags == same_skeleton(c_grid(g), g.view(), q));
}

TEST(capi, default_params_are_the_occupancy_grid_ones) {
  topogrid_params p;
  memset(&p, 0x5A, sizeof p);
  topogrid_default_params(&p);
  LONGS_EQUAL(50, p.threshold);
  LONGS_EQUAL(1, p.has_unknown);
  LONGS_EQUAL(-1, p.unknown_value);
  LONGS_EQUAL(TOPOGRID_UNKNOWN_FREE, p.unknown_policy);
  LONGS_EQUAL(TOPOGRID_KEEP_NEAREST, p.keep);
  LONGS_EQUAL(0, p.merge_degree2);
  LONGS_EQUAL(0, p.all_occupied);
  LONGS_EQUAL(0, p.egvg_distance_half_px);
  LONGS_EQUAL(0, p.robot_radius_half_px);
  LONGS_EQUAL(0, p.range_px);
  // Steps 6-10: the C++ library's defaults (robot leaves, no merging), pinned, in both.
  const topogrid::graph_params cpp;
  topogrid_params lo;
  memset(&lo, 0x5A, sizeof lo);
  topogrid_log_odds_params(&lo);
  for (const topogrid_params* q : {&p, &lo}) {
    LONGS_EQUAL(TOPOGRID_KEEP_NEAREST, q->keep);
    LONGS_EQUAL(TOPOGRID_LEAVES_ROBOT, q->leaves);
    LONGS_EQUAL(0, q->merge_degree2);
    LONGS_EQUAL(12, q->loop_min_chain);
    LONGS_EQUAL(8, q->max_touched);
    LONGS_EQUAL(3, q->cluster_l1);
    LONGS_EQUAL(4, q->cluster_l1_off_axis);
    LONGS_EQUAL(static_cast<int>(cpp.keep), q->keep);
    LONGS_EQUAL(static_cast<int>(cpp.leaves), q->leaves);
    LONGS_EQUAL(cpp.merge_degree2 ? 1 : 0, q->merge_degree2);
    LONGS_EQUAL(cpp.loop_min_chain, q->loop_min_chain);
    LONGS_EQUAL(cpp.max_touched, q->max_touched);
    LONGS_EQUAL(cpp.cluster_l1, q->cluster_l1);
    LONGS_EQUAL(cpp.cluster_l1_off_axis, q->cluster_l1_off_axis);
  }
  topogrid_default_params(nullptr);  // no crash
  topogrid_log_odds_params(nullptr);
}

TEST(capi, median_filter_and_smoothing_equal_the_cpp_ones) {
  drawn_grid g = two_rooms();
  g.at(30, 30) = topogrid_test::kWall;  // a hot pixel in free space
  const topogrid_grid src = c_grid(g);
  std::vector<int8_t> c_out(g.cells.size(), 7), cpp_out(g.cells.size(), 7);
  STATUS_EQUAL(TOPOGRID_OK, topogrid_median_filter(&src, c_out.data(), 3));
  STATUS_EQUAL(status::ok, topogrid::median_filter(g.view(), cpp_out.data(), 3));
  CHECK(c_out == cpp_out);
  LONGS_EQUAL(topogrid_test::kFree, c_out[30 * 80 + 30]);  // removed
  LONGS_EQUAL(topogrid_test::kWall, c_out[10 * 80 + 0]);   // the wall stays
  STATUS_EQUAL(TOPOGRID_OK, topogrid_median_filter(&src, c_out.data(), 5));
  STATUS_EQUAL(status::ok, topogrid::median_filter(g.view(), cpp_out.data(), 5));
  CHECK(c_out == cpp_out);
  STATUS_EQUAL(TOPOGRID_BAD_ARGUMENT, topogrid_median_filter(&src, c_out.data(), 4));
  STATUS_EQUAL(TOPOGRID_BAD_ARGUMENT, topogrid_median_filter(&src, nullptr, 3));
  STATUS_EQUAL(TOPOGRID_BAD_ARGUMENT, topogrid_median_filter(nullptr, c_out.data(), 3));

  const topogrid_params p = c_params();
  STATUS_EQUAL(TOPOGRID_OK, topogrid_binomial_smooth(&src, c_out.data(), 3, &p));
  STATUS_EQUAL(status::ok, topogrid::binomial_smooth(g.view(), cpp_out.data(), 3, cpp_params(p).binarize));
  CHECK(c_out == cpp_out);
  CHECK(c_out != g.cells);
  LONGS_EQUAL(topogrid_test::kUnknown, c_out[5 * 80 + 60]);  // unknown cells are left alone
  STATUS_EQUAL(TOPOGRID_BAD_ARGUMENT, topogrid_binomial_smooth(&src, c_out.data(), 3, nullptr));
  std::vector<int8_t> old_name_out(c_out.size());  // the deprecated name is the same function
  STATUS_EQUAL(TOPOGRID_OK, topogrid_smooth(&src, old_name_out.data(), 3, &p));
  CHECK(old_name_out == c_out);

  // int16 cells
  std::vector<int16_t> wide(g.cells.begin(), g.cells.end()), c16(wide.size()), cpp16(wide.size());
  topogrid_grid src16 = src;
  src16.cells = wide.data();
  src16.cell_type = TOPOGRID_CELLS_INT16;
  topogrid::grid_view<int16_t> view16;
  view16.cells = wide.data();
  view16.width = g.width;
  view16.height = g.height;
  STATUS_EQUAL(TOPOGRID_OK, topogrid_median_filter(&src16, c16.data(), 3));
  STATUS_EQUAL(status::ok, topogrid::median_filter(view16, cpp16.data(), 3));
  CHECK(c16 == cpp16);
  LONGS_EQUAL(topogrid_test::kFree, c16[30 * 80 + 30]);
  STATUS_EQUAL(TOPOGRID_OK, topogrid_binomial_smooth(&src16, c16.data(), 5, &p));
  STATUS_EQUAL(status::ok, topogrid::binomial_smooth(view16, cpp16.data(), 5, cpp_params(p).binarize));
  CHECK(c16 == cpp16);
}

TEST(capi, keep_modes_and_merging_equal_the_cpp_ones) {
  const drawn_grid g = apart_rooms();
  topogrid_params p = c_params();
  p.origin_x = 10;
  p.origin_y = 10;
  p.range_px = 200;
  p.all_occupied = 1;           // both rooms are in the zone
  p.robot_radius_half_px = 12;  // D = 6 px: the corner spurs go, the ring round the pillar stays
  const topogrid::leaf_rule robot = topogrid::leaf_rule::robot;
  p.keep = TOPOGRID_KEEP_ALL;
  const both_graphs all = same_graph(g, p, cpp_graph_params(topogrid::keep_mode::all, false, robot));
  p.keep = TOPOGRID_KEEP_NEAREST;
  const both_graphs nearest = same_graph(g, p, cpp_graph_params(topogrid::keep_mode::nearest, false, robot));
  p.keep = TOPOGRID_KEEP_LARGEST;
  const both_graphs largest = same_graph(g, p, cpp_graph_params(topogrid::keep_mode::largest, false, robot));
  // Three different answers: the small room, the large one, both.
  CHECK(all.c.components >= 2);
  LONGS_EQUAL(1, nearest.c.components);
  LONGS_EQUAL(1, largest.c.components);
  CHECK(largest.c.cycles >= 1);  // the pillar's room
  LONGS_EQUAL(0, nearest.c.cycles);
  CHECK(all.c.vertex_count > largest.c.vertex_count);
  p.merge_degree2 = 1;
  const both_graphs merged = same_graph(g, p, cpp_graph_params(topogrid::keep_mode::largest, true, robot));
  for (const topogrid_vertex& v : largest.c_vertices) LONGS_EQUAL(2, v.degree);  // the ring, split by step 9
  CHECK(merged.c.vertex_count < largest.c.vertex_count);
}

TEST(capi, every_documented_refusal) {
  const drawn_grid g = two_rooms();
  const topogrid_grid grid = c_grid(g);
  c_storage st(TOPOGRID_WORKSPACE_BYTES_INT16(80, 50), 4096);
  topogrid_workspace ws;
  topogrid_graph graph;
  auto run = [&](const topogrid_params& q) {
    return topogrid_run(&grid, &q, TOPOGRID_INT16, st.ws.data(), st.ws_bytes(), nullptr, 0, &ws, nullptr);
  };
  topogrid_params p = c_params();
  STATUS_EQUAL(TOPOGRID_OK, run(p));
  p.origin_x = 80;
  STATUS_EQUAL(TOPOGRID_ORIGIN_OUTSIDE, run(p));
  p = c_params();
  p.origin_x = 0;  // a wall
  STATUS_EQUAL(TOPOGRID_ORIGIN_OCCUPIED, run(p));
  p = c_params();
  p.robot_radius_half_px = 1;
  STATUS_EQUAL(TOPOGRID_BAD_ROBOT_RADIUS, run(p));
  p = c_params();
  p.range_px = 0;
  STATUS_EQUAL(TOPOGRID_BAD_RANGE, run(p));
  p = c_params();
  STATUS_EQUAL(TOPOGRID_BUFFER_TOO_SMALL, topogrid_run(&grid, &p, TOPOGRID_INT16, st.ws.data(),
                                                       st.ws_bytes() - 6, nullptr, 0, &ws, nullptr));
  STATUS_EQUAL(TOPOGRID_BAD_ARGUMENT, topogrid_vector_distance_map(&ws));  // its init failed: no storage
  STATUS_EQUAL(TOPOGRID_BAD_SIZE,
               topogrid_workspace_init(&ws, TOPOGRID_INT16, st.ws.data(), st.ws_bytes(), 0, 50));
  STATUS_EQUAL(TOPOGRID_BAD_SIZE,
               topogrid_workspace_init(&ws, TOPOGRID_INT16, st.ws.data(), st.ws_bytes(), 32768, 1));
  drawn_grid big(300, 300);
  const topogrid_grid big_grid = c_grid(big);
  c_storage st8(TOPOGRID_WORKSPACE_BYTES_INT8(300, 300), 0);
  p = c_params();
  p.origin_x = 150;
  p.origin_y = 150;
  p.range_px = 64;  // a 131 px box: too wide for int8
  STATUS_EQUAL(TOPOGRID_ZONE_TOO_LARGE, topogrid_run(&big_grid, &p, TOPOGRID_INT8, st8.ws.data(),
                                                     st8.ws_bytes(), nullptr, 0, &ws, nullptr));
  p.range_px = 62;
  STATUS_EQUAL(TOPOGRID_OK, topogrid_run(&big_grid, &p, TOPOGRID_INT8, st8.ws.data(), st8.ws_bytes(), nullptr,
                                         0, &ws, nullptr));

  unsigned char* misaligned = reinterpret_cast<unsigned char*>(st.ws.data()) + 2;
  STATUS_EQUAL(TOPOGRID_BAD_ARGUMENT, topogrid_workspace_init(&ws, TOPOGRID_INT16, misaligned, 1000, 80, 50));
  STATUS_EQUAL(TOPOGRID_BAD_ARGUMENT, topogrid_workspace_init(&ws, TOPOGRID_INT16, nullptr, 1000, 80, 50));
  STATUS_EQUAL(TOPOGRID_BAD_ARGUMENT, topogrid_workspace_init(&ws, static_cast<topogrid_mode>(12),
                                                              st.ws.data(), st.ws_bytes(), 80, 50));
  p = c_params();
  STATUS_EQUAL(TOPOGRID_BAD_ARGUMENT, topogrid_run(nullptr, &p, TOPOGRID_INT16, st.ws.data(), st.ws_bytes(),
                                                   nullptr, 0, &ws, nullptr));
  STATUS_EQUAL(TOPOGRID_BAD_ARGUMENT, topogrid_run(&grid, &p, TOPOGRID_INT16, st.ws.data(), st.ws_bytes(),
                                                   st.pools.data(), st.pool_bytes(), &ws, nullptr));
  STATUS_EQUAL(TOPOGRID_OK, run(p));
  STATUS_EQUAL(TOPOGRID_BAD_ARGUMENT, topogrid_wavefront(nullptr, &p, &ws));
  STATUS_EQUAL(TOPOGRID_BAD_ARGUMENT, topogrid_edge_test(&ws, nullptr));
  STATUS_EQUAL(TOPOGRID_BUFFER_TOO_SMALL,
               topogrid_build_graph(&ws, &p, st.pools.data(), 16, nullptr, &graph));
  STATUS_EQUAL(TOPOGRID_BAD_ARGUMENT, topogrid_build_graph(&ws, &p, nullptr, 4096, nullptr, &graph));
  STATUS_EQUAL(TOPOGRID_BAD_ARGUMENT,
               topogrid_build_graph(&ws, &p, reinterpret_cast<unsigned char*>(st.pools.data()) + 4, 4000,
                                    nullptr, &graph));
  const topogrid_pool_sizes zero = {0, 8, 8, 8, 8};
  STATUS_EQUAL(TOPOGRID_BAD_ARGUMENT, topogrid_build_graph(&ws, &p, st.pools.data(), 4096, &zero, &graph));
  STATUS_EQUAL(TOPOGRID_BAD_ARGUMENT,
               topogrid_build_graph(nullptr, &p, st.pools.data(), 4096, nullptr, &graph));
}

TEST(capi, a_changed_width_or_box_is_refused_not_overrun) {
  const drawn_grid g = two_rooms();
  const topogrid_grid grid = c_grid(g);
  const topogrid_params p = c_params();
  c_storage st(TOPOGRID_WORKSPACE_BYTES_INT16(80, 50), 8192);
  topogrid_workspace ws;
  topogrid_graph graph;
  STATUS_EQUAL(TOPOGRID_OK,
               topogrid_workspace_init(&ws, TOPOGRID_INT16, st.ws.data(), st.ws_bytes(), 80, 50));
  ws.height = 500;  // what a caller reusing the struct for a larger map might do
  topogrid_grid taller = grid;
  taller.height = 500;
  STATUS_EQUAL(TOPOGRID_BAD_SIZE, topogrid_wavefront(&taller, &p, &ws));
  ws.height = 50;
  STATUS_EQUAL(TOPOGRID_OK, topogrid_wavefront(&grid, &p, &ws));
  ws.width = 40;  // smaller: still inside the storage, but the box no longer means anything
  STATUS_EQUAL(TOPOGRID_BAD_SIZE, topogrid_vector_distance_map(&ws));
  LONGS_EQUAL(0, topogrid_pixel_flags(&ws, 8, 8));
  ws.width = 80;
  STATUS_EQUAL(TOPOGRID_OK, topogrid_vector_distance_map(&ws));
  ws.box_x1 = 5000;
  STATUS_EQUAL(TOPOGRID_BAD_SIZE, topogrid_edge_test(&ws, &p));
  STATUS_EQUAL(TOPOGRID_BAD_SIZE, topogrid_build_graph(&ws, &p, st.pools.data(), 8192, nullptr, &graph));
  ws.box_x1 = 79;
  STATUS_EQUAL(TOPOGRID_OK, topogrid_edge_test(&ws, &p));
  ws.width = 81;
  STATUS_EQUAL(TOPOGRID_BAD_SIZE, topogrid_build_graph(&ws, &p, st.pools.data(), 8192, nullptr, &graph));
}

TEST(capi, full_pools_give_a_valid_truncated_graph) {
  const drawn_grid g = two_rooms();
  const topogrid_params p = c_params();
  c_skeleton c(c_grid(g), p);
  STATUS_EQUAL(TOPOGRID_OK, c.status);
  std::vector<uint64_t> pools(1024);
  topogrid_graph graph;
  const topogrid_pool_sizes tiny = {3, 2, 20, 64, 256};
  const topogrid_status s = topogrid_build_graph(&c.ws, &p, pools.data(), 8192, &tiny, &graph);
  STATUS_EQUAL(TOPOGRID_TRUNCATED, s);
  CHECK(s >= 0);  // a usable result
  LONGS_EQUAL(1, graph.truncated);
  CHECK(graph.vertex_count > 0);
  CHECK(graph.vertex_count <= 3 && graph.edge_count <= 2 && graph.pixel_count <= 20);
  for (uint32_t i = 0; i < graph.edge_count; ++i) {
    CHECK(graph.edges[i].a < graph.vertex_count && graph.edges[i].b < graph.vertex_count);
    CHECK(graph.edges[i].first_pixel + graph.edges[i].pixel_count <= graph.pixel_count);
  }
  // The same pools in C++ give the same truncated graph, count for count.
  topogrid_test::owned_workspace<int16_t> w(80, 50);
  topogrid_test::owned_pools cpp_pools(tiny.vertices, tiny.edges, tiny.pixels, tiny.vertex_pixels,
                                       tiny.queue);
  STATUS_EQUAL(status::ok, topogrid::extract_skeleton(g.view(), cpp_params(p), w.ws));
  topogrid::graph_result r;
  STATUS_EQUAL(status::truncated,
               topogrid::build_graph(
                   w.ws, cpp_graph_params(topogrid::keep_mode::nearest, false, topogrid::leaf_rule::robot),
                   cpp_pools.view(), r));
  same_counts(r, graph);
}

TEST(capi, a_c_compiler_lays_out_every_record_as_the_library_does) {
  std::vector<size_t> cpp;
#define TOPOGRID_LAYOUT_ENTRY(record, field) \
  cpp.push_back(offsetof(record, field));    \
  cpp.push_back(sizeof(record::field));
#define TOPOGRID_LAYOUT_SIZE(record) \
  cpp.push_back(sizeof(record));     \
  cpp.push_back(0);
  TOPOGRID_LAYOUT_FIELDS(TOPOGRID_LAYOUT_ENTRY, TOPOGRID_LAYOUT_SIZE)
#undef TOPOGRID_LAYOUT_ENTRY
#undef TOPOGRID_LAYOUT_SIZE
  LONGS_EQUAL(cpp.size(), topogrid_c_layout_count);
  for (size_t i = 0; i < cpp.size(); ++i) LONGS_EQUAL_TEXT(cpp[i], topogrid_c_layout[i], "layout entry");
  // The records C reads straight from the pools have fixed sizes on every target.
  LONGS_EQUAL(20, sizeof(topogrid_vertex));
  LONGS_EQUAL(24, sizeof(topogrid_edge));
  LONGS_EQUAL(4, sizeof(topogrid_pixel));
}

TEST(capi, leaf_constants_are_the_abi) {
  LONGS_EQUAL(0, TOPOGRID_LEAVES_ROBOT);
  LONGS_EQUAL(1, TOPOGRID_LEAVES_PAPER);
  LONGS_EQUAL(static_cast<int>(topogrid::leaf_rule::robot), TOPOGRID_LEAVES_ROBOT);
  LONGS_EQUAL(static_cast<int>(topogrid::leaf_rule::paper), TOPOGRID_LEAVES_PAPER);
  LONGS_EQUAL(8, TOPOGRID_GRAPH_MAX_TOUCHED);
  LONGS_EQUAL(8, TOPOGRID_GRAPH_MAX_CLUSTER_L1);
  LONGS_EQUAL(topogrid::graph_max_touched, TOPOGRID_GRAPH_MAX_TOUCHED);
  LONGS_EQUAL(topogrid::graph_max_cluster_l1, TOPOGRID_GRAPH_MAX_CLUSTER_L1);
}

TEST(capi, leaf_rules_and_the_robot_radius_equal_the_cpp_ones) {
  const drawn_grid g = two_rooms();
  const topogrid::keep_mode nearest = topogrid::keep_mode::nearest;
  topogrid_params p = c_params();  // D = 2 px
  const both_graphs robot = same_graph(g, p, cpp_graph_params(nearest, false, topogrid::leaf_rule::robot));
  CHECK(robot.c.pruned_leaves > 0);  // the rooms' corner spurs
  CHECK(robot.c.vertices_used > robot.c.vertex_count);
  p.leaves = TOPOGRID_LEAVES_PAPER;
  const both_graphs paper = same_graph(g, p, cpp_graph_params(nearest, false, topogrid::leaf_rule::paper));
  LONGS_EQUAL(0, paper.c.pruned_leaves);
  CHECK(paper.c.vertex_count > robot.c.vertex_count);
  LONGS_EQUAL(robot.c.cycles, paper.c.cycles);  // only dead ends go
  // The graph step takes D from the workspace, the one step 5 ran with: the parameters' D is
  // not read at graph time, so 0 or another D there changes nothing (as in C++, where
  // graph_params has no D).
  for (const uint32_t other_d : {0u, 40u}) {
    p = c_params();
    p.robot_radius_half_px = other_d;
    const both_graphs same =
        same_graph_after(g, c_params(), p, cpp_graph_params(nearest, false, topogrid::leaf_rule::robot));
    LONGS_EQUAL(robot.c.pruned_leaves, same.c.pruned_leaves);
    LONGS_EQUAL(robot.c.vertex_count, same.c.vertex_count);
    LONGS_EQUAL(robot.c.edge_count, same.c.edge_count);
  }
}

TEST(capi, graph_parameters_out_of_range_are_refused) {
  const drawn_grid g = two_rooms();
  const topogrid_params base = c_params();
  c_skeleton c(c_grid(g), base);
  STATUS_EQUAL(TOPOGRID_OK, c.status);
  std::vector<uint64_t> pools(
      static_cast<size_t>(TOPOGRID_WORDS(TOPOGRID_GRAPH_POOL_BYTES_FOR_GRID(80, 50))));
  const size_t bytes = pools.size() * 8;
  auto build = [&](const topogrid_params& q) {
    topogrid_graph graph;
    memset(&graph, 0x5A, sizeof graph);
    const topogrid_status s = topogrid_build_graph(&c.ws, &q, pools.data(), bytes, nullptr, &graph);
    if (s < 0) LONGS_EQUAL(0, graph.vertex_count);  // a refusal leaves an empty graph
    return s;
  };
  STATUS_EQUAL(TOPOGRID_OK, build(base));
  topogrid_params p = base;
  p.robot_radius_half_px = 0;  // not read by the graph step: D is the workspace's
  STATUS_EQUAL(TOPOGRID_OK, build(p));
  p.leaves = TOPOGRID_LEAVES_PAPER;
  STATUS_EQUAL(TOPOGRID_OK, build(p));
  // A D written into the workspace's internal state past the limit is refused, not used.
  const uint32_t step5_d = c.ws.robot_radius_half_px_;
  c.ws.robot_radius_half_px_ = 65536;
  STATUS_EQUAL(TOPOGRID_BAD_ROBOT_RADIUS, build(base));
  c.ws.robot_radius_half_px_ = step5_d;
  p = base;
  p.leaves = 2;
  STATUS_EQUAL(TOPOGRID_BAD_ARGUMENT, build(p));
  p = base;
  p.keep = 3;
  STATUS_EQUAL(TOPOGRID_BAD_ARGUMENT, build(p));
  // Each threshold reaches the core's range check: just inside is accepted, just outside not.
  const struct {
    uint32_t loop_min_chain, max_touched, cluster_l1, cluster_l1_off_axis;
    topogrid_status expected;
  } cases[] = {
      {6, 8, 3, 4, TOPOGRID_OK},
      {5, 8, 3, 4, TOPOGRID_BAD_ARGUMENT},
      {12, 2, 3, 4, TOPOGRID_OK},
      {12, 1, 3, 4, TOPOGRID_BAD_ARGUMENT},
      {12, 9, 3, 4, TOPOGRID_BAD_ARGUMENT},
      {12, 8, 8, 8, TOPOGRID_OK},
      {12, 8, 5, 4, TOPOGRID_BAD_ARGUMENT},
      {12, 8, 3, 9, TOPOGRID_BAD_ARGUMENT},
      {0, 0, 0, 0, TOPOGRID_BAD_ARGUMENT},  // a struct the caller zeroed instead of defaulting
  };
  for (const auto& k : cases) {
    p = base;
    p.loop_min_chain = k.loop_min_chain;
    p.max_touched = k.max_touched;
    p.cluster_l1 = k.cluster_l1;
    p.cluster_l1_off_axis = k.cluster_l1_off_axis;
    STATUS_EQUAL(k.expected, build(p));
  }
}

namespace {
// The same vertices in the same order: places, clearances, cluster sizes and degrees.
bool same_vertices(const both_graphs& a, const both_graphs& b) {
  if (a.c_vertices.size() != b.c_vertices.size()) return false;
  for (size_t i = 0; i < a.c_vertices.size(); ++i) {
    const topogrid_vertex &u = a.c_vertices[i], &v = b.c_vertices[i];
    if (u.x_q4 != v.x_q4 || u.y_q4 != v.y_q4 || u.clearance2 != v.clearance2 || u.pixel_count != v.pixel_count ||
        u.degree != v.degree)
      return false;
  }
  return true;
}
}  // namespace

TEST(capi, every_graph_threshold_reaches_the_core) {
  const drawn_grid g = two_rooms();
  const topogrid_params base = c_params();
  const topogrid::graph_params cpp_base =
      cpp_graph_params(topogrid::keep_mode::nearest, false, topogrid::leaf_rule::robot);
  const both_graphs plain = same_graph(g, base, cpp_base);
  // Each variant gives the C++ graph of the same value, and a different graph from the default.
  topogrid_params p = base;
  topogrid::graph_params gp = cpp_base;
  p.cluster_l1 = gp.cluster_l1 = 1;
  p.cluster_l1_off_axis = gp.cluster_l1_off_axis = 1;
  const both_graphs tight = same_graph(g, p, gp);
  CHECK(!same_vertices(tight, plain));
  CHECK(tight.c.dropped_fragments > 0);  // the pieces the tighter clusters leave
  p = base;
  gp = cpp_base;
  p.cluster_l1_off_axis = gp.cluster_l1_off_axis = 8;
  const both_graphs wide = same_graph(g, p, gp);
  CHECK(!same_vertices(wide, plain));
  CHECK(wide.c.pruned_self_loops > 0);
  // max_touched matters only for a segment touching three clusters, which none of the drawn
  // maps has; this random grid with pools too small for it does (both sides truncate alike).
  topogrid_test::lcg rng{263};
  drawn_grid noisy(80, 50);
  noisy.scatter(rng, 40);
  noisy.rect(6, 6, 10, 10, topogrid_test::kFree);
  p = base;
  p.robot_radius_half_px = 2;
  p.keep = TOPOGRID_KEEP_ALL;
  gp = cpp_graph_params(topogrid::keep_mode::all, false, topogrid::leaf_rule::robot);
  const uint64_t bytes = 4 * TOPOGRID_GRAPH_POOL_BYTES_FOR_GRID(80, 50);
  const both_graphs eight = same_graph(noisy, p, gp, bytes, TOPOGRID_TRUNCATED);
  p.max_touched = gp.max_touched = 2;
  const both_graphs two = same_graph(noisy, p, gp, bytes, TOPOGRID_TRUNCATED);
  LONGS_EQUAL(1, eight.c.pruned_multi);
  LONGS_EQUAL(1, two.c.pruned_multi);
  LONGS_EQUAL(eight.c.edge_count - 1, two.c.edge_count);  // the third cluster's edge is left out
  // The ring around the pillar is a loop of one cluster when D = 6 px: a minimum chain longer
  // than the ring drops it.
  p = base;
  p.robot_radius_half_px = 12;
  gp = cpp_graph_params(topogrid::keep_mode::nearest, false, topogrid::leaf_rule::robot);
  const both_graphs ring = same_graph(g, p, gp);
  LONGS_EQUAL(1, ring.c.loops_kept);
  p.loop_min_chain = gp.loop_min_chain = 200;
  const both_graphs no_ring = same_graph(g, p, gp);
  LONGS_EQUAL(0, no_ring.c.loops_kept);
  LONGS_EQUAL(0, no_ring.c.cycles);
}

TEST(capi, the_edge_list_past_the_pools_changes_nothing) {
  const drawn_grid g = two_rooms();
  const topogrid_params p = c_params();
  c_skeleton c(c_grid(g), p);
  STATUS_EQUAL(TOPOGRID_OK, c.status);
  const uint32_t n = c.ws.edge_pixels;
  CHECK(n > 0);
  const topogrid_pool_sizes sizes = topogrid_pool_sizes_for_grid(80, 50);
  const size_t pool_bytes =
      topogrid_graph_pool_bytes(sizes.vertices, sizes.edges, sizes.pixels, sizes.vertex_pixels, sizes.queue);
  LONGS_EQUAL(4u * n, TOPOGRID_EDGE_LIST_BYTES(n));
  // Three buffers: the pools alone, the pools and a list one entry short, the pools and the list.
  const size_t tails[3] = {0, static_cast<size_t>(TOPOGRID_EDGE_LIST_BYTES(n - 1)),
                           static_cast<size_t>(TOPOGRID_EDGE_LIST_BYTES(n))};
  std::vector<uint64_t> buf[3];
  topogrid_graph graph[3];
  for (int i = 0; i < 3; ++i) {
    buf[i].assign(static_cast<size_t>(TOPOGRID_WORDS(pool_bytes + tails[i])), 0xA5A5A5A5A5A5A5A5u);
    STATUS_EQUAL(TOPOGRID_OK,
                 topogrid_build_graph(&c.ws, &p, buf[i].data(), pool_bytes + tails[i], &sizes, &graph[i]));
  }
  for (int i = 1; i < 3; ++i) {
    LONGS_EQUAL(graph[0].vertex_count, graph[i].vertex_count);
    LONGS_EQUAL(graph[0].edge_count, graph[i].edge_count);
    LONGS_EQUAL(graph[0].pixel_count, graph[i].pixel_count);
    LONGS_EQUAL(graph[0].pruned_leaves, graph[i].pruned_leaves);
    LONGS_EQUAL(graph[0].queue_used, graph[i].queue_used);
    MEMCMP_EQUAL(graph[0].vertices, graph[i].vertices, graph[0].vertex_count * sizeof(topogrid_vertex));
    MEMCMP_EQUAL(graph[0].edges, graph[i].edges, graph[0].edge_count * sizeof(topogrid_edge));
    MEMCMP_EQUAL(graph[0].pixels, graph[i].pixels, graph[0].pixel_count * sizeof(topogrid_pixel));
  }
  // One entry short: the tail is not touched. Long enough: it lists every edge pixel in raster order.
  const unsigned char* short_tail = reinterpret_cast<const unsigned char*>(buf[1].data()) + pool_bytes;
  for (size_t b = 0; b < tails[1]; ++b) LONGS_EQUAL(0xA5, short_tail[b]);
  const topogrid_pixel* list = reinterpret_cast<const topogrid_pixel*>(
      reinterpret_cast<const unsigned char*>(buf[2].data()) + pool_bytes);
  uint32_t previous = 0;
  for (uint32_t i = 0; i < n; ++i) {
    CHECK(topogrid_pixel_flags(&c.ws, list[i].x, list[i].y) & TOPOGRID_FLAG_EDGE);
    const uint32_t key = static_cast<uint32_t>(list[i].y) * 80u + list[i].x;
    CHECK(i == 0 || key > previous);
    previous = key;
  }
}
