// The C API (topogrid.h) over the C++ core and graph module. Freestanding like them: no heap,
// no float, only <stdint.h>/<stddef.h>.
//
// The C structs are plain copies of the C++ state, not the C++ objects themselves: each call
// binds a topogrid::workspace<T> to the C struct's storage (with the size it was bound for),
// copies the C state in, runs the stage and copies the state back. That costs some 60 bytes of
// copying per call and keeps C from depending on C++ layouts, except for the graph records,
// which C reads straight from the pools: their layouts are checked below, field by field.
#include "topogrid.h"
#include "topogrid/detail/workspace_access.h"

#include <stddef.h>
#include <stdint.h>

#include "topogrid/graph.h"
#include "topogrid/steps.h"
#include "topogrid/workspace.h"

namespace {

using topogrid::status;

// ---- the C records are the C++ ones, field for field ----
#define TOPOGRID_SAME_FIELD(c_type, cpp_type, c_field, cpp_field)             \
  static_assert(offsetof(c_type, c_field) == offsetof(cpp_type, cpp_field) && \
                    sizeof(c_type::c_field) == sizeof(cpp_type::cpp_field),   \
                #c_type "." #c_field " is not " #cpp_type "." #cpp_field)
static_assert(sizeof(topogrid_vertex) == sizeof(topogrid::graph_vertex), "vertex layout");
TOPOGRID_SAME_FIELD(topogrid_vertex, topogrid::graph_vertex, x_q4, x_q4);
TOPOGRID_SAME_FIELD(topogrid_vertex, topogrid::graph_vertex, y_q4, y_q4);
TOPOGRID_SAME_FIELD(topogrid_vertex, topogrid::graph_vertex, clearance2, clearance2);
TOPOGRID_SAME_FIELD(topogrid_vertex, topogrid::graph_vertex, pixel_count, pixel_count);
TOPOGRID_SAME_FIELD(topogrid_vertex, topogrid::graph_vertex, degree, degree);
static_assert(sizeof(topogrid_edge) == sizeof(topogrid::graph_edge), "edge layout");
TOPOGRID_SAME_FIELD(topogrid_edge, topogrid::graph_edge, a, a);
TOPOGRID_SAME_FIELD(topogrid_edge, topogrid::graph_edge, b, b);
TOPOGRID_SAME_FIELD(topogrid_edge, topogrid::graph_edge, length_q4, length_q4);
TOPOGRID_SAME_FIELD(topogrid_edge, topogrid::graph_edge, min_clearance2, min_clearance2);
TOPOGRID_SAME_FIELD(topogrid_edge, topogrid::graph_edge, first_pixel, first_pixel);
TOPOGRID_SAME_FIELD(topogrid_edge, topogrid::graph_edge, pixel_count, pixel_count);
static_assert(sizeof(topogrid_pixel) == sizeof(topogrid::graph_pixel), "pixel layout");
TOPOGRID_SAME_FIELD(topogrid_pixel, topogrid::graph_pixel, x, x);
TOPOGRID_SAME_FIELD(topogrid_pixel, topogrid::graph_pixel, y, y);
static_assert(sizeof(topogrid_pool_sizes) == sizeof(topogrid::graph_pool_sizes), "pool sizes layout");
TOPOGRID_SAME_FIELD(topogrid_pool_sizes, topogrid::graph_pool_sizes, vertices, vertices);
TOPOGRID_SAME_FIELD(topogrid_pool_sizes, topogrid::graph_pool_sizes, edges, edges);
TOPOGRID_SAME_FIELD(topogrid_pool_sizes, topogrid::graph_pool_sizes, pixels, pixels);
TOPOGRID_SAME_FIELD(topogrid_pool_sizes, topogrid::graph_pool_sizes, vertex_pixels, vertex_pixels);
TOPOGRID_SAME_FIELD(topogrid_pool_sizes, topogrid::graph_pool_sizes, queue, queue);
#undef TOPOGRID_SAME_FIELD
// The per-call copies below: every field the C++ state has, the C struct holds as wide.
static_assert(sizeof(topogrid_workspace::reached) == sizeof(topogrid::workspace_state::reached) &&
                  sizeof(topogrid_workspace::seeds) == sizeof(topogrid::workspace_state::seeds) &&
                  sizeof(topogrid_workspace::edge_pixels) == sizeof(topogrid::workspace_state::edges) &&
                  sizeof(topogrid_workspace::stage_) == sizeof(topogrid::workspace_state::stage),
              "workspace copy");
// The storage C code may declare with the sizing macros is what the library asks for.
static_assert(TOPOGRID_GRAPH_POOL_BYTES(1, 0, 0, 0, 0) == topogrid::graph_pool_bytes(1, 0, 0, 0, 0),
              "pool bytes");
static_assert(TOPOGRID_GRAPH_POOL_BYTES(0, 1, 0, 0, 0) == topogrid::graph_pool_bytes(0, 1, 0, 0, 0),
              "pool bytes");
static_assert(TOPOGRID_GRAPH_POOL_BYTES(0, 0, 1, 0, 0) == topogrid::graph_pool_bytes(0, 0, 1, 0, 0),
              "pool bytes");
static_assert(TOPOGRID_GRAPH_POOL_BYTES(0, 0, 0, 1, 0) == topogrid::graph_pool_bytes(0, 0, 0, 1, 0),
              "pool bytes");
static_assert(TOPOGRID_GRAPH_POOL_BYTES(0, 0, 0, 0, 1) == topogrid::graph_pool_bytes(0, 0, 0, 0, 1),
              "pool bytes");
static_assert(TOPOGRID_WORKSPACE_BYTES_INT16(3, 5) == topogrid::workspace_bytes<int16_t>(3, 5),
              "workspace bytes");
static_assert(TOPOGRID_WORKSPACE_BYTES_INT8(3, 5) == topogrid::workspace_bytes<int8_t>(3, 5),
              "workspace bytes");
// Step 6's modes and step 10's leaf rules have the same numbers on both sides (keep_of and
// leaves_of still map them one by one, and refuse other values).
static_assert(TOPOGRID_KEEP_ALL == static_cast<int>(topogrid::keep_mode::all) &&
                  TOPOGRID_KEEP_NEAREST == static_cast<int>(topogrid::keep_mode::nearest) &&
                  TOPOGRID_KEEP_LARGEST == static_cast<int>(topogrid::keep_mode::largest),
              "keep modes");
static_assert(TOPOGRID_LEAVES_ROBOT == static_cast<int>(topogrid::leaf_rule::robot) &&
                  TOPOGRID_LEAVES_PAPER == static_cast<int>(topogrid::leaf_rule::paper),
              "leaf rules");
static_assert(TOPOGRID_GRAPH_MAX_TOUCHED == topogrid::graph_max_touched &&
                  TOPOGRID_GRAPH_MAX_CLUSTER_L1 == topogrid::graph_max_cluster_l1,
              "graph threshold bounds");
// graph_params_of copies each graph_params field from a topogrid_params field as wide.
static_assert(sizeof(topogrid_params::loop_min_chain) == sizeof(topogrid::graph_params::loop_min_chain) &&
                  sizeof(topogrid_params::max_touched) == sizeof(topogrid::graph_params::max_touched) &&
                  sizeof(topogrid_params::cluster_l1) == sizeof(topogrid::graph_params::cluster_l1) &&
                  sizeof(topogrid_params::cluster_l1_off_axis) ==
                      sizeof(topogrid::graph_params::cluster_l1_off_axis),
              "graph params copy");
// fill_graph copies every graph_result count: 22 uint32_t, `truncated` and `scans_ran` (one byte
// each, in the last word). A field added to graph_result changes its size or the offsets below and
// stops the build here until topogrid_graph has it too.
static_assert(sizeof(topogrid::graph_result) == 22 * sizeof(uint32_t) + sizeof(uint32_t) &&
                  offsetof(topogrid::graph_result, truncated) == 22 * sizeof(uint32_t) &&
                  offsetof(topogrid::graph_result, scans_ran) == 22 * sizeof(uint32_t) + 1u,
              "graph_result gained a field: add it to topogrid_graph and fill_graph");
static_assert(sizeof(topogrid::graph_result::scans_ran) == sizeof(topogrid_graph::scans_ran),
              "the scans' level is one byte in both");
static_assert(sizeof(topogrid_graph::pruned_leaves) == sizeof(topogrid::graph_result::pruned_leaves) &&
                  sizeof(topogrid_graph::vertices_used) == sizeof(topogrid::graph_result::vertices_used),
              "graph counts copy");

bool aligned8(const void* p) {
  return (reinterpret_cast<uintptr_t>(p) & 7u) == 0;
}

topogrid_status to_c(status s) {
  return static_cast<topogrid_status>(s);
}

topogrid::skeleton_params skeleton_params_of(const topogrid_params& p) {
  topogrid::skeleton_params s;
  s.origin_x = p.origin_x;
  s.origin_y = p.origin_y;
  s.range_px = p.range_px;
  s.robot_radius_half_px = p.robot_radius_half_px;
  s.egvg_distance_half_px = p.egvg_distance_half_px;
  s.all_occupied = p.all_occupied != 0;
  s.binarize.threshold = p.threshold;
  s.binarize.has_unknown = p.has_unknown != 0;
  s.binarize.unknown_value = p.unknown_value;
  s.binarize.unknown = p.unknown_policy == TOPOGRID_UNKNOWN_OCCUPIED ? topogrid::unknown_policy::occupied
                                                                     : topogrid::unknown_policy::free;
  s.simd = static_cast<topogrid::simd_level>(p.simd);
  return s;
}

// ---- C workspace <-> C++ workspace ----
// The C++ view of the C struct: bound to the storage with the size the C struct was bound
// for, then given the C struct's (possibly changed) size and state, which the stage checks.
template <typename T>
topogrid::workspace<T> cpp_workspace(const topogrid_workspace& c) {
  topogrid::workspace<T> ws;
  topogrid::workspace_init(ws, static_cast<topogrid::cell<T>*>(c.storage_), c.capacity_cells_, c.bound_width_,
                           c.bound_height_);
  topogrid::detail::workspace_access<T>::set_size(ws, c.width, c.height);
  topogrid::workspace_state& s = topogrid::detail::state_of(ws);
  s.box = {c.box_x0, c.box_y0, c.box_x1, c.box_y1};
  s.origin_x = c.origin_x_;
  s.origin_y = c.origin_y_;
  s.reached = c.reached;
  s.seeds = c.seeds;
  s.edges = c.edge_pixels;
  s.robot_radius_half_px = c.robot_radius_half_px_;
  s.stage = c.stage_;
  s.simd = static_cast<topogrid::simd_level>(c.simd_);
  for (int step = 0; step < 3; ++step) s.ran[step] = static_cast<topogrid::simd_level>(c.simd_ran[step]);
  return ws;
}

template <typename T>
void store_workspace(const topogrid::workspace<T>& ws, topogrid_workspace& c) {
  c.width = ws.width();
  c.height = ws.height();
  c.reached = ws.reached();
  c.seeds = ws.seeds();
  c.edge_pixels = ws.edges();
  c.box_x0 = ws.box().x0;
  c.box_y0 = ws.box().y0;
  c.box_x1 = ws.box().x1;
  c.box_y1 = ws.box().y1;
  c.origin_x_ = ws.origin_x();
  c.origin_y_ = ws.origin_y();
  c.robot_radius_half_px_ = ws.robot_radius_half_px();
  c.stage_ = ws.stage();
  c.simd_ = static_cast<uint8_t>(ws.state().simd);
  for (int step = 0; step < 3; ++step) c.simd_ran[step] = static_cast<uint8_t>(ws.state().ran[step]);
}

bool valid_mode(uint8_t mode) {
  return mode == TOPOGRID_INT16 || mode == TOPOGRID_INT8;
}

// Runs `stage(ws)` on the C++ workspace of the right integer mode and copies the state back.
template <typename Stage>
topogrid_status with_workspace(topogrid_workspace* c, Stage stage) {
  if (c == nullptr || !valid_mode(c->mode_) || c->storage_ == nullptr) return TOPOGRID_BAD_ARGUMENT;
  status s;
  if (c->mode_ == TOPOGRID_INT16) {
    topogrid::workspace<int16_t> ws = cpp_workspace<int16_t>(*c);
    s = stage(ws);
    store_workspace(ws, *c);
  } else {
    topogrid::workspace<int8_t> ws = cpp_workspace<int8_t>(*c);
    s = stage(ws);
    store_workspace(ws, *c);
  }
  return to_c(s);
}

template <typename V>
topogrid::grid_view<V> view_of(const topogrid_grid& g) {
  topogrid::grid_view<V> v;
  v.cells = static_cast<const V*>(g.cells);
  v.width = g.width;
  v.height = g.height;
  v.stride = g.stride;
  return v;
}

bool valid_grid(const topogrid_grid* g) {
  return g != nullptr && g->cells != nullptr &&
         (g->cell_type == TOPOGRID_CELLS_INT8 || g->cell_type == TOPOGRID_CELLS_INT16);
}

topogrid_pool_sizes c_sizes(const topogrid::graph_pool_sizes& s) {
  return topogrid_pool_sizes{s.vertices, s.edges, s.pixels, s.vertex_pixels, s.queue};
}

topogrid::graph_pool_sizes cpp_sizes(const topogrid_pool_sizes& s) {
  return topogrid::graph_pool_sizes{s.vertices, s.edges, s.pixels, s.vertex_pixels, s.queue};
}

// The graph parameters a C caller means by `p`; bad_argument for a keep mode or leaf rule
// that names none. D is not among them: build_graph reads the one step 5 ran with from the
// workspace. The thresholds are range-checked by build_graph itself.
status graph_params_of(const topogrid_params& p, topogrid::graph_params& gp) {
  gp = topogrid::graph_params();
  if (p.keep == TOPOGRID_KEEP_ALL)
    gp.keep = topogrid::keep_mode::all;
  else if (p.keep == TOPOGRID_KEEP_NEAREST)
    gp.keep = topogrid::keep_mode::nearest;
  else if (p.keep == TOPOGRID_KEEP_LARGEST)
    gp.keep = topogrid::keep_mode::largest;
  else
    return status::bad_argument;
  if (p.leaves == TOPOGRID_LEAVES_ROBOT)
    gp.leaves = topogrid::leaf_rule::robot;
  else if (p.leaves == TOPOGRID_LEAVES_PAPER)
    gp.leaves = topogrid::leaf_rule::paper;
  else
    return status::bad_argument;
  gp.merge_degree2 = p.merge_degree2 != 0;
  gp.loop_min_chain = p.loop_min_chain;
  gp.max_touched = p.max_touched;
  gp.cluster_l1 = p.cluster_l1;
  gp.cluster_l1_off_axis = p.cluster_l1_off_axis;
  return status::ok;
}

void fill_graph(const topogrid::graph_pools& p, const topogrid::graph_result& r, topogrid_graph& g) {
  g.vertices = reinterpret_cast<const topogrid_vertex*>(p.vertices);
  g.vertex_count = r.vertex_count;
  g.edges = reinterpret_cast<const topogrid_edge*>(p.edges);
  g.edge_count = r.edge_count;
  g.pixels = reinterpret_cast<const topogrid_pixel*>(p.pixels);
  g.pixel_count = r.pixel_count;
  g.components = r.components;
  g.cycles = r.cycles;
  g.skeleton_components = r.skeleton_components;
  g.kept_pixels = r.kept_pixels;
  g.vertex_pixels = r.vertex_pixels;
  g.segments = r.segments;
  g.pruned_dangling = r.pruned_dangling;
  g.pruned_self_loops = r.pruned_self_loops;
  g.loops_kept = r.loops_kept;
  g.pruned_multi = r.pruned_multi;
  g.pruned_leaves = r.pruned_leaves;
  g.dropped_fragments = r.dropped_fragments;
  g.merged_vertices = r.merged_vertices;
  g.joined_passages = r.joined_passages;
  g.vertices_used = r.vertices_used;
  g.edges_used = r.edges_used;
  g.pixels_used = r.pixels_used;
  g.vertex_pixels_used = r.vertex_pixels_used;
  g.queue_used = r.queue_used;
  g.truncated = r.truncated ? 1u : 0u;
  g.scans_ran = static_cast<uint8_t>(r.scans_ran);
}

template <typename T>
uint8_t flags_of(const topogrid_workspace& c, int32_t x, int32_t y) {
  const topogrid::workspace<T> w = cpp_workspace<T>(c);
  return w.check() == status::ok ? static_cast<uint8_t>(w.flags_at(x, y)) : 0;
}

}  // namespace

extern "C" {

const char* topogrid_status_name(topogrid_status s) {
  if (s < -128 || s > 127) return "unknown_status";
  return topogrid::status_name(static_cast<status>(s));
}

int topogrid_simd_available(uint8_t level) {
  return topogrid::simd_available(static_cast<topogrid::simd_level>(level)) ? 1 : 0;
}

const char* topogrid_simd_level_name(uint8_t level) {
  return topogrid::simd_level_name(static_cast<topogrid::simd_level>(level));
}

size_t topogrid_workspace_bytes(topogrid_mode mode, int32_t width, int32_t height) {
  if (width <= 0 || height <= 0) return 0;
  const size_t w = static_cast<size_t>(width), h = static_cast<size_t>(height);
  return mode == TOPOGRID_INT8 ? topogrid::workspace_bytes<int8_t>(w, h)
                               : topogrid::workspace_bytes<int16_t>(w, h);
}

size_t topogrid_graph_pool_bytes(uint32_t vertices, uint32_t edges, uint32_t pixels, uint32_t vertex_pixels,
                                 uint32_t queue) {
  return topogrid::graph_pool_bytes(vertices, edges, pixels, vertex_pixels, queue);
}

void topogrid_default_params(topogrid_params* p) {
  if (p == nullptr) return;
  *p = topogrid_params{};
  const topogrid::binarize_params b = topogrid::occupancy_grid_binarization();
  p->threshold = b.threshold;
  p->has_unknown = 1;
  p->unknown_value = b.unknown_value;
  p->unknown_policy = TOPOGRID_UNKNOWN_FREE;
  // Steps 6-10: the C++ library's defaults, taken from graph_params itself so they cannot drift.
  const topogrid::graph_params g;
  p->keep = static_cast<uint8_t>(g.keep);
  p->merge_degree2 = g.merge_degree2 ? 1u : 0u;
  p->leaves = static_cast<uint8_t>(g.leaves);
  p->loop_min_chain = g.loop_min_chain;
  p->max_touched = g.max_touched;
  p->cluster_l1 = g.cluster_l1;
  p->cluster_l1_off_axis = g.cluster_l1_off_axis;
}

void topogrid_log_odds_params(topogrid_params* p) {
  if (p == nullptr) return;
  topogrid_default_params(p);
  const topogrid::binarize_params b = topogrid::log_odds_binarization();
  p->threshold = b.threshold;
  p->has_unknown = 0;
}

topogrid_status topogrid_workspace_init(topogrid_workspace* ws, topogrid_mode mode, void* storage,
                                        size_t bytes, int32_t width, int32_t height) {
  if (ws == nullptr || storage == nullptr || !aligned8(storage) || !valid_mode(static_cast<uint8_t>(mode)))
    return TOPOGRID_BAD_ARGUMENT;
  *ws = topogrid_workspace{};
  ws->mode_ = static_cast<uint8_t>(mode);
  ws->storage_ = storage;
  status s;
  if (mode == TOPOGRID_INT16) {
    topogrid::workspace<int16_t> w;
    s = topogrid::workspace_init(w, static_cast<topogrid::cell<int16_t>*>(storage),
                                 bytes / sizeof(topogrid::cell<int16_t>), width, height);
    ws->capacity_cells_ = w.capacity();
    store_workspace(w, *ws);
  } else {
    topogrid::workspace<int8_t> w;
    s = topogrid::workspace_init(w, static_cast<topogrid::cell<int8_t>*>(storage),
                                 bytes / sizeof(topogrid::cell<int8_t>), width, height);
    ws->capacity_cells_ = w.capacity();
    store_workspace(w, *ws);
  }
  ws->bound_width_ = ws->width;
  ws->bound_height_ = ws->height;
  if (s != status::ok) ws->storage_ = nullptr;  // later stages then refuse to run
  return to_c(s);
}

uint8_t topogrid_pixel_flags(const topogrid_workspace* ws, int32_t x, int32_t y) {
  if (ws == nullptr || ws->storage_ == nullptr) return 0;
  return ws->mode_ == TOPOGRID_INT16 ? flags_of<int16_t>(*ws, x, y) : flags_of<int8_t>(*ws, x, y);
}

topogrid_status topogrid_median_filter(const topogrid_grid* src, void* dst, int32_t k) {
  if (!valid_grid(src) || dst == nullptr) return TOPOGRID_BAD_ARGUMENT;
  if (src->cell_type == TOPOGRID_CELLS_INT16)
    return to_c(topogrid::median_filter(view_of<int16_t>(*src), static_cast<int16_t*>(dst), k));
  return to_c(topogrid::median_filter(view_of<int8_t>(*src), static_cast<int8_t*>(dst), k));
}

topogrid_status topogrid_binomial_smooth(const topogrid_grid* src, void* dst, int32_t k,
                                         const topogrid_params* p) {
  if (!valid_grid(src) || dst == nullptr || p == nullptr) return TOPOGRID_BAD_ARGUMENT;
  const topogrid::binarize_params b = skeleton_params_of(*p).binarize;
  if (src->cell_type == TOPOGRID_CELLS_INT16)
    return to_c(topogrid::binomial_smooth(view_of<int16_t>(*src), static_cast<int16_t*>(dst), k, b));
  return to_c(topogrid::binomial_smooth(view_of<int8_t>(*src), static_cast<int8_t*>(dst), k, b));
}

topogrid_status topogrid_smooth(const topogrid_grid* src, void* dst, int32_t k, const topogrid_params* p) {
  return topogrid_binomial_smooth(src, dst, k, p);
}

topogrid_status topogrid_wavefront(const topogrid_grid* grid, const topogrid_params* p,
                                   topogrid_workspace* ws) {
  if (!valid_grid(grid) || p == nullptr) return TOPOGRID_BAD_ARGUMENT;
  const topogrid::skeleton_params sp = skeleton_params_of(*p);
  const topogrid_grid& g = *grid;
  return with_workspace(ws, [&](auto& w) {
    return g.cell_type == TOPOGRID_CELLS_INT16 ? topogrid::wavefront(view_of<int16_t>(g), sp, w)
                                               : topogrid::wavefront(view_of<int8_t>(g), sp, w);
  });
}

topogrid_status topogrid_vector_distance_map(topogrid_workspace* ws) {
  return with_workspace(ws, [](auto& w) { return topogrid::vector_distance_map(w); });
}

topogrid_status topogrid_edge_test(topogrid_workspace* ws, const topogrid_params* p) {
  if (p == nullptr) return TOPOGRID_BAD_ARGUMENT;
  const topogrid::skeleton_params sp = skeleton_params_of(*p);
  return with_workspace(ws, [&](auto& w) { return topogrid::edge_test(w, sp); });
}

topogrid_pool_sizes topogrid_pool_sizes_for_grid(int32_t width, int32_t height) {
  return c_sizes(topogrid::graph_pool_sizes_for_grid(width, height));
}

topogrid_pool_sizes topogrid_pool_sizes_for_bytes(int32_t width, int32_t height, size_t bytes) {
  return c_sizes(topogrid::graph_pool_sizes_for_bytes(width, height, bytes));
}

topogrid_status topogrid_build_graph(topogrid_workspace* ws, const topogrid_params* p, void* pool_storage,
                                     size_t bytes, const topogrid_pool_sizes* sizes, topogrid_graph* graph) {
  if (p == nullptr || graph == nullptr || ws == nullptr) return TOPOGRID_BAD_ARGUMENT;
  *graph = topogrid_graph{};
  topogrid::graph_pool_sizes s;
  if (sizes != nullptr) {
    s = cpp_sizes(*sizes);
  } else {
    s = topogrid::graph_pool_sizes_for_bytes(ws->width, ws->height, bytes);
    // A capacity scaled down to 0 means the buffer holds not even one of each element.
    if (s.vertices == 0 || s.edges == 0 || s.pixels == 0 || s.vertex_pixels == 0 || s.queue == 0)
      return pool_storage == nullptr ? TOPOGRID_BAD_ARGUMENT : TOPOGRID_BUFFER_TOO_SMALL;
  }
  topogrid::graph_params gp;
  const status params_ok = graph_params_of(*p, gp);
  if (params_ok != status::ok) return to_c(params_ok);
  topogrid::graph_pools pools;
  const status carved = topogrid::carve_graph_pools(pool_storage, bytes, s, pools);
  if (carved != status::ok) return to_c(carved);
  // The bytes past the pools, when they hold one entry per edge pixel: the optional edge list.
  // (graph_pool_bytes is a multiple of 4, so the list is aligned; it is <= bytes here.)
  const size_t used = topogrid::graph_pool_bytes(s);
  if ((bytes - used) / sizeof(topogrid::graph_pixel) >= ws->edge_pixels && ws->edge_pixels > 0) {
    pools.edge_list =
        reinterpret_cast<topogrid::graph_pixel*>(static_cast<unsigned char*>(pool_storage) + used);
    pools.max_edge_list = ws->edge_pixels;
  }
  topogrid::graph_result r;
  const topogrid_status st =
      with_workspace(ws, [&](auto& w) { return topogrid::build_graph(w, gp, pools, r); });
  if (st >= 0) fill_graph(pools, r, *graph);
  return st;
}

topogrid_status topogrid_run(const topogrid_grid* grid, const topogrid_params* p, topogrid_mode mode,
                             void* ws_storage, size_t ws_bytes, void* pool_storage, size_t pool_bytes_given,
                             topogrid_workspace* ws, topogrid_graph* graph) {
  if (!valid_grid(grid) || p == nullptr || ws == nullptr) return TOPOGRID_BAD_ARGUMENT;
  if (pool_storage != nullptr && graph == nullptr) return TOPOGRID_BAD_ARGUMENT;
  topogrid_status s = topogrid_workspace_init(ws, mode, ws_storage, ws_bytes, grid->width, grid->height);
  if (s == TOPOGRID_OK) s = topogrid_wavefront(grid, p, ws);
  if (s == TOPOGRID_OK) s = topogrid_vector_distance_map(ws);
  if (s == TOPOGRID_OK) s = topogrid_edge_test(ws, p);
  if (s == TOPOGRID_OK && pool_storage != nullptr)
    s = topogrid_build_graph(ws, p, pool_storage, pool_bytes_given, nullptr, graph);
  return s;
}

}  // extern "C"
