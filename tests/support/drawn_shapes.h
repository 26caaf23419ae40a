#ifndef TOPOGRID_TESTS_DRAWN_SHAPES_H
#define TOPOGRID_TESTS_DRAWN_SHAPES_H
// Test support: geometry drawn in a plan's own coordinates (pixels, double precision) and
// rasterised into a drawn_grid, optionally rotated about a centre, so a building drawn once can
// be tested at any angle; and the paper's robustness noise (each pixel taken from a random
// offset). A pixel (x, y) is the unit square whose centre is (x + 0.5, y + 0.5) in plan
// coordinates; a shape covers a pixel when it covers that centre. Host tests only (float).
#include <stdint.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "drawn_grid.h"

namespace topogrid_test {

struct plan_point {
  double x, y;
};

// A rigid motion of the plane: rotation by `degrees` (counter-clockwise in a y-down image, that
// is clockwise on screen) about `centre`. The identity when degrees is 0.
struct plan_pose {
  plan_point centre{0, 0};
  double degrees = 0;
  plan_point apply(plan_point p) const {
    const double a = degrees * 3.14159265358979323846 / 180.0, c = std::cos(a), s = std::sin(a);
    const double dx = p.x - centre.x, dy = p.y - centre.y;
    return {centre.x + c * dx - s * dy, centre.y + s * dx + c * dy};
  }
  plan_point unapply(plan_point p) const {
    plan_pose back{centre, -degrees};
    return back.apply(p);
  }
};

// Sets every pixel whose centre, mapped back into plan coordinates, satisfies `inside`. The
// bounding box of the plan-space shape after the pose limits the scan.
template <typename Inside>
void paint_where(drawn_grid& g, const plan_pose& pose, plan_point lo, plan_point hi, int8_t v,
                 Inside inside) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (plan_point corner : {lo, plan_point{hi.x, lo.y}, hi, plan_point{lo.x, hi.y}}) {
    const plan_point q = pose.apply(corner);
    x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
  }
  const int32_t px0 = std::max<int32_t>(0, static_cast<int32_t>(std::floor(x0)) - 1);
  const int32_t py0 = std::max<int32_t>(0, static_cast<int32_t>(std::floor(y0)) - 1);
  const int32_t px1 = std::min<int32_t>(g.width - 1, static_cast<int32_t>(std::ceil(x1)) + 1);
  const int32_t py1 = std::min<int32_t>(g.height - 1, static_cast<int32_t>(std::ceil(y1)) + 1);
  for (int32_t y = py0; y <= py1; ++y)
    for (int32_t x = px0; x <= px1; ++x)
      if (inside(pose.unapply(plan_point{x + 0.5, y + 0.5}))) g.at(x, y) = v;
}

// The axis-aligned plan rectangle [x0, x1) x [y0, y1) (so a wall from x0 = 10 to x1 = 12 is two
// pixels thick when unrotated), after the pose.
inline void plan_rect(drawn_grid& g, const plan_pose& pose, double x0, double y0, double x1, double y1,
                      int8_t v = kWall) {
  paint_where(g, pose, {x0, y0}, {x1, y1}, v,
              [&](plan_point p) { return p.x >= x0 && p.x < x1 && p.y >= y0 && p.y < y1; });
}

// The pixels within `half_width` of the segment a-b (a stroke with round caps), after the pose.
inline void plan_stroke(drawn_grid& g, const plan_pose& pose, plan_point a, plan_point b,
                        double half_width, int8_t v = kWall) {
  const plan_point lo{std::min(a.x, b.x) - half_width, std::min(a.y, b.y) - half_width};
  const plan_point hi{std::max(a.x, b.x) + half_width, std::max(a.y, b.y) + half_width};
  const double ux = b.x - a.x, uy = b.y - a.y, len2 = ux * ux + uy * uy;
  paint_where(g, pose, lo, hi, v, [&](plan_point p) {
    double t = len2 > 0 ? ((p.x - a.x) * ux + (p.y - a.y) * uy) / len2 : 0;
    t = std::min(1.0, std::max(0.0, t));
    const double dx = p.x - (a.x + t * ux), dy = p.y - (a.y + t * uy);
    return dx * dx + dy * dy <= half_width * half_width;
  });
}

// The annulus r_inner <= |p - c| < r_outer (a disk when r_inner is 0).
inline void plan_ring(drawn_grid& g, const plan_pose& pose, plan_point c, double r_inner, double r_outer,
                      int8_t v = kWall) {
  paint_where(g, pose, {c.x - r_outer, c.y - r_outer}, {c.x + r_outer, c.y + r_outer}, v, [&](plan_point p) {
    const double d2 = (p.x - c.x) * (p.x - c.x) + (p.y - c.y) * (p.y - c.y);
    return d2 >= r_inner * r_inner && d2 < r_outer * r_outer;
  });
}

// The simple polygon `corners` (even-odd rule), after the pose.
inline void plan_polygon(drawn_grid& g, const plan_pose& pose, const std::vector<plan_point>& corners,
                         int8_t v = kWall) {
  plan_point lo{1e300, 1e300}, hi{-1e300, -1e300};
  for (const plan_point& c : corners)
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y)}, hi = {std::max(hi.x, c.x), std::max(hi.y, c.y)};
  paint_where(g, pose, lo, hi, v, [&](plan_point p) {
    bool in = false;
    for (size_t i = 0, j = corners.size() - 1; i < corners.size(); j = i++) {
      const plan_point &a = corners[i], &b = corners[j];
      if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
    }
    return in;
  });
}

// The paper's robustness test (its section on noise): each pixel takes the value of the pixel at
// a random offset of up to `max_offset` px on each axis, clamped to the grid. Seeded, so the same
// on every run and machine.
inline drawn_grid jittered(const drawn_grid& map, int32_t max_offset, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int32_t> off(-max_offset, max_offset);
  drawn_grid out(map.width, map.height);
  for (int32_t y = 0; y < map.height; ++y)
    for (int32_t x = 0; x < map.width; ++x) {
      const int32_t sx = std::min(std::max(x + off(rng), 0), map.width - 1);
      const int32_t sy = std::min(std::max(y + off(rng), 0), map.height - 1);
      out.at(x, y) =
          map.cells[static_cast<size_t>(sy) * static_cast<size_t>(map.width) + static_cast<size_t>(sx)];
    }
  return out;
}

}  // namespace topogrid_test

#endif
