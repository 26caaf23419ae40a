// The robot leaf rule (graph_params::leaves, docs/graph.md "Dead ends") on geometry drawn in
// units of the robot radius D = 4 px: which dead ends stay, and that cycles never change. Each
// case also runs in paper mode where that shows the case can fail (the paper keeps the spurs).
#include <CppUTest/TestHarness.h>

#include "graph_checks.h"

using namespace topogrid_test;

namespace {

constexpr int32_t D = 4;             // the robot radius in px
constexpr uint32_t kHalfPx = 2 * D;  // D in half pixels
constexpr int32_t kBorder = 3;       // a tip this close to the grid border is an open end

pipeline_options robot(bool merge = true) {
  pipeline_options o;
  o.robot_radius_half_px = kHalfPx;
  o.graph.leaves = topogrid::leaf_rule::robot;
  o.graph.merge_degree2 = merge;
  return o;
}

pipeline_options paper() {
  pipeline_options o = robot(false);
  o.graph.leaves = topogrid::leaf_rule::paper;
  return o;
}

// Degree-1 vertices away from the grid border (open ends at the border are not dead ends).
uint32_t inner_leaves(const built_graph& g, const drawn_grid& map) {
  return leaves_in(g, kBorder, kBorder, map.width - 1 - kBorder, map.height - 1 - kBorder);
}

}  // namespace

TEST_GROUP(graph_leaves){};

// A room w wide and 1.5 w long, with a door 3D wide in its right wall to a corridor that runs
// out of the grid. The paper's graph has a spur into each corner from 8D on; the robot's has at
// most one dead end in the room (its axis).
TEST(graph_leaves, rooms_3d_to_15d_with_one_door_have_at_most_one_dead_end) {
  for (int32_t wd : {3, 5, 8, 12, 15}) {
    const int32_t w = wd * D, l = w * 3 / 2, cy = 10 + w / 2;
    drawn_grid g(10 + l + 2 + 10 * D, w + 22, kWall);
    g.rect(10, 10, 10 + l, 10 + w, kFree);
    g.rect(10 + l, cy - 3 * D / 2, g.width - 1, cy + 3 * D / 2, kFree);
    const built_graph r = run_pipeline(g, 10 + l / 2, cy, robot());
    check_sound(r);
    const std::string text = std::to_string(wd) + "D room\n" + describe(r);
    CHECK_TEXT(leaves_in(r, 10, 10, 10 + l, 10 + w) <= 1, text.c_str());
    LONGS_EQUAL_TEXT(1, r.result.components, text.c_str());
    if (wd >= 8) CHECK(leaves_in(run_pipeline(g, 10 + l / 2, cy, paper()), 10, 10, 10 + l, 10 + w) == 4);
  }
}

// A hall closed at both ends: exactly one dead end at each end (the paper has two corner spurs).
TEST(graph_leaves, halls_4d_to_12d_have_exactly_one_dead_end_at_each_end) {
  for (int32_t wd : {4, 6, 8, 10, 12}) {
    const int32_t w = wd * D, l = 5 * w;
    drawn_grid g(l + 20, w + 20, kWall);
    g.rect(10, 10, 10 + l, 10 + w, kFree);
    const built_graph r = run_pipeline(g, 10 + l / 2, 10 + w / 2, robot());
    check_sound(r);
    const std::string text = std::to_string(wd) + "D hall\n" + describe(r);
    LONGS_EQUAL_TEXT(2, inner_leaves(r, g), text.c_str());
    LONGS_EQUAL_TEXT(1, leaves_in(r, 0, 0, 10 + w, g.height), text.c_str());
    LONGS_EQUAL_TEXT(1, leaves_in(r, l - w, 0, g.width, g.height), text.c_str());
    LONGS_EQUAL_TEXT(2, r.vertices.size(), text.c_str());  // merged: one edge along the hall
    if (wd >= 6) CHECK(inner_leaves(run_pipeline(g, 10 + l / 2, 10 + w / 2, paper()), g) == 4);
  }
}

// Corridors 3D..12D wide bending by 90 degrees, or meeting in a T, out to the grid border: the
// outer corner's spur goes, so no dead end is left inside the grid.
TEST(graph_leaves, l_bends_and_t_junctions_3d_to_12d_have_no_dead_end) {
  bool paper_had_one = false;
  for (int32_t wd : {3, 4, 6, 8, 12}) {
    const int32_t w = wd * D, n = 60 + w;
    drawn_grid L(n, n, kWall), T(2 * n, n, kWall);
    L.rect(0, 20, 30 + w, 20 + w, kFree);
    L.rect(30, 20, 30 + w, n - 1, kFree);
    T.rect(0, 20, 2 * n - 1, 20 + w, kFree);
    T.rect(n - w / 2, 20, n + w / 2, n - 1, kFree);
    const built_graph rl = run_pipeline(L, 30 + w / 2, 20 + w / 2, robot());
    const built_graph rt = run_pipeline(T, n, 20 + w / 2, robot());
    check_sound(rl);
    check_sound(rt);
    LONGS_EQUAL_TEXT(0, inner_leaves(rl, L), describe(rl).c_str());
    LONGS_EQUAL_TEXT(0, inner_leaves(rt, T), describe(rt).c_str());
    LONGS_EQUAL_TEXT(0, count_if_degree(rl, 2), describe(rl).c_str());  // merged away
    paper_had_one = paper_had_one || inner_leaves(run_pipeline(L, 30 + w / 2, 20 + w / 2, paper()), L) > 0;
  }
  CHECK(paper_had_one);
}

// A dead-end corridor 3D wide off a corridor 4D or 8D wide, through the grid: 1.5D deep beyond
// the main corridor's wall it goes, 3D deep it stays.
TEST(graph_leaves, dead_end_corridors_go_at_1_5d_deep_and_stay_at_3d) {
  for (int32_t main : {4, 8}) {
    for (int32_t depth_half_d : {3, 6}) {
      const int32_t w = main * D, nw = 3 * D, depth = depth_half_d * D / 2;
      drawn_grid g(200, w + depth + 40, kWall);
      g.rect(0, 20, 199, 20 + w, kFree);
      g.rect(100 - nw / 2, 20 + w, 100 + nw / 2, 20 + w + depth, kFree);
      const built_graph r = run_pipeline(g, 100, 20 + w / 2, robot());
      check_sound(r);
      const uint32_t want = depth_half_d == 6 ? 1u : 0u;
      LONGS_EQUAL_TEXT(want, inner_leaves(r, g), describe(r).c_str());
      LONGS_EQUAL(1, inner_leaves(run_pipeline(g, 100, 20 + w / 2, paper()), g));
    }
  }
}

// Halls with pillars: the same cycles in both modes, fewer dead ends in the robot's.
TEST(graph_leaves, pillar_halls_keep_their_cycles) {
  for (int32_t pillars : {1, 3, 6}) {
    drawn_grid g(60 + 50 * pillars, 110, kWall);
    g.rect(10, 10, g.width - 11, 99, kFree);
    for (int32_t i = 0; i < pillars; ++i) g.rect(40 + 50 * i, 45, 52 + 50 * i, 62, kWall);
    const built_graph r = run_pipeline(g, 25, 25, robot());
    const built_graph p = run_pipeline(g, 25, 25, paper());
    check_sound(r);
    LONGS_EQUAL_TEXT(static_cast<long>(pillars), r.result.cycles, describe(r).c_str());
    LONGS_EQUAL(p.result.cycles, r.result.cycles);
    CHECK(inner_leaves(r, g) < inner_leaves(p, g));
  }
}

// A closed square room: every dead end goes (four corner spurs of one junction), one vertex stays.
TEST(graph_leaves, a_closed_room_whose_dead_ends_all_go_keeps_one_vertex) {
  drawn_grid g(60, 60, kWall);
  g.rect(10, 10, 49, 49, kFree);
  const built_graph p = run_pipeline(g, 30, 30, paper());
  CHECK(p.edges.size() >= 4);
  const built_graph r = run_pipeline(g, 30, 30, robot());
  check_sound(r);
  LONGS_EQUAL_TEXT(1, r.vertices.size(), describe(r).c_str());
  LONGS_EQUAL(0, r.edges.size());
  LONGS_EQUAL(1, r.result.components);
  CHECK(r.result.pruned_leaves >= 4);
  // The vertex left is the room's centre.
  CHECK(r.vertices[0].x_q4 >= 16 * 27 && r.vertices[0].x_q4 <= 16 * 32);
}

// A long closed room: its axis is a place, so a path with two tips survives (judged once).
TEST(graph_leaves, a_long_closed_room_keeps_its_axis) {
  drawn_grid g(160, 60, kWall);
  g.rect(10, 10, 149, 49, kFree);
  const built_graph r = run_pipeline(g, 80, 30, robot());
  check_sound(r);
  LONGS_EQUAL_TEXT(2, r.vertices.size(), describe(r).c_str());
  LONGS_EQUAL(1, r.edges.size());
}

// The Extended GVG: its wall-following branches are judged by the same rule. In a wide hall
// with pillars (L = 3D) the cycles stay, and the dead ends left are long ones.
TEST(graph_leaves, extended_gvg_keeps_its_cycles_and_long_branches) {
  drawn_grid g(260, 140, kWall);
  g.rect(10, 10, 249, 129, kFree);
  g.rect(80, 60, 95, 79, kWall);
  g.rect(170, 60, 185, 79, kWall);
  pipeline_options ro = robot(), po = paper();
  ro.egvg_distance_half_px = po.egvg_distance_half_px = 6 * D;  // L = 3D
  ro.graph.keep = po.graph.keep = topogrid::keep_mode::all;     // the rings around the pillars too
  const built_graph r = run_pipeline(g, 40, 40, ro);
  const built_graph p = run_pipeline(g, 40, 40, po);
  check_sound(r);
  check_sound(p);
  LONGS_EQUAL(p.result.cycles, r.result.cycles);
  CHECK_TEXT(r.result.cycles >= 2, describe(r).c_str());
  CHECK(r.result.pruned_leaves <= p.result.vertex_count);
  // Every dead end left reaches at least 2D out of its junction's disk (spot check: its edge is
  // at least 2D long).
  for (const auto& e : r.edges) {
    const bool leaf = r.vertices[e.a].degree == 1 || r.vertices[e.b].degree == 1;
    if (leaf) CHECK(e.length_q4 >= 16u * 2u * D);
  }
}

// A dead end at the wavefront's frontier (range r) is judged like one at a wall: a corridor cut
// by the range keeps its far end exactly when the same corridor walled at that place does.
TEST(graph_leaves, a_dead_end_at_the_frontier_is_judged_like_one_at_a_wall) {
  drawn_grid open(300, 40, kWall), walled(300, 40, kWall);
  open.rect(10, 10, 289, 10 + 3 * D, kFree);
  walled.rect(10, 10, 10 + 150, 10 + 3 * D, kFree);
  pipeline_options o = robot();
  o.range = 140;  // from x = 20: the frontier is at x = 160, where the wall is in `walled`
  const built_graph a = run_pipeline(open, 20, 10 + 3 * D / 2, o);
  const built_graph b = run_pipeline(walled, 20, 10 + 3 * D / 2, o);
  check_sound(a);
  check_sound(b);
  LONGS_EQUAL_TEXT(2, a.vertices.size(), describe(a).c_str());
  LONGS_EQUAL_TEXT(b.vertices.size(), a.vertices.size(), describe(b).c_str());
  LONGS_EQUAL(b.edges.size(), a.edges.size());
}

// Random rooms and pillars: the rule never changes the cycles, and leaves a sound graph.
TEST(graph_leaves, cycles_never_change_on_random_maps) {
  lcg rng{12345};
  for (int run = 0; run < 20; ++run) {
    drawn_grid g(150, 120, kFree);
    g.box(0, 0, 149, 119);
    for (int k = 0; k < 12; ++k) {
      const int32_t x = static_cast<int32_t>(rng.next() % 130), y = static_cast<int32_t>(rng.next() % 100);
      const int32_t sx = 2 + static_cast<int32_t>(rng.next() % 20),
                    sy = 2 + static_cast<int32_t>(rng.next() % 20);
      g.rect(x, y, x + sx, y + sy, kWall);
    }
    g.rect(70, 55, 80, 65, kFree);
    pipeline_options keep_all = robot(), paper_all = paper();
    keep_all.graph.keep = paper_all.graph.keep = topogrid::keep_mode::all;
    const built_graph r = run_pipeline(g, 75, 60, keep_all);
    const built_graph p = run_pipeline(g, 75, 60, paper_all);
    check_sound(r);
    // Only dead ends go, so the rule takes no cycle. The passages robot mode joins before step 6
    // (passages.cpp) bring back loops step 5's M' cut, one at most each.
    CHECK(r.result.cycles >= p.result.cycles);
    CHECK(r.result.cycles <= p.result.cycles + r.result.joined_passages);
    if (r.result.joined_passages == 0) LONGS_EQUAL(p.result.cycles, r.result.cycles);
    CHECK(r.vertices.size() <= p.vertices.size());
  }
}

// One component per free region: two rooms joined by a door narrower than 2D keep one
// component each (the robot cannot pass), a wide door makes them one.
TEST(graph_leaves, a_room_behind_a_door_narrower_than_2d_keeps_its_own_component) {
  for (int32_t door : {2 * D - 2, 3 * D}) {
    drawn_grid g(170, 70, kWall);
    g.rect(10, 10, 79, 59, kFree);
    g.rect(90, 10, 159, 59, kFree);
    g.rect(80, 35 - door / 2, 89, 35 - door / 2 + door - 1, kFree);
    pipeline_options o = robot();
    o.graph.keep = topogrid::keep_mode::all;
    const built_graph r = run_pipeline(g, 40, 35, o);
    check_sound(r);
    LONGS_EQUAL_TEXT(door < 2 * D ? 2 : 1, r.result.components, describe(r).c_str());
  }
}
