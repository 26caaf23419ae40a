#include "topogrid_host/pipeline.h"

#include <math.h>
#include <stdio.h>

#include <chrono>

#include "topogrid/status.h"
#include "topogrid/steps.h"

namespace topogrid_host {
namespace {

using clock_type = std::chrono::steady_clock;

int64_t micros_since(clock_type::time_point start) {
  return std::chrono::duration_cast<std::chrono::microseconds>(clock_type::now() - start).count();
}

// Metres or pixels (as the options say) -> pixels.
double to_px(double length, const occupancy_map& map, const cli_options& o) {
  if (map.has_world() && !o.lengths_in_px) return length / *map.resolution;
  return length;
}

struct pipeline_problem {
  std::string what;
  topogrid::status code = topogrid::status::bad_argument;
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
const int8_t* apply_filters(pipeline_output& out, const occupancy_map& map, const cli_options& o,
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
      throw pipeline_problem{std::string("median filter: ") + topogrid::status_name(s), s};
    view.cells = out.cells.data();
  }
  if (o.smooth) {
    scratch.resize(n);
    const topogrid::status s = topogrid::binomial_smooth(view, scratch.data(), o.smooth, out.params.binarize);
    if (s != topogrid::status::ok)
      throw pipeline_problem{std::string("smoothing: ") + topogrid::status_name(s), s};
    out.cells.swap(scratch);
    view.cells = out.cells.data();
  }
  return view.cells;
}

std::string metres(double v) {
  char buf[32];
  snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

// --origin-world errors answer in the unit the user gave: metres, with the map's extent.
void check_world_origin(const pipeline_output& out, const occupancy_map& map, const int8_t* cells, point2 w,
                        int64_t x, int64_t y) {
  const std::string at = "--origin-world (" + metres(w.x) + ", " + metres(w.y) + ") m";
  if (x < 0 || y < 0 || x >= map.width || y >= map.height) {
    const double res = *map.resolution;
    throw pipeline_problem{at + " is outside the map (x " + metres(map.origin_x) + " .. " +
                           metres(map.origin_x + map.width * res) + " m, y " + metres(map.origin_y) + " .. " +
                           metres(map.origin_y + map.height * res) + " m)"};
  }
  if (topogrid::is_occupied(
          cells[static_cast<size_t>(y) * static_cast<size_t>(map.width) + static_cast<size_t>(x)],
          out.params.binarize))
    throw pipeline_problem{at + " is on an occupied pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                           ")"};
}

void choose_origin(pipeline_output& out, const occupancy_map& map, const cli_options& o,
                   const int8_t* cells) {
  int64_t x = 0, y = 0;
  if (o.origin_world) {
    if (!map.has_world())
      throw pipeline_problem{"--origin-world needs a YAML map (a plain image has no world frame)"};
    map.world_to_pixel(o.origin_world->x, o.origin_world->y, x, y);
    check_world_origin(out, map, cells, *o.origin_world, x, y);
  } else if (o.origin_px) {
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
                           topogrid::status::origin_outside};
  out.params.origin_x = static_cast<int32_t>(x);
  out.params.origin_y = static_cast<int32_t>(y);
}

void resolve_lengths(pipeline_output& out, const occupancy_map& map, const cli_options& o) {
  const double robot_px = to_px(*o.robot_radius, map, o);
  if (robot_px > topogrid::max_half_px / 2.0)
    throw pipeline_problem{"--robot-radius is over the limit", topogrid::status::bad_robot_radius};
  out.params.robot_radius_half_px = length_to_half_px(robot_px);
  if (out.params.robot_radius_half_px < 2)
    throw pipeline_problem{"--robot-radius is under one pixel (" + std::to_string(robot_px) + " px)",
                           topogrid::status::bad_robot_radius};
  if (o.egvg) {
    const double l_px = to_px(*o.egvg, map, o);
    if (l_px > topogrid::max_half_px / 2.0) throw pipeline_problem{"--egvg is over the limit"};
    out.params.egvg_distance_half_px = length_to_half_px(l_px);
  }
  // The whole map: the diagonal reaches every pixel from any origin.
  const double whole_map = ceil(hypot(static_cast<double>(map.width), static_cast<double>(map.height)));
  const double local_grid = static_cast<double>(map.width < map.height ? map.width : map.height);
  out.range_was_default = !o.range;
  double range_px = o.range ? to_px(*o.range, map, o) : map.has_world() ? whole_map : local_grid;
  range_px = ceil(range_px - 1e-9);
  if (range_px < 1) throw pipeline_problem{"--range is under one pixel", topogrid::status::bad_range};
  // A range past the largest grid side reaches no further: clamp instead of refusing.
  out.params.range_px = range_px > topogrid::max_side ? topogrid::max_side : static_cast<int32_t>(range_px);
}

void run_graph(pipeline_output& out) {
  // Pools no skeleton of this size can fill, so truncation means a bug, not a full pool.
  const topogrid::graph_pool_sizes sizes = topogrid::graph_pool_sizes_for_skeleton(out.ws.edges);
  std::vector<uint64_t> buffer((topogrid::graph_pool_bytes(sizes) + 7u) / 8u);
  topogrid::graph_pools pools;
  const topogrid::status carved =
      topogrid::carve_graph_pools(buffer.data(), buffer.size() * 8u, sizes, pools);
  if (carved != topogrid::status::ok)
    throw pipeline_problem{std::string("graph: ") + topogrid::status_name(carved)};
  // The optional list of edge pixels (graph.h): steps 7-9 visit them instead of scanning a box.
  std::vector<topogrid::graph_pixel> edge_list(out.ws.edges);
  pools.edge_list = edge_list.data();
  pools.max_edge_list = static_cast<uint32_t>(edge_list.size());
  const topogrid::status s = topogrid::build_graph(out.ws, out.graph_params, pools, out.graph);
  if (s == topogrid::status::truncated) {
    out.truncated = true;
  } else if (s != topogrid::status::ok) {
    throw pipeline_problem{std::string("graph: ") + topogrid::status_name(s), s};
  }
  out.vertices.assign(pools.vertices, pools.vertices + out.graph.vertex_count);
  out.edges.assign(pools.edges, pools.edges + out.graph.edge_count);
  out.pixels.assign(pools.pixels, pools.pixels + out.graph.pixel_count);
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
  wide.box = narrow.box;
  wide.origin_x = narrow.origin_x;
  wide.origin_y = narrow.origin_y;
  wide.reached = narrow.reached;
  wide.seeds = narrow.seeds;
  wide.edges = narrow.edges;
  wide.stage = narrow.stage;
  auto to16 = [](int8_t v) {
    return v == topogrid::coord_traits<int8_t>::none ? topogrid::coord_traits<int16_t>::none
                                                     : static_cast<int16_t>(v);
  };
  for (int32_t y = narrow.box.y0; y <= narrow.box.y1; ++y) {
    for (int32_t x = narrow.box.x0; x <= narrow.box.x1; ++x) {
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

bool default_origin(const int8_t* cells, int32_t width, int32_t height, const topogrid::binarize_params& b,
                    int32_t half_side, int32_t& ox, int32_t& oy) {
  // blocked(x, y): not a known-free pixel. A summed-area table of it tells in O(1) whether
  // the (2k+1) x (2k+1) square around a pixel is all known-free.
  const size_t w1 = static_cast<size_t>(width) + 1;
  std::vector<uint32_t> sat(w1 * (static_cast<size_t>(height) + 1), 0);
  for (int32_t y = 0; y < height; ++y) {
    uint32_t row = 0;
    for (int32_t x = 0; x < width; ++x) {
      const int8_t v = cells[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
      row += (topogrid::is_occupied(v, b) || (b.has_unknown && v == b.unknown_value)) ? 1u : 0u;
      sat[(static_cast<size_t>(y) + 1) * w1 + static_cast<size_t>(x) + 1] =
          sat[static_cast<size_t>(y) * w1 + static_cast<size_t>(x) + 1] + row;
    }
  }
  auto square_is_free = [&](int32_t x, int32_t y, int32_t k) {
    if (x - k < 0 || y - k < 0 || x + k >= width || y + k >= height) return false;
    const size_t x0 = static_cast<size_t>(x - k), y0 = static_cast<size_t>(y - k);
    const size_t x1 = static_cast<size_t>(x + k + 1), y1 = static_cast<size_t>(y + k + 1);
    return sat[y1 * w1 + x1] - sat[y0 * w1 + x1] - sat[y1 * w1 + x0] + sat[y0 * w1 + x0] == 0;
  };
  // Distances from the centre in doubled coordinates, so the centre of an even side is exact.
  // Try the robot's square first, then a single known-free pixel, then any pixel counted free.
  for (int pass = 0; pass < 3; ++pass) {
    bool found = false;
    int64_t best = 0;
    for (int32_t y = 0; y < height; ++y) {
      for (int32_t x = 0; x < width; ++x) {
        const int8_t v = cells[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
        const bool ok = pass == 0   ? square_is_free(x, y, half_side)
                        : pass == 1 ? square_is_free(x, y, 0)
                                    : !topogrid::is_occupied(v, b);
        if (!ok) continue;
        const int64_t dx = 2 * int64_t(x) - (width - 1), dy = 2 * int64_t(y) - (height - 1);
        const int64_t d = dx * dx + dy * dy;
        if (!found || d < best) {
          found = true;
          best = d;
          ox = x;
          oy = y;
        }
      }
    }
    if (found) return true;
  }
  return false;
}

result<pipeline_output> run_pipeline(const occupancy_map& map, const cli_options& o) {
  return run_pipeline(map, o, pipeline_input());
}

result<pipeline_output> run_pipeline(const occupancy_map& map, const cli_options& o, const pipeline_input& in,
                                     topogrid::status* why) {
  using R = result<pipeline_output>;
  pipeline_output out;
  try {
    out.unknown_was_default = !o.unknown;
    out.unknown = o.unknown         ? *o.unknown
                  : map.has_world() ? topogrid::unknown_policy::occupied
                                    : topogrid::unknown_policy::free;
    out.params.binarize = topogrid::occupancy_grid_binarization(out.unknown);
    out.params.all_occupied = o.all_occupied;
    out.graph_params.keep = o.keep;
    out.graph_params.leaves = o.leaves;
    out.graph_params.merge_degree2 = o.merging();
    resolve_lengths(out, map, o);
    out.graph_params.robot_radius_half_px = out.params.robot_radius_half_px;

    const auto t1 = clock_type::now();
    const int8_t* cells = apply_filters(out, map, o, in.cells ? in.cells : map.cells.data());
    if (o.median || o.smooth) out.times.filter = micros_since(t1);

    choose_origin(out, map, o, cells);

    out.storage.resize(static_cast<size_t>(map.width) * static_cast<size_t>(map.height));
    topogrid::status s =
        topogrid::workspace_init(out.ws, out.storage.data(), out.storage.size(), map.width, map.height);
    if (s != topogrid::status::ok) throw pipeline_problem{core_problem(s, out.params, map, in.mode), s};
    topogrid::grid_view<int8_t> grid;
    grid.cells = cells;
    grid.width = map.width;
    grid.height = map.height;

    if (in.mode == workspace_mode::int8) {
      std::vector<topogrid::cell<int8_t>> narrow(out.storage.size());
      topogrid::workspace<int8_t> ws8;
      s = topogrid::workspace_init(ws8, narrow.data(), narrow.size(), map.width, map.height);
      if (s == topogrid::status::ok) s = run_steps(grid, out, ws8);
      widen(ws8, out.ws);
    } else {
      s = run_steps(grid, out, out.ws);
    }
    if (s != topogrid::status::ok) throw pipeline_problem{core_problem(s, out.params, map, in.mode), s};

    const auto t = clock_type::now();
    run_graph(out);
    out.times.graph = micros_since(t);
  } catch (const pipeline_problem& p) {
    if (why) *why = p.code;
    return R::failure(o.map_path + ": " + p.what);
  }
  if (why) *why = topogrid::status::ok;
  return R::success(std::move(out));
}

}  // namespace topogrid_host
