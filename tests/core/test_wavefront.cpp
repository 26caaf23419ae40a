// Step 3: what the wavefront reaches, and what it refuses.
#include <CppUTest/TestHarness.h>

#include "drawn_grid.h"
#include "status_equal.h"

using namespace topogrid;
using namespace topogrid_test;

namespace {

bool reached(const workspace<int16_t>& ws, int32_t x, int32_t y) {
  return (ws.flags_at(x, y) & flag::reached) != 0;
}
bool seeded(const workspace<int16_t>& ws, int32_t x, int32_t y) {
  return (ws.flags_at(x, y) & flag::seed) != 0;
}

status run_wavefront(const drawn_grid& g, const skeleton_params& p, owned_workspace<int16_t>& w) {
  return wavefront(g.view(), p, w.ws);
}

}  // namespace

TEST_GROUP(Wavefront){};

TEST(Wavefront, StopsAtAClosedWall) {
  drawn_grid g(60, 40);
  g.box(10, 10, 30, 30);
  owned_workspace<int16_t> w(g.width, g.height);
  STATUS_EQUAL(status::ok, run_wavefront(g, params_at(20, 20, 100, 4), w));
  CHECK_TRUE(reached(w.ws, 11, 11));
  CHECK_TRUE(reached(w.ws, 29, 29));
  CHECK_FALSE(reached(w.ws, 9, 20));
  CHECK_FALSE(reached(w.ws, 45, 20));
  LONGS_EQUAL(19 * 19, static_cast<long>(w.ws.reached()));
  // Every wall pixel is a seed, and nothing outside it (the corners come in as 8-neighbours).
  LONGS_EQUAL(4 * 20, static_cast<long>(w.ws.seeds()));
  CHECK_TRUE(seeded(w.ws, 10, 10));
}

TEST(Wavefront, DoesNotSlipBetweenDiagonallyTouchingWallPixels) {
  // A wall drawn as a diagonal staircase: 8-connected, so closed for a 4-connected wavefront.
  drawn_grid g(40, 40);
  for (int32_t i = 0; i < 40; ++i) g.at(i, 39 - i) = kWall;
  owned_workspace<int16_t> w(g.width, g.height);
  STATUS_EQUAL(status::ok, run_wavefront(g, params_at(5, 5, 100, 4), w));
  CHECK_TRUE(reached(w.ws, 10, 10));
  CHECK_FALSE(reached(w.ws, 30, 30));
  CHECK_FALSE(reached(w.ws, 39, 39));
  for (int32_t y = 0; y < 40; ++y)
    for (int32_t x = 0; x < 40; ++x)
      if (x + y > 39) CHECK_FALSE(reached(w.ws, x, y));
}

TEST(Wavefront, LeaksThroughAOnePixelCrack) {
  drawn_grid g(60, 30);
  g.rect(30, 0, 30, 29, kWall);
  owned_workspace<int16_t> closed(g.width, g.height);
  STATUS_EQUAL(status::ok, run_wavefront(g, params_at(10, 15, 100, 4), closed));
  CHECK_FALSE(reached(closed.ws, 40, 15));
  g.at(30, 22) = kFree;
  owned_workspace<int16_t> open(g.width, g.height);
  STATUS_EQUAL(status::ok, run_wavefront(g, params_at(10, 15, 100, 4), open));
  CHECK_TRUE(reached(open.ws, 30, 22));
  CHECK_TRUE(reached(open.ws, 40, 15));
  CHECK_TRUE(reached(open.ws, 59, 0));  // the wavefront goes round corners once through
}

TEST(Wavefront, RespectsTheEuclideanRange) {
  drawn_grid g(101, 101);
  owned_workspace<int16_t> w(g.width, g.height);
  const int32_t r = 30;
  STATUS_EQUAL(status::ok, run_wavefront(g, params_at(50, 50, r, 4), w));
  long inside = 0;
  for (int32_t y = 0; y < 101; ++y)
    for (int32_t x = 0; x < 101; ++x) {
      const int32_t d2 = (x - 50) * (x - 50) + (y - 50) * (y - 50);
      CHECK_EQUAL(d2 <= r * r, reached(w.ws, x, y));
      inside += d2 <= r * r;
    }
  LONGS_EQUAL(inside, static_cast<long>(w.ws.reached()));
  LONGS_EQUAL(0, static_cast<long>(w.ws.seeds()));  // open space: no seed at all
  CHECK_TRUE(reached(w.ws, 80, 50));              // exactly on the circle: included
  CHECK_FALSE(reached(w.ws, 81, 50));
}

TEST(Wavefront, WorksFromCornerAndBorderOrigins) {
  drawn_grid g(30, 20);
  g.rect(15, 0, 15, 14, kWall);
  const int32_t origins[][2] = {{0, 0}, {29, 0}, {0, 19}, {29, 19}, {7, 0}, {0, 10}, {29, 10}, {20, 19}};
  for (const auto& o : origins) {
    owned_workspace<int16_t> w(g.width, g.height);
    STATUS_EQUAL(status::ok, run_wavefront(g, params_at(o[0], o[1], 100, 4), w));
    // The wall leaves a gap at the bottom: everything free is reachable from everywhere.
    LONGS_EQUAL(30 * 20 - 15, static_cast<long>(w.ws.reached()));
    LONGS_EQUAL(15, static_cast<long>(w.ws.seeds()));
    CHECK_TRUE(reached(w.ws, o[0], o[1]));
  }
}

TEST(Wavefront, ReachedZoneIsTheFourConnectedComponentInsideTheDisk) {
  // Against a plain flood fill written independently, on random obstacle fields, from the
  // centre and (every other trial) from a random pixel, borders included; the seeds must be
  // exactly the occupied 8-neighbours of the reached pixels.
  lcg rng = {12345};
  for (int trial = 0; trial < 200; ++trial) {
    drawn_grid g(48, 40);
    g.scatter(rng, 40 + 20 * (trial % 5));
    const bool centre = trial % 2 == 0;
    const int32_t ox = centre ? 24 : static_cast<int32_t>(rng.next() >> 8) % 48;
    const int32_t oy = centre ? 20 : static_cast<int32_t>(rng.next() >> 8) % 40;
    const int32_t r = 3 + trial % 40;
    g.at(ox, oy) = kFree;
    owned_workspace<int16_t> w(g.width, g.height);
    STATUS_EQUAL(status::ok, run_wavefront(g, params_at(ox, oy, r, 4), w));
    std::vector<char> mark(g.cells.size(), 0);
    std::vector<int32_t> stack = {oy * g.width + ox};
    mark[static_cast<size_t>(stack[0])] = 1;
    while (!stack.empty()) {
      const int32_t i = stack.back();
      stack.pop_back();
      const int32_t x = i % g.width, y = i / g.width;
      const int32_t nb[4][2] = {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}};
      for (const auto& n : nb) {
        if (n[0] < 0 || n[1] < 0 || n[0] >= g.width || n[1] >= g.height) continue;
        const int32_t j = n[1] * g.width + n[0];
        const int32_t d2 = (n[0] - ox) * (n[0] - ox) + (n[1] - oy) * (n[1] - oy);
        if (mark[static_cast<size_t>(j)] || g.cells[static_cast<size_t>(j)] != kFree || d2 > r * r) continue;
        mark[static_cast<size_t>(j)] = 1;
        stack.push_back(j);
      }
    }
    long seeds = 0;
    for (int32_t y = 0; y < g.height; ++y)
      for (int32_t x = 0; x < g.width; ++x) {
        CHECK_EQUAL(mark[static_cast<size_t>(y * g.width + x)] != 0, reached(w.ws, x, y));
        bool next_to_zone = false;
        for (int32_t j = y - 1; j <= y + 1; ++j)
          for (int32_t i = x - 1; i <= x + 1; ++i)
            next_to_zone |= i >= 0 && j >= 0 && i < g.width && j < g.height &&
                            mark[static_cast<size_t>(j * g.width + i)] != 0;
        const bool seed = next_to_zone && g.cells[static_cast<size_t>(y * g.width + x)] != kFree;
        CHECK_EQUAL(seed, seeded(w.ws, x, y));
        seeds += seed;
      }
    LONGS_EQUAL(seeds, static_cast<long>(w.ws.seeds()));
  }
}

TEST(Wavefront, RejectsBadArguments) {
  drawn_grid g(20, 20);
  g.at(3, 3) = kWall;
  owned_workspace<int16_t> w(g.width, g.height);
  STATUS_EQUAL(status::origin_outside, run_wavefront(g, params_at(20, 5, 10, 4), w));
  STATUS_EQUAL(status::origin_outside, run_wavefront(g, params_at(-1, 5, 10, 4), w));
  STATUS_EQUAL(status::origin_occupied, run_wavefront(g, params_at(3, 3, 10, 4), w));
  STATUS_EQUAL(status::bad_range, run_wavefront(g, params_at(5, 5, 0, 4), w));
  STATUS_EQUAL(status::bad_robot_radius, run_wavefront(g, params_at(5, 5, 10, 1), w));
  STATUS_EQUAL(status::bad_robot_radius, run_wavefront(g, params_at(5, 5, 10, 0), w));
  drawn_grid other(21, 20);
  STATUS_EQUAL(status::bad_size, run_wavefront(other, params_at(5, 5, 10, 4), w));
  std::vector<cell<int16_t>> small(399);
  workspace<int16_t> ws;
  STATUS_EQUAL(status::buffer_too_small, workspace_init(ws, small.data(), small.size(), 20, 20));
  STATUS_EQUAL(status::bad_size, workspace_init(ws, small.data(), small.size(), 0, 20));
  STATUS_EQUAL(status::bad_argument, vector_distance_map(ws));
  owned_workspace<int16_t> fresh(g.width, g.height);
  STATUS_EQUAL(status::not_ready, vector_distance_map(fresh.ws));
  STATUS_EQUAL(status::not_ready, edge_test(fresh.ws, params_at(5, 5, 10, 4)));
  STRCMP_EQUAL("origin_occupied", status_name(status::origin_occupied));
}
