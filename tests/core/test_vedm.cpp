// Step 4 against an exact Euclidean distance transform (floating point is fine in tests).
//
// Danielsson's 8SSEDT is exact at a pixel when its nearest seed's Voronoi cell holds an
// 8-connected path from the seed to the pixel; elsewhere it may err. The tests measure the
// fraction of exact pixels and the largest error, check every error above the paper's 0.076 px
// against that condition, and print the numbers.
#include <CppUTest/TestHarness.h>
#include <math.h>
#include <stdio.h>

#include <algorithm>
#include <deque>

#include "drawn_grid.h"
#include "pgm_fixture.h"
#include "status_equal.h"
#include "vedm_pairs_model.h"

using namespace topogrid;
using namespace topogrid_test;

namespace {

// Exact squared EDT to the seeds (Felzenszwalb-Huttenlocher lower envelope, two 1-D passes).
std::vector<double> exact_edt2(const workspace<int16_t>& ws) {
  const int32_t w = ws.width(), h = ws.height();
  const double inf = 1e20;
  std::vector<double> f(static_cast<size_t>(w) * h), out(f.size());
  for (int32_t y = 0; y < h; ++y)
    for (int32_t x = 0; x < w; ++x)
      f[static_cast<size_t>(y) * w + x] = (ws.flags_at(x, y) & flag::seed) ? 0.0 : inf;
  auto pass = [&](std::vector<double>& data, int32_t n, int32_t count, int32_t step, int32_t line_step) {
    std::vector<double> line(n), d(n), z(n + 1);
    std::vector<int32_t> v(n);
    for (int32_t l = 0; l < count; ++l) {
      for (int32_t i = 0; i < n; ++i)
        line[i] = data[static_cast<size_t>(l) * line_step + static_cast<size_t>(i) * step];
      int32_t k = 0;
      v[0] = 0;
      z[0] = -inf;
      z[1] = inf;
      for (int32_t q = 1; q < n; ++q) {
        auto meet = [&](int32_t a) { return ((line[q] + q * q) - (line[a] + a * a)) / (2.0 * q - 2.0 * a); };
        double s = meet(v[k]);
        while (s <= z[k]) s = meet(v[--k]);
        ++k;
        v[k] = q;
        z[k] = s;
        z[k + 1] = inf;
      }
      k = 0;
      for (int32_t q = 0; q < n; ++q) {
        while (z[k + 1] < q) ++k;
        d[q] = (q - v[k]) * (q - v[k]) + line[v[k]];
      }
      for (int32_t i = 0; i < n; ++i)
        data[static_cast<size_t>(l) * line_step + static_cast<size_t>(i) * step] = d[i];
    }
  };
  pass(f, h, w, w, 1);  // columns
  pass(f, w, h, 1, w);  // rows
  out = f;
  return out;
}

// True when some seed at the exact distance of (px, py) reaches it by an 8-connected path
// inside its own Voronoi cell (the pixels for which that seed is at their exact distance).
bool cell_path_exists(const workspace<int16_t>& ws, const std::vector<double>& d2, int32_t px, int32_t py) {
  const int32_t w = ws.width(), h = ws.height();
  const double target = d2[static_cast<size_t>(py) * w + px];
  const int32_t reach = static_cast<int32_t>(sqrt(target)) + 1;
  for (int32_t sy = std::max(0, py - reach); sy <= std::min(h - 1, py + reach); ++sy)
    for (int32_t sx = std::max(0, px - reach); sx <= std::min(w - 1, px + reach); ++sx) {
      if (!(ws.flags_at(sx, sy) & flag::seed)) continue;
      if ((sx - px) * (sx - px) + (sy - py) * (sy - py) != static_cast<int32_t>(target)) continue;
      std::vector<char> seen(static_cast<size_t>(w) * h, 0);
      std::deque<std::pair<int32_t, int32_t>> q = {{sx, sy}};
      seen[static_cast<size_t>(sy) * w + sx] = 1;
      while (!q.empty()) {
        auto [x, y] = q.front();
        q.pop_front();
        if (x == px && y == py) return true;
        for (int32_t dy = -1; dy <= 1; ++dy)
          for (int32_t dx = -1; dx <= 1; ++dx) {
            const int32_t nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= w || ny >= h || seen[static_cast<size_t>(ny) * w + nx]) continue;
            const int32_t m2 = (nx - sx) * (nx - sx) + (ny - sy) * (ny - sy);
            if (m2 != static_cast<int32_t>(d2[static_cast<size_t>(ny) * w + nx])) continue;
            seen[static_cast<size_t>(ny) * w + nx] = 1;
            q.push_back({nx, ny});
          }
      }
    }
  return false;
}

struct accuracy {
  long pixels = 0, exact = 0, above_bound = 0, above_bound_with_path = 0;
  double max_error = 0.0, max_error_with_path = 0.0;
};

constexpr double kPaperBound = 0.076;

void measure(const workspace<int16_t>& ws, accuracy& acc) {
  const std::vector<double> d2 = exact_edt2(ws);
  for (int32_t y = 0; y < ws.height(); ++y)
    for (int32_t x = 0; x < ws.width(); ++x) {
      if (!(ws.flags_at(x, y) & flag::reached)) continue;
      const cell<int16_t>& c = ws.at(x, y);
      const double got2 = static_cast<double>(c.dx) * c.dx + static_cast<double>(c.dy) * c.dy;
      const double want2 = d2[static_cast<size_t>(y) * ws.width() + x];
      ++acc.pixels;
      if (got2 == want2) {
        ++acc.exact;
        continue;
      }
      const double err = sqrt(got2) - sqrt(want2);
      CHECK_TRUE(err > 0.0);  // a vector always points to a real seed: never shorter than exact
      acc.max_error = std::max(acc.max_error, err);
      if (err > kPaperBound) {
        ++acc.above_bound;
        if (cell_path_exists(ws, d2, x, y)) {
          ++acc.above_bound_with_path;
          acc.max_error_with_path = std::max(acc.max_error_with_path, err);
        }
      }
    }
}

void report(const char* what, const accuracy& a) {
  printf(
      "\n  vEDM %s: %ld px, %.5f%% exact, max error %.4f px; %ld px above %.3f px, of which %ld where the "
      "seed's Voronoi cell has a path to the pixel\n",
      what, a.pixels, 100.0 * static_cast<double>(a.exact) / static_cast<double>(a.pixels), a.max_error,
      a.above_bound, kPaperBound, a.above_bound_with_path);
}

skeleton_params whole_grid(const drawn_grid& g) {
  skeleton_params p = params_at(g.width / 2, g.height / 2, g.width + g.height, 4);
  p.all_occupied = true;  // step 3': the exact EDT is then over the whole image
  return p;
}

}  // namespace

TEST_GROUP(Vedm){};

TEST(Vedm, SeedsAreZeroAndUnreachedHaveNoVector) {
  drawn_grid g(30, 30);
  g.box(5, 5, 20, 20);
  owned_workspace<int16_t> w(g.width, g.height);
  STATUS_EQUAL(status::ok, wavefront(g.view(), params_at(10, 10, 100, 4), w.ws));
  STATUS_EQUAL(status::ok, vector_distance_map(w.ws));
  LONGS_EQUAL(0, w.ws.at(5, 5).dx);
  LONGS_EQUAL(0, w.ws.at(5, 5).dy);
  LONGS_EQUAL(coord_traits<int16_t>::none, w.ws.at(25, 25).dx);
  LONGS_EQUAL(-1, w.ws.at(6, 10).dx);  // next to the left wall
  LONGS_EQUAL(0, w.ws.at(6, 10).dy);
  LONGS_EQUAL(0, w.ws.at(12, 19).dx);  // next to the bottom wall
  LONGS_EQUAL(1, w.ws.at(12, 19).dy);
}

TEST(Vedm, EveryVectorPointsToASeed) {
  lcg rng = {99};
  for (int trial = 0; trial < 100; ++trial) {
    drawn_grid g(40, 30);
    g.scatter(rng, 30);
    g.at(20, 15) = kFree;
    owned_workspace<int16_t> w(g.width, g.height);
    STATUS_EQUAL(status::ok, wavefront(g.view(), params_at(20, 15, 18, 4), w.ws));
    STATUS_EQUAL(status::ok, vector_distance_map(w.ws));
    for (int32_t y = 0; y < g.height; ++y)
      for (int32_t x = 0; x < g.width; ++x) {
        if (!(w.ws.flags_at(x, y) & flag::reached)) continue;
        const cell<int16_t>& c = w.ws.at(x, y);
        if (w.ws.seeds() == 0) {
          LONGS_EQUAL(coord_traits<int16_t>::none, c.dx);
          continue;
        }
        CHECK_TRUE(w.ws.flags_at(x + c.dx, y + c.dy) & flag::seed);
      }
  }
}

TEST(Vedm, MatchesExactEdtOnThousandRandomGrids) {
  // Half the grids are cluttered (random pixels occupied), half sparse (a few seeds far apart,
  // where Voronoi cells get thin and Danielsson's propagation can miss).
  accuracy acc;
  lcg rng = {2024};
  auto next = [&rng]() { return rng.next(); };
  for (int trial = 0; trial < 1000; ++trial) {
    const bool sparse = trial % 2 == 1;
    const int32_t w = sparse ? 64 + trial % 65 : 16 + trial % 33,
                  h = sparse ? 48 + (trial * 7) % 81 : 12 + (trial * 7) % 29;
    drawn_grid g(w, h);
    if (sparse) {
      for (int s = 0, n = 2 + trial % 12; s < n; ++s)
        g.at(static_cast<int32_t>(next() >> 8) % w, static_cast<int32_t>(next() >> 8) % h) = kWall;
    } else {
      g.scatter(rng, 2 + trial % 40);  // density out of 256
    }
    g.at(w / 2, h / 2) = kWall;  // at least one seed
    owned_workspace<int16_t> ws(w, h);
    STATUS_EQUAL(status::ok, extract_skeleton(g.view(), whole_grid(g), ws.ws));
    measure(ws.ws, acc);
  }
  report("on 1000 random grids", acc);
  CHECK_TRUE(acc.pixels > 3000000);
  CHECK_TRUE(static_cast<double>(acc.exact) / static_cast<double>(acc.pixels) > 0.99);
  LONGS_EQUAL(0, acc.above_bound_with_path);  // above the bound only where Danielsson may err
}

TEST(Vedm, MatchesExactEdtOnRealMaps) {
  for (const char* name : {"aws_small_house", "tb3_world", "nav2_depot", "intel_lab"}) {
    drawn_grid g(1, 1);
    CHECK_TRUE(load_bundled_map(name, g));
    owned_workspace<int16_t> ws(g.width, g.height);
    STATUS_EQUAL(status::ok, extract_skeleton(g.view(), whole_grid(g), ws.ws));
    accuracy acc;
    measure(ws.ws, acc);
    report(name, acc);
    CHECK_TRUE(static_cast<double>(acc.exact) / static_cast<double>(acc.pixels) > 0.999);
    LONGS_EQUAL(0, acc.above_bound_with_path);
  }
}

// The paper's use case, a local grid around the robot with a sensor range: 128 x 128 crops of
// the bundled maps, random free origins, r = 20, 40 and 60. Where the zone is concave at the range
// circle one pair of passes leaves pixels without a vector (tests/fuzz/README.md, finding 1);
// step 4 must give every reached pixel one, pointing to a seed. (The exact EDT is not the
// reference here: vectors follow the zone, so a seed behind the range circle is not theirs.)
TEST(Vedm, EveryReachedPixelGetsAVectorOnLocalGrids) {
  lcg rng = {15};
  long runs = 0, runs_needing_repeat = 0, pixels_repeat_gave = 0;
  for (const char* name : kBundledMaps) {
    drawn_grid map(1, 1);
    CHECK_TRUE(load_bundled_map(name, map));
    for (int trial = 0; trial < 400; ++trial) {
      const int32_t side = 128;
      const int32_t x0 = static_cast<int32_t>(rng.next() >> 8) % std::max(1, map.width - side);
      const int32_t y0 = static_cast<int32_t>(rng.next() >> 8) % std::max(1, map.height - side);
      drawn_grid g(side, side, kUnknown);
      for (int32_t y = 0; y < side && y0 + y < map.height; ++y)
        for (int32_t x = 0; x < side && x0 + x < map.width; ++x) g.at(x, y) = map.at(x0 + x, y0 + y);
      const int32_t ox = static_cast<int32_t>(rng.next() >> 8) % side;
      const int32_t oy = static_cast<int32_t>(rng.next() >> 8) % side;
      if (g.at(ox, oy) != kFree) continue;
      owned_workspace<int16_t> w(side, side);
      LONGS_EQUAL(0,
                  static_cast<int>(wavefront(g.view(), params_at(ox, oy, 20 + 20 * (trial % 3), 4), w.ws)));
      std::vector<uint8_t> classes;
      for (int32_t y = 0; y < side; ++y)
        for (int32_t x = 0; x < side; ++x) classes.push_back(w.ws.flags_at(x, y));
      const long left = pairs_needed(classes, side, side).left_by_one_pair;
      LONGS_EQUAL(0, static_cast<int>(vector_distance_map(w.ws)));
      ++runs;
      if (w.ws.seeds() == 0) continue;
      runs_needing_repeat += left > 0;
      pixels_repeat_gave += left;
      for (int32_t y = 0; y < side; ++y)
        for (int32_t x = 0; x < side; ++x) {
          if (!(w.ws.flags_at(x, y) & flag::reached)) continue;
          CHECK_TRUE(w.ws.has_vector(x, y));
          const cell<int16_t>& c = w.ws.at(x, y);
          CHECK_TRUE(w.ws.flags_at(x + c.dx, y + c.dy) & flag::seed);
        }
    }
  }
  printf("\n  %ld local runs, %ld needed a repeated pair (%ld pixels given a vector by it)\n", runs,
         runs_needing_repeat, pixels_repeat_gave);
  CHECK_TRUE(runs > 1000);
  CHECK_TRUE(runs_needing_repeat > 0);  // the repeat is exercised
}
