#ifndef TOPOGRID_HOST_ROUTE_RASTER_H
#define TOPOGRID_HOST_ROUTE_RASTER_H
// for_each_touched_pixel (route_graph.h): the pixels whose squares, grown by route_raster_margin
// on each side, a segment meets. Pixel (i, j) covers [i - 1/2, i + 1/2] x [j - 1/2, j + 1/2].
// Column by column: the segment's part inside the grown column gives a range of y, and the
// grown rows that range meets are the column's pixels.
#include <math.h>
#include <stdint.h>

namespace topogrid_host {

constexpr double route_raster_margin = 1e-3;  // px; more than the written coordinates' rounding

// Calls visit(i, j) once for every pixel the segment (x0, y0)-(x1, y1) touches, including
// pixels outside the grid (the caller decides what they hold).
template <typename Visit>
void for_each_touched_pixel(double x0, double y0, double x1, double y1, Visit visit) {
  const double m = route_raster_margin;
  if (x1 < x0) {  // left to right
    double t = x0;
    x0 = x1;
    x1 = t;
    t = y0;
    y0 = y1;
    y1 = t;
  }
  const int32_t first = static_cast<int32_t>(ceil(x0 - 0.5 - m));
  const int32_t last = static_cast<int32_t>(floor(x1 + 0.5 + m));
  const double dx = x1 - x0;
  for (int32_t i = first; i <= last; ++i) {
    // The part of the segment over the grown column [i - 1/2 - m, i + 1/2 + m].
    double lo = 0, hi = 0;
    if (dx <= 0) {
      lo = y0 < y1 ? y0 : y1;
      hi = y0 < y1 ? y1 : y0;
    } else {
      const double xa = fmax(x0, i - 0.5 - m), xb = fmin(x1, i + 0.5 + m);
      if (xa > xb) continue;
      const double ya = y0 + (y1 - y0) * ((xa - x0) / dx), yb = y0 + (y1 - y0) * ((xb - x0) / dx);
      lo = ya < yb ? ya : yb;
      hi = ya < yb ? yb : ya;
    }
    const int32_t j0 = static_cast<int32_t>(ceil(lo - 0.5 - m)), j1 = static_cast<int32_t>(floor(hi + 0.5 + m));
    for (int32_t j = j0; j <= j1; ++j) visit(i, j);
  }
}

}  // namespace topogrid_host

#endif
