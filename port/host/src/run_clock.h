#ifndef TOPOGRID_HOST_RUN_CLOCK_H
#define TOPOGRID_HOST_RUN_CLOCK_H
// The steady clock the pipeline's per-step times are read on (pipeline.h, step_times_us).
#include <stdint.h>

#include <chrono>

namespace topogrid_host {

using clock_type = std::chrono::steady_clock;

inline int64_t micros_since(clock_type::time_point start) {
  return std::chrono::duration_cast<std::chrono::microseconds>(clock_type::now() - start).count();
}

}  // namespace topogrid_host

#endif
