// Steps 6-10 at every variant level this build holds (simd_available) against the plain
// specification, bit for bit: the whole graph_result, the vertices, edges and pixel chains, and
// bits 4-7 of every cell's flags, with and without an edge list (which decides which scans run
// over a box and which along the list), on random skeletons and on the bundled maps. The level
// is chosen through skeleton_params::simd before step 3, as a caller does, so that the workspace
// carries it to build_graph; each run asserts the level its scans ran at.
#include <CppUTest/TestHarness.h>

#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <string>
#include <vector>

#include "drawn_grid.h"
#include "graph_fixture.h"
#include "levels.h"
#if TOPOGRID_VARIANT_TESTS_BUNDLED_MAPS
#include "pgm_fixture.h"
#endif
#include "topogrid/graph.h"
#include "topogrid/simd.h"
#include "topogrid/steps.h"

namespace {

using topogrid::simd_level;
using topogrid_test::drawn_grid;

// The graph tests' copy of a run's output, plus bits 4-7 of every cell.
struct graph_run : topogrid_test::built_graph {
  std::vector<uint8_t> graph_bits;
};

struct run_setup {
  int32_t ox = 0, oy = 0, range = 0;
  uint32_t robot_radius_half_px = 8;
  bool edge_list = true;
  topogrid::graph_params graph;
};

template <typename T>
graph_run run_at(const drawn_grid& map, const run_setup& s, simd_level level) {
  graph_run r;
  topogrid_test::owned_workspace<T> w(map.width, map.height);
  topogrid::skeleton_params p = topogrid_test::params_at(s.ox, s.oy, s.range, s.robot_radius_half_px);
  p.simd = level;
  r.skeleton_status = topogrid::extract_skeleton(map.view(), p, w.ws);
  if (!topogrid::succeeded(r.skeleton_status)) return r;
  const topogrid::graph_pool_sizes sizes = topogrid::graph_pool_sizes_for_skeleton(w.ws.edges());
  std::vector<uint64_t> storage((topogrid::graph_pool_bytes(sizes) + 7u) / 8u);
  topogrid::graph_pools pools;
  CHECK(topogrid::carve_graph_pools(storage.data(), storage.size() * 8u, sizes, pools) == topogrid::status::ok);
  std::vector<topogrid::graph_pixel> list(s.edge_list ? w.ws.edges() + 1u : 0u);
  pools.edge_list = list.empty() ? nullptr : list.data();
  pools.max_edge_list = static_cast<uint32_t>(list.size());
  r.status = topogrid::build_graph(w.ws, topogrid_test::held_graph_params(s.graph), pools, r.result);
  r.vertices.assign(pools.vertices, pools.vertices + r.result.vertex_count);
  r.edges.assign(pools.edges, pools.edges + r.result.edge_count);
  r.pixels.assign(pools.pixels, pools.pixels + r.result.pixel_count);
  for (int32_t y = 0; y < map.height; ++y)
    for (int32_t x = 0; x < map.width; ++x) r.graph_bits.push_back(static_cast<uint8_t>(w.ws.flags_at(x, y) & 0xF0u));
  return r;
}

template <typename E>
bool same_bytes(const std::vector<E>& a, const std::vector<E>& b) {
  return a.size() == b.size() && (a.empty() || memcmp(a.data(), b.data(), a.size() * sizeof(E)) == 0);
}

// Every field but scans_ran, which says the level and so differs by design.
std::string result_difference(const topogrid::graph_result& a, const topogrid::graph_result& b) {
#define TOPOGRID_SAME(f) \
  if (a.f != b.f) return #f;
  TOPOGRID_SAME(vertex_count) TOPOGRID_SAME(edge_count) TOPOGRID_SAME(pixel_count) TOPOGRID_SAME(components)
  TOPOGRID_SAME(cycles) TOPOGRID_SAME(skeleton_components) TOPOGRID_SAME(kept_pixels)
  TOPOGRID_SAME(vertex_pixels) TOPOGRID_SAME(segments) TOPOGRID_SAME(pruned_dangling)
  TOPOGRID_SAME(pruned_self_loops) TOPOGRID_SAME(loops_kept) TOPOGRID_SAME(pruned_multi)
  TOPOGRID_SAME(pruned_leaves) TOPOGRID_SAME(dropped_fragments) TOPOGRID_SAME(merged_vertices) TOPOGRID_SAME(joined_passages)
  TOPOGRID_SAME(vertices_used) TOPOGRID_SAME(edges_used) TOPOGRID_SAME(pixels_used)
  TOPOGRID_SAME(vertex_pixels_used) TOPOGRID_SAME(queue_used) TOPOGRID_SAME(truncated)
#undef TOPOGRID_SAME
  static_assert(sizeof(topogrid::graph_result) == 23 * sizeof(uint32_t),
                "graph_result gained a field: compare it here");
  return "";
}

// Runs every available level against plain on one map; returns the number of runs compared.
template <typename T>
int compare_levels(const drawn_grid& map, const run_setup& s, const char* what) {
  const graph_run plain = run_at<T>(map, s, simd_level::plain);
  CHECK_TEXT(topogrid::succeeded(plain.skeleton_status), what);
  CHECK_TEXT(plain.result.scans_ran == simd_level::plain, what);
  int runs = 0;
  for (simd_level level : topogrid_test::available_levels()) {
    const graph_run r = run_at<T>(map, s, level);
    char where[200];
    snprintf(where, sizeof where, "%s, level %s, %s, edge list %s", what, topogrid::simd_level_name(level),
             sizeof(T) == 2 ? "int16" : "int8", s.edge_list ? "on" : "off");
    CHECK_TEXT(r.skeleton_status == plain.skeleton_status && r.status == plain.status, where);
    CHECK_TEXT(r.result.scans_ran ==
                   topogrid_test::expected_variant(level, topogrid::detail::graph_scan_levels<T>()),
               where);
    STRCMP_EQUAL_TEXT("", result_difference(plain.result, r.result).c_str(), where);
    CHECK_TEXT(same_bytes(plain.vertices, r.vertices), where);
    CHECK_TEXT(same_bytes(plain.edges, r.edges), where);
    CHECK_TEXT(same_bytes(plain.pixels, r.pixels), where);
    CHECK_TEXT(plain.graph_bits == r.graph_bits, where);
    ++runs;
  }
  return runs;
}

// A random room: scattered pillars of random sizes inside a wall, the origin at a free pixel.
drawn_grid random_room(topogrid_test::lcg& rng, int32_t w, int32_t h, int32_t& ox, int32_t& oy) {
  drawn_grid g(w, h);
  g.box(0, 0, w - 1, h - 1);
  const uint32_t pillars = 4u + rng.next() % 24u;
  for (uint32_t i = 0; i < pillars; ++i) {
    const int32_t x = 2 + static_cast<int32_t>(rng.next() % static_cast<uint32_t>(w - 4));
    const int32_t y = 2 + static_cast<int32_t>(rng.next() % static_cast<uint32_t>(h - 4));
    const int32_t sx = static_cast<int32_t>(rng.next() % 6u), sy = static_cast<int32_t>(rng.next() % 6u);
    g.rect(x, y, x + sx, y + sy, topogrid_test::kWall);
  }
  ox = w / 2;
  oy = h / 2;
  g.rect(ox - 1, oy - 1, ox + 1, oy + 1, topogrid_test::kFree);
  return g;
}

}  // namespace

TEST_GROUP(graph_variants){};

TEST(graph_variants, random_skeletons_give_the_plain_graph_at_every_level) {
  topogrid_test::lcg rng{23u};
  int runs = 0;
  for (int trial = 0; trial < 24; ++trial) {
    // Widths not a multiple of 8, so that rows end in every remainder of the eight-cell blocks.
    const int32_t w =
        40 + static_cast<int32_t>(rng.next() % static_cast<uint32_t>(topogrid_test::side_at_most(160) - 40));
    const int32_t h =
        30 + static_cast<int32_t>(rng.next() % static_cast<uint32_t>(topogrid_test::side_at_most(120) - 30));
    run_setup s;
    const drawn_grid g = random_room(rng, w, h, s.ox, s.oy);
    s.range = w > h ? w : h;
    s.robot_radius_half_px = 2u + rng.next() % 6u;
    s.graph.keep = static_cast<topogrid::keep_mode>(trial % 3);
    s.graph.merge_degree2 = (trial & 4) != 0;
    s.graph.leaves = (trial & 8) != 0 ? topogrid::leaf_rule::paper : topogrid::leaf_rule::robot;
    char what[64];
    snprintf(what, sizeof what, "random room %d (%dx%d)", trial, w, h);
    for (bool list : {true, false}) {
      s.edge_list = list;
      runs += compare_levels<int16_t>(g, s, what);
      // int8 mode: a zone box of at most 128 px a side.
      run_setup small = s;
      small.range = 60;
      runs += compare_levels<int8_t>(g, small, what);
    }
  }
  CHECK(runs > 0);
}

#if TOPOGRID_VARIANT_TESTS_BUNDLED_MAPS
TEST(graph_variants, the_bundled_maps_give_the_plain_graph_at_every_level) {
  for (const char* name : topogrid_test::kBundledMaps) {
    drawn_grid map(1, 1);
    CHECK_TEXT(topogrid_test::load_bundled_map(name, map), name);
    run_setup s;
    CHECK_TEXT(topogrid_test::central_free_pixel(map, s.ox, s.oy), name);
    s.range = map.width < map.height ? map.width : map.height;
    s.graph.keep = topogrid::keep_mode::largest;
    for (bool list : {true, false}) {
      s.edge_list = list;
      compare_levels<int16_t>(map, s, name);
    }
  }
}
#endif
