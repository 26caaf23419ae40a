// What `topogrid` says on stderr after a run besides errors (outputs.h, run_notes): the
// defaults it chose, once, and a warning for each result a user would otherwise take for a
// success without looking (issue 17: an empty graph, a robot that fits nowhere, no output
// written, a yaw that is not applied).
#include <math.h>
#include <stdio.h>

#include "topogrid_host/outputs.h"

namespace topogrid_host {
namespace {

std::string fixed(double v, int decimals) {
  char buf[48];
  snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// A length in pixels, in metres too when the map has a resolution: "0.20 m (4 px)".
std::string length_text(double px, const occupancy_map& map) {
  if (!map.has_world()) return fixed(px, 1) + " px";
  return fixed(px * *map.resolution, 2) + " m (" + fixed(px, 1) + " px)";
}

// The largest distance from a reached pixel to its nearest obstacle, in pixels.
double widest_clearance_px(const pipeline_output& run) {
  const topogrid::workspace<int16_t>& ws = run.ws;
  int64_t best2 = 0;
  for (int32_t y = ws.box().y0; y <= ws.box().y1; ++y)
    for (int32_t x = ws.box().x0; x <= ws.box().x1; ++x) {
      if (!(ws.flags_at(x, y) & topogrid::flag::reached) || !ws.has_vector(x, y)) continue;
      const int64_t dx = ws.at(x, y).dx, dy = ws.at(x, y).dy;
      if (dx * dx + dy * dy > best2) best2 = dx * dx + dy * dy;
    }
  return sqrt(static_cast<double>(best2));
}

}  // namespace

std::vector<std::string> run_notes(const occupancy_map& map, const cli_options& o,
                                   const pipeline_output& run) {
  std::vector<std::string> notes;
  const std::string& name = o.map_path;
  std::vector<std::string> chosen;
  if (run.unknown_was_default) chosen.push_back(std::string("--unknown ") + unknown_policy_name(run.unknown));
  if (run.range_was_default)
    chosen.push_back("--range " + std::to_string(run.params.range_px) + " px" +
                     (map.has_world() ? " (the whole map)" : " (min(width, height))"));
  if (run.origin_was_default) {
    std::string at =
        "--origin " + std::to_string(run.params.origin_x) + "," + std::to_string(run.params.origin_y);
    if (map.has_world()) {
      const world_point w = map.pixel_to_world(run.params.origin_x, run.params.origin_y);
      at += " (" + fixed(w.x, 3) + ", " + fixed(w.y, 3) + " m)";
    }
    chosen.push_back(at + ": the free pixel nearest the grid centre where the robot fits");
  }
  if (!chosen.empty()) {
    std::string line =
        name + ": defaults for " +
        (map.has_world() ? "a YAML map (a saved map): " : "a plain image (a local grid, as in the paper): ");
    for (size_t i = 0; i < chosen.size(); ++i) line += (i ? "; " : "") + chosen[i];
    notes.push_back(line);
  }
  if (map.has_world() && map.origin_yaw != 0)
    notes.push_back("warning: " + name + ": the map's origin yaw (" + fixed(map.origin_yaw, 4) +
                    " rad) is ignored: wx, wy are not rotated (as most map_server users do)" +
                    (o.geojson_path.empty() ? ""
                                            : "; nor is the --geojson route, as Nav2's costmap and AMCL do not "
                                              "rotate the map (docs/ros.md)"));
  // memory_full implies truncated: the pools could not grow within --max-memory.
  if (run.memory_full)
    notes.push_back("warning: " + name + ": graph truncated: its pools reached --max-memory (" +
                    std::to_string((max_memory_bytes(o) + (uint64_t(1) << 20) - 1) >> 20) + " MiB)");
  else if (run.truncated)
    notes.push_back("warning: " + name + ": graph truncated (a pool was full)");
  if (run.vertices.empty()) {
    const double robot_px = run.params.robot_radius_half_px / 2.0;
    const double widest = widest_clearance_px(run);
    if (widest < robot_px)
      notes.push_back("warning: " + name + ": the robot (radius " + length_text(robot_px, map) +
                      ") is larger than every free region the wavefront reached (widest clearance " +
                      length_text(widest, map) + "): the graph is empty");
    else
      notes.push_back("warning: " + name + ": the graph is empty (no passage of width 2D around the origin)");
  }
  if (!o.any_output())
    notes.push_back(
        "warning: no output requested: nothing written (give -o/--json FILE, --svg, --png, --nodelink, "
        "--graphml, --geojson or --dump-vedm)");
  return notes;
}

}  // namespace topogrid_host
