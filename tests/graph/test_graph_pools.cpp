// Skeletons drawn straight into a workspace (wide edges, the clustering worst case), pool
// exhaustion, and argument checks.
#include <CppUTest/TestHarness.h>

#include <algorithm>
#include <chrono>

#include "graph_fixture.h"

using namespace topogrid_test;

namespace {

// A workspace as step 5 would leave it, with the given pixels on the skeleton. Every pixel is
// reached, 3 px from an obstacle.
struct drawn_skeleton {
  owned_workspace<int16_t> w;
  drawn_skeleton(int32_t width, int32_t height) : w(width, height) {
    w.assume_done(topogrid::zone_box{0, 0, width - 1, height - 1}, 5);
    for (auto& c : w.storage) c = topogrid::cell<int16_t>{3, 0, topogrid::flag::reached};
  }
  void edge_rect(int32_t x0, int32_t y0, int32_t x1, int32_t y1) {
    for (int32_t y = y0; y <= y1; ++y)
      for (int32_t x = x0; x <= x1; ++x) w.ws.at(x, y).flags |= topogrid::flag::edge;
  }
  built_graph build(owned_pools& pools, topogrid::graph_params p = topogrid::graph_params()) {
    built_graph out;
    out.status = topogrid::build_graph(w.ws, p, pools.view(), out.result);
    out.vertices.assign(pools.vertices.begin(), pools.vertices.begin() + out.result.vertex_count);
    out.edges.assign(pools.edges.begin(), pools.edges.begin() + out.result.edge_count);
    out.pixels.assign(pools.pixels.begin(), pools.pixels.begin() + out.result.pixel_count);
    out.picture = picture_of(w.ws);
    return out;
  }
};

void check_sound(const built_graph& g) {
  const std::string d = graph_defects(g);
  if (!d.empty()) FAIL((d + "\n" + g.picture).c_str());
}

}  // namespace

TEST_GROUP(graph_drawn){};

TEST(graph_drawn, a_wide_stretch_becomes_a_cluster_between_two_edges) {
  drawn_skeleton s(100, 40);
  s.edge_rect(10, 20, 90, 20);
  s.edge_rect(45, 19, 55, 21);  // three pixels wide: the 7-of-8 rule makes it a place
  owned_pools pools(64, 64, 4096, 4096, 4096);
  const built_graph g = s.build(pools);
  CHECK(g.status == topogrid::status::ok);
  check_sound(g);
  LONGS_EQUAL_TEXT(3, g.vertices.size(), g.picture.c_str());
  LONGS_EQUAL(2, g.edges.size());
  for (const auto& e : g.edges) CHECK(e.a != e.b);
}

TEST(graph_drawn, two_pixel_wide_edges_are_single_chains) {
  drawn_skeleton s(100, 40);
  s.edge_rect(10, 20, 90, 21);  // a 2-pixel-wide line: no vertex in the middle
  owned_pools pools(64, 64, 4096, 4096, 4096);
  const built_graph g = s.build(pools);
  check_sound(g);
  LONGS_EQUAL_TEXT(2, g.vertices.size(), g.picture.c_str());
  LONGS_EQUAL(1, g.edges.size());
  CHECK(g.edges[0].pixel_count < 82);  // one row's worth, not the band
}

namespace {
// A lollipop: a stick from the left border ending on the left side of a rectangular ring.
drawn_skeleton lollipop() {
  drawn_skeleton s(80, 60);
  s.edge_rect(0, 30, 30, 30);
  s.edge_rect(30, 10, 70, 10);
  s.edge_rect(30, 50, 70, 50);
  s.edge_rect(30, 10, 30, 50);
  s.edge_rect(70, 10, 70, 50);
  return s;
}
}  // namespace

TEST(graph_drawn, loop_with_a_single_junction_keeps_its_cycle) {
  // The ring leaves the junction cluster and comes back to it: one segment from a vertex to
  // itself. It is a real loop (a robot can drive around the block), so it stays a cycle, as
  // the triangle junction - v1 - v2 - junction (ring corners are not vertices).
  drawn_skeleton s = lollipop();
  owned_pools pools(64, 64, 4096, 4096, 4096);
  const built_graph g = s.build(pools);
  CHECK(g.status == topogrid::status::ok);
  check_sound(g);
  LONGS_EQUAL_TEXT(1, g.result.loops_kept, g.picture.c_str());
  LONGS_EQUAL(0, g.result.pruned_self_loops);
  LONGS_EQUAL(1, g.result.cycles);
  LONGS_EQUAL(4, g.vertices.size());  // the stick's end, the junction, two on the ring
  LONGS_EQUAL(4, g.edges.size());
  std::vector<uint32_t> deg;
  for (const auto& v : g.vertices) deg.push_back(v.degree);
  std::sort(deg.begin(), deg.end());
  CHECK((deg == std::vector<uint32_t>{1, 2, 2, 3}));
  // The ring's three edges cover the whole ring: about its perimeter of 2 * (40 + 40) px.
  uint64_t ring_q4 = 0;
  for (const auto& e : g.edges)
    if (g.vertices[e.a].degree != 1 && g.vertices[e.b].degree != 1) ring_q4 += e.length_q4;
  CHECK(ring_q4 >= 16u * 150u && ring_q4 <= 16u * 170u);
}

TEST(graph_drawn, a_kept_loop_that_does_not_fit_truncates_cleanly) {
  for (uint32_t v = 1; v <= 3; ++v) {  // 4 vertices needed
    drawn_skeleton s = lollipop();
    owned_pools pools(v, 64, 4096, 4096, 4096);
    const built_graph g = s.build(pools);
    CHECK(g.status == topogrid::status::truncated);
    check_sound(g);
    CHECK(g.vertices.size() <= v);
  }
  for (uint32_t e = 1; e <= 3; ++e) {  // 4 edges needed
    drawn_skeleton s = lollipop();
    owned_pools pools(64, e, 4096, 4096, 4096);
    const built_graph g = s.build(pools);
    CHECK(g.status == topogrid::status::truncated);
    check_sound(g);
  }
}

TEST(graph_drawn, merging_a_kept_loop_makes_no_self_loop) {
  drawn_skeleton s = lollipop();
  owned_pools pools(64, 64, 4096, 4096, 4096);
  topogrid::graph_params p;
  p.merge_degree2 = true;
  const built_graph g = s.build(pools, p);
  check_sound(g);  // fails on an edge from a vertex to itself
  LONGS_EQUAL_TEXT(1, g.result.cycles, g.picture.c_str());
  LONGS_EQUAL(1, g.result.merged_vertices);  // the second ring vertex must stay
}

TEST(graph_drawn, a_short_spur_back_to_its_own_vertex_is_pruned) {
  // A stick whose end cluster has a small bump leaving it and coming back: 8 px of chain,
  // shorter than a ring any robot could drive around.
  drawn_skeleton s(60, 40);
  s.edge_rect(0, 20, 40, 20);
  s.edge_rect(30, 21, 30, 23);
  s.edge_rect(30, 23, 34, 23);
  s.edge_rect(34, 21, 34, 23);
  owned_pools pools(64, 64, 4096, 4096, 4096);
  const built_graph g = s.build(pools);
  check_sound(g);
  LONGS_EQUAL_TEXT(0, g.result.cycles, g.picture.c_str());
  LONGS_EQUAL(0, g.result.loops_kept);
  LONGS_EQUAL_TEXT(1, g.result.pruned_self_loops, g.picture.c_str());
}

TEST(graph_drawn, clustering_worst_case_is_one_cluster_holding_every_vertex_pixel) {
  // The paper's worst case: r/2 vertical edges one pixel apart, joined at the bottom. Every pixel
  // but a few at the tops is a vertex pixel (r^2/2 - 9 of them), all in one cluster, and the
  // vertex-pixel pool holds exactly them and the centre. (Its time is measured by the benchmarks,
  // not here: bench/host.)
  for (int32_t r = 128; r <= 512; r *= 2) {
    drawn_skeleton s(r, r);
    for (int32_t x = 0; x < r; x += 2) s.edge_rect(x, 0, x, r - 2);
    s.edge_rect(0, r - 1, r - 1, r - 1);
    owned_pools pools(1024, 1024, 1u << 16, static_cast<uint32_t>(r * r), 1u << 16);
    const built_graph g = s.build(pools);
    CHECK(g.status == topogrid::status::ok);
    check_sound(g);
    LONGS_EQUAL(1, g.vertices.size());
    LONGS_EQUAL(0, g.edges.size());
    LONGS_EQUAL(static_cast<uint32_t>(r * r / 2 - 9), g.result.vertex_pixels);
    LONGS_EQUAL(g.result.vertex_pixels, g.vertices[0].pixel_count);
    LONGS_EQUAL(g.result.vertex_pixels + 1u, g.result.vertex_pixels_used);
  }
}

TEST_GROUP(graph_pools){};

TEST(graph_pools, tiny_pools_truncate_and_leave_a_valid_graph) {
  drawn_grid g(200, 70, kFree);
  g.box(0, 0, 199, 69);
  for (int32_t i = 0; i < 4; ++i) g.rect(30 + 40 * i, 30, 37 + 40 * i, 37, kWall);
  const built_graph big = run_pipeline(g, 10, 10);
  const topogrid::graph_result& r = big.result;
  const uint32_t needed[] = {r.vertex_count, r.edge_count, r.pixel_count, r.vertex_pixels_used, r.queue_used};
  const uint32_t sizes[] = {1, 2, 3, 5, 8, 20, 50, 200};
  for (int pool = 0; pool < 5; ++pool) {
    for (uint32_t n : sizes) {
      if (n >= needed[pool]) continue;
      pipeline_options o;
      uint32_t* caps[] = {&o.max_vertices, &o.max_edges, &o.max_pixels, &o.max_vertex_pixels, &o.max_queue};
      *caps[pool] = n;
      for (int m = 0; m < 2; ++m) {
        o.graph.merge_degree2 = m == 1;
        const built_graph b = run_pipeline(g, 10, 10, o);
        CHECK_TEXT(b.status == topogrid::status::truncated, "a tiny pool must truncate");
        CHECK(b.result.truncated);
        check_sound(b);
        CHECK(b.vertices.size() <= o.max_vertices && b.edges.size() <= o.max_edges &&
              b.pixels.size() <= o.max_pixels);
      }
    }
  }
}

TEST(graph_pools, pools_as_large_as_reported_are_enough) {
  drawn_grid g(200, 70, kFree);
  g.box(0, 0, 199, 69);
  for (int32_t i = 0; i < 4; ++i) g.rect(30 + 40 * i, 30, 37 + 40 * i, 37, kWall);
  // Paper leaves, and robot leaves with merging and every component kept (dead ends, merging and
  // the fragments' flood use the pools beyond what the final graph holds).
  pipeline_options robot;
  robot.graph.leaves = topogrid::leaf_rule::robot;
  robot.graph.merge_degree2 = true;
  robot.graph.keep = topogrid::keep_mode::all;
  for (const pipeline_options& mode : {pipeline_options(), robot}) {
    const built_graph big = run_pipeline(g, 10, 10, mode);
    CHECK(big.status == topogrid::status::ok);
    pipeline_options o = mode;
    o.max_vertices = big.result.vertices_used;
    o.max_edges = big.result.edges_used;
    o.max_pixels = big.result.pixels_used;
    o.max_vertex_pixels = big.result.vertex_pixels_used;
    o.max_queue = big.result.queue_used;
    const built_graph exact = run_pipeline(g, 10, 10, o);
    CHECK(exact.status == topogrid::status::ok);
    LONGS_EQUAL(big.result.cycles, exact.result.cycles);
    LONGS_EQUAL(big.vertices.size(), exact.vertices.size());
    LONGS_EQUAL(big.edges.size(), exact.edges.size());
    LONGS_EQUAL(4, exact.result.cycles);
  }
}

TEST(graph_pools, static_pools_report_their_bytes) {
  static topogrid::static_graph_pools<16, 32, 256, 64, 128> pools;
  const size_t expected = 16 * (sizeof(topogrid::graph_vertex) + sizeof(topogrid::graph_cluster_work)) +
                          32 * sizeof(topogrid::graph_edge) + 256 * sizeof(topogrid::graph_pixel) +
                          64 * sizeof(topogrid::graph_vertex_pixel) +
                          128 * sizeof(topogrid::graph_queue_item);
  LONGS_EQUAL(expected, (topogrid::static_graph_pools<16, 32, 256, 64, 128>::bytes));
  const topogrid::graph_pools& v = pools;
  LONGS_EQUAL(16, v.max_vertices);
  LONGS_EQUAL(128, v.max_queue);
}

TEST(graph_pools, refuses_missing_pools_and_a_workspace_before_step_5) {
  owned_workspace<int16_t> w(10, 10);
  owned_pools pools(4, 4, 4, 4, 4);
  topogrid::graph_result r;
  CHECK(topogrid::build_graph(w.ws, topogrid::graph_params(), pools.view(), r) ==
        topogrid::status::not_ready);
  topogrid::graph_pools empty;
  CHECK(topogrid::build_graph(w.ws, topogrid::graph_params(), empty, r) == topogrid::status::bad_argument);
}
