#ifndef TOPOGRID_HOST_WORKSPACE_AHEAD_H
#define TOPOGRID_HOST_WORKSPACE_AHEAD_H
// The workspace's storage made ahead of the run (workspace_ahead.cpp).
#include <stdint.h>

#include <thread>

#include "topogrid/workspace.h"
#include "topogrid_host/big_buffer.h"

namespace topogrid_host {

struct step_times_us;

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

}  // namespace topogrid_host

#endif
