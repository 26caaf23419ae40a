#ifndef TOPOGRID_CODES_H
#define TOPOGRID_CODES_H
/* The one list of topogrid's status codes and per-pixel flag bits. Plain C preprocessor, so
 * that the C API (topogrid.h: TOPOGRID_OK, TOPOGRID_FLAG_EDGE, ...) and the C++ API
 * (topogrid/status.h: status::ok, topogrid/workspace.h: flag::edge, ...) are both generated
 * from it and cannot drift apart. The values are part of the ABI (docs/design.md, "Status
 * codes"): tests/integration/test_capi.cpp pins every one of them.
 *
 * X(name, NAME, value): `name` is the C++ enumerator and the string status_name() returns,
 * `NAME` the C macro's suffix. A status >= 0 is a usable result; a status < 0 is a failure. */

#define TOPOGRID_STATUS_LIST(X)                                                                         \
  X(ok, OK, 0)               /* done */                                                                 \
  X(truncated, TRUNCATED, 1) /* a pool was full: the graph is valid but incomplete */                   \
  X(bad_size, BAD_SIZE, -1)  /* zero width or height, a side over 32767, or a changed workspace */      \
  X(origin_outside, ORIGIN_OUTSIDE, -2)     /* the wavefront origin is not inside the grid */           \
  X(origin_occupied, ORIGIN_OCCUPIED, -3)   /* the origin pixel is occupied: nothing is reachable */    \
  X(bad_robot_radius, BAD_ROBOT_RADIUS, -4) /* robot_radius_half_px out of 2 .. 65535 */                \
  X(bad_range, BAD_RANGE, -5)               /* range_px out of 1 .. 32767 */                            \
  X(buffer_too_small, BUFFER_TOO_SMALL, -6) /* the caller's storage is smaller than needed */           \
  X(zone_too_large, ZONE_TOO_LARGE, -7)     /* the reachable zone is too wide for int8 mode (128 px) */ \
  X(bad_argument, BAD_ARGUMENT, -8)         /* null pointer, misaligned storage, bad kernel size... */  \
  X(not_ready, NOT_READY, -10)              /* a stage was called before the one it depends on */       \
  X(unsupported, UNSUPPORTED, -11)          /* the parameters ask for a feature the build left out */
/* -9 was `truncated` up to 0.1.x; it is not reused, so an old caller's -9 is never misread. */

/* The variant levels of the hot loops (steps 3-5 and the graph module's scans; docs/design.md,
 * "How the core is organised"). Every level gives the same output bit for bit. `automatic`
 * asks for the best one the build and the CPU have; a step without a variant at a level runs
 * its best variant below it, down to `plain`, the specification, which every build holds. */
#define TOPOGRID_SIMD_LIST(X)                                                                   \
  X(automatic, AUTO, 0)   /* the best level this build and this CPU run */                      \
  X(plain, PLAIN, 1)      /* the specification: each step as the algorithm states it */         \
  X(portable, PORTABLE, 2) /* plain C++ arranged for speed, no SIMD instructions */             \
  X(arm_dsp, ARM_DSP, 3)  /* Cortex-M4/M7 DSP instructions (SADD16, SMUAD) */                   \
  X(sse2, SSE2, 4)        /* x86-64 baseline */                                                 \
  X(avx2, AVX2, 5)        /* x86-64 with AVX2, checked at run time */

/* Bits of the per-pixel flags word. The core owns bits 0-3 (bit 3 is unused by the core:
 * build_graph marks the passages it joins with it during a run and clears it again), the graph
 * module bits 4-7. graph_mark is the graph module's scratch bit: clear whenever a stage has
 * returned. */
#define TOPOGRID_FLAG_LIST(X)                                                            \
  X(reached, REACHED, 0x01)           /* free pixel reached by the wavefront (step 3) */ \
  X(seed, SEED, 0x02)                 /* occupied pixel next to the reached zone */      \
  X(edge, EDGE, 0x04)                 /* skeleton pixel (step 5) */                      \
  X(graph_vertex, GRAPH_VERTEX, 0x10) /* vertex pixel or cluster centre (steps 7-8) */   \
  X(graph_zone, GRAPH_ZONE, 0x20)     /* inside a vertex cluster's zone (step 8) */      \
  X(graph_mark, GRAPH_MARK, 0x40)     /* scratch of the graph module's scans */          \
  X(graph_keep, GRAPH_KEEP, 0x80)     /* in the kept skeleton component (step 6) */

#endif
