#ifndef TOPOGRID_TESTS_DRAWN_BUILDING_H
#define TOPOGRID_TESTS_DRAWN_BUILDING_H
// The building of the rotation tests (test_graph_drawn.cpp) and of its pictures in
// docs/pictures.md (drawn_building_pgm): rooms, a hall and a dead-end corridor drawn once in plan
// coordinates and rasterised at any angle by plan_pose. Host tests only (float).
#include <stdint.h>

#include <cmath>
#include <vector>

#include "drawn_shapes.h"

namespace topogrid_test {

// A building drawn in units of D from its top-left corner, rotated about the grid's centre: a
// hall 6D wide closed at both ends; room A (18D) around a pillar, one door; room B (14D x 16D)
// with two doors, so a loop through it and the hall; a dead-end corridor 5D wide; room C (20D),
// one door. Doors are 5D wide and walls at least 3D thick, so offsets of D close none of them.
struct building {
  int32_t d;
  double side;          // the grid's side, px: room for any rotation
  plan_point corner;    // the plan's (0, 0), px
  plan_point at(double x, double y) const { return {corner.x + x * d, corner.y + y * d}; }
  void draw(drawn_grid& g, const plan_pose& pose) const {
    auto paint = [&](double x0, double y0, double x1, double y1, int8_t v) {
      plan_rect(g, pose, corner.x + x0 * d, corner.y + y0 * d, corner.x + x1 * d, corner.y + y1 * d, v);
    };
    paint(0, 26, 72, 32, kFree);     // the hall
    paint(0, 0, 18, 18, kFree);      // room A
    paint(7, 7, 11, 11, kWall);      // its pillar
    paint(6.5, 18, 11.5, 26, kFree); // its door
    paint(21, 2, 35, 18, kFree);     // room B
    paint(21, 18, 26, 26, kFree);    // its doors
    paint(30, 18, 35, 26, kFree);
    paint(39, 6, 44, 26, kFree);     // the dead-end corridor
    paint(48, 0, 68, 20, kFree);     // room C
    paint(55.5, 20, 60.5, 26, kFree);
  }
  // Where a robot turns around: the hall's ends and the corridor's, w/2 from the closed end on
  // the axis; room C's centre (the room is its dead end).
  std::vector<plan_point> axis_ends() const { return {at(3, 29), at(69, 29), at(41.5, 8.5)}; }
  plan_point room_c_centre() const { return at(58, 10); }
  bool in_room_c(plan_point plan) const {
    return plan.x >= at(48, 0).x && plan.x <= at(68, 0).x && plan.y >= at(0, 0).y && plan.y <= at(0, 20).y;
  }
  static constexpr uint32_t cycles = 2;  // around the pillar, and through room B's two doors
  plan_point origin() const { return at(36, 29); }
};

inline building make_building(int32_t d) {
  building b;
  b.d = d;
  b.side = std::ceil(86.0 * d);
  b.corner = {b.side / 2 - 36.0 * d, b.side / 2 - 16.0 * d};
  return b;
}

}  // namespace topogrid_test

#endif
