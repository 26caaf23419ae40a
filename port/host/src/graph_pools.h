#ifndef TOPOGRID_HOST_GRAPH_POOLS_H
#define TOPOGRID_HOST_GRAPH_POOLS_H
// Steps 6-10 with graph pools that grow (graph_pools.cpp).
#include <stdint.h>

#include "topogrid/status.h"
#include "topogrid_host/pipeline.h"

namespace topogrid_host {

// A status of build_graph other than ok and truncated.
struct graph_problem {
  topogrid::status code;
};

// Runs build_graph on out.ws with pools sized from the skeleton that grow (doubling the busy
// ones) while it reports a full pool, within `budget` bytes; fills out.vertices, out.edges,
// out.pixels, out.graph, out.truncated, out.memory_full and out.pool_bytes. Returns the time
// of build_graph alone (microseconds). Throws graph_problem.
int64_t run_graph(pipeline_output& out, uint64_t budget);

}  // namespace topogrid_host

#endif
