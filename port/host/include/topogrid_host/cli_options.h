#ifndef TOPOGRID_HOST_CLI_OPTIONS_H
#define TOPOGRID_HOST_CLI_OPTIONS_H
// The command line (`topogrid --help`; docs/design.md, "The command line and files"), parsed into values, not
// yet into pixels: which unit a length is in depends on the map (metres for a YAML map unless --px), and so
// do the defaults left empty here (pipeline.h resolves them by input kind).
#include <stdint.h>

#include <optional>
#include <string>
#include <vector>

#include "topogrid_host/result.h"
#include "topogrid_host/settings.h"

namespace topogrid_host {

// The command line's settings: the run's (settings.h) and the command's own (the map, the
// outputs, --time, --help, --version).
struct cli_options : run_settings {
  std::string map_path;
  bool simd_given = false;  // --simd was on the command line (it wins over TOPOGRID_SIMD)
  std::string environment_note;  // a line for stderr about the environment (a deprecated variable)
  std::string json_path, svg_path, png_path, vedm_path;  // "" = not written; json "-" = stdout
  std::string nodelink_path, graphml_path;               // the graph for networkx & co (graph_formats.h)
  std::string geojson_path;                              // the Nav2 route graph (route_geojson.h)
  bool geojson_cost = false;                             // --geojson-cost: edges carry "cost"
  bool time = false;
  bool help = false;
  bool version = false;

  bool any_output() const {
    return !json_path.empty() || !svg_path.empty() || !png_path.empty() || !vedm_path.empty() ||
           !nodelink_path.empty() || !graphml_path.empty() || !geojson_path.empty();
  }
};

// Parses argv[1..]: long options as "--opt value" or "--opt=value", the short forms of
// cli_usage(), each option at most once. The error is one line naming the option and the problem.
result<cli_options> parse_cli(const std::vector<std::string>& args);

// The --help text: every option, its short form and the defaults by input kind.
std::string cli_usage();

// "topogrid X.Y.Z" (project(VERSION) of the top CMakeLists.txt), for --version and the outputs.
const char* cli_version();

}  // namespace topogrid_host

#endif
