/* Console output through the port API (topogrid_port_write) without a C library: unsigned and
 * signed decimals, and 1/16-pixel fixed point as "12.5625". C99 and C++ alike. */
#ifndef TOPOGRID_EXAMPLE_PRINT_H
#define TOPOGRID_EXAMPLE_PRINT_H
#include <stdint.h>

#include "topogrid/port.h"

static inline void print_u32(uint32_t v) {
  char text[11];
  int i = 10;
  text[i] = '\0';
  do {
    text[--i] = (char)('0' + v % 10u);
    v /= 10u;
  } while (v != 0);
  topogrid_port_write(&text[i]);
}

static inline void print_i32(int32_t v) {
  if (v < 0) {
    topogrid_port_write("-");
    print_u32(0u - (uint32_t)v);
  } else {
    print_u32((uint32_t)v);
  }
}

/* value / 16, printed exactly (1/16 = 0.0625 has four decimals) */
static inline void print_q4(int32_t v) {
  uint32_t frac;
  if (v < 0) {
    topogrid_port_write("-");
    v = -v;
  }
  print_u32((uint32_t)v / 16u);
  frac = ((uint32_t)v % 16u) * 625u; /* 0 .. 9375, in 1/10000 */
  if (frac != 0) {
    char text[6] = {'.', 0, 0, 0, 0, 0};
    int i;
    for (i = 4; i >= 1; --i) {
      text[i] = (char)('0' + frac % 10u);
      frac /= 10u;
    }
    for (i = 4; i > 1 && text[i] == '0'; --i) text[i] = '\0';
    topogrid_port_write(text);
  }
}

/* The graph's lines, in the form the QEMU runs are compared with (run_example.sh):
 *   vertex 3 at 48.5,36 degree 3 clearance^2 52      (centre in pixels, squared px)
 *   edge 0-3 length 20.25 min clearance^2 9          (length in pixels) */
static inline void print_vertex(uint32_t id, int32_t x_q4, int32_t y_q4, uint32_t degree,
                                uint32_t clearance2) {
  topogrid_port_write("vertex ");
  print_u32(id);
  topogrid_port_write(" at ");
  print_q4(x_q4);
  topogrid_port_write(",");
  print_q4(y_q4);
  topogrid_port_write(" degree ");
  print_u32(degree);
  topogrid_port_write(" clearance^2 ");
  print_u32(clearance2);
  topogrid_port_write("\n");
}

static inline void print_edge(uint32_t a, uint32_t b, uint32_t length_q4, uint32_t min_clearance2) {
  topogrid_port_write("edge ");
  print_u32(a);
  topogrid_port_write("-");
  print_u32(b);
  topogrid_port_write(" length ");
  print_q4((int32_t)length_q4);
  topogrid_port_write(" min clearance^2 ");
  print_u32(min_clearance2);
  topogrid_port_write("\n");
}

#endif
