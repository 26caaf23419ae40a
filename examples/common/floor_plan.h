/* A small floor plan drawn at run time, so the firmware examples need no map file: a 96 x 72
 * flat of three rooms and a corridor, with doorways, a pillar and a table. Cells use the
 * nav_msgs/OccupancyGrid encoding (0 free, 100 occupied); C99 and C++ alike. */
#ifndef TOPOGRID_EXAMPLE_FLOOR_PLAN_H
#define TOPOGRID_EXAMPLE_FLOOR_PLAN_H
#include <stdint.h>

#define FLOOR_PLAN_W 96
#define FLOOR_PLAN_H 72
#define FLOOR_PLAN_ORIGIN_X 48 /* a free pixel in the corridor: where the robot stands */
#define FLOOR_PLAN_ORIGIN_Y 36

static inline void floor_plan_box(int8_t* cells, int32_t x0, int32_t y0, int32_t x1, int32_t y1,
                                  int8_t value) {
  int32_t x, y;
  for (y = y0; y <= y1; ++y)
    for (x = x0; x <= x1; ++x) cells[y * FLOOR_PLAN_W + x] = value;
}

static inline void floor_plan_draw(int8_t* cells) {
  const int8_t wall = 100, free_cell = 0;
  floor_plan_box(cells, 0, 0, FLOOR_PLAN_W - 1, FLOOR_PLAN_H - 1, wall);
  floor_plan_box(cells, 2, 2, FLOOR_PLAN_W - 3, FLOOR_PLAN_H - 3, free_cell);
  /* the corridor between the rooms above (y < 28) and the room below (y > 44) */
  floor_plan_box(cells, 2, 27, FLOOR_PLAN_W - 3, 28, wall);
  floor_plan_box(cells, 2, 44, FLOOR_PLAN_W - 3, 45, wall);
  floor_plan_box(cells, 46, 2, 47, 27, wall);       /* splits the upper rooms */
  floor_plan_box(cells, 14, 27, 23, 28, free_cell); /* doorways */
  floor_plan_box(cells, 66, 27, 75, 28, free_cell);
  floor_plan_box(cells, 40, 44, 51, 45, free_cell);
  floor_plan_box(cells, 70, 55, 75, 60, wall); /* a pillar in the lower room */
  floor_plan_box(cells, 14, 10, 25, 15, wall); /* a table in the upper left room */
}

#endif
