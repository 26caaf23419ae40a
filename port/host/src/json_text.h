#ifndef TOPOGRID_HOST_JSON_TEXT_H
#define TOPOGRID_HOST_JSON_TEXT_H
// JSON written by hand into one string, member by member (the graph JSON, graph_json.cpp, and
// the Nav2 route GeoJSON, route_geojson.cpp): no DOM, a few instructions a number.
#include <string>

#include "number_text.h"

namespace topogrid_host {

// Appends `"name":` (after a comma unless first in its object).
struct json_text {
  std::string out;
  bool first = true;

  json_text& key(const char* name) {
    if (!first) out += ',';
    first = false;
    out += '"';
    out += name;
    out += "\":";
    return *this;
  }
  void open(char c) {
    out += c;
    first = true;
  }
  void close(char c) {
    out += c;
    first = false;
  }
  void line() { out += '\n'; }
  // The next group of header members on its own line.
  void next_line() {
    out += ",\n";
    first = true;
  }
  void integer(const char* name, long long v) {
    key(name);
    put_int(out, v);
  }
  void text(const char* name, const std::string& v) {
    key(name);
    put_json_string(out, v);
  }
  void boolean(bool b) { out += b ? "true" : "false"; }
  void null() { out += "null"; }
};

}  // namespace topogrid_host

#endif
