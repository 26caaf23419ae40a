// Step 3: every variant level this build holds (and this CPU runs) against the plain
// specification, bit for bit: the whole workspace (flags, dx and dy of every cell, the span
// stack's words included, and the cells outside the box), the counts, the box, the origin and the
// status, on random grids and on the bundled maps, for step 3 and step 3'; and the level of the
// variant that ran (workspace_state::ran[0]).
#include <CppUTest/TestHarness.h>

#include <string.h>

#include <string>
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

// A grid of V cells with its own stride (cells past the width are never read as pixels).
template <typename V>
struct any_grid {
  int32_t width, height, stride;
  std::vector<V> cells;
  grid_view<V> view() const {
    grid_view<V> g;
    g.cells = cells.data();
    g.width = width;
    g.height = height;
    g.stride = stride == width ? 0 : stride;
    return g;
  }
};

// Storage for a w x h workspace with the same stale bytes for every run (what an earlier run left).
template <typename T>
struct stale_workspace {
  std::vector<cell<T>> storage;
  workspace<T> ws;
  stale_workspace(int32_t w, int32_t h, uint32_t seed)
      : storage(static_cast<size_t>(w) * static_cast<size_t>(h)) {
    lcg rng{seed};
    for (cell<T>& c : storage) {
      c.dx = static_cast<T>(rng.next() >> 24);
      c.dy = static_cast<T>(rng.next() >> 24);
      c.flags = static_cast<typename coord_traits<T>::flags_type>(rng.next() >> 24);
    }
    workspace_init(ws, storage.data(), storage.size(), w, h);
  }
};

std::string describe(const char* what, const skeleton_params& p, simd_level level) {
  return std::string(what) + " origin " + std::to_string(p.origin_x) + "," + std::to_string(p.origin_y) +
         " range " + std::to_string(p.range_px) + (p.all_occupied ? " step 3'" : " step 3") + " threshold " +
         std::to_string(p.binarize.threshold) + " unknown " +
         (p.binarize.has_unknown ? std::to_string(p.binarize.unknown_value) : std::string("none")) +
         (p.binarize.unknown == unknown_policy::occupied ? " occupied" : " free") + " level " +
         simd_level_name(level);
}

// Runs step 3 at every available level and at the specification on the same stale storage and
// compares everything they leave.
template <typename T, typename V>
void check_levels(const char* what, const grid_view<V>& grid, const skeleton_params& params, uint32_t seed) {
  skeleton_params plain = params;
  plain.simd = simd_level::plain;
  stale_workspace<T> want(grid.width, grid.height, seed);
  const status want_status = wavefront(grid, plain, want.ws);
  if (want_status == status::ok) CHECK_TRUE(want.ws.state().ran[0] == simd_level::plain);
  for (uint8_t l = 0; l < simd_level_count; ++l) {
    const simd_level level = static_cast<simd_level>(l);
    if (level == simd_level::plain || !simd_available(level)) continue;
    const std::string name = describe(what, params, level);
    skeleton_params forced = params;
    forced.simd = level;
    stale_workspace<T> got(grid.width, grid.height, seed);
    const status got_status = wavefront(grid, forced, got.ws);
    LONGS_EQUAL_TEXT(static_cast<long>(want_status), static_cast<long>(got_status), name.c_str());
    const workspace_state &a = want.ws.state(), &b = got.ws.state();
    CHECK_TEXT(memcmp(&a.box, &b.box, sizeof a.box) == 0, name.c_str());
    LONGS_EQUAL_TEXT(a.origin_x, b.origin_x, name.c_str());
    LONGS_EQUAL_TEXT(a.origin_y, b.origin_y, name.c_str());
    UNSIGNED_LONGS_EQUAL_TEXT(a.reached, b.reached, name.c_str());
    UNSIGNED_LONGS_EQUAL_TEXT(a.seeds, b.seeds, name.c_str());
    UNSIGNED_LONGS_EQUAL_TEXT(a.edges, b.edges, name.c_str());
    LONGS_EQUAL_TEXT(a.stage, b.stage, name.c_str());
    if (got_status == status::ok || got_status == status::origin_occupied) {
      CHECK_TEXT(b.ran[0] == expected_variant(level, detail::wavefront_levels<T, V>()), name.c_str());
    }
    for (size_t i = 0; i < want.storage.size(); ++i) {
      const cell<T>&x = want.storage[i], &y = got.storage[i];
      if (x.dx != y.dx || x.dy != y.dy || x.flags != y.flags) {
        FAIL((name + ", first differing cell " + std::to_string(i % static_cast<size_t>(grid.width)) + "," +
              std::to_string(i / static_cast<size_t>(grid.width)))
                 .c_str());
      }
    }
  }
}

// Random cell values: mostly free and occupied OccupancyGrid values and the unknown value, with
// some of any value of V (so thresholds and unknown values meet every case of the free test).
template <typename V>
V random_value(lcg& rng, uint32_t density) {
  const uint32_t r = rng.next() >> 24;
  if (r < density)
    return static_cast<V>((rng.next() >> 28) < 13 ? 100 : rng.next() >> (sizeof(V) == 1 ? 24 : 16));
  if (r < density + 8) return static_cast<V>(-1);
  return static_cast<V>((rng.next() >> 28) == 0 ? rng.next() >> 29 : 0);
}

// A random map: scattered cells, then free rooms and corridors, and walls across them, so that
// the fill meets long spans and long runs of seeds as well as single pixels.
template <typename V>
any_grid<V> random_grid(lcg& rng) {
  any_grid<V> g;
  const uint32_t shape = rng.next() >> 30;
  const uint32_t side = static_cast<uint32_t>(side_at_most(300));
  g.width = 1 + static_cast<int32_t>((rng.next() >> 8) % (shape == 0 ? 8u : side));
  g.height = 1 + static_cast<int32_t>((rng.next() >> 8) % (shape == 1 ? 8u : side));
  g.stride = g.width + ((rng.next() >> 30) == 0 ? static_cast<int32_t>((rng.next() >> 8) % 40u) : 0);
  g.cells.assign(static_cast<size_t>(g.stride) * static_cast<size_t>(g.height), static_cast<V>(100));
  const uint32_t density = rng.next() >> 24;
  for (int32_t y = 0; y < g.height; ++y)
    for (int32_t x = 0; x < g.width; ++x)
      g.cells[static_cast<size_t>(y * g.stride + x)] = random_value<V>(rng, density);
  const int32_t shapes = static_cast<int32_t>((rng.next() >> 8) % 12u);
  for (int32_t k = 0; k < shapes; ++k) {
    const int32_t x0 = static_cast<int32_t>((rng.next() >> 8) % static_cast<uint32_t>(g.width));
    const int32_t y0 = static_cast<int32_t>((rng.next() >> 8) % static_cast<uint32_t>(g.height));
    const int32_t w = 1 + static_cast<int32_t>((rng.next() >> 8) % 120u),
                  h = 1 + static_cast<int32_t>((rng.next() >> 8) % 120u);
    const V v = static_cast<V>((rng.next() >> 30) == 0 ? 100 : 0);
    for (int32_t y = y0; y < y0 + h && y < g.height; ++y)
      for (int32_t x = x0; x < x0 + w && x < g.width; ++x) g.cells[static_cast<size_t>(y * g.stride + x)] = v;
  }
  return g;
}

binarize_params random_binarization(lcg& rng) {
  static const int16_t thresholds[] = {50, 50, 50, 0, -1, -128, 127, -129, 128, 99, 100, 32767, -32768};
  static const int16_t unknowns[] = {-1, -1, -1, 0, 50, 51, 100, -128, 127, 200, -32768};
  binarize_params b;
  b.threshold = thresholds[(rng.next() >> 8) % (sizeof thresholds / sizeof thresholds[0])];
  b.has_unknown = (rng.next() >> 30) != 0;
  b.unknown_value = unknowns[(rng.next() >> 8) % (sizeof unknowns / sizeof unknowns[0])];
  b.unknown = (rng.next() >> 31) != 0 ? unknown_policy::occupied : unknown_policy::free;
  return b;
}

// A free pixel for the origin, tried a few times at random (else any pixel: origin_occupied is
// compared too).
template <typename V>
void pick_origin(lcg& rng, const grid_view<V>& g, const binarize_params& b, int32_t& ox, int32_t& oy) {
  for (int tries = 0; tries < 20; ++tries) {
    ox = static_cast<int32_t>((rng.next() >> 8) % static_cast<uint32_t>(g.width));
    oy = static_cast<int32_t>((rng.next() >> 8) % static_cast<uint32_t>(g.height));
    if (!is_occupied(g.at(ox, oy), b)) return;
  }
}

template <typename T, typename V>
void random_cases(uint32_t seed, int cases) {
  lcg rng{seed};
  for (int k = 0; k < cases; ++k) {
    const any_grid<V> g = random_grid<V>(rng);
    skeleton_params p;
    p.robot_radius_half_px = 4;
    p.binarize = random_binarization(rng);
    p.all_occupied = (rng.next() >> 30) == 0;
    pick_origin(rng, g.view(), p.binarize, p.origin_x, p.origin_y);
    // int8 workspaces take a box up to 128 a side: mostly ranges that fit, some that do not.
    const uint32_t most = sizeof(T) == 1 && (rng.next() >> 29) != 0 ? 62u : 400u;
    p.range_px = 1 + static_cast<int32_t>((rng.next() >> 8) % most);
    check_levels<T, V>(("random case " + std::to_string(k)).c_str(), g.view(), p, rng.next());
  }
}

#if TOPOGRID_VARIANT_TESTS_BUNDLED_MAPS
template <typename V>
any_grid<V> bundled_map(const char* name) {
  drawn_grid d(1, 1);
  CHECK_TRUE(load_bundled_map(name, d));
  any_grid<V> g;
  g.width = g.stride = d.width;
  g.height = d.height;
  g.cells.assign(d.cells.begin(), d.cells.end());
  return g;
}

// Each bundled map from its central free pixel: the whole map, a range inside it, step 3', both
// unknown policies, and an int8 workspace's 128-pixel zone.
template <typename V>
void bundled_cases() {
  for (const char* name : kBundledMaps) {
    const any_grid<V> g = bundled_map<V>(name);
    drawn_grid d(1, 1);
    load_bundled_map(name, d);
    int32_t ox = 0, oy = 0;
    CHECK_TRUE(central_free_pixel(d, ox, oy));
    for (int policy = 0; policy < 2; ++policy) {
      skeleton_params p = params_at(ox, oy, g.width + g.height, 4);
      p.binarize = occupancy_grid_binarization(policy ? unknown_policy::occupied : unknown_policy::free);
      check_levels<int16_t, V>(name, g.view(), p, 1u);
      p.range_px = 90;
      check_levels<int16_t, V>(name, g.view(), p, 2u);
      p.range_px = 62;
      check_levels<int8_t, V>(name, g.view(), p, 3u);
      p.all_occupied = true;
      check_levels<int8_t, V>(name, g.view(), p, 4u);
      p.range_px = g.width + g.height;
      check_levels<int16_t, V>(name, g.view(), p, 5u);
    }
  }
}
#endif

}  // namespace

TEST_GROUP(WavefrontVariants){};

TEST(WavefrontVariants, TheLevelAskedForRuns) {
  any_grid<int8_t> g{5, 3, 5, std::vector<int8_t>(15, 0)};
  for (uint8_t l = 0; l < simd_level_count; ++l) {
    const simd_level level = static_cast<simd_level>(l);
    skeleton_params p = params_at(2, 1, 10, 4);
    p.simd = level;
    stale_workspace<int16_t> w(5, 3, 7u);
    if (!simd_available(level)) {
      STATUS_EQUAL(status::bad_argument, wavefront(g.view(), p, w.ws));
      continue;
    }
    STATUS_EQUAL(status::ok, wavefront(g.view(), p, w.ws));
    CHECK_TEXT(w.ws.state().ran[0] == expected_variant(level, detail::wavefront_levels<int16_t, int8_t>()),
               simd_level_name(level));
  }
}

TEST(WavefrontVariants, RandomGridsInt16WorkspaceInt8Cells) {
  random_cases<int16_t, int8_t>(0x5eed0001u, 300);
}

TEST(WavefrontVariants, RandomGridsInt16WorkspaceInt16Cells) {
  random_cases<int16_t, int16_t>(0x5eed0002u, 300);
}

TEST(WavefrontVariants, RandomGridsInt8WorkspaceInt8Cells) {
  random_cases<int8_t, int8_t>(0x5eed0003u, 300);
}

TEST(WavefrontVariants, RandomGridsInt8WorkspaceInt16Cells) {
  random_cases<int8_t, int16_t>(0x5eed0004u, 300);
}

#if TOPOGRID_VARIANT_TESTS_BUNDLED_MAPS
TEST(WavefrontVariants, BundledMapsInt8Cells) {
  bundled_cases<int8_t>();
}

TEST(WavefrontVariants, BundledMapsInt16Cells) {
  bundled_cases<int16_t>();
}
#endif
