#ifndef TOPOGRID_GRAPH_H
#define TOPOGRID_GRAPH_H
// The bounded-pool graph module: steps 6-10 of the paper, from the edge pixels the core left in
// a workspace (step 5) to a graph of places (vertices) and passages (edges).
//
//   step 6   keep the skeleton component nearest the origin, the largest one, or all
//   step 7   vertex pixels: edge crossings on a closed contour, plus the 7-of-8 rule
//   step 8   clustering of vertex pixels (L1 <= 3, or <= 4 off-axis), centres, zones
//   step 9   edge segments between exactly two distinct clusters; a real loop from a cluster
//            back to itself is split by two new vertices; the rest is pruned
//   step 10  degrees, optional merging of chains of degree-2 vertices, counts
//
// Same rules as the core: no heap, no float, no recursion; all storage is the caller's
// (graph_pools). A full pool never overflows: build_graph returns status::truncated and the
// graph it leaves is valid (every edge's a and b name an existing vertex, every pixel range
// lies inside the pixel pool), only incomplete.
//
// Units: pixel coordinates (x = column, y = row, row 0 at the top), positions and lengths in
// 1/16 pixel (suffix _q4: value / 16.0 gives pixels), clearances as squared pixel distances
// (suffix 2: sqrt(value) gives pixels). The host converts; the targets never need a float.
#include <stddef.h>
#include <stdint.h>

#include "topogrid/simd.h"
#include "topogrid/status.h"
#include "topogrid/workspace.h"

namespace topogrid {

constexpr uint32_t graph_q4_one = 16;  // 1 pixel in the _q4 unit

// A place: a cluster of vertex pixels.
struct graph_vertex {
  int32_t x_q4;  // centre = mean of the cluster's vertex pixels, in 1/16 px (rounded)
  int32_t y_q4;
  uint32_t clearance2;   // squared distance (px^2) to the nearest obstacle at the centre pixel
                         // (or at the cluster's vertex pixel nearest the centre when the centre
                         // pixel was not reached by the wavefront)
  uint32_t pixel_count;  // vertex pixels in the cluster (step 7's detections, before zones)
  uint32_t degree;       // edges ending here (an edge from v to v would count twice; there are none)
};

// A pixel of an edge's chain. Grid sides are at most 32767, so 16 bits hold a coordinate.
struct graph_pixel {
  uint16_t x;
  uint16_t y;
};

// A passage between two distinct vertices.
struct graph_edge {
  uint32_t a;  // vertex ids (index into graph_pools::vertices), a != b
  uint32_t b;
  uint32_t length_q4;       // centre of a -> chain -> centre of b, in 1/16 px (see segments.cpp)
  uint32_t min_clearance2;  // min over the segment's pixels of the squared clearance (px^2):
                            // the narrowest point of the passage (the joins to the vertices,
                            // which cross the vertex clusters, are not counted)
  uint32_t first_pixel;     // the chain: pixels[first_pixel .. first_pixel + pixel_count),
  uint32_t pixel_count;     // ordered from a to b, 8-connected, through skeleton pixels (in robot
                            // mode also a joined passage's, which the workspace's flags do not
                            // mark as skeleton after the run); its first pixel lies within
                            // 1 px (Chebyshev) of a's centre pixel, its last within 1 px of b's,
                            // so within 1.5 px of the centres themselves
};

// Work storage of step 8 (one entry per vertex pixel, plus one per cluster centre).
struct graph_vertex_pixel {
  uint32_t key;   // y * width + x
  uint32_t link;  // union-find parent during clustering, then the cluster id
};

// Work storage of steps 8-10, one element per vertex: room the caller provides. What the bytes
// hold is private to the module (core/graph/src/cluster_work.h); only the size (32 bytes) and the
// alignment (8) are public, for the pool sizes.
struct graph_cluster_work {
  alignas(8) unsigned char room[32];
};

// Work storage of steps 6 and 9: the flood-fill queue. Step 9 keeps a whole edge segment in
// it, so it must hold the largest segment (a long corridor: about its length times its width).
struct graph_queue_item {
  uint16_t x;
  uint16_t y;
  uint32_t parent;  // index of the item it was reached from (step 9's path back to vertex a)
};

// The caller's pools. Capacities are counts of elements. `clusters` has max_vertices entries.
// Fill it with carve_graph_pools (one buffer for every pool), or declare a static_graph_pools.
struct graph_pools {
  graph_vertex* vertices = nullptr;
  uint32_t max_vertices = 0;
  graph_edge* edges = nullptr;
  uint32_t max_edges = 0;
  graph_pixel* pixels = nullptr;
  uint32_t max_pixels = 0;
  graph_vertex_pixel* vertex_pixels = nullptr;
  uint32_t max_vertex_pixels = 0;
  graph_cluster_work* clusters = nullptr;  // max_vertices entries
  graph_queue_item* queue = nullptr;
  uint32_t max_queue = 0;
  // Optional (may stay null): step 6's list of the edge pixels, in raster order, so that steps
  // 7-9 visit those pixels instead of scanning the skeleton's bounding box. It needs one entry per
  // edge pixel (workspace::edges); missing or too small, the steps scan the box: same output.
  graph_pixel* edge_list = nullptr;
  uint32_t max_edge_list = 0;
};

// Capacities of the pools, in elements (the C API's topogrid_pool_sizes, field for field).
struct graph_pool_sizes {
  uint32_t vertices;
  uint32_t edges;
  uint32_t pixels;
  uint32_t vertex_pixels;
  uint32_t queue;
};

// Bytes of pool storage a configuration needs (to size a static buffer or a linker section).
// SIZE_MAX when the total does not fit in size_t (32 bits on the MCU targets): no buffer is
// that large, so carve_graph_pools refuses it instead of accepting a wrapped, small number.
constexpr size_t graph_pool_bytes(size_t max_vertices, size_t max_edges, size_t max_pixels,
                                  size_t max_vertex_pixels, size_t max_queue) {
  return size_add(size_add(size_add(size_mul(max_vertices, sizeof(graph_vertex) + sizeof(graph_cluster_work)),
                                    size_mul(max_edges, sizeof(graph_edge))),
                           size_add(size_mul(max_pixels, sizeof(graph_pixel)),
                                    size_mul(max_vertex_pixels, sizeof(graph_vertex_pixel)))),
                  size_mul(max_queue, sizeof(graph_queue_item)));
}
constexpr size_t graph_pool_bytes(const graph_pool_sizes& s) {
  return graph_pool_bytes(s.vertices, s.edges, s.pixels, s.vertex_pixels, s.queue);
}

// Pools no skeleton of `edge_pixels` pixels can fill: no list holds more entries than there
// are edge pixels, plus slack for the cluster centres and the vertices step 9 adds to loops;
// the pixel pool twice that, for the joins from the segments to the vertex centres.
// For hosts, where memory follows the map; with them, `truncated` means a bug.
constexpr graph_pool_sizes graph_pool_sizes_for_skeleton(uint32_t edge_pixels) {
  const uint32_t n = edge_pixels > 0xFFFFFFFFu / 2u - 16u ? 0xFFFFFFFFu / 2u : edge_pixels + 16u;
  return graph_pool_sizes{n, 2u * n, 2u * n, 2u * n, n};
}

// Capacities for a typical indoor map of width x height pixels: 1 vertex per 256 pixels (+16),
// two edges per vertex, edge pixels for 1/8 of the grid (+16), 4 vertex pixels per vertex, a
// queue of 1/16 of the grid (+64). The C API's TOPOGRID_POOL_*_FOR_GRID macros.
graph_pool_sizes graph_pool_sizes_for_grid(int32_t width, int32_t height);

// The largest capacities in the proportions of graph_pool_sizes_for_grid whose
// graph_pool_bytes fit `bytes`.
graph_pool_sizes graph_pool_sizes_for_bytes(int32_t width, int32_t height, size_t bytes);

// Carves the pools of `sizes` out of one buffer of `bytes` bytes (8-byte aligned: a uint64_t
// array is) into `pools`. bad_argument for a null or misaligned buffer or a zero capacity,
// buffer_too_small when graph_pool_bytes(sizes) > bytes; `pools` is left empty then.
status carve_graph_pools(void* storage, size_t bytes, const graph_pool_sizes& sizes, graph_pools& pools);

// Pools that own their storage, for firmware that knows its budget at compile time. They are
// the graph_pools (as etl::vector<T, N> is an etl::ivector<T>): pass them to build_graph.
// Not copyable (a copy would point at the other's arrays).
//   static topogrid::static_graph_pools<256, 512, 8192, 2048, 2048> pools;
//   topogrid::build_graph(ws, params, pools, result);
template <uint32_t MaxVertices, uint32_t MaxEdges, uint32_t MaxPixels, uint32_t MaxVertexPixels,
          uint32_t MaxQueue>
class static_graph_pools : public graph_pools {
  static_assert(MaxVertices > 0 && MaxEdges > 0 && MaxPixels > 0 && MaxVertexPixels > 0 && MaxQueue > 0,
                "every pool needs at least one element");

 public:
  static constexpr size_t bytes =
      graph_pool_bytes(MaxVertices, MaxEdges, MaxPixels, MaxVertexPixels, MaxQueue);
  static_graph_pools() {
    vertices = vertex_storage_;
    max_vertices = MaxVertices;
    clusters = cluster_storage_;
    edges = edge_storage_;
    max_edges = MaxEdges;
    pixels = pixel_storage_;
    max_pixels = MaxPixels;
    vertex_pixels = vertex_pixel_storage_;
    max_vertex_pixels = MaxVertexPixels;
    queue = queue_storage_;
    max_queue = MaxQueue;
  }
  static_graph_pools(const static_graph_pools&) = delete;
  static_graph_pools& operator=(const static_graph_pools&) = delete;

 private:
  graph_vertex vertex_storage_[MaxVertices];
  graph_cluster_work cluster_storage_[MaxVertices];
  graph_edge edge_storage_[MaxEdges];
  graph_pixel pixel_storage_[MaxPixels];
  graph_vertex_pixel vertex_pixel_storage_[MaxVertexPixels];
  graph_queue_item queue_storage_[MaxQueue];
};

// Step 6.
enum class keep_mode : uint8_t {
  all,      // every skeleton component
  nearest,  // the component with a pixel nearest the origin (smallest squared distance)
  largest,  // the component with the most pixels (ties: the one met first in raster order)
};

// Step 10: which dead ends (vertices of degree 1 and the chains leading to them) stay.
enum class leaf_rule : uint8_t {
  robot,  // judged by the robot's size (docs/graph.md, "Dead ends"): a dead end whose tip lies
          // less than 2D beyond its junction's clearance disk is dropped, repeatedly; and before
          // step 6 the passages step 5's M' test cut are joined again ("Passages the midpoint
          // test cut")
  paper,  // every dead end the paper's steps 5-9 leave stays (the paper's exact output)
};

// graph_params::loop_min_chain for no loop at all: every segment from a cluster back to itself and
// every closed ring is pruned, as the paper does (the only value a build without the option
// TOPOGRID_GRAPH_LOOPS accepts, docs/footprint.md).
constexpr uint32_t graph_no_loops = 0xFFFFFFFFu;

// Upper bounds of the tunable thresholds below (they size arrays and windows on the stack).
constexpr uint32_t graph_max_touched = 8;
constexpr uint32_t graph_max_cluster_l1 = 8;

struct graph_params {
  keep_mode keep = keep_mode::nearest;
  // Step 10: replace chains through degree-2 vertices by one edge. Off by default in the library,
  // so that default parameters keep the graphs firmware and C API users had; the command line
  // merges by default (docs/graph.md, "Merging").
  bool merge_degree2 = false;
  // The robot rule judges dead ends by D, the robot radius: the one step 5 ran with
  // (workspace::robot_radius_half_px), so a graph cannot be built with another D by mistake.
  leaf_rule leaves = leaf_rule::robot;
  // Step 9: a segment from a cluster back to itself is a real loop (kept as a cycle) when its
  // chain has at least this many pixels (default 12: four clustering radii, about the smallest
  // ring a robot of D >= 2 px can drive around a pillar); shorter ones are pruned as spurs.
  // graph_no_loops prunes them all.
  uint32_t loop_min_chain = 12;
  // Step 9: clusters one segment may touch before it counts as touching too many (2..8); the
  // segment then gives edges to the first max_touched only.
  uint32_t max_touched = graph_max_touched;
  // Step 8: vertex pixels join one cluster at L1 distance <= cluster_l1, or <= cluster_l1_off_axis
  // when not on the same row or column (the paper's 3 and 4; each at most graph_max_cluster_l1,
  // and cluster_l1_off_axis >= cluster_l1).
  uint32_t cluster_l1 = 3;
  uint32_t cluster_l1_off_axis = 4;
};

// What build_graph found, and how much of each pool it used (to size pools for a map).
struct graph_result {
  uint32_t vertex_count = 0;
  uint32_t edge_count = 0;
  uint32_t pixel_count = 0;          // pixels used in the pixel pool
  uint32_t components = 0;           // connected components of the graph (vertices and edges)
  uint32_t cycles = 0;               // independent cycles: edges - vertices + components
  uint32_t skeleton_components = 0;  // step 6: 8-connected components of edge pixels
  uint32_t kept_pixels = 0;          // step 6: edge pixels in the kept component(s)
  uint32_t vertex_pixels = 0;        // step 7: detected vertex pixels
  uint32_t segments = 0;             // step 9: edge segments found
  uint32_t pruned_dangling = 0;      // step 9: segments touching one cluster at one end only, or
                                     // short closed rings touching none
  uint32_t pruned_self_loops = 0;    // step 9: short segments from one cluster back to itself
  uint32_t loops_kept = 0;           // step 9: real loops from one cluster back to itself, each
                                     // kept as a triangle with two new degree-2 vertices, and
                                     // closed rings with no vertex (three new vertices)
  uint32_t pruned_multi = 0;         // step 9: segments touching three or more clusters
  uint32_t pruned_leaves = 0;        // step 10: dead ends dropped by leaf_rule::robot (a dead end
                                     // is the chain from a degree-1 vertex to its junction)
  uint32_t dropped_fragments = 0;    // step 10, leaf_rule::robot: graph components shorter than 2D
                                     // (a lone vertex, a short piece) dropped because the robot
                                     // drives from them to a longer component (or to a fragment
                                     // with a bigger disk), or cannot stand on them untouched
  uint32_t merged_vertices = 0;      // step 10: degree-2 vertices removed by merging
  uint32_t joined_passages = 0;      // leaf_rule::robot, before step 6: cuts of step 5's M' test
                                     // joined again (docs/graph.md, "Passages the midpoint test cut")
  uint32_t vertices_used = 0;        // peak use of pools.vertices, pools.edges and pools.pixels:
  uint32_t edges_used = 0;           // the counts above are what is left after step 10's
  uint32_t pixels_used = 0;          // dead ends, fragments and merging
  uint32_t vertex_pixels_used = 0;   // peak use of pools.vertex_pixels
  uint32_t queue_used = 0;           // peak use of pools.queue
  bool truncated = false;            // a pool was full: the graph is valid but incomplete
  // The variant level the scans of steps 6-10 ran at (topogrid/simd.h): the best the build holds
  // at or below the level step 3 resolved (workspace_state::simd). Every level gives the same
  // graph; int8 workspaces run the plain specification at every level.
  simd_level scans_ran = simd_level::automatic;
};

// Steps 6-10 on a workspace that went through step 5 (otherwise status::not_ready). Uses the
// graph bits (4-7) of the workspace's flags and clears them as it goes, so it can run again
// (flag::graph_mark must be clear on entry: step 3 and every build_graph leave it so); the
// core's bits and the vectors are left as they were. Afterwards flag::graph_keep marks the
// kept skeleton pixels, flag::graph_vertex the vertex pixels (and cluster centres) and
// flag::graph_zone the zones. Returns ok, truncated, bad_argument (null or empty pools, a
// threshold of graph_params out of its range) or not_ready. Instantiated for T = int16_t and int8_t.
template <typename T>
status build_graph(workspace<T>& ws, const graph_params& params, const graph_pools& pools,
                   graph_result& result);

}  // namespace topogrid

#endif
