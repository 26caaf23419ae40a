// networkx node-link JSON and GraphML (graph_formats.h). The attributes are listed once, as
// (name, value) records, and each format renders the same list, so the two cannot drift apart.
#include "topogrid_host/graph_formats.h"
#include "topogrid_host/units.h"

#include <math.h>
#include <stdio.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace topogrid_host {
namespace {

struct attribute {
  enum kind { integer, real, text } type;
  std::string name;
  long long i = 0;
  double d = 0;
  std::string s;
};

attribute int_attr(const char* name, long long v) {
  return {attribute::integer, name, v, 0, {}};
}
attribute real_attr(const char* name, double v) {
  return {attribute::real, name, 0, v, {}};
}
attribute text_attr(const char* name, std::string v) {
  return {attribute::text, name, 0, 0, std::move(v)};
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
  graph_records g;
  g.graph = {int_attr("width", map.width), int_attr("height", map.height)};
  if (map.has_world()) g.graph.push_back(real_attr("resolution", *map.resolution));
  g.graph.push_back(int_attr("origin_x", run.params.origin_x));
  g.graph.push_back(int_attr("origin_y", run.params.origin_y));
  g.graph.push_back(real_attr("robot_radius_px", run.params.robot_radius_half_px / 2.0));
  g.graph.push_back(real_attr("pixel_offset", 0.5));
  g.graph.push_back(text_attr("status", run.truncated ? "truncated" : "ok"));

  for (const topogrid::graph_vertex& v : run.vertices) {
    attributes a = {real_attr("x", q4_to_px(v.x_q4)), real_attr("y", q4_to_px(v.y_q4))};
    if (map.has_world()) {
      const world_point w = map.pixel_to_world(q4_to_px(v.x_q4), q4_to_px(v.y_q4));
      a.push_back(real_attr("wx", w.x));
      a.push_back(real_attr("wy", w.y));
    }
    a.push_back(real_attr("clearance_px", sqrt(static_cast<double>(v.clearance2))));
    a.push_back(int_attr("degree", v.degree));
    g.nodes.push_back(a);
  }
  for (size_t i = 0; i < run.edges.size(); ++i) {
    const topogrid::graph_edge& e = run.edges[i];
    g.edges.push_back(
        {e.a,
         e.b,
         {int_attr("id", static_cast<long long>(i)), real_attr("length_px", q4_to_px(e.length_q4)),
          real_attr("min_clearance_px", sqrt(static_cast<double>(e.min_clearance2))),
          int_attr("pixel_count", e.pixel_count)}});
  }
  return g;
}

// ---- node-link JSON ----
using json = nlohmann::ordered_json;

void put_json(json& j, const attributes& attrs) {
  for (const attribute& a : attrs) {
    if (a.type == attribute::integer)
      j[a.name] = a.i;
    else if (a.type == attribute::real)
      j[a.name] = a.d;
    else
      j[a.name] = a.s;
  }
}

// ---- GraphML ----
std::string xml_escaped(const std::string& s) {
  std::string out;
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
  return out;
}

std::string value_text(const attribute& a) {
  char buf[40];
  if (a.type == attribute::integer)
    snprintf(buf, sizeof buf, "%lld", a.i);
  else if (a.type == attribute::real)
    snprintf(buf, sizeof buf, "%.17g", a.d);  // round-trips exactly
  else
    return xml_escaped(a.s);
  return buf;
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
  for (const attribute& a : attrs)
    out +=
        std::string(indent) + "<data key=\"" + domain[0] + "_" + a.name + "\">" + value_text(a) + "</data>\n";
}

}  // namespace

std::string graph_node_link_json(const occupancy_map& map, const pipeline_output& run) {
  const graph_records g = records_of(map, run);
  json j;
  j["directed"] = false;
  j["multigraph"] = true;
  json graph = json::object();
  put_json(graph, g.graph);
  j["graph"] = graph;
  json nodes = json::array();
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    json n = {{"id", i}};
    put_json(n, g.nodes[i]);
    nodes.push_back(n);
  }
  j["nodes"] = nodes;
  json edges = json::array();
  for (size_t i = 0; i < g.edges.size(); ++i) {
    json e = {{"source", g.edges[i].source}, {"target", g.edges[i].target}, {"key", i}};
    put_json(e, g.edges[i].attrs);
    edges.push_back(e);
  }
  j["edges"] = edges;
  return j.dump(1) + "\n";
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
