// --max-memory's default (pipeline.h), from the machine: a file of its own because it reads
// the system (sysconf, the cgroup's file), which the web page's module replaces with its own
// (web/src/topogrid_web.cpp) so that it makes no file system calls.
#include <stdint.h>
#include <stdio.h>

#include <unistd.h>

#include "topogrid_host/pipeline.h"

namespace topogrid_host {

uint64_t default_max_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  uint64_t ram =
      pages > 0 && page > 0 ? uint64_t(pages) * uint64_t(page) : uint64_t(8) << 30;  // no answer: 8 GiB
  // In a container the cgroup's limit (v2) is the machine's RAM as far as this process goes.
  if (FILE* f = fopen("/sys/fs/cgroup/memory.max", "r")) {
    unsigned long long limit = 0;
    if (fscanf(f, "%llu", &limit) == 1 && limit > 0 && limit < ram) ram = limit;
    fclose(f);
  }
  return ram / 2;
}

}  // namespace topogrid_host
