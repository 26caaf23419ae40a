// The Nav2 route of a run and its GeoJSON (outputs.h): route_graph.cpp and route_geojson.cpp
// fed from the pipeline's output and the map's frame.
#include "topogrid_host/outputs.h"
#include "topogrid_host/route_geojson.h"

namespace topogrid_host {

route_graph run_route(const pipeline_output& run) {
  return build_route(run.ws, run.vertices, run.edges, run.pixels, run.params.robot_radius_half_px);
}

std::string run_route_geojson(const occupancy_map& map, const route_graph& route, bool cost) {
  route_file_options o;
  o.resolution = map.resolution.value_or(0);
  o.origin_x = map.origin_x;
  o.origin_y = map.origin_y;
  o.height = map.height;
  o.cost = cost;
  o.generator = cli_version();
  return route_geojson(route, o);
}

std::string geojson_map_problem(const occupancy_map& map) {
  if (map.has_world()) return "";
  return "--geojson needs a map with a resolution (a map_server YAML): a plain image has no metres "
         "(see docs/ros.md)";
}

std::string geojson_route_problem(const route_graph& route) {
  // The Route Server refuses a file without nodes or without edges (docs/ros.md).
  if (!route.segments.empty()) return "";
  return "--geojson: the graph has no edges, and the Nav2 Route Server refuses a route graph without edges "
         "(nothing written)";
}

}  // namespace topogrid_host
