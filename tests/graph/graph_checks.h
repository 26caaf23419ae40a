#ifndef TOPOGRID_TESTS_GRAPH_CHECKS_H
#define TOPOGRID_TESTS_GRAPH_CHECKS_H
// CppUTest checks shared by the graph tests: a graph's soundness with its picture on failure,
// and counts of its vertices by place and degree.
#include <CppUTest/TestHarness.h>

#include <string>

#include "graph_fixture.h"

namespace topogrid_test {

// Degree-1 vertices whose centre lies in [x0, x1] x [y0, y1] (pixels).
inline uint32_t leaves_in(const built_graph& g, int32_t x0, int32_t y0, int32_t x1, int32_t y1) {
  uint32_t n = 0;
  for (const auto& v : g.vertices) {
    const int32_t x = (v.x_q4 + 8) / 16, y = (v.y_q4 + 8) / 16;
    if (v.degree == 1 && x >= x0 && x <= x1 && y >= y0 && y <= y1) ++n;
  }
  return n;
}

inline std::string describe(const built_graph& g) {
  std::string s = "V " + std::to_string(g.vertices.size()) + " E " + std::to_string(g.edges.size()) +
                  " cycles " + std::to_string(g.result.cycles) + "\n";
  for (const auto& v : g.vertices)
    s += "  (" + std::to_string(v.x_q4 / 16) + "," + std::to_string(v.y_q4 / 16) + ") degree " +
         std::to_string(v.degree) + "\n";
  return s + g.picture;
}

inline uint32_t count_if_degree(const built_graph& g, uint32_t degree) {
  uint32_t n = 0;
  for (const auto& v : g.vertices) n += v.degree == degree ? 1u : 0u;
  return n;
}

inline void check_sound(const built_graph& g) {
  CHECK(g.status == topogrid::status::ok);
  const std::string d = graph_defects(g);
  if (!d.empty()) FAIL((d + "\n" + describe(g)).c_str());
}

}  // namespace topogrid_test

#endif
