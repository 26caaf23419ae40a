#ifndef TOPOGRID_GRAPH_FEATURES_H
#define TOPOGRID_GRAPH_FEATURES_H
// The graph module's optional features this build holds: the CMake options TOPOGRID_GRAPH_*
// (cmake/topogrid_graph_features.cmake; docs/footprint.md says what each costs and saves). Every
// feature is held when its macro is not defined. A left-out feature's code is cut at its call
// sites (constant conditions, so --gc-sections drops the functions), and build_graph refuses
// the parameters that ask for it: status::unsupported, never a different graph.
#include "topogrid/graph.h"

#ifndef TOPOGRID_GRAPH_ROBOT_LEAVES
#define TOPOGRID_GRAPH_ROBOT_LEAVES 1
#endif
#ifndef TOPOGRID_GRAPH_MERGE
#define TOPOGRID_GRAPH_MERGE 1
#endif
#ifndef TOPOGRID_GRAPH_LOOPS
#define TOPOGRID_GRAPH_LOOPS 1
#endif
#ifndef TOPOGRID_GRAPH_EDGE_LIST
#define TOPOGRID_GRAPH_EDGE_LIST 1
#endif

namespace topogrid {
namespace graph_detail {

// leaf_rule::robot: step 10's dead-end rule and its fragment rule (graph.cpp), and the passages
// joined before step 6 (passages.cpp).
constexpr bool has_robot_leaves = TOPOGRID_GRAPH_ROBOT_LEAVES != 0;
// graph_params::merge_degree2 (graph.cpp).
constexpr bool has_merge = TOPOGRID_GRAPH_MERGE != 0;
// Step 9's loops kept as cycles (graph_params::loop_min_chain other than graph_no_loops;
// segments.cpp). Without them the loops are still traced (their marks as a build with them leaves
// them for graph_no_loops), only never split into vertices and edges.
constexpr bool has_loops = TOPOGRID_GRAPH_LOOPS != 0;
// Step 6's list of the edge pixels (components.cpp), which the later steps visit instead of
// scanning the skeleton's box: the same graph either way, so nothing asks for it.
constexpr bool has_edge_list = TOPOGRID_GRAPH_EDGE_LIST != 0;

// Whether the build holds every feature `p` asks for.
constexpr bool features_held(const graph_params& p) {
  return (has_robot_leaves || p.leaves != leaf_rule::robot) && (has_merge || !p.merge_degree2) &&
         (has_loops || p.loop_min_chain == graph_no_loops);
}

}  // namespace graph_detail
}  // namespace topogrid

#endif  // TOPOGRID_GRAPH_FEATURES_H
