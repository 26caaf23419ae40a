#include "topogrid/status.h"

namespace topogrid {

const char* status_name(status s) {
  switch (s) {
    case status::ok:
      return "ok";
    case status::bad_size:
      return "bad_size";
    case status::origin_outside:
      return "origin_outside";
    case status::origin_occupied:
      return "origin_occupied";
    case status::bad_robot_radius:
      return "bad_robot_radius";
    case status::bad_range:
      return "bad_range";
    case status::buffer_too_small:
      return "buffer_too_small";
    case status::zone_too_large:
      return "zone_too_large";
    case status::bad_argument:
      return "bad_argument";
    case status::truncated:
      return "truncated";
    case status::not_ready:
      return "not_ready";
  }
  return "unknown_status";
}

}  // namespace topogrid
