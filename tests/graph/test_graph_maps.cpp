// The graph on real maps: counts, pool use and time share (printed), and the paper's robustness
// test (every pixel offset by a random amount up to 2D px).
#include <CppUTest/TestHarness.h>

#include <chrono>
#include <cstring>
#include <cstdlib>
#include <random>
#include <vector>
#include <algorithm>

#include "graph_fixture.h"
#include "drawn_shapes.h"
#include "pgm_fixture.h"

using namespace topogrid_test;

namespace {

constexpr uint32_t kRobotHalfPx = 8;  // D = 4 px (0.2 m at 0.05 m/px)

struct timed_graph {
  built_graph g;
  double skeleton_ms = 0, graph_ms = 0;
};

struct run_options {
  uint32_t robot_radius_half_px = kRobotHalfPx;
  bool all_occupied = false;  // step 3'
  topogrid::graph_params graph;
};

timed_graph run_timed(const drawn_grid& map, int32_t ox, int32_t oy, const run_options& o = run_options()) {
  timed_graph t;
  owned_workspace<int16_t> w(map.width, map.height);
  const int32_t range = map.width < map.height ? map.width : map.height;
  topogrid::skeleton_params p = params_at(ox, oy, range, o.robot_radius_half_px);
  p.all_occupied = o.all_occupied;
  owned_pools pools(1u << 14, 1u << 15, 1u << 20, 1u << 18, 1u << 18);
  const auto t0 = std::chrono::steady_clock::now();
  t.g.skeleton_status = topogrid::extract_skeleton(map.view(), p, w.ws);
  const auto t1 = std::chrono::steady_clock::now();
  t.g.status = topogrid::build_graph(w.ws, o.graph, pools.view(), t.g.result);
  const auto t2 = std::chrono::steady_clock::now();
  t.skeleton_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  t.graph_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  t.g.vertices.assign(pools.vertices.begin(), pools.vertices.begin() + t.g.result.vertex_count);
  t.g.edges.assign(pools.edges.begin(), pools.edges.begin() + t.g.result.edge_count);
  t.g.pixels.assign(pools.pixels.begin(), pools.pixels.begin() + t.g.result.pixel_count);
  return t;
}

}  // namespace

TEST_GROUP(graph_maps){};

TEST(graph_maps, counts_pool_use_and_time_share_on_the_bundled_maps) {
  printf("\n  %-16s %9s %5s %5s %5s %6s | pools: %6s %6s %6s | skel ms graph ms share", "map", "size", "V",
         "E", "cyc", "comp", "pixels", "vpix", "queue");
  for (const char* name : kBundledMaps) {
    drawn_grid map(1, 1);
    CHECK_TEXT(load_bundled_map(name, map), name);
    int32_t ox = 0, oy = 0;
    CHECK(central_free_pixel(map, ox, oy));
    const timed_graph t = run_timed(map, ox, oy);
    CHECK(t.g.skeleton_status == topogrid::status::ok);
    CHECK(t.g.status == topogrid::status::ok);
    const std::string d = graph_defects(t.g);
    CHECK_TEXT(d.empty(), (std::string(name) + ": " + d).c_str());
    const topogrid::graph_result& r = t.g.result;
    printf("\n  %-16s %4dx%-4d %5u %5u %5u %6u | %14u %6u %6u | %7.1f %8.1f %4.0f%%", name,
           static_cast<int>(map.width), static_cast<int>(map.height), r.vertex_count, r.edge_count, r.cycles,
           r.components, r.pixel_count, r.vertex_pixels_used, r.queue_used, t.skeleton_ms, t.graph_ms,
           100.0 * t.graph_ms / (t.skeleton_ms + t.graph_ms));
  }
}

// Offsets of 1, D/2, D and 2D px (D = 4 px), seeds 1-3, all printed. Measured: up to D/2 the
// cycle count moved by at most 3 and the vertex count by at most 24 %; at D cycles drop by up
// to 5 of 11; at 2D the one-pixel walls of these maps fall apart (some origins end enclosed,
// V = 1), so only offsets up to D/2 are held to a bound (|dV| <= V/4 + 2, |dcycles| <= 3).
TEST(graph_maps, random_offsets_keep_vertex_and_cycle_counts_close) {
  const char* const maps[] = {"aws_small_house", "tb3_world", "nav2_depot"};
  for (const char* name : maps) {
    drawn_grid map(1, 1);
    CHECK(load_bundled_map(name, map));
    int32_t ox = 0, oy = 0;
    CHECK(central_free_pixel(map, ox, oy));
    const timed_graph clean = run_timed(map, ox, oy);
    for (int32_t offset : {1, 2, 4, 8})
      for (uint32_t seed = 1; seed <= 3; ++seed) {
        drawn_grid noisy = jittered(map, offset, seed);
        noisy.at(ox, oy) = kFree;
        const timed_graph n = run_timed(noisy, ox, oy);
        CHECK(n.g.status == topogrid::status::ok);
        CHECK(graph_defects(n.g).empty());
        const long dv =
            static_cast<long>(n.g.result.vertex_count) - static_cast<long>(clean.g.result.vertex_count);
        const long dc = static_cast<long>(n.g.result.cycles) - static_cast<long>(clean.g.result.cycles);
        printf("\n  %-16s offset %d seed %u: V %u -> %u (%+ld), cycles %u -> %u (%+ld)", name,
               static_cast<int>(offset), seed, clean.g.result.vertex_count, n.g.result.vertex_count, dv,
               clean.g.result.cycles, n.g.result.cycles, dc);
        if (offset <= static_cast<int32_t>(kRobotHalfPx / 4)) {
          CHECK_TEXT(std::labs(dv) <= static_cast<long>(clean.g.result.vertex_count / 4 + 2), name);
          CHECK_TEXT(std::labs(dc) <= 3, name);
        }
      }
  }
}

namespace {

// A closed hall with walls `wall` px thick, a dividing wall with two wide doors, and pillars
// far from everything: thick walls survive the paper's 2D offsets (the bundled maps' 1-px
// walls become clouds of seeds instead).
drawn_grid thick_walled_hall(int32_t wall) {
  drawn_grid g(400, 220, kFree);
  g.rect(0, 0, 399, wall - 1, kWall);
  g.rect(0, 220 - wall, 399, 219, kWall);
  g.rect(0, 0, wall - 1, 219, kWall);
  g.rect(400 - wall, 0, 399, 219, kWall);
  g.rect(260, 0, 260 + wall - 1, 219, kWall);  // the dividing wall ...
  g.rect(260, 40, 260 + wall - 1, 79, kFree);  // ... with two 40 px doors
  g.rect(260, 140, 260 + wall - 1, 179, kFree);
  for (int32_t i = 0; i < 3; ++i) g.rect(50 + 70 * i, 100, 50 + 70 * i + 19, 119, kWall);  // 50 px apart
  g.rect(320, 100, 339, 119, kWall);
  return g;
}

long percent_change(uint32_t clean, uint32_t noisy) {
  const long d = std::labs(static_cast<long>(noisy) - static_cast<long>(clean));
  return clean == 0 ? (d == 0 ? 0 : 1000)
                    : (100 * d + static_cast<long>(clean) / 2) / static_cast<long>(clean);
}

}  // namespace

// The paper's robustness experiment (Figure 6 (d)): step 3' (every occupied pixel a seed),
// D = 5 px, each pixel replaced by the pixel at a random offset of up to 2D = 10 px in x and y
// (clamped to the grid), no step 1, the whole image kept (keep all). Measured, seeds 1-5:
// - thick-walled halls (8 and 14 px walls): cycles unchanged in all 10 runs in both leaf modes.
//   Vertices changed: paper mode up to 40 % (asserted: 60 %, cycles within 1; with the M' test
//   removed from step 5 the vertex count grows by 340-490 % and this fails); robot mode with
//   merging 0 % in all 10 runs (asserted: 20 %, cycles exactly): the corner spurs and the lone
//   vertices the noise makes and unmakes are what changed.
// - the bundled maps have 1-px walls, which the offsets turn into 21-px-wide clouds of single
//   seeds; corridors narrower than about 2D + 20 px fill with them and close. Cycles fall by
//   9-25 % (nav2_depot) up to 80-100 % (aws_small_house, tb3_world), vertices grow by 56-275 %
//   (spurs around the seed clouds). Printed, held only to a sound graph and V <= 5 x clean.
TEST(graph_maps, paper_robustness_offsets_of_2d_with_step_3_prime) {
  struct case_t {
    const char* name;
    drawn_grid map;
  };
  std::vector<case_t> cases;
  for (const char* name : {"aws_small_house", "tb3_world", "nav2_depot"}) {
    drawn_grid map(1, 1);
    CHECK(load_bundled_map(name, map));
    cases.push_back({name, map});
  }
  const size_t real_maps = cases.size();
  cases.push_back({"hall, 8 px walls", thick_walled_hall(8)});
  cases.push_back({"hall, 14 px walls", thick_walled_hall(14)});
  run_options paper;
  paper.robot_radius_half_px = 10;  // D = 5 px
  paper.all_occupied = true;
  paper.graph.keep = topogrid::keep_mode::all;
  paper.graph.leaves = topogrid::leaf_rule::paper;
  run_options robot = paper;
  robot.graph.leaves = topogrid::leaf_rule::robot;
  robot.graph.merge_degree2 = true;
  long worst_v[2] = {0, 0}, worst_c[2] = {0, 0};
  for (size_t i = 0; i < cases.size(); ++i) {
    const case_t& c = cases[i];
    const bool thick = i >= real_maps;
    int32_t ox = 0, oy = 0;
    CHECK(central_free_pixel(c.map, ox, oy));
    for (int mode = 0; mode < 2; ++mode) {
      const run_options& o = mode == 0 ? paper : robot;
      const timed_graph clean = run_timed(c.map, ox, oy, o);
      CHECK(clean.g.status == topogrid::status::ok);
      for (uint32_t seed = 1; seed <= 5; ++seed) {
        const timed_graph n = run_timed(jittered(c.map, 10, seed), ox, oy, o);
        CHECK(n.g.status == topogrid::status::ok);
        CHECK(graph_defects(n.g).empty());
        const long pv = percent_change(clean.g.result.vertex_count, n.g.result.vertex_count);
        const long pc = percent_change(clean.g.result.cycles, n.g.result.cycles);
        const long dc =
            std::labs(static_cast<long>(n.g.result.cycles) - static_cast<long>(clean.g.result.cycles));
        if (thick) {
          worst_v[mode] = std::max(worst_v[mode], pv);
          worst_c[mode] = std::max(worst_c[mode], pc);
          CHECK_TEXT(pv <= (mode == 0 ? 60 : 20), c.name);
          CHECK_TEXT(dc <= (mode == 0 ? 1 : 0), c.name);
        } else {
          CHECK_TEXT(n.g.result.vertex_count <= 5 * clean.g.result.vertex_count, c.name);
        }
        printf("\n  %-18s %s seed %u: V %4u -> %4u (%3ld%%), cycles %3u -> %3u (%3ld%%)", c.name,
               mode == 0 ? "paper" : "robot", seed, clean.g.result.vertex_count, n.g.result.vertex_count, pv,
               clean.g.result.cycles, n.g.result.cycles, pc);
      }
    }
  }
  printf("\n  thick walls, worst: paper vertices %ld%%, cycles %ld%%; robot vertices %ld%%, cycles %ld%%",
         worst_v[0], worst_c[0], worst_v[1], worst_c[1]);
}

// Step 6's list of edge pixels (graph_pools::edge_list) only saves the scans of steps 7-9: with
// it, with one too small (the steps fall back to scanning) and without it, the graph, the pools'
// use and every flag are the same, in both leaf modes, on three bundled maps.
TEST(graph_maps, the_edge_list_changes_nothing) {
  for (const char* name : {"aws_small_house", "nav2_depot", "willow_garage"}) {
    drawn_grid map(1, 1);
    CHECK(load_bundled_map(name, map));
    int32_t ox = 0, oy = 0;
    CHECK(central_free_pixel(map, ox, oy));
    for (int mode = 0; mode < 2; ++mode) {
      pipeline_options o;
      o.robot_radius_half_px = kRobotHalfPx;
      o.graph.keep = topogrid::keep_mode::all;
      if (mode == 1) {
        o.graph.leaves = topogrid::leaf_rule::robot;
        o.graph.merge_degree2 = true;
      } else {
        o.graph.leaves = topogrid::leaf_rule::paper;
      }
      const built_graph scanned = run_pipeline(map, ox, oy, o);
      o.max_edge_list = 1u << 20;
      const built_graph listed = run_pipeline(map, ox, oy, o);
      o.max_edge_list = 16;
      const built_graph too_small = run_pipeline(map, ox, oy, o);
      for (const built_graph* g : {&listed, &too_small}) {
        CHECK(g->status == scanned.status);
        LONGS_EQUAL(scanned.vertices.size(), g->vertices.size());
        LONGS_EQUAL(scanned.edges.size(), g->edges.size());
        LONGS_EQUAL(scanned.pixels.size(), g->pixels.size());
        LONGS_EQUAL(scanned.result.vertex_pixels_used, g->result.vertex_pixels_used);
        LONGS_EQUAL(scanned.result.queue_used, g->result.queue_used);
        CHECK(memcmp(scanned.vertices.data(), g->vertices.data(),
                     scanned.vertices.size() * sizeof(topogrid::graph_vertex)) == 0);
        CHECK(memcmp(scanned.edges.data(), g->edges.data(),
                     scanned.edges.size() * sizeof(topogrid::graph_edge)) == 0);
        CHECK(memcmp(scanned.pixels.data(), g->pixels.data(),
                     scanned.pixels.size() * sizeof(topogrid::graph_pixel)) == 0);
        CHECK_TEXT(scanned.picture == g->picture, name);  // the flags left in the workspace
      }
    }
  }
}
