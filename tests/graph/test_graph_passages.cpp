// Passages that step 5's M' test cut (docs/graph.md, "Passages the midpoint test cut"), doors at
// and around 2D ("Touching doors"), furniture and rings, on drawn geometry in robot mode (the
// command line's default), with D = 3, 5 and 8 px; each family also under the paper's pixel-offset
// noise. The cases the issue found cut (a door across a hall, furniture pushed together) fail
// without the passage pass; the others hold the rest of the behaviour in place.
#include <CppUTest/TestHarness.h>

#include <algorithm>
#include <string>

#include "drawn_shapes.h"
#include "graph_checks.h"
#include "topogrid/edge_rule.h"

using namespace topogrid_test;

namespace {

pipeline_options robot(int32_t d, topogrid::keep_mode keep = topogrid::keep_mode::nearest) {
  pipeline_options o;
  o.robot_radius_half_px = static_cast<uint32_t>(2 * d);
  o.graph.leaves = topogrid::leaf_rule::robot;
  o.graph.merge_degree2 = true;
  o.graph.keep = keep;
  return o;
}

pipeline_options paper(int32_t d, topogrid::keep_mode keep = topogrid::keep_mode::nearest) {
  pipeline_options o = robot(d, keep);
  o.graph.leaves = topogrid::leaf_rule::paper;
  o.graph.merge_degree2 = false;
  return o;
}

// The reference for furniture pushed together: the cycles of the paper's graph when step 5 keeps
// every pixel that passes M >= 2D, M' left out. M' only ever takes pixels away, so these are the
// loops the M test lets a robot of size D drive; the robot mode must find them all.
uint32_t cycles_without_midpoint_test(const drawn_grid& g, int32_t ox, int32_t oy, int32_t d) {
  const uint32_t half = static_cast<uint32_t>(2 * d);
  owned_workspace<int16_t> w(g.width, g.height);
  const topogrid::skeleton_params p = params_at(ox, oy, 2 * std::max(g.width, g.height), half);
  CHECK(topogrid::extract_skeleton(g.view(), p, w.ws) == topogrid::status::ok);
  const topogrid::edge_limits lim = topogrid::edge_limits_for(half, 0);
  auto vec = [&](int32_t x, int32_t y) {
    if (!w.ws.box().contains(x, y)) return topogrid::edge_vector{false, 0, 0};
    const auto& c = w.ws.at(x, y);
    return topogrid::edge_vector{c.dx != topogrid::coord_traits<int16_t>::none, c.dx, c.dy};
  };
  for (int32_t y = 0; y < g.height; ++y)
    for (int32_t x = 0; x < g.width; ++x) {
      auto& c = w.ws.at(x, y);
      const auto v = vec(x, y);
      if (!(c.flags & topogrid::flag::reached) || !v.valid) continue;
      const uint32_t right = topogrid::jump2(v, vec(x + 1, y)), lower = topogrid::jump2(v, vec(x, y + 1));
      if ((topogrid::jump_along_x(right, lower) ? right : lower) >= lim.m_min2)
        c.flags = static_cast<uint8_t>(c.flags | topogrid::flag::edge);
    }
  owned_pools pools(4096, 8192, 1u << 20, 1u << 18, 1u << 18);
  topogrid::graph_params gp;
  gp.leaves = topogrid::leaf_rule::paper;
  topogrid::graph_result res;
  CHECK(topogrid::build_graph(w.ws, gp, pools.view(), res) == topogrid::status::ok);
  return res.cycles;
}

// Four square legs `leg` px wide with gx, gy free pixels between them, the top-left leg at (x, y)
// in plan coordinates, after the pose. One obstacle for the robot when both gaps are at most 2D,
// else two or four.
void furniture(drawn_grid& g, const plan_pose& pose, double x, double y, int32_t leg, int32_t gx, int32_t gy) {
  for (double lx : {x, x + leg + gx})
    for (double ly : {y, y + leg + gy}) plan_rect(g, pose, lx, ly, lx + leg, ly + leg);
}
int32_t obstacles_of(int32_t gx, int32_t gy, int32_t d) {
  return (gx > 2 * d ? 2 : 1) * (gy > 2 * d ? 2 : 1);
}

// The paper's noise with a free origin (a seed there would move the wavefront's start).
drawn_grid noisy(const drawn_grid& g, int32_t offset, uint32_t seed, int32_t ox, int32_t oy) {
  drawn_grid n = jittered(g, offset, seed);
  n.rect(ox - 1, oy - 1, ox + 1, oy + 1, kFree);
  return n;
}

// The paper's robustness claim on one drawn case: under offsets of 1 px, D/2 and D, the cycles
// stay and the vertex count moves by at most 10 % (at least one vertex on small graphs).
void check_under_noise(const drawn_grid& g, int32_t ox, int32_t oy, const pipeline_options& o, const char* what) {
  const built_graph clean = run_pipeline(g, ox, oy, o);
  const int32_t d = static_cast<int32_t>(o.robot_radius_half_px / 2);
  for (int32_t offset : {1, (d + 1) / 2, d})
    for (uint32_t seed = 1; seed <= 2; ++seed) {
      const built_graph n = run_pipeline(noisy(g, offset, seed, ox, oy), ox, oy, o);
      check_sound(n);
      const std::string text = std::string(what) + " offset " + std::to_string(offset) + " seed " +
                               std::to_string(seed) + "\n" + describe(n);
      LONGS_EQUAL_TEXT(clean.result.cycles, n.result.cycles, text.c_str());
      const long dv = std::labs(long(n.vertices.size()) - long(clean.vertices.size()));
      CHECK_TEXT(dv * 10 <= std::max<long>(10, long(clean.vertices.size())), text.c_str());
    }
}

// A hall hw px wide and 2 len + t long, closed at both ends, crossed in its middle by a wall t px
// thick with a door dw px wide in it.
drawn_grid hall_with_a_cross_door(int32_t d, int32_t hw, int32_t t, int32_t dw) {
  const int32_t len = 16 * d;
  drawn_grid g(2 * len + t + 20, hw + 20, kWall);
  g.rect(10, 10, 10 + 2 * len + t - 1, 10 + hw - 1, kFree);
  const int32_t wx = 10 + len, d0 = 10 + (hw - dw) / 2;
  g.rect(wx, 10, wx + t - 1, 10 + hw - 1, kWall);
  if (dw > 0) g.rect(wx, d0, wx + t - 1, d0 + dw - 1, kFree);
  return g;
}

// Pixels of the graph's edges (their chains) inside [x0, x1] x [y0, y1].
uint32_t edge_pixels_in(const built_graph& r, int32_t x0, int32_t y0, int32_t x1, int32_t y1) {
  uint32_t n = 0;
  for (const auto& e : r.edges)
    for (uint32_t k = 0; k < e.pixel_count; ++k) {
      const auto& p = r.pixels[e.first_pixel + k];
      n += p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1 ? 1u : 0u;
    }
  return n;
}

}  // namespace

TEST_GROUP(graph_passages){};

// The door cuts: just past a door across a hall (D = 3: hall 15 px, doors of 6 and 7 px;
// D = 8: hall 31 px, 16 and 17 px; hall 40 px, 16-19 px), the nearest seeds switch from the two
// door corners to a corner and the hall's wall, and their midpoint falls into the doorway, close to
// the other corner: M' fails at one pixel of the hall's axis, and the hall beyond the door was a
// separate piece. A door of free width w (its jamb seeds w + 1 apart) has M = w on the pixels that
// cross it: doors of 2D px and more pass (an edge through the door, the hall one passage with no
// dead end but at its two closed ends, which the test leaves out), 2D - 1 px and less are blocked.
TEST(graph_passages, a_hall_is_one_passage_through_a_door_across_it_from_2d_px) {
  uint32_t joined = 0;
  for (int32_t d : {3, 5, 8})
    for (int32_t hw : {3 * d, 4 * d - 1, 5 * d - 1, 5 * d})
      for (int32_t t : {1, 3})
        for (int32_t dw : {2 * d - 3, 2 * d - 2, 2 * d - 1, 2 * d, 2 * d + 1, 2 * d + 3}) {
          const drawn_grid g = hall_with_a_cross_door(d, hw, t, dw);
          const int32_t ox = 10 + 8 * d, oy = 10 + hw / 2, wx = 10 + 16 * d;
          const built_graph r = run_pipeline(g, ox, oy, robot(d, topogrid::keep_mode::all));
          check_sound(r);
          const std::string text = "D " + std::to_string(d) + " hall " + std::to_string(hw) + " wall " +
                                   std::to_string(t) + " door " + std::to_string(dw) + "\n" + describe(r);
          const bool passes = dw >= 2 * d;
          CHECK_TEXT(passes == (edge_pixels_in(r, wx, 10, wx + t - 1, 10 + hw - 1) > 0), text.c_str());
          if (passes) {
            LONGS_EQUAL_TEXT(1, r.result.components, text.c_str());
            // A closed end's dead end sits on the axis about hw/2 from the end wall (docs/graph.md,
            // dead ends on the axis), within max(3, D): none closer to the door.
            const int32_t end_zone = hw / 2 + (d > 3 ? d : 3) + 1;
            LONGS_EQUAL_TEXT(0, leaves_in(r, 10 + end_zone, 0, g.width - 11 - end_zone, g.height), text.c_str());
          }
          joined += r.result.joined_passages;
        }
  CHECK(joined > 0);  // (the cuts are there: without the pass this test fails on them)
}

// Doors from a hall into a room ("Touching doors" in docs/graph.md), of free width 2D - 3 .. 2D + 3
// between jambs: a door whose jambs are exactly 2D apart (2D - 1 free pixels) is blocked, M = 2D - 1
// on the vectors' difference; from 2D free pixels (M = 2D) the graph has an edge through the door.
TEST(graph_passages, doors_of_2d_px_pass_and_doors_of_2d_minus_1_px_are_blocked) {
  for (int32_t d : {3, 5, 8})
    for (int32_t t : {1, 4})
      for (int32_t dw : {2 * d - 3, 2 * d - 2, 2 * d - 1, 2 * d, 2 * d + 1, 2 * d + 3}) {
        const int32_t hall = 4 * d, room = 8 * d, len = 3 * room;
        drawn_grid g(len + 20, hall + t + room + 20, kWall);
        g.rect(10, 10, 10 + len - 1, 10 + hall - 1, kFree);
        g.rect(10 + room, 10 + hall + t, 10 + 2 * room - 1, 10 + hall + t + room - 1, kFree);
        const int32_t x0 = 10 + room + (room - dw) / 2;
        g.rect(x0, 10 + hall, x0 + dw - 1, 10 + hall + t - 1, kFree);
        const built_graph r = run_pipeline(g, 12 + d, 10 + hall / 2, robot(d, topogrid::keep_mode::all));
        check_sound(r);
        const std::string text = "D " + std::to_string(d) + " wall " + std::to_string(t) + " door " +
                                 std::to_string(dw) + "\n" + describe(r);
        const uint32_t through = edge_pixels_in(r, x0, 10 + hall, x0 + dw - 1, 10 + hall + t - 1);
        CHECK_TEXT((dw >= 2 * d) == (through > 0), text.c_str());
      }
}

// One table or chair in a room: legs 1-3 px wide, gaps below and above 2D, square or turned
// (legs of 2-3 px; a turned 1-px square may cover no pixel centre). A piece whose gaps are
// blocked is one obstacle (one loop around it); each passable gap splits it (two or four legs,
// a loop around each).
TEST(graph_passages, a_table_or_chair_is_one_loop_per_obstacle_its_gaps_leave) {
  for (int32_t d : {3, 5, 8})
    for (int32_t leg : {1, 2, 3})
      for (int32_t gx : {2 * d - 3, 2 * d - 1, 2 * d + 1, 2 * d + 3})
        for (int32_t gy : {2 * d - 3, 2 * d + 3})
          for (double degrees : {0.0, 23.0}) {
            if (leg == 1 && degrees != 0.0) continue;
            const int32_t w = 2 * leg + gx, h = 2 * leg + gy, margin = 3 * d + (w > h ? w : h) / 2;
            drawn_grid g(w + 2 * margin + 20, h + 2 * margin + 20, kWall);
            g.rect(10, 10, g.width - 11, g.height - 11, kFree);
            const plan_pose pose{{g.width / 2.0, g.height / 2.0}, degrees};
            furniture(g, pose, 10 + margin, 10 + margin, leg, gx, gy);
            const built_graph r = run_pipeline(g, 12 + d, 12 + d, robot(d));
            check_sound(r);
            const std::string text = "D " + std::to_string(d) + " leg " + std::to_string(leg) + " gaps " +
                                     std::to_string(gx) + " " + std::to_string(gy) + " at " +
                                     std::to_string(int(degrees)) + "\n" + describe(r);
            LONGS_EQUAL_TEXT(obstacles_of(gx, gy, d), r.result.cycles, text.c_str());
          }
}

// Tables and chairs pushed together (three pieces at random places, sizes and angles in a room,
// legs 1-3 px, gaps below and above 2D): where two pieces' legs meet, the nearest seeds switch
// from one pair of legs to another, and M' cut loops the robot can drive. The robot graph has the
// reference's cycles (the M test's loops), never fewer than the paper's; on these seeds the
// paper's graph lost loops that the robot's has.
TEST(graph_passages, furniture_pushed_together_keeps_the_loops_the_midpoint_test_cut) {
  lcg rng{5};
  uint32_t paper_lost = 0, robot_lost = 0, runs = 0;
  for (int32_t d : {3, 5, 8})
    for (int trial = 0; trial < 40; ++trial) {
      const int32_t rw = 16 * d + int32_t((rng.next() >> 24) % uint32_t(10 * d));
      const int32_t rh = 16 * d + int32_t((rng.next() >> 24) % uint32_t(10 * d));
      drawn_grid g(rw + 20, rh + 20, kWall);
      g.rect(10, 10, 10 + rw - 1, 10 + rh - 1, kFree);
      const double degrees = (rng.next() >> 28) < 8 ? 0.0 : double(rng.next() >> 24) * 90.0 / 256.0;
      const plan_pose pose{{10 + rw / 2.0, 10 + rh / 2.0}, degrees};
      for (int k = 0; k < 3; ++k) {
        const int32_t leg = 1 + int32_t((rng.next() >> 24) % 3);
        const int32_t gx = 3 + int32_t((rng.next() >> 24) % uint32_t(3 * d));
        const int32_t gy = 3 + int32_t((rng.next() >> 24) % uint32_t(3 * d));
        const int32_t cx = 10 + 3 * d + int32_t((rng.next() >> 16) % uint32_t(rw - 6 * d - 2 * leg - gx));
        const int32_t cy = 10 + 3 * d + int32_t((rng.next() >> 16) % uint32_t(rh - 6 * d - 2 * leg - gy));
        furniture(g, pose, cx, cy, leg, gx, gy);
      }
      const int32_t ox = 12 + d, oy = 12 + d;
      const uint32_t want = cycles_without_midpoint_test(g, ox, oy, d);
      const built_graph r = run_pipeline(g, ox, oy, robot(d));
      const built_graph p = run_pipeline(g, ox, oy, paper(d));
      check_sound(r);
      const std::string text = "D " + std::to_string(d) + " trial " + std::to_string(trial) + "\n" + describe(r);
      CHECK_TEXT(r.result.cycles >= p.result.cycles, text.c_str());
      CHECK_TEXT(r.result.cycles <= want, text.c_str());
      paper_lost += want - p.result.cycles;
      robot_lost += want - r.result.cycles;
      ++runs;
    }
  printf("\n  %u runs: loops lost by the paper's graph %u, by the robot's %u", runs, paper_lost, robot_lost);
  CHECK(paper_lost >= 10);
  CHECK(robot_lost * 4 <= paper_lost);
}

// A ring-shaped obstacle (its core free but out of reach) and concentric rings: a disk core inside
// a ring wall cut by k doors. Each piece is one loop: 1 around the ring; 1 + k around the core and
// the k arcs.
TEST(graph_passages, rings_and_concentric_rings_have_a_loop_around_each_piece) {
  for (int32_t d : {3, 5, 8}) {
    {
      drawn_grid g(24 * d + 20, 20 * d + 20, kWall);
      g.rect(10, 10, g.width - 11, g.height - 11, kFree);
      plan_ring(g, plan_pose{}, {g.width / 2.0, g.height / 2.0}, 3.0 * d, 3.0 * d + 3);
      const built_graph r = run_pipeline(g, 12 + d, 12 + d, robot(d));
      check_sound(r);
      LONGS_EQUAL_TEXT(1, r.result.cycles, describe(r).c_str());
    }
    for (int doors : {1, 2, 3}) {
      const double core = 2.0 * d, wall_in = core + 2 * d + 4, wall_out = wall_in + 3;
      const int32_t side = static_cast<int32_t>(2 * (wall_out + 2 * d + 4)) + 20;
      drawn_grid g(side, side, kWall);
      g.rect(10, 10, side - 11, side - 11, kFree);
      const plan_point c{side / 2.0, side / 2.0};
      plan_ring(g, plan_pose{}, c, 0, core);
      plan_ring(g, plan_pose{}, c, wall_in, wall_out);
      for (int k = 0; k < doors; ++k)  // a door 2D + 4 px wide, straight through the ring wall
        plan_rect(g, plan_pose{c, 90.0 * k + 10.0}, c.x + wall_in - 1, c.y - d - 2, c.x + wall_out + 1,
                  c.y + d + 2, kFree);
      const built_graph r = run_pipeline(g, 12 + d, 12 + d, robot(d));
      check_sound(r);
      const std::string text = "D " + std::to_string(d) + " doors " + std::to_string(doors) + "\n" + describe(r);
      LONGS_EQUAL_TEXT(1 + doors, r.result.cycles, text.c_str());
    }
  }
}

// Under the paper's offsets of up to D, with margins the noise cannot close (walls and legs that
// stay walls: 3 px and more; gaps and doors 2 offsets away from 2D): the cycles stay, the vertex
// count moves by at most 10 %.
TEST(graph_passages, doors_furniture_and_rings_keep_their_cycles_under_offsets_of_up_to_d) {
  for (int32_t d : {3, 5, 8}) {
    {
      const drawn_grid g = hall_with_a_cross_door(d, 5 * d, 3 * d, 4 * d + 3);  // a wide door: passes
      check_under_noise(g, 10 + 8 * d, 10 + 5 * d / 2, robot(d), "door");
    }
    {
      const int32_t leg = 3, gx = 4 * d + 3, gy = d, margin = 4 * d + 8;
      drawn_grid g(2 * leg + gx + 2 * margin + 20, 2 * leg + gy + 2 * margin + 20, kWall);
      g.rect(10, 10, g.width - 11, g.height - 11, kFree);
      furniture(g, plan_pose{}, 10 + margin, 10 + margin, leg, gx, gy);
      check_under_noise(g, 12 + 2 * d, 12 + 2 * d, robot(d), "table");
    }
    {
      drawn_grid g(24 * d + 20, 20 * d + 20, kWall);
      g.rect(10, 10, g.width - 11, g.height - 11, kFree);
      plan_ring(g, plan_pose{}, {g.width / 2.0, g.height / 2.0}, 3.0 * d, 3.0 * d + 4);
      check_under_noise(g, 12 + 2 * d, 12 + 2 * d, robot(d), "ring");
    }
  }
}

// The paper's mode keeps step 5 exactly: the pass never runs there.
TEST(graph_passages, the_paper_mode_joins_nothing) {
  const drawn_grid g = hall_with_a_cross_door(3, 15, 2, 7);
  const built_graph p = run_pipeline(g, 10 + 24, 17, paper(3, topogrid::keep_mode::all));
  const built_graph r = run_pipeline(g, 10 + 24, 17, robot(3, topogrid::keep_mode::all));
  LONGS_EQUAL(0, p.result.joined_passages);
  LONGS_EQUAL(2, p.result.components);  // the paper's cut
  LONGS_EQUAL(1, r.result.joined_passages);
  LONGS_EQUAL(1, r.result.components);
}
