// The route graph (route_graph.h): each graph edge simplified into straight segments whose
// acceptance test is the clearance check on the distance map: the fewest segments for chains
// of up to exact_points points, Douglas-Peucker splits and a dropping pass for longer ones.
#include "topogrid_host/route_graph.h"

#include <math.h>

#include <algorithm>
#include <set>
#include <utility>

namespace topogrid_host {
namespace {

// One graph edge's points: 0 = vertex a's centre, 1..n = the chain's pixels, n + 1 = vertex b's.
struct edge_points {
  const topogrid::workspace<int16_t>& ws;
  double ax, ay, bx, by;
  const topogrid::graph_pixel* chain;
  uint32_t n;
  uint32_t half_d2;  // (2D)^2: D in half pixels, squared; compared with 4 * clearance^2

  size_t count() const { return size_t(n) + 2; }
  double x(size_t i) const { return i == 0 ? ax : i == n + 1 ? bx : chain[i - 1].x; }
  double y(size_t i) const { return i == 0 ? ay : i == n + 1 ? by : chain[i - 1].y; }

  // The squared clearance of a pixel; 0 where the distance map has no vector (an obstacle's
  // own pixel has (0, 0); outside the grid or the reached zone there is none).
  uint32_t clearance2(int32_t px, int32_t py) const {
    if (px < 0 || py < 0 || px >= ws.width() || py >= ws.height() || !ws.has_vector(px, py)) return 0;
    const int32_t dx = ws.at(px, py).dx, dy = ws.at(px, py).dy;
    return static_cast<uint32_t>(dx * dx + dy * dy);
  }

  // The smallest squared clearance of the pixels the segment i-j touches.
  uint32_t segment_min2(size_t i, size_t j) const {
    uint32_t least = UINT32_MAX;
    for_each_touched_pixel(x(i), y(i), x(j), y(j), [&](int32_t px, int32_t py) {
      const uint32_t c = clearance2(px, py);
      if (c < least) least = c;
    });
    return least;
  }

  // The rule of route_graph.h: D, or the chain's own narrowest point between i and j when lower.
  bool accepted(size_t i, size_t j) const {
    if (j == i + 1) return true;
    uint64_t need = half_d2;  // compared as 4 * clearance^2 >= need
    for (size_t k = i < 1 ? 1 : i; k <= j && k <= n; ++k) {
      const uint64_t c4 = 4ull * clearance2(chain[k - 1].x, chain[k - 1].y);
      if (c4 < need) need = c4;
    }
    bool ok = true;  // the first pixel under the need decides; the others are not read
    for_each_touched_pixel(x(i), y(i), x(j), y(j), [&](int32_t px, int32_t py) {
      if (ok && 4ull * clearance2(px, py) < need) ok = false;
    });
    return ok;
  }

  // The point of i+1 .. j-1 farthest from the line i-j (the middle one when all lie on it).
  size_t farthest(size_t i, size_t j) const {
    const double ux = x(j) - x(i), uy = y(j) - y(i), len = hypot(ux, uy);
    size_t best = (i + j) / 2;
    double best_d = 0;
    for (size_t k = i + 1; k < j; ++k) {
      const double vx = x(k) - x(i), vy = y(k) - y(i);
      const double d = len > 0 ? fabs(ux * vy - uy * vx) / len : hypot(vx, vy);
      if (d > best_d) {
        best_d = d;
        best = k;
      }
    }
    return best;
  }

  // The fewest points that join 0 to the last point with accepted segments (a shortest path
  // over the accepted pairs; the first such path in the order of its points), as kept points.
  std::vector<size_t> fewest() const {
    const size_t last = count() - 1;
    std::vector<size_t> hops(count(), SIZE_MAX), from(count(), 0);
    hops[0] = 0;
    for (size_t j = 1; j <= last; ++j)
      for (size_t i = 0; i < j; ++i)
        if (hops[i] != SIZE_MAX && hops[i] + 1 < hops[j] && accepted(i, j)) {
          hops[j] = hops[i] + 1;
          from[j] = i;
        }
    std::vector<size_t> kept{last};
    while (kept.back() != 0) kept.push_back(from[kept.back()]);
    return std::vector<size_t>(kept.rbegin(), kept.rend());
  }

  // Splits i-j until every piece is accepted; appends the kept inner points in order.
  void simplify(size_t i, size_t j, std::vector<size_t>& kept) const {
    if (accepted(i, j)) return;
    const size_t k = farthest(i, j);
    simplify(i, k, kept);
    kept.push_back(k);
    simplify(k, j, kept);
  }
};

// Chains of up to this many points get the fewest intermediate nodes the rule allows (a
// shortest path over every accepted pair, O(points^2) checks); longer ones the Douglas-Peucker
// splits and the dropping pass (which alone kept 13-27 % more nodes than the fewest on the
// bundled maps' chains of up to 120 px; docs/ros.md). 64: the 4000 x 4000 maze's 12 200 short
// chains then cost about 0.3 s more than the splits.
constexpr size_t exact_points = 64;

}  // namespace

route_graph build_route(const topogrid::workspace<int16_t>& ws, const std::vector<topogrid::graph_vertex>& vertices,
                        const std::vector<topogrid::graph_edge>& edges,
                        const std::vector<topogrid::graph_pixel>& pixels, uint32_t robot_radius_half_px) {
  route_graph r;
  for (uint32_t v = 0; v < vertices.size(); ++v) {
    route_node node;
    node.x = vertices[v].x_q4 / double(topogrid::graph_q4_one);
    node.y = vertices[v].y_q4 / double(topogrid::graph_q4_one);
    node.vertex = v;
    node.clearance2 = vertices[v].clearance2;
    r.nodes.push_back(node);
  }
  const uint32_t half_d2 = robot_radius_half_px * robot_radius_half_px;
  std::set<std::pair<uint32_t, uint32_t>> direct;  // vertex pairs already joined by one segment
  for (uint32_t e = 0; e < edges.size(); ++e) {
    const topogrid::graph_edge& ge = edges[e];
    const edge_points pts{ws,
                          r.nodes[ge.a].x,
                          r.nodes[ge.a].y,
                          r.nodes[ge.b].x,
                          r.nodes[ge.b].y,
                          pixels.data() + ge.first_pixel,
                          ge.pixel_count,
                          half_d2};
    const size_t last = pts.count() - 1;
    std::vector<size_t> kept;
    if (pts.count() <= exact_points) {
      kept = pts.fewest();
    } else {
      kept = {0};
      pts.simplify(0, last, kept);
      kept.push_back(last);
    }
    // A long chain: as few points as the splits allow, dropping every inner point whose
    // neighbours join without it (a shortest chain already has none).
    for (bool dropped = true; dropped;) {
      dropped = false;
      for (size_t k = 1; k + 1 < kept.size(); ++k) {
        if (pts.accepted(kept[k - 1], kept[k + 1])) {
          kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(k));
          dropped = true;
        }
      }
    }
    // A second passage between the same two vertices (either side of a pillar) that is straight
    // too would repeat a segment: it keeps its farthest point, so the route graph stays simple.
    const std::pair<uint32_t, uint32_t> pair(std::min(ge.a, ge.b), std::max(ge.a, ge.b));
    if (kept.size() == 2) {
      if (!direct.insert(pair).second && last >= 2) {
        const size_t k = pts.farthest(0, last);
        std::vector<size_t> inner;
        pts.simplify(0, k, inner);
        inner.push_back(k);
        pts.simplify(k, last, inner);
        kept.insert(kept.begin() + 1, inner.begin(), inner.end());
      }
    }
    // Nodes for the inner points, then the segments.
    std::vector<uint32_t> ids{ge.a};
    for (size_t k = 1; k + 1 < kept.size(); ++k) {
      const topogrid::graph_pixel& p = pts.chain[kept[k] - 1];
      route_node node;
      node.x = p.x;
      node.y = p.y;
      node.edge = e;
      node.clearance2 = pts.clearance2(p.x, p.y);
      ids.push_back(static_cast<uint32_t>(r.nodes.size()));
      r.nodes.push_back(node);
    }
    ids.push_back(ge.b);
    for (size_t k = 0; k + 1 < kept.size(); ++k) {
      route_segment s;
      s.a = ids[k];
      s.b = ids[k + 1];
      s.edge = e;
      s.length_px = hypot(pts.x(kept[k + 1]) - pts.x(kept[k]), pts.y(kept[k + 1]) - pts.y(kept[k]));
      s.min_clearance2 = pts.segment_min2(kept[k], kept[k + 1]);
      s.within_d = 4ull * s.min_clearance2 >= half_d2;
      if (!s.within_d) ++r.below_d;
      ++r.nodes[s.a].degree;
      ++r.nodes[s.b].degree;
      r.segments.push_back(s);
    }
  }
  return r;
}

}  // namespace topogrid_host
