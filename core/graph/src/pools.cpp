// The graph pools carved from one caller buffer, and the capacities the C API and the host
// tools size them with. Every caller that has one buffer goes through carve_graph_pools.
#include <stddef.h>
#include <stdint.h>

#include "topogrid/graph.h"

namespace topogrid {

namespace {

uint64_t grid_cells(int32_t width, int32_t height) {
  if (width <= 0 || height <= 0) return 0;
  return static_cast<uint64_t>(width) * static_cast<uint64_t>(height);
}

uint32_t clamp_u32(uint64_t v) {
  return v > 0xFFFFFFFFu ? 0xFFFFFFFFu : static_cast<uint32_t>(v);
}

// The pools are carved in this order; only the first needs more than 4-byte alignment, and
// every element size is a multiple of 4, so each pool starts aligned.
static_assert(alignof(graph_cluster_work) <= 8 && sizeof(graph_cluster_work) % 8 == 0, "pool alignment");
static_assert(alignof(graph_vertex) <= 4 && alignof(graph_edge) <= 4 && alignof(graph_vertex_pixel) <= 4 &&
                  alignof(graph_queue_item) <= 4 && alignof(graph_pixel) <= 4,
              "pool alignment");
static_assert(sizeof(graph_vertex) % 4 == 0 && sizeof(graph_edge) % 4 == 0 && sizeof(graph_pixel) % 4 == 0 &&
                  sizeof(graph_vertex_pixel) % 4 == 0 && sizeof(graph_queue_item) % 4 == 0,
              "pool alignment");

}  // namespace

graph_pool_sizes graph_pool_sizes_for_grid(int32_t width, int32_t height) {
  const uint64_t n = grid_cells(width, height);
  graph_pool_sizes s;
  s.vertices = clamp_u32(n / 256u + 16u);
  s.edges = clamp_u32(2u * static_cast<uint64_t>(s.vertices));
  s.pixels = clamp_u32(n / 8u + 16u);
  s.vertex_pixels = clamp_u32(4u * static_cast<uint64_t>(s.vertices));
  s.queue = clamp_u32(n / 16u + 64u);
  return s;
}

graph_pool_sizes graph_pool_sizes_for_bytes(int32_t width, int32_t height, size_t bytes) {
  const graph_pool_sizes base = graph_pool_sizes_for_grid(width, height);
  const uint64_t base_bytes = graph_pool_bytes(base);
  // Every capacity times bytes / base_bytes, in 1/1024 steps, rounded down: the sum of the
  // scaled terms is at most bytes. (base_bytes >= 16 vertices' worth, never 0.)
  // Past 2^40 bytes (more than any pool can address) the capacities clamp anyway; the limit
  // keeps bytes * 1024 and each term times scale inside 64 bits.
  const uint64_t limited = static_cast<uint64_t>(bytes) > (1ull << 40) ? (1ull << 40) : bytes;
  const uint64_t scale = base_bytes ? limited * 1024u / base_bytes : 0u;
  graph_pool_sizes s;
  s.vertices = clamp_u32(base.vertices * scale / 1024u);
  s.edges = clamp_u32(base.edges * scale / 1024u);
  s.pixels = clamp_u32(base.pixels * scale / 1024u);
  s.vertex_pixels = clamp_u32(base.vertex_pixels * scale / 1024u);
  s.queue = clamp_u32(base.queue * scale / 1024u);
  return s;
}

status carve_graph_pools(void* storage, size_t bytes, const graph_pool_sizes& s, graph_pools& p) {
  p = graph_pools();
  if (storage == nullptr || (reinterpret_cast<uintptr_t>(storage) & 7u) != 0) return status::bad_argument;
  if (s.vertices == 0 || s.edges == 0 || s.pixels == 0 || s.vertex_pixels == 0 || s.queue == 0)
    return status::bad_argument;
  // graph_pool_bytes saturates, so on a 32-bit target a total past 4 GiB is refused here
  // and every partial sum below is at most `bytes`.
  if (graph_pool_bytes(s) > bytes) return status::buffer_too_small;
  unsigned char* next = static_cast<unsigned char*>(storage);
  auto take = [&next](size_t count, size_t size) {
    unsigned char* here = next;
    next += count * size;
    return here;
  };
  p.clusters = reinterpret_cast<graph_cluster_work*>(take(s.vertices, sizeof(graph_cluster_work)));
  p.vertices = reinterpret_cast<graph_vertex*>(take(s.vertices, sizeof(graph_vertex)));
  p.max_vertices = s.vertices;
  p.edges = reinterpret_cast<graph_edge*>(take(s.edges, sizeof(graph_edge)));
  p.max_edges = s.edges;
  p.vertex_pixels = reinterpret_cast<graph_vertex_pixel*>(take(s.vertex_pixels, sizeof(graph_vertex_pixel)));
  p.max_vertex_pixels = s.vertex_pixels;
  p.queue = reinterpret_cast<graph_queue_item*>(take(s.queue, sizeof(graph_queue_item)));
  p.max_queue = s.queue;
  p.pixels = reinterpret_cast<graph_pixel*>(take(s.pixels, sizeof(graph_pixel)));
  p.max_pixels = s.pixels;
  return status::ok;
}

}  // namespace topogrid
