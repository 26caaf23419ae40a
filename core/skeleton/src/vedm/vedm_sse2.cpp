// Step 4, SSE2 variant (x86-64 hosts, int16 mode): the column sweeps of vedm_columns.h, four
// pixels at a time.
#include "vedm/vedm_columns.h"

namespace topogrid {
namespace detail {
namespace {
// Local to this file, as are the sweeps instantiated with it (see vedm_portable.cpp).
struct runs : vedm_columns::sse2_runs {};
}  // namespace

// Every sweep inlined into the passes, as measured fastest (flatten: this file holds nothing else).
__attribute__((flatten)) void vedm_sse2(workspace<int16_t>& ws) {
  vedm_passes<vedm_columns::columns<runs>>(ws);
}

}  // namespace detail
}  // namespace topogrid
