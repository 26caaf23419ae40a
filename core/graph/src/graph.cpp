// Steps 6-10: from the core's edge pixels to a graph. See graph.h for the contract.
//
// The steps live in their own files, sharing the builder of internal.h: step 6 in components.cpp,
// step 7 in vertices.cpp, step 8 in clusters.cpp, step 9 in segments.cpp; step 10 (degrees,
// merging of degree-2 chains, counts) and build_graph, which runs them in order, here.
// Choices where the paper leaves room are explained at the top of each step's file (docs/graph.md
// explains them for users).
#include "internal.h"

namespace topogrid {
namespace graph_detail {

// Runs the steps in order (the bits each step leaves are described in internal.h).
template <typename T>
void builder<T>::run() {
  keep_components();   // step 6
  detect_vertices();   // step 7
  cluster_vertices();  // step 8
  extract_edges();     // step 9
  finish_graph();      // step 10
  clear_bits(flag::graph_mark);
}

template <typename T>
void builder<T>::count_degrees() {
  for (uint32_t v = 0; v < res_.vertex_count; ++v) {
    pools_.vertices[v].degree = 0;
    pools_.clusters[v].edge0 = pools_.clusters[v].edge1 = none_id;
  }
  for (uint32_t i = 0; i < res_.edge_count; ++i) {
    const graph_edge& e = pools_.edges[i];
    if (e.a == none_id) continue;
    const uint32_t ends[2] = {e.a, e.b};
    for (uint32_t v : ends) {
      graph_cluster_work& w = pools_.clusters[v];
      if (w.edge0 == none_id)
        w.edge0 = i;
      else if (w.edge1 == none_id)
        w.edge1 = i;
      ++pools_.vertices[v].degree;
    }
  }
}

// Copies an edge's chain to the pixel pool's free end, oriented to start at vertex `from`.
template <typename T>
void builder<T>::append_chain(const graph_edge& e, uint32_t from) {
  for (uint32_t k = 0; k < e.pixel_count; ++k) {
    const uint32_t src = e.a == from ? e.first_pixel + k : e.first_pixel + e.pixel_count - 1u - k;
    pools_.pixels[res_.pixel_count++] = pools_.pixels[src];
  }
}

// Replaces the two edges at degree-2 vertex v (u - v - w, u != w) by one edge u - w.
template <typename T>
bool builder<T>::merge_at(uint32_t v) {
  graph_cluster_work& wv = pools_.clusters[v];
  graph_edge& e1 = pools_.edges[wv.edge0];
  graph_edge& e2 = pools_.edges[wv.edge1];
  const uint32_t u = e1.a == v ? e1.b : e1.a;
  const uint32_t w = e2.a == v ? e2.b : e2.a;
  if (u == w) return false;  // would make a loop u - u: keep the cycle visible
  const uint32_t need = e1.pixel_count + 1u + e2.pixel_count;
  if (pools_.max_pixels - res_.pixel_count < need) {
    res_.truncated = true;
    return false;
  }
  const uint32_t first = res_.pixel_count;
  append_chain(e1, u);
  const graph_vertex& c = pools_.vertices[v];
  pools_.pixels[res_.pixel_count++] =
      graph_pixel{static_cast<uint16_t>((c.x_q4 + int32_t(graph_q4_one / 2)) / int32_t(graph_q4_one)),
                  static_cast<uint16_t>((c.y_q4 + int32_t(graph_q4_one / 2)) / int32_t(graph_q4_one))};
  append_chain(e2, v);
  e1.a = u;
  e1.b = w;
  e1.first_pixel = first;
  e1.pixel_count = need;
  e1.length_q4 = e1.length_q4 + e2.length_q4;
  if (e2.min_clearance2 < e1.min_clearance2) e1.min_clearance2 = e2.min_clearance2;
  const uint32_t gone = wv.edge1;
  e2.a = e2.b = none_id;
  graph_cluster_work& ww = pools_.clusters[w];
  if (ww.edge0 == gone) ww.edge0 = wv.edge0;
  if (ww.edge1 == gone) ww.edge1 = wv.edge0;
  pools_.vertices[v].degree = 0;
  wv.link = none_id;  // removed
  return true;
}

template <typename T>
void builder<T>::merge_degree2() {
  for (uint32_t v = 0; v < res_.vertex_count; ++v) {
    const graph_cluster_work& w = pools_.clusters[v];
    if (pools_.vertices[v].degree != 2 || w.edge1 == none_id) continue;
    if (merge_at(v)) ++res_.merged_vertices;
  }
  // Renumber the vertices that are left, then drop the removed edges.
  uint32_t nv = 0;
  for (uint32_t v = 0; v < res_.vertex_count; ++v) {
    if (pools_.clusters[v].link == none_id) continue;
    pools_.clusters[v].link = nv;
    pools_.vertices[nv] = pools_.vertices[v];
    ++nv;
  }
  uint32_t ne = 0;
  for (uint32_t i = 0; i < res_.edge_count; ++i) {
    graph_edge e = pools_.edges[i];
    if (e.a == none_id) continue;
    e.a = pools_.clusters[e.a].link;
    e.b = pools_.clusters[e.b].link;
    pools_.edges[ne++] = e;
  }
  res_.vertex_count = nv;
  res_.edge_count = ne;
  compact_pixels();
}

// Moves the live chains down over the ones merging left behind, in order of position, using
// the vertex-pixel pool (free after step 9) to sort them. Skipped if that pool is too small.
template <typename T>
void builder<T>::compact_pixels() {
  if (res_.edge_count > pools_.max_vertex_pixels) return;
  graph_vertex_pixel* order = pools_.vertex_pixels;
  for (uint32_t i = 0; i < res_.edge_count; ++i)
    order[i] = graph_vertex_pixel{pools_.edges[i].first_pixel, i};
  sort_by_key(order, res_.edge_count);
  uint32_t used = 0;
  for (uint32_t k = 0; k < res_.edge_count; ++k) {
    graph_edge& e = pools_.edges[order[k].link];
    for (uint32_t p = 0; p < e.pixel_count; ++p) pools_.pixels[used + p] = pools_.pixels[e.first_pixel + p];
    e.first_pixel = used;
    used += e.pixel_count;
  }
  res_.pixel_count = used;
}

template <typename T>
void builder<T>::count_components() {
  graph_cluster_work* w = pools_.clusters;
  for (uint32_t v = 0; v < res_.vertex_count; ++v) w[v].link = v;
  auto root = [w](uint32_t v) {
    while (w[v].link != v) {
      w[v].link = w[w[v].link].link;
      v = w[v].link;
    }
    return v;
  };
  uint32_t components = res_.vertex_count;
  for (uint32_t i = 0; i < res_.edge_count; ++i) {
    const uint32_t ra = root(pools_.edges[i].a), rb = root(pools_.edges[i].b);
    if (ra == rb) continue;
    w[ra < rb ? rb : ra].link = ra < rb ? ra : rb;
    --components;
  }
  res_.components = components;
  res_.cycles = res_.edge_count + components - res_.vertex_count;
}

template <typename T>
void builder<T>::finish_graph() {
  count_degrees();
  if (params_.merge_degree2) {
    merge_degree2();
    count_degrees();
  }
  count_components();
}

}  // namespace graph_detail

template <typename T>
status build_graph(workspace<T>& ws, const graph_params& params, const graph_pools& pools,
                   graph_result& result) {
  result = graph_result();
  const status bound = ws.check();
  if (bound != status::ok) return bound;
  if (pools.vertices == nullptr || pools.edges == nullptr || pools.pixels == nullptr ||
      pools.vertex_pixels == nullptr || pools.clusters == nullptr || pools.queue == nullptr ||
      pools.max_vertices == 0 || pools.max_edges == 0 || pools.max_pixels == 0 ||
      pools.max_vertex_pixels == 0 || pools.max_queue == 0)
    return status::bad_argument;
  if (ws.stage < 5) return status::not_ready;
  graph_detail::builder<T>(ws, params, pools, result).run();
  return result.truncated ? status::truncated : status::ok;
}

template status build_graph<int16_t>(workspace<int16_t>&, const graph_params&, const graph_pools&,
                                     graph_result&);
template status build_graph<int8_t>(workspace<int8_t>&, const graph_params&, const graph_pools&,
                                    graph_result&);

}  // namespace topogrid
