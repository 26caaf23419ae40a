#ifndef TOPOGRID_STATUS_H
#define TOPOGRID_STATUS_H
// Status codes returned by every stage of topogrid (core and graph module).
// Stages return them instead of throwing or asserting; per-pixel helpers return nothing.
#include <stdint.h>

namespace topogrid {

enum class status : int8_t {
  ok = 0,
  bad_size = -1,          // zero width or height, or a side over max_side
  origin_outside = -2,    // the wavefront origin is not inside the grid
  origin_occupied = -3,   // the origin pixel is occupied: nothing can be reached from it
  bad_robot_radius = -4,  // D < 1 half-pixel... see params.h for the range
  bad_range = -5,         // r < 1 or over max_range
  buffer_too_small = -6,  // the caller's storage is smaller than the grid needs
  zone_too_large = -7,    // the reached zone's box is too wide for the integer mode (int8: 128 px)
  bad_argument = -8,      // a null pointer, a kernel size that is not 3 or 5, ...
  truncated = -9,         // a pool was full: the result is valid but incomplete (graph module)
  not_ready = -10,        // a stage was called before the stage it depends on
};

// Short, stable names ("ok", "bad_size", ...) for logs and command-line messages.
const char* status_name(status s);

inline bool succeeded(status s) {
  return s == status::ok;
}

}  // namespace topogrid

#endif
