#ifndef TOPOGRID_HOST_OUTPUTS_H
#define TOPOGRID_HOST_OUTPUTS_H
// What `topogrid` writes: the graph JSON and the vEDM dump (docs/design.md, "The command line and files"),
// and the pictures (SVG with an embedded PNG raster, and PNG).
#include <string>
#include <vector>

#include "topogrid_host/cli_options.h"
#include "topogrid_host/map.h"
#include "topogrid_host/pipeline.h"
#include "topogrid_host/route_graph.h"

namespace topogrid_host {

// "The graph JSON" of docs/design.md, version 2, plus: "generator", "origin_default", "defaults",
// "map" (with the YAML's own origin), "pixel_offset" and "skeleton" counts. One header member
// per line, then one vertex or edge per line; ends with a newline. Numbers are rounded as the
// README's "Outputs" says.
std::string graph_json(const occupancy_map& map, const cli_options& options, const pipeline_output& run);

// The settings the tool chose by input kind rather than the user: "origin", "range", "unknown".
std::vector<std::string> defaulted_settings(const pipeline_output& run);

// The stderr lines of a run, without the "topogrid: " prefix: the defaults chosen (one line),
// then one line per warning (a yaw not applied, a truncated or empty graph, a robot larger
// than every free region, no output requested).
std::vector<std::string> run_notes(const occupancy_map& map, const cli_options& options,
                                   const pipeline_output& run);

// "TGVEDM1\n", "W H\n", then W*H little-endian int16 pairs (dx, dy), row-major;
// (-32768, -32768) where no vector was computed.
std::string vedm_dump(const pipeline_output& run);

// The picture as RGB pixels, `scale` picture pixels per map pixel: map in grey, reached zone
// tinted, seeds, skeleton pixels, graph edges, vertices coloured by degree, origin marked; rows
// from map_height on hold the legend (every colour, with counts) and a scale bar in metres.
struct picture {
  int32_t width = 0, height = 0, scale = 1;
  int32_t map_height = 0;  // rows of the map area; the legend is below it
  std::vector<uint8_t> rgb;
};
// The whole picture (cairo, antialiased); the SVG draws the same with the graph as vectors.
// With a route (--geojson), its straight segments and intermediate nodes are drawn over the
// graph and listed in the legend.
picture render_png_picture(const occupancy_map& map, const pipeline_output& run, const route_graph* route = nullptr);
std::string svg_picture(const occupancy_map& map, const pipeline_output& run, const route_graph* route = nullptr);

// The Nav2 route of a run (route_graph.h) and its GeoJSON file (route_geojson.h), for a map
// with a resolution: the frame is the map's, the generator the command line's.
route_graph run_route(const pipeline_output& run);
std::string run_route_geojson(const occupancy_map& map, const route_graph& route, bool cost);
// Why there is no GeoJSON to write, in the command line's words after "MAP: " ("" when there is
// one): a map without a resolution has no metres (known before the run); a route without
// segments is refused by the Route Server (known after it). The web page says the same.
std::string geojson_map_problem(const occupancy_map& map);
std::string geojson_route_problem(const route_graph& route);

// The colour of a vertex of a given degree (the dots and the legend).
struct rgb8 {
  uint8_t r, g, b;
};
rgb8 degree_colour(uint32_t degree);

}  // namespace topogrid_host

#endif
