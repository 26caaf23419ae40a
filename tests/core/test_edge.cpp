// Step 5: the edges a robot of size D can traverse (M >= 2D, M' >= D) and the Extended GVG.
#include <CppUTest/TestHarness.h>

#include <stdlib.h>

#include "drawn_grid.h"
#include "status_equal.h"

using namespace topogrid;
using namespace topogrid_test;

namespace {

constexpr uint32_t kD5 = 10;  // D = 5 px, in half pixels

struct edge_pixels {
  std::vector<std::pair<int32_t, int32_t>> xy;
  int components() const {  // 8-connected components, by a simple flood fill
    std::vector<char> seen(xy.size(), 0);
    int n = 0;
    for (size_t i = 0; i < xy.size(); ++i) {
      if (seen[i]) continue;
      ++n;
      std::vector<size_t> stack = {i};
      seen[i] = 1;
      while (!stack.empty()) {
        const size_t a = stack.back();
        stack.pop_back();
        for (size_t b = 0; b < xy.size(); ++b)
          if (!seen[b] && abs(xy[a].first - xy[b].first) <= 1 && abs(xy[a].second - xy[b].second) <= 1) {
            seen[b] = 1;
            stack.push_back(b);
          }
      }
    }
    return n;
  }
};

edge_pixels edges_of(const workspace<int16_t>& ws, int32_t x0 = 0, int32_t y0 = 0, int32_t x1 = 1 << 30,
                     int32_t y1 = 1 << 30) {
  edge_pixels e;
  for (int32_t y = y0; y <= y1 && y < ws.height(); ++y)
    for (int32_t x = x0; x <= x1 && x < ws.width(); ++x)
      if (ws.flags_at(x, y) & flag::edge) e.xy.push_back({x, y});
  return e;
}

void skeleton_of(const drawn_grid& g, const skeleton_params& p, owned_workspace<int16_t>& w) {
  STATUS_EQUAL(status::ok, extract_skeleton(g.view(), p, w.ws));
}

// A closed corridor: walls on rows 0 and width + 1, free rows 1..width, 140 px long.
drawn_grid corridor(int32_t width) {
  drawn_grid g(140, width + 2);
  g.box(0, 0, 139, width + 1);
  return g;
}

}  // namespace

TEST_GROUP(EdgeTest){};

TEST(EdgeTest, CorridorNarrowerThanTwoDHasNoEdge) {
  for (int32_t width = 3; width < 10; ++width) {
    drawn_grid g = corridor(width);
    owned_workspace<int16_t> w(g.width, g.height);
    skeleton_of(g, params_at(70, 1 + width / 2, 200, kD5), w);
    LONGS_EQUAL(0, static_cast<long>(edges_of(w.ws).xy.size()));
    LONGS_EQUAL(0, static_cast<long>(w.ws.edges()));
  }
}

TEST(EdgeTest, CorridorAtLeastTwoDWideHasOneEdgeAlongItsMiddle) {
  for (int32_t width = 10; width <= 16; ++width) {
    drawn_grid g = corridor(width);
    owned_workspace<int16_t> w(g.width, g.height);
    skeleton_of(g, params_at(70, 1 + width / 2, 200, kD5), w);
    const edge_pixels e = edges_of(w.ws);
    LONGS_EQUAL(1, e.components());
    int32_t xmin = 1 << 30, xmax = -1;
    for (const auto& p : e.xy) {
      // The biased Jacobian marks the pixel above the centre line (at y + 0.5).
      const int32_t twice_offset = 2 * p.second + 1 - (width + 1);
      CHECK_TRUE(abs(twice_offset) <= 2);
      xmin = p.first < xmin ? p.first : xmin;
      xmax = p.first > xmax ? p.first : xmax;
    }
    CHECK_TRUE(xmin <= width && xmax >= 139 - width);  // from end to end, short of the corners
  }
}

TEST(EdgeTest, ShallowNotchGivesNoEdgeDeepDeadEndDoes) {
  // A hall 100 x 60 with a recess 12 px wide in its top wall: 3 px deep (shallow) or 30 px
  // deep (a dead-end corridor the robot can drive into). M passes in both (12 >= 2D).
  for (int32_t depth : {3, 30}) {
    const int32_t top = depth + 1;  // the hall's top wall row
    drawn_grid g(102, top + 62, kWall);
    g.rect(1, top + 1, 100, top + 60, kFree);
    g.rect(45, 1, 56, top, kFree);
    g.rect(45, 1 + 30 - depth, 56, 30 - depth, kWall);
    owned_workspace<int16_t> w(g.width, g.height);
    skeleton_of(g, params_at(50, top + 30, 500, kD5), w);
    const size_t in_recess = edges_of(w.ws, 45, 1, 56, top).xy.size();
    const size_t below_recess = edges_of(w.ws, 40, top + 1, 61, top + 15).xy.size();
    if (depth == 3) {
      LONGS_EQUAL(0, static_cast<long>(in_recess + below_recess));
    } else {
      CHECK_TRUE(in_recess >= static_cast<size_t>(depth - 8));  // along the dead end's axis
    }
  }
}

TEST(EdgeTest, ExtendedGvgPutsEdgesAtDistanceLFromWalls) {
  drawn_grid g(122, 122);
  g.box(0, 0, 121, 121);
  const int32_t L = 12;
  for (bool extended : {false, true}) {
    owned_workspace<int16_t> w(g.width, g.height);
    skeleton_params p = params_at(61, 61, 500, kD5);
    p.egvg_distance_half_px = extended ? 2 * L : 0;
    skeleton_of(g, p, w);
    // Along the middle of the top wall, a plain GVG has nothing near the wall; the EGVG has
    // an edge where the clearance reaches L.
    const edge_pixels near_top = edges_of(w.ws, 50, 1, 72, 30);
    if (!extended) {
      LONGS_EQUAL(0, static_cast<long>(near_top.xy.size()));
      continue;
    }
    CHECK_TRUE(near_top.xy.size() >= 20);
    for (const auto& e : near_top.xy) {
      const cell<int16_t>& c = w.ws.at(e.first, e.second);
      const int32_t n2 = c.dx * c.dx + c.dy * c.dy;
      CHECK_TRUE(n2 <= L * L);              // never beyond L
      CHECK_TRUE(n2 >= (L - 1) * (L - 1));  // on the boundary of the band
    }
    // No pixel farther than L from every wall is an edge, whatever the criteria say.
    for (int32_t y = 0; y < g.height; ++y)
      for (int32_t x = 0; x < g.width; ++x)
        if (w.ws.flags_at(x, y) & flag::edge) {
          const cell<int16_t>& c = w.ws.at(x, y);
          CHECK_TRUE(c.dx * c.dx + c.dy * c.dy <= L * L);
        }
  }
}

TEST(EdgeTest, RecomputesForAnotherRobotSizeWithoutStepsThreeAndFour) {
  drawn_grid g = corridor(12);
  owned_workspace<int16_t> w(g.width, g.height);
  skeleton_params p = params_at(70, 6, 200, kD5);
  skeleton_of(g, p, w);
  CHECK_TRUE(w.ws.edges() > 0);
  p.robot_radius_half_px = 13;  // D = 6.5 px: 2D = 13 > 12
  STATUS_EQUAL(status::ok, edge_test(w.ws, p));
  LONGS_EQUAL(0, static_cast<long>(w.ws.edges()));
  LONGS_EQUAL(0, static_cast<long>(edges_of(w.ws).xy.size()));
}

TEST(EdgeTest, EdgesRunToTheGridBorderWhichIsNotAnObstacle) {
  // A corridor 12 px wide whose ends leave the grid: outside the grid is unknown, not a wall,
  // so the edge runs from border to border and no edge bends towards the ends.
  drawn_grid g(80, 14);
  g.rect(0, 0, 79, 0, kWall);
  g.rect(0, 13, 79, 13, kWall);
  owned_workspace<int16_t> w(g.width, g.height);
  skeleton_of(g, params_at(40, 6, 200, kD5), w);
  const edge_pixels e = edges_of(w.ws);
  LONGS_EQUAL(1, e.components());
  bool at_left = false, at_right = false;
  for (const auto& p : e.xy) {
    at_left |= p.first == 0;
    at_right |= p.first >= 78;
    CHECK_TRUE(p.second == 6 || p.second == 7);
  }
  CHECK_TRUE(at_left && at_right);
}

// The M' test when the average pixel (the midpoint of the two seeds) lies outside the reached
// zone: no evidence against the passage, so the edge stays. Vectors are set by hand.
TEST_GROUP(AveragePixel) {
  owned_workspace<int16_t>* w = nullptr;
  void setup() override {
    w = new owned_workspace<int16_t>(40, 40);
    for (auto& c : w->storage) {
      c.dx = c.dy = coord_traits<int16_t>::none;
      c.flags = 0;
    }
    // p = (20, 20): V(p) = (-6, -6); right neighbour: (-6, 6). M = 12, seeds at (14, 14) and
    // (15, 26): their midpoint (14.5, 20) rounds half up to pixel (15, 20).
    set(20, 20, -6, -6, flag::reached);
    set(21, 20, -6, 6, flag::reached);
    w->assume_done(topogrid::zone_box{0, 0, 39, 39}, 4);
  }
  void teardown() override {
    delete w;
  }
  void set(int32_t x, int32_t y, int16_t dx, int16_t dy, uint8_t f) {
    cell<int16_t>& c = w->ws.at(x, y);
    c.dx = dx;
    c.dy = dy;
    c.flags = f;
  }
  bool edge_at_p() {
    STATUS_EQUAL(status::ok, edge_test(w->ws, params_at(20, 20, 30, kD5)));
    return (w->ws.at(20, 20).flags & flag::edge) != 0;
  }
};

TEST(AveragePixel, OutsideTheZoneTheEdgeStays) {
  CHECK_TRUE(edge_at_p());
}

TEST(AveragePixel, CloseToAWallTheEdgeGoes) {
  set(15, 20, 0, 2, flag::reached);  // M' = 2 < D = 5
  CHECK_FALSE(edge_at_p());
}

TEST(AveragePixel, FarFromWallsTheEdgeStays) {
  set(15, 20, 5, 0, flag::reached);  // M' = 5 >= D
  CHECK_TRUE(edge_at_p());
}
