// The command line, parsed with CLI11 (Debian's libcli11-dev): it gives --opt=value, short
// options and the generated --help; the numbers and names are checked here, so that every
// error keeps the project's one-line form ("--range: 'x' is not a number").
#include "topogrid_host/cli_options.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>

#include <CLI/CLI.hpp>
#include <memory>

#include "topogrid_host/numbers.h"

#ifndef TOPOGRID_VERSION
#define TOPOGRID_VERSION "unknown"
#endif

namespace topogrid_host {
namespace {

struct usage_error {
  std::string what;
};

template <typename E>
struct named {
  E value;
  const char* name;
};

constexpr named<topogrid::unknown_policy> unknown_names[] = {
    {topogrid::unknown_policy::free, "free"}, {topogrid::unknown_policy::occupied, "occupied"}};
constexpr named<topogrid::keep_mode> keep_names[] = {{topogrid::keep_mode::nearest, "nearest"},
                                                     {topogrid::keep_mode::largest, "largest"},
                                                     {topogrid::keep_mode::all, "all"}};
constexpr named<topogrid::leaf_rule> leaf_names[] = {{topogrid::leaf_rule::robot, "robot"},
                                                     {topogrid::leaf_rule::paper, "paper"}};

template <typename E, size_t N>
const char* name_of(const named<E> (&table)[N], E v) {
  for (const named<E>& n : table)
    if (n.value == v) return n.name;
  return "?";
}

// Sets `out` from a non-empty `text`, or refuses with the names the option takes.
template <typename E, size_t N>
void parse_choice(const char* option, const named<E> (&table)[N], const std::string& text, E& out) {
  if (text.empty()) return;
  std::string expected;
  for (size_t i = 0; i < N; ++i) {
    if (text == table[i].name) {
      out = table[i].value;
      return;
    }
    expected += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(table[i].name);
  }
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

double parse_length(const std::string& option, const std::string& text) {
  const double v = parse_number(option, text);
  if (v < 0) throw usage_error{option + ": negative length " + text};
  return v;
}

// The option values as the user typed them; converted and checked after the parse.
struct raw_options {
  std::string robot_radius, range, egvg, origin, origin_world, unknown, median, smooth, keep, leaves,
      max_memory;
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
  app->add_option("--dump-vedm", o.vedm_path, "the vector field (docs/design.md format)")->type_name("FILE");
  app->add_flag("--time", o.time, "per-step timings (microseconds) on stderr");
  app->add_option("--max-memory", raw.max_memory,
                  "refuse a run that needs more (bytes, or 800M, 2G; default half the RAM)")
      ->type_name("SIZE");
  return app;
}

void convert(const raw_options& raw, cli_options& o) {
  if (!raw.robot_radius.empty()) o.robot_radius = parse_length("--robot-radius", raw.robot_radius);
  if (!raw.range.empty()) o.range = parse_length("--range", raw.range);
  if (!raw.egvg.empty()) o.egvg = parse_length("--egvg", raw.egvg);
  if (!raw.origin.empty()) {
    const point2 p = parse_pair("--origin", raw.origin);
    if (p.x != floor(p.x) || p.y != floor(p.y))
      throw usage_error{"--origin: pixel coordinates must be integers"};
    o.origin_px = p;
  }
  if (!raw.origin_world.empty()) o.origin_world = parse_pair("--origin-world", raw.origin_world);
  if (!raw.unknown.empty()) {
    topogrid::unknown_policy u = topogrid::unknown_policy::free;
    parse_choice("--unknown", unknown_names, raw.unknown, u);
    o.unknown = u;
  }
  if (!raw.median.empty()) o.median = parse_kernel("--median", raw.median);
  if (!raw.smooth.empty()) o.smooth = parse_kernel("--smooth", raw.smooth);
  parse_choice("--keep", keep_names, raw.keep, o.keep);
  parse_choice("--leaves", leaf_names, raw.leaves, o.leaves);
  if (!raw.max_memory.empty() &&
      (!parse_memory_size(raw.max_memory, o.max_memory_bytes) || o.max_memory_bytes == 0))
    throw usage_error{"--max-memory: expected a size such as 800M or 2G, got '" + raw.max_memory + "'"};
  if (raw.merge && raw.no_merge) throw usage_error{"--merge and --no-merge exclude each other"};
  if (raw.merge || raw.no_merge) o.merge = raw.merge;
}

}  // namespace

const char* unknown_policy_name(topogrid::unknown_policy u) {
  return name_of(unknown_names, u);
}
const char* keep_mode_name(topogrid::keep_mode k) {
  return name_of(keep_names, k);
}
const char* leaf_rule_name(topogrid::leaf_rule l) {
  return name_of(leaf_names, l);
}

const char* cli_version() {
  return "topogrid " TOPOGRID_VERSION;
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
    for (const char* file_option : {"--json", "--svg", "--png", "--nodelink", "--graphml", "--dump-vedm"}) {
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
