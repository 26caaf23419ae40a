#ifndef TOPOGRID_STATUS_H
#define TOPOGRID_STATUS_H
// Status codes returned by every stage of topogrid (core and graph module), generated from
// the list in topogrid/codes.h that the C API shares. Stages return them instead of throwing
// or asserting; per-pixel helpers return nothing. A status >= 0 is a usable result (ok, or
// truncated: a valid but incomplete graph); a status < 0 is a failure and the outputs are not
// to be read. docs/design.md ("Status codes") says what each one means.
#include <stdint.h>

#include "topogrid/codes.h"

namespace topogrid {

#define TOPOGRID_CPP_STATUS(name, NAME, value) name = (value),
enum class status : int8_t { TOPOGRID_STATUS_LIST(TOPOGRID_CPP_STATUS) };
#undef TOPOGRID_CPP_STATUS

// Short, stable names ("ok", "bad_size", ...) for logs and command-line messages;
// "unknown_status" for a value not in the list.
const char* status_name(status s);

// Whether the outputs may be used: ok or truncated.
constexpr bool succeeded(status s) {
  return static_cast<int8_t>(s) >= 0;
}

}  // namespace topogrid

#endif
