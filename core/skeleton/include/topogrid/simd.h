#ifndef TOPOGRID_SIMD_H
#define TOPOGRID_SIMD_H
// Which variant of the hot loops runs. Each of step 3, step 4, step 5 and the graph module's
// scans has one plain specification (the algorithm as it is stated) and may have faster
// variants: portable C++, Cortex-M DSP, SSE2, AVX2. They give the same output bit for bit
// (tests/variants holds every level to the specification), so the level is a matter of speed
// and code size only. A caller picks it in skeleton_params::simd; step 3 resolves it once and
// records in the workspace the level each step then ran (workspace_state::ran).
#include <stdint.h>

#include "topogrid/codes.h"

namespace topogrid {

#define TOPOGRID_CPP_SIMD(name, NAME, value) name = (value),
enum class simd_level : uint8_t { TOPOGRID_SIMD_LIST(TOPOGRID_CPP_SIMD) };
#undef TOPOGRID_CPP_SIMD

constexpr uint8_t simd_level_count = 6;  // automatic .. avx2

// Whether this build holds variants of that level and this CPU runs them (automatic and plain:
// always). The one run-time CPU check of the library: it covers exactly the instruction sets
// the variant files of that level are compiled for.
bool simd_available(simd_level level);

// The level a request runs at: automatic gives the best available level, an available level
// itself. An unavailable level gives simd_level::automatic, which the stages refuse
// (bad_argument) rather than silently run another.
simd_level simd_resolve(simd_level requested);

// "auto", "plain", "portable", "arm_dsp", "sse2", "avx2"; "unknown" for a value not in the list.
const char* simd_level_name(simd_level level);

}  // namespace topogrid

#endif
