#ifndef TOPOGRID_TESTS_HOST_RUN_HELPERS_H
#define TOPOGRID_TESTS_HOST_RUN_HELPERS_H
// Running the pipeline in process (as the command does) and checking the graph JSON.
#include <math.h>

#include <nlohmann/json.hpp>

#include "topogrid_host/cli_options.h"
#include "topogrid_host/map.h"
#include "topogrid_host/outputs.h"
#include "topogrid_host/pipeline.h"

namespace host_test {

// The JSON `topogrid MAP args...` would write, or "" with the error in `error`.
inline nlohmann::json run_to_json(const std::vector<std::string>& args, std::string& error) {
  using namespace topogrid_host;
  const result<cli_options> o = parse_cli(args);
  if (!o.ok()) {
    error = o.error;
    return nullptr;
  }
  const result<occupancy_map> m = read_map(o.value.map_path);
  if (!m.ok()) {
    error = m.error;
    return nullptr;
  }
  const result<pipeline_output> r = run_pipeline(m.value, o.value);
  if (!r.ok()) {
    error = r.error;
    return nullptr;
  }
  return nlohmann::json::parse(graph_json(m.value, o.value, r.value));
}

// Checks the graph JSON against the format of docs/design.md ("The graph JSON"); returns "" or the
// first problem. Every edge's polyline must start within 1.5 px (Chebyshev) of vertex a's centre and
// end within 1.5 px of b's.
inline std::string validate_graph_json(const nlohmann::json& j) {
  if (j.value("format", "") != "topogrid-graph" || j.value("version", 0) != 2) return "format/version";
  const auto& vs = j.at("vertices");
  const auto& es = j.at("edges");
  // Version 2: metre twins beside every pixel length when the map has a resolution, rounded
  // to the metre_decimals of the resolution (at most half a unit of the last digit off).
  const bool world = !j.at("resolution").is_null();
  const double res = world ? j["resolution"].get<double>() : 1.0;
  auto metre_twin_ok = [&](const nlohmann::json& o, const char* px_key, const char* m_key) {
    if (!world) return !o.contains(m_key);
    return o.contains(m_key) &&
           fabs(o[m_key].get<double>() - o[px_key].get<double>() * res) <= 0.0005 + 0.005 * res;
  };
  if (!metre_twin_ok(j.at("params"), "robot_radius_px", "robot_radius_m")) return "robot_radius_m";
  if (world && !j.at("map").contains("origin")) return "the map's YAML origin is missing";
  for (const auto& v : vs)
    if (!metre_twin_ok(v, "clearance_px", "clearance_m")) return "vertex clearance_m";
  for (const auto& e : es)
    if (!metre_twin_ok(e, "length_px", "length_m") ||
        !metre_twin_ok(e, "min_clearance_px", "min_clearance_m"))
      return "edge length_m / min_clearance_m";
  std::vector<int> degree(vs.size(), 0);
  for (size_t i = 0; i < vs.size(); ++i)
    if (vs[i].at("id").get<size_t>() != i) return "vertex ids are not 0..n-1";
  const int w = j.at("width"), h = j.at("height");
  for (size_t i = 0; i < es.size(); ++i) {
    const auto& e = es[i];
    if (e.at("id").get<size_t>() != i) return "edge ids are not 0..m-1";
    const size_t a = e.at("a"), b = e.at("b");
    if (a >= vs.size() || b >= vs.size()) return "edge " + std::to_string(i) + " names a missing vertex";
    if (a == b) return "edge " + std::to_string(i) + " is a self loop";
    ++degree[a];
    ++degree[b];
    const auto& px = e.at("pixels");
    if (px.empty()) continue;
    for (size_t k = 0; k < px.size(); ++k) {
      const int x = px[k][0], y = px[k][1];
      if (x < 0 || y < 0 || x >= w || y >= h) return "edge " + std::to_string(i) + " leaves the grid";
      if (k == 0) continue;
      const int dx = abs(x - px[k - 1][0].get<int>()), dy = abs(y - px[k - 1][1].get<int>());
      if (dx > 1 || dy > 1 || (dx == 0 && dy == 0))
        return "edge " + std::to_string(i) + " pixels not 8-chained";
    }
    // Ordered from a to b: the first pixel is nearer a (or as near), the last nearer b.
    auto dist = [&](const nlohmann::json& p, size_t v) {
      return hypot(p[0].get<double>() - vs[v]["x"].get<double>(),
                   p[1].get<double>() - vs[v]["y"].get<double>());
    };
    if (dist(px.front(), a) > dist(px.front(), b) + 1e-9 && dist(px.back(), b) > dist(px.back(), a) + 1e-9)
      return "edge " + std::to_string(i) + " pixels run from b to a";
    auto chebyshev = [&](const nlohmann::json& p, size_t v) {
      return fmax(fabs(p[0].get<double>() - vs[v]["x"].get<double>()),
                  fabs(p[1].get<double>() - vs[v]["y"].get<double>()));
    };
    if (chebyshev(px.front(), a) > 1.5 + 1e-9 || chebyshev(px.back(), b) > 1.5 + 1e-9)
      return "edge " + std::to_string(i) + " polyline ends more than 1.5 px from its vertices";
  }
  for (size_t v = 0; v < vs.size(); ++v)
    if (vs[v].at("degree").get<int>() != degree[v])
      return "vertex " + std::to_string(v) + " degree differs from its edges";
  return "";
}

}  // namespace host_test

#endif
