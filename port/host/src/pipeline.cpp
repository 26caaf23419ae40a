#include "topogrid_host/pipeline.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include <unistd.h>

#include <chrono>
#include <memory>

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

void choose_origin(pipeline_output& out, const occupancy_map& map, const cli_options& o,
                   const std::vector<int8_t>& cells) {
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
    if (!default_origin(cells, map.width, map.height, out.params.binarize, k, dx, dy))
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

// Graph pool capacities (counts of elements).
struct pool_sizes {
  uint32_t vertices, edges, pixels, vertex_pixels, queue;
  uint64_t bytes() const { return topogrid::graph_pool_bytes(vertices, edges, pixels, vertex_pixels, queue); }
};

// No list can hold more entries than there are edge pixels, n (plus slack for the cluster
// centres): the largest the pools ever need to be. 128 bytes per edge pixel, most of it unused
// on real maps, so the pools start smaller and grow (grow_pools) when build_graph finds one full.
pool_sizes largest_pools(uint32_t edge_pixels) {
  const uint32_t n = edge_pixels + 16u;
  return {n, 2u * n, n, 2u * n, n};
}

pool_sizes first_pools(uint32_t edge_pixels) {
  const pool_sizes most = largest_pools(edge_pixels);
  const uint32_t n = edge_pixels / 8u + 1024u;
  auto at_most = [](uint32_t v, uint32_t cap) { return v < cap ? v : cap; };
  // The pixel pool holds the kept edges' pixels, nearly all of the skeleton, at 4 bytes each.
  return {at_most(n, most.vertices), at_most(2u * n, most.edges), most.pixels,
          at_most(2u * n, most.vertex_pixels), at_most(n, most.queue)};
}

// After a truncated build: doubles the pools that were at least half used (all of them when
// none was), each up to its largest size. False when none can grow.
bool grow_pools(pool_sizes& s, const topogrid::graph_result& used, uint32_t edge_pixels) {
  const pool_sizes most = largest_pools(edge_pixels);
  uint32_t* const caps[] = {&s.vertices, &s.edges, &s.pixels, &s.vertex_pixels, &s.queue};
  const uint32_t uses[] = {used.vertex_count, used.edge_count, used.pixel_count, used.vertex_pixels_used,
                           used.queue_used};
  const uint32_t limits[] = {most.vertices, most.edges, most.pixels, most.vertex_pixels, most.queue};
  bool any_busy = false;
  for (int i = 0; i < 5; ++i) any_busy = any_busy || (uses[i] >= *caps[i] / 2 && *caps[i] < limits[i]);
  bool grew = false;
  for (int i = 0; i < 5; ++i) {
    if (*caps[i] >= limits[i] || (any_busy && uses[i] < *caps[i] / 2)) continue;
    const uint64_t doubled = uint64_t(*caps[i]) * 2u;
    *caps[i] = doubled < limits[i] ? static_cast<uint32_t>(doubled) : limits[i];
    grew = true;
  }
  return grew;
}

// Pools the size of `s`, allocated uninitialised (build_graph writes before it reads).
struct graph_pool_storage {
  std::unique_ptr<topogrid::graph_vertex[]> vertices;
  std::unique_ptr<topogrid::graph_cluster_work[]> clusters;
  std::unique_ptr<topogrid::graph_edge[]> edges;
  std::unique_ptr<topogrid::graph_pixel[]> pixels;
  std::unique_ptr<topogrid::graph_vertex_pixel[]> vertex_pixels;
  std::unique_ptr<topogrid::graph_queue_item[]> queue;

  topogrid::graph_pools allocate(const pool_sizes& s) {
    *this = graph_pool_storage();  // the old pools go before the new ones come
    vertices.reset(new topogrid::graph_vertex[s.vertices]);
    clusters.reset(new topogrid::graph_cluster_work[s.vertices]);
    edges.reset(new topogrid::graph_edge[s.edges]);
    pixels.reset(new topogrid::graph_pixel[s.pixels]);
    vertex_pixels.reset(new topogrid::graph_vertex_pixel[s.vertex_pixels]);
    queue.reset(new topogrid::graph_queue_item[s.queue]);
    topogrid::graph_pools p;
    p.vertices = vertices.get();
    p.max_vertices = s.vertices;
    p.clusters = clusters.get();
    p.edges = edges.get();
    p.max_edges = s.edges;
    p.pixels = pixels.get();
    p.max_pixels = s.pixels;
    p.vertex_pixels = vertex_pixels.get();
    p.max_vertex_pixels = s.vertex_pixels;
    p.queue = queue.get();
    p.max_queue = s.queue;
    return p;
  }
};

// Steps 6-10 with pools that grow within `budget` bytes. Returns the time of build_graph alone.
int64_t run_graph(pipeline_output& out, uint64_t budget) {
  pool_sizes sizes = first_pools(out.ws.edges);
  // Less room than the first guess: pools that fit (build_graph then says truncated).
  while (sizes.bytes() > budget && sizes.vertices > 1) {
    sizes = {sizes.vertices / 2u, sizes.edges / 2u, sizes.pixels / 2u, sizes.vertex_pixels / 2u,
             sizes.queue / 2u};
    uint32_t* const all[] = {&sizes.vertices, &sizes.edges, &sizes.pixels, &sizes.vertex_pixels,
                             &sizes.queue};
    for (uint32_t* v : all) *v = *v ? *v : 1u;
    out.memory_full = true;
  }
  graph_pool_storage storage;
  int64_t build_us = 0;
  topogrid::status s;
  for (;;) {
    const topogrid::graph_pools pools = storage.allocate(sizes);
    out.pool_bytes = sizes.bytes();
    const auto t = clock_type::now();
    s = topogrid::build_graph(out.ws, out.graph_params, pools, out.graph);
    build_us += micros_since(t);
    if (s != topogrid::status::truncated) break;
    pool_sizes bigger = sizes;
    if (!grow_pools(bigger, out.graph, out.ws.edges)) break;
    if (bigger.bytes() > budget) {
      out.memory_full = true;
      break;
    }
    sizes = bigger;
  }
  if (s == topogrid::status::truncated) {
    out.truncated = true;
  } else if (s != topogrid::status::ok) {
    throw pipeline_problem{std::string("graph: ") + topogrid::status_name(s)};
  } else {
    out.memory_full = false;
  }
  out.vertices.assign(storage.vertices.get(), storage.vertices.get() + out.graph.vertex_count);
  out.edges.assign(storage.edges.get(), storage.edges.get() + out.graph.edge_count);
  out.pixels.assign(storage.pixels.get(), storage.pixels.get() + out.graph.pixel_count);
  return build_us;
}

}  // namespace

uint64_t run_memory_bytes(int32_t width, int32_t height, const cli_options& o) {
  const uint64_t px = uint64_t(width > 0 ? width : 0) * uint64_t(height > 0 ? height : 0);
  uint64_t bytes = px * (sizeof(int8_t) + sizeof(topogrid::cell<int16_t>));  // cells, workspace
  if (o.median || o.smooth) bytes += 2 * px;                                 // filtered grid, scratch
  if (!o.vedm_path.empty()) bytes += 4 * px;                                 // the dump, 2 x int16 per pixel
  // Pictures: RGB at up to 4 picture pixels per map pixel on small maps (pictures.cpp), then
  // the PNG (at worst a little over the raw bytes) and, for the SVG, its base64.
  const int32_t side = width > height ? width : height;
  const uint64_t scale = side > 0 && 1200 / side >= 4 ? 4 : side > 0 && 1200 / side > 1 ? 1200 / side : 1;
  const uint64_t rgb = 3 * px * scale * scale;
  if (!o.png_path.empty()) bytes += 2 * rgb + (rgb >> 6);
  if (!o.svg_path.empty()) bytes += 2 * rgb + (rgb >> 6) + (rgb * 4) / 3;
  return bytes;
}

uint64_t default_max_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  uint64_t ram =
      pages > 0 && page > 0 ? uint64_t(pages) * uint64_t(page) : uint64_t(8) << 30;  // no answer: 8 GiB
  // In a container the cgroup's limit (v2) is the machine's RAM as far as this process goes.
  if (FILE* f = fopen("/sys/fs/cgroup/memory.max", "r")) {
    unsigned long long limit = 0;
    if (fscanf(f, "%llu", &limit) == 1 && limit > 0 && limit < ram) ram = limit;
    fclose(f);
  }
  return ram / 2;
}

uint64_t max_memory_bytes(const cli_options& o) {
  return o.max_memory_bytes ? o.max_memory_bytes : default_max_memory_bytes();
}

uint32_t length_to_half_px(double px) {
  // The small tolerance keeps 0.25 m / 0.05 m = 5.000000000000001 px at 10 half pixels.
  const double half = ceil(2.0 * px - 1e-9);
  return half <= 0 ? 0u : static_cast<uint32_t>(half);
}

namespace {

// The free pixel nearest the centre among those that pass a test, searched in growing boxes
// around the centre instead of over the whole grid: a box's best pixel is the grid's best when
// every pixel outside the box is strictly farther (then no tie outside can come first in raster
// order either). Distances are in doubled coordinates, so the centre of an even side is exact.
// `passes(x, y, box)` answers for pixels of the box it was prepared for.
struct origin_search {
  const std::vector<int8_t>& cells;
  int32_t width, height;
  const topogrid::binarize_params& b;

  bool blocked(int32_t x, int32_t y) const {
    const int8_t v = cells[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
    return topogrid::is_occupied(v, b) || (b.has_unknown && v == b.unknown_value);
  }

  // k < 0: any pixel the policy counts free; k >= 0: the (2k+1) x (2k+1) square is all known-free.
  bool find(int32_t k, int32_t& ox, int32_t& oy) const {
    for (int64_t reach = 2 * int64_t(k > 0 ? k : 0) + 16;; reach *= 2) {
      const int32_t x0 = clamp((width - 1) / 2 - reach, width), x1 = clamp(width / 2 + reach, width);
      const int32_t y0 = clamp((height - 1) / 2 - reach, height), y1 = clamp(height / 2 + reach, height);
      int64_t best = 0;
      const bool found = best_in_box(k, x0, y0, x1, y1, best, ox, oy);
      // The nearest pixel outside the box, side by side (a side at the grid's border has none).
      int64_t outside = INT64_MAX;
      auto side = [&](bool present, int64_t doubled) {
        if (present && doubled * doubled < outside) outside = doubled * doubled;
      };
      side(x0 > 0, (width - 1) - 2 * int64_t(x0 - 1));
      side(x1 < width - 1, 2 * int64_t(x1 + 1) - (width - 1));
      side(y0 > 0, (height - 1) - 2 * int64_t(y0 - 1));
      side(y1 < height - 1, 2 * int64_t(y1 + 1) - (height - 1));
      if (outside == INT64_MAX) return found;  // the box is the whole grid
      if (found && best < outside) return true;
    }
  }

  static int32_t clamp(int64_t v, int32_t side) {
    return static_cast<int32_t>(v < 0 ? 0 : v > side - 1 ? side - 1 : v);
  }

  bool best_in_box(int32_t k, int32_t x0, int32_t y0, int32_t x1, int32_t y1, int64_t& best, int32_t& ox,
                   int32_t& oy) const {
    // A summed-area table of blocked() over the box and the k pixels around it tells in O(1)
    // whether a square is all known-free.
    const int32_t r = k > 0 ? k : 0;
    const int32_t wx0 = clamp(int64_t(x0) - r, width), wx1 = clamp(int64_t(x1) + r, width);
    const int32_t wy0 = clamp(int64_t(y0) - r, height), wy1 = clamp(int64_t(y1) + r, height);
    const size_t w1 = static_cast<size_t>(wx1 - wx0) + 2;
    std::vector<uint32_t> sat;
    if (k >= 0) {
      sat.assign(w1 * (static_cast<size_t>(wy1 - wy0) + 2), 0);
      for (int32_t y = wy0; y <= wy1; ++y) {
        uint32_t row = 0;
        const size_t j = static_cast<size_t>(y - wy0);
        for (int32_t x = wx0; x <= wx1; ++x) {
          const size_t i = static_cast<size_t>(x - wx0);
          row += blocked(x, y) ? 1u : 0u;
          sat[(j + 1) * w1 + i + 1] = sat[j * w1 + i + 1] + row;
        }
      }
    }
    auto square_is_free = [&](int32_t x, int32_t y) {
      if (x - k < 0 || y - k < 0 || x + k >= width || y + k >= height) return false;
      const size_t a0 = static_cast<size_t>(x - k - wx0), b0 = static_cast<size_t>(y - k - wy0);
      const size_t a1 = static_cast<size_t>(x + k + 1 - wx0), b1 = static_cast<size_t>(y + k + 1 - wy0);
      return sat[b1 * w1 + a1] - sat[b0 * w1 + a1] - sat[b1 * w1 + a0] + sat[b0 * w1 + a0] == 0;
    };
    bool found = false;
    for (int32_t y = y0; y <= y1; ++y) {
      for (int32_t x = x0; x <= x1; ++x) {
        const bool ok =
            k >= 0
                ? square_is_free(x, y)
                : !topogrid::is_occupied(
                      cells[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)], b);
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
    return found;
  }
};

}  // namespace

bool default_origin(const std::vector<int8_t>& cells, int32_t width, int32_t height,
                    const topogrid::binarize_params& b, int32_t half_side, int32_t& ox, int32_t& oy) {
  // The robot's square first, then a single known-free pixel, then any pixel counted free.
  const origin_search search{cells, width, height, b};
  return search.find(half_side, ox, oy) || search.find(0, ox, oy) || search.find(-1, ox, oy);
}

result<pipeline_output> run_pipeline(const occupancy_map& map, const cli_options& o) {
  using R = result<pipeline_output>;
  pipeline_output out;
  try {
    out.params.binarize = topogrid::occupancy_grid_binarization(o.unknown);
    out.params.all_occupied = o.all_occupied;
    out.graph_params.keep = o.keep;
    const bool filtered = o.median || o.smooth;
    if (filtered) out.cells = map.cells;  // step 1 writes a grid of its own; otherwise no copy
    const std::vector<int8_t>& cells = filtered ? out.cells : map.cells;
    resolve_lengths(out, map, o);

    const auto t1 = clock_type::now();
    apply_filters(out, map, o);
    if (o.median || o.smooth) out.times.filter = micros_since(t1);

    const auto t_origin = clock_type::now();
    choose_origin(out, map, o, cells);
    out.times.origin = micros_since(t_origin);

    out.storage =
        big_buffer<topogrid::cell<int16_t>>(static_cast<size_t>(map.width) * static_cast<size_t>(map.height));
    topogrid::status s =
        topogrid::workspace_init(out.ws, out.storage.data(), out.storage.size(), map.width, map.height);
    if (s != topogrid::status::ok) throw pipeline_problem{core_problem(s, out.params, map)};
    topogrid::grid_view<int8_t> grid;
    grid.cells = cells.data();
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

    const uint64_t fixed = run_memory_bytes(map.width, map.height, o);
    const uint64_t budget = max_memory_bytes(o);
    out.times.graph = run_graph(out, budget > fixed ? budget - fixed : 0);
  } catch (const pipeline_problem& p) {
    return R::failure(o.map_path + ": " + p.what);
  }
  return R::success(std::move(out));
}

}  // namespace topogrid_host
