#ifndef TOPOGRID_HOST_SETTINGS_H
#define TOPOGRID_HOST_SETTINGS_H
// What a run of the host pipeline is asked to do, as typed values: the command line's parser
// (cli_options.h) fills it from argv, the Python binding (python/src/module.cpp) from its
// keyword arguments, and run_pipeline (pipeline.h) reads it. Lengths are still in the map's
// unit here (metres for a map with a resolution unless lengths_in_px, else pixels) and the
// defaults by input kind are left empty: pipeline.h resolves both against the map.
//
// A refused setting is a run_error: the core status it corresponds to and the setting's
// name, so that no caller has to read the message to know what went wrong.
#include <stdint.h>

#include <optional>
#include <string>

#include "topogrid/graph.h"
#include "topogrid/grid.h"
#include "topogrid/simd.h"
#include "topogrid/status.h"

namespace topogrid_host {

struct point2 {
  double x, y;
};

// The integer width of the core's workspace for steps 3-5 (design.md: int16, or int8 as on a
// small MCU, whose zone box must fit in 128 x 128). An int8 run is widened into the int16
// workspace afterwards, so every output reads one type; the values are the same.
enum class workspace_mode { int16, int8 };

// The settings, one name each: `name` is the Python keyword, `option` the command line's.
enum class setting : uint8_t {
  none,
  robot_radius,
  px,
  origin,
  origin_world,
  range,
  egvg,
  all_occupied,
  unknown,
  median,
  smooth,
  keep,
  leaves,
  merge,
  workspace,
  simd,
  max_memory,
};
const char* setting_name(setting s);    // "robot_radius"
const char* setting_option(setting s);  // "--robot-radius"

struct run_settings {
  std::optional<double> robot_radius;  // D, in the map's length unit (required)
  std::optional<double> range;         // r; none: the whole map (YAML) or min(w, h) px (plain image)
  std::optional<double> egvg;          // L; none: plain GVG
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
  workspace_mode workspace = workspace_mode::int16;
  // The variant level of the core's hot loops (topogrid/simd.h); automatic: the best this CPU runs.
  topogrid::simd_level simd = topogrid::simd_level::automatic;
  uint64_t max_memory_bytes = 0;  // 0 = the default (pipeline.h, default_max_memory_bytes)
};

// A refused setting or run: the status, the setting it is about (none when it is about the
// map or the run as a whole) and the one-line message.
struct run_error {
  topogrid::status status = topogrid::status::ok;
  setting field = setting::none;
  std::string message;
  bool ok() const { return status == topogrid::status::ok; }
};

// How messages name a setting: by its command line option or by its Python keyword.
enum class setting_style { option, keyword };
std::string setting_label(setting s, setting_style style);

// The checks that need no map: required, positive, in the allowed sets, exclusive pairs. The
// message names the setting in `style`.
run_error check_settings(const run_settings& s, setting_style style);

// The names of the choices, as --unknown, --keep, --leaves and --simd take them and the JSON and
// the Python package print them: one table each, so that a name read back is the name written.
const char* unknown_policy_name(topogrid::unknown_policy u);
const char* keep_mode_name(topogrid::keep_mode k);
const char* leaf_rule_name(topogrid::leaf_rule l);
// Each returns false when `text` names none of the choices; `expected` then lists them.
bool unknown_policy_from(const std::string& text, topogrid::unknown_policy& out, std::string& expected);
bool keep_mode_from(const std::string& text, topogrid::keep_mode& out, std::string& expected);
bool leaf_rule_from(const std::string& text, topogrid::leaf_rule& out, std::string& expected);
// "auto", "plain", "portable", "sse2", "avx2" (and "arm_dsp"): simd_level_name's names.
bool simd_level_from(const std::string& text, topogrid::simd_level& out, std::string& expected);

// The level a run asks for when the caller set none: TOPOGRID_SIMD in the environment (a
// level name), or TOPOGRID_VEDM_BASELINE (deprecated: sse2). `note` receives a line for
// stderr when the deprecated variable was read, `error` one when TOPOGRID_SIMD names no level.
topogrid::simd_level simd_from_environment(std::string& note, std::string& error);

// A requested level the CPU or the build cannot run: the one-line error naming it ("" when it runs).
std::string simd_unavailable(topogrid::simd_level level, setting_style style);

}  // namespace topogrid_host

#endif
