// The Nav2 route (route_graph.h, route_geojson.h) and --geojson: the pixels a segment touches,
// the clearance every segment keeps, stable ids, and the refusals (no resolution, no edges,
// outputs that clash). tests/host/nav2_route_check.py checks the files against the loader's rules.
#include <math.h>

#include <nlohmann/json.hpp>
#include <set>

#include "cli_run.h"
#include "topogrid_host/map.h"
#include "topogrid_host/outputs.h"
#include "topogrid_host/pipeline.h"
#include "topogrid_host/route_graph.h"

// CppUTest last: its leak-checking macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace topogrid_host;
using host_test::cli_result;
using host_test::run_cli;

namespace {

std::set<std::pair<int32_t, int32_t>> touched(double x0, double y0, double x1, double y1) {
  std::set<std::pair<int32_t, int32_t>> s;
  for_each_touched_pixel(x0, y0, x1, y1, [&](int32_t x, int32_t y) { s.insert({x, y}); });
  return s;
}

// A 0.05 m/px YAML map of a corridor 16 px wide bent round a quarter circle (a curved passage).
std::string curved_corridor(const host_test::scratch_dir& dir) {
  const int w = 140, h = 140;
  std::vector<unsigned char> px(size_t(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double r = hypot(x - 10.0, y - 10.0);
      if (r >= 100 && r <= 116 && x >= 10 && y >= 10) px[size_t(y) * w + size_t(x)] = 254;
    }
  dir.write("bend.pgm", host_test::pgm_bytes(w, h, px));
  return dir.write("bend.yaml", host_test::yaml_text("bend.pgm", "", "0.05", "[-1.0, 2.0, 0.0]"));
}

void check_refused(const cli_result& r, const std::string& problem, int code) {
  LONGS_EQUAL_TEXT(code, r.exit_code, r.err.c_str());
  CHECK_TRUE_TEXT(r.err.find(problem) != std::string::npos, r.err.c_str());
  LONGS_EQUAL(1, r.err_lines());
}

}  // namespace

TEST_GROUP(Route) {
  host_test::scratch_dir dir;
};

TEST(Route, TouchedPixelsAreTheSupercover) {
  using S = std::set<std::pair<int32_t, int32_t>>;
  CHECK((touched(0, 0, 3, 0) == S{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  CHECK((touched(0, 0, 0, 2) == S{{0, 0}, {0, 1}, {0, 2}}));
  // Through a pixel corner: the two pixels beside it are touched too.
  CHECK((touched(0, 0, 1, 1) == S{{0, 0}, {1, 0}, {0, 1}, {1, 1}}));
  CHECK((touched(2, 1, 0, 0) == S{{0, 0}, {1, 0}, {1, 1}, {2, 1}}));
}

TEST(Route, EverySegmentKeepsTheClearanceOnACurvedCorridor) {
  const std::string yaml = curved_corridor(dir);
  const result<occupancy_map> m = read_map(yaml);
  CHECK_TRUE(m.ok());
  cli_options o;
  o.map_path = yaml;
  o.robot_radius = 0.2;  // 4 px: the corridor is 16 px wide
  o.keep = topogrid::keep_mode::all;
  const result<pipeline_output> r = run_pipeline(m.value, o);
  CHECK_TRUE_TEXT(r.ok(), r.error.c_str());
  CHECK(!r.value.edges.empty());
  const route_graph g = run_route(r.value);
  CHECK(g.segments.size() >= r.value.edges.size() + 3);  // a quarter circle is no straight line
  LONGS_EQUAL(0, g.below_d);
  const int64_t d_half = r.value.params.robot_radius_half_px;
  for (const route_segment& s : g.segments) {
    const route_node& a = g.nodes[s.a];
    const route_node& b = g.nodes[s.b];
    for_each_touched_pixel(a.x, a.y, b.x, b.y, [&](int32_t x, int32_t y) {
      CHECK(r.value.ws.has_vector(x, y));
      const int64_t dx = r.value.ws.at(x, y).dx, dy = r.value.ws.at(x, y).dy;
      CHECK(4 * (dx * dx + dy * dy) >= d_half * d_half);
    });
  }
  // Graph vertices keep their own nodes (ids = vertex ids), intermediate ones lie on chains.
  for (uint32_t v = 0; v < r.value.vertices.size(); ++v) LONGS_EQUAL(v, g.nodes[v].vertex);
  for (size_t n = r.value.vertices.size(); n < g.nodes.size(); ++n) {
    CHECK(g.nodes[n].vertex == route_no_vertex);
    LONGS_EQUAL(2, g.nodes[n].degree);
  }
  // The same input gives the same file.
  const std::string once = run_route_geojson(m.value, g, false);
  CHECK(once == run_route_geojson(m.value, run_route(r.value), false));
  const nlohmann::json doc = nlohmann::json::parse(once);
  LONGS_EQUAL(g.nodes.size() + 2 * g.segments.size(), doc["features"].size());
}

TEST(Route, RefusedWithoutAResolution) {
  const std::string pgm = dir.write("m.pgm", host_test::pgm_bytes(40, 40, std::vector<unsigned char>(1600, 254)));
  check_refused(run_cli({pgm, "-r", "3", "--geojson", dir.file("r.geojson")}), "--geojson needs a map with a resolution", 1);
  CHECK((dir.files() == std::vector<std::string>{"m.pgm"}));
}

TEST(Route, RefusedWithoutEdgesAndNothingWritten) {
  const std::string yaml = curved_corridor(dir);
  const cli_result r = run_cli({yaml, "-r", "1.0", "--geojson", dir.file("r.geojson"), "-o", dir.file("g.json")});
  LONGS_EQUAL_TEXT(1, r.exit_code, r.err.c_str());
  CHECK_TRUE_TEXT(r.err.find("refuses a route graph without edges") != std::string::npos, r.err.c_str());
  CHECK((dir.files() == std::vector<std::string>{"bend.pgm", "bend.yaml"}));
}

TEST(Route, TheUsualOutputRules) {
  const std::string yaml = curved_corridor(dir);
  check_refused(run_cli({yaml, "-r", "0.2", "--geojson", dir.file("x"), "--json", dir.file("x")}),
                "--json and --geojson name the same file", 1);
  check_refused(run_cli({yaml, "-r", "0.2", "--geojson", dir.file("no/such/folder/r.geojson")}),
                "r.geojson", 1);
  check_refused(run_cli({yaml, "-r", "0.2", "--geojson", yaml}), "is the input file", 1);
  check_refused(run_cli({yaml, "-r", "0.2", "--geojson-cost"}), "--geojson-cost needs --geojson FILE", 2);
  CHECK((dir.files() == std::vector<std::string>{"bend.pgm", "bend.yaml"}));
}
