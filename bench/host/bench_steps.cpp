// Per-step timings of the pipeline on one grid: the median over repeated runs of each step, in
// nanoseconds and in time-stamp-counter ticks, as CSV rows (one per step) on stdout.
//
//   bench_steps GRID [--all-occupied] [--repeats N | --budget-ms MS] [--header]
//               [--dump-grid FILE] [--robot-radius-half-px N]
//   GRID: synthetic:SIZE | map:NAME | crop:NAME:SIZE | scaled:NAME:SIZE | file:PATH (bench_grids.h)
//
// Steps, numbered as in the paper:
//   step1     median 3x3 then binomial 3x3 on the raw grid (optional; its output is not fed to
//             step 3, so every other step sees the same cells as the peers)
//   step3     wavefront (binarization, step 2, is done on the fly inside it), or step 3'
//   step4     vEDM;  step5  edge test;  step6-10  build_graph (when the graph module is built) as
//             the command line runs it: nearest component, robot leaves, merging, the edge list
//   total     steps 2-10 (the sum per run, then the median): step 1 is not in it
// Range r covers the whole grid from the origin (the free pixel nearest the centre); D = 5 px.
// Nothing is allocated while a run is timed; a first, untimed run warms the caches and sizes the
// graph pools.
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <algorithm>
#include <string>
#include <vector>

#include "bench_clock.h"
#include "bench_grids.h"
#include "pgm_fixture.h"
#include "topogrid/steps.h"
#include "topogrid_host/big_buffer.h"
#ifdef TOPOGRID_BENCH_GRAPH
#include "topogrid/graph.h"
#endif

using namespace topogrid;
using namespace topogrid_bench;
using topogrid_test::drawn_grid;

namespace {

enum step_index { s_step1, s_step3, s_step4, s_step5, s_graph, s_total, step_count };
const char* const step_names[step_count] = {"step1", "step3", "step4", "step5", "step6-10", "total"};

struct options {
  std::string grid;
  bool all_occupied = false;
  int repeats = 0;  // 0: from the budget
  double budget_ms = 1500;
  bool header = false;
  std::string dump_path;
  uint32_t robot_radius_half_px = 10;
};

bool parse(int argc, char** argv, options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--all-occupied") {
      o.all_occupied = true;
    } else if (a == "--header") {
      o.header = true;
    } else if (a == "--repeats" && has_value) {
      o.repeats = atoi(argv[++i]);
    } else if (a == "--budget-ms" && has_value) {
      o.budget_ms = atof(argv[++i]);
    } else if (a == "--dump-grid" && has_value) {
      o.dump_path = argv[++i];
    } else if (a == "--robot-radius-half-px" && has_value) {
      o.robot_radius_half_px = static_cast<uint32_t>(atoi(argv[++i]));
    } else if (o.grid.empty() && a[0] != '-') {
      o.grid = a;
    } else {
      return false;
    }
  }
  return !o.grid.empty();
}

#ifdef TOPOGRID_BENCH_GRAPH
// Pools sized like the command line's (port/host pipeline.cpp), carved from one buffer, with
// the optional edge list the command line also gives, so that steps 6-10 cost what they cost there.
struct owned_pools {
  topogrid_host::big_buffer<uint64_t> buffer;
  std::vector<graph_pixel> edge_list;
  graph_pools view;
  void size_for(uint32_t edge_pixels) {
    const graph_pool_sizes sizes = graph_pool_sizes_for_skeleton(edge_pixels);
    buffer = topogrid_host::big_buffer<uint64_t>();
    buffer = topogrid_host::big_buffer<uint64_t>((graph_pool_bytes(sizes) + 7u) / 8u);
    carve_graph_pools(buffer.data(), buffer.size() * 8u, sizes, view);
    edge_list.assign(edge_pixels + 1u, graph_pixel{});
    view.edge_list = edge_list.data();
    view.max_edge_list = edge_pixels;
  }
};
#endif

struct pipeline {
  const drawn_grid& grid;
  skeleton_params params;
  // The workspace in the command line's storage (huge pages where the OS gives them): in 4 KiB
  // pages a 4000 x 4000 grid's steps pay TLB misses the command line does not.
  struct host_workspace {
    topogrid_host::big_buffer<cell<int16_t>> storage;
    workspace<int16_t> ws;
    host_workspace(int32_t w, int32_t h) : storage(static_cast<size_t>(w) * static_cast<size_t>(h)) {
      workspace_init(ws, storage.data(), storage.size(), w, h);
    }
  } w;
  std::vector<int8_t> median_out, smooth_out;
  uint32_t vertices = 0, graph_edges = 0;
  bool graph_truncated = false;
#ifdef TOPOGRID_BENCH_GRAPH
  owned_pools pools;
  graph_result result;
#endif

  pipeline(const drawn_grid& g, const skeleton_params& p)
      : grid(g), params(p), w(g.width, g.height), median_out(g.cells.size()), smooth_out(g.cells.size()) {
    size_pools();
  }

  // One run of every step; false when a step fails (which is a bug in the benchmark's setup).
  bool run(span_time (&t)[step_count]) {
    const grid_view<int8_t> view = grid.view();
    grid_view<int8_t> median_view = view;
    median_view.cells = median_out.data();
    const instant i0 = instant::now();
    if (median_filter(view, median_out.data(), 3) != status::ok) return false;
    if (binomial_smooth(median_view, smooth_out.data(), 3, params.binarize) != status::ok) return false;
    const instant i1 = instant::now();
    if (wavefront(view, params, w.ws) != status::ok) return false;
    const instant i2 = instant::now();
    if (vector_distance_map(w.ws) != status::ok) return false;
    const instant i3 = instant::now();
    if (edge_test(w.ws, params) != status::ok) return false;
    const instant i4 = instant::now();
#ifdef TOPOGRID_BENCH_GRAPH
    graph_params gp;
    gp.merge_degree2 = true;  // the command line's default with the robot leaf rule
    const status gs = build_graph(w.ws, gp, pools.view, result);
    if (!succeeded(gs)) return false;
    vertices = result.vertex_count;
    graph_edges = result.edge_count;
    graph_truncated = result.truncated;
#endif
    const instant i5 = instant::now();
    t[s_step1] = between(i0, i1);
    t[s_step3] = between(i1, i2);
    t[s_step4] = between(i2, i3);
    t[s_step5] = between(i3, i4);
    t[s_graph] = between(i4, i5);
    t[s_total] = between(i1, i5);
    return true;
  }

  void size_pools() {
#ifdef TOPOGRID_BENCH_GRAPH
    pools.size_for(w.ws.edges());
#endif
  }
};

}  // namespace

int main(int argc, char** argv) {
  options o;
  if (!parse(argc, argv, o)) {
    fprintf(stderr,
            "usage: bench_steps GRID [--all-occupied] [--repeats N | --budget-ms MS] [--header]\n"
            "                   [--dump-grid FILE] [--robot-radius-half-px N]\n"
            "  GRID: synthetic:SIZE | map:NAME | crop:NAME:SIZE | scaled:NAME:SIZE | file:PATH\n");
    return 2;
  }
  drawn_grid g(1, 1);
  if (!make_grid(o.grid, g)) return 1;
  if (!o.dump_path.empty() && !write_raw_grid(g, o.dump_path)) {
    fprintf(stderr, "bench_steps: cannot write %s\n", o.dump_path.c_str());
    return 1;
  }
  int32_t ox = g.width / 2, oy = g.height / 2;
  if (!topogrid_test::central_free_pixel(g, ox, oy)) {
    fprintf(stderr, "bench_steps: %s has no free pixel\n", o.grid.c_str());
    return 1;
  }
  const int32_t side = g.width > g.height ? g.width : g.height;
  skeleton_params p = topogrid_test::params_at(ox, oy, side, o.robot_radius_half_px);
  p.all_occupied = o.all_occupied;

  pipeline pl(g, p);
  span_time warm[step_count];
  if (!pl.run(warm)) {
    fprintf(stderr, "bench_steps: a step failed on %s\n", o.grid.c_str());
    return 1;
  }
  pl.size_pools();
  if (!pl.run(warm)) return 1;
  int repeats = o.repeats;
  if (repeats <= 0) {
    const double per_run_ms = (warm[s_total].ns + warm[s_step1].ns) / 1e6;
    repeats = static_cast<int>(o.budget_ms / (per_run_ms > 0.001 ? per_run_ms : 0.001));
    repeats = repeats < 5 ? 5 : (repeats > 101 ? 101 : repeats);
  }
  std::vector<double> ns[step_count], ticks[step_count], cpu[step_count];
  for (int r = 0; r < repeats; ++r) {
    span_time t[step_count];
    if (!pl.run(t)) return 1;
    for (int k = 0; k < step_count; ++k) {
      ns[k].push_back(t[k].ns);
      ticks[k].push_back(t[k].ticks);
      cpu[k].push_back(t[k].cpu_ns);
    }
  }

  if (o.header)
    printf(
        "grid,width,height,pixels,mode,step,repeats,median_ns,min_ns,median_cpu_ns,median_ticks,min_ticks,"
        "ns_per_px,ticks_per_px,reached,seeds,edges,vertices,graph_edges,truncated\n");
  const double px = static_cast<double>(g.width) * g.height;
  for (int k = 0; k < step_count; ++k) {
    const double mns = median(ns[k]), mtk = median(ticks[k]);
    const double min_ns = *std::min_element(ns[k].begin(), ns[k].end());
    const double min_tk = *std::min_element(ticks[k].begin(), ticks[k].end());
    printf("%s,%d,%d,%.0f,%s,%s,%d,%.0f,%.0f,%.0f,%.0f,%.0f,%.4f,%.4f,%u,%u,%u,%u,%u,%d\n", o.grid.c_str(),
           g.width, g.height, px, o.all_occupied ? "all_occupied" : "wavefront", step_names[k], repeats, mns,
           min_ns, median(cpu[k]), mtk, min_tk, mns / px, mtk / px, pl.w.ws.reached(), pl.w.ws.seeds(),
           pl.w.ws.edges(), pl.vertices, pl.graph_edges, pl.graph_truncated ? 1 : 0);
  }
  return 0;
}
