#ifndef TOPOGRID_HOST_GRAPH_ATTRIBUTES_H
#define TOPOGRID_HOST_GRAPH_ATTRIBUTES_H
// The graph's attributes, listed once: each vertex and edge attribute's name, its value and the
// digits it is written with. Every writer reads them from here: the graph JSON (graph_json.cpp),
// node-link JSON and GraphML (graph_formats.cpp) and the Nav2 route GeoJSON (route_geojson.cpp),
// each in its own order, so that a name or a rounding changed here changes in every file.
// No yaml, png or cairo: the route writer that includes it builds for WebAssembly too.
#include <math.h>
#include <stdint.h>

#include <string>

#include "number_text.h"
#include "topogrid/graph.h"
#include "topogrid_host/map.h"
#include "topogrid_host/units.h"

namespace topogrid_host {

// How a value is written: an integer, 1/16 px exactly (q4_decimals), a square root to 1/100 px
// (root_decimals), metres to the decimals that resolve 1/16 px (metre_decimals).
enum class attr_digits : uint8_t { integer, q4, root, metres };

struct attr_info {
  const char* name;
  attr_digits digits;
  bool world_only;  // written only for a map with a resolution
};

// A vertex's attributes.
enum class vertex_attr : uint8_t { x, y, wx, wy, clearance_px, clearance_m, degree, count_ };
constexpr attr_info vertex_attrs[] = {
    {"x", attr_digits::q4, false},
    {"y", attr_digits::q4, false},
    {"wx", attr_digits::metres, true},  // world position of (x, y), metres
    {"wy", attr_digits::metres, true},
    {"clearance_px", attr_digits::root, false},  // distance to the nearest seed
    {"clearance_m", attr_digits::metres, true},
    {"degree", attr_digits::integer, false},  // edge ends at the vertex
};
static_assert(sizeof vertex_attrs / sizeof vertex_attrs[0] == size_t(vertex_attr::count_), "one entry each");

// An edge's attributes (numbers; the pixel lists are written by each format in its own way).
enum class edge_attr : uint8_t {
  length_px,
  length_m,
  min_clearance_px,
  min_clearance_m,
  pixel_count,
  weight,  // what networkx's shortest paths add: length_m with a resolution, else length_px
  count_
};
constexpr attr_info edge_attrs[] = {
    {"length_px", attr_digits::q4, false},
    {"length_m", attr_digits::metres, true},
    {"min_clearance_px", attr_digits::root, false},  // the narrowest point of the passage
    {"min_clearance_m", attr_digits::metres, true},
    {"pixel_count", attr_digits::integer, false},
    {"weight", attr_digits::q4, false},  // metres (attr_digits::metres) with a resolution
};
static_assert(sizeof edge_attrs / sizeof edge_attrs[0] == size_t(edge_attr::count_), "one entry each");

// The names of the pixel lists: the graph JSON's "pixels" with "wx", "wy" beside it; the
// node-link and GraphML "polyline_px" and "polyline_m".
constexpr const char* edge_pixels_name = "pixels";
constexpr const char* edge_polyline_px_name = "polyline_px";
constexpr const char* edge_polyline_m_name = "polyline_m";

// The Nav2 route's own names (route_geojson.cpp), beside the vertex and edge attributes it
// shares (degree, clearance_m; length_m, min_clearance_m): a node's graph vertex and whether it
// is an intermediate node on a graph edge's chain, a segment's graph edge, its clearance
// against the robot's, its cost.
constexpr const char* route_vertex_name = "graph_vertex";
constexpr const char* route_intermediate_name = "intermediate";
constexpr const char* route_edge_name = "graph_edge";
constexpr const char* route_within_d_name = "keeps_robot_clearance";

inline const attr_info& info(vertex_attr a) {
  return vertex_attrs[size_t(a)];
}
inline const attr_info& info(edge_attr a) {
  return edge_attrs[size_t(a)];
}

// The world frame of the values: none for a plain image (resolution 0).
struct attr_frame {
  double resolution = 0;  // m/px; 0: no world frame
  int metre_decimals = 0;
  // map.pixel_to_world of a pixel position (x, y), metres.
  double origin_x = 0, origin_y = 0;
  int32_t height = 0;
  bool world() const { return resolution > 0; }
  double world_x(double x) const { return origin_x + (x + 0.5) * resolution; }
  double world_y(double y) const { return origin_y + (height - y - 0.5) * resolution; }
};

// The frame of a map: its resolution and YAML origin (x, y; the yaw is not applied).
inline attr_frame frame_of(const occupancy_map& map) {
  attr_frame f;
  f.height = map.height;
  if (map.has_world()) {
    f.resolution = *map.resolution;
    f.metre_decimals = metre_decimals(f.resolution);
    f.origin_x = map.origin_x;
    f.origin_y = map.origin_y;
  }
  return f;
}

inline double vertex_value(vertex_attr a, const topogrid::graph_vertex& v, const attr_frame& f) {
  switch (a) {
    case vertex_attr::x:
      return q4_to_px(v.x_q4);
    case vertex_attr::y:
      return q4_to_px(v.y_q4);
    case vertex_attr::wx:
      return f.world_x(q4_to_px(v.x_q4));
    case vertex_attr::wy:
      return f.world_y(q4_to_px(v.y_q4));
    case vertex_attr::clearance_px:
      return sqrt(static_cast<double>(v.clearance2));
    case vertex_attr::clearance_m:
      return sqrt(static_cast<double>(v.clearance2)) * f.resolution;
    case vertex_attr::degree:
    case vertex_attr::count_:
      break;
  }
  return v.degree;
}

inline double edge_value(edge_attr a, const topogrid::graph_edge& e, const attr_frame& f) {
  switch (a) {
    case edge_attr::length_px:
      return q4_to_px(e.length_q4);
    case edge_attr::length_m:
      return q4_to_px(e.length_q4) * f.resolution;
    case edge_attr::min_clearance_px:
      return sqrt(static_cast<double>(e.min_clearance2));
    case edge_attr::min_clearance_m:
      return sqrt(static_cast<double>(e.min_clearance2)) * f.resolution;
    case edge_attr::weight:
      return f.world() ? q4_to_px(e.length_q4) * f.resolution : q4_to_px(e.length_q4);
    case edge_attr::pixel_count:
    case edge_attr::count_:
      break;
  }
  return e.pixel_count;
}

// The decimals of a value written with `d` (-1: an integer).
inline int attr_decimals(attr_digits d, const attr_frame& f) {
  switch (d) {
    case attr_digits::q4:
      return q4_decimals;
    case attr_digits::root:
      return root_decimals;
    case attr_digits::metres:
      return f.metre_decimals;
    case attr_digits::integer:
      break;
  }
  return -1;
}

// The digits an edge attribute is written with on this frame (weight follows its unit).
inline attr_digits edge_digits(edge_attr a, const attr_frame& f) {
  return a == edge_attr::weight && f.world() ? attr_digits::metres : info(a).digits;
}

}  // namespace topogrid_host

#endif
