#ifndef TOPOGRID_TARGET_HARNESS_HOSTED_H
#define TOPOGRID_TARGET_HARNESS_HOSTED_H
// The heap of the board's build of the variant suite (hosted.cpp), for the runner's report.
#include <stddef.h>

namespace topogrid_harness {

size_t heap_used();  // the most the heap ever held (it never shrinks)
size_t heap_size();

}  // namespace topogrid_harness

#endif
