// Step 4, portable variant: the row sweeps of vedm_rows.h in plain C++ (no SIMD instructions),
// for every target, int16 and int8 mode.
#include "vedm/vedm_rows.h"

namespace topogrid {
namespace detail {
namespace {
// Local to this file, so are the sweeps instantiated with it: the compiler may then inline each
// into the passes as it did before the variants had files of their own (one frame on the stack).
struct other_row : vedm_rows::plain_other_row {};
}  // namespace

template <typename T>
void vedm_portable(workspace<T>& ws) {
  vedm_passes<vedm_rows::rows<T, other_row>>(ws);
}

#if !TOPOGRID_VARIANT_ARM_DSP  // the DSP variant serves int16 there (vedm.cpp)
template void vedm_portable<int16_t>(workspace<int16_t>&);
#endif
template void vedm_portable<int8_t>(workspace<int8_t>&);

}  // namespace detail
}  // namespace topogrid
