#ifndef TOPOGRID_BENCH_CLOCK_H
#define TOPOGRID_BENCH_CLOCK_H
// Wall time (steady_clock, ns) and the time-stamp counter together. The TSC runs at a constant
// rate (the nominal clock), not at the core's current clock: its ticks are a proxy for cycles,
// the only one this VM offers (it exposes no hardware performance counters). The thread's CPU
// time is taken too: on a machine shared with other jobs it leaves out the time the thread
// waited for a core, which wall time and the TSC both include.
#include <stdint.h>
#include <time.h>
#include <x86intrin.h>

#include <algorithm>
#include <chrono>
#include <vector>

namespace topogrid_bench {

struct instant {
  std::chrono::steady_clock::time_point wall;
  uint64_t tsc;
  int64_t cpu_ns;
  static instant now() {
    instant i;
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    i.cpu_ns = static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
    i.wall = std::chrono::steady_clock::now();
    i.tsc = __rdtsc();
    return i;
  }
};

struct span_time {
  double ns = 0;
  double ticks = 0;
  double cpu_ns = 0;
};

inline span_time between(const instant& a, const instant& b) {
  span_time s;
  s.ns = std::chrono::duration<double, std::nano>(b.wall - a.wall).count();
  s.ticks = static_cast<double>(b.tsc - a.tsc);
  s.cpu_ns = static_cast<double>(b.cpu_ns - a.cpu_ns);
  return s;
}

// Median of the values (the upper one of the two middle values for an even count).
inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace topogrid_bench

#endif
