#include "topogrid/status.h"

namespace topogrid {

const char* status_name(status s) {
  // Generated from the list: a duplicated value fails to compile here (two equal case labels).
  switch (s) {
#define TOPOGRID_STATUS_CASE(name, NAME, value) \
  case status::name:                            \
    return #name;
    TOPOGRID_STATUS_LIST(TOPOGRID_STATUS_CASE)
#undef TOPOGRID_STATUS_CASE
  }
  return "unknown_status";
}

}  // namespace topogrid
