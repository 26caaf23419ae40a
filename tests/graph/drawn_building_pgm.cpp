// Writes the building of the rotation tests (drawn_building.h) as an 8-bit PGM in map_server's
// colours (254 free, 0 occupied), for the pictures of docs/pictures.md:
//   drawn_building_pgm D_PX DEGREES OUT.pgm [OFFSETS_SEED]
// D_PX: the robot radius the building is drawn for (its units); OFFSETS_SEED > 0 applies the
// paper's offsets of up to D with that seed.
#include <stdio.h>
#include <stdlib.h>

#include "drawn_building.h"

int main(int argc, char** argv) {
  if (argc < 4 || argc > 5) {
    fprintf(stderr, "usage: %s D_PX DEGREES OUT.pgm [OFFSETS_SEED]\n", argv[0]);
    return 2;
  }
  const int32_t d = atoi(argv[1]);
  const double degrees = atof(argv[2]);
  const uint32_t seed = argc == 5 ? static_cast<uint32_t>(atoi(argv[4])) : 0u;
  if (d < 1 || d > 64) {
    fprintf(stderr, "%s: D_PX must be 1..64\n", argv[0]);
    return 2;
  }
  using namespace topogrid_test;
  const building b = make_building(d);
  const int32_t side = static_cast<int32_t>(b.side);
  drawn_grid g(side, side, kWall);
  b.draw(g, plan_pose{{b.side / 2, b.side / 2}, degrees});
  if (seed != 0) g = jittered(g, d, seed);
  FILE* f = fopen(argv[3], "wb");
  if (f == nullptr) {
    perror(argv[3]);
    return 1;
  }
  fprintf(f, "P5\n%d %d\n255\n", static_cast<int>(side), static_cast<int>(side));
  for (int8_t c : g.cells) fputc(c == kFree ? 254 : 0, f);
  return fclose(f) == 0 ? 0 : 1;
}
