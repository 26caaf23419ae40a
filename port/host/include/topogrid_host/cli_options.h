#ifndef TOPOGRID_HOST_CLI_OPTIONS_H
#define TOPOGRID_HOST_CLI_OPTIONS_H
// The command line of design.md ("The command line"), parsed into values, not yet into pixels:
// which unit a length is in depends on the map (metres for a YAML map unless --px).
#include <stdint.h>

#include <optional>
#include <string>
#include <vector>

#include "topogrid/graph.h"
#include "topogrid/grid.h"
#include "topogrid_host/result.h"

namespace topogrid_host {

struct point2 {
  double x, y;
};

struct cli_options {
  std::string map_path;
  std::optional<double> robot_radius;  // D, in the map's length unit
  std::optional<double> range;         // r
  std::optional<double> egvg;          // L
  bool lengths_in_px = false;          // --px
  std::optional<point2> origin_px;     // --origin (integers)
  std::optional<point2> origin_world;  // --origin-world (metres)
  bool all_occupied = false;
  topogrid::unknown_policy unknown = topogrid::unknown_policy::free;
  int median = 0;  // 0 = off, otherwise 3 or 5
  int smooth = 0;
  topogrid::keep_mode keep = topogrid::keep_mode::nearest;
  std::string json_path, svg_path, png_path, vedm_path;  // "" = not written; json "-" = stdout
  std::string nodelink_path, graphml_path;               // the graph for networkx & co (graph_formats.h)
  bool time = false;
  uint64_t max_memory_bytes = 0;  // --max-memory; 0 = the default (default_max_memory_bytes)
  bool help = false;
};

// Parses argv[1..]. The error is one line naming the option and the problem.
result<cli_options> parse_cli(const std::vector<std::string>& args);

const char* cli_usage();

}  // namespace topogrid_host

#endif
