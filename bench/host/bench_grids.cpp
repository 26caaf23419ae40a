// Grids of the host benchmark (see bench_grids.h).
#include "bench_grids.h"

#include <stdio.h>
#include <stdlib.h>

#include "pgm_fixture.h"

using topogrid_test::drawn_grid;
using topogrid_test::kFree;
using topogrid_test::kUnknown;
using topogrid_test::kWall;

namespace topogrid_bench {
namespace {

drawn_grid crop(const drawn_grid& map, int32_t size, int32_t cx, int32_t cy) {
  drawn_grid out(size, size, kUnknown);
  for (int32_t y = 0; y < size; ++y)
    for (int32_t x = 0; x < size; ++x) {
      const int32_t sx = cx - size / 2 + x, sy = cy - size / 2 + y;
      if (sx >= 0 && sy >= 0 && sx < map.width && sy < map.height)
        out.at(x, y) =
            map.cells[static_cast<size_t>(sy) * static_cast<size_t>(map.width) + static_cast<size_t>(sx)];
    }
  return out;
}

// The whole map resampled (nearest cell) to size x size: a real map's structure at any size.
drawn_grid scaled(const drawn_grid& map, int32_t size) {
  drawn_grid out(size, size, kUnknown);
  for (int32_t y = 0; y < size; ++y)
    for (int32_t x = 0; x < size; ++x) {
      const int64_t sx = static_cast<int64_t>(x) * map.width / size,
                    sy = static_cast<int64_t>(y) * map.height / size;
      out.at(x, y) =
          map.cells[static_cast<size_t>(sy) * static_cast<size_t>(map.width) + static_cast<size_t>(sx)];
    }
  return out;
}

// Rooms of 40 x 40 px with two doors each and a pillar, tiled over any size: every free pixel is
// reachable from the centre, so steps 3 and 3' process the same pixels and the scaling runs
// measure the steps, not the share of the grid the wavefront happens to reach.
drawn_grid synthetic(int32_t size) {
  drawn_grid g(size, size);
  for (int32_t y = 40; y < size - 1; y += 40) g.rect(0, y, size - 1, y, kWall);
  for (int32_t x = 40; x < size - 1; x += 40) g.rect(x, 0, x, size - 1, kWall);
  for (int32_t y = 0; y < size; y += 40)
    for (int32_t x = 0; x < size; x += 40) {
      g.rect(x + 15, y - 1, x + 25, y + 1, kFree);   // a door in the wall above the room
      g.rect(x - 1, y + 15, x + 1, y + 25, kFree);   // and one in the wall to its left
      g.rect(x + 18, y + 8, x + 21, y + 11, kWall);  // a pillar
    }
  g.box(0, 0, size - 1, size - 1);  // closes what the doors opened in the outer wall
  return g;
}

bool parse_size(const std::string& text, int32_t& size) {
  char* end = nullptr;
  const long v = strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < 3 || v > topogrid::max_side) return false;
  size = static_cast<int32_t>(v);
  return true;
}

// Any image the command line reads as a plain map (plain-image defaults), such as the maps of
// bench/host/make-big-maps.py.
bool load_file(const std::string& path, drawn_grid& out) {
  const topogrid_host::result<topogrid_host::occupancy_map> map = topogrid_host::read_plain_image_map(path);
  if (!map.ok()) {
    fprintf(stderr, "bench: cannot read %s\n", path.c_str());
    return false;
  }
  out = drawn_grid(map.value.width, map.value.height);
  out.cells = map.value.cells;
  return true;
}

bool load_map(const std::string& name, drawn_grid& out) {
  if (topogrid_test::load_bundled_map(name.c_str(), out)) return true;
  fprintf(stderr, "bench: cannot read bundled map %s\n", name.c_str());
  return false;
}

}  // namespace

bool make_grid(const std::string& spec, drawn_grid& out) {
  const size_t colon = spec.find(':');
  const std::string kind = spec.substr(0, colon),
                    rest = colon == std::string::npos ? "" : spec.substr(colon + 1);
  int32_t size = 0;
  if (kind == "synthetic" && parse_size(rest, size)) {
    out = synthetic(size);
    return true;
  }
  if (kind == "map" && !rest.empty()) return load_map(rest, out);
  if (kind == "file" && !rest.empty()) return load_file(rest, out);
  const size_t second = rest.find(':');
  if (kind == "crop" && second != std::string::npos && parse_size(rest.substr(second + 1), size)) {
    drawn_grid map(1, 1);
    if (!load_map(rest.substr(0, second), map)) return false;
    int32_t cx = map.width / 2, cy = map.height / 2;
    topogrid_test::central_free_pixel(map, cx, cy);
    out = crop(map, size, cx, cy);
    return true;
  }
  if (kind == "scaled" && second != std::string::npos && parse_size(rest.substr(second + 1), size)) {
    drawn_grid map(1, 1);
    if (!load_map(rest.substr(0, second), map)) return false;
    out = scaled(map, size);
    return true;
  }
  fprintf(stderr,
          "bench: bad grid spec '%s' (synthetic:SIZE, map:NAME, crop:NAME:SIZE, scaled:NAME:SIZE or file:PATH)\n",
          spec.c_str());
  return false;
}

bool write_raw_grid(const drawn_grid& g, const std::string& path) {
  FILE* f = fopen(path.c_str(), "wb");
  if (!f) return false;
  const bool ok = fwrite(g.cells.data(), 1, g.cells.size(), f) == g.cells.size();
  return fclose(f) == 0 && ok;
}

}  // namespace topogrid_bench
