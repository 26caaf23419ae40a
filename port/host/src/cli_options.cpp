#include "topogrid_host/cli_options.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>

#include <set>

#include "topogrid_host/numbers.h"

namespace topogrid_host {
namespace {

struct usage_error {
  std::string what;
};

// The whole text must be a finite decimal number.
double parse_number(const std::string& option, const std::string& text) {
  if (text.empty()) throw usage_error{option + ": missing number"};
  double v = 0;
  if (!parse_decimal(text, v)) throw usage_error{option + ": '" + text + "' is not a number"};
  return v;
}

point2 parse_pair(const std::string& option, const std::string& text) {
  const size_t comma = text.find(',');
  if (comma == std::string::npos) throw usage_error{option + ": expected X,Y, got '" + text + "'"};
  return {parse_number(option, text.substr(0, comma)), parse_number(option, text.substr(comma + 1))};
}

int parse_kernel(const std::string& option, const std::string& text) {
  const double k = parse_number(option, text);
  if (k != 3 && k != 5) throw usage_error{option + ": kernel size must be 3 or 5, got '" + text + "'"};
  return static_cast<int>(k);
}

double parse_length(const std::string& option, const std::string& text) {
  const double v = parse_number(option, text);
  if (v < 0) throw usage_error{option + ": negative length " + text};
  return v;
}

}  // namespace

const char* cli_usage() {
  return "usage: topogrid MAP.yaml|MAP.pgm|MAP.png [options]\n"
         "Lengths are in metres for a YAML map and in pixels for a plain image (--px: pixels always).\n"
         "  --robot-radius R      robot radius D (required; rounded up to the next half pixel)\n"
         "  --px                  lengths in pixels even with a YAML map\n"
         "  --origin X,Y          wavefront origin in pixels (default: the free pixel nearest the centre)\n"
         "  --origin-world X,Y    the same in map coordinates (metres), for a YAML map\n"
         "  --range R             Euclidean range r (default: min(width, height) pixels)\n"
         "  --egvg L              Extended GVG distance L (default: plain GVG)\n"
         "  --all-occupied        step 3': every occupied pixel is a seed\n"
         "  --unknown free|occupied   how unknown cells count (default free)\n"
         "  --median K  --smooth K    step 1 filters, K = 3 or 5\n"
         "  --keep nearest|largest|all  skeleton components kept (default nearest)\n"
         "  --json FILE           the graph ('-' for stdout)\n"
         "  --svg FILE  --png FILE    pictures of the map, skeleton and graph\n"
         "  --nodelink FILE       the graph as networkx node-link JSON\n"
         "  --graphml FILE        the graph as GraphML\n"
         "  --dump-vedm FILE      the vector field\n"
         "  --time                per-step timings (microseconds) on stderr\n"
         "  --max-memory SIZE     refuse a run that needs more (bytes, or 800M, 2G; default half the RAM)\n";
}

result<cli_options> parse_cli(const std::vector<std::string>& args) {
  cli_options o;
  std::set<std::string> seen;
  try {
    for (size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      if (a.compare(0, 2, "--") == 0 && !seen.insert(a).second) throw usage_error{a + ": given twice"};
      auto value = [&]() -> const std::string& {
        if (i + 1 >= args.size()) throw usage_error{a + ": missing value"};
        return args[++i];
      };
      auto file_value = [&]() -> const std::string& {
        if (value().empty()) throw usage_error{a + ": empty file name"};
        return args[i];
      };
      if (a == "-h" || a == "--help") {
        o.help = true;
      } else if (a == "--robot-radius") {
        o.robot_radius = parse_length(a, value());
      } else if (a == "--px") {
        o.lengths_in_px = true;
      } else if (a == "--origin") {
        const point2 p = parse_pair(a, value());
        if (p.x != floor(p.x) || p.y != floor(p.y))
          throw usage_error{a + ": pixel coordinates must be integers"};
        o.origin_px = p;
      } else if (a == "--origin-world") {
        o.origin_world = parse_pair(a, value());
      } else if (a == "--range") {
        o.range = parse_length(a, value());
      } else if (a == "--egvg") {
        o.egvg = parse_length(a, value());
      } else if (a == "--all-occupied") {
        o.all_occupied = true;
      } else if (a == "--unknown") {
        const std::string& v = value();
        if (v == "free")
          o.unknown = topogrid::unknown_policy::free;
        else if (v == "occupied")
          o.unknown = topogrid::unknown_policy::occupied;
        else
          throw usage_error{a + ": expected free or occupied, got '" + v + "'"};
      } else if (a == "--median") {
        o.median = parse_kernel(a, value());
      } else if (a == "--smooth") {
        o.smooth = parse_kernel(a, value());
      } else if (a == "--keep") {
        const std::string& v = value();
        if (v == "nearest")
          o.keep = topogrid::keep_mode::nearest;
        else if (v == "largest")
          o.keep = topogrid::keep_mode::largest;
        else if (v == "all")
          o.keep = topogrid::keep_mode::all;
        else
          throw usage_error{a + ": expected nearest, largest or all, got '" + v + "'"};
      } else if (a == "--json") {
        o.json_path = file_value();
      } else if (a == "--svg") {
        o.svg_path = file_value();
      } else if (a == "--png") {
        o.png_path = file_value();
      } else if (a == "--nodelink") {
        o.nodelink_path = file_value();
      } else if (a == "--graphml") {
        o.graphml_path = file_value();
      } else if (a == "--dump-vedm") {
        o.vedm_path = file_value();
      } else if (a == "--time") {
        o.time = true;
      } else if (a == "--max-memory") {
        if (!parse_memory_size(value(), o.max_memory_bytes) || o.max_memory_bytes == 0)
          throw usage_error{a + ": expected a size such as 800M or 2G, got '" + args[i] + "'"};
      } else if (a.size() > 1 && a[0] == '-') {
        throw usage_error{"unknown option " + a};
      } else if (o.map_path.empty()) {
        o.map_path = a;
      } else {
        throw usage_error{"a second map '" + a + "' (only one map per run)"};
      }
    }
    if (o.help) return result<cli_options>::success(o);
    if (o.map_path.empty()) throw usage_error{"no map given"};
    if (!o.robot_radius) throw usage_error{"--robot-radius is required"};
    if (o.origin_px && o.origin_world) throw usage_error{"--origin and --origin-world exclude each other"};
    if (o.egvg && *o.egvg == 0) throw usage_error{"--egvg: L must be positive"};
    if (o.range && *o.range == 0) throw usage_error{"--range: r must be positive"};
  } catch (const usage_error& e) {
    return result<cli_options>::failure(e.what);
  }
  return result<cli_options>::success(o);
}

}  // namespace topogrid_host
