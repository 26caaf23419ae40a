// The Nav2 route GeoJSON (route_geojson.h), written by hand into one string as the graph JSON is
// (graph_json.cpp, number_text.h's digits): a DOM per feature cost most of the run's time on
// a 4000 x 4000 maze (137 000 features). The loader's rules the file keeps: every feature has
// properties.id, unique over nodes and edges; a Point's coordinates are x, y in metres in
// properties.frame; an edge's startid and endid name nodes; metadata values are numbers,
// booleans or strings (never null, never an array of arrays); edges are directed, so each
// segment is written both ways. The loader ignores an edge's geometry: it is the segment
// itself, for viewers (QGIS, geojson.io). tests/host/nav2_route_check.py parses the file.
#include "topogrid_host/route_geojson.h"

#include <math.h>

#include "graph_attributes.h"
#include "json_text.h"
#include "number_text.h"

namespace topogrid_host {
namespace {

struct geojson_text : json_text {
  attr_frame f;

  void open() { json_text::open('{'); }
  void close() { json_text::close('}'); }
  void boolean(const char* name, bool v) {
    key(name);
    json_text::boolean(v);
  }
  // A length in metres, to the decimals that resolve 1/16 px (number_text.h).
  void metres(const char* name, double px) {
    key(name);
    put_fixed(out, px * f.resolution, f.metre_decimals);
  }
  // A position: 3 more decimals than the lengths, so that the written point is within 1/1000 px
  // of the checked one (route_raster.h's margin).
  void point(const route_node& n) {
    out += '[';
    put_fixed(out, f.world_x(n.x), f.metre_decimals + 3);
    out += ',';
    put_fixed(out, f.world_y(n.y), f.metre_decimals + 3);
    out += ']';
  }
  void feature_start(const char* geometry) {
    out += "{\"type\":\"Feature\",\"geometry\":{\"type\":\"";
    out += geometry;
    out += "\",\"coordinates\":";
  }
};

}  // namespace

std::string route_geojson(const route_graph& route, const route_file_options& o) {
  geojson_text j;
  j.f.resolution = o.resolution;
  j.f.metre_decimals = metre_decimals(o.resolution);
  j.f.origin_x = o.origin_x;
  j.f.origin_y = o.origin_y;
  j.f.height = o.height;
  std::string& out = j.out;
  out.reserve(512 + route.nodes.size() * 220 + route.segments.size() * 2 * 240);

  out += "{\"type\":\"FeatureCollection\",";
  if (!o.generator.empty()) {
    out += "\"generator\":";
    put_json_string(out, o.generator);
    out += ',';
  }
  out += "\n\"features\":[\n";
  bool any = false;
  auto next_feature = [&] {
    if (any) out += ",\n";
    any = true;
  };
  for (uint32_t id = 0; id < route.nodes.size(); ++id) {
    const route_node& n = route.nodes[id];
    const bool intermediate = n.vertex == route_no_vertex;
    next_feature();
    j.feature_start("Point");
    j.point(n);
    out += "},\"properties\":";
    j.open();
    j.integer("id", id);
    j.key("frame");
    put_json_string(out, o.frame);
    j.key("metadata");
    j.open();
    if (!intermediate) j.integer(route_vertex_name, n.vertex);
    j.boolean(route_intermediate_name, intermediate);
    if (intermediate) j.integer(route_edge_name, n.edge);
    j.integer(info(vertex_attr::degree).name, n.degree);
    j.metres(info(vertex_attr::clearance_m).name, sqrt(static_cast<double>(n.clearance2)));
    j.close();
    j.close();
    out += '}';
  }
  const uint32_t base = static_cast<uint32_t>(route.nodes.size());
  for (uint32_t s = 0; s < route.segments.size(); ++s) {
    const route_segment& seg = route.segments[s];
    for (uint32_t back = 0; back < 2; ++back) {
      const uint32_t from = back ? seg.b : seg.a, to = back ? seg.a : seg.b;
      next_feature();
      j.feature_start("LineString");
      out += '[';
      j.point(route.nodes[from]);
      out += ',';
      j.point(route.nodes[to]);
      out += "]},\"properties\":";
      j.open();
      j.integer("id", base + 2 * s + back);
      j.integer("startid", from);
      j.integer("endid", to);
      if (o.cost) j.metres("cost", seg.length_px);
      j.key("metadata");
      j.open();
      j.integer(route_edge_name, seg.edge);
      j.metres(info(edge_attr::length_m).name, seg.length_px);
      j.metres(info(edge_attr::min_clearance_m).name, sqrt(static_cast<double>(seg.min_clearance2)));
      j.boolean(route_within_d_name, seg.within_d);
      j.close();
      j.close();
      out += '}';
    }
  }
  out += "\n]}\n";
  return std::move(out);  // a member of j: a plain return would copy the whole text
}

}  // namespace topogrid_host
