#include "frame_cases.h"

#include <stdio.h>

#include <random>

#include "topogrid/steps.h"
#include "topogrid_host/map.h"
#include "vedm_pairs_model.h"

namespace hls_check {
namespace {

// Runs steps 3-4 of the core and keeps the zone box.
frame_case run_core(const std::string& name, const std::vector<int8_t>& grid, int gw, int gh,
                    const topogrid::skeleton_params& p) {
  frame_case c;
  c.name = name;
  std::vector<topogrid::cell<int16_t>> cells(static_cast<size_t>(gw) * static_cast<size_t>(gh));
  topogrid::workspace<int16_t> ws;
  topogrid::grid_view<int8_t> view;
  view.cells = grid.data();
  view.width = gw;
  view.height = gh;
  if (topogrid::workspace_init(ws, cells.data(), cells.size(), gw, gh) != topogrid::status::ok ||
      topogrid::wavefront(view, p, ws) != topogrid::status::ok) {
    return c;  // w == 0: the caller reports it
  }
  // The kernel's input is what step 3 leaves; step 4 then overwrites dx, dy in place.
  c.w = ws.box().width();
  c.h = ws.box().height();
  for (int y = ws.box().y0; y <= ws.box().y1; ++y)
    for (int x = ws.box().x0; x <= ws.box().x1; ++x)
      c.classes.push_back(
          static_cast<uint8_t>(ws.at(x, y).flags & (topogrid::flag::reached | topogrid::flag::seed)));
  c.pairs = topogrid_test::pairs_needed(c.classes, c.w, c.h).pairs;
  if (topogrid::vector_distance_map(ws) != topogrid::status::ok) {
    c.w = 0;
    return c;
  }
  for (int y = ws.box().y0; y <= ws.box().y1; ++y)
    for (int x = ws.box().x0; x <= ws.box().x1; ++x) {
      c.dx.push_back(ws.at(x, y).dx);
      c.dy.push_back(ws.at(x, y).dy);
    }
  // Step 5 with a D and an L that depend on the case (its name), small enough that thin
  // passages and the Extended GVG boundary both occur.
  static const uint32_t robots[] = {2, 3, 4, 5, 6, 8, 11, 16};
  static const uint32_t egvgs[] = {0, 0, 6, 9, 14, 20};
  uint32_t h = 0;
  for (char ch : name) h = h * 31u + static_cast<unsigned char>(ch);
  topogrid::skeleton_params p5 = p;
  p5.robot_radius_half_px = robots[h % 8u];
  p5.egvg_distance_half_px = egvgs[(h / 8u) % 6u];
  if (topogrid::edge_test(ws, p5) != topogrid::status::ok) {
    c.w = 0;
    return c;
  }
  c.robot_half = p5.robot_radius_half_px;
  c.egvg_half = p5.egvg_distance_half_px;
  for (int y = ws.box().y0; y <= ws.box().y1; ++y)
    for (int x = ws.box().x0; x <= ws.box().x1; ++x)
      c.edge.push_back((ws.at(x, y).flags & topogrid::flag::edge) ? 1 : 0);
  return c;
}

topogrid::skeleton_params base_params(int origin_x, int origin_y, int range) {
  topogrid::skeleton_params p;
  p.origin_x = origin_x;
  p.origin_y = origin_y;
  p.range_px = range;
  p.robot_radius_half_px = 2;
  return p;
}

// The map's OccupancyGrid cells, read as the command line reads a plain image.
bool read_map_cells(const std::string& path, int& w, int& h, std::vector<int8_t>& cells) {
  topogrid_host::result<topogrid_host::occupancy_map> map = topogrid_host::read_plain_image_map(path);
  if (!map.ok()) return false;
  w = map.value.width;
  h = map.value.height;
  cells = std::move(map.value.cells);
  return true;
}

}  // namespace

frame_case random_case(uint32_t seed, int max_w, int max_h, int occupied_percent, bool all_occupied,
                       bool exact_size) {
  std::mt19937 rng(seed);
  const int gw = exact_size ? max_w : std::uniform_int_distribution<int>(1, max_w)(rng);
  const int gh = exact_size ? max_h : std::uniform_int_distribution<int>(1, max_h)(rng);
  std::vector<int8_t> grid(static_cast<size_t>(gw) * static_cast<size_t>(gh));
  std::uniform_int_distribution<int> percent(0, 99);
  for (int8_t& v : grid) v = percent(rng) < occupied_percent ? 50 : -50;  // log-odds, threshold 0
  const int ox = std::uniform_int_distribution<int>(0, gw - 1)(rng);
  const int oy = std::uniform_int_distribution<int>(0, gh - 1)(rng);
  grid[static_cast<size_t>(oy) * static_cast<size_t>(gw) + static_cast<size_t>(ox)] = -50;
  // A range that sometimes cuts the grid, sometimes covers it.
  const int range = exact_size ? gw + gh : std::uniform_int_distribution<int>(1, gw + gh)(rng);
  topogrid::skeleton_params p = base_params(ox, oy, range);
  p.all_occupied = all_occupied;
  char name[96];
  snprintf(name, sizeof name, "random seed %u %dx%d occ %d%% %s", seed, gw, gh, occupied_percent,
           all_occupied ? "all_occupied" : "wavefront");
  return run_core(name, grid, gw, gh, p);
}

frame_case single_seed_case(uint32_t seed, int max_w, int max_h) {
  std::mt19937 rng(seed);
  const int max_r = ((max_w < max_h ? max_w : max_h) - 5) / 2;
  const int range = std::uniform_int_distribution<int>(3, max_r)(rng);
  const int gw = 2 * range + 5, gh = 2 * range + 5, ox = gw / 2, oy = gh / 2;
  std::vector<int8_t> grid(static_cast<size_t>(gw) * static_cast<size_t>(gh), -50);
  // One wall pixel just outside the range circle, below the origin, whose only reached
  // neighbours lie in the row above: the forward pass never sees it, so a pair of passes
  // cannot carry its vector to the rows below it (tests/fuzz/README.md, finding 1).
  const int r2 = range * range;
  for (int b = range - 1; b >= 1; --b) {
    int a = 0;
    while (a * a + b * b <= r2) ++a;
    if (a * a + (b - 1) * (b - 1) > r2) continue;
    const int wx = ox + (seed % 2 ? a + 1 : -a - 1), wy = oy + b;
    grid[static_cast<size_t>(wy) * static_cast<size_t>(gw) + static_cast<size_t>(wx)] = 50;
    break;
  }
  char name[96];
  snprintf(name, sizeof name, "single seed %u %dx%d r %d", seed, gw, gh, range);
  return run_core(name, grid, gw, gh, base_params(ox, oy, range));
}

bool map_crop_case(const std::string& pgm_path, int x0, int y0, int w, int h, frame_case& out) {
  int mw = 0, mh = 0;
  std::vector<int8_t> cells;
  if (!read_map_cells(pgm_path, mw, mh, cells) || x0 + w > mw || y0 + h > mh) return false;
  std::vector<int8_t> grid(static_cast<size_t>(w) * static_cast<size_t>(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      grid[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)] =
          cells[static_cast<size_t>(y0 + y) * static_cast<size_t>(mw) + static_cast<size_t>(x0 + x)];
    }
  // The free pixel nearest the centre (L1), as a robot position.
  int best = -1, ox = 0, oy = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (grid[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)] != 0) continue;
      const int d = abs(x - w / 2) + abs(y - h / 2);
      if (best < 0 || d < best) {
        best = d;
        ox = x;
        oy = y;
      }
    }
  topogrid::skeleton_params p = base_params(ox, oy, w + h);
  p.all_occupied = best < 0;
  p.binarize = topogrid::occupancy_grid_binarization(topogrid::unknown_policy::free);
  const size_t slash = pgm_path.find_last_of('/');
  char name[160];
  snprintf(name, sizeof name, "%s crop (%d,%d) %dx%d", pgm_path.substr(slash + 1).c_str(), x0, y0, w, h);
  out = run_core(name, grid, w, h, p);
  return out.w > 0;
}

std::vector<frame_case> standard_cases(int max_w, int max_h, int random_count, const std::string& maps_dir) {
  std::vector<frame_case> cases;
  static const int occupancy[] = {0, 3, 10, 30, 60, 95};
  for (int i = 0; i < random_count; ++i) {
    cases.push_back(
        random_case(1000u + static_cast<uint32_t>(i), max_w, max_h, occupancy[i % 6], i % 3 == 0));
  }
  for (uint32_t i = 0; i < 24; ++i) cases.push_back(single_seed_case(3000u + i, max_w, max_h));
  static const char* maps[] = {"aces3_austin", "aws_small_house", "intel_lab", "mit_csail",
                               "nav2_depot",   "nav2_warehouse",  "tb3_world", "willow_garage"};
  for (const char* m : maps) {
    int mw = 0, mh = 0;
    std::vector<int8_t> cells;
    const std::string path = maps_dir + "/" + m + ".pgm";
    if (!read_map_cells(path, mw, mh, cells)) {
      frame_case missing;
      missing.name = path + " (unreadable)";
      cases.push_back(missing);
      continue;
    }
    const int w = mw < max_w ? mw : max_w, h = mh < max_h ? mh : max_h;
    // Three crops along the diagonal: the middle of a map holds the most structure.
    for (int k = 1; k <= 3; ++k) {
      frame_case c;
      if (!map_crop_case(path, (mw - w) * k / 4, (mh - h) * k / 4, w, h, c)) c.name = path + " (crop failed)";
      cases.push_back(c);
    }
  }
  return cases;
}

}  // namespace hls_check
