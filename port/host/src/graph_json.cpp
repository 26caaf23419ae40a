// The graph JSON (docs/design.md, "The graph JSON"), version 2, written by hand into one string
// (the vertex and edge attributes named as graph_attributes.h lists them):
// the header members one per line, then one vertex or edge per line. No DOM: at 4000x4000 a
// JSON DOM cost about 300 instructions per pixel, this writer a few per number.
//
// Coordinates: x = column, y = row, integer values at pixel centres. The graph module's
// skeleton pixels come from the paper's biased Jacobian, which compares a pixel with its
// right and lower neighbours: the skeleton really passes between them, half a pixel right
// of / below the listed pixel. The JSON keeps pixel indices and states this as
// "pixel_offset": 0.5 (add it to x and y for the unbiased position). wx/wy are the world
// coordinates (metres) of x/y exactly as given (map_server pixel centres), without the offset.
#include <math.h>

#include <memory>
#include <utility>
#include <string>
#include <vector>

#include "graph_attributes.h"
#include "json_text.h"
#include "number_text.h"
#include "topogrid_host/big_buffer.h"
#include "topogrid_host/outputs.h"
#include "topogrid_host/units.h"

namespace topogrid_host {
namespace {

// The text of one number per index (a column's or a row's world coordinate), in one string.
struct number_table {
  std::string text;
  std::vector<uint32_t> start;  // index i's text is text[start[i], start[i + 1])

  template <typename Format>
  void fill(int32_t count, Format format) {
    start.resize(static_cast<size_t>(count) + 1);
    for (int32_t i = 0; i < count; ++i) {
      start[static_cast<size_t>(i)] = static_cast<uint32_t>(text.size());
      format(text, i);
    }
    start[static_cast<size_t>(count)] = static_cast<uint32_t>(text.size());
  }
};

// "[[x,y],[x,y],...]" written through a pointer into room made once (at most 14 bytes a pixel:
// two 5-digit uint16 values) instead of appended piece by piece: the pixel lists are nearly all
// of a large graph's JSON, and std::string's appends cost about 30 instructions a byte.
void put_pixel_list(std::string& out, const topogrid::graph_pixel* px, uint32_t count) {
  const size_t at = out.size();
  out.resize(at + 2 + 14 * size_t(count));
  char* p = &out[at];
  *p++ = '[';
  for (uint32_t k = 0; k < count; ++k) {
    if (k) *p++ = ',';
    *p++ = '[';
    p = put_digits(p, px[k].x);
    *p++ = ',';
    p = put_digits(p, px[k].y);
    *p++ = ']';
  }
  *p++ = ']';
  out.resize(static_cast<size_t>(p - out.data()));
}

// "[a,b,...]" of the table's texts for one coordinate of each pixel.
void put_listed(std::string& out, const topogrid::graph_pixel* px, uint32_t count, const number_table& table,
                uint16_t topogrid::graph_pixel::*axis) {
  out += '[';
  for (uint32_t k = 0; k < count; ++k) {
    if (k) out += ',';
    const uint32_t i = px[k].*axis;
    out.append(table.text, table.start[i], table.start[i + 1] - table.start[i]);
  }
  out += ']';
}

}  // namespace

std::vector<std::string> defaulted_settings(const pipeline_output& run) {
  std::vector<std::string> names;
  if (run.origin_was_default) names.push_back("origin");
  if (run.range_was_default) names.push_back("range");
  if (run.unknown_was_default) names.push_back("unknown");
  return names;
}

std::string graph_json(const occupancy_map& map, const cli_options& o, const pipeline_output& run) {
  const bool world = map.has_world();
  const double res = world ? *map.resolution : 1.0;
  const int md = metre_decimals(res);
  json_text j;
  std::string& out = j.out;
  out.reserve(4096 + run.vertices.size() * 128 + run.edges.size() * 160 +
              run.pixels.size() * (world ? 40 : 12));
  advise_huge_pages(&out[0], out.capacity());  // 12 MB for a 4000x4000 maze: 4 KiB faults add up
  auto metres = [&](double px) { put_fixed(out, px * res, md); };
  // A pixel's world x depends on its column alone and its y on its row alone: each is formatted
  // once per column and row instead of once per listed pixel.
  number_table world_x, world_y;
  if (world && !run.pixels.empty()) {
    world_x.fill(map.width,
                 [&](std::string& t, int32_t col) { put_fixed(t, map.pixel_to_world(col, 0).x, md); });
    world_y.fill(map.height,
                 [&](std::string& t, int32_t row) { put_fixed(t, map.pixel_to_world(0, row).y, md); });
  }
  // A pixel length and, with a resolution, its metre twin.
  auto length_pair = [&](const char* px_key, const char* m_key, double px, int decimals) {
    j.key(px_key);
    put_fixed(out, px, decimals);
    if (world) {
      j.key(m_key);
      metres(px);
    }
  };

  j.open('{');
  j.line();
  j.text("format", "topogrid-graph");
  j.integer("version", 2);
  j.text("generator", cli_version());
  j.text("simd", topogrid::simd_level_name(run.ws.state().simd));  // the level steps 3-10 ran at
  j.next_line();
  j.integer("width", map.width);
  j.integer("height", map.height);
  j.key("resolution");
  if (world)
    put_shortest(out, res);
  else
    j.null();
  j.next_line();
  // The wavefront origin (the robot's pixel), not the map's YAML origin (in "map").
  j.key("origin_px");
  out += '[';
  put_int(out, run.params.origin_x);
  out += ',';
  put_int(out, run.params.origin_y);
  out += ']';
  if (world) {
    const world_point w = map.pixel_to_world(run.params.origin_x, run.params.origin_y);
    j.key("origin_world");
    out += '[';
    put_fixed(out, w.x, md);
    out += ',';
    put_fixed(out, w.y, md);
    out += ']';
  }
  j.key("origin_default");
  j.boolean(run.origin_was_default);
  j.key("defaults");  // the settings the tool chose by input kind, not the user
  out += '[';
  const std::vector<std::string> defaults = defaulted_settings(run);
  for (size_t i = 0; i < defaults.size(); ++i) {
    if (i) out += ',';
    put_json_string(out, defaults[i]);
  }
  out += "],\n";

  j.first = true;
  j.key("params");
  j.open('{');
  const double robot_px = run.params.robot_radius_half_px / 2.0;
  length_pair("robot_radius_px", "robot_radius_m", robot_px, 1);
  length_pair("range_px", "range_m", run.params.range_px, 0);
  j.key("egvg_px");
  if (run.params.egvg_distance_half_px)
    put_fixed(out, run.params.egvg_distance_half_px / 2.0, 1);
  else
    j.null();
  if (world) {
    j.key("egvg_m");
    if (run.params.egvg_distance_half_px)
      metres(run.params.egvg_distance_half_px / 2.0);
    else
      j.null();
  }
  j.key("wavefront");
  j.boolean(!run.params.all_occupied);
  j.text("unknown", unknown_policy_name(run.unknown));
  j.text("keep", keep_mode_name(o.keep));
  j.text("leaves", leaf_rule_name(o.leaves));
  j.key("merge");
  j.boolean(o.merging());
  j.key("median");
  if (o.median)
    put_int(out, o.median);
  else
    j.null();
  j.key("smooth");
  if (o.smooth)
    put_int(out, o.smooth);
  else
    j.null();
  j.close('}');
  j.next_line();

  j.key("map");
  j.open('{');
  j.text("file", o.map_path);
  j.text("mode", map_mode_name(map.interpretation.mode));
  j.key("negate");
  j.boolean(map.interpretation.negate);
  j.key("occupied_thresh");
  put_shortest(out, map.interpretation.occupied_thresh);
  j.key("free_thresh");
  put_shortest(out, map.interpretation.free_thresh);
  if (world) {  // the YAML's own origin: the lower-left corner of the lower-left pixel, metres
    j.key("origin");
    out += '[';
    put_shortest(out, map.origin_x);
    out += ',';
    put_shortest(out, map.origin_y);
    out += ',';
    put_shortest(out, map.origin_yaw);
    out += ']';
  }
  j.close('}');
  j.next_line();

  j.key("pixel_offset");
  out += "0.5";
  j.key("skeleton");
  j.open('{');
  j.integer("reached", run.ws.reached());
  j.integer("seeds", run.ws.seeds());
  j.integer("edge_pixels", run.ws.edges());
  j.integer("components", run.graph.skeleton_components);
  j.integer("kept_pixels", run.graph.kept_pixels);
  j.close('}');
  j.key("graph");
  j.open('{');
  j.integer("components", run.graph.components);
  j.integer("cycles", run.graph.cycles);
  j.close('}');
  j.text("status", run.truncated ? "truncated" : "ok");
  out += ",\n";

  // The same texts put_fixed writes, made faster (number_text.h).
  std::unique_ptr<root_texts> roots(new root_texts);
  out += "\"vertices\":[";
  for (size_t i = 0; i < run.vertices.size(); ++i) {
    const topogrid::graph_vertex& v = run.vertices[i];
    out += i ? ",\n" : "\n";
    j.open('{');
    j.integer("id", static_cast<long long>(i));
    const double x = q4_to_px(v.x_q4), y = q4_to_px(v.y_q4);
    j.key(info(vertex_attr::x).name);
    put_q4(out, v.x_q4);
    j.key(info(vertex_attr::y).name);
    put_q4(out, v.y_q4);
    j.key(info(vertex_attr::clearance_px).name);
    roots->put(out, v.clearance2);
    if (world) {
      j.key(info(vertex_attr::clearance_m).name);
      metres(sqrt(static_cast<double>(v.clearance2)));
    }
    j.integer(info(vertex_attr::degree).name, v.degree);
    if (world) {
      const world_point w = map.pixel_to_world(x, y);
      j.key(info(vertex_attr::wx).name);
      put_fixed(out, w.x, md);
      j.key(info(vertex_attr::wy).name);
      put_fixed(out, w.y, md);
    }
    j.close('}');
  }
  out += "],\n\"edges\":[";
  for (size_t i = 0; i < run.edges.size(); ++i) {
    const topogrid::graph_edge& e = run.edges[i];
    out += i ? ",\n" : "\n";
    j.open('{');
    j.integer("id", static_cast<long long>(i));
    j.integer("a", e.a);
    j.integer("b", e.b);
    j.key(info(edge_attr::length_px).name);
    put_q4(out, e.length_q4);
    if (world) {
      j.key(info(edge_attr::length_m).name);
      metres(q4_to_px(e.length_q4));
    }
    j.key(info(edge_attr::min_clearance_px).name);
    roots->put(out, e.min_clearance2);
    if (world) {
      j.key(info(edge_attr::min_clearance_m).name);
      metres(sqrt(static_cast<double>(e.min_clearance2)));
    }
    const topogrid::graph_pixel* px = run.pixels.data() + e.first_pixel;
    j.key(edge_pixels_name);
    put_pixel_list(out, px, e.pixel_count);
    if (world) {  // world coordinates of `pixels`, element by element
      j.key(info(vertex_attr::wx).name);  // the same names, here one per pixel
      put_listed(out, px, e.pixel_count, world_x, &topogrid::graph_pixel::x);
      j.key(info(vertex_attr::wy).name);
      put_listed(out, px, e.pixel_count, world_y, &topogrid::graph_pixel::y);
    }
    j.close('}');
  }
  out += "]\n}\n";
  return std::move(out);  // a member of j: a plain return would copy the whole text
}

std::string vedm_dump(const pipeline_output& run) {
  const topogrid::workspace<int16_t>& ws = run.ws;
  std::string out = "TGVEDM1\n" + std::to_string(ws.width()) + " " + std::to_string(ws.height()) + "\n";
  const size_t header = out.size();
  out.resize(header + static_cast<size_t>(ws.width()) * static_cast<size_t>(ws.height()) * 4u);
  char* p = &out[header];
  auto put = [&p](int16_t v) {
    const uint16_t u = static_cast<uint16_t>(v);
    *p++ = static_cast<char>(u & 0xFF);
    *p++ = static_cast<char>(u >> 8);
  };
  const int16_t none = topogrid::coord_traits<int16_t>::none;
  for (int32_t y = 0; y < ws.height(); ++y) {
    for (int32_t x = 0; x < ws.width(); ++x) {
      // Cells outside the zone box are stale: only pixels with a vector get one.
      const bool has = ws.has_vector(x, y);
      put(has ? ws.at(x, y).dx : none);
      put(has ? ws.at(x, y).dy : none);
    }
  }
  return out;
}

}  // namespace topogrid_host
