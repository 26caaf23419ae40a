// Memory bandwidth of this machine at a few working-set sizes, for the roofline estimate of
// docs/benchmarks.md, and the rate of the time-stamp counter. CSV on stdout:
//   kind,bytes,best_GBps,median_GBps      kind: read (sum of 64-bit words), write (memset),
//                                         copy (memcpy; counts bytes read + bytes written)
//   tsc,0,<ticks per ns>,<same>
// One thread, like the pipeline. Write bandwidth counts the bytes the program writes; the
// cache's write-allocate reads (when the CPU does them) are extra traffic not counted here.
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <vector>

#include "bench_clock.h"

using namespace topogrid_bench;

namespace {

volatile uint64_t sink;

uint64_t sum_words(const uint64_t* p, size_t n) {
  uint64_t a = 0, b = 0, c = 0, d = 0;
  for (size_t i = 0; i + 4 <= n; i += 4) {
    a += p[i];
    b += p[i + 1];
    c += p[i + 2];
    d += p[i + 3];
  }
  return a + b + c + d;
}

struct rates {
  double best = 0;
  std::vector<double> all;
};

template <typename F>
rates measure(size_t bytes_counted, size_t total_bytes_target, F&& body) {
  rates r;
  const int inner = static_cast<int>(total_bytes_target / bytes_counted) + 1;
  for (int rep = 0; rep < 7; ++rep) {
    const instant a = instant::now();
    for (int i = 0; i < inner; ++i) body();
    const instant b = instant::now();
    const double gbps = static_cast<double>(bytes_counted) * inner / between(a, b).ns;
    r.all.push_back(gbps);
    if (gbps > r.best) r.best = gbps;
  }
  return r;
}

void row(const char* kind, size_t bytes, const rates& r) {
  printf("%s,%zu,%.2f,%.2f\n", kind, bytes, r.best, median(r.all));
}

}  // namespace

int main() {
  printf("kind,bytes,best_GBps,median_GBps\n");
  const size_t sizes[] = {256u << 10, 1u << 20, 4u << 20, 32u << 20, 512u << 20};
  for (size_t bytes : sizes) {
    std::vector<uint64_t> src(bytes / 8, 1), dst(bytes / 8, 0);
    const size_t target = bytes < (64u << 20) ? (256u << 20) : bytes;  // enough work per sample
    row("read", bytes, measure(bytes, target, [&] { sink = sum_words(src.data(), src.size()); }));
    row("write", bytes, measure(bytes, target, [&] {
          memset(dst.data(), static_cast<int>(sink & 1u), bytes);
          sink = dst[bytes / 16];
        }));
    row("copy", bytes, measure(2 * bytes, target, [&] {
          memcpy(dst.data(), src.data(), bytes);
          sink = dst[bytes / 16];
        }));
  }
  // TSC ticks per nanosecond, over a busy wait of about 200 ms.
  const instant a = instant::now();
  instant b = a;
  while (between(a, b).ns < 2e8) b = instant::now();
  const span_time t = between(a, b);
  printf("tsc,0,%.4f,%.4f\n", t.ticks / t.ns, t.ticks / t.ns);
  return 0;
}
