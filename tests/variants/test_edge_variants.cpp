// Step 5's variants held to its specification: every level this build and CPU run (portable,
// arm_dsp, sse2, avx2) gives the plain level's cells bit for bit (flags and the edge count) on
// random grids and on the bundled maps, in int16 and int8 mode, after the wavefront and after
// step 3', for several D and L (L = 0: no Extended GVG), and the workspace says that the
// variant of the level asked for is the one that ran (ran[2]).
#include <CppUTest/TestHarness.h>

#include <string>
#include <vector>

#include "drawn_grid.h"
#include "levels.h"
#if TOPOGRID_VARIANT_TESTS_BUNDLED_MAPS
#include "pgm_fixture.h"
#endif
#include "status_equal.h"
#include "topogrid/detail/workspace_access.h"

using namespace topogrid;
using namespace topogrid_test;

namespace {

// D and L (half pixels) of one run of step 5.
struct edge_run {
  uint32_t robot_radius_half_px;
  uint32_t egvg_distance_half_px;
};

// A copy of a workspace after step 4, to run step 5 on again and again.
template <typename T>
struct step4_result {
  std::vector<cell<T>> cells;
  workspace_state state;
};

template <typename T>
void restore(const step4_result<T>& from, owned_workspace<T>& to, simd_level level) {
  to.storage = from.cells;
  detail::state_of(to.ws) = from.state;
  detail::state_of(to.ws).simd = level;  // as step 3 leaves it when asked for that level
}

// The first cell where two workspaces differ, or "" when none does.
template <typename T>
std::string first_difference(const owned_workspace<T>& want, const owned_workspace<T>& got) {
  for (size_t i = 0; i < want.storage.size(); ++i) {
    const cell<T>& a = want.storage[i];
    const cell<T>& b = got.storage[i];
    if (a.dx != b.dx || a.dy != b.dy || a.flags != b.flags) {
      const size_t w = static_cast<size_t>(want.ws.width());
      return "pixel (" + std::to_string(i % w) + ", " + std::to_string(i / w) + "): flags " +
             std::to_string(a.flags) + " in the specification, " + std::to_string(b.flags);
    }
  }
  return "";
}

// Step 5 at every level on the result of steps 3 and 4, each run of `runs` in turn on the same
// workspace (so that each sees the edge bits the one before left), compared with the
// specification after every run. `what` names the case in a failure.
template <typename T>
void check_edge_levels(const step4_result<T>& base, int32_t width, int32_t height, const edge_run* runs,
                       size_t run_count, const std::string& what) {
  owned_workspace<T> spec(width, height);
  owned_workspace<T> other(width, height);
  for (const simd_level level : available_levels()) {
    restore(base, spec, simd_level::plain);
    restore(base, other, level);
    for (size_t r = 0; r < run_count; ++r) {
      skeleton_params p;
      p.robot_radius_half_px = runs[r].robot_radius_half_px;
      p.egvg_distance_half_px = runs[r].egvg_distance_half_px;
      STATUS_EQUAL(status::ok, edge_test(spec.ws, p));
      STATUS_EQUAL(status::ok, edge_test(other.ws, p));
      const std::string where = what + ", level " + simd_level_name(level) + ", D " +
                                std::to_string(p.robot_radius_half_px) + " half px, L " +
                                std::to_string(p.egvg_distance_half_px) + " half px";
      CHECK_TEXT(spec.ws.state().ran[2] == simd_level::plain, where.c_str());
      CHECK_TEXT(other.ws.state().ran[2] == expected_variant(level, detail::edge_levels<T>()), where.c_str());
      const std::string difference = first_difference(spec, other);
      CHECK_TEXT(difference.empty(), (where + ": " + difference).c_str());
      UNSIGNED_LONGS_EQUAL_TEXT(spec.ws.edges(), other.ws.edges(), where.c_str());
    }
  }
}

// Steps 3 (or 3') and 4 at the best level (their own variants are held to their
// specifications elsewhere; step 5 sees the same vectors at every level here); false when
// step 3 refuses the parameters (an occupied origin, a zone too large for int8 mode).
template <typename T>
bool run_steps_3_4(const drawn_grid& g, skeleton_params p, step4_result<T>& out) {
  owned_workspace<T> w(g.width, g.height);
  p.simd = simd_level::automatic;
  if (wavefront(g.view(), p, w.ws) != status::ok) return false;
  STATUS_EQUAL(status::ok, vector_distance_map(w.ws));
  out.cells = w.storage;
  out.state = w.ws.state();
  return true;
}

template <typename T>
void check_grid(const drawn_grid& g, const skeleton_params& p, const edge_run* runs, size_t run_count,
                const std::string& what) {
  step4_result<T> base;
  if (!run_steps_3_4<T>(g, p, base)) return;
  check_edge_levels<T>(base, g.width, g.height, runs, run_count,
                       what + (sizeof(T) == 1 ? ", int8" : ", int16"));
}

uint32_t pick(lcg& rng, const uint32_t* values, size_t count) {
  return values[(rng.next() >> 16) % count];
}

int32_t between(lcg& rng, int32_t lo, int32_t hi) {
  return lo + static_cast<int32_t>((rng.next() >> 8) % static_cast<uint32_t>(hi - lo + 1));
}

// A random grid: walls scattered at a density, or rooms of walls with a few scattered ones.
drawn_grid random_grid(lcg& rng, int32_t width, int32_t height) {
  drawn_grid g(width, height);
  static const uint32_t densities[] = {0, 3, 12, 40, 90, 160, 230};
  if (rng.next() & 0x100u) {
    g.scatter(rng, pick(rng, densities, 7));
  } else {
    g.scatter(rng, 2);
    const int32_t rooms = between(rng, 1, 12);
    for (int32_t k = 0; k < rooms; ++k) {
      const int32_t x0 = between(rng, -5, width), y0 = between(rng, -5, height);
      g.box(x0, y0, x0 + between(rng, 2, width + 2), y0 + between(rng, 2, height + 2));
    }
  }
  return g;
}

// D from the smallest (2 half px: 1 px) to the largest, whose M^2 no jump reaches; L = 0 and
// several finite values.
const uint32_t kRadii[] = {2, 3, 5, 10, 17, 40, 65535};
const uint32_t kEgvg[] = {0, 0, 0, 3, 8, 21, 60};

}  // namespace

TEST_GROUP(EdgeVariants){};

TEST(EdgeVariants, EveryLevelGivesTheSpecificationsEdgesOnRandomGrids) {
  lcg rng{20261224u};
  for (int n = 0; n < 400; ++n) {
    // Mostly small grids (every path at the box's borders), some up to 300 px a side.
    const int32_t side_max = side_at_most(n % 4 == 0 ? 300 : 40);
    const int32_t width = between(rng, 1, side_max), height = between(rng, 1, side_max);
    drawn_grid g = random_grid(rng, width, height);
    const int32_t ox = between(rng, 0, width - 1), oy = between(rng, 0, height - 1);
    g.at(ox, oy) = kFree;
    skeleton_params p = params_at(ox, oy, between(rng, 1, 320), 10);
    p.all_occupied = (rng.next() & 0x300u) == 0;  // step 3' in a quarter of the cases
    const edge_run runs[] = {{pick(rng, kRadii, 7), pick(rng, kEgvg, 7)},
                             {pick(rng, kRadii, 7), pick(rng, kEgvg, 7)}};
    const std::string what = "random grid " + std::to_string(n) + " (" + std::to_string(width) + " x " +
                             std::to_string(height) + (p.all_occupied ? ", step 3'" : "") + ")";
    check_grid<int16_t>(g, p, runs, 2, what);
    p.range_px = between(rng, 1, 62);  // int8 mode: the zone box fits in 128 x 128
    check_grid<int8_t>(g, p, runs, 2, what);
  }
}

#if TOPOGRID_VARIANT_TESTS_BUNDLED_MAPS
TEST(EdgeVariants, EveryLevelGivesTheSpecificationsEdgesOnTheBundledMaps) {
  const edge_run runs[] = {{10, 0}, {5, 0}, {10, 40}, {3, 0}};
  for (const char* name : kBundledMaps) {
    drawn_grid g(1, 1);
    CHECK_TEXT(load_bundled_map(name, g), name);
    int32_t ox = 0, oy = 0;
    CHECK_TEXT(central_free_pixel(g, ox, oy), name);
    for (const bool all_occupied : {false, true}) {
      skeleton_params p = params_at(ox, oy, g.width > g.height ? g.width : g.height, 10);
      p.all_occupied = all_occupied;
      const std::string what = std::string(name) + (all_occupied ? ", step 3'" : "");
      check_grid<int16_t>(g, p, runs, 4, what);
      p.range_px = 62;
      check_grid<int8_t>(g, p, runs, 4, what);
    }
  }
}
#endif

// Through the public path: the level asked for in skeleton_params reaches step 5.
TEST(EdgeVariants, TheLevelAskedForIsTheOneThatRan) {
  drawn_grid g(90, 70);
  lcg rng{7u};
  g.scatter(rng, 20);
  g.at(45, 35) = kFree;
  for (const simd_level level : available_levels()) {
    skeleton_params p = params_at(45, 35, 200, 10);
    p.simd = level;
    owned_workspace<int16_t> w16(g.width, g.height);
    STATUS_EQUAL(status::ok, extract_skeleton(g.view(), p, w16.ws));
    CHECK_TEXT(w16.ws.state().ran[2] == expected_variant(level, detail::edge_levels<int16_t>()),
               simd_level_name(level));
    p.range_px = 40;
    owned_workspace<int8_t> w8(g.width, g.height);
    STATUS_EQUAL(status::ok, extract_skeleton(g.view(), p, w8.ws));
    CHECK_TEXT(w8.ws.state().ran[2] == expected_variant(level, detail::edge_levels<int8_t>()),
               simd_level_name(level));
  }
}

// A vector field drawn by hand has no level from step 3 (automatic): the specification runs.
TEST(EdgeVariants, AStateWithoutALevelRunsTheSpecification) {
  owned_workspace<int16_t> w(20, 20);
  for (cell<int16_t>& c : w.storage) c = cell<int16_t>{0, 0, flag::seed};
  w.assume_done(zone_box{0, 0, 19, 19}, 4);
  skeleton_params p;
  p.robot_radius_half_px = 10;
  STATUS_EQUAL(status::ok, edge_test(w.ws, p));
  CHECK_TRUE(w.ws.state().ran[2] == simd_level::plain);
}
