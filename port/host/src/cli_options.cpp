// The command line, parsed with CLI11 (Debian's libcli11-dev): it gives --opt=value, short
// options and the generated --help; the numbers and names are checked here, so that every
// error keeps the project's one-line form ("--range: 'x' is not a number").
#include "topogrid_host/cli_options.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>

#include <CLI/CLI.hpp>
#include <memory>

#include "topogrid/version.h"
#include "topogrid_host/numbers.h"


namespace topogrid_host {
namespace {

struct usage_error {
  std::string what;
};

// Refuses a name the choice does not take, with the names it takes.
void refuse_choice(const char* option, const std::string& expected, const std::string& text) {
  throw usage_error{std::string(option) + ": expected " + expected + ", got '" + text + "'"};
}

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

// A length; negative ones are refused by check_settings (settings.h), with the Python package's.
double parse_length(const std::string& option, const std::string& text) {
  return parse_number(option, text);
}

// The option values as the user typed them; converted and checked after the parse.
struct raw_options {
  std::string robot_radius, range, egvg, origin, origin_world, unknown, median, smooth, keep, leaves,
      max_memory, simd;
  bool merge = false, no_merge = false;
};

const char* const usage_footer =
    "\nLengths (--robot-radius, --range, --egvg) are in metres for a YAML map and in pixels for a\n"
    "plain image; --px reads them in pixels in both cases. --opt=value works for every option;\n"
    "each option may be given once.\n"
    "\nDefaults by input kind (the ones the tool chose are printed on stderr and listed in the\n"
    "JSON's \"defaults\"):\n"
    "  YAML map (a saved map): --unknown occupied, --range the whole map (its diagonal)\n"
    "  plain PGM/PNG image (a local grid, as in the paper): --unknown free, --range min(w, h) px\n"
    "  both: --origin the free pixel nearest the grid centre where the robot fits, --keep nearest,\n"
    "        plain GVG (no --egvg)\n"
    "\nWith no output option the graph is computed and a warning says nothing was written.\n";

// Builds the parser over `raw` and `o`; the help text and the parse share it.
std::unique_ptr<CLI::App> make_parser(raw_options& raw, cli_options& o) {
  auto app = std::make_unique<CLI::App>("topogrid: occupancy map in, topological graph out", "topogrid");
  // Repeats pass the parse and are refused afterwards with the option's name (parse_cli).
  app->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app->allow_extras();  // unknown options: reported by parse_cli in the project's words
  app->set_help_flag("-h,--help", "this text");
  app->footer(usage_footer);
  app->get_formatter()->column_width(34);
  app->add_option("map", o.map_path, "MAP.yaml (map_server), MAP.pgm or MAP.png")->type_name("");
  app->add_flag("--version", o.version, "print the version and exit");
  app->add_option("-r,--robot-radius", raw.robot_radius,
                  "robot radius D (required; rounded up to a half pixel)")
      ->type_name("R");
  app->add_flag("--px", o.lengths_in_px, "lengths in pixels even with a YAML map");
  app->add_option("--origin", raw.origin, "wavefront origin in pixels (column,row); default below")
      ->type_name("X,Y");
  app->add_option("--origin-world", raw.origin_world, "the same in map coordinates (metres), YAML map")
      ->type_name("X,Y");
  app->add_option("--range", raw.range, "Euclidean range r of the wavefront; default by input kind")
      ->type_name("R");
  app->add_option("--egvg", raw.egvg, "Extended GVG distance L (default: plain GVG)")->type_name("L");
  app->add_flag("--all-occupied", o.all_occupied, "step 3': every occupied pixel is a seed");
  app->add_option("--unknown", raw.unknown, "how unknown cells count; default by input kind")
      ->type_name("free|occupied");
  app->add_option("--median", raw.median, "step 1 median filter, K = 3 or 5")->type_name("K");
  app->add_option("--smooth", raw.smooth, "step 1 binomial smoothing, K = 3 or 5")->type_name("K");
  app->add_option("--keep", raw.keep, "skeleton components kept (default nearest)")
      ->type_name("nearest|largest|all");
  app->add_option("--leaves", raw.leaves,
                  "dead ends judged by robot size (default) or the paper's exact output")
      ->type_name("robot|paper");
  app->add_flag("--merge", raw.merge, "merge chains of degree-2 vertices (default with --leaves robot)");
  app->add_flag("--no-merge", raw.no_merge, "keep them (default with --leaves paper)");
  app->add_option("-o,--json", o.json_path, "the graph JSON ('-' for stdout)")->type_name("FILE");
  app->add_option("--svg", o.svg_path, "picture: map, skeleton, graph, legend, scale bar")->type_name("FILE");
  app->add_option("--png", o.png_path, "the same picture as PNG")->type_name("FILE");
  app->add_option("--nodelink", o.nodelink_path, "the graph as networkx node-link JSON")->type_name("FILE");
  app->add_option("--graphml", o.graphml_path, "the graph as GraphML")->type_name("FILE");
  app->add_option("--geojson", o.geojson_path,
                  "the route graph for the Nav2 Route Server (YAML map; docs/ros.md)")
      ->type_name("FILE");
  app->add_flag("--geojson-cost", o.geojson_cost, "with --geojson: each edge's cost = its length (m)");
  app->add_option("--dump-vedm", o.vedm_path, "the vector field (docs/design.md format)")->type_name("FILE");
  app->add_option("--simd", raw.simd,
                  "variant of the hot loops (default auto: the best this CPU runs, or TOPOGRID_SIMD)")
      ->type_name("auto|plain|portable|sse2|avx2");
  app->add_flag("--time", o.time, "per-step timings (microseconds) and the variant level on stderr");
  app->add_option("--max-memory", raw.max_memory,
                  "refuse a run that needs more (bytes, or 800M, 2G; default half the RAM)")
      ->type_name("SIZE");
  return app;
}

void convert(const raw_options& raw, cli_options& o) {
  if (!raw.robot_radius.empty()) o.robot_radius = parse_length("--robot-radius", raw.robot_radius);
  if (!raw.range.empty()) o.range = parse_length("--range", raw.range);
  if (!raw.egvg.empty()) o.egvg = parse_length("--egvg", raw.egvg);
  if (!raw.origin.empty()) o.origin_px = parse_pair("--origin", raw.origin);
  if (!raw.origin_world.empty()) o.origin_world = parse_pair("--origin-world", raw.origin_world);
  std::string expected;
  if (!raw.unknown.empty()) {
    topogrid::unknown_policy u = topogrid::unknown_policy::free;
    if (!unknown_policy_from(raw.unknown, u, expected)) refuse_choice("--unknown", expected, raw.unknown);
    o.unknown = u;
  }
  if (!raw.median.empty()) o.median = parse_kernel("--median", raw.median);
  if (!raw.smooth.empty()) o.smooth = parse_kernel("--smooth", raw.smooth);
  if (!raw.keep.empty() && !keep_mode_from(raw.keep, o.keep, expected)) refuse_choice("--keep", expected, raw.keep);
  if (!raw.leaves.empty() && !leaf_rule_from(raw.leaves, o.leaves, expected))
    refuse_choice("--leaves", expected, raw.leaves);
  if (!raw.max_memory.empty() &&
      (!parse_memory_size(raw.max_memory, o.max_memory_bytes) || o.max_memory_bytes == 0))
    throw usage_error{"--max-memory: expected a size such as 800M or 2G, got '" + raw.max_memory + "'"};
  if (raw.merge && raw.no_merge) throw usage_error{"--merge and --no-merge exclude each other"};
  if (raw.merge || raw.no_merge) o.merge = raw.merge;
  if (!raw.simd.empty()) {
    if (!simd_level_from(raw.simd, o.simd, expected)) refuse_choice("--simd", expected, raw.simd);
    o.simd_given = true;
  } else {
    // The command line wins; without --simd the environment may ask for a level.
    std::string error;
    o.simd = simd_from_environment(o.environment_note, error);
    if (!error.empty()) throw usage_error{error};
  }
}

}  // namespace

const char* cli_version() {
  return "topogrid " TOPOGRID_VERSION_STRING;
}

std::string cli_usage() {
  raw_options raw;
  cli_options o;
  return make_parser(raw, o)->help();
}

result<cli_options> parse_cli(const std::vector<std::string>& args) {
  raw_options raw;
  cli_options o;
  const std::unique_ptr<CLI::App> app = make_parser(raw, o);
  try {
    try {
      std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 pops from the back
      app->parse(reversed);
    } catch (const CLI::CallForHelp&) {
      o.help = true;
      return result<cli_options>::success(o);
    } catch (const CLI::ParseError& e) {
      throw usage_error{e.what()};
    }
    for (const CLI::Option* opt : app->get_options())
      if (opt->count() > 1) throw usage_error{opt->get_name() + " given more than once"};
    if (app->get_option("--max-memory")->count() > 0 && raw.max_memory.empty())
      throw usage_error{"--max-memory: expected a size such as 800M or 2G, got ''"};
    for (const char* file_option : {"--json", "--svg", "--png", "--nodelink", "--graphml", "--geojson", "--dump-vedm"}) {
      const CLI::Option* opt = app->get_option(file_option);
      if (opt->count() > 0 && opt->as<std::string>().empty())
        throw usage_error{std::string(file_option) + ": empty file name"};
    }
    const std::vector<std::string> extras = app->remaining();
    if (!extras.empty()) {
      const std::string& a = extras.front();
      if (a.size() > 1 && a[0] == '-') throw usage_error{"unknown option " + a.substr(0, a.find('='))};
      throw usage_error{"a second map '" + a + "' (only one map per run)"};
    }
    if (o.version) return result<cli_options>::success(o);
    convert(raw, o);
    if (o.map_path.empty()) throw usage_error{"no map given"};
    if (o.geojson_cost && o.geojson_path.empty()) throw usage_error{"--geojson-cost needs --geojson FILE"};
    const run_error refused = check_settings(o, setting_style::option);
    if (!refused.ok()) throw usage_error{refused.message};
  } catch (const usage_error& e) {
    return result<cli_options>::failure(e.what);
  }
  return result<cli_options>::success(o);
}

}  // namespace topogrid_host
