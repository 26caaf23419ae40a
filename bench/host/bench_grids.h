#ifndef TOPOGRID_BENCH_GRIDS_H
#define TOPOGRID_BENCH_GRIDS_H
// The grids the host benchmark runs on, named by a spec string so that the pipeline benchmark
// and the peers (a separate Python process) see the very same cells:
//   synthetic:SIZE      rooms, doors and pillars tiled over a SIZE x SIZE square
//   map:NAME            a bundled real map, whole
//   crop:NAME:SIZE      a SIZE x SIZE crop around the map's central free pixel (unknown outside)
//   scaled:NAME:SIZE    the whole map resampled (nearest cell) to SIZE x SIZE
//   file:PATH           an image file read as the command line reads a plain image (for the
//                       4000x4000 maps of bench/host/make-big-maps.py)
// Cells are OccupancyGrid values (0 free, 100 occupied, -1 unknown).
#include <stdint.h>

#include <string>

#include "drawn_grid.h"

namespace topogrid_bench {

// Returns false (and says why on stderr) when the spec is malformed or the map unreadable.
bool make_grid(const std::string& spec, topogrid_test::drawn_grid& out);

// Writes the cells raw (int8, row-major) for the peers; false on an I/O error.
bool write_raw_grid(const topogrid_test::drawn_grid& g, const std::string& path);

}  // namespace topogrid_bench

#endif
