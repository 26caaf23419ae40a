// Robot mode, before step 6: the passages step 5's M' test cut, joined again (docs/graph.md,
// "Passages the midpoint test cut").
//
// Step 5 keeps a pixel when the jump M to its right or lower neighbour is at least 2D and the
// "average pixel" of the two vectors' seeds (their midpoint) is at least D from an obstacle, M'.
// M' is there to end the GVG's branches into concave corners and bumps of one wall: there the two
// seeds lie on one obstacle and their midpoint on or near it. But the midpoint is a point of the
// straight segment between two seeds, not of the passage: where the two nearest seeds switch from
// one pair of obstacles to another (a door's corner and the hall's wall beyond it, two legs of a
// chair and the wall), the segment can pass close to a third obstacle while the pixel itself has
// clearance 2D or more. M' then fails at one pixel or a few of a branch the robot can drive, and
// the skeleton is cut there: a lost loop, a corridor split into two dead ends.
//
// The pass looks for such cuts from the skeleton's ends only. From an end pixel (tip) it searches,
// breadth first and at most 2D pixels deep, the pixels that step 5 left out only for M': reached,
// with clearance >= D, M >= 2D, M' < D (the same rule, topogrid/edge_rule.h, on the same
// vectors). When such a path reaches an edge pixel that is not near the tip along the skeleton
// (not among the edge pixels a walk of 4D steps from the tip meets), it is a passage: the path's
// pixels become edge pixels for this run. 4D: the shortest loop a robot of radius D can drive
// around an obstacle is 2 pi D long, so a target within 4D of the tip along the skeleton would
// close a loop around nothing; 2D: the longest cut measured on drawn furniture (docs/graph.md). A path that ends nowhere (a corner
// spur that M' shortened: its pixels run into the corner, where clearance falls under D) is left
// out as before, and a path back to the tip's own branch would only close a loop around nothing.
//
// Storage: the queue pool (free until step 6's floods) holds both searches; graph_mark marks what
// they visited and is cleared after each tip; the joined pixels wait in the vertex-pixel pool (free
// until step 8) to be merged into step 6's list. The joined pixels carry flag::edge and bit 3 of the
// flags (unused by the core), and the end of the run takes both away again (unjoin_passages), so
// build_graph leaves the core's bits as it found them. A queue too small for a search gives
// status::truncated, never a wrong join.
//
// The tips are found along step 6's list of the edge pixels (step 6 lists them again when a
// passage was joined), or by a scan of the zone box when the list does not hold them all. A pixel
// the pass joins is never a tip (it has two neighbours that are not next to each other: the path
// before it and after it), so that the list misses it, or a scan meets it or not (it can lie
// further along the row, after its chunk's hits were found: scans/variants.h), finds nothing.
#include "internal.h"
#include "topogrid/edge_rule.h"

namespace topogrid {
namespace graph_detail {
namespace {

// Marks the joined pixels during a run: bit 3, which the core leaves unused (topogrid/codes.h).
constexpr uint8_t passage_bit = 0x08u;

// Which masks of edge neighbours (n8 order, one bit each) make a pixel a tip: none, or one run of
// at most three around the ring (the end of a line one or two pixels wide). 256 bits.
struct tip_table {
  uint32_t bits[8];
  constexpr tip_table() : bits() {
    constexpr int ring[8] = {0, 1, 2, 4, 7, 6, 5, 3};  // NW N NE E SE S SW W, as n8 indices
    for (uint32_t m = 0; m < 256; ++m) {
      uint32_t runs = 0, count = 0;
      for (int i = 0; i < 8; ++i) {
        const bool on = ((m >> ring[i]) & 1u) != 0, before = ((m >> ring[(i + 7) % 8]) & 1u) != 0;
        count += on ? 1u : 0u;
        runs += on && !before ? 1u : 0u;
      }
      if (count == 0 || (runs == 1 && count <= 3)) bits[m >> 5] |= 1u << (m & 31u);
    }
  }
  bool tip(uint32_t mask) const { return ((bits[mask >> 5] >> (mask & 31u)) & 1u) != 0; }
};
constexpr tip_table tips{};

}  // namespace

// The vector of (x, y) as step 5 reads a neighbour's or an average pixel's: none outside the
// zone box or without a vector (core/skeleton/src/edge/edge_cells.h).
template <typename T>
edge_vector builder<T>::rule_vector(int32_t x, int32_t y) const {
  if (!ws_.box().contains(x, y)) return edge_vector{false, 0, 0};
  const cell<T>& c = ws_.at(x, y);
  return edge_vector{c.dx != coord_traits<T>::none, c.dx, c.dy};
}

// A pixel step 5 left out only for M': reached, with a vector, clearance >= D, M >= 2D (to the
// neighbour step 5 follows) and M' < D. The Extended GVG's rules are not read (graph_params has
// no L); docs/graph.md says what that means.
template <typename T>
bool builder<T>::cut_by_midpoint(int32_t x, int32_t y, const edge_limits& lim) const {
  if (!ws_.box().contains(x, y)) return false;
  const cell<T>& c = ws_.at(x, y);
  if ((c.flags & (flag::reached | flag::edge)) != flag::reached || c.dx == coord_traits<T>::none) return false;
  const edge_vector v = edge_vector{true, c.dx, c.dy};
  if (norm2(v.x, v.y) < lim.mp_min2) return false;  // the robot does not fit here
  const edge_vector right = rule_vector(x + 1, y), lower = rule_vector(x, y + 1);
  const uint32_t right2 = jump2(v, right), lower2 = jump2(v, lower);
  const bool along_x = jump_along_x(right2, lower2);
  if ((along_x ? right2 : lower2) < lim.m_min2) return false;
  const edge_vector& n = along_x ? right : lower;
  const int32_t nx = along_x ? x + 1 : x, ny = along_x ? y : y + 1;
  return !passage_clear(rule_vector(seeds_midpoint(x + v.x, nx + n.x), seeds_midpoint(y + v.y, ny + n.y)),
                        lim.mp_min2);
}

// Pushes (x, y) on the queue from entry `from`, marking it; false when the queue is full.
template <typename T>
bool builder<T>::push_passage_item(uint32_t& tail, int32_t x, int32_t y, uint32_t from) {
  if (tail == pools_.max_queue) {
    res_.truncated = true;
    return false;
  }
  set(x, y, flag::graph_mark);
  pools_.queue[tail++] = graph_queue_item{static_cast<uint16_t>(x), static_cast<uint16_t>(y), from};
  note_queue(tail);
  return true;
}

// The pixels cut by M' within 2D of tip (x, y), breadth first from entry 0 (the tip itself, which
// is marked too), each marked and queued up to `tail`; the other pixels it tested are marked too,
// so that each is tested once (all lie next to a queued one, where join_from_tip clears them).
// True when one of them has an edge neighbour that is neither the tip nor next to it, one that may
// lie beyond the cut; false also when the queue is full (then nothing is joined from this tip).
template <typename T>
TOPOGRID_NOINLINE bool builder<T>::search_cut(int32_t x, int32_t y, const edge_limits& lim, uint32_t& tail) {
  const uint32_t half_px = ws_.robot_radius_half_px();
  const uint32_t max_px = half_px < passage_min_px ? passage_min_px : half_px;  // 2D px
  const graph_queue_item* const q = pools_.queue;
  if (!push_passage_item(tail, x, y, none_id)) return false;
  bool beyond = false;
  for (uint32_t begin = 0, end = tail, depth = 0; depth < max_px && begin < end; ++depth, begin = end, end = tail)
    for (uint32_t i = begin; i < end; ++i)
      for (int k = 0; k < 8; ++k) {
        const int32_t nx = q[i].x + n8_dx[k], ny = q[i].y + n8_dy[k];
        if (!ws_.box().contains(nx, ny) || (flags(nx, ny) & (flag::graph_mark | flag::edge))) continue;
        if (!cut_by_midpoint(nx, ny, lim)) {
          set(nx, ny, flag::graph_mark);  // tested: the neighbours of the next pixels skip it
          continue;
        }
        if (!push_passage_item(tail, nx, ny, i)) return false;
        for (int j = 0; j < 8 && !beyond; ++j) {
          const int32_t tx = nx + n8_dx[j], ty = ny + n8_dy[j];
          const int32_t ax = tx > x ? tx - x : x - tx, ay = ty > y ? ty - y : y - ty;
          beyond = (flags(tx, ty) & flag::edge) && (ax > 1 || ay > 1);
        }
      }
  return beyond;
}

// Marks the edge pixels within 4D steps of the tip (entry `tip`), breadth first from it, queued
// after the cut's pixels; false when the queue is full.
template <typename T>
TOPOGRID_NOINLINE bool builder<T>::mark_near_tip(uint32_t tip, uint32_t& tail) {
  const uint32_t near_steps = 2u * ws_.robot_radius_half_px();  // 4D px
  const graph_queue_item* const q = pools_.queue;
  const uint32_t first = tail;
  if (!push_passage_item(tail, q[tip].x, q[tip].y, tip)) return false;
  for (uint32_t begin = first, end = tail, step = 0; step < near_steps && begin < end; ++step, begin = end, end = tail)
    for (uint32_t i = begin; i < end; ++i)
      for (int k = 0; k < 8; ++k) {
        const int32_t nx = q[i].x + n8_dx[k], ny = q[i].y + n8_dy[k];
        if ((flags(nx, ny) & (flag::edge | flag::graph_mark)) == flag::edge && !push_passage_item(tail, nx, ny, i))
          return false;
      }
  return true;
}

// The searches from tip (x, y) (see the top of the file), cheapest first: most tips have no cut
// pixel next to them, and most cuts (corner spurs M' shortened) touch no other edge pixel. Leaves
// graph_mark clear.
template <typename T>
TOPOGRID_NOINLINE void builder<T>::join_from_tip(int32_t x, int32_t y, const edge_limits& lim, uint32_t& joined) {
  bool any = false;
  for (int k = 0; k < 8 && !any; ++k) any = cut_by_midpoint(x + n8_dx[k], y + n8_dy[k], lim);
  if (!any) return;
  const graph_queue_item* const q = pools_.queue;
  uint32_t tail = 0;
  uint32_t found = none_id;
  const bool beyond = search_cut(x, y, lim, tail);
  const uint32_t cut_end = tail;  // entries [1, cut_end): the cut's pixels, breadth first
  if (beyond && mark_near_tip(0, tail))
    for (uint32_t i = 1; i < cut_end && found == none_id; ++i)
      for (int j = 0; j < 8; ++j)
        if ((flags(q[i].x + n8_dx[j], q[i].y + n8_dy[j]) & (flag::edge | flag::graph_mark)) == flag::edge) {
          found = i;  // an edge pixel beyond the cut, not near the tip
          break;
        }
  for (uint32_t i = 0; i < tail; ++i) {
    unset(q[i].x, q[i].y, flag::graph_mark);
    if (i < cut_end)  // and the pixels around the cut's, which search_cut marked as tested
      for (int k = 0; k < 8; ++k) {
        const int32_t nx = q[i].x + n8_dx[k], ny = q[i].y + n8_dy[k];
        if (ws_.box().contains(nx, ny)) unset(nx, ny, flag::graph_mark);
      }
  }
  if (found == none_id) return;
  for (uint32_t i = found; i != 0; i = q[i].parent) {
    set(q[i].x, q[i].y, static_cast<uint8_t>(flag::edge | passage_bit));
    // for add_joined_pixels, in the vertex-pixel pool (free until step 8; too small, step 6
    // lists the edge pixels again)
    if (joined < pools_.max_vertex_pixels) pools_.vertex_pixels[joined] = graph_vertex_pixel{key(q[i].x, q[i].y), 0};
    ++joined;
  }
  ++res_.joined_passages;
}

// Whether the edge pixel at (x, y) is a tip: a tip's neighbours lie within three places of the
// ring, so two opposite ones are never both edge pixels, and along a line the first pair or two
// read rule the pixel out; the others take the table.
template <typename T>
bool builder<T>::passage_tip(const grid_view& v, int32_t x, int32_t y) const {
  const zone_box& b = ws_.box();
  cell<T>* here = v.cells + (ptrdiff_t(y) * v.width + x);
  if (x > b.x0 && x < b.x1 && y > b.y0 && y < b.y1) {
    auto edge = [](const cell<T>& c) { return (c.flags & flag::edge) != 0; };
    const cell<T>* const p = here;
    if (edge(p[-1]) && edge(p[1])) return false;
    if (edge(p[-v.width]) && edge(p[v.width])) return false;
    if (edge(p[-v.width - 1]) && edge(p[v.width + 1])) return false;
    if (edge(p[-v.width + 1]) && edge(p[v.width - 1])) return false;
  }
  uint32_t lo = 0, hi = 0;
  neighbour_words(v, x, y, lo, hi, here);
  return tips.tip(high_bits(edge7(lo), edge7(hi)));
}

// Step 6 calls it after listing the edge pixels: the tips are found along that list when it holds
// them all (in raster order, as a scan of the box would meet them), else by a scan of the zone
// box. True when step 6 must list the edge pixels again (joined pixels that add_joined_pixels
// could not add).
template <typename T>
bool builder<T>::join_passages() {
  // Part of the robot rule: a build without it (features.h) holds none of this file's code.
  if (!has_robot_leaves || params_.leaves != leaf_rule::robot || ws_.robot_radius_half_px() == 0) return false;
  const edge_limits lim = edge_limits_for(ws_.robot_radius_half_px(), 0);
  const grid_view v = view();
  uint32_t joined = 0;
  if (edge_list_complete_) {
    for (uint32_t i = 0, n = edge_list_count_; i < n; ++i) {
      const int32_t x = list_[i].x, y = list_[i].y;
      if (passage_tip(v, x, y)) join_from_tip(x, y, lim, joined);
    }
  } else {
    scan(ws_.box(), 0, flag::edge, flag::edge, [&](int32_t x, int32_t y, cell<T>&) {
      if (passage_tip(v, x, y)) join_from_tip(x, y, lim, joined);
    });
  }
  return joined != 0 && !add_joined_pixels(joined);
}

// What step 6's listing would have made of the joined pixels (vertex_pixels[0, joined), by key):
// the list with them in raster order, the skeleton's box around them, with keep all their keep
// bits. False when they do not fit (the pool, the list): step 6 lists the edge pixels again.
template <typename T>
bool builder<T>::add_joined_pixels(uint32_t joined) {
  if (joined > pools_.max_vertex_pixels || (edge_list_complete_ && edge_list_count_ + joined > list_capacity_))
    return false;
  graph_vertex_pixel* const j = pools_.vertex_pixels;
  sort_by_key(j, joined);
  if (edge_list_complete_) {  // merged from the back: the list's free end takes the shift
    uint32_t a = edge_list_count_, b = joined, w = a + joined;
    while (b > 0) {
      if (a > 0 && key(list_[a - 1].x, list_[a - 1].y) > j[b - 1].key) {
        list_[--w] = list_[--a];
      } else {
        --b;
        list_[--w] = graph_pixel{static_cast<uint16_t>(key_x(j[b].key)), static_cast<uint16_t>(key_y(j[b].key))};
      }
    }
    edge_list_count_ += joined;
  }
  const bool all = params_.keep == keep_mode::all;
  for (uint32_t i = 0; i < joined; ++i) {
    const int32_t x = key_x(j[i].key), y = key_y(j[i].key);
    skeleton_box_ = zone_box{x < skeleton_box_.x0 ? x : skeleton_box_.x0, y < skeleton_box_.y0 ? y : skeleton_box_.y0,
                             x > skeleton_box_.x1 ? x : skeleton_box_.x1, y > skeleton_box_.y1 ? y : skeleton_box_.y1};
    if (all) set(x, y, flag::graph_keep);
  }
  if (all) res_.kept_pixels += joined;
  return true;
}

// The joined pixels become what step 5 left them: not edge pixels (their graph bits stay, like
// every skeleton pixel's).
template <typename T>
void builder<T>::unjoin_passages() {
  if (!has_robot_leaves || res_.joined_passages == 0) return;
  scan_skeleton(0, passage_bit, passage_bit, [](int32_t, int32_t, cell<T>& c) {
    c.flags = static_cast<flags_t>(c.flags & static_cast<flags_t>(~(flag::edge | passage_bit)));
  });
}

template bool builder<int16_t>::join_passages();
template bool builder<int8_t>::join_passages();
template void builder<int16_t>::unjoin_passages();
template void builder<int8_t>::unjoin_passages();

}  // namespace graph_detail
}  // namespace topogrid
