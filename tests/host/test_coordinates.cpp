// Coordinates: world <-> pixel as map_server, and a known feature at a known world position.

#include <math.h>
#include <stdint.h>

#include <charconv>
#include <memory>
#include <string>

#include "host_fixture.h"
#include "number_text.h"
#include "run_helpers.h"

// CppUTest last: its leak-checking macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace topogrid_host;
using host_test::scratch_dir;

TEST_GROUP(Coordinates) {
  scratch_dir dir;
};

TEST(Coordinates, PixelCentresFollowMapServer) {
  occupancy_map m;
  m.width = 40;
  m.height = 30;
  m.resolution = 0.1;
  m.origin_x = -1.0;
  m.origin_y = -2.0;
  // Top-left pixel: x = -1 + 0.5 * 0.1, y = -2 + (30 - 0 - 0.5) * 0.1.
  world_point w = m.pixel_to_world(0, 0);
  DOUBLES_EQUAL(-0.95, w.x, 1e-12);
  DOUBLES_EQUAL(0.95, w.y, 1e-12);
  // Bottom-right pixel.
  w = m.pixel_to_world(39, 29);
  DOUBLES_EQUAL(2.95, w.x, 1e-12);
  DOUBLES_EQUAL(-1.95, w.y, 1e-12);
  int64_t col = 0, row = 0;
  CHECK(m.world_to_pixel(2.95, -1.95, col, row));
  LONGS_EQUAL(39, col);
  LONGS_EQUAL(29, row);
  CHECK(m.world_to_pixel(-1.01, 0.0, col, row));  // left of the origin: column -1, not 0
  LONGS_EQUAL(-1, col);
}

TEST(Coordinates, CrossingOfTwoCorridorsComesOutAtItsWorldPosition) {
  // A 61 x 61 map, walls everywhere except a horizontal corridor (rows 25..35) and a vertical
  // one (columns 25..35), closed at the border. The crossing is centred on pixel (30, 30):
  // world x = -1 + 30.5 * 0.1 = 2.05, y = -2 + (61 - 30 - 0.5) * 0.1 = 1.05.
  const int n = 61;
  std::vector<unsigned char> g(n * n, 0);
  for (int y = 1; y < n - 1; ++y)
    for (int x = 1; x < n - 1; ++x)
      if ((y >= 25 && y <= 35) || (x >= 25 && x <= 35)) g[static_cast<size_t>(y * n + x)] = 254;
  dir.write("cross.pgm", host_test::pgm_bytes(n, n, g));
  const std::string yaml =
      dir.write("cross.yaml", host_test::yaml_text("cross.pgm", "", "0.1", "[-1.0, -2.0, 0.0]"));
  std::string error;
  const nlohmann::json j = host_test::run_to_json({yaml, "--robot-radius", "0.2", "--keep", "all"}, error);
  STRCMP_EQUAL("", error.c_str());
  STRCMP_EQUAL("", host_test::validate_graph_json(j).c_str());
  // The vertex nearest the crossing lies on it (within a pixel and the half-pixel bias).
  double best = 1e9, bx = 0, by = 0;
  for (const auto& v : j["vertices"]) {
    const double d = hypot(v["wx"].get<double>() - 2.05, v["wy"].get<double>() - 1.05);
    if (d < best) {
      best = d;
      bx = v["wx"];
      by = v["wy"];
    }
  }
  CHECK_TRUE_TEXT(best <= 0.15,
                  ("nearest vertex at " + std::to_string(bx) + ", " + std::to_string(by)).c_str());
  // And the world coordinates are those of x, y, to the JSON's 3 decimals at 0.1 m/px.
  const auto& v0 = j["vertices"][0];
  DOUBLES_EQUAL(-1.0 + (v0["x"].get<double>() + 0.5) * 0.1, v0["wx"].get<double>(), 0.0005 + 1e-12);
  DOUBLES_EQUAL(-2.0 + (61 - v0["y"].get<double>() - 0.5) * 0.1, v0["wy"].get<double>(), 0.0005 + 1e-12);
}

TEST(Coordinates, OriginWorldSelectsThePixelContainingThePoint) {
  const int n = 20;
  dir.write("room.pgm", host_test::pgm_bytes(n, n, std::vector<unsigned char>(n * n, 254)));
  const std::string yaml =
      dir.write("room.yaml", host_test::yaml_text("room.pgm", "", "0.5", "[10.0, 20.0, 0.0]"));
  std::string error;
  // (13.2, 21.9): column floor(3.2 / 0.5) = 6, row 19 - floor(1.9 / 0.5) = 16.
  const nlohmann::json j =
      host_test::run_to_json({yaml, "--robot-radius", "1", "--origin-world", "13.2,21.9"}, error);
  STRCMP_EQUAL("", error.c_str());
  LONGS_EQUAL(6, j["origin_px"][0].get<int>());
  LONGS_EQUAL(16, j["origin_px"][1].get<int>());
  CHECK_FALSE(j["origin_default"].get<bool>());
}

TEST(Coordinates, LengthsRoundUpToTheNextHalfPixel) {
  LONGS_EQUAL(10, length_to_half_px(0.25 / 0.05));  // 5.000000000000001 px stays 5 px
  LONGS_EQUAL(5, length_to_half_px(2.3));           // 2.3 px -> 2.5 px
  LONGS_EQUAL(4, length_to_half_px(2.0));
}

// The JSON writer's integer shortcuts (port/host/src/number_text.h) print what to_chars and
// put_fixed print, for every value a graph can hold in the ranges tested.
TEST(Coordinates, FastNumberTextEqualsPutFixed) {
  for (uint32_t v = 0; v < 100000; ++v) {
    char fast[8], slow[8];
    char* end = topogrid_host::put_digits(fast, v);
    char* want = std::to_chars(slow, slow + sizeof slow, v).ptr;
    CHECK_TRUE(std::string(fast, static_cast<size_t>(end - fast)) ==
               std::string(slow, static_cast<size_t>(want - slow)));
  }
  auto q4_same = [](int64_t q4) {
    std::string fast, slow;
    topogrid_host::put_q4(fast, q4);
    topogrid_host::put_fixed(slow, static_cast<double>(q4) / 16.0, topogrid_host::q4_decimals);
    return fast == slow;
  };
  for (int64_t q4 = -70000; q4 <= 70000; ++q4) CHECK_TRUE(q4_same(q4));
  for (const int64_t q4 : {int64_t(INT32_MIN), int64_t(INT32_MAX), int64_t(UINT32_MAX), int64_t(1) << 36})
    CHECK_TRUE(q4_same(q4));
  auto roots = std::make_unique<topogrid_host::root_texts>();
  for (uint32_t pass = 0; pass < 2; ++pass) {  // the second pass reads the remembered texts
    for (uint32_t sq = 0; sq < 300000; sq += 7) {
      std::string fast, slow;
      roots->put(fast, sq);
      topogrid_host::put_fixed(slow, sqrt(static_cast<double>(sq)), topogrid_host::root_decimals);
      CHECK_TRUE(fast == slow);
    }
  }
  std::string top;
  roots->put(top, UINT32_MAX);
  STRCMP_EQUAL("65536", top.c_str());
}
