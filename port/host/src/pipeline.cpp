#include "topogrid_host/pipeline.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include <unistd.h>

#include <chrono>
#include <memory>
#include <system_error>
#include <thread>
#include <utility>

#include "topogrid/detail/workspace_access.h"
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

// Millimetres for a length a map can have; %g for the absurd ones (1e300 has 300 digits).
std::string metres(double v) {
  char buf[32];
  snprintf(buf, sizeof buf, within(v, -1e9, 1e9) ? "%.3f" : "%g", v);
  return buf;
}

// --origin-world errors answer in the unit the user gave: metres, with the map's extent.
void check_world_origin(const pipeline_output& out, const occupancy_map& map, const int8_t* cells, point2 w,
                        int64_t x, int64_t y) {
  const std::string at = "--origin-world (" + metres(w.x) + ", " + metres(w.y) + ") m";
  if (x < 0 || y < 0 || x >= map.width || y >= map.height) {
    const double res = *map.resolution;
    throw pipeline_problem{at + " is outside the map (x " + metres(map.origin_x) + " .. " +
                               metres(map.origin_x + map.width * res) + " m, y " + metres(map.origin_y) +
                               " .. " + metres(map.origin_y + map.height * res) + " m)",
                           topogrid::status::origin_outside};
  }
  if (topogrid::is_occupied(
          cells[static_cast<size_t>(y) * static_cast<size_t>(map.width) + static_cast<size_t>(x)],
          out.params.binarize))
    throw pipeline_problem{
        at + " is on an occupied pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")",
        topogrid::status::origin_occupied};
}

void choose_origin(pipeline_output& out, const occupancy_map& map, const cli_options& o,
                   const int8_t* cells) {
  int64_t x = 0, y = 0;
  if (o.origin_world) {
    if (!map.has_world())
      throw pipeline_problem{"--origin-world needs a YAML map (a plain image has no world frame)"};
    const bool inside = map.world_to_pixel(o.origin_world->x, o.origin_world->y, x, y);
    check_world_origin(out, map, cells, *o.origin_world, inside ? x : -1, y);
  } else if (o.origin_px) {
    // Checked as doubles before the conversion: 1e300 has no int64 value.
    if (!within(o.origin_px->x, 0, map.width - 1) || !within(o.origin_px->y, 0, map.height - 1))
      throw pipeline_problem{"origin (" + number_text(o.origin_px->x) + ", " + number_text(o.origin_px->y) +
                                 ") is outside the " + std::to_string(map.width) + "x" +
                                 std::to_string(map.height) + " grid",
                             topogrid::status::origin_outside};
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

// The host sizes the graph pools from the skeleton, not for the worst case: they start small
// and grow (doubling the busy ones) when build_graph reports a full pool, within the memory
// budget. graph_pool_sizes_for_skeleton is the most any skeleton of that size can need.
topogrid::graph_pool_sizes first_pools(uint32_t edge_pixels) {
  const topogrid::graph_pool_sizes most = topogrid::graph_pool_sizes_for_skeleton(edge_pixels);
  const uint32_t n = edge_pixels / 8u + 1024u;
  auto at_most = [](uint32_t v, uint32_t cap) { return v < cap ? v : cap; };
  // The pixel pool holds the kept edges' pixels and their joins, nearly all of the skeleton.
  return {at_most(n, most.vertices), at_most(2u * n, most.edges), most.pixels,
          at_most(2u * n, most.vertex_pixels), at_most(n, most.queue)};
}

// After a truncated build: doubles the pools that were at least half used (all of them when
// none was), each up to its largest size. False when none can grow.
bool grow_pools(topogrid::graph_pool_sizes& s, const topogrid::graph_result& used, uint32_t edge_pixels) {
  const topogrid::graph_pool_sizes most = topogrid::graph_pool_sizes_for_skeleton(edge_pixels);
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

// v = the first n items of `from`, in pages offered for huge pages before the copy touches them.
template <typename T>
void copy_huge(std::vector<T>& v, const T* from, uint32_t n) {
  v.clear();
  v.reserve(n);
  advise_huge_pages(v.data(), size_t(n) * sizeof(T));
  v.assign(from, from + n);
}

// Steps 6-10 with pools that grow within `budget` bytes, carved from one uninitialised buffer
// (build_graph writes before it reads). Returns the time of build_graph alone.
int64_t run_graph(pipeline_output& out, uint64_t budget) {
  topogrid::graph_pool_sizes sizes = first_pools(out.ws.edges());
  // Less room than the first guess: pools that fit (build_graph then says truncated).
  while (topogrid::graph_pool_bytes(sizes) > budget && sizes.vertices > 1) {
    uint32_t* const all[] = {&sizes.vertices, &sizes.edges, &sizes.pixels, &sizes.vertex_pixels,
                             &sizes.queue};
    for (uint32_t* v : all) *v = *v / 2u ? *v / 2u : 1u;
    out.memory_full = true;
  }
  // The optional list of edge pixels (graph.h): steps 7-9 visit them instead of scanning a box.
  // Both in huge pages (big_buffer.h): at 4000x4000 the pools are 8-22 MB, which in 4 KiB pages
  // cost a few thousand page faults while build_graph first writes them.
  big_buffer<topogrid::graph_pixel> edge_list(out.ws.edges() + 1u);
  big_buffer<uint64_t> buffer;
  topogrid::graph_pools pools;
  int64_t build_us = 0;
  topogrid::status s;
  for (;;) {
    const size_t bytes = topogrid::graph_pool_bytes(sizes);
    buffer = big_buffer<uint64_t>();  // the old pools go before the new ones come
    buffer = big_buffer<uint64_t>((bytes + 7u) / 8u);
    const topogrid::status carved =
        topogrid::carve_graph_pools(buffer.data(), (bytes + 7u) / 8u * 8u, sizes, pools);
    if (carved != topogrid::status::ok)
      throw pipeline_problem{std::string("graph: ") + topogrid::status_name(carved), carved};
    pools.edge_list = edge_list.data();
    pools.max_edge_list = out.ws.edges();
    out.pool_bytes = bytes;
    const auto t = clock_type::now();
    s = topogrid::build_graph(out.ws, out.graph_params, pools, out.graph);
    build_us += micros_since(t);
    if (s != topogrid::status::truncated) break;
    topogrid::graph_pool_sizes bigger = sizes;
    if (!grow_pools(bigger, out.graph, out.ws.edges())) break;
    if (topogrid::graph_pool_bytes(bigger) > budget) {
      out.memory_full = true;
      break;
    }
    sizes = bigger;
  }
  if (s == topogrid::status::truncated) {
    out.truncated = true;
  } else if (s != topogrid::status::ok) {
    throw pipeline_problem{std::string("graph: ") + topogrid::status_name(s), s};
  } else {
    out.memory_full = false;
  }
  copy_huge(out.vertices, pools.vertices, out.graph.vertex_count);
  copy_huge(out.edges, pools.edges, out.graph.edge_count);
  copy_huge(out.pixels, pools.pixels, out.graph.pixel_count);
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
  const int8_t* cells;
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
    // whether a square is all known-free. Its rows are made as the scan reaches them and only
    // the 2k + 2 a square reads are kept (a ring), so the table stays small and in the cache
    // instead of a fresh buffer of the box's size (megabytes of page faults on a large map).
    const int32_t r = k > 0 ? k : 0;
    const int32_t wx0 = clamp(int64_t(x0) - r, width), wx1 = clamp(int64_t(x1) + r, width);
    const int32_t wy0 = clamp(int64_t(y0) - r, height), wy1 = clamp(int64_t(y1) + r, height);
    const size_t w1 = static_cast<size_t>(wx1 - wx0) + 2;
    const size_t rows = static_cast<size_t>(wy1 - wy0) + 2;  // table rows 0 (zeros) .. wy1 - wy0 + 1
    const size_t ring = k >= 0 ? (2 * size_t(r) + 2 < rows ? 2 * size_t(r) + 2 : rows) : 0;
    std::vector<uint32_t> sat(ring * w1, 0);
    size_t made = 1;  // table rows below `made` are in the ring (row 0: the zeros assign left)
    auto table_row = [&](size_t j) { return &sat[(j % ring) * w1]; };
    auto make_rows_to = [&](size_t last) {
      for (; made <= last; ++made) {
        uint32_t* const out = table_row(made);
        const uint32_t* const above = table_row(made - 1);
        const int32_t y = wy0 + static_cast<int32_t>(made) - 1;
        uint32_t run = 0;
        out[0] = 0;
        for (int32_t x = wx0; x <= wx1; ++x) {
          const size_t i = static_cast<size_t>(x - wx0);
          run += blocked(x, y) ? 1u : 0u;
          out[i + 1] = above[i + 1] + run;
        }
      }
    };
    const uint32_t* b0_row = nullptr;
    const uint32_t* b1_row = nullptr;
    auto square_is_free = [&](int32_t x, int32_t y) {
      if (x - k < 0 || y - k < 0 || x + k >= width || y + k >= height) return false;
      const size_t a0 = static_cast<size_t>(x - k - wx0), a1 = static_cast<size_t>(x + k + 1 - wx0);
      return b1_row[a1] - b0_row[a1] - b1_row[a0] + b0_row[a0] == 0;
    };
    bool found = false;
    for (int32_t y = y0; y <= y1; ++y) {
      if (k >= 0) {
        if (y - k < 0 || y + k >= height) continue;  // no square of this row fits in the grid
        const size_t b0 = static_cast<size_t>(y - k - wy0), b1 = static_cast<size_t>(y + k + 1 - wy0);
        make_rows_to(b1);
        b0_row = table_row(b0);
        b1_row = table_row(b1);
      }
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

bool default_origin(const int8_t* cells, int32_t width, int32_t height, const topogrid::binarize_params& b,
                    int32_t half_side, int32_t& ox, int32_t& oy) {
  // The robot's square first, then a single known-free pixel, then any pixel counted free.
  const origin_search search{cells, width, height, b};
  return search.find(half_side, ox, oy) || search.find(0, ox, oy) || search.find(-1, ox, oy);
}

workspace_ahead::~workspace_ahead() {
  finish();
}

void workspace_ahead::start(int32_t width, int32_t height) {
  finish();
  storage_ = big_buffer<topogrid::cell<int16_t>>(static_cast<size_t>(width) * static_cast<size_t>(height));
  width_ = width;
  height_ = height;
  char* const bytes = reinterpret_cast<char*>(storage_.data());
  const size_t size = storage_.size() * sizeof(topogrid::cell<int16_t>);
  try {
    toucher_ = std::thread([this, bytes, size] {
      const auto t = clock_type::now();
      // One write a 4 KiB page faults it in (a whole huge page where the kernel gave one).
      for (size_t i = 0; i < size; i += 4096) static_cast<volatile char*>(bytes)[i] = 0;
      touch_us_ = micros_since(t);
    });
  } catch (const std::system_error&) {
    // No second thread: the core touches the pages itself, as without workspace_ahead.
  }
}

void workspace_ahead::finish() {
  if (toucher_.joinable()) toucher_.join();
}

big_buffer<topogrid::cell<int16_t>> workspace_ahead::take(int32_t width, int32_t height,
                                                          step_times_us& times) {
  const auto t = clock_type::now();
  finish();
  times.ahead_wait = micros_since(t);
  times.ahead_touch = touch_us_;
  if (width != width_ || height != height_) return {};
  width_ = height_ = 0;
  return std::move(storage_);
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

    const auto t1 = clock_type::now();
    const int8_t* cells = apply_filters(out, map, o, in.cells ? in.cells : map.cells.data());
    if (o.median || o.smooth) out.times.filter = micros_since(t1);

    const auto t_origin = clock_type::now();
    choose_origin(out, map, o, cells);
    out.times.origin = micros_since(t_origin);

    if (in.ahead) out.storage = in.ahead->take(map.width, map.height, out.times);
    if (!out.storage.data())
      out.storage = big_buffer<topogrid::cell<int16_t>>(static_cast<size_t>(map.width) *
                                                        static_cast<size_t>(map.height));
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

    const uint64_t fixed = run_memory_bytes(map.width, map.height, o);
    const uint64_t budget = max_memory_bytes(o);
    out.times.graph = run_graph(out, budget > fixed ? budget - fixed : 0);
  } catch (const pipeline_problem& p) {
    if (why) *why = p.code;
    return R::failure(o.map_path + ": " + p.what);
  }
  if (why) *why = topogrid::status::ok;
  return R::success(std::move(out));
}

}  // namespace topogrid_host
