// Consumer check (host component): topogrid::host reads a map_server map (YAML + image) with
// the installed headers and archive. Exit 0 only when the map has a size, a resolution and
// both free and occupied cells.
#include <stdio.h>

#include "topogrid_host/map.h"

int main() {
  const topogrid_host::result<topogrid_host::occupancy_map> read = topogrid_host::read_yaml_map(CONSUMER_MAP);
  if (!read.ok()) {
    fprintf(stderr, "consumer_host: %s\n", read.error.c_str());
    return 1;
  }
  const topogrid_host::occupancy_map& map = read.value;
  size_t free_cells = 0, occupied_cells = 0;
  for (const int8_t c : map.cells) {
    free_cells += c == 0;
    occupied_cells += c == 100;
  }
  printf("consumer_host: %d x %d, %g m per pixel, %zu free, %zu occupied\n", static_cast<int>(map.width),
         static_cast<int>(map.height), map.resolution ? *map.resolution : 0.0, free_cells, occupied_cells);
  return map.width > 0 && map.height > 0 && map.resolution && free_cells > 0 && occupied_cells > 0 ? 0 : 1;
}
