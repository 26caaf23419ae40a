#ifndef TOPOGRID_GRAPH_CLUSTER_WORK_H
#define TOPOGRID_GRAPH_CLUSTER_WORK_H
// One element of graph_pools::clusters, one per vertex, as steps 8-10 use it. graph.h makes only
// its room public (graph_cluster_work: 32 bytes, 8-byte aligned, docs/design.md's pool table);
// what the bytes mean is the module's, and each step's meaning has its own name and type here.
// A step writes its member before it reads it, so no member is read as another.
#include <stddef.h>
#include <stdint.h>

#include "topogrid/graph.h"

namespace topogrid {
namespace graph_detail {

// Step 8: the sums of the cluster's pixel coordinates (its centre is their mean); step 9's
// one-pixel vertices hold their pixel.
struct coordinate_sums {
  int64_t x;
  int64_t y;
};
// Step 10's fragment rule: the union-find parent (then root) of the vertex's graph component, and
// at the root the component's total edge length.
struct component_length {
  uint64_t parent;
  uint64_t length_q4;
};
// Step 8, for a centre the wavefront did not reach: the cluster's pixel nearest to it so far.
struct nearest_pixel {
  uint32_t key;
  uint32_t d2_q4;  // squared distance from the centre, in (1/16 px)^2
};
// Step 10: the first two edges met at the vertex (dead ends and merging walk along them).
struct first_edges {
  uint32_t edge0;
  uint32_t edge1;
};

// Step 10's fragment rule, at a component's root: the largest clearance of the component's
// vertices, its rank among the fragments a fragment can reach.
struct component_peak {
  uint32_t clearance2;
  uint32_t unused;
};

struct cluster_work {
  union {
    coordinate_sums sums;
    component_length component;
  };
  union {
    nearest_pixel nearest;
    first_edges edges;
    component_peak peak;
  };
  // The vertex's id while it is kept, none_id once step 10 removed it; step 10's last count,
  // count_components, then takes it as the union-find parent.
  uint32_t link;
  // Step 10's verdict on the vertex: its dead end goes (prune_leaves), its component is dropped
  // (drop_fragments, at the root).
  uint32_t verdict;
};
static_assert(sizeof(cluster_work) == sizeof(graph_cluster_work) &&
                  alignof(cluster_work) <= alignof(graph_cluster_work),
              "the pool's element is the room of one cluster_work");

}  // namespace graph_detail
}  // namespace topogrid

#endif  // TOPOGRID_GRAPH_CLUSTER_WORK_H
