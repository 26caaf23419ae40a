// The graph pools, sized from the skeleton and grown on demand (graph_pools.h).
#include "graph_pools.h"

#include <stdint.h>

#include <vector>

#include "run_clock.h"
#include "topogrid_host/big_buffer.h"

namespace topogrid_host {
namespace {

// The host sizes the graph pools from the skeleton, not for the worst case: they start small
// and grow (doubling the busy ones) when build_graph reports a full pool, within the memory
// budget. graph_pool_sizes_for_skeleton is the most any skeleton of that size can need.
topogrid::graph_pool_sizes first_pools(uint32_t edge_pixels) {
  const topogrid::graph_pool_sizes most = topogrid::graph_pool_sizes_for_skeleton(edge_pixels);
  const uint32_t n = edge_pixels / 8u + 1024u;
  auto at_most = [](uint32_t v, uint32_t cap) { return v < cap ? v : cap; };
  // The pixel pool holds the kept edges' pixels and their joins, nearly all of the skeleton.
  return {at_most(n, most.vertices), at_most(2u * n, most.edges), most.pixels,
          at_most(2u * n, most.vertex_pixels), at_most(n, most.queue)};
}

// After a truncated build: doubles the pools that were at least half used (all of them when
// none was), each up to its largest size. False when none can grow.
bool grow_pools(topogrid::graph_pool_sizes& s, const topogrid::graph_result& used, uint32_t edge_pixels) {
  const topogrid::graph_pool_sizes most = topogrid::graph_pool_sizes_for_skeleton(edge_pixels);
  uint32_t* const caps[] = {&s.vertices, &s.edges, &s.pixels, &s.vertex_pixels, &s.queue};
  const uint32_t uses[] = {used.vertex_count, used.edge_count, used.pixel_count, used.vertex_pixels_used,
                           used.queue_used};
  const uint32_t limits[] = {most.vertices, most.edges, most.pixels, most.vertex_pixels, most.queue};
  bool any_busy = false;
  for (int i = 0; i < 5; ++i) any_busy = any_busy || (uses[i] >= *caps[i] / 2 && *caps[i] < limits[i]);
  bool grew = false;
  for (int i = 0; i < 5; ++i) {
    if (*caps[i] >= limits[i] || (any_busy && uses[i] < *caps[i] / 2)) continue;
    const uint64_t doubled = uint64_t(*caps[i]) * 2u;
    *caps[i] = doubled < limits[i] ? static_cast<uint32_t>(doubled) : limits[i];
    grew = true;
  }
  return grew;
}

// v = the first n items of `from`, in pages offered for huge pages before the copy touches them.
template <typename T>
void copy_huge(std::vector<T>& v, const T* from, uint32_t n) {
  v.clear();
  v.reserve(n);
  advise_huge_pages(v.data(), size_t(n) * sizeof(T));
  v.assign(from, from + n);
}

// Steps 6-10 with pools that grow within `budget` bytes, carved from one uninitialised buffer
// (build_graph writes before it reads). Returns the time of build_graph alone.
}  // namespace

int64_t run_graph(pipeline_output& out, uint64_t budget) {
  topogrid::graph_pool_sizes sizes = first_pools(out.ws.edges());
  // Less room than the first guess: pools that fit (build_graph then says truncated).
  while (topogrid::graph_pool_bytes(sizes) > budget && sizes.vertices > 1) {
    uint32_t* const all[] = {&sizes.vertices, &sizes.edges, &sizes.pixels, &sizes.vertex_pixels,
                             &sizes.queue};
    for (uint32_t* v : all) *v = *v / 2u ? *v / 2u : 1u;
    out.memory_full = true;
  }
  // The optional list of edge pixels (graph.h): steps 7-9 visit them instead of scanning a box.
  // Both in huge pages (big_buffer.h): at 4000x4000 the pools are 8-22 MB, which in 4 KiB pages
  // cost a few thousand page faults while build_graph first writes them.
  // Room for the pixels robot mode joins before step 6 too (docs/graph.md, "Passages the midpoint
  // test cut"): a few per thousand edge pixels on the maps measured.
  const uint32_t listed = out.ws.edges() + out.ws.edges() / 64u + 256u;
  big_buffer<topogrid::graph_pixel> edge_list(listed + 1u);
  big_buffer<uint64_t> buffer;
  topogrid::graph_pools pools;
  int64_t build_us = 0;
  topogrid::status s;
  for (;;) {
    const size_t bytes = topogrid::graph_pool_bytes(sizes);
    buffer = big_buffer<uint64_t>();  // the old pools go before the new ones come
    buffer = big_buffer<uint64_t>((bytes + 7u) / 8u);
    const topogrid::status carved =
        topogrid::carve_graph_pools(buffer.data(), (bytes + 7u) / 8u * 8u, sizes, pools);
    if (carved != topogrid::status::ok)
      throw graph_problem{carved};
    pools.edge_list = edge_list.data();
    pools.max_edge_list = listed;
    out.pool_bytes = bytes;
    const auto t = clock_type::now();
    s = topogrid::build_graph(out.ws, out.graph_params, pools, out.graph);
    build_us += micros_since(t);
    if (s != topogrid::status::truncated) break;
    topogrid::graph_pool_sizes bigger = sizes;
    if (!grow_pools(bigger, out.graph, out.ws.edges())) break;
    if (topogrid::graph_pool_bytes(bigger) > budget) {
      out.memory_full = true;
      break;
    }
    sizes = bigger;
  }
  if (s == topogrid::status::truncated) {
    out.truncated = true;
  } else if (s != topogrid::status::ok) {
    throw graph_problem{s};
  } else {
    out.memory_full = false;
  }
  copy_huge(out.vertices, pools.vertices, out.graph.vertex_count);
  copy_huge(out.edges, pools.edges, out.graph.edge_count);
  copy_huge(out.pixels, pools.pixels, out.graph.pixel_count);
  return build_us;
}

}  // namespace topogrid_host
