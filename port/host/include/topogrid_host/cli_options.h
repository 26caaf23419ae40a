#ifndef TOPOGRID_HOST_CLI_OPTIONS_H
#define TOPOGRID_HOST_CLI_OPTIONS_H
// The command line (`topogrid --help`; docs/design.md, "The command line and files"), parsed into values, not
// yet into pixels: which unit a length is in depends on the map (metres for a YAML map unless --px), and so
// do the defaults left empty here (pipeline.h resolves them by input kind).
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
  std::optional<double> range;         // r; none: the whole map (YAML) or min(w, h) px (plain image)
  std::optional<double> egvg;          // L
  bool lengths_in_px = false;          // --px
  std::optional<point2> origin_px;     // --origin (integers)
  std::optional<point2> origin_world;  // --origin-world (metres)
  bool all_occupied = false;
  std::optional<topogrid::unknown_policy> unknown;  // none: occupied (YAML) or free (plain image)
  int median = 0;                                   // 0 = off, otherwise 3 or 5
  int smooth = 0;
  topogrid::keep_mode keep = topogrid::keep_mode::nearest;
  topogrid::leaf_rule leaves = topogrid::leaf_rule::robot;  // --leaves robot|paper
  // --merge / --no-merge; none: merge with the robot rule (a degree-2 vertex is no place a robot
  // picks), not with the paper's, so that --leaves paper alone gives the paper's graph.
  std::optional<bool> merge;
  bool merging() const { return merge ? *merge : leaves == topogrid::leaf_rule::robot; }
  std::string json_path, svg_path, png_path, vedm_path;  // "" = not written; json "-" = stdout
  std::string nodelink_path, graphml_path;               // the graph for networkx & co (graph_formats.h)
  bool time = false;
  uint64_t max_memory_bytes = 0;  // --max-memory; 0 = the default (default_max_memory_bytes)
  bool help = false;
  bool version = false;

  bool any_output() const {
    return !json_path.empty() || !svg_path.empty() || !png_path.empty() || !vedm_path.empty() ||
           !nodelink_path.empty() || !graphml_path.empty();
  }
};

// Parses argv[1..]: long options as "--opt value" or "--opt=value", the short forms of
// cli_usage(), each option at most once. The error is one line naming the option and the problem.
result<cli_options> parse_cli(const std::vector<std::string>& args);

// The --help text: every option, its short form and the defaults by input kind.
std::string cli_usage();

// The names of the choices, as --unknown, --keep and --leaves take them and the JSON and the
// Python package print them: one table, so that a name read back is the name written.
const char* unknown_policy_name(topogrid::unknown_policy u);
const char* keep_mode_name(topogrid::keep_mode k);
const char* leaf_rule_name(topogrid::leaf_rule l);

// "topogrid 0.1.0" (the project version), for --version and the outputs.
const char* cli_version();

}  // namespace topogrid_host

#endif
