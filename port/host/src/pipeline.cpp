#include "topogrid_host/pipeline.h"

#include <math.h>
#include <stdio.h>

#include <chrono>

#include "topogrid/status.h"
#include "topogrid/steps.h"
#include "topogrid_host/numbers.h"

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

// A coordinate as the user wrote it: integers plainly ("500", not "500.000000"), others by %g.
std::string number_text(double v) {
  char text[32];
  if (within(v, -1e15, 1e15) && v == floor(v))
    snprintf(text, sizeof text, "%lld", static_cast<long long>(v));
  else
    snprintf(text, sizeof text, "%g", v);
  return text;
}

struct pipeline_problem {
  std::string what;
};

std::string core_problem(topogrid::status s, const topogrid::skeleton_params& p, const occupancy_map& map) {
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
      return "the zone the wavefront can reach is too large for the int16 workspace";
    case status::bad_size:
      return "grid size " + std::to_string(map.width) + "x" + std::to_string(map.height) + " out of range";
    default:
      return std::string("core error: ") + topogrid::status_name(s);
  }
}

void apply_filters(pipeline_output& out, const occupancy_map& map, const cli_options& o) {
  topogrid::grid_view<int8_t> view;
  view.width = map.width;
  view.height = map.height;
  std::vector<int8_t> scratch(out.cells.size());
  if (o.median) {
    view.cells = out.cells.data();
    const topogrid::status s = topogrid::median_filter(view, scratch.data(), o.median);
    if (s != topogrid::status::ok)
      throw pipeline_problem{std::string("median filter: ") + topogrid::status_name(s)};
    out.cells.swap(scratch);
  }
  if (o.smooth) {
    view.cells = out.cells.data();
    const topogrid::status s = topogrid::binomial_smooth(view, scratch.data(), o.smooth, out.params.binarize);
    if (s != topogrid::status::ok)
      throw pipeline_problem{std::string("smoothing: ") + topogrid::status_name(s)};
    out.cells.swap(scratch);
  }
}

void choose_origin(pipeline_output& out, const occupancy_map& map, const cli_options& o) {
  int64_t x = 0, y = 0;
  if (o.origin_world) {
    if (!map.has_world())
      throw pipeline_problem{"--origin-world needs a YAML map (a plain image has no world frame)"};
    if (!map.world_to_pixel(o.origin_world->x, o.origin_world->y, x, y))
      throw pipeline_problem{"--origin-world (" + number_text(o.origin_world->x) + ", " +
                             number_text(o.origin_world->y) + ") is outside the map"};
  } else if (o.origin_px) {
    // Checked as doubles before the conversion: 1e300 has no int64 value.
    if (!within(o.origin_px->x, 0, map.width - 1) || !within(o.origin_px->y, 0, map.height - 1))
      throw pipeline_problem{"origin (" + number_text(o.origin_px->x) + ", " + number_text(o.origin_px->y) +
                             ") is outside the " + std::to_string(map.width) + "x" +
                             std::to_string(map.height) + " grid"};
    x = static_cast<int64_t>(o.origin_px->x);
    y = static_cast<int64_t>(o.origin_px->y);
  } else {
    int32_t dx = 0, dy = 0;
    // The robot's square: side 2 * ceil(D) + 1 pixels around the origin, all known free.
    const int32_t k = static_cast<int32_t>((out.params.robot_radius_half_px + 1) / 2);
    if (!default_origin(out.cells, map.width, map.height, out.params.binarize, k, dx, dy))
      throw pipeline_problem{"no free pixel for the wavefront origin"};
    out.params.origin_x = dx;
    out.params.origin_y = dy;
    out.origin_was_default = true;
    return;
  }
  if (x < 0 || y < 0 || x >= map.width || y >= map.height)
    throw pipeline_problem{"origin (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                           std::to_string(map.width) + "x" + std::to_string(map.height) + " grid"};
  out.params.origin_x = static_cast<int32_t>(x);
  out.params.origin_y = static_cast<int32_t>(y);
}

void resolve_lengths(pipeline_output& out, const occupancy_map& map, const cli_options& o) {
  const double robot_px = to_px(*o.robot_radius, map, o);
  if (robot_px > topogrid::max_half_px / 2.0) throw pipeline_problem{"--robot-radius is over the limit"};
  out.params.robot_radius_half_px = length_to_half_px(robot_px);
  if (out.params.robot_radius_half_px < 2)
    throw pipeline_problem{"--robot-radius is under one pixel (" + std::to_string(robot_px) + " px)"};
  if (o.egvg) {
    const double l_px = to_px(*o.egvg, map, o);
    if (l_px > topogrid::max_half_px / 2.0) throw pipeline_problem{"--egvg is over the limit"};
    out.params.egvg_distance_half_px = length_to_half_px(l_px);
  }
  double range_px = o.range ? to_px(*o.range, map, o)
                            : static_cast<double>(map.width < map.height ? map.width : map.height);
  range_px = ceil(range_px - 1e-9);
  if (range_px < 1) throw pipeline_problem{"--range is under one pixel"};
  // A range past the largest grid side reaches no further: clamp instead of refusing.
  out.params.range_px = range_px > topogrid::max_side ? topogrid::max_side : static_cast<int32_t>(range_px);
}

void run_graph(pipeline_output& out) {
  // Pools sized from the skeleton: no list can hold more entries than there are edge pixels
  // (plus slack for the vertex-cluster centres), so truncation means a bug, not a full pool.
  const uint32_t n = out.ws.edges + 16u;
  out.vertices.resize(n);
  out.edges.resize(2u * n);
  out.pixels.resize(n);
  std::vector<topogrid::graph_vertex_pixel> vertex_pixels(2u * n);
  std::vector<topogrid::graph_cluster_work> clusters(n);
  std::vector<topogrid::graph_queue_item> queue(n);
  topogrid::graph_pools pools;
  pools.vertices = out.vertices.data();
  pools.max_vertices = n;
  pools.clusters = clusters.data();
  pools.edges = out.edges.data();
  pools.max_edges = 2u * n;
  pools.pixels = out.pixels.data();
  pools.max_pixels = n;
  pools.vertex_pixels = vertex_pixels.data();
  pools.max_vertex_pixels = 2u * n;
  pools.queue = queue.data();
  pools.max_queue = n;
  const topogrid::status s = topogrid::build_graph(out.ws, out.graph_params, pools, out.graph);
  if (s == topogrid::status::truncated) {
    out.truncated = true;
  } else if (s != topogrid::status::ok) {
    throw pipeline_problem{std::string("graph: ") + topogrid::status_name(s)};
  }
  out.vertices.resize(out.graph.vertex_count);
  out.edges.resize(out.graph.edge_count);
  out.pixels.resize(out.graph.pixel_count);
}

}  // namespace

uint32_t length_to_half_px(double px) {
  // The small tolerance keeps 0.25 m / 0.05 m = 5.000000000000001 px at 10 half pixels.
  const double half = ceil(2.0 * px - 1e-9);
  return half <= 0 ? 0u : static_cast<uint32_t>(half);
}

bool default_origin(const std::vector<int8_t>& cells, int32_t width, int32_t height,
                    const topogrid::binarize_params& b, int32_t half_side, int32_t& ox, int32_t& oy) {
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
  using R = result<pipeline_output>;
  pipeline_output out;
  try {
    out.params.binarize = topogrid::occupancy_grid_binarization(o.unknown);
    out.params.all_occupied = o.all_occupied;
    out.graph_params.keep = o.keep;
    out.cells = map.cells;
    resolve_lengths(out, map, o);

    const auto t1 = clock_type::now();
    apply_filters(out, map, o);
    if (o.median || o.smooth) out.times.filter = micros_since(t1);

    choose_origin(out, map, o);

    out.storage.resize(static_cast<size_t>(map.width) * static_cast<size_t>(map.height));
    topogrid::status s =
        topogrid::workspace_init(out.ws, out.storage.data(), out.storage.size(), map.width, map.height);
    if (s != topogrid::status::ok) throw pipeline_problem{core_problem(s, out.params, map)};
    topogrid::grid_view<int8_t> grid;
    grid.cells = out.cells.data();
    grid.width = map.width;
    grid.height = map.height;

    auto t = clock_type::now();
    s = topogrid::wavefront(grid, out.params, out.ws);
    out.times.wavefront = micros_since(t);
    if (s != topogrid::status::ok) throw pipeline_problem{core_problem(s, out.params, map)};
    t = clock_type::now();
    s = topogrid::vector_distance_map(out.ws);
    out.times.vedm = micros_since(t);
    if (s != topogrid::status::ok) throw pipeline_problem{core_problem(s, out.params, map)};
    t = clock_type::now();
    s = topogrid::edge_test(out.ws, out.params);
    out.times.edges = micros_since(t);
    if (s != topogrid::status::ok) throw pipeline_problem{core_problem(s, out.params, map)};

    t = clock_type::now();
    run_graph(out);
    out.times.graph = micros_since(t);
  } catch (const pipeline_problem& p) {
    return R::failure(o.map_path + ": " + p.what);
  }
  return R::success(std::move(out));
}

}  // namespace topogrid_host
