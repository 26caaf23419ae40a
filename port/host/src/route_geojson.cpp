// The Nav2 route GeoJSON (route_geojson.h), written with nlohmann-json (ordered objects, so
// "type" comes first as GeoJSON readers show it). The loader's rules the file keeps: every
// feature has properties.id, unique over nodes and edges; a Point's coordinates are x, y in
// metres in properties.frame; an edge's startid and endid name nodes; metadata values are
// numbers, booleans or strings (never null, never an array of arrays); edges are directed, so
// each segment is written both ways. The loader ignores an edge's geometry: it is the segment
// itself, for viewers (QGIS, geojson.io).
#include "topogrid_host/route_geojson.h"

#include <math.h>

#include <nlohmann/json.hpp>

#include "graph_attributes.h"

namespace topogrid_host {
namespace {

using json = nlohmann::ordered_json;

// A length in metres, rounded to the decimals that resolve 1/16 px (number_text.h).
double metres(double px, const attr_frame& f) {
  const double scale = pow(10.0, f.metre_decimals);
  return round(px * f.resolution * scale) / scale;
}

// A position: 3 more decimals than the lengths, so that the written point is within 1/1000 px
// of the checked one (route_raster.h's margin).
double coordinate(double metres_value, const attr_frame& f) {
  const double scale = pow(10.0, f.metre_decimals + 3);
  return round(metres_value * scale) / scale;
}

json point(const route_node& n, const attr_frame& f) {
  return json::array({coordinate(f.world_x(n.x), f), coordinate(f.world_y(n.y), f)});
}

}  // namespace

std::string route_geojson(const route_graph& route, const route_file_options& o) {
  attr_frame f;
  f.resolution = o.resolution;
  f.metre_decimals = metre_decimals(o.resolution);
  f.origin_x = o.origin_x;
  f.origin_y = o.origin_y;
  f.height = o.height;

  std::string out = "{\"type\":\"FeatureCollection\",";
  if (!o.generator.empty()) out += "\"generator\":" + json(o.generator).dump() + ",";
  out += "\n\"features\":[\n";
  bool first = true;
  auto add = [&](const json& feature) {
    if (!first) out += ",\n";
    first = false;
    out += feature.dump();
  };
  for (uint32_t id = 0; id < route.nodes.size(); ++id) {
    const route_node& n = route.nodes[id];
    json meta;
    if (n.vertex != route_no_vertex) meta[route_vertex_name] = n.vertex;
    meta[route_intermediate_name] = n.vertex == route_no_vertex;
    if (n.vertex == route_no_vertex) meta[route_edge_name] = n.edge;
    meta[info(vertex_attr::degree).name] = n.degree;
    meta[info(vertex_attr::clearance_m).name] = metres(sqrt(double(n.clearance2)), f);
    json feature = {{"type", "Feature"},
                    {"geometry", {{"type", "Point"}, {"coordinates", point(n, f)}}},
                    {"properties", {{"id", id}, {"frame", o.frame}, {"metadata", meta}}}};
    add(feature);
  }
  const uint32_t base = static_cast<uint32_t>(route.nodes.size());
  for (uint32_t s = 0; s < route.segments.size(); ++s) {
    const route_segment& seg = route.segments[s];
    for (uint32_t back = 0; back < 2; ++back) {
      const uint32_t from = back ? seg.b : seg.a, to = back ? seg.a : seg.b;
      json meta;
      meta[route_edge_name] = seg.edge;
      meta[info(edge_attr::length_m).name] = metres(seg.length_px, f);
      meta[info(edge_attr::min_clearance_m).name] = metres(sqrt(double(seg.min_clearance2)), f);
      meta[route_within_d_name] = seg.within_d;
      json props = {{"id", base + 2 * s + back}, {"startid", from}, {"endid", to}};
      if (o.cost) props["cost"] = metres(seg.length_px, f);
      props["metadata"] = meta;
      json feature = {
          {"type", "Feature"},
          {"geometry",
           {{"type", "LineString"},
            {"coordinates", json::array({point(route.nodes[from], f), point(route.nodes[to], f)})}}},
          {"properties", props}};
      add(feature);
    }
  }
  out += "\n]}\n";
  return out;
}

}  // namespace topogrid_host
