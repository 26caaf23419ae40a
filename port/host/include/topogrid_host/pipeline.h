#ifndef TOPOGRID_HOST_PIPELINE_H
#define TOPOGRID_HOST_PIPELINE_H
// One run of the pipeline on a loaded map: the options turned into pixel parameters, steps
// 1-5 of the core (int16 mode unless asked for int8), steps 6-10 of the graph module, and the
// per-step times.
#include <stdint.h>

#include <string>
#include <thread>
#include <vector>

#include "topogrid/graph.h"
#include "topogrid/params.h"
#include "topogrid/status.h"
#include "topogrid/workspace.h"
#include "topogrid_host/big_buffer.h"
#include "topogrid_host/cli_options.h"
#include "topogrid_host/map.h"
#include "topogrid_host/result.h"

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

// Memory a run on a width x height map holds at its peak, graph pools aside (they grow within
// what is left, pipeline.cpp): the map's cells, the workspace, the filters' grids, and the
// outputs asked for (the vEDM dump, the pictures' rasters and their encodings).
uint64_t run_memory_bytes(int32_t width, int32_t height, const cli_options& o);
// --max-memory's default: half the machine's RAM (or of the container's cgroup limit, when lower).
uint64_t default_max_memory_bytes();
uint64_t max_memory_bytes(const cli_options& o);

// The integer width of the core's workspace for steps 3-5 (design.md: int16, or int8 as on a
// small MCU, whose zone box must fit in 128 x 128). An int8 run is widened into the int16
// workspace afterwards, so every output reads one type; the values are the same.
enum class workspace_mode { int16, int8 };

// The workspace's storage made ahead of the run: allocated at once, its pages touched by a
// second thread while the caller goes on (main.cpp: while the map's raster is read and
// converted), so that step 3 does not take the first-touch page faults of the 6 bytes a pixel
// on the main thread (96 MB at 4000x4000: 17-35 ms in huge pages on the 2-core VM of
// docs/benchmarks.md, over 100 ms in 4 KiB pages). Only bytes the core writes before it reads
// them are touched (big_buffer.h), so no output can depend on the thread or its timing.
class workspace_ahead {
 public:
  workspace_ahead() = default;
  ~workspace_ahead();  // waits for the thread
  workspace_ahead(const workspace_ahead&) = delete;
  workspace_ahead& operator=(const workspace_ahead&) = delete;
  // Throws std::bad_alloc. Without a thread (none can start) the pages are left to the core.
  void start(int32_t width, int32_t height);
  // The storage, once the thread is done, when it was made for width x height; else empty.
  big_buffer<topogrid::cell<int16_t>> take(int32_t width, int32_t height, step_times_us& times);

 private:
  void finish();
  big_buffer<topogrid::cell<int16_t>> storage_;
  int32_t width_ = 0, height_ = 0;
  std::thread toucher_;
  int64_t touch_us_ = 0;  // written by the thread, read after the join
};

// What run_pipeline reads besides the map's metadata: `cells` (map.width * map.height values,
// row 0 on top) instead of map.cells when not null, so a caller's buffer (the Python package's
// numpy array) is read in place, never copied.
struct pipeline_input {
  const int8_t* cells = nullptr;
  workspace_mode mode = workspace_mode::int16;
  workspace_ahead* ahead = nullptr;  // the workspace's storage, when made ahead
};

// Errors are one line "MAP: problem"; `why`, when not null, receives the core status the
// problem corresponds to (bad_argument for an option the core never sees).
result<pipeline_output> run_pipeline(const occupancy_map& map, const cli_options& options);
result<pipeline_output> run_pipeline(const occupancy_map& map, const cli_options& options,
                                     const pipeline_input& input, topogrid::status* why = nullptr);

// The default origin: the free pixel nearest the grid centre where the robot fits, i.e. whose
// (2k+1) x (2k+1) square (k = D rounded up) is all known free (0..50), so that a speck of
// free noise in a wall is not chosen; failing that, the known-free pixel nearest the centre;
// failing that, any pixel the unknown policy counts free. Ties: first in raster order.
// False when no pixel is free.
bool default_origin(const int8_t* cells, int32_t width, int32_t height, const topogrid::binarize_params& b,
                    int32_t half_side, int32_t& x, int32_t& y);
inline bool default_origin(const std::vector<int8_t>& cells, int32_t width, int32_t height,
                           const topogrid::binarize_params& b, int32_t half_side, int32_t& x, int32_t& y) {
  return default_origin(cells.data(), width, height, b, half_side, x, y);
}

}  // namespace topogrid_host

#endif
