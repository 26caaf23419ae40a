// Step 7: vertex pixels.
//
// - Step 7's contour is the ring of the 16 pixels at Chebyshev distance 2. It is 4-connected,
//   so an 8-connected edge cannot cross it without putting a pixel on it; the crossings are the
//   runs of skeleton pixels along the ring. A pixel is a vertex unless there are exactly two
//   runs: one run is an end, three or more a junction, and zero a lone blob of skeleton (a
//   round room: a place with no passage) or a ring full of skeleton (a wide blob).
#include "internal.h"

namespace topogrid {
namespace graph_detail {
namespace {

// The contour of step 7, in order around the pixel.
constexpr int8_t ring_dx[16] = {-2, -1, 0, 1, 2, 2, 2, 2, 2, 1, 0, -1, -2, -2, -2, -2};
constexpr int8_t ring_dy[16] = {-2, -2, -2, -2, -2, -1, 0, 1, 2, 2, 2, 2, 2, 1, 0, -1};

}  // namespace

// Skeleton bits of the 16 contour pixels (bit k = ring_dx/dy[k]) and of the 8 neighbours
// (bit k = n8_dx/dy[k]). Away from the box border the cells are read by pointer offsets.
template <typename T>
void builder<T>::read_around(int32_t x, int32_t y, const cell<T>& c, uint32_t& ring, uint32_t& n8) const {
  ring = 0;
  n8 = 0;
  const zone_box& b = ws_.box();
  if (x - 2 >= b.x0 && x + 2 <= b.x1 && y - 2 >= b.y0 && y + 2 <= b.y1) {
    // Packed four flag bytes to a word in ring_dx/dy and n8_dx/dy order, then tested four at a
    // time (skeleton7 and high_bits of internal.h): 24 tests per skeleton pixel are the whole of
    // step 7.
    const ptrdiff_t w = ws_.width();
    const cell<T>* r0 = &c - 2 * w;  // row y - 2, then y - 1 .. y + 2
    const cell<T>* r1 = r0 + w;
    const cell<T>* r2 = r1 + w;
    const cell<T>* r3 = r2 + w;
    const cell<T>* r4 = r3 + w;
    auto f = [](const cell<T>& q) { return static_cast<uint32_t>(static_cast<uint8_t>(q.flags)); };
    auto four = [&f](const cell<T>& c0, const cell<T>& c1, const cell<T>& c2, const cell<T>& c3) {
      const uint32_t word = f(c0) | f(c1) << 8 | f(c2) << 16 | f(c3) << 24;
      return high_bits(skeleton7(word));
    };
    ring = four(r0[-2], r0[-1], r0[0], r0[1]) | four(r0[2], r1[2], r2[2], r3[2]) << 4 |
           four(r4[2], r4[1], r4[0], r4[-1]) << 8 | four(r4[-2], r3[-2], r2[-2], r1[-2]) << 12;
    n8 = four(r1[-1], r1[0], r1[1], r2[-1]) | four(r2[1], r3[-1], r3[0], r3[1]) << 4;
    return;
  }
  for (int k = 0; k < 16; ++k)
    if (skeleton(x + ring_dx[k], y + ring_dy[k])) ring |= 1u << k;
  for (int k = 0; k < 8; ++k)
    if (skeleton(x + n8_dx[k], y + n8_dy[k])) n8 |= 1u << k;
}

// The 5x5 block around the pixel at `bit` from the plane (bits of the kept pixels): row y - 2 + r
// in byte r, column x - 2 + c at bit c of it.
template <typename T>
uint64_t builder<T>::plane_block(const uint32_t* plane, ptrdiff_t stride, uint32_t bit) {
  return plane_rows<-2, 5, 5>(plane, stride, bit - 2u);
}

// Step 7's test on such a block: true when the pixel is a vertex by its contour (not exactly two
// runs), and `wide` when it and its kept neighbours are (7 or 8 of them kept). The runs are
// counted by their ends, without ordering the 16 bits around the pixel: along a closed contour
// every run has two ends, so there are two runs exactly when 4 of its 16 steps join a kept and a
// free pixel. The steps are those along rows 0 and 4 (bits 0-3 of bytes 0 and 4 after the xor
// with the block shifted by a column) and down columns 0 and 4 (bits 0 and 4 of bytes 0-3 after
// the xor with the block shifted by a row; one multiplication sums those eight bits into bits
// 28-31, every partial sum staying below 16).
template <typename T>
bool builder<T>::block_vertex(uint64_t block, bool& wide) {
  const uint64_t across = block ^ (block >> 1);
  const uint32_t down = static_cast<uint32_t>(block ^ (block >> 8)) & 0x11111111u;
  const uint32_t steps =
      uint32_t(bit_counts.n[(across & 0x0Fu) | ((across >> 28) & 0xF0u)]) + ((down * 0x11111111u) >> 28);
  // The 8 neighbours: bits 1-3 of bytes 1 and 3, bits 1 and 3 of byte 2. At most one of them free.
  const uint32_t free_neighbours = ~static_cast<uint32_t>(block) & 0x0E0A0E00u;
  wide = (free_neighbours & (free_neighbours - 1u)) == 0;
  return steps != 4u;
}

// Exactly two bits of v set: clearing the lowest set bit twice leaves none, once leaves one.
template <typename T>
bool builder<T>::two_bits(uint32_t v) {
  const uint32_t rest = v & (v - 1u);
  return rest != 0 && (rest & (rest - 1u)) == 0;
}

// At least 7 of the 8 low bits of v set: at most one of them clear.
template <typename T>
bool builder<T>::seven_of_eight(uint32_t v) {
  const uint32_t clear = ~v & 0xFFu;
  return (clear & (clear - 1u)) == 0;
}

template <typename T>
void builder<T>::detect_vertices() {
  constexpr flags_t both = flag::edge | flag::graph_keep;
  // The vertex test of one kept pixel from its contour and neighbours; mark(x, y) sets
  // graph_vertex on a pixel (the vertex plane too, when on).
  auto detect = [&](int32_t x, int32_t y, uint32_t ring, uint32_t n8, auto mark) {
    // Runs of skeleton pixels along the contour = pixels on whose predecessor is off.
    const uint32_t pred = ((ring << 1) | (ring >> 15)) & 0xFFFFu;
    if (!two_bits(ring & ~pred)) mark(x, y);
    if (seven_of_eight(n8)) {  // an edge locally wider than two pixels
      mark(x, y);
      for (int k = 0; k < 8; ++k)
        if (n8 & (1u << k)) mark(x + n8_dx[k], y + n8_dy[k]);
    }
  };
  if (!plane_on_) {
    // Clears step 6's marks on the way.
    scan_skeleton(flag::graph_mark, both, both, [&](int32_t x, int32_t y, cell<T>& c) {
      uint32_t ring = 0, n8 = 0;
      read_around(x, y, c, ring, n8);
      detect(x, y, ring, n8, [this](int32_t vx, int32_t vy) { set(vx, vy, flag::graph_vertex); });
    });
    return;
  }
  // The plane holds the kept pixels (step 6 left it so, and left their cells without the keep
  // bit, which is set here; the floods on the plane set no mark in the cells). The vertex plane,
  // when it fits beside it, records graph_vertex for step 8's collection.
  uint32_t* const vertices = vertex_plane_on_ ? vertex_plane() : nullptr;
  if (vertices != nullptr)
    for (uint32_t i = 0, n = plane_words(); i < n; ++i) vertices[i] = 0;
  auto mark = [&](int32_t x, int32_t y) {
    set(x, y, flag::graph_vertex);
    if (vertices != nullptr) {
      const uint32_t b = plane_bit(x, y);
      vertices[b >> 5] |= 1u << (b & 31u);
    }
  };
  // The fields the loop reads, in locals: its stores to the cells could alias them, and the
  // compiler reloaded them for every pixel.
  const uint32_t* const kept = plane();
  const uint32_t row_bits = plane_row_bits_;
  const ptrdiff_t stride = ptrdiff_t(row_bits >> 5);
  const uint32_t origin_bit = plane_bit(0, 0);  // (x, y)'s bit is origin_bit + y row_bits + x (mod 2^32)
  const grid_view v = view();
  auto visit = [&](const graph_pixel& p) {
    const int32_t x = p.x, y = p.y;
    const uint32_t b = origin_bit + static_cast<uint32_t>(y) * row_bits + static_cast<uint32_t>(x);
    if (!((kept[b >> 5] >> (b & 31u)) & 1u)) return;
    cell<T>& c = v.cells[ptrdiff_t(y) * v.width + x];
    c.flags = static_cast<flags_t>(c.flags | flag::graph_keep);
    const uint64_t block = plane_block(kept, stride, b);
    bool wide = false;
    if (block_vertex(block, wide)) mark(x, y);
    if (wide) {
      mark(x, y);
      for (int k = 0; k < 8; ++k)
        if ((block >> (8 * (2 + n8_dy[k]) + 2 + n8_dx[k])) & 1u) mark(x + n8_dx[k], y + n8_dy[k]);
    }
  };
  for_listed(visit);
  plane_on_ = false;  // the vertex plane stays for step 8's collection
}

template void builder<int16_t>::detect_vertices();
template void builder<int8_t>::detect_vertices();

}  // namespace graph_detail
}  // namespace topogrid
