#ifndef TOPOGRID_HOST_GRAPH_FORMATS_H
#define TOPOGRID_HOST_GRAPH_FORMATS_H
// The graph in the two formats graph tools read, besides the project's own JSON:
//   networkx node-link JSON, with the `edges` key (networkx >= 3.4 writes it so; older
//     versions load it with node_link_graph(data, link="edges"));
//   GraphML (undirected; node ids are the vertex numbers, edge ids "e<n>").
// Both carry the same attributes, with the graph JSON's digits. Graph: width, height; for a
// YAML map resolution (m/px) and map_origin_x/_y/_yaw (the YAML's origin, m and rad);
// wavefront_origin_x_px/_y_px (the robot's pixel, where step 3 starts) and, with a resolution,
// wavefront_origin_wx/_wy (m); robot_radius_px (and _m); weight_unit ("m" or "px");
// pixel_offset (0.5, as in the graph JSON); status ("ok" or "truncated"). Nodes: x, y (px),
// wx, wy (m), clearance_px (and _m), degree. Edges: id, weight (length_m with a resolution,
// else length_px: what networkx's shortest paths add up), length_px (and _m), min_clearance_px
// (and _m), pixel_count, polyline_px and polyline_m (the edge's pixels from source to target,
// as the graph JSON's pixels / wx, wy: a list of [x, y] in node-link, "x,y x,y ..." in GraphML).
// Two vertices can be joined by two passages (either side of a pillar), so the graph is a
// multigraph: the node-link edges carry `key` = the edge id.
#include <string>

#include "topogrid_host/cli_options.h"
#include "topogrid_host/map.h"
#include "topogrid_host/pipeline.h"

namespace topogrid_host {

std::string graph_node_link_json(const occupancy_map& map, const pipeline_output& run);
std::string graph_graphml(const occupancy_map& map, const pipeline_output& run);

}  // namespace topogrid_host

#endif
