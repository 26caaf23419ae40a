// Graphs of synthetic maps whose topology is known by construction (D = 2 px unless stated).
#include <CppUTest/TestHarness.h>

#include <algorithm>

#include "graph_fixture.h"

using namespace topogrid_test;

namespace {

// A corridor along x, open at both grid borders: rows [y0, y1] free, the rest wall.
drawn_grid corridor(int32_t w, int32_t h, int32_t y0, int32_t y1) {
  drawn_grid g(w, h, kWall);
  g.rect(0, y0, w - 1, y1, kFree);
  return g;
}

// A closed hall: free inside a one-pixel wall around the grid.
drawn_grid hall(int32_t w, int32_t h) {
  drawn_grid g(w, h, kFree);
  g.box(0, 0, w - 1, h - 1);
  return g;
}

void check_sound(const built_graph& g) {
  const std::string d = graph_defects(g);
  if (!d.empty()) FAIL((d + "\n" + g.picture).c_str());
}

uint32_t count_degree(const built_graph& g, uint32_t degree) {
  uint32_t n = 0;
  for (const auto& v : g.vertices) n += v.degree == degree ? 1u : 0u;
  return n;
}

}  // namespace

TEST_GROUP(graph_synthetic){};

TEST(graph_synthetic, straight_corridor_is_one_edge_between_its_two_ends) {
  const built_graph g = run_pipeline(corridor(80, 21, 5, 15), 40, 10);
  CHECK(g.status == topogrid::status::ok);
  check_sound(g);
  LONGS_EQUAL_TEXT(2, g.vertices.size(), g.picture.c_str());
  LONGS_EQUAL(1, g.edges.size());
  const topogrid::graph_edge& e = g.edges[0];
  // The chain runs along row 10 from one end to the other, at 5 px from both walls.
  CHECK(e.pixel_count > 60);
  LONGS_EQUAL(36, e.min_clearance2);  // row 10 is 6 px from the walls on rows 4 and 16
  // Length from centre to centre: the end clusters sit at the grid borders.
  CHECK(e.length_q4 >= 16u * 74u && e.length_q4 <= 16u * 80u);
  const auto& first = g.pixels[e.first_pixel];
  const auto& last = g.pixels[e.first_pixel + e.pixel_count - 1];
  CHECK((first.x < last.x) == (g.vertices[e.a].x_q4 < g.vertices[e.b].x_q4));  // ordered a -> b
  LONGS_EQUAL(36, g.vertices[0].clearance2);
}

TEST(graph_synthetic, t_junction_has_one_vertex_of_degree_three) {
  drawn_grid g = corridor(81, 60, 5, 15);
  g.rect(35, 5, 45, 59, kFree);  // the stem, open at the bottom border
  const built_graph b = run_pipeline(g, 40, 10);
  check_sound(b);
  LONGS_EQUAL_TEXT(1, count_degree(b, 3), b.picture.c_str());
  LONGS_EQUAL(0, b.result.cycles);
  LONGS_EQUAL(3, count_degree(b, 1));
}

TEST(graph_synthetic, cross_has_one_vertex_of_degree_four) {
  drawn_grid g = corridor(81, 81, 35, 45);
  g.rect(35, 0, 45, 80, kFree);
  const built_graph b = run_pipeline(g, 40, 40);
  check_sound(b);
  LONGS_EQUAL_TEXT(1, count_degree(b, 4), b.picture.c_str());
  LONGS_EQUAL(0, count_degree(b, 3));
  LONGS_EQUAL(4, count_degree(b, 1));
}

TEST(graph_synthetic, ring_corridor_around_a_block_is_one_cycle) {
  drawn_grid g = hall(80, 80);
  g.rect(20, 20, 59, 59, kWall);
  const built_graph b = run_pipeline(g, 10, 40);
  check_sound(b);
  LONGS_EQUAL_TEXT(1, b.result.cycles, b.picture.c_str());
  LONGS_EQUAL(1, b.result.components);
}

namespace {
// Fills the disc of radius r around (cx, cy).
void disc(drawn_grid& g, int32_t cx, int32_t cy, int32_t r, int8_t v) {
  for (int32_t y = cy - r; y <= cy + r; ++y)
    for (int32_t x = cx - r; x <= cx + r; ++x)
      if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) g.rect(x, y, x, y, v);
}

// A corridor from the left border into a round ring corridor around a round block. Round, so
// that the ring has no corner spurs: the corridor's junction is the ring's only vertex, and the
// ring is one segment from that vertex back to itself.
drawn_grid lollipop_map() {
  drawn_grid g(120, 80, kWall);
  g.rect(0, 35, 60, 45, kFree);  // the stick
  disc(g, 80, 40, 34, kFree);    // the ring's outer wall
  disc(g, 80, 40, 14, kWall);    // the block
  return g;
}
}  // namespace

TEST(graph_synthetic, corridor_into_a_ring_around_a_block_is_one_cycle) {
  const built_graph b = run_pipeline(lollipop_map(), 20, 40);
  check_sound(b);
  LONGS_EQUAL_TEXT(1, b.result.cycles, b.picture.c_str());
  LONGS_EQUAL(1, b.result.components);
  LONGS_EQUAL_TEXT(1, b.result.loops_kept, b.picture.c_str());  // the case this test is about
  printf("\n  lollipop: V %u E %u kept loops %u pruned self-loops %u", b.result.vertex_count,
         b.result.edge_count, b.result.loops_kept, b.result.pruned_self_loops);
}

TEST(graph_synthetic, graph_no_loops_prunes_the_loop_as_the_paper_does) {
  pipeline_options o;
  o.graph.loop_min_chain = topogrid::graph_no_loops;  // what a build without the loops accepts
  const built_graph b = run_pipeline(lollipop_map(), 20, 40, o);
  check_sound(b);
  LONGS_EQUAL_TEXT(0, b.result.cycles, b.picture.c_str());
  LONGS_EQUAL(0, b.result.loops_kept);
  LONGS_EQUAL(1, b.result.pruned_self_loops);
}

TEST(graph_synthetic, ring_around_a_pillar_in_a_closed_room_is_one_cycle) {
  drawn_grid g = hall(80, 80);
  g.rect(36, 36, 43, 43, kWall);  // the pillar, far from the walls
  const built_graph b = run_pipeline(g, 10, 10);
  check_sound(b);
  LONGS_EQUAL_TEXT(1, b.result.cycles, b.picture.c_str());
  LONGS_EQUAL(1, b.result.components);
  printf("\n  pillar room: V %u E %u kept loops %u pruned self-loops %u dangling %u", b.result.vertex_count,
         b.result.edge_count, b.result.loops_kept, b.result.pruned_self_loops, b.result.pruned_dangling);
}

TEST(graph_synthetic, ring_around_a_round_pillar_in_a_round_room_is_one_cycle) {
  // No corner, no junction: the ring is a closed skeleton curve with no vertex on it at all.
  drawn_grid g(90, 90, kWall);
  disc(g, 45, 45, 40, kFree);
  disc(g, 45, 45, 12, kWall);
  const built_graph b = run_pipeline(g, 45, 10);
  check_sound(b);
  LONGS_EQUAL_TEXT(1, b.result.cycles, b.picture.c_str());
  LONGS_EQUAL(1, b.result.loops_kept);
  LONGS_EQUAL(3, b.vertices.size());
  for (const auto& v : b.vertices) LONGS_EQUAL(2, v.degree);
  uint64_t len = 0;
  for (const auto& e : b.edges) len += e.length_q4;
  // The ring runs midway, at radius 26: about 2 pi 26 = 163 px around.
  CHECK_TEXT(len >= 16u * 150u && len <= 16u * 185u, b.picture.c_str());
}

TEST(graph_synthetic, each_pillar_far_from_the_walls_adds_one_cycle) {
  for (int32_t k = 0; k <= 4; ++k) {
    drawn_grid g = hall(200, 70);
    for (int32_t i = 0; i < k; ++i) g.rect(30 + 40 * i, 30, 37 + 40 * i, 37, kWall);
    const built_graph b = run_pipeline(g, 10, 10);
    check_sound(b);
    LONGS_EQUAL_TEXT(k, b.result.cycles, b.picture.c_str());
    LONGS_EQUAL(1, b.result.components);
  }
}

TEST(graph_synthetic, a_pillar_closer_than_2d_to_a_wall_adds_no_cycle) {
  drawn_grid g = hall(120, 70);
  g.rect(30, 30, 37, 37, kWall);  // far from everything: one cycle
  g.rect(80, 4, 87, 11, kWall);   // 3 free pixels from the top wall: less than 2D = 4
  const built_graph b = run_pipeline(g, 10, 50);
  check_sound(b);
  LONGS_EQUAL_TEXT(1, b.result.cycles, b.picture.c_str());
}

namespace {
// Room A (left) and room B (right) with a door of `door` free pixels in the wall between them.
drawn_grid two_rooms(int32_t door) {
  drawn_grid g = hall(121, 61);
  g.rect(60, 0, 60, 60, kWall);
  g.rect(60, 30 - door / 2, 60, 30 - door / 2 + door - 1, kFree);
  return g;
}
}  // namespace

TEST(graph_synthetic, room_behind_a_door_narrower_than_2d_is_not_connected) {
  pipeline_options all;
  all.graph.keep = topogrid::keep_mode::all;
  const built_graph narrow = run_pipeline(two_rooms(3), 30, 30, all);  // 3 px < 2D = 4 px
  check_sound(narrow);
  LONGS_EQUAL_TEXT(2, narrow.result.components, narrow.picture.c_str());
  // Keeping the component nearest the origin leaves room B out entirely.
  const built_graph kept = run_pipeline(two_rooms(3), 30, 30);
  check_sound(kept);
  LONGS_EQUAL(1, kept.result.components);
  for (const auto& v : kept.vertices) CHECK(v.x_q4 < 60 * 16);

  const built_graph wide = run_pipeline(two_rooms(8), 30, 30, all);
  check_sound(wide);
  LONGS_EQUAL_TEXT(1, wide.result.components, wide.picture.c_str());
  bool crosses = false;
  for (const auto& e : wide.edges)
    crosses = crosses || ((wide.vertices[e.a].x_q4 < 60 * 16) != (wide.vertices[e.b].x_q4 < 60 * 16));
  CHECK(crosses);
}

TEST(graph_synthetic, keep_largest_picks_the_bigger_room) {
  drawn_grid g = hall(161, 61);
  g.rect(40, 0, 40, 60, kWall);
  g.rect(40, 29, 40, 30, kFree);  // a 2 px door: the wavefront passes, the skeleton does not
  pipeline_options o;
  o.graph.keep = topogrid::keep_mode::largest;
  const built_graph b = run_pipeline(g, 20, 30, o);  // origin in the small room
  check_sound(b);
  CHECK(b.result.skeleton_components >= 2);
  for (const auto& v : b.vertices) CHECK_TEXT(v.x_q4 > 40 * 16, b.picture.c_str());
}

TEST(graph_synthetic, int8_mode_gives_the_same_graph) {
  drawn_grid g = hall(120, 70);
  g.rect(30, 30, 37, 37, kWall);
  g.rect(70, 20, 77, 47, kWall);
  const built_graph a = run_pipeline<int16_t>(g, 10, 10);
  const built_graph b = run_pipeline<int8_t>(g, 10, 10);
  CHECK(b.skeleton_status == topogrid::status::ok);
  check_sound(b);
  LONGS_EQUAL(a.vertices.size(), b.vertices.size());
  LONGS_EQUAL(a.edges.size(), b.edges.size());
  LONGS_EQUAL(2, b.result.cycles);
  for (size_t i = 0; i < a.edges.size(); ++i) {
    LONGS_EQUAL(a.edges[i].length_q4, b.edges[i].length_q4);
    LONGS_EQUAL(a.edges[i].min_clearance2, b.edges[i].min_clearance2);
  }
}

// Degree-2 vertices come from the robot leaf rule (a junction that lost its corner spur) and from
// kept loops (the lollipop's two loop vertices). Merging removes the first kind only.
TEST(graph_synthetic, merging_degree2_chains_keeps_the_topology) {
  drawn_grid pillars = hall(200, 70);
  for (int32_t i = 0; i < 3; ++i) pillars.rect(30 + 40 * i, 30, 37 + 40 * i, 37, kWall);
  const drawn_grid maps[] = {pillars, lollipop_map()};
  const int32_t origin_x[] = {10, 20}, origin_y[] = {10, 40};
  for (int m = 0; m < 2; ++m) {
    pipeline_options o;
    o.graph.leaves = topogrid::leaf_rule::robot;
    const built_graph plain = run_pipeline(maps[m], origin_x[m], origin_y[m], o);
    o.graph.merge_degree2 = true;
    const built_graph merged = run_pipeline(maps[m], origin_x[m], origin_y[m], o);
    check_sound(merged);
    LONGS_EQUAL(plain.result.cycles, merged.result.cycles);
    LONGS_EQUAL(plain.result.components, merged.result.components);
    LONGS_EQUAL(plain.vertices.size() - merged.result.merged_vertices, merged.vertices.size());
    CHECK_TEXT(merged.result.merged_vertices > 0, plain.picture.c_str());
    // Only degree-2 vertices between two distinct neighbours go; total length is preserved.
    uint64_t la = 0, lb = 0;
    for (const auto& e : plain.edges) la += e.length_q4;
    for (const auto& e : merged.edges) lb += e.length_q4;
    LONGS_EQUAL(la, lb);
    // A degree-2 vertex stays only where merging would make a self-loop: both its edges lead to
    // the same neighbour (the two vertices a kept loop needs).
    uint32_t kept_degree2 = 0;
    for (uint32_t v = 0; v < merged.vertices.size(); ++v) {
      if (merged.vertices[v].degree != 2) continue;
      ++kept_degree2;
      std::vector<uint32_t> neighbours;
      for (const auto& e : merged.edges)
        if (e.a == v || e.b == v) neighbours.push_back(e.a == v ? e.b : e.a);
      LONGS_EQUAL(2, neighbours.size());
      LONGS_EQUAL_TEXT(neighbours[0], neighbours[1], merged.picture.c_str());
    }
    if (m == 1) LONGS_EQUAL(1, kept_degree2);  // lollipop: a - v1 - v2 - a became a = v2 twice
  }
}
