// networkx node-link JSON and GraphML (graph_formats.h). The vertex and edge attributes are
// graph_attributes.h's, the list every writer reads; here they become (name, value) records,
// and each format renders the same records with the same digits (number_text.h), so the two
// cannot drift apart from each other or from the graph JSON.
#include "topogrid_host/graph_formats.h"

#include <math.h>

#include <string>
#include <vector>

#include "graph_attributes.h"
#include "number_text.h"

namespace topogrid_host {
namespace {

struct attribute {
  enum kind { integer, real, text, polyline } type = integer;
  std::string name;
  long long i = 0;
  double d = 0;
  int decimals = -1;  // real: -1 = the shortest round-trip digits
  std::string s;
  std::vector<double> points;  // polyline: x0, y0, x1, y1, ...
};

attribute int_attr(const char* name, long long v) {
  attribute a;
  a.type = attribute::integer;
  a.name = name;
  a.i = v;
  return a;
}
attribute real_attr(const char* name, double v, int decimals) {
  attribute a;
  a.type = attribute::real;
  a.name = name;
  a.d = v;
  a.decimals = decimals;
  return a;
}
attribute text_attr(const char* name, std::string v) {
  attribute a;
  a.type = attribute::text;
  a.name = name;
  a.s = std::move(v);
  return a;
}
attribute polyline_attr(const char* name, std::vector<double> points, int decimals) {
  attribute a;
  a.type = attribute::polyline;
  a.name = name;
  a.points = std::move(points);
  a.decimals = decimals;
  return a;
}

using attributes = std::vector<attribute>;

struct graph_records {
  attributes graph;
  std::vector<attributes> nodes;  // node i has id i
  struct edge {
    uint32_t source, target;
    attributes attrs;
  };
  std::vector<edge> edges;
};

graph_records records_of(const occupancy_map& map, const pipeline_output& run) {
  const bool world = map.has_world();
  const double res = world ? *map.resolution : 1.0;
  const int md = metre_decimals(res);
  graph_records g;
  g.graph = {int_attr("width", map.width), int_attr("height", map.height)};
  if (world) {
    g.graph.push_back(real_attr("resolution", res, -1));
    // The map's own origin (the YAML's), not the wavefront's.
    g.graph.push_back(real_attr("map_origin_x", map.origin_x, -1));
    g.graph.push_back(real_attr("map_origin_y", map.origin_y, -1));
    g.graph.push_back(real_attr("map_origin_yaw", map.origin_yaw, -1));
  }
  g.graph.push_back(int_attr("wavefront_origin_x_px", run.params.origin_x));
  g.graph.push_back(int_attr("wavefront_origin_y_px", run.params.origin_y));
  if (world) {
    const world_point w = map.pixel_to_world(run.params.origin_x, run.params.origin_y);
    g.graph.push_back(real_attr("wavefront_origin_wx", w.x, md));
    g.graph.push_back(real_attr("wavefront_origin_wy", w.y, md));
  }
  const double robot_px = run.params.robot_radius_half_px / 2.0;
  g.graph.push_back(real_attr("robot_radius_px", robot_px, 1));
  if (world) g.graph.push_back(real_attr("robot_radius_m", robot_px * res, md));
  g.graph.push_back(text_attr("weight_unit", world ? "m" : "px"));
  g.graph.push_back(real_attr("pixel_offset", 0.5, 1));
  g.graph.push_back(text_attr("status", run.truncated ? "truncated" : "ok"));

  const attr_frame frame = frame_of(map);
  auto record = [&](const attr_info& info, attr_digits digits, double v) {
    return digits == attr_digits::integer ? int_attr(info.name, static_cast<long long>(v))
                                          : real_attr(info.name, v, attr_decimals(digits, frame));
  };
  // Nodes and edges carry graph_attributes.h's attributes in its order.
  for (const topogrid::graph_vertex& v : run.vertices) {
    attributes a;
    for (size_t k = 0; k < size_t(vertex_attr::count_); ++k) {
      const auto which = static_cast<vertex_attr>(k);
      if (info(which).world_only && !world) continue;
      a.push_back(record(info(which), info(which).digits, vertex_value(which, v, frame)));
    }
    g.nodes.push_back(a);
  }
  constexpr edge_attr edge_order[] = {edge_attr::weight,          edge_attr::length_px,       edge_attr::length_m,
                                      edge_attr::min_clearance_px, edge_attr::min_clearance_m, edge_attr::pixel_count};
  for (size_t i = 0; i < run.edges.size(); ++i) {
    const topogrid::graph_edge& e = run.edges[i];
    attributes a = {int_attr("id", static_cast<long long>(i))};
    for (const edge_attr which : edge_order) {
      if (info(which).world_only && !world) continue;
      a.push_back(record(info(which), edge_digits(which, frame), edge_value(which, e, frame)));
    }
    std::vector<double> px, wo;
    for (uint32_t k = 0; k < e.pixel_count; ++k) {
      const topogrid::graph_pixel& p = run.pixels[e.first_pixel + k];
      px.push_back(p.x);
      px.push_back(p.y);
      if (world) {
        const world_point w = map.pixel_to_world(p.x, p.y);
        wo.push_back(w.x);
        wo.push_back(w.y);
      }
    }
    a.push_back(polyline_attr(edge_polyline_px_name, std::move(px), 0));
    if (world) a.push_back(polyline_attr(edge_polyline_m_name, std::move(wo), md));
    g.edges.push_back({e.a, e.b, std::move(a)});
  }
  return g;
}

void put_number(std::string& out, double v, int decimals) {
  if (decimals < 0)
    put_shortest(out, v);
  else
    put_fixed(out, v, decimals);
}

// ---- node-link JSON ----
void put_json(std::string& out, const attributes& attrs, bool first) {
  for (const attribute& a : attrs) {
    if (!first) out += ',';
    first = false;
    put_json_string(out, a.name);
    out += ':';
    if (a.type == attribute::integer) {
      put_int(out, a.i);
    } else if (a.type == attribute::real) {
      put_number(out, a.d, a.decimals);
    } else if (a.type == attribute::text) {
      put_json_string(out, a.s);
    } else {  // [[x, y], ...]
      out += '[';
      for (size_t k = 0; k + 1 < a.points.size(); k += 2) {
        out += k ? ",[" : "[";
        put_number(out, a.points[k], a.decimals);
        out += ',';
        put_number(out, a.points[k + 1], a.decimals);
        out += ']';
      }
      out += ']';
    }
  }
}

// ---- GraphML ----
void put_xml_escaped(std::string& out, const std::string& s) {
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
}

void put_value_text(std::string& out, const attribute& a) {
  if (a.type == attribute::integer) {
    put_int(out, a.i);
  } else if (a.type == attribute::real) {
    put_number(out, a.d, a.decimals);
  } else if (a.type == attribute::text) {
    put_xml_escaped(out, a.s);
  } else {  // "x,y x,y ...", as SVG's points
    for (size_t k = 0; k + 1 < a.points.size(); k += 2) {
      if (k) out += ' ';
      put_number(out, a.points[k], a.decimals);
      out += ',';
      put_number(out, a.points[k + 1], a.decimals);
    }
  }
}

const char* graphml_type(attribute::kind k) {
  return k == attribute::integer ? "long" : k == attribute::real ? "double" : "string";
}

// One <key> per (domain, name), in the order first met; key ids are "<g|n|e>_<name>".
void declare_keys(std::string& out, const char* domain, const std::vector<const attributes*>& lists) {
  std::vector<std::string> seen;
  for (const attributes* list : lists)
    for (const attribute& a : *list) {
      bool known = false;
      for (const std::string& s : seen) known = known || s == a.name;
      if (known) continue;
      seen.push_back(a.name);
      out += std::string("  <key id=\"") + domain[0] + "_" + a.name + "\" for=\"" + domain +
             "\" attr.name=\"" + a.name + "\" attr.type=\"" + graphml_type(a.type) + "\"/>\n";
    }
}

void put_data(std::string& out, const char* domain, const attributes& attrs, const char* indent) {
  for (const attribute& a : attrs) {
    out += indent;
    out += "<data key=\"";
    out += domain[0];
    out += '_';
    out += a.name;
    out += "\">";
    put_value_text(out, a);
    out += "</data>\n";
  }
}

}  // namespace

std::string graph_node_link_json(const occupancy_map& map, const pipeline_output& run) {
  const graph_records g = records_of(map, run);
  std::string out = "{\"directed\":false,\"multigraph\":true,\n\"graph\":{";
  put_json(out, g.graph, true);
  out += "},\n\"nodes\":[";
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    out += i ? ",\n{\"id\":" : "\n{\"id\":";
    put_int(out, static_cast<long long>(i));
    put_json(out, g.nodes[i], false);
    out += '}';
  }
  out += "],\n\"edges\":[";
  for (size_t i = 0; i < g.edges.size(); ++i) {
    out += i ? ",\n{\"source\":" : "\n{\"source\":";
    put_int(out, g.edges[i].source);
    out += ",\"target\":";
    put_int(out, g.edges[i].target);
    out += ",\"key\":";
    put_int(out, static_cast<long long>(i));
    put_json(out, g.edges[i].attrs, false);
    out += '}';
  }
  out += "]\n}\n";
  return out;
}

std::string graph_graphml(const occupancy_map& map, const pipeline_output& run) {
  const graph_records g = records_of(map, run);
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\"\n"
      "         xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"\n"
      "         xsi:schemaLocation=\"http://graphml.graphdrawing.org/xmlns "
      "http://graphml.graphdrawing.org/xmlns/1.0/graphml.xsd\">\n";
  declare_keys(out, "graph", {&g.graph});
  std::vector<const attributes*> node_lists, edge_lists;
  for (const attributes& n : g.nodes) node_lists.push_back(&n);
  for (const graph_records::edge& e : g.edges) edge_lists.push_back(&e.attrs);
  declare_keys(out, "node", node_lists);
  declare_keys(out, "edge", edge_lists);
  out += "  <graph id=\"topogrid\" edgedefault=\"undirected\">\n";
  put_data(out, "graph", g.graph, "    ");
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    out += "    <node id=\"" + std::to_string(i) + "\">\n";
    put_data(out, "node", g.nodes[i], "      ");
    out += "    </node>\n";
  }
  for (size_t i = 0; i < g.edges.size(); ++i) {
    out += "    <edge id=\"e" + std::to_string(i) + "\" source=\"" + std::to_string(g.edges[i].source) +
           "\" target=\"" + std::to_string(g.edges[i].target) + "\">\n";
    put_data(out, "edge", g.edges[i].attrs, "      ");
    out += "    </edge>\n";
  }
  out += "  </graph>\n</graphml>\n";
  return out;
}

}  // namespace topogrid_host
