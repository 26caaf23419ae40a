#ifndef TOPOGRID_HOST_ROUTE_GRAPH_H
#define TOPOGRID_HOST_ROUTE_GRAPH_H
// The graph as a route a robot follows in straight lines (docs/ros.md): every graph edge becomes
// a chain of straight segments through intermediate nodes placed on its pixel chain, each
// segment keeping the robot's clearance along its whole length, checked against the distance
// map (the workspace's vectors), not assumed from the chain. The Nav2 Route Server's GeoJSON
// (route_geojson.cpp) is written from it.
//
// Depends on the core and the graph module only (no yaml, png or cairo), so that the web page's
// WebAssembly build can compile it with route_geojson.cpp as they are.
//
// The clearance rule. A point's clearance is its distance to the nearest obstacle pixel's
// centre, as the distance map and the graph's clearance_px measure it: dx^2 + dy^2 of the
// pixel's vector. A segment is accepted when every pixel it touches (the pixels whose squares,
// grown by 1/1000 px on each side, the segment meets: a supercover of the line) has a vector
// and a squared clearance of at least D^2, or at least the smallest squared clearance of the
// chain pixels the segment replaces when that is less than D^2 (a passage narrower than the
// robot that the graph kept: the straight line may not make it narrower still). Two
// consecutive points of the chain are always joined (nothing lies between them).
#include <stdint.h>

#include <vector>

#include "topogrid/graph.h"
#include "topogrid/workspace.h"
#include "topogrid_host/route_raster.h"  // for_each_touched_pixel: the pixels a segment touches

namespace topogrid_host {

constexpr uint32_t route_no_vertex = 0xFFFFFFFFu;

struct route_node {
  double x = 0, y = 0;                // pixel position (integers at pixel centres, as the graph JSON)
  uint32_t vertex = route_no_vertex;  // the graph vertex, or route_no_vertex for an intermediate node
  uint32_t edge = route_no_vertex;    // an intermediate node: the graph edge it lies on
  uint32_t degree = 0;                // segments at the node (a graph vertex: its degree)
  uint32_t clearance2 = 0;            // squared clearance (px^2): the vertex's, or the pixel's
};

struct route_segment {
  uint32_t a = 0, b = 0;     // route node ids, in the graph edge's direction (from its a to its b)
  uint32_t edge = 0;         // the graph edge
  double length_px = 0;      // straight length
  uint32_t min_clearance2 = 0;  // the smallest squared clearance of the pixels it touches
  bool within_d = false;     // min_clearance2 >= D^2
};

struct route_graph {
  std::vector<route_node> nodes;  // graph vertices first (node id = vertex id), then intermediates
  std::vector<route_segment> segments;
  uint32_t below_d = 0;  // segments whose clearance is under D (on graph edges narrower than 2D)
};

// Builds the route of a graph: its vertices, edges and edge pixels (pipeline.h's run), the
// workspace it was built from, and D in half pixels (skeleton_params::robot_radius_half_px).
route_graph build_route(const topogrid::workspace<int16_t>& ws, const std::vector<topogrid::graph_vertex>& vertices,
                        const std::vector<topogrid::graph_edge>& edges,
                        const std::vector<topogrid::graph_pixel>& pixels, uint32_t robot_radius_half_px);

}  // namespace topogrid_host

#endif
