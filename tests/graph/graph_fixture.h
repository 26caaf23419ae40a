#ifndef TOPOGRID_TESTS_GRAPH_FIXTURE_H
#define TOPOGRID_TESTS_GRAPH_FIXTURE_H
// Test support for the graph module: pools in std::vectors, the whole pipeline on a drawn
// grid, a structural check of any graph build_graph leaves, and an ASCII picture for failures.
#include <stdint.h>
#include <stdio.h>

#include <string>
#include <vector>

#include "drawn_grid.h"
#include "topogrid/graph.h"

namespace topogrid_test {

// The start of one pool, readable like the std::vector the tests copy results out of.
template <typename E>
struct pool_start {
  E* ptr = nullptr;
  E* begin() const { return ptr; }
  E* data() const { return ptr; }
};

// Pools carved from one heap buffer by the library's own helper, as every caller does.
struct owned_pools {
  std::vector<uint64_t> buffer;
  topogrid::graph_pools pools;
  pool_start<topogrid::graph_vertex> vertices;
  pool_start<topogrid::graph_edge> edges;
  pool_start<topogrid::graph_pixel> pixels;
  std::vector<topogrid::graph_pixel> edge_list;  // optional: empty = none
  owned_pools(uint32_t v, uint32_t e, uint32_t px, uint32_t vp, uint32_t q, uint32_t el = 0)
      : buffer((topogrid::graph_pool_bytes(v, e, px, vp, q) + 7u) / 8u), edge_list(el) {
    topogrid::carve_graph_pools(buffer.data(), buffer.size() * 8u,
                                topogrid::graph_pool_sizes{v, e, px, vp, q}, pools);
    vertices.ptr = pools.vertices;
    edges.ptr = pools.edges;
    pixels.ptr = pools.pixels;
    pools.edge_list = edge_list.empty() ? nullptr : edge_list.data();
    pools.max_edge_list = static_cast<uint32_t>(edge_list.size());
  }
  const topogrid::graph_pools& view() const { return pools; }
};

// The pipeline's output, copied out of the pools.
struct built_graph {
  topogrid::status skeleton_status = topogrid::status::not_ready;
  topogrid::status status = topogrid::status::not_ready;
  topogrid::graph_result result;
  std::vector<topogrid::graph_vertex> vertices;
  std::vector<topogrid::graph_edge> edges;
  std::vector<topogrid::graph_pixel> pixels;
  std::string picture;  // the workspace's flags as text, for failure messages
  std::vector<uint32_t> degrees_of(uint32_t min_degree) const {
    std::vector<uint32_t> d;
    for (const auto& v : vertices)
      if (v.degree >= min_degree) d.push_back(v.degree);
    return d;
  }
};

// '#' seed, '.' reached, 'e' skeleton, 'V' vertex pixel, 'z' zone on skeleton, ' ' other.
template <typename T>
std::string picture_of(const topogrid::workspace<T>& ws) {
  std::string s;
  for (int32_t y = 0; y < ws.height(); ++y) {
    for (int32_t x = 0; x < ws.width(); ++x) {
      const uint8_t f = ws.flags_at(x, y);
      char c = ' ';
      if (f & topogrid::flag::seed)
        c = '#';
      else if ((f & topogrid::flag::edge) && (f & topogrid::flag::graph_vertex))
        c = 'V';
      else if ((f & topogrid::flag::edge) && (f & topogrid::flag::graph_zone))
        c = 'z';
      else if ((f & topogrid::flag::edge) && (f & topogrid::flag::graph_keep))
        c = 'e';
      else if (f & topogrid::flag::edge)
        c = 'x';
      else if (f & topogrid::flag::reached)
        c = '.';
      s += c;
    }
    s += '\n';
  }
  return s;
}

struct pipeline_options {
  uint32_t robot_radius_half_px = 4;   // D = 2 px, in half pixels
  int32_t range = 0;                   // 0: the whole grid
  uint32_t egvg_distance_half_px = 0;  // 0: plain GVG
  topogrid::graph_params graph;
  uint32_t max_vertices = 4096, max_edges = 8192, max_pixels = 1u << 20, max_vertex_pixels = 1u << 18,
           max_queue = 1u << 18;
  uint32_t max_edge_list = 0;  // 0: no edge list (steps 7-9 scan the skeleton's box)
};

template <typename T = int16_t>
built_graph run_pipeline(const drawn_grid& g, int32_t ox, int32_t oy,
                         const pipeline_options& o = pipeline_options()) {
  built_graph out;
  owned_workspace<T> w(g.width, g.height);
  const int32_t range = o.range ? o.range : (g.width > g.height ? g.width : g.height) * 2;
  topogrid::skeleton_params p =
      params_at(ox, oy, range > topogrid::max_side ? topogrid::max_side : range, o.robot_radius_half_px);
  if (o.egvg_distance_half_px) p.egvg_distance_half_px = o.egvg_distance_half_px;
  out.skeleton_status = topogrid::extract_skeleton(g.view(), p, w.ws);
  owned_pools pools(o.max_vertices, o.max_edges, o.max_pixels, o.max_vertex_pixels, o.max_queue,
                    o.max_edge_list);
  out.status = topogrid::build_graph(w.ws, o.graph, pools.view(), out.result);
  out.vertices.assign(pools.vertices.begin(), pools.vertices.begin() + out.result.vertex_count);
  out.edges.assign(pools.edges.begin(), pools.edges.begin() + out.result.edge_count);
  out.pixels.assign(pools.pixels.begin(), pools.pixels.begin() + out.result.pixel_count);
  out.picture = picture_of(w.ws);
  return out;
}

// Empty when the graph is structurally sound: ids in range, no self-loops, chains inside the
// pixel pool, 8-connected (merged ones too) and starting and ending within 1.5 px (Chebyshev) of
// their vertices' centres, degrees equal to the edges' ends, cycles = E - V + C.
inline std::string graph_defects(const built_graph& g) {
  char buf[160];
  const uint32_t nv = static_cast<uint32_t>(g.vertices.size());
  std::vector<uint32_t> degree(nv, 0);
  for (size_t i = 0; i < g.edges.size(); ++i) {
    const auto& e = g.edges[i];
    if (e.a >= nv || e.b >= nv || e.a == e.b) {
      snprintf(buf, sizeof buf, "edge %zu has ends %u %u of %u vertices", i, e.a, e.b, nv);
      return buf;
    }
    ++degree[e.a];
    ++degree[e.b];
    if (e.pixel_count == 0 || e.first_pixel + e.pixel_count > g.pixels.size()) {
      snprintf(buf, sizeof buf, "edge %zu chain [%u, +%u) outside %zu pixels", i, e.first_pixel,
               e.pixel_count, g.pixels.size());
      return buf;
    }
    for (uint32_t k = 1; k < e.pixel_count; ++k) {
      const auto& p = g.pixels[e.first_pixel + k - 1];
      const auto& q = g.pixels[e.first_pixel + k];
      const int dx = p.x - q.x, dy = p.y - q.y;
      if (dx * dx + dy * dy == 0 || dx > 1 || dx < -1 || dy > 1 || dy < -1) {
        snprintf(buf, sizeof buf, "edge %zu chain breaks at %u", i, k);
        return buf;
      }
    }
    // In 1/16 px: 1.5 px = 24.
    auto far = [&](const topogrid::graph_pixel& p, uint32_t v) {
      const int32_t dx = int32_t(p.x) * 16 - g.vertices[v].x_q4, dy = int32_t(p.y) * 16 - g.vertices[v].y_q4;
      return dx > 24 || dx < -24 || dy > 24 || dy < -24;
    };
    if (far(g.pixels[e.first_pixel], e.a) || far(g.pixels[e.first_pixel + e.pixel_count - 1], e.b)) {
      snprintf(buf, sizeof buf, "edge %zu chain ends more than 1.5 px from its vertices", i);
      return buf;
    }
    if (e.length_q4 < 16u * (e.pixel_count - 1u)) {
      snprintf(buf, sizeof buf, "edge %zu length %u shorter than its chain of %u", i, e.length_q4,
               e.pixel_count);
      return buf;
    }
  }
  for (uint32_t v = 0; v < nv; ++v)
    if (degree[v] != g.vertices[v].degree) {
      snprintf(buf, sizeof buf, "vertex %u degree %u, edges say %u", v, g.vertices[v].degree, degree[v]);
      return buf;
    }
  if (g.result.cycles + nv != g.edges.size() + g.result.components) return "cycles != E - V + C";
  return "";
}

}  // namespace topogrid_test

#endif
