// Fuzz target: steps 3-5 and then build_graph (steps 6-10) with large, tiny, random-sized and
// empty pools, on the grids of fuzz_grid.h. Checks the graph, not only "no crash":
//   - build_graph returns ok, or truncated exactly when result.truncated (bad_argument for
//     null or empty pools, not_ready without step 5); the counts stay within the pools;
//   - every edge has a != b, both existing vertices; its chain lies in the used part of the
//     pixel pool, inside the grid, on skeleton pixels, and is 8-connected (merged chains may
//     jump across the removed vertex's zone); every vertex's centre is inside the grid;
//   - each vertex's degree equals the number of edge ends at it; cycles = E - V + C;
//   - the core's flags and vectors are left as they were; a second call gives the same graph;
//   - int8 and int16 workspaces give the same graph when int8 accepts the zone.
//
// Input: pool byte (low 2 bits: 0 large, 1 one element each, 2 sizes from the next 5 bytes,
// 3 empty or null pools), graph byte (keep mode, merge_degree2), then fuzz_grid.h's layout.
#include <stddef.h>
#include <stdint.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include "fuzz_grid.h"
#include "graph_fixture.h"
#include "topogrid/graph.h"

namespace {

using namespace topogrid;
using namespace topogrid_fuzz;
using topogrid_test::owned_pools;

template <typename T>
struct pipeline {
  std::vector<cell<T>> storage;
  workspace<T> ws;
  status skeleton = status::not_ready;
};

template <typename T, typename V>
void run_skeleton(const fuzz_case& c, const std::vector<V>& cells, const skeleton_params& p,
                  pipeline<T>& out) {
  out.storage.resize(size_t(c.width) * size_t(c.height));
  FUZZ_CHECK(workspace_init(out.ws, out.storage.data(), out.storage.size(), c.width, c.height) == status::ok);
  out.skeleton = extract_skeleton(view_of(c, cells), p, out.ws);
}

// The structural checks of one build_graph result.
template <typename T>
void check_graph(const workspace<T>& ws, const graph_pools& pools, const graph_params& gp, status s,
                 const graph_result& r) {
  FUZZ_CHECK(s == status::ok || s == status::truncated);
  FUZZ_CHECK((s == status::truncated) == r.truncated);
  FUZZ_CHECK(r.vertex_count <= pools.max_vertices && r.edge_count <= pools.max_edges);
  FUZZ_CHECK(r.pixel_count <= pools.max_pixels);
  FUZZ_CHECK(r.vertex_pixels_used <= pools.max_vertex_pixels && r.queue_used <= pools.max_queue);
  // Step 5's edge pixels, and in robot mode the passages joined before step 6 (passages.cpp):
  // each at most max(2D, 2) px long, 2D px being robot_radius_half_px.
  const uint32_t longest_join = ws.robot_radius_half_px() > 2u ? ws.robot_radius_half_px() : 2u;
  FUZZ_CHECK(uint64_t(r.kept_pixels) <= uint64_t(ws.edges()) + uint64_t(r.joined_passages) * longest_join);
  if (gp.leaves == leaf_rule::paper) FUZZ_CHECK(r.joined_passages == 0);
  if (!gp.merge_degree2) FUZZ_CHECK(r.merged_vertices == 0);
  std::vector<uint32_t> degree(r.vertex_count, 0);
  for (uint32_t i = 0; i < r.edge_count; ++i) {
    const graph_edge& e = pools.edges[i];
    FUZZ_CHECK(e.a < r.vertex_count && e.b < r.vertex_count && e.a != e.b);
    ++degree[e.a];
    ++degree[e.b];
    FUZZ_CHECK(e.pixel_count > 0);
    FUZZ_CHECK(uint64_t(e.first_pixel) + e.pixel_count <= r.pixel_count);
    // A pixel off the skeleton belongs to a straight join from a vertex's centre pixel (graph.h):
    // the k-th pixel of a join lies at Chebyshev distance k + 1 from that centre pixel, or k when
    // the chain starts on the centre pixel itself (within 1 px of it, as graph.h allows: a dead
    // end placed on its corridor's axis has its centre on its chain).
    auto on_join = [&](const graph_pixel& q, uint32_t v, uint32_t k) {
      const int32_t cx = (pools.vertices[v].x_q4 + 8) / 16, cy = (pools.vertices[v].y_q4 + 8) / 16;
      const int32_t dx = std::abs(int32_t(q.x) - cx), dy = std::abs(int32_t(q.y) - cy);
      const uint32_t chebyshev = uint32_t(dx > dy ? dx : dy);
      return chebyshev == k + 1u || chebyshev == k;
    };
    for (uint32_t k = 0; k < e.pixel_count; ++k) {
      const graph_pixel& q = pools.pixels[e.first_pixel + k];
      FUZZ_CHECK(q.x < ws.width() && q.y < ws.height());
      // In robot mode a chain may also cross a joined passage's pixels: reached pixels that
      // step 5 left out for M' alone, off the skeleton again once build_graph is done.
      const uint8_t f = ws.flags_at(q.x, q.y);
      const bool passage = r.joined_passages > 0 && (f & flag::reached);
      if (!r.merged_vertices)
        FUZZ_CHECK((f & flag::edge) || passage || on_join(q, e.a, k) || on_join(q, e.b, e.pixel_count - 1u - k));
      if (k == 0) continue;
      const graph_pixel& prev = pools.pixels[e.first_pixel + k - 1];
      const int32_t dx = int32_t(q.x) - prev.x, dy = int32_t(q.y) - prev.y;
      FUZZ_CHECK(dx != 0 || dy != 0);
      if (!r.merged_vertices) FUZZ_CHECK(dx >= -1 && dx <= 1 && dy >= -1 && dy <= 1);
    }
    FUZZ_CHECK(e.length_q4 >= graph_q4_one * (e.pixel_count - 1u));
  }
  for (uint32_t v = 0; v < r.vertex_count; ++v) {
    const graph_vertex& gv = pools.vertices[v];
    FUZZ_CHECK(gv.degree == degree[v]);
    FUZZ_CHECK(gv.pixel_count > 0);
    FUZZ_CHECK(gv.x_q4 >= 0 && gv.x_q4 <= int32_t(graph_q4_one) * (ws.width() - 1));
    FUZZ_CHECK(gv.y_q4 >= 0 && gv.y_q4 <= int32_t(graph_q4_one) * (ws.height() - 1));
  }
  FUZZ_CHECK(r.components <= r.vertex_count);
  FUZZ_CHECK(uint64_t(r.cycles) + r.vertex_count == uint64_t(r.edge_count) + r.components);
}

struct graph_copy {
  status s = status::not_ready;
  graph_result r;
  std::vector<graph_vertex> vertices;
  std::vector<graph_edge> edges;
  std::vector<graph_pixel> pixels;
};

graph_copy copy_of(status s, const graph_result& r, const graph_pools& p) {
  graph_copy g;
  g.s = s;
  g.r = r;
  g.vertices.assign(p.vertices, p.vertices + r.vertex_count);
  g.edges.assign(p.edges, p.edges + r.edge_count);
  g.pixels.assign(p.pixels, p.pixels + r.pixel_count);
  return g;
}

void check_equal(const graph_copy& a, const graph_copy& b) {
  FUZZ_CHECK(a.s == b.s);
  const graph_result &x = a.r, &y = b.r;  // field by field: the struct has padding
  FUZZ_CHECK(x.vertex_count == y.vertex_count && x.edge_count == y.edge_count &&
             x.pixel_count == y.pixel_count);
  FUZZ_CHECK(x.components == y.components && x.cycles == y.cycles && x.truncated == y.truncated);
  FUZZ_CHECK(x.skeleton_components == y.skeleton_components && x.kept_pixels == y.kept_pixels);
  FUZZ_CHECK(x.vertex_pixels == y.vertex_pixels && x.segments == y.segments);
  FUZZ_CHECK(x.pruned_dangling == y.pruned_dangling && x.pruned_self_loops == y.pruned_self_loops);
  FUZZ_CHECK(x.pruned_multi == y.pruned_multi && x.merged_vertices == y.merged_vertices &&
             x.loops_kept == y.loops_kept);
  FUZZ_CHECK(x.vertex_pixels_used == y.vertex_pixels_used && x.queue_used == y.queue_used);
  FUZZ_CHECK(a.vertices.size() == b.vertices.size() && a.edges.size() == b.edges.size());
  FUZZ_CHECK(a.pixels.size() == b.pixels.size());
  FUZZ_CHECK(a.vertices.empty() || std::memcmp(a.vertices.data(), b.vertices.data(),
                                               a.vertices.size() * sizeof(graph_vertex)) == 0);
  FUZZ_CHECK(a.edges.empty() ||
             std::memcmp(a.edges.data(), b.edges.data(), a.edges.size() * sizeof(graph_edge)) == 0);
  FUZZ_CHECK(a.pixels.empty() ||
             std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(graph_pixel)) == 0);
}

// build_graph twice on one workspace: checks both, the core's state, and returns the graph.
template <typename T>
graph_copy build_checked(workspace<T>& ws, const graph_params& gp, const graph_pools& pools) {
  std::vector<cell<T>> before(ws.data(), ws.data() + size_t(ws.width()) * size_t(ws.height()));
  graph_result r;
  const status s = build_graph(ws, gp, pools, r);
  check_graph(ws, pools, gp, s, r);
  const graph_copy first = copy_of(s, r, pools);
  for (int32_t y = ws.box().y0; y <= ws.box().y1; ++y)
    for (int32_t x = ws.box().x0; x <= ws.box().x1; ++x) {
      const cell<T>& now = ws.at(x, y);
      const cell<T>& was = before[size_t(y) * size_t(ws.width()) + size_t(x)];
      FUZZ_CHECK(now.dx == was.dx && now.dy == was.dy);
      FUZZ_CHECK((now.flags & flag::core_mask) == (was.flags & flag::core_mask));
    }
  graph_result r2;
  const status s2 = build_graph(ws, gp, pools, r2);
  check_equal(first, copy_of(s2, r2, pools));
  return first;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  byte_reader in(data, size);
  const uint8_t pool_mode = in.u8() & 3;
  const uint8_t gbyte = in.u8();
  graph_params gp;
  gp.keep = gbyte % 3 == 0 ? keep_mode::nearest : gbyte % 3 == 1 ? keep_mode::largest : keep_mode::all;
  gp.merge_degree2 = (gbyte & 0x80) != 0;
  uint32_t sizes[5] = {4096, 8192, 1u << 18, 1u << 16, 1u << 16};
  if (pool_mode == 1) {
    for (uint32_t& s : sizes) s = 1;
  } else if (pool_mode == 2) {
    for (uint32_t& s : sizes) s = 1u + in.u8() * 4u;
  }
  const uint8_t opt =
      in.u8() & static_cast<uint8_t>(~opt_wild);  // valid parameters: the graph is the subject
  fuzz_case c;
  decode_case(opt, in, c);

  pipeline<int16_t> w16;
  run_skeleton(c, c.cells8, c.params, w16);
  owned_pools storage(sizes[0], sizes[1], sizes[2], sizes[3], sizes[4]);
  const graph_pools pools = storage.view();
  graph_result r;
  if (pool_mode == 3) {  // empty or missing pools are refused
    graph_pools bad = pools;
    bad.max_vertices = 0;
    FUZZ_CHECK(build_graph(w16.ws, gp, bad, r) == status::bad_argument);
    bad = pools;
    bad.queue = nullptr;
    FUZZ_CHECK(build_graph(w16.ws, gp, bad, r) == status::bad_argument);
    return 0;
  }
  if (w16.skeleton != status::ok) {
    FUZZ_CHECK(build_graph(w16.ws, gp, pools, r) == status::not_ready);
    return 0;
  }
  const graph_copy g16 = build_checked(w16.ws, gp, pools);

  pipeline<int8_t> w8;
  run_skeleton(c, c.cells8, c.params, w8);
  if (w8.skeleton == status::ok) check_equal(g16, build_checked(w8.ws, gp, pools));
  return 0;
}
