// topogrid on a host: read a ROS map_server map (YAML + PGM/PNG) with the host port's reader,
// run the core and the graph module on storage from std::vector, print the graph with world
// coordinates.
//
//   example_host MAP.yaml [ROBOT_RADIUS_M]     (default robot radius 0.2 m)
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <vector>

#include "topogrid/graph.h"
#include "topogrid/steps.h"
#include "topogrid_host/map.h"
#include "topogrid_host/pipeline.h"  // default_origin

int main(int argc, char** argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s MAP.yaml [ROBOT_RADIUS_M]\n", argv[0]);
    return 2;
  }
  const topogrid_host::result<topogrid_host::occupancy_map> read = topogrid_host::read_yaml_map(argv[1]);
  if (!read.ok()) {
    fprintf(stderr, "%s\n", read.error.c_str());
    return 1;
  }
  const topogrid_host::occupancy_map& map = read.value;
  const double radius_m = argc > 2 ? atof(argv[2]) : 0.2;

  // The library works in pixels: D in half pixels (rounded up). The origin is the free pixel
  // nearest the map centre where the robot fits (the `topogrid` command's default); a robot
  // passes its own pose instead: map.world_to_pixel gives the pixel.
  topogrid::skeleton_params params;
  params.robot_radius_half_px = static_cast<uint32_t>(ceil(2.0 * radius_m / *map.resolution));
  params.range_px = map.width < map.height ? map.width : map.height;
  params.binarize = topogrid::occupancy_grid_binarization(topogrid::unknown_policy::free);
  const int32_t half_side = static_cast<int32_t>((params.robot_radius_half_px + 1) / 2);
  if (!topogrid_host::default_origin(map.cells, map.width, map.height, params.binarize, half_side,
                                     params.origin_x, params.origin_y)) {
    fprintf(stderr, "%s: no free pixel\n", argv[1]);
    return 1;
  }
  topogrid::grid_view<int8_t> grid;
  grid.cells = map.cells.data();
  grid.width = map.width;
  grid.height = map.height;

  std::vector<topogrid::cell<int16_t>> storage(map.cells.size());
  topogrid::workspace<int16_t> ws;
  topogrid::status s = topogrid::workspace_init(ws, storage.data(), storage.size(), map.width, map.height);
  if (s == topogrid::status::ok) s = topogrid::extract_skeleton(grid, params, ws);
  if (s != topogrid::status::ok) {
    fprintf(stderr, "%s: %s (origin %d,%d)\n", argv[1], topogrid::status_name(s), params.origin_x,
            params.origin_y);
    return 1;
  }

  // Pools no skeleton of this size can fill, carved from one buffer.
  const topogrid::graph_pool_sizes sizes = topogrid::graph_pool_sizes_for_skeleton(ws.edges());
  std::vector<uint64_t> pool_buffer((topogrid::graph_pool_bytes(sizes) + 7u) / 8u);
  topogrid::graph_pools pools;
  s = topogrid::carve_graph_pools(pool_buffer.data(), pool_buffer.size() * 8u, sizes, pools);
  topogrid::graph_result g;
  topogrid::graph_params gp;  // the robot leaf rule judges dead ends by step 5's D (in ws)
  if (s == topogrid::status::ok) s = topogrid::build_graph(ws, gp, pools, g);
  if (s != topogrid::status::ok) {
    fprintf(stderr, "%s: graph: %s\n", argv[1], topogrid::status_name(s));
    return 1;
  }

  printf("%s: %dx%d px at %.3f m/px, robot radius %.2f m, origin pixel %d,%d\n", argv[1], map.width,
         map.height, *map.resolution, radius_m, params.origin_x, params.origin_y);
  printf("graph: %u vertices, %u edges, %u cycles\n", g.vertex_count, g.edge_count, g.cycles);
  const double q4 = topogrid::graph_q4_one;
  for (uint32_t i = 0; i < g.vertex_count; ++i) {
    const topogrid::graph_vertex& v = pools.vertices[i];
    const topogrid_host::world_point w = map.pixel_to_world(v.x_q4 / q4, v.y_q4 / q4);
    printf("vertex %u: (%.2f, %.2f) m, clearance %.2f m, degree %u\n", i, w.x, w.y,
           sqrt(static_cast<double>(v.clearance2)) * *map.resolution, v.degree);
  }
  for (uint32_t i = 0; i < g.edge_count; ++i) {
    const topogrid::graph_edge& e = pools.edges[i];
    printf("edge %u: %u - %u, length %.2f m, narrowest %.2f m\n", i, e.a, e.b,
           e.length_q4 / q4 * *map.resolution, sqrt(static_cast<double>(e.min_clearance2)) * *map.resolution);
  }
  return 0;
}
