#ifndef TOPOGRID_C_H
#define TOPOGRID_C_H
/* topogrid for C (C99): occupancy grid -> skeleton (steps 1-5) -> graph (steps 6-10).
 *
 * The same rules as the C++ core: no heap, no floating point; every byte of storage is the
 * caller's, usually a `static` array sized by the macros below. Every stage returns a status
 * code; topogrid_status_name() names it. A status >= 0 is a usable result (TOPOGRID_OK, or
 * TOPOGRID_TRUNCATED: a valid but incomplete graph); a status < 0 is a failure.
 *
 *   static uint64_t ws_buf[TOPOGRID_WORDS(TOPOGRID_WORKSPACE_BYTES_INT16(W, H))];
 *   static uint64_t pool_buf[TOPOGRID_WORDS(TOPOGRID_GRAPH_POOL_BYTES_FOR_GRID(W, H))];
 *   topogrid_params p;  topogrid_default_params(&p);   then set origin, range, robot radius
 *   topogrid_status s = topogrid_run(&grid, &p, TOPOGRID_INT16, ws_buf, sizeof ws_buf,
 *                                    pool_buf, sizeof pool_buf, &ws, &graph);
 *
 * Storage passed as `void*` must be 8-byte aligned (a uint64_t array is); otherwise the call
 * returns TOPOGRID_BAD_ARGUMENT.
 *
 * Units (as in the C++ headers): pixel coordinates, x = column, y = row, row 0 at the top;
 * positions and lengths in 1/16 pixel (_q4), clearances as squared pixel distances (2).
 * docs/design.md states the contracts (what each stage reads and writes, limits, ABI). */
#include <stddef.h>
#include <stdint.h>

#include "topogrid/codes.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- status codes: TOPOGRID_OK, TOPOGRID_TRUNCATED, TOPOGRID_BAD_SIZE, ... ----
 * Generated from the list in topogrid/codes.h (values and meanings are there), which the C++
 * enum topogrid::status is generated from too. */
typedef int32_t topogrid_status;
#define TOPOGRID_C_STATUS(name, NAME, value) TOPOGRID_##NAME = (value),
enum topogrid_status_code { TOPOGRID_STATUS_LIST(TOPOGRID_C_STATUS) };
#undef TOPOGRID_C_STATUS

/* "ok", "bad_size", ... (never NULL). */
const char* topogrid_status_name(topogrid_status s);

/* ---- sizing storage ---- */
/* Integer mode of the workspace: int16 (any grid up to 32767 px a side, 6 bytes per pixel)
 * or int8 (3 bytes per pixel; the zone the wavefront can reach must fit in 128 x 128). */
/* Plain int32_t, not an enum type, in every signature and struct of this header: enum sizes
 * differ between compilers (arm-none-eabi GCC uses the smallest type that fits, -fshort-enums),
 * and a struct laid out by one would be misread by the other. */
typedef int32_t topogrid_mode;
enum { TOPOGRID_INT16 = 16, TOPOGRID_INT8 = 8 };

/* The variant level of the hot loops (topogrid::simd_level, topogrid/simd.h): TOPOGRID_SIMD_AUTO
 * (0: the best this build and CPU run), _PLAIN (the specification), _PORTABLE, _ARM_DSP, _SSE2,
 * _AVX2. Every level gives the same output bit for bit. */
#define TOPOGRID_C_SIMD(name, NAME, value) TOPOGRID_SIMD_##NAME = (value),
enum topogrid_simd_level { TOPOGRID_SIMD_LIST(TOPOGRID_C_SIMD) };
#undef TOPOGRID_C_SIMD
/* Whether this build and CPU run `level` (1) or not (0); and its name ("auto", "plain", ...). */
int topogrid_simd_available(uint8_t level);
const char* topogrid_simd_level_name(uint8_t level);

/* The sizing macros compute in 64 bits on every target: on a 32-bit MCU a size past 4 GiB
 * makes `static uint64_t buf[TOPOGRID_WORDS(...)]` a compile error ("array too large")
 * instead of a wrapped, small buffer. The functions below saturate at SIZE_MAX instead. */
#define TOPOGRID_WORKSPACE_BYTES_INT16(w, h) ((uint64_t)(w) * (uint64_t)(h)*6u)
#define TOPOGRID_WORKSPACE_BYTES_INT8(w, h) ((uint64_t)(w) * (uint64_t)(h)*3u)

/* uint64_t words holding `bytes` (declare storage as uint64_t arrays: 8-byte aligned). */
#define TOPOGRID_WORDS(bytes) (((uint64_t)(bytes) + 7u) / 8u)

/* Bytes of graph pools for explicit capacities (elements): vertices, edges, edge pixels,
 * vertex pixels (step 8's work list) and the flood-fill queue (must hold the largest edge
 * segment). Equal to topogrid::graph_pool_bytes (checked when the library is compiled). */
#define TOPOGRID_GRAPH_POOL_BYTES(vertices, edges, pixels, vertex_pixels, queue)                             \
  ((uint64_t)(vertices)*52u + (uint64_t)(edges)*24u + (uint64_t)(pixels)*4u + (uint64_t)(vertex_pixels)*8u + \
   (uint64_t)(queue)*8u)

/* Capacities for a typical indoor map of w x h pixels: 1 vertex per 256 pixels (+16), two
 * edges per vertex, edge pixels for 1/8 of the grid, 4 vertex pixels per vertex, a queue of
 * 1/16 of the grid (+64). Generous for the bundled real maps; an unusual map may still fill
 * a pool, and then the graph comes back valid but marked truncated. */
#define TOPOGRID_POOL_VERTICES_FOR_GRID(w, h) ((uint32_t)((uint64_t)(w) * (uint64_t)(h) / 256u + 16u))
#define TOPOGRID_POOL_EDGES_FOR_GRID(w, h) (2u * TOPOGRID_POOL_VERTICES_FOR_GRID(w, h))
#define TOPOGRID_POOL_PIXELS_FOR_GRID(w, h) ((uint32_t)((uint64_t)(w) * (uint64_t)(h) / 8u + 16u))
#define TOPOGRID_POOL_VERTEX_PIXELS_FOR_GRID(w, h) (4u * TOPOGRID_POOL_VERTICES_FOR_GRID(w, h))
#define TOPOGRID_POOL_QUEUE_FOR_GRID(w, h) ((uint32_t)((uint64_t)(w) * (uint64_t)(h) / 16u + 64u))
#define TOPOGRID_GRAPH_POOL_BYTES_FOR_GRID(w, h)                                                             \
  TOPOGRID_GRAPH_POOL_BYTES(TOPOGRID_POOL_VERTICES_FOR_GRID(w, h), TOPOGRID_POOL_EDGES_FOR_GRID(w, h),       \
                            TOPOGRID_POOL_PIXELS_FOR_GRID(w, h), TOPOGRID_POOL_VERTEX_PIXELS_FOR_GRID(w, h), \
                            TOPOGRID_POOL_QUEUE_FOR_GRID(w, h))

/* The same numbers as functions (for sizes known only at run time); SIZE_MAX when the size
 * does not fit in size_t (then no buffer is large enough and the stages refuse). */
size_t topogrid_workspace_bytes(topogrid_mode mode, int32_t width, int32_t height);
size_t topogrid_graph_pool_bytes(uint32_t vertices, uint32_t edges, uint32_t pixels, uint32_t vertex_pixels,
                                 uint32_t queue);

/* ---- the input grid ---- */
typedef int32_t topogrid_cell_type; /* TOPOGRID_CELLS_* */
enum { TOPOGRID_CELLS_INT8 = 0, TOPOGRID_CELLS_INT16 = 1 };

typedef struct topogrid_grid {
  const void* cells; /* row-major, row 0 at the top; int8_t or int16_t values */
  int32_t width;
  int32_t height;
  int32_t stride; /* cells from one row to the next; 0 = width */
  topogrid_cell_type cell_type;
} topogrid_grid;

/* ---- parameters ---- */
#define TOPOGRID_UNKNOWN_FREE 0 /* unknown cells count as free (the paper) */
#define TOPOGRID_UNKNOWN_OCCUPIED 1
#define TOPOGRID_KEEP_ALL 0     /* step 6: every skeleton component */
#define TOPOGRID_KEEP_NEAREST 1 /*         the component nearest the origin */
#define TOPOGRID_KEEP_LARGEST 2 /*         the component with the most pixels */
/* Step 10's dead ends (topogrid::leaf_rule; docs/graph.md, "Dead ends"): */
#define TOPOGRID_LEAVES_ROBOT 0 /* judged by the robot radius D (the default, as in C++) */
#define TOPOGRID_LEAVES_PAPER 1 /* every dead end steps 5-9 leave stays: the paper's output */
/* Upper bounds of max_touched and of the two clustering radii (topogrid::graph_max_*). */
#define TOPOGRID_GRAPH_MAX_TOUCHED 8
#define TOPOGRID_GRAPH_MAX_CLUSTER_L1 8

typedef struct topogrid_params {
  /* steps 3-5 */
  int32_t origin_x, origin_y;     /* wavefront origin: a free pixel */
  int32_t range_px;               /* Euclidean range r in pixels */
  uint32_t robot_radius_half_px;  /* D, the robot radius, in half pixels (D = 5 px -> 10) */
  uint32_t egvg_distance_half_px; /* L, the Extended GVG distance, in half pixels; 0 = plain GVG */
  uint8_t all_occupied;           /* 1: step 3' (every occupied pixel a seed) */
  /* step 2: a cell is occupied when its value > threshold; a cell equal to unknown_value
   * (when has_unknown) follows unknown_policy instead */
  int16_t threshold;
  uint8_t has_unknown;
  int16_t unknown_value;
  uint8_t unknown_policy; /* TOPOGRID_UNKNOWN_* */
  /* steps 6-10 (topogrid::graph_params; D is the robot_radius_half_px step 5 ran with) */
  uint8_t keep;          /* TOPOGRID_KEEP_* */
  uint8_t merge_degree2; /* 1: merge chains of degree-2 vertices into one edge */
  uint8_t leaves;        /* TOPOGRID_LEAVES_*; ROBOT judges dead ends by the same D as step 5 */
  /* Thresholds, with the C++ defaults from topogrid_default_params (a zeroed struct is
   * refused with TOPOGRID_BAD_ARGUMENT): */
  uint32_t loop_min_chain;      /* step 9: pixels a loop from a cluster back to itself needs to be
                                 * kept as a cycle (>= 6; default 12) */
  uint32_t max_touched;         /* step 9: clusters one segment may touch (2 .. 8; default 8) */
  uint32_t cluster_l1;          /* step 8: vertex pixels join at L1 <= this on a row or column
                                 * (default 3, the paper's) */
  uint32_t cluster_l1_off_axis; /* ... and at L1 <= this otherwise (cluster_l1 .. 8; default 4) */
  /* every step */
  uint8_t simd; /* TOPOGRID_SIMD_*: the variant level (default 0, AUTO); a level this build or
                 * CPU lacks is refused with TOPOGRID_BAD_ARGUMENT */
} topogrid_params;

/* nav_msgs/OccupancyGrid cells (-1 unknown, 0..100, occupied above 50), unknown = free,
 * keep the nearest component, no merging, plain GVG, wavefront; dead ends judged by the robot
 * radius (TOPOGRID_LEAVES_ROBOT) and the graph thresholds of topogrid::graph_params: the C++
 * library's defaults, so C and C++ give the same graph for the same D. The origin, range_px
 * and robot_radius_half_px are set to 0: the caller must set them. */
void topogrid_default_params(topogrid_params* p);
/* The same for log-odds cells (occupied above 0, no unknown value). */
void topogrid_log_odds_params(topogrid_params* p);

/* ---- the workspace (steps 3-5): three integers per pixel in the caller's storage ---- */
typedef struct topogrid_workspace {
  /* Read these; the functions below fill them. */
  int32_t width, height;
  uint32_t reached;                       /* free pixels reached by the wavefront (step 3) */
  uint32_t seeds;                         /* occupied pixels that became seeds */
  uint32_t edge_pixels;                   /* skeleton pixels (step 5) */
  int32_t box_x0, box_y0, box_x1, box_y1; /* the zone box (inclusive); outside it cells are stale */
  uint8_t simd_ran[3];                    /* the variant level steps 3, 4 and 5 ran (TOPOGRID_SIMD_*) */
  /* Internal state: do not write. A changed width, height or box is refused by the next
   * stage with TOPOGRID_BAD_SIZE (they are checked against the bound size every time). */
  void* storage_;
  size_t capacity_cells_;
  int32_t bound_width_, bound_height_;
  int32_t origin_x_, origin_y_;
  uint32_t robot_radius_half_px_; /* the D step 5 ran with: the graph's dead-end rule reads it */
  uint8_t mode_;
  uint8_t stage_;
  uint8_t simd_; /* the level step 3 resolved, which steps 4-10 run at */
} topogrid_workspace;

/* Binds `storage` (bytes long, 8-byte aligned) to a width x height grid. */
topogrid_status topogrid_workspace_init(topogrid_workspace* ws, topogrid_mode mode, void* storage,
                                        size_t bytes, int32_t width, int32_t height);

/* Per-pixel results (0 outside the zone box): TOPOGRID_FLAG_REACHED, _SEED, _EDGE (steps
 * 3-5), _GRAPH_VERTEX, _GRAPH_ZONE, _GRAPH_KEEP (steps 6-10); the list is in topogrid/codes.h. */
#define TOPOGRID_C_FLAG(name, NAME, value) TOPOGRID_FLAG_##NAME = (value),
enum topogrid_flag { TOPOGRID_FLAG_LIST(TOPOGRID_C_FLAG) };
#undef TOPOGRID_C_FLAG
uint8_t topogrid_pixel_flags(const topogrid_workspace* ws, int32_t x, int32_t y);

/* ---- step 1 (optional, out of place): k = 3 or 5; dst holds width*height cells of the
 * grid's cell type; afterwards point a topogrid_grid at dst. ---- */
topogrid_status topogrid_median_filter(const topogrid_grid* src, void* dst, int32_t k);
topogrid_status topogrid_binomial_smooth(const topogrid_grid* src, void* dst, int32_t k,
                                         const topogrid_params* p);
/* Deprecated name of topogrid_binomial_smooth (the C++ binomial_smooth), kept for 0.3.x. */
topogrid_status topogrid_smooth(const topogrid_grid* src, void* dst, int32_t k, const topogrid_params* p);

/* ---- steps 3, 4, 5, one call each (in this order; step 5 may be repeated with another
 * robot radius or L) ---- */
topogrid_status topogrid_wavefront(const topogrid_grid* grid, const topogrid_params* p,
                                   topogrid_workspace* ws);
topogrid_status topogrid_vector_distance_map(topogrid_workspace* ws);
topogrid_status topogrid_edge_test(topogrid_workspace* ws, const topogrid_params* p);

/* ---- steps 6-10: the graph ---- */
typedef struct topogrid_vertex {
  int32_t x_q4, y_q4;   /* centre, 1/16 px */
  uint32_t clearance2;  /* squared distance to the nearest obstacle (px^2) */
  uint32_t pixel_count; /* vertex pixels in the cluster */
  uint32_t degree;
} topogrid_vertex;

typedef struct topogrid_edge {
  uint32_t a, b;           /* vertex indices, a != b */
  uint32_t length_q4;      /* 1/16 px, centre of a -> chain -> centre of b */
  uint32_t min_clearance2; /* narrowest point of the passage (px^2) */
  uint32_t first_pixel;    /* its chain: graph.pixels[first_pixel .. + pixel_count), a to b */
  uint32_t pixel_count;
} topogrid_edge;

typedef struct topogrid_pixel {
  uint16_t x, y;
} topogrid_pixel;

typedef struct topogrid_graph {
  const topogrid_vertex* vertices;
  uint32_t vertex_count;
  const topogrid_edge* edges;
  uint32_t edge_count;
  const topogrid_pixel* pixels;
  uint32_t pixel_count;
  /* topogrid::graph_result, field for field (meanings in topogrid/graph.h): */
  uint32_t components;          /* connected components of the graph */
  uint32_t cycles;              /* independent cycles: edges - vertices + components */
  uint32_t skeleton_components; /* step 6: 8-connected components of edge pixels */
  uint32_t kept_pixels;         /* step 6: edge pixels in the kept component(s) */
  uint32_t vertex_pixels;       /* step 7: detected vertex pixels */
  uint32_t segments;            /* step 9: edge segments found */
  uint32_t pruned_dangling;     /* step 9: segments with a free end */
  uint32_t pruned_self_loops;   /* step 9: short segments from a cluster back to itself */
  uint32_t loops_kept;          /* step 9: loops from a vertex back to itself kept as cycles */
  uint32_t pruned_multi;        /* step 9: segments touching three or more clusters */
  uint32_t pruned_leaves;       /* step 10: dead ends dropped by TOPOGRID_LEAVES_ROBOT */
  uint32_t dropped_fragments;   /* step 10, LEAVES_ROBOT: components shorter than 2D dropped */
  uint32_t merged_vertices;     /* step 10: degree-2 vertices removed by merge_degree2 */
  uint32_t joined_passages;     /* LEAVES_ROBOT, before step 6: cuts of step 5's M' joined again */
  uint32_t vertices_used;       /* peak use of the vertex, edge and pixel pools (the counts */
  uint32_t edges_used;          /* above are what step 10's dead ends, fragments and merging */
  uint32_t pixels_used;         /* left of them) */
  uint32_t vertex_pixels_used;  /* peak use of the vertex-pixel pool */
  uint32_t queue_used;          /* peak use of the queue (size the pools from these) */
  uint8_t truncated;            /* 1: a pool was full */
  uint8_t scans_ran;            /* TOPOGRID_SIMD_*: the variant level steps 6-10's scans ran at */
} topogrid_graph;

/* Pool capacities carved out of one buffer. */
typedef struct topogrid_pool_sizes {
  uint32_t vertices, edges, pixels, vertex_pixels, queue;
} topogrid_pool_sizes;

/* The capacities TOPOGRID_GRAPH_POOL_BYTES_FOR_GRID(w, h) stands for. */
topogrid_pool_sizes topogrid_pool_sizes_for_grid(int32_t width, int32_t height);
/* The largest capacities in the proportions of topogrid_pool_sizes_for_grid that fit `bytes`. */
topogrid_pool_sizes topogrid_pool_sizes_for_bytes(int32_t width, int32_t height, size_t bytes);

/* Bytes of the optional edge list for a skeleton of `edge_pixels` pixels (ws.edge_pixels). */
#define TOPOGRID_EDGE_LIST_BYTES(edge_pixels) ((uint64_t)(edge_pixels)*4u)

/* Steps 6-10 on a workspace after step 5. `pool_storage` (bytes long, 8-byte aligned) is
 * split into the pools of `sizes` (NULL: topogrid_pool_sizes_for_bytes). When the bytes past
 * those pools hold TOPOGRID_EDGE_LIST_BYTES(ws->edge_pixels), they become the edge list
 * (topogrid::graph_pools::edge_list): steps 7-9 then visit the edge pixels instead of scanning
 * the skeleton's box; same graph, fewer instructions on large grids. With `sizes` NULL the pools
 * take the whole buffer, so pass sizes to have room for it.
 * D for the dead ends is the one step 5 ran with, kept in the workspace (p->robot_radius_half_px
 * is not read here); a `leaves`, `keep` or threshold out of its range gives TOPOGRID_BAD_ARGUMENT. Returns TOPOGRID_OK or
 * TOPOGRID_TRUNCATED (graph valid, incomplete; both >= 0) or an error (< 0, and then `graph`
 * is empty). `graph` points into the pools. */
topogrid_status topogrid_build_graph(topogrid_workspace* ws, const topogrid_params* p, void* pool_storage,
                                     size_t bytes, const topogrid_pool_sizes* sizes, topogrid_graph* graph);

/* ---- the whole pipeline in one call: workspace init, steps 3-5, and steps 6-10 when
 * pool_storage is not NULL (pools sized by topogrid_pool_sizes_for_bytes). ---- */
topogrid_status topogrid_run(const topogrid_grid* grid, const topogrid_params* p, topogrid_mode mode,
                             void* ws_storage, size_t ws_bytes, void* pool_storage, size_t pool_bytes,
                             topogrid_workspace* ws, topogrid_graph* graph);

/* Compile-time check in every translation unit that includes this header: a compiler that
 * packs the records C reads straight from the graph pools differently from the library fails
 * here instead of misreading them. */
typedef char topogrid_check_record_sizes[sizeof(topogrid_vertex) == 20 && sizeof(topogrid_edge) == 24 &&
                                                 sizeof(topogrid_pixel) == 4 &&
                                                 sizeof(topogrid_pool_sizes) == 20
                                             ? 1
                                             : -1];

#ifdef __cplusplus
}
#endif

#endif
