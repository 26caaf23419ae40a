#ifndef TOPOGRID_DETAIL_VARIANT_LEVELS_H
#define TOPOGRID_DETAIL_VARIANT_LEVELS_H
// Which levels each step has a variant of its own at in this build, in mode T: bit 1 << level
// of every entry of the step's dispatch table (levels_of in variants.h), read off the table
// itself. For the tests that hold every variant to its specification (tests/variants): they
// iterate over these, so that a variant added to a table is tested with no test edit.
//
// Each is defined beside its table: wavefront/wavefront.cpp, vedm/vedm.cpp, edge/edge.cpp, and
// core/graph/src/graph.cpp for the graph module's scans (in topogrid_graph). Nothing in the
// library calls them: an image that does not call them links none of them (each function has
// its own section, and the images link with --gc-sections).
#include <stdint.h>

namespace topogrid {
namespace detail {

template <typename T, typename V>
uint32_t wavefront_levels();  // step 3 and 3': a workspace of T, grid cells of V
template <typename T>
uint32_t vedm_levels();  // step 4
template <typename T>
uint32_t edge_levels();  // step 5
template <typename T>
uint32_t graph_scan_levels();  // steps 6-10's scans over the box

}  // namespace detail
}  // namespace topogrid

#endif
