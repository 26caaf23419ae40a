// The graph JSON (design.md "The graph JSON").
//
// Coordinates: x = column, y = row, integer values at pixel centres. The graph module's
// skeleton pixels come from the paper's biased Jacobian, which compares a pixel with its
// right and lower neighbours: the skeleton really passes between them, half a pixel right
// of / below the listed pixel. The JSON keeps pixel indices and states this as
// "pixel_offset": 0.5 (add it to x and y for the unbiased position). wx/wy are the world
// coordinates of x/y exactly as given (map_server pixel centres), without the offset.
#include <math.h>

#include <nlohmann/json.hpp>

#include "topogrid_host/outputs.h"
#include "topogrid_host/units.h"

namespace topogrid_host {
namespace {

using json = nlohmann::ordered_json;

const char* keep_name(topogrid::keep_mode k) {
  switch (k) {
    case topogrid::keep_mode::all:
      return "all";
    case topogrid::keep_mode::nearest:
      return "nearest";
    case topogrid::keep_mode::largest:
      return "largest";
  }
  return "nearest";
}

}  // namespace

std::string graph_json(const occupancy_map& map, const cli_options& o, const pipeline_output& run) {
  const bool world = map.has_world();
  json j;
  j["format"] = "topogrid-graph";
  j["version"] = 1;
  j["width"] = map.width;
  j["height"] = map.height;
  j["resolution"] = world ? json(*map.resolution) : json(nullptr);
  j["origin_px"] = {run.params.origin_x, run.params.origin_y};
  j["origin_default"] = run.origin_was_default;  // true: the free pixel nearest the centre
  if (world) {
    const world_point w = map.pixel_to_world(run.params.origin_x, run.params.origin_y);
    j["origin_world"] = {w.x, w.y};
  }
  json params;
  params["robot_radius_px"] = run.params.robot_radius_half_px / 2.0;
  params["range_px"] = run.params.range_px;
  params["egvg_px"] =
      run.params.egvg_distance_half_px ? json(run.params.egvg_distance_half_px / 2.0) : json(nullptr);
  params["wavefront"] = !run.params.all_occupied;
  params["unknown"] = o.unknown == topogrid::unknown_policy::free ? "free" : "occupied";
  params["keep"] = keep_name(o.keep);
  params["leaves"] = o.leaves == topogrid::leaf_rule::robot ? "robot" : "paper";
  params["merge"] = o.merge;
  params["median"] = o.median ? json(o.median) : json(nullptr);
  params["smooth"] = o.smooth ? json(o.smooth) : json(nullptr);
  j["params"] = params;
  j["map"] = {{"file", o.map_path},
              {"mode", map_mode_name(map.interpretation.mode)},
              {"negate", map.interpretation.negate},
              {"occupied_thresh", map.interpretation.occupied_thresh},
              {"free_thresh", map.interpretation.free_thresh}};
  j["pixel_offset"] = 0.5;
  j["skeleton"] = {{"reached", run.ws.reached},
                   {"seeds", run.ws.seeds},
                   {"edge_pixels", run.ws.edges},
                   {"components", run.graph.skeleton_components},
                   {"kept_pixels", run.graph.kept_pixels}};
  j["graph"] = {{"components", run.graph.components}, {"cycles", run.graph.cycles}};
  j["status"] = run.truncated ? "truncated" : "ok";

  json vertices = json::array();
  for (size_t i = 0; i < run.vertices.size(); ++i) {
    const topogrid::graph_vertex& v = run.vertices[i];
    json jv = {{"id", i},
               {"x", q4_to_px(v.x_q4)},
               {"y", q4_to_px(v.y_q4)},
               {"clearance_px", sqrt(static_cast<double>(v.clearance2))},
               {"degree", v.degree}};
    if (world) {
      const world_point w = map.pixel_to_world(q4_to_px(v.x_q4), q4_to_px(v.y_q4));
      jv["wx"] = w.x;
      jv["wy"] = w.y;
    }
    vertices.push_back(jv);
  }
  j["vertices"] = vertices;

  json edges = json::array();
  for (size_t i = 0; i < run.edges.size(); ++i) {
    const topogrid::graph_edge& e = run.edges[i];
    json pixels = json::array();
    json wx = json::array(), wy = json::array();
    for (uint32_t k = 0; k < e.pixel_count; ++k) {
      const topogrid::graph_pixel& p = run.pixels[e.first_pixel + k];
      pixels.push_back({p.x, p.y});
      if (world) {
        const world_point w = map.pixel_to_world(p.x, p.y);
        wx.push_back(w.x);
        wy.push_back(w.y);
      }
    }
    json je = {{"id", i},
               {"a", e.a},
               {"b", e.b},
               {"length_px", q4_to_px(e.length_q4)},
               {"min_clearance_px", sqrt(static_cast<double>(e.min_clearance2))},
               {"pixels", pixels}};
    if (world) {  // world coordinates of `pixels`, element by element
      je["wx"] = wx;
      je["wy"] = wy;
    }
    edges.push_back(je);
  }
  j["edges"] = edges;
  return j.dump(1) + "\n";
}

std::string vedm_dump(const pipeline_output& run) {
  const topogrid::workspace<int16_t>& ws = run.ws;
  std::string out = "TGVEDM1\n" + std::to_string(ws.width) + " " + std::to_string(ws.height) + "\n";
  const size_t header = out.size();
  out.resize(header + static_cast<size_t>(ws.width) * static_cast<size_t>(ws.height) * 4u);
  char* p = &out[header];
  auto put = [&p](int16_t v) {
    const uint16_t u = static_cast<uint16_t>(v);
    *p++ = static_cast<char>(u & 0xFF);
    *p++ = static_cast<char>(u >> 8);
  };
  const int16_t none = topogrid::coord_traits<int16_t>::none;
  for (int32_t y = 0; y < ws.height; ++y) {
    for (int32_t x = 0; x < ws.width; ++x) {
      // Cells outside the zone box are stale: only pixels with a vector get one.
      const bool has = ws.has_vector(x, y);
      put(has ? ws.at(x, y).dx : none);
      put(has ? ws.at(x, y).dy : none);
    }
  }
  return out;
}

}  // namespace topogrid_host
