#ifndef TOPOGRID_HOST_PIPELINE_H
#define TOPOGRID_HOST_PIPELINE_H
// One run of the pipeline on a loaded map: the settings (settings.h) turned into pixel
// parameters, steps 1-5 of the core (int16 mode unless asked for int8), steps 6-10 of the
// graph module, and the per-step times. The default origin's search (default_origin.h), the
// workspace made ahead (workspace_ahead.h) and the growing graph pools (graph_pools.cpp) are
// in files of their own.
#include <stdint.h>

#include <string>
#include <vector>

#include "topogrid/graph.h"
#include "topogrid/params.h"
#include "topogrid/status.h"
#include "topogrid/workspace.h"
#include "topogrid_host/big_buffer.h"
#include "topogrid_host/cli_options.h"
#include "topogrid_host/default_origin.h"
#include "topogrid_host/map.h"
#include "topogrid_host/result.h"
#include "topogrid_host/settings.h"
#include "topogrid_host/workspace_ahead.h"

namespace topogrid_host {

// Lengths given in pixels (possibly fractional) -> the core's half pixels, rounded UP to the
// next half pixel: a robot of 2.3 px counts as 2.5 px, never smaller than it is.
uint32_t length_to_half_px(double px);

struct step_times_us {
  int64_t ahead_touch = 0;  // workspace_ahead's thread touching the workspace (overlaps reading)
  int64_t ahead_wait = 0;   // the main thread waiting for it before step 3 (0: it had finished)
  int64_t origin = 0;       // choosing the wavefront origin
  int64_t filter = 0;       // step 1 (0 when off)
  int64_t wavefront = 0;    // step 3 / 3' (binarization, step 2, is inside it)
  int64_t vedm = 0;         // step 4
  int64_t edges = 0;        // step 5
  int64_t graph = 0;        // steps 6-10, build_graph alone (without allocating its pools)
};

struct pipeline_output {
  pipeline_output() = default;
  pipeline_output(pipeline_output&&) = default;
  pipeline_output& operator=(pipeline_output&&) = default;
  pipeline_output(const pipeline_output&) = delete;
  pipeline_output& operator=(const pipeline_output&) = delete;

  topogrid::skeleton_params params;
  // The defaults by input kind (docs/design.md): a YAML map is a saved map, so
  // unknown cells are occupied and the range covers the whole map; a plain image is a local
  // grid as in the paper (unknown free, range min(w, h)). The flags say which the tool chose.
  topogrid::unknown_policy unknown = topogrid::unknown_policy::free;
  bool unknown_was_default = false;
  bool range_was_default = false;
  bool origin_was_default = false;
  topogrid::graph_params graph_params;
  std::vector<int8_t> cells;  // the grid step 1 made; empty without step 1 (the input is read in place)
  big_buffer<topogrid::cell<int16_t>> storage;
  topogrid::workspace<int16_t>
      ws;  // points into storage (a move keeps the buffer); int8 runs are widened into it
  std::vector<topogrid::graph_vertex> vertices;
  std::vector<topogrid::graph_edge> edges;
  std::vector<topogrid::graph_pixel> pixels;
  topogrid::graph_result graph;
  bool truncated = false;
  bool memory_full = false;  // truncated because the pools could not grow within --max-memory
  uint64_t pool_bytes = 0;   // the graph pools of the last build_graph
  step_times_us times;
};

// Memory a run holds at its peak, graph pools aside (they grow within what is left,
// graph_pools.cpp): the map's cells, the workspace and the filters' grids (the pipeline), and
// the outputs asked for (the vEDM dump, the pictures' rasters and their encodings).
uint64_t pipeline_memory_bytes(int32_t width, int32_t height, const run_settings& s);
uint64_t output_memory_bytes(int32_t width, int32_t height, const cli_options& o);
uint64_t run_memory_bytes(int32_t width, int32_t height, const cli_options& o);  // the two added
// --max-memory's default: half the machine's RAM (or of the container's cgroup limit, when lower).
uint64_t default_max_memory_bytes();
uint64_t max_memory_bytes(const run_settings& s);

// What run_pipeline reads besides the map's metadata: `cells` (map.width * map.height values,
// row 0 on top) instead of map.cells when not null, so a caller's buffer (the Python package's
// numpy array) is read in place, never copied.
struct pipeline_input {
  std::string name;  // the map as messages name it ("MAP: problem")
  setting_style style = setting_style::option;  // how messages name a setting
  const int8_t* cells = nullptr;
  workspace_ahead* ahead = nullptr;  // the workspace's storage, when made ahead
  uint64_t output_bytes = 0;         // memory the caller's outputs will hold (output_memory_bytes)
};

// Errors are one line "MAP: problem"; `why`, when not null, receives the core status the
// problem corresponds to (bad_argument for a setting the core never sees), the setting it is
// about (setting::none when none) and the same line.
result<pipeline_output> run_pipeline(const occupancy_map& map, const run_settings& settings,
                                     const pipeline_input& input, run_error* why = nullptr);
// The command line's run: the name is options.map_path, the outputs' memory counted.
result<pipeline_output> run_pipeline(const occupancy_map& map, const cli_options& options);

}  // namespace topogrid_host

#endif
