#include "topogrid_host/pipeline.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include <memory>
#include <utility>

#include "graph_pools.h"
#include "run_clock.h"
#include "topogrid/detail/workspace_access.h"
#include "topogrid/status.h"
#include "topogrid/steps.h"
#include "topogrid_host/numbers.h"

namespace topogrid_host {
namespace {

// Metres or pixels (as the settings say) -> pixels.
double to_px(double length, const occupancy_map& map, const run_settings& o) {
  if (map.has_world() && !o.lengths_in_px) return length / *map.resolution;
  return length;
}

struct pipeline_problem {
  std::string what;
  topogrid::status code = topogrid::status::bad_argument;
  setting field = setting::none;
};

std::string core_problem(topogrid::status s, const topogrid::skeleton_params& p, const occupancy_map& map,
                         workspace_mode mode) {
  using topogrid::status;
  switch (s) {
    case status::origin_outside:
      return "origin (" + std::to_string(p.origin_x) + ", " + std::to_string(p.origin_y) +
             ") is outside the grid";
    case status::origin_occupied:
      return "origin (" + std::to_string(p.origin_x) + ", " + std::to_string(p.origin_y) +
             ") is an occupied pixel";
    case status::bad_robot_radius:
      return "robot radius out of range (1 .. 32767 px)";
    case status::bad_range:
      return "range out of range";
    case status::zone_too_large:
      return mode == workspace_mode::int8
                 ? "the zone the wavefront can reach is too large for the int8 workspace (128 x 128 px)"
                 : "the zone the wavefront can reach is too large for the int16 workspace";
    case status::bad_size:
      return "grid size " + std::to_string(map.width) + "x" + std::to_string(map.height) + " out of range";
    default:
      return std::string("core error: ") + topogrid::status_name(s);
  }
}

// Step 1 writes out.cells; returns the grid the later steps read (the input when no filter).
const int8_t* apply_filters(pipeline_output& out, const occupancy_map& map, const run_settings& o,
                            const int8_t* input) {
  topogrid::grid_view<int8_t> view;
  view.width = map.width;
  view.height = map.height;
  view.cells = input;
  const size_t n = static_cast<size_t>(map.width) * static_cast<size_t>(map.height);
  std::vector<int8_t> scratch;
  if (o.median) {
    out.cells.resize(n);
    const topogrid::status s = topogrid::median_filter(view, out.cells.data(), o.median);
    if (s != topogrid::status::ok)
      throw pipeline_problem{std::string("median filter: ") + topogrid::status_name(s), s, setting::median};
    view.cells = out.cells.data();
  }
  if (o.smooth) {
    scratch.resize(n);
    const topogrid::status s = topogrid::binomial_smooth(view, scratch.data(), o.smooth, out.params.binarize);
    if (s != topogrid::status::ok)
      throw pipeline_problem{std::string("smoothing: ") + topogrid::status_name(s), s, setting::smooth};
    out.cells.swap(scratch);
    view.cells = out.cells.data();
  }
  return view.cells;
}

// Millimetres for a length a map can have; %g for the absurd ones (1e300 has 300 digits).
std::string metres(double v) {
  char buf[32];
  snprintf(buf, sizeof buf, within(v, -1e9, 1e9) ? "%.3f" : "%g", v);
  return buf;
}

// --origin-world errors answer in the unit the user gave: metres, with the map's extent.
void check_world_origin(const pipeline_output& out, const occupancy_map& map, const int8_t* cells, point2 w,
                        int64_t x, int64_t y, setting_style style) {
  const std::string at =
      setting_label(setting::origin_world, style) + " (" + metres(w.x) + ", " + metres(w.y) + ") m";
  if (x < 0 || y < 0 || x >= map.width || y >= map.height) {
    const double res = *map.resolution;
    throw pipeline_problem{at + " is outside the map (x " + metres(map.origin_x) + " .. " +
                               metres(map.origin_x + map.width * res) + " m, y " + metres(map.origin_y) +
                               " .. " + metres(map.origin_y + map.height * res) + " m)",
                           topogrid::status::origin_outside, setting::origin_world};
  }
  if (topogrid::is_occupied(
          cells[static_cast<size_t>(y) * static_cast<size_t>(map.width) + static_cast<size_t>(x)],
          out.params.binarize))
    throw pipeline_problem{
        at + " is on an occupied pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")",
        topogrid::status::origin_occupied, setting::origin_world};
}

void choose_origin(pipeline_output& out, const occupancy_map& map, const run_settings& o, const int8_t* cells,
                   setting_style style) {
  int64_t x = 0, y = 0;
  if (o.origin_world) {
    if (!map.has_world())
      throw pipeline_problem{setting_label(setting::origin_world, style) +
                                 " needs a YAML map (a plain image has no world frame)",
                             topogrid::status::bad_argument, setting::origin_world};
    const bool inside = map.world_to_pixel(o.origin_world->x, o.origin_world->y, x, y);
    check_world_origin(out, map, cells, *o.origin_world, inside ? x : -1, y, style);
  } else if (o.origin_px) {
    // Checked as doubles before the conversion: 1e300 has no int64 value.
    if (!within(o.origin_px->x, 0, map.width - 1) || !within(o.origin_px->y, 0, map.height - 1))
      throw pipeline_problem{"origin (" + number_text(o.origin_px->x) + ", " + number_text(o.origin_px->y) +
                                 ") is outside the " + std::to_string(map.width) + "x" +
                                 std::to_string(map.height) + " grid",
                             topogrid::status::origin_outside, setting::origin};
    x = static_cast<int64_t>(o.origin_px->x);
    y = static_cast<int64_t>(o.origin_px->y);
  } else {
    int32_t dx = 0, dy = 0;
    // The robot's square: side 2 * ceil(D) + 1 pixels around the origin, all known free.
    const int32_t k = static_cast<int32_t>((out.params.robot_radius_half_px + 1) / 2);
    if (!default_origin(cells, map.width, map.height, out.params.binarize, k, dx, dy))
      throw pipeline_problem{"no free pixel for the wavefront origin", topogrid::status::origin_occupied};
    out.params.origin_x = dx;
    out.params.origin_y = dy;
    out.origin_was_default = true;
    return;
  }
  if (x < 0 || y < 0 || x >= map.width || y >= map.height)
    throw pipeline_problem{"origin (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                               std::to_string(map.width) + "x" + std::to_string(map.height) + " grid",
                           topogrid::status::origin_outside, setting::origin};
  out.params.origin_x = static_cast<int32_t>(x);
  out.params.origin_y = static_cast<int32_t>(y);
}

void resolve_lengths(pipeline_output& out, const occupancy_map& map, const run_settings& o, setting_style style) {
  const std::string robot = setting_label(setting::robot_radius, style);
  const double robot_px = to_px(*o.robot_radius, map, o);
  if (robot_px > topogrid::max_half_px / 2.0)
    throw pipeline_problem{robot + " is over the limit", topogrid::status::bad_robot_radius, setting::robot_radius};
  out.params.robot_radius_half_px = length_to_half_px(robot_px);
  if (out.params.robot_radius_half_px < 2)
    throw pipeline_problem{robot + " is under one pixel (" + std::to_string(robot_px) + " px)",
                           topogrid::status::bad_robot_radius, setting::robot_radius};
  if (o.egvg) {
    const double l_px = to_px(*o.egvg, map, o);
    if (l_px > topogrid::max_half_px / 2.0)
      throw pipeline_problem{setting_label(setting::egvg, style) + " is over the limit",
                             topogrid::status::bad_argument, setting::egvg};
    out.params.egvg_distance_half_px = length_to_half_px(l_px);
  }
  // The whole map: the diagonal reaches every pixel from any origin.
  const double whole_map = ceil(hypot(static_cast<double>(map.width), static_cast<double>(map.height)));
  const double local_grid = static_cast<double>(map.width < map.height ? map.width : map.height);
  out.range_was_default = !o.range;
  double range_px = o.range ? to_px(*o.range, map, o) : map.has_world() ? whole_map : local_grid;
  range_px = ceil(range_px - 1e-9);
  if (range_px < 1)
    throw pipeline_problem{setting_label(setting::range, style) + " is under one pixel", topogrid::status::bad_range,
                           setting::range};
  // A range past the largest grid side reaches no further: clamp instead of refusing.
  out.params.range_px = range_px > topogrid::max_side ? topogrid::max_side : static_cast<int32_t>(range_px);
}

// Steps 3, 4 and 5, timed; the first status that is not ok.
template <typename T>
topogrid::status run_steps(const topogrid::grid_view<int8_t>& grid, pipeline_output& out,
                           topogrid::workspace<T>& ws) {
  auto t = clock_type::now();
  topogrid::status s = topogrid::wavefront(grid, out.params, ws);
  out.times.wavefront = micros_since(t);
  if (s != topogrid::status::ok) return s;
  t = clock_type::now();
  s = topogrid::vector_distance_map(ws);
  out.times.vedm = micros_since(t);
  if (s != topogrid::status::ok) return s;
  t = clock_type::now();
  s = topogrid::edge_test(ws, out.params);
  out.times.edges = micros_since(t);
  return s;
}

// An int8 workspace as the int16 one every output reads: the same flags and vectors, "no
// vector" mapped to its int16 value. Cells outside the zone box are stale in both.
void widen(const topogrid::workspace<int8_t>& narrow, topogrid::workspace<int16_t>& wide) {
  topogrid::detail::state_of(wide) = narrow.state();
  auto to16 = [](int8_t v) {
    return v == topogrid::coord_traits<int8_t>::none ? topogrid::coord_traits<int16_t>::none
                                                     : static_cast<int16_t>(v);
  };
  for (int32_t y = narrow.box().y0; y <= narrow.box().y1; ++y) {
    for (int32_t x = narrow.box().x0; x <= narrow.box().x1; ++x) {
      const topogrid::cell<int8_t>& c = narrow.at(x, y);
      wide.at(x, y) = {to16(c.dx), to16(c.dy), c.flags};
    }
  }
}

}  // namespace

uint32_t length_to_half_px(double px) {
  // The small tolerance keeps 0.25 m / 0.05 m = 5.000000000000001 px at 10 half pixels.
  const double half = ceil(2.0 * px - 1e-9);
  return half <= 0 ? 0u : static_cast<uint32_t>(half);
}


result<pipeline_output> run_pipeline(const occupancy_map& map, const cli_options& o) {
  pipeline_input in;
  in.name = o.map_path;
  in.output_bytes = output_memory_bytes(map.width, map.height, o);
  return run_pipeline(map, o, in);
}

result<pipeline_output> run_pipeline(const occupancy_map& map, const run_settings& o, const pipeline_input& in,
                                     run_error* why) {
  using R = result<pipeline_output>;
  pipeline_output out;
  try {
    const run_error refused = check_settings(o, in.style);
    if (!refused.ok()) throw pipeline_problem{refused.message, refused.status, refused.field};
    out.unknown_was_default = !o.unknown;
    out.unknown = o.unknown         ? *o.unknown
                  : map.has_world() ? topogrid::unknown_policy::occupied
                                    : topogrid::unknown_policy::free;
    out.params.binarize = topogrid::occupancy_grid_binarization(out.unknown);
    out.params.all_occupied = o.all_occupied;
    out.params.simd = o.simd;
    out.graph_params.keep = o.keep;
    out.graph_params.leaves = o.leaves;
    out.graph_params.merge_degree2 = o.merging();
    resolve_lengths(out, map, o, in.style);

    const auto t1 = clock_type::now();
    const int8_t* cells = apply_filters(out, map, o, in.cells ? in.cells : map.cells.data());
    if (o.median || o.smooth) out.times.filter = micros_since(t1);

    const auto t_origin = clock_type::now();
    choose_origin(out, map, o, cells, in.style);
    out.times.origin = micros_since(t_origin);

    if (in.ahead) out.storage = in.ahead->take(map.width, map.height, out.times);
    if (!out.storage.data())
      out.storage = big_buffer<topogrid::cell<int16_t>>(static_cast<size_t>(map.width) *
                                                        static_cast<size_t>(map.height));
    const workspace_mode mode = o.workspace;
    topogrid::status s =
        topogrid::workspace_init(out.ws, out.storage.data(), out.storage.size(), map.width, map.height);
    if (s != topogrid::status::ok) throw pipeline_problem{core_problem(s, out.params, map, mode), s};
    topogrid::grid_view<int8_t> grid;
    grid.cells = cells;
    grid.width = map.width;
    grid.height = map.height;

    if (mode == workspace_mode::int8) {
      std::vector<topogrid::cell<int8_t>> narrow(out.storage.size());
      topogrid::workspace<int8_t> ws8;
      s = topogrid::workspace_init(ws8, narrow.data(), narrow.size(), map.width, map.height);
      if (s == topogrid::status::ok) s = run_steps(grid, out, ws8);
      widen(ws8, out.ws);
    } else {
      s = run_steps(grid, out, out.ws);
    }
    if (s != topogrid::status::ok) throw pipeline_problem{core_problem(s, out.params, map, mode), s};

    const uint64_t fixed = pipeline_memory_bytes(map.width, map.height, o) + in.output_bytes;
    const uint64_t budget = max_memory_bytes(o);
    try {
      out.times.graph = run_graph(out, budget > fixed ? budget - fixed : 0);
    } catch (const graph_problem& g) {
      throw pipeline_problem{std::string("graph: ") + topogrid::status_name(g.code), g.code};
    }
  } catch (const pipeline_problem& p) {
    const std::string line = in.name + ": " + p.what;
    if (why) *why = run_error{p.code, p.field, line};
    return R::failure(line);
  }
  if (why) *why = run_error{};
  return R::success(std::move(out));
}

}  // namespace topogrid_host
