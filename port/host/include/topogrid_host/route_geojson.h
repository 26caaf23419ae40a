#ifndef TOPOGRID_HOST_ROUTE_GEOJSON_H
#define TOPOGRID_HOST_ROUTE_GEOJSON_H
// The route graph (route_graph.h) as the GeoJSON file the Nav2 Route Server's GeoJSON loader
// reads (docs/ros.md): a FeatureCollection of Point features (nodes) and LineString features
// (directed edges, two per segment). route_geojson.cpp needs the core, the graph module and
// header-only host files (graph_attributes.h, number_text.h, map.h's structs) only, as
// route_graph.cpp: no yaml, png or cairo.
#include <stdint.h>

#include <string>

#include "topogrid_host/route_graph.h"

namespace topogrid_host {

struct route_file_options {
  // Metres per pixel and the map_server origin (x, y) of the lower-left corner; the yaw is not
  // applied (docs/ros.md says why).
  double resolution = 0;
  double origin_x = 0, origin_y = 0;
  int32_t height = 0;   // map rows: row 0 is the top of the image, the world's y grows upwards
  bool cost = false;    // write "cost" (the segment's length in metres) on every edge
  std::string frame = "map";
  std::string generator;  // "topogrid X.Y.Z", a foreign member of the collection when not empty
};

// Node ids 0 .. N-1 (graph vertices first, id = vertex id, then the intermediate nodes in edge
// order); edge ids N + 2s (segment s from its a to its b) and N + 2s + 1 (back). One feature a
// line; ends with a newline.
std::string route_geojson(const route_graph& route, const route_file_options& options);

}  // namespace topogrid_host

#endif
