// Step 4's variants held to its specification (core/skeleton/src/vedm/vedm_plain.cpp): every
// level this build and CPU run gives the plain level's vectors bit for bit, and the level asked
// for is the variant that ran.
#include <CppUTest/TestHarness.h>
#include <stdio.h>

#include <vector>

#include "drawn_grid.h"
#include "levels.h"
#if TOPOGRID_VARIANT_TESTS_BUNDLED_MAPS
#include "pgm_fixture.h"
#endif
#include "status_equal.h"

using namespace topogrid;
using namespace topogrid_test;

namespace {

// Steps 3 and 4 at one level; the workspace's cells afterwards.
template <typename T>
std::vector<cell<T>> vectors_at(const drawn_grid& g, skeleton_params p, simd_level level, simd_level* ran) {
  owned_workspace<T> w(g.width, g.height);
  p.simd = level;
  STATUS_EQUAL(status::ok, wavefront(g.view(), p, w.ws));
  STATUS_EQUAL(status::ok, vector_distance_map(w.ws));
  *ran = w.ws.state().ran[1];
  return w.storage;
}

// The cells of the box must agree in dx, dy and flags; returns how many pixels differ.
template <typename T>
int differences(const std::vector<cell<T>>& a, const std::vector<cell<T>>& b) {
  int n = 0;
  for (size_t i = 0; i < a.size(); ++i) n += a[i].dx != b[i].dx || a[i].dy != b[i].dy || a[i].flags != b[i].flags;
  return n;
}

template <typename T>
void check_every_level(const drawn_grid& g, const skeleton_params& p, const char* what) {
  simd_level ran;
  const std::vector<cell<T>> spec = vectors_at<T>(g, p, simd_level::plain, &ran);
  CHECK(ran == simd_level::plain);
  for (simd_level level : available_levels()) {
    const std::vector<cell<T>> got = vectors_at<T>(g, p, level, &ran);
    const int d = differences(spec, got);
    if (d != 0) printf("\n%s: level %s differs from plain at %d pixels\n", what, simd_level_name(level), d);
    LONGS_EQUAL(0, d);
    if (ran != expected_variant(level, detail::vedm_levels<T>())) {
      printf("\n%s: asked %s, ran %s\n", what, simd_level_name(level), simd_level_name(ran));
    }
    CHECK(ran == expected_variant(level, detail::vedm_levels<T>()));
  }
}

// A random grid: density in 1/256, a few rooms so that the zone has concave boundaries.
drawn_grid random_grid(lcg& rng, int32_t w, int32_t h, uint32_t density) {
  drawn_grid g(w, h);
  g.scatter(rng, density);
  for (int r = 0; r < 3; ++r) {
    const int32_t x0 = static_cast<int32_t>(rng.next() % static_cast<uint32_t>(w));
    const int32_t y0 = static_cast<int32_t>(rng.next() % static_cast<uint32_t>(h));
    g.box(x0, y0, x0 + static_cast<int32_t>(rng.next() % 40), y0 + static_cast<int32_t>(rng.next() % 40));
  }
  return g;
}

template <typename T>
void random_cases(uint32_t seed, int cases, int32_t max_side) {
  lcg rng{seed};
  for (int c = 0; c < cases; ++c) {
    const int32_t w = 1 + static_cast<int32_t>(rng.next() % static_cast<uint32_t>(max_side));
    const int32_t h = 1 + static_cast<int32_t>(rng.next() % static_cast<uint32_t>(max_side));
    const uint32_t density = rng.next() % 120;
    drawn_grid g = random_grid(rng, w, h, density);
    const int32_t ox = static_cast<int32_t>(rng.next() % static_cast<uint32_t>(w));
    const int32_t oy = static_cast<int32_t>(rng.next() % static_cast<uint32_t>(h));
    g.at(ox, oy) = kFree;
    // int8 mode needs the zone box within 128 px: the range keeps it so
    const int32_t range = 1 + static_cast<int32_t>(rng.next() % (sizeof(T) == 1 ? 62u : 400u));
    skeleton_params p = params_at(ox, oy, range, 2 + rng.next() % 20);
    p.all_occupied = (rng.next() & 7) == 0;  // step 3' now and then
    char what[96];
    snprintf(what, sizeof what, "random %dx%d density %u origin (%d,%d) r %d%s", w, h, density, ox, oy, range,
             p.all_occupied ? " step 3'" : "");
    check_every_level<T>(g, p, what);
  }
}

}  // namespace

TEST_GROUP(VedmVariants){};

TEST(VedmVariants, RandomGridsInt16) {
  random_cases<int16_t>(11u, 150, side_at_most(300));
}

TEST(VedmVariants, RandomGridsInt8) {
  random_cases<int8_t>(12u, 150, side_at_most(200));
}

// Thin grids: rows of one to three pixels and columns of one, where the runs prepared ahead are
// all row ends.
TEST(VedmVariants, ThinGrids) {
  lcg rng{13u};
  for (int32_t w = 1; w <= 40; ++w) {
    for (int32_t h = 1; h <= 3; ++h) {
      drawn_grid g = random_grid(rng, w, h, 40);
      g.at(0, 0) = kFree;
      check_every_level<int16_t>(g, params_at(0, 0, 64, 2), "thin");
      check_every_level<int8_t>(g, params_at(0, 0, 60, 2), "thin int8");
    }
  }
}

#if TOPOGRID_VARIANT_TESTS_BUNDLED_MAPS
TEST(VedmVariants, BundledMaps) {
  for (const char* name : kBundledMaps) {
    drawn_grid g(1, 1);
    CHECK_TRUE(load_bundled_map(name, g));
    int32_t ox = 0, oy = 0;
    CHECK_TRUE(central_free_pixel(g, ox, oy));
    check_every_level<int16_t>(g, params_at(ox, oy, g.width + g.height, 8), name);
  }
}
#endif

// The levels a build holds are the ones it reports, and a level it lacks is refused, not
// silently replaced.
TEST(VedmVariants, UnavailableLevelIsRefused) {
  drawn_grid g(8, 8);
  for (uint8_t l = 1; l < simd_level_count; ++l) {
    const simd_level level = static_cast<simd_level>(l);
    owned_workspace<int16_t> w(8, 8);
    skeleton_params p = params_at(4, 4, 8, 2);
    p.simd = level;
    STATUS_EQUAL(simd_available(level) ? status::ok : status::bad_argument, wavefront(g.view(), p, w.ws));
  }
  CHECK(simd_available(simd_level::plain));
  CHECK(simd_resolve(simd_level::automatic) != simd_level::automatic);
}

// The tables the suites iterate over (topogrid/detail/variant_levels.h) each end with the
// specification, and every level this build offers is a variant of some step: a level whose
// files are built but that no table lists would be held to nothing.
TEST(VedmVariants, EveryLevelOfTheBuildIsInATable) {
  const uint32_t tables[] = {detail::wavefront_levels<int16_t, int8_t>(),
                             detail::wavefront_levels<int16_t, int16_t>(),
                             detail::wavefront_levels<int8_t, int8_t>(),
                             detail::wavefront_levels<int8_t, int16_t>(),
                             detail::vedm_levels<int16_t>(),
                             detail::vedm_levels<int8_t>(),
                             detail::edge_levels<int16_t>(),
                             detail::edge_levels<int8_t>(),
                             detail::graph_scan_levels<int16_t>(),
                             detail::graph_scan_levels<int8_t>()};
  uint32_t any = 0;
  for (const uint32_t levels : tables) {
    CHECK(holds(levels, simd_level::plain));
    any |= levels;
  }
  for (const simd_level level : available_levels()) CHECK_TEXT(holds(any, level), simd_level_name(level));
}
