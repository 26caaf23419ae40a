// Geometry drawn in plan coordinates and rasterised at an angle (tests/support/drawn_shapes.h):
// buildings at 7-41 degrees, hall ends, curved corridors and blocked doors, each also under the
// paper's pixel-offset noise of up to D. What must hold is the unrotated building's graph up to
// the rotation: the same cycles, one component per free region (keep all), and every dead end
// where a robot would turn around, on the corridor's medial axis, within max(3, D) px
// (docs/graph.md "Dead ends", "Fragments", "Dead ends on the axis").
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "drawn_building.h"
#include "graph_checks.h"

using namespace topogrid_test;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The command line's defaults with --keep all: robot leaves, merging.
pipeline_options robot_all(int32_t d) {
  pipeline_options o;
  o.robot_radius_half_px = static_cast<uint32_t>(2 * d);
  o.graph.leaves = topogrid::leaf_rule::robot;
  o.graph.merge_degree2 = true;
  o.graph.keep = topogrid::keep_mode::all;
  return o;
}

double tolerance(int32_t d) { return d > 3 ? d : 3; }

// A vertex's centre in plan coordinates (pixel (x, y) is the unit square centred on x + 0.5).
plan_point where(const topogrid::graph_vertex& v) { return {v.x_q4 / 16.0 + 0.5, v.y_q4 / 16.0 + 0.5}; }

// Every expected dead end without a degree-1 vertex within tol, and every degree-1 vertex for
// which `counted` holds that is near none of them; empty when they pair up one to one.
template <typename Counted>
std::string dead_end_misses(const built_graph& g, const std::vector<plan_point>& want, double tol, Counted counted) {
  std::string s;
  char buf[120];
  std::vector<bool> used(g.vertices.size(), false);
  for (const plan_point& w : want) {
    bool found = false;
    for (size_t i = 0; i < g.vertices.size() && !found; ++i) {
      const plan_point p = where(g.vertices[i]);
      if (g.vertices[i].degree == 1 && !used[i] && std::hypot(p.x - w.x, p.y - w.y) <= tol) used[i] = found = true;
    }
    if (!found) {
      snprintf(buf, sizeof buf, " no dead end near (%.1f, %.1f);", w.x, w.y);
      s += buf;
    }
  }
  for (size_t i = 0; i < g.vertices.size(); ++i) {
    const plan_point p = where(g.vertices[i]);
    if (g.vertices[i].degree != 1 || used[i] || !counted(p)) continue;
    snprintf(buf, sizeof buf, " a dead end at (%.1f, %.1f), clearance %.1f;", p.x, p.y,
             std::sqrt(double(g.vertices[i].clearance2)));
    s += buf;
  }
  return s;
}

std::string dead_end_misses(const built_graph& g, const std::vector<plan_point>& want, double tol) {
  return dead_end_misses(g, want, tol, [](plan_point) { return true; });
}

// The vertex count of a noisy run within 10 % of the clean one's.
bool within_a_tenth(size_t noisy, size_t clean) {
  const size_t change = noisy > clean ? noisy - clean : clean - noisy;
  return 10 * change <= clean;
}

struct drawn_building {
  building b;
  plan_pose pose;
  drawn_grid map;
  drawn_building(int32_t d, double degrees)
      : b(make_building(d)), pose{{b.side / 2, b.side / 2}, degrees},
        map(static_cast<int32_t>(b.side), static_cast<int32_t>(b.side), kWall) {
    b.draw(map, pose);
  }
  built_graph run(const drawn_grid& m) const {
    const plan_point o = pose.apply(b.origin());
    return run_pipeline(m, static_cast<int32_t>(o.x), static_cast<int32_t>(o.y), robot_all(b.d));
  }
  std::vector<plan_point> axis_ends() const {
    std::vector<plan_point> w;
    for (const plan_point& p : b.axis_ends()) w.push_back(pose.apply(p));
    return w;
  }
  bool in_room_c(plan_point grid) const { return b.in_room_c(pose.unapply(grid)); }
};

// Names a run: seed 0 is the drawing itself, seed k its offsets of D with seed k.
std::string label(const char* what, int32_t d, double degrees, uint32_t seed) {
  char buf[112];
  if (seed == 0)
    snprintf(buf, sizeof buf, "%s, D = %d px, %.0f degrees, no offsets:", what, static_cast<int>(d), degrees);
  else
    snprintf(buf, sizeof buf, "%s, D = %d px, %.0f degrees, offsets of D seed %u:", what, static_cast<int>(d), degrees,
             seed);
  return buf;
}

constexpr double kAngles[] = {7, 17, 23, 33, 41};

// The failures of a sweep, all of them (a sweep that stopped at its first would hide how many
// cases fail), with the picture of the first.
struct failures {
  std::string text;
  uint32_t count = 0;
  void check(bool ok, const std::string& what, const built_graph& g) {
    if (ok) return;
    text += "\n" + what;
    if (count++ == 0) text += "\n" + describe(g);
  }
  void report() const {
    if (count != 0) FAIL((std::to_string(count) + " cases fail:" + text).c_str());
  }
};

// Runs under offsets whose dead ends are off their places, against a bound: offsets of D move
// the walls by up to D px, and the skeleton's own end with them (measured: up to D px short of
// w/2 from the end), so a share of runs misses a tolerance of max(3, D) px by a pixel or two
// whatever the rule. The share is printed; the rule before docs/graph.md's "Dead ends on the
// axis" (4256935) misplaced 42-70 % of these runs.
struct misplaced_share {
  const char* what;
  uint32_t runs = 0, missed = 0;
  std::string first;
  void add(const std::string& miss, const std::string& where) {
    ++runs;
    if (miss.empty()) return;
    if (missed++ == 0) first = where + miss;
  }
  void print() const {
    printf("\n  %s: %u of %u runs with a dead end off its place (%.0f %%)", what, missed, runs,
           runs ? 100.0 * missed / runs : 0.0);
  }
  void check(uint32_t percent_at_most) const {
    CHECK_TEXT(100 * missed <= percent_at_most * runs,
               (std::string(what) + ": " + std::to_string(missed) + " of " + std::to_string(runs) +
                " runs misplace a dead end, first: " + first).c_str());
  }
};

constexpr uint32_t kSeeds = 3;  // offsets seeds 1..kSeeds per noisy case

// A hall w wide and 6w long closed at both ends, rotated about the grid's centre.
struct drawn_hall {
  int32_t d;
  plan_pose pose;
  drawn_grid map;
  std::vector<plan_point> ends;  // on the axis, w/2 from each end
  plan_point origin;
  drawn_hall(int32_t d_px, int32_t wd, double degrees) : d(d_px), map(1, 1) {
    const double w = wd * d, l = 6.0 * w, side = std::ceil(l + 4 * w);
    pose = plan_pose{{side / 2, side / 2}, degrees};
    map = drawn_grid(static_cast<int32_t>(side), static_cast<int32_t>(side), kWall);
    const double x0 = side / 2 - l / 2;
    plan_rect(map, pose, x0, side / 2 - w / 2, x0 + l, side / 2 + w / 2, kFree);
    ends = {pose.apply({x0 + w / 2, side / 2}), pose.apply({x0 + l - w / 2, side / 2})};
    origin = pose.apply({side / 2, side / 2});
  }
};

// A C-shaped corridor w wide around a round core (plan_ring, axis radius r_mid), cut by a
// radial wedge of wall 40 degrees wide: its closed ends are where the disk of radius w/2 on the
// axis touches a cut, r_mid sin(phi - 20 degrees) = w/2.
struct drawn_arc {
  int32_t d;
  drawn_grid map;
  std::vector<plan_point> ends;
  plan_point origin;
  drawn_arc(int32_t d_px, int32_t wd, int32_t rd, double degrees) : d(d_px), map(1, 1) {
    const double delta = 20 * kPi / 180;
    const double w = wd * d, r_mid = rd * d, r_out = r_mid + w / 2, side = std::ceil(2 * r_out + 6 * d);
    const plan_point c{side / 2, side / 2};
    const plan_pose pose{c, degrees};
    map = drawn_grid(static_cast<int32_t>(side), static_cast<int32_t>(side), kWall);
    plan_ring(map, pose, c, r_mid - w / 2, r_out, kFree);
    const double far = 2 * side;
    plan_polygon(map, pose,
                 {c, {c.x + far * std::cos(delta), c.y - far * std::sin(delta)},
                  {c.x + far * std::cos(delta), c.y + far * std::sin(delta)}});
    const double phi = delta + std::asin(w / 2 / r_mid);
    ends = {pose.apply({c.x + r_mid * std::cos(phi), c.y - r_mid * std::sin(phi)}),
            pose.apply({c.x + r_mid * std::cos(phi), c.y + r_mid * std::sin(phi)})};
    origin = pose.apply({c.x - r_mid, c.y});
  }
};

// A corridor w wide and 16w long, closed at both ends, with a door across its middle: a wall 2D
// thick with a gap of `gap` px. The wavefront starts on the near (plan-left) side.
struct drawn_door {
  int32_t d;
  plan_pose pose;
  plan_point centre;
  drawn_grid map;
  std::vector<plan_point> near_ends, far_ends;  // each side: its far end and the door's face
  plan_point origin;
  drawn_door(int32_t d_px, int32_t wd, int32_t gap, double degrees) : d(d_px), map(1, 1) {
    const double w = wd * d, half = 8.0 * w, side = std::ceil(2 * half + 2 * d + 4 * w);
    centre = {side / 2, side / 2};
    const plan_point& c = centre;
    pose = plan_pose{c, degrees};
    map = drawn_grid(static_cast<int32_t>(side), static_cast<int32_t>(side), kWall);
    plan_rect(map, pose, c.x - half - d, c.y - w / 2, c.x + half + d, c.y + w / 2, kFree);
    plan_rect(map, pose, c.x - d, c.y - w / 2, c.x + d, c.y + w / 2, kWall);
    plan_rect(map, pose, c.x - d, c.y - gap / 2.0, c.x + d, c.y + gap / 2.0, kFree);
    near_ends = {pose.apply({c.x - half - d + w / 2, c.y}), pose.apply({c.x - d - w / 2, c.y})};
    far_ends = {pose.apply({c.x + d + w / 2, c.y}), pose.apply({c.x + half + d - w / 2, c.y})};
    origin = pose.apply({c.x - half / 2, c.y});
  }
  bool near_side(plan_point grid) const { return pose.unapply(grid).x < centre.x; }
  // The misses on both sides; the far side may have no graph at all (with offsets the gap can
  // close, and then the wavefront does not reach it), which `far_reached` says.
  std::string misses(const built_graph& g, bool& far_reached) const {
    far_reached = false;
    for (const auto& v : g.vertices) far_reached = far_reached || !near_side(where(v));
    const double tol = tolerance(d);
    std::string m = dead_end_misses(g, near_ends, tol, [&](plan_point p) { return near_side(p); });
    if (far_reached) m += dead_end_misses(g, far_ends, tol, [&](plan_point p) { return !near_side(p); });
    return m;
  }
};

built_graph run_at(const drawn_grid& map, plan_point origin, int32_t d) {
  return run_pipeline(map, static_cast<int32_t>(origin.x), static_cast<int32_t>(origin.y), robot_all(d));
}

}  // namespace

TEST_GROUP(graph_geometry){};

// The building unrotated and at 7-41 degrees (D = 3, 4, 5 px): every rotation has the unrotated
// graph (its cycles, its vertex count, one component), and every dead end is where it was drawn.
TEST(graph_geometry, buildings_at_7_to_41_degrees_have_the_unrotated_graph) {
  failures fails;
  for (int32_t d : {3, 4, 5}) {
    const drawn_building flat(d, 0);
    const built_graph f = flat.run(flat.map);
    check_sound(f);
    std::vector<plan_point> want = flat.axis_ends();
    want.push_back(flat.pose.apply(flat.b.room_c_centre()));
    const std::string miss = dead_end_misses(f, want, tolerance(d));
    fails.check(miss.empty() && f.result.cycles == building::cycles && f.result.components == 1,
                label("unrotated building", d, 0, 0) + miss + " cycles " + std::to_string(f.result.cycles) +
                    ", components " + std::to_string(f.result.components),
                f);
    for (double degrees : kAngles) {
      const drawn_building b(d, degrees);
      const built_graph r = b.run(b.map);
      check_sound(r);
      std::vector<plan_point> rotated;
      for (const plan_point& p : want) rotated.push_back(b.pose.apply(flat.pose.unapply(p)));
      const std::string m = dead_end_misses(r, rotated, tolerance(d));
      fails.check(m.empty() && r.result.cycles == f.result.cycles && r.result.components == 1 &&
                      r.vertices.size() == f.vertices.size(),
                  label("building", d, degrees, 0) + m + " cycles " + std::to_string(r.result.cycles) +
                      ", components " + std::to_string(r.result.components) + ", V " +
                      std::to_string(r.vertices.size()) + " (unrotated " + std::to_string(f.vertices.size()) + ")",
                  r);
    }
  }
  fails.report();
}

// The same buildings under the paper's offsets of D (D = 4, 5 px; at D = 3 the offsets cut the
// ring around room A's pillar in some runs, a passage cut by the M' test, not a dead end): in
// every run the cycles stay, the vertex count changes by at most 10 % and room C keeps one dead
// end (its centre moves with the noisy walls, so only its count is held); the hall's and the
// corridor's dead ends stay on their axes in all but a few runs.
TEST(graph_geometry, buildings_under_offsets_of_d_keep_their_cycles_vertices_and_dead_ends) {
  failures fails;
  misplaced_share share{"buildings under offsets of D"};
  for (int32_t d : {4, 5}) {
    for (double degrees : {0.0, 7.0, 17.0, 23.0, 33.0, 41.0}) {
      const drawn_building b(d, degrees);
      const built_graph clean = b.run(b.map);
      for (uint32_t seed = 1; seed <= kSeeds; ++seed) {
        const built_graph r = b.run(jittered(b.map, d, seed));
        check_sound(r);
        const std::string run_name = label("building", d, degrees, seed);
        share.add(dead_end_misses(r, b.axis_ends(), tolerance(d), [&](plan_point p) { return !b.in_room_c(p); }),
                  run_name);
        uint32_t in_c = 0;
        for (const auto& v : r.vertices) in_c += v.degree == 1 && b.in_room_c(where(v)) ? 1u : 0u;
        fails.check(r.result.cycles == clean.result.cycles && within_a_tenth(r.vertices.size(), clean.vertices.size()) &&
                        in_c == 1,
                    run_name + " cycles " + std::to_string(r.result.cycles) + " (" + std::to_string(clean.result.cycles) +
                        "), V " + std::to_string(r.vertices.size()) + " (" + std::to_string(clean.vertices.size()) +
                        "), dead ends in room C " + std::to_string(in_c),
                    r);
      }
    }
  }
  share.print();
  fails.report();
  share.check(10);
}

// Halls closed at both ends, 4D-12D wide, unrotated and at 17 and 41 degrees (D = 3, 4, 5 px):
// two vertices, each on the axis w/2 from its end, not on a corner branch. Under offsets of D
// (halls 6D and wider: a 4D hall's clear width falls to 2D and it breaks) the two vertices stay
// in every run and the dead ends on the axis in all but a few.
TEST(graph_geometry, hall_ends_are_on_the_axis_half_a_width_from_the_end) {
  failures fails;
  misplaced_share share{"halls under offsets of D"};
  for (int32_t d : {3, 4, 5}) {
    for (int32_t wd : {4, 6, 8, 12}) {
      for (double degrees : {0.0, 17.0, 41.0}) {
        const drawn_hall h(d, wd, degrees);
        for (uint32_t seed = 0; seed <= (wd >= 6 ? kSeeds : 0u); ++seed) {
          const built_graph r = run_at(seed ? jittered(h.map, d, seed) : h.map, h.origin, d);
          check_sound(r);
          const std::string run_name = label(("hall " + std::to_string(wd) + "D").c_str(), d, degrees, seed);
          const std::string m = dead_end_misses(r, h.ends, tolerance(d));
          if (seed != 0) share.add(m, run_name);
          fails.check((seed != 0 || m.empty()) && r.vertices.size() == 2,
                      run_name + m + " V " + std::to_string(r.vertices.size()), r);
        }
      }
    }
  }
  share.print();
  fails.report();
  share.check(10);
}

// C-shaped corridors of constant width, 4D and 6D wide, on axis radii of 6D, 10D and 16D
// (D = 3, 4, 5 px): no cycle, one component, a dead end at each closed end on the corridor's
// axis. Under offsets of D (6D wide) the cycles, the component and the vertex count stay in
// every run, the dead ends on the axis in most: a tight arc's noisy clearance makes them the
// hardest case.
TEST(graph_geometry, curved_corridors_end_on_their_axis) {
  failures fails;
  misplaced_share share{"curved corridors under offsets of D"};
  for (int32_t d : {3, 4, 5}) {
    for (int32_t wd : {4, 6}) {
      for (int32_t rd : {6, 10, 16}) {
        for (double degrees : {0.0, 23.0}) {
          const drawn_arc a(d, wd, rd, degrees);
          size_t clean_v = 0;
          for (uint32_t seed = 0; seed <= (wd >= 6 ? kSeeds : 0u); ++seed) {
            const built_graph r = run_at(seed ? jittered(a.map, d, seed) : a.map, a.origin, d);
            check_sound(r);
            if (seed == 0) clean_v = r.vertices.size();
            const std::string run_name =
                label(("arc " + std::to_string(wd) + "D wide, radius " + std::to_string(rd) + "D").c_str(), d,
                      degrees, seed);
            const std::string m = dead_end_misses(r, a.ends, tolerance(d));
            if (seed != 0) share.add(m, run_name);
            fails.check((seed != 0 || m.empty()) && r.result.cycles == 0 && r.result.components == 1 &&
                            within_a_tenth(r.vertices.size(), clean_v),
                        run_name + m + " cycles " + std::to_string(r.result.cycles) + ", components " +
                            std::to_string(r.result.components) + ", V " + std::to_string(r.vertices.size()),
                        r);
          }
        }
      }
    }
  }
  share.print();
  fails.report();
  share.check(25);
}

// A door narrower than 2D across a corridor 4D-8D wide (D = 3 px): a wall 2D thick with a gap of
// 2D - 4 or 2D - 2 px. The robot cannot pass, so each side is a corridor closed at the door,
// whose dead end is on the axis w/2 from the door's face, not on the branch into one of the
// door's corners. Under offsets of D (corridors 5D and wider) in all but a few runs.
TEST(graph_geometry, a_blocked_door_across_a_corridor_leaves_its_dead_ends_on_the_axis) {
  failures fails;
  misplaced_share share{"blocked doors under offsets of D"};
  const int32_t d = 3;
  for (int32_t wd : {4, 5, 6, 8}) {
    for (int32_t gap : {2 * d - 4, 2 * d - 2}) {
      for (double degrees : {0.0, 17.0, 33.0}) {
        const drawn_door door(d, wd, gap, degrees);
        for (uint32_t seed = 0; seed <= (wd >= 5 ? kSeeds : 0u); ++seed) {
          const built_graph r = run_at(seed ? jittered(door.map, d, seed) : door.map, door.origin, d);
          check_sound(r);
          bool far_reached = false;
          const std::string m = door.misses(r, far_reached);
          const std::string run_name =
              label(("corridor " + std::to_string(wd) + "D, gap " + std::to_string(gap)).c_str(), d, degrees, seed);
          if (seed != 0) share.add(m, run_name);
          fails.check(seed != 0 || (m.empty() && far_reached),
                      run_name + m + (far_reached ? "" : " no graph on the far side"), r);
        }
      }
    }
  }
  share.print();
  fails.report();
  share.check(20);
}

// The lone vertex along jagged walls: a room 20D wide with one door, at 24 degrees (D = 4 px). A piece
// of a corner branch (clearance about 2D) stays near the top right corner, 12D from the room's
// centre vertex: out of the fragments' window of c + 8D around it, but a few D from that
// vertex's disk. One component. The same room behind a door narrower than 2D has its own
// component, one: its centre vertex and the piece are both fragments, and the piece's flood
// reaches the vertex's disk.
TEST(graph_geometry, a_piece_of_a_corner_branch_along_a_jagged_wall_is_no_component) {
  const int32_t d = 4;
  failures fails;
  for (double door : {1.5 * d, 3.0 * d}) {
    const double rw = 20 * d, side = std::floor(1.6 * (rw + 6 * d) + 40);
    const plan_pose pose{{side / 2, side / 2}, 24};
    drawn_grid g(static_cast<int32_t>(side), static_cast<int32_t>(side), kWall);
    const double x0 = side / 2 - rw / 2, y0 = side / 2 - (rw + 6 * d) / 2;
    plan_rect(g, pose, x0, y0, x0 + rw, y0 + rw, kFree);
    plan_rect(g, pose, x0 + rw / 2 - door / 2, y0 + rw, x0 + rw / 2 + door / 2, y0 + rw + 2 * d, kFree);
    plan_rect(g, pose, x0 - 2 * d, y0 + rw + 2 * d, x0 + rw + 2 * d, y0 + rw + 6 * d, kFree);
    const built_graph r = run_at(g, pose.apply({x0 + rw / 2, y0 + rw / 2}), d);
    check_sound(r);
    const uint32_t regions = door < 2 * d ? 2 : 1;
    fails.check(r.result.components == regions,
                std::string(door < 2 * d ? "door 1.5D: " : "door 3D: ") + std::to_string(r.result.components) +
                    " components for " + std::to_string(regions) + " free regions",
                r);
  }
  fails.report();
}
