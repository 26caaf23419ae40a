#ifndef TOPOGRID_HOST_GRAPH_FORMATS_H
#define TOPOGRID_HOST_GRAPH_FORMATS_H
// The graph in the two formats graph tools read, besides the project's own JSON:
//   networkx node-link JSON, with the `edges` key (networkx >= 3.4 writes it so; older
//     versions load it with node_link_graph(data, link="edges"));
//   GraphML (undirected; node ids are the vertex numbers, edge ids "e<n>").
// Both carry the same attributes. Graph: width, height, resolution (YAML maps only),
// origin_x/origin_y (wavefront origin, px), robot_radius_px, pixel_offset (0.5, as in the
// graph JSON), status ("ok" or "truncated"). Nodes: x, y (px), wx, wy (metres, YAML maps only),
// clearance_px, degree. Edges: id, length_px, min_clearance_px, pixel_count. Two vertices can
// be joined by two passages (either side of a pillar), so the graph is a multigraph: the
// node-link edges carry `key` = the edge id.
#include <string>

#include "topogrid_host/cli_options.h"
#include "topogrid_host/map.h"
#include "topogrid_host/pipeline.h"

namespace topogrid_host {

std::string graph_node_link_json(const occupancy_map& map, const pipeline_output& run);
std::string graph_graphml(const occupancy_map& map, const pipeline_output& run);

}  // namespace topogrid_host

#endif
