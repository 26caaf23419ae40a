// The target firmware: runs steps 3-5 on every map compiled into the image and prints, per
// map, the counts and an FNV-1a hash of the per-pixel result. Built twice from this source:
// for the board (port/<board>/) and for the host (port/stdio/); the "case" and "result"
// lines must then be equal byte for byte. "measure" lines are target-only numbers.
//
// TOPOGRID_FW_INT8 selects the int8 workspace mode (default int16); TOPOGRID_FW_MAX_W/H size
// the static workspace. TOPOGRID_FW_GRAPH (set when the graph module exists) adds steps 6-10
// with pools sized by TOPOGRID_FW_POOLS (vertices, edges, pixels, vertex pixels, queue), and
// TOPOGRID_FW_PAPER_LEAVES the paper's dead ends, TOPOGRID_FW_NO_LOOPS no loop kept (for a
// library built without those features, docs/footprint.md).
#include <stdint.h>

#include "firmware_case.h"
#include "topogrid/port.h"
#include "topogrid/steps.h"
#include "topogrid/workspace.h"
#if defined(TOPOGRID_FW_GRAPH)
#include "topogrid/graph.h"
#endif

#if defined(TOPOGRID_FW_INT8)
using coord = int8_t;
static const char* const mode_name = "int8";
#else
using coord = int16_t;
static const char* const mode_name = "int16";
#endif

namespace {

topogrid::static_workspace<coord, TOPOGRID_FW_MAX_W, TOPOGRID_FW_MAX_H> g_workspace;
#if defined(TOPOGRID_FW_GRAPH)
topogrid::static_graph_pools<TOPOGRID_FW_POOLS> g_pools;
#endif

// ---- console output without printf ----
void put(const char* s) {
  topogrid_port_write(s);
}

void put_u32(uint32_t v) {
  char text[11];
  int i = 10;
  text[i] = '\0';
  do {
    text[--i] = static_cast<char>('0' + v % 10u);
    v /= 10u;
  } while (v != 0);
  topogrid_port_write(&text[i]);
}

void put_i32(int32_t v) {
  if (v < 0) {
    put("-");
    put_u32(0u - static_cast<uint32_t>(v));
  } else {
    put_u32(static_cast<uint32_t>(v));
  }
}

void put_hex32(uint32_t v) {
  char text[11] = {'0', 'x'};
  for (int i = 0; i < 8; ++i) text[2 + i] = "0123456789abcdef"[(v >> (28 - 4 * i)) & 0xFu];
  text[10] = '\0';
  topogrid_port_write(text);
}

void put_field(const char* key, uint32_t v) {
  put(" ");
  put(key);
  put("=");
  put_u32(v);
}

// ---- FNV-1a over the zone box, in a byte order fixed for every target ----
struct fnv1a {
  uint32_t h = 2166136261u;
  void byte(uint8_t b) {
    h ^= b;
    h *= 16777619u;
  }
  void u16le(uint16_t v) {
    byte(static_cast<uint8_t>(v & 0xFFu));
    byte(static_cast<uint8_t>(v >> 8));
  }
  void u32le(uint32_t v) {
    u16le(static_cast<uint16_t>(v & 0xFFFFu));
    u16le(static_cast<uint16_t>(v >> 16));
  }
};

// Row by row over the box, left to right: dx and dy widened to int16, then the flags as
// uint16, each little-endian. Cells outside the box are stale by contract and not hashed.
uint32_t hash_zone(const topogrid::workspace<coord>& ws) {
  fnv1a f;
  for (int32_t y = ws.box().y0; y <= ws.box().y1; ++y) {
    for (int32_t x = ws.box().x0; x <= ws.box().x1; ++x) {
      const topogrid::cell<coord>& c = ws.at(x, y);
      f.u16le(static_cast<uint16_t>(static_cast<int16_t>(c.dx)));
      f.u16le(static_cast<uint16_t>(static_cast<int16_t>(c.dy)));
      f.u16le(static_cast<uint16_t>(c.flags));
    }
  }
  return f.h;
}

// Runs steps 3, 4 and 5 one at a time, so that each gets its own tick count.
struct step_ticks {
  uint32_t wavefront, vedm, edge, cycles;
};

topogrid::status run_steps(const topogrid::grid_view<int8_t>& grid, const topogrid::skeleton_params& p,
                           topogrid::workspace<coord>& ws, step_ticks& t) {
  const uint32_t c0 = topogrid_port_cycles();
  topogrid_port_bench_begin();
  const uint32_t t0 = topogrid_port_ticks();
  topogrid::status s = topogrid::wavefront(grid, p, ws);
  const uint32_t t1 = topogrid_port_ticks();
  if (s == topogrid::status::ok) s = topogrid::vector_distance_map(ws);
  const uint32_t t2 = topogrid_port_ticks();
  if (s == topogrid::status::ok) s = topogrid::edge_test(ws, p);
  const uint32_t t3 = topogrid_port_ticks();
  topogrid_port_bench_end();
  t.cycles = topogrid_port_cycles() - c0;
  t.wavefront = t1 - t0;
  t.vedm = t2 - t1;
  t.edge = t3 - t2;
  return s;
}

#if defined(TOPOGRID_FW_GRAPH)
// Vertices (all fields), then edges (all fields), then the used part of the pixel pool, each
// field a little-endian uint32 (pixel coordinates uint16).
uint32_t hash_graph(const topogrid::graph_pools& pools, const topogrid::graph_result& r) {
  fnv1a f;
  for (uint32_t i = 0; i < r.vertex_count; ++i) {
    const topogrid::graph_vertex& v = pools.vertices[i];
    f.u32le(static_cast<uint32_t>(v.x_q4));
    f.u32le(static_cast<uint32_t>(v.y_q4));
    f.u32le(v.clearance2);
    f.u32le(v.pixel_count);
    f.u32le(v.degree);
  }
  for (uint32_t i = 0; i < r.edge_count; ++i) {
    const topogrid::graph_edge& e = pools.edges[i];
    f.u32le(e.a);
    f.u32le(e.b);
    f.u32le(e.length_q4);
    f.u32le(e.min_clearance2);
    f.u32le(e.first_pixel);
    f.u32le(e.pixel_count);
  }
  for (uint32_t i = 0; i < r.pixel_count; ++i) {
    f.u16le(pools.pixels[i].x);
    f.u16le(pools.pixels[i].y);
  }
  return f.h;
}

// Steps 6-10 (keep the largest skeleton component, no merging), after the core's steps.
// (The robot's dead-end rule unless TOPOGRID_FW_PAPER_LEAVES; loops unless TOPOGRID_FW_NO_LOOPS.)
bool run_graph(const firmware_case& fc, topogrid::workspace<coord>& ws) {
  const topogrid::graph_pools& pools = g_pools;
  topogrid::graph_params gp;
  gp.keep = topogrid::keep_mode::largest;  // more graph to compare than a speck near the origin
#if defined(TOPOGRID_FW_PAPER_LEAVES)
  gp.leaves = topogrid::leaf_rule::paper;
#endif
#if defined(TOPOGRID_FW_NO_LOOPS)
  gp.loop_min_chain = topogrid::graph_no_loops;
#endif
  topogrid::graph_result r;
  const uint32_t t0 = topogrid_port_ticks();
  const topogrid::status s = topogrid::build_graph(ws, gp, pools, r);
  const uint32_t ticks = topogrid_port_ticks() - t0;
  const bool ok = topogrid::succeeded(s);  // ok, or truncated: a valid graph to compare
  put("graph ");
  put(fc.name);
  put(" status=");
  put(topogrid::status_name(s));
  if (ok) {
    put_field("vertices", r.vertex_count);
    put_field("edges", r.edge_count);
    put_field("pixels", r.pixel_count);
    put_field("components", r.components);
    put_field("cycles", r.cycles);
    put_field("kept_pixels", r.kept_pixels);
    put_field("vertex_pixels_used", r.vertex_pixels_used);
    put_field("queue_used", r.queue_used);
    put(" hash=");
    put_hex32(hash_graph(pools, r));
    put(" zone_hash=");  // the per-pixel result again, now with the graph's flag bits
    put_hex32(hash_zone(ws));
  }
  put("\n");
  put("measure ");
  put(fc.name);
  put_field("graph_ticks", ticks);
  put("\n");
  return ok;
}
#endif

bool run_case(const firmware_case& fc) {
  topogrid::grid_view<int8_t> grid;
  grid.cells = fc.cells;
  grid.width = fc.width;
  grid.height = fc.height;

  topogrid::skeleton_params p;
  p.origin_x = fc.origin_x;
  p.origin_y = fc.origin_y;
  p.range_px = fc.range_px;
  p.robot_radius_half_px = fc.robot_radius_half_px;
  p.binarize = topogrid::occupancy_grid_binarization(topogrid::unknown_policy::free);

  put("case ");
  put(fc.name);
  put(" mode=");
  put(mode_name);
  put(" size=");
  put_u32(static_cast<uint32_t>(fc.width));
  put("x");
  put_u32(static_cast<uint32_t>(fc.height));
  put(" origin=");
  put_i32(fc.origin_x);
  put(",");
  put_i32(fc.origin_y);
  put_field("range_px", static_cast<uint32_t>(fc.range_px));
  put_field("robot_radius_half_px", fc.robot_radius_half_px);
  put("\n");

  topogrid::workspace<coord> ws;
  // Each case is smaller than the static workspace: a view of its storage at the case's size.
  topogrid::status s =
      topogrid::workspace_init(ws, g_workspace.data(), g_workspace.capacity(), fc.width, fc.height);
  step_ticks t = {0, 0, 0, 0};
  if (s == topogrid::status::ok) s = run_steps(grid, p, ws, t);

  put("result ");
  put(fc.name);
  put(" status=");
  put(topogrid::status_name(s));
  if (s == topogrid::status::ok) {
    put_field("reached", ws.reached());
    put_field("seeds", ws.seeds());
    put_field("edges", ws.edges());
    put(" box=");
    put_i32(ws.box().x0);
    put(",");
    put_i32(ws.box().y0);
    put(",");
    put_i32(ws.box().x1);
    put(",");
    put_i32(ws.box().y1);
    put(" hash=");
    put_hex32(hash_zone(ws));
  }
  put("\n");

  // Raw counter values; the footprint script turns ticks into instruction counts.
  put("measure ");
  put(fc.name);
  put_field("tick_hz", topogrid_port_tick_hz());
  put_field("wavefront_ticks", t.wavefront);
  put_field("vedm_ticks", t.vedm);
  put_field("edge_ticks", t.edge);
  put_field("cycles", t.cycles);  // 0: no cycle counter (QEMU does not model DWT CYCCNT)
  put_field("box_pixels", static_cast<uint32_t>(ws.box().width() * ws.box().height()));
  put("\n");
  if (s != topogrid::status::ok) return false;
#if defined(TOPOGRID_FW_GRAPH)
  return run_graph(fc, ws);
#else
  return true;
#endif
}

}  // namespace

int main() {
  topogrid_port_init();
  bool all_ok = true;
  for (uint32_t i = 0; i < firmware_case_count; ++i) all_ok = run_case(firmware_cases[i]) && all_ok;
  put("measure stack_bytes=");
  put_u32(topogrid_port_stack_used());
  put("\n");
  put(all_ok ? "done ok\n" : "done FAILED\n");
  return all_ok ? 0 : 1;
}
