#ifndef TOPOGRID_HOST_UNITS_H
#define TOPOGRID_HOST_UNITS_H
// Conversions from the graph module's fixed-point units to the host's doubles, in one place so
// that every output format reads the same numbers.
#include <stdint.h>

#include "topogrid/graph.h"

namespace topogrid_host {

// A length or coordinate in 1/16 px (the graph module's _q4 fields) in pixels.
inline double q4_to_px(int64_t value_q4) {
  return static_cast<double>(value_q4) / topogrid::graph_q4_one;
}

}  // namespace topogrid_host

#endif
