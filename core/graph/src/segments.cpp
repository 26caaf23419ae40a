// Step 9: the segments of skeleton between clusters, which become the graph's edges.
//
// - Step 9: a segment touches a cluster when one of its pixels is 8-adjacent to a skeleton
//   pixel of the cluster's vertex pixels or zone. Segments touching a single cluster at one end
//   only are pruned and counted. A segment from a cluster back to itself is kept when its chain
//   is a real loop (at least loop_min_chain pixels: a corridor ring around a block met at a
//   single junction), as a triangle through two new vertices; a shorter one (the paper's "edge
//   linking a vertex to itself") is pruned. A segment touching no cluster is a closed ring with
//   no vertex: kept the same way, with a third new vertex at its first pixel, if long enough. A segment
//   touching k >= 3 clusters (the second clustering rule broken) gives k - 1 edges from the first cluster it
//   touches, so that the graph stays connected.
// - Joins: a segment starts next to its cluster's zone, which can lie several pixels from the
//   cluster's centre. So that a drawn edge meets its vertex and edges can be chained, the stored
//   chain is the segment with a straight 8-connected join at each end: the pixels between the
//   vertex's centre pixel and the segment's end pixel (none when they are neighbours already).
// - Lengths: each chain step counts 16 (straight) or 16*sqrt(2) (diagonal, summed exactly as
//   round(d * 2896 / 128)), plus the straight-line distances from the centre of a to the first
//   pixel and from the last pixel to the centre of b (integer square root), all in 1/16 px.
#include "internal.h"

namespace topogrid {
namespace graph_detail {
namespace {

// Pass 1's mark in a queue item's parent: the pixel touches a cluster.
constexpr uint32_t near_bit = 0x80000000u;

// A pixel of step 9's segments has edge and graph_keep and none of the others.
constexpr uint8_t segment_bits =
    flag::edge | flag::graph_keep | flag::graph_vertex | flag::graph_zone | flag::graph_mark;

}  // namespace

// The clusters one segment touches, in the order met (at most graph_params::max_touched).
struct touched_set {
  uint32_t ids[graph_max_touched];
  int count = 0;
  int max_touched = static_cast<int>(graph_max_touched);  // graph_params::max_touched
  bool overflow = false;
  bool has(uint32_t c) const {
    for (int i = 0; i < count; ++i)
      if (ids[i] == c) return true;
    return false;
  }
  void add(uint32_t c) {
    if (has(c)) return;
    if (count == max_touched)
      overflow = true;
    else
      ids[count++] = c;
  }
};

// Calls f(cluster) for every cluster a skeleton neighbour of (x, y) belongs to.
template <typename T>
template <typename F>
void builder<T>::for_touched(int32_t x, int32_t y, F f) const {
  uint32_t lo = 0, hi = 0;
  cell<T>* here = nullptr;
  neighbour_words(view(), x, y, lo, hi, here);
  for_touched(x, y, touch_mask(lo, hi), f);
}

// The same from touch_mask of the neighbours' flags (grow reads them once for both uses).
template <typename T>
template <typename F>
void builder<T>::for_touched(int32_t x, int32_t y, uint32_t m, F f) const {
  for (; m != 0; m &= m - 1u) {
    const int k = lowest_bit(m);
    const int32_t nx = x + n8_dx[k], ny = y + n8_dy[k];
    const uint32_t c = cluster_at(nx, ny);
    if (c != none_id) f(c);
  }
}

template <typename T>
bool builder<T>::touches(int32_t x, int32_t y, uint32_t cluster) const {
  bool hit = false;
  for_touched(x, y, [&](uint32_t c) { hit = hit || c == cluster; });
  return hit;
}

// Step 9's breadth-first fill (grow, internal.h) up to the next item to visit: pops the items in
// order, marks and pushes the segment's free pixels among their neighbours, and stops after an
// item with a neighbour in a vertex or zone (or after every item, with f.every_item), giving its
// index (f.head - 1) and which neighbours those are (touch_mask) in the low byte, and bit 8 set.
// 0 when the fill is done, or when the queue was full (f.full) while pushing the neighbours of an
// item (given first if it is visited).
template <typename T>
TOPOGRID_GRAPH_FILL_STEP uint32_t builder<T>::fill_next(fill_cursor& f) {
  const grid_view v = f.view;
  graph_queue_item* const q = f.queue;
  uint32_t head = f.head, tail = f.tail;
  uint32_t touched = 0;
  bool full = f.full, stop = false;
  while (!stop && !full && head < tail) {
    const graph_queue_item it = q[head];
    uint32_t lo = 0, hi = 0;
    cell<T>* here = nullptr;
    const bool inner = neighbour_words(v, it.x, it.y, lo, hi, here);
    const uint32_t masks = segment_masks(lo, hi);
    touched = masks & 0xFFu;
    stop = touched != 0 || f.every_item;
    const uint32_t item = head++;
    for (uint32_t m = masks >> 8; m != 0; m &= m - 1u) {
      const int k = lowest_bit(m);
      const int32_t nx = it.x + n8_dx[k], ny = it.y + n8_dy[k];
      if (tail == f.capacity) {
        full = true;
        break;
      }
      cell<T>& c = inner ? here[n8_offset_[k]] : v.cells[ptrdiff_t(ny) * v.width + nx];
      c.flags = static_cast<flags_t>(c.flags | flag::graph_mark);
      q[tail++] = graph_queue_item{static_cast<uint16_t>(nx), static_cast<uint16_t>(ny), item};
      // On hosts: if the skeleton runs straight on, the fill will read the three rows around the
      // pixel prefetch_step_px further in k's direction, their cells one column past it (the
      // edge of the 3 x 3 window that is new when the step has an x part). The address is
      // computed as an integer, with no test against the grid's bounds: a prefetch never faults,
      // and the test cost more instructions than the prefetches.
      if (prefetch_cells) {
        const ptrdiff_t ahead_cells = prefetch_step_px * n8_offset_[k] + n8_dx[k];
        const uintptr_t row_bytes = static_cast<uintptr_t>(v.width) * sizeof(cell<T>);
        const uintptr_t p = reinterpret_cast<uintptr_t>(&c) +
                            static_cast<uintptr_t>(ahead_cells * ptrdiff_t(sizeof(cell<T>)));
        // The casts are clang-tidy's performance-no-int-to-ptr: these addresses are only prefetched.
        // NOLINTBEGIN(performance-no-int-to-ptr)
        __builtin_prefetch(reinterpret_cast<const void*>(p - row_bytes));
        __builtin_prefetch(reinterpret_cast<const void*>(p));
        __builtin_prefetch(reinterpret_cast<const void*>(p + row_bytes));
        // NOLINTEND(performance-no-int-to-ptr)
      }
    }
  }
  f.head = head;
  f.tail = tail;
  f.full = full;
  return stop ? 0x100u | touched : 0u;
}

// Each segment once, from its first pixel in raster order.
template <typename T>
void builder<T>::extract_edges() {
  if (list_in_pixel_pool_) edge_list_complete_ = false;  // the chains overwrite it: scan the box
  scan_skeleton(0, segment_bits, flag::edge | flag::graph_keep,
                [this](int32_t x, int32_t y, cell<T>&) { trace_segment(x, y); });
}

// Pass 1 from (x, y), then what the segment becomes by the number of clusters it touches: a ring
// (none), a loop (one), or edges from the first cluster met (pass 2). The passes' own work is in
// fill_segment and pass2_sources, whose frames are gone before the deepest calls of step 9 (the
// stack bound of tests/rules).
template <typename T>
void builder<T>::trace_segment(int32_t x, int32_t y) {
  graph_queue_item* q = pools_.queue;
  ++res_.segments;
  touched_set touched;
  touched.max_touched = static_cast<int>(params_.max_touched);
  // The parent itself stays for the shortcut below when no queue index reaches near_bit.
  const bool parents_kept = pools_.max_queue <= near_bit;
  const uint32_t size = fill_segment(x, y, touched, parents_kept);
  if (size == none_id) {  // larger than the queue: left out (its pixels stay marked)
    res_.truncated = true;
    return;
  }
  if (touched.count == 0) {
    if (keep_ring(size))
      ++res_.loops_kept;
    else
      ++res_.pruned_dangling;
    return;
  }
  if (touched.count == 1 && !touched.overflow) {
    if (keep_loop(touched.ids[0], size))
      ++res_.loops_kept;
    else
      ++res_.pruned_self_loops;
    return;
  }
  if (touched.count > 2 || touched.overflow) ++res_.pruned_multi;
  // Pass 2: again from the pixels touching the first cluster; the first pixel reached that
  // touches another cluster ends the shortest chain to it.
  const uint32_t a = touched.ids[0];
  uint32_t first_source = none_id;
  const uint32_t sources = pass2_sources(a, size, first_source);
  bool done[graph_max_touched] = {};
  auto reach = [&](uint32_t i, uint32_t c) {
    for (int t = 1; t < touched.count; ++t) {
      if (done[t] || touched.ids[t] != c) continue;
      done[t] = true;
      add_edge(a, c, i);
    }
  };
  const grid_view v = view();  // not reloaded after each store to the queue
  auto mark = [v](const graph_queue_item& it) -> flags_t& {
    return v.cells[ptrdiff_t(it.y) * v.width + it.x].flags;
  };
  if (parents_kept && sources == 1 && first_source == 0) {
    // Pass 1's start is the only source: pass 2's fill would repeat pass 1 item for item (the
    // same start, marks and neighbour order), so pass 1's order and tree are its result, and
    // only the pixels that touch a cluster are visited again, in that order. (Most segments:
    // their first pixel in raster order is an end.) The marks go back as pass 2 leaves them.
    for (uint32_t i = 0; i < size; ++i) {
      mark(q[i]) = static_cast<flags_t>(mark(q[i]) | flag::graph_mark);
      const bool near = (q[i].parent & near_bit) != 0;
      q[i].parent &= ~near_bit;  // the chains walk the parents of items before i
      if (near) for_touched(q[i].x, q[i].y, [&](uint32_t c) { reach(i, c); });
    }
    return;
  }
  for (uint32_t i = 0; i < sources; ++i) {
    q[i].parent = i;
    mark(q[i]) = static_cast<flags_t>(mark(q[i]) | flag::graph_mark);
  }
  grow(sources, [&](uint32_t i, uint32_t touching) {
    for_touched(q[i].x, q[i].y, touching, [&](uint32_t c) { reach(i, c); });
  });
}

// Pass 1: the whole segment from (x, y) into the queue and the clusters it touches into
// `touched`; returns its size, or none_id when the queue cannot hold it. A pixel touching no
// cluster cannot be a source of pass 2: the top bit of its parent remembers that, so pass 2
// reads the neighbours of the few that touch one only (the parent itself stays when
// parents_kept).
template <typename T>
uint32_t builder<T>::fill_segment(int32_t x, int32_t y, touched_set& touched, bool parents_kept) {
  graph_queue_item* q = pools_.queue;
  set(x, y, flag::graph_mark);
  q[0] = graph_queue_item{static_cast<uint16_t>(x), static_cast<uint16_t>(y), 0};
  // Without parents_kept every item's parent is rewritten, so every item is visited; with it only
  // those next to a cluster change.
  return grow(
      1,
      [&](uint32_t i, uint32_t touching) {
        bool near = false;
        for_touched(q[i].x, q[i].y, touching, [&](uint32_t c) {
          touched.add(c);
          near = true;
        });
        q[i].parent = (parents_kept ? q[i].parent : 0u) | (near ? near_bit : 0u);
      },
      !parents_kept);
}

// Pass 2's sources: the segment's pixels (q[0, size)) that touch cluster a, moved to the front of
// the queue in order, the marks of all its pixels cleared; returns how many, and in first_source
// the index the first one had.
template <typename T>
uint32_t builder<T>::pass2_sources(uint32_t a, uint32_t size, uint32_t& first_source) {
  graph_queue_item* q = pools_.queue;
  const grid_view v = view();  // not reloaded after each store to the queue
  uint32_t sources = 0;
  for (uint32_t i = 0; i < size; ++i) {
    flags_t& f = v.cells[ptrdiff_t(q[i].y) * v.width + q[i].x].flags;
    f = static_cast<flags_t>(f & static_cast<flags_t>(~flag::graph_mark));
    if ((q[i].parent & near_bit) != 0 && touches(q[i].x, q[i].y, a)) {
      if (sources == 0) first_source = i;
      q[sources++] = q[i];
    }
  }
  return sources;
}

// The chain of a segment (q[0, size)) that leaves a vertex and comes back to it: from the first
// pixel with is_end, breadth first, to the last pixel reached with is_end (the farthest along
// the segment). Pixels with blocked stay marked and out of the fill. Returns the chain's length
// (its last item in far_end), or 0 when the segment has no end pixel.
template <typename T>
template <typename IsEnd, typename Blocked>
uint32_t builder<T>::loop_chain(uint32_t size, IsEnd is_end, Blocked blocked, uint32_t& far_end) {
  graph_queue_item* q = pools_.queue;
  uint32_t start = none_id;
  for (uint32_t i = 0; i < size; ++i) {
    if (blocked(q[i].x, q[i].y)) continue;
    unset(q[i].x, q[i].y, flag::graph_mark);
    if (start == none_id && is_end(q[i].x, q[i].y)) start = i;
  }
  if (start == none_id) return 0;
  q[0] = graph_queue_item{q[start].x, q[start].y, 0};
  set(q[0].x, q[0].y, flag::graph_mark);
  far_end = 0;
  grow(
      1,
      [&](uint32_t i, uint32_t) {
        if (is_end(q[i].x, q[i].y)) far_end = i;
      },
      true);
  uint32_t count = 1;
  for (uint32_t i = far_end; q[i].parent != i; i = q[i].parent) ++count;
  return count;
}

// Turns a loop chain from vertex a back to a into the triangle a - v1 - v2 - a, with two new
// one-pixel vertices at 1/3 and 2/3 of the chain: the cycle is kept and the graph stays
// simple (no self-loop, no parallel edges). With new_a, vertex a is made first at that pixel.
template <typename T>
bool builder<T>::split_loop(uint32_t a, uint32_t far_end, uint32_t count, const graph_pixel* new_a) {
  if (!has_loops || count < params_.loop_min_chain) return false;  // without loops: graph_no_loops
  const uint32_t vertices = new_a ? 3u : 2u;
  if (pools_.max_vertices - res_.vertex_count < vertices || pools_.max_edges - res_.edge_count < 3u) {
    res_.truncated = true;  // a real loop, but no room for it: left out
    return false;
  }
  // Vertex a of a ring is its first pixel, whose zone the chain goes around: joined like a cluster.
  const graph_queue_item* q = pools_.queue;
  uint32_t source = far_end;
  while (q[source].parent != source) source = q[source].parent;
  const graph_pixel start = {q[source].x, q[source].y}, end = {q[far_end].x, q[far_end].y};
  const uint32_t join_start = new_a ? join_count(*new_a, start) : join_count(centre_pixel(a), start);
  const uint32_t join_end = new_a ? join_count(*new_a, end) : join_count(centre_pixel(a), end);
  if (pools_.max_pixels - res_.pixel_count < join_start + count + join_end) {
    res_.truncated = true;
    return false;
  }
  if (new_a) a = add_chain_vertex(*new_a);
  const uint32_t first = res_.pixel_count;
  store_join(centre_pixel(a), start, join_start, true);
  const uint32_t segment = store_chain(far_end, count);
  store_join(centre_pixel(a), end, join_end, false);
  const uint32_t cut1 = segment + count / 3u, cut2 = segment + 2u * count / 3u;
  const uint32_t last = res_.pixel_count;
  const uint32_t v1 = add_chain_vertex(pools_.pixels[cut1]);
  const uint32_t v2 = add_chain_vertex(pools_.pixels[cut2]);
  add_stored_edge(a, v1, first, cut1 - first, segment, count);
  add_stored_edge(v1, v2, cut1 + 1u, cut2 - cut1 - 1u, segment, count);
  add_stored_edge(v2, a, cut2 + 1u, last - cut2 - 1u, segment, count);
  return true;
}

// A segment whose ends both touch cluster a. A real loop (a ring corridor around a block met
// at a single junction) is kept as a triangle; a short one (a spur bent back to its own
// vertex: the paper's "edge linking a vertex to itself") is left pruned.
template <typename T>
bool builder<T>::keep_loop(uint32_t a, uint32_t size) {
  uint32_t far_end = 0;
  const uint32_t count = loop_chain(
      size, [&](int32_t x, int32_t y) { return touches(x, y, a); }, [](int32_t, int32_t) { return false; },
      far_end);
  return split_loop(a, far_end, count, nullptr);
}

// A segment touching no cluster: a closed ring with no vertex on it (a round pillar in a round
// room). Its first pixel s in raster order becomes a vertex with the zone of L1 radius 1, like
// a one-pixel cluster; the rest is a loop from s back to s.
template <typename T>
bool builder<T>::keep_ring(uint32_t size) {
  const graph_queue_item s = pools_.queue[0];
  auto in_zone = [s](int32_t x, int32_t y) {
    const int32_t dx = x - s.x, dy = y - s.y;
    return (dx < 0 ? -dx : dx) + (dy < 0 ? -dy : dy) <= 1;
  };
  auto next_to_zone = [s, in_zone](int32_t x, int32_t y) {  // 8-adjacent to the zone, outside it
    const int32_t dx = x - s.x, dy = y - s.y;
    const int32_t ax = dx < 0 ? -dx : dx, ay = dy < 0 ? -dy : dy;
    return !in_zone(x, y) && ((ax <= 2 && ay <= 1) || (ax <= 1 && ay <= 2));
  };
  uint32_t far_end = 0;
  const uint32_t count = loop_chain(size, next_to_zone, in_zone, far_end);
  const graph_pixel vertex = {s.x, s.y};
  if (!split_loop(none_id, far_end, count, &vertex)) return false;
  mark_zone(s.x, s.y);
  return true;
}

// A vertex made of one chain pixel (step 9's loops): its own cluster of one pixel.
template <typename T>
uint32_t builder<T>::add_chain_vertex(const graph_pixel& p) {
  const uint32_t v = res_.vertex_count++;
  pools_.vertices[v] = graph_vertex{int32_t(p.x) * int32_t(graph_q4_one),
                                    int32_t(p.y) * int32_t(graph_q4_one), clearance2(p.x, p.y), 1, 0};
  cluster_work& w = work()[v];
  w.sums = coordinate_sums{p.x, p.y};
  w.edges = first_edges{none_id, none_id};
  w.link = v;
  w.verdict = 0;
  set(p.x, p.y, flag::graph_vertex);
  return v;
}

// Pixels of the straight join from centre pixel c to the segment's end pixel p, both excluded.
template <typename T>
uint32_t builder<T>::join_count(const graph_pixel& c, const graph_pixel& p) {
  const int32_t dx = int32_t(p.x) - int32_t(c.x), dy = int32_t(p.y) - int32_t(c.y);
  const int32_t ax = dx < 0 ? -dx : dx, ay = dy < 0 ? -dy : dy;
  const int32_t n = ax > ay ? ax : ay;
  return n > 1 ? static_cast<uint32_t>(n - 1) : 0u;
}

// Appends the join's `count` pixels: the line c -> p with the nearest pixel to each of its n
// steps (floor(v + 1/2), so that consecutive pixels stay 8-adjacent), ordered from c to p when
// from_centre, else from p to c. The caller checked the room.
template <typename T>
void builder<T>::store_join(const graph_pixel& c, const graph_pixel& p, uint32_t count, bool from_centre) {
  if (count == 0) return;
  const int32_t n = static_cast<int32_t>(count) + 1;
  const int32_t dx = int32_t(p.x) - int32_t(c.x), dy = int32_t(p.y) - int32_t(c.y);
  auto step = [n](int32_t d, int32_t k) {  // floor((2 k d + n) / 2n)
    const int32_t num = 2 * k * d + n, den = 2 * n;
    return num >= 0 ? num / den : -((-num + den - 1) / den);
  };
  for (int32_t i = 1; i < n; ++i) {
    const int32_t k = from_centre ? i : n - i;
    pools_.pixels[res_.pixel_count++] = graph_pixel{static_cast<uint16_t>(int32_t(c.x) + step(dx, k)),
                                                    static_cast<uint16_t>(int32_t(c.y) + step(dy, k))};
  }
}

template <typename T>
uint32_t builder<T>::centre_gap_q4(uint32_t v, const graph_pixel& p) const {
  const int64_t dx = static_cast<int64_t>(p.x) * graph_q4_one - pools_.vertices[v].x_q4;
  const int64_t dy = static_cast<int64_t>(p.y) * graph_q4_one - pools_.vertices[v].y_q4;
  return isqrt64(static_cast<uint64_t>(dx * dx + dy * dy));
}

// Copies the chain from the queue item `end` back to its source into the pixel pool, source
// first; `count` is its length (the caller checked the room). Returns its first index.
template <typename T>
uint32_t builder<T>::store_chain(uint32_t end, uint32_t count) {
  const graph_queue_item* q = pools_.queue;
  const uint32_t first = res_.pixel_count;
  uint32_t i = end;
  for (uint32_t k = count; k-- > 0; i = q[i].parent) pools_.pixels[first + k] = graph_pixel{q[i].x, q[i].y};
  res_.pixel_count += count;
  return first;
}

// The edge a -> b along pixels[first, first + count), already in the pool and 8-connected, of
// which pixels[segment, segment + segment_count) are the segment's (the rest are joins).
template <typename T>
void builder<T>::add_stored_edge(uint32_t a, uint32_t b, uint32_t first, uint32_t count, uint32_t segment,
                                 uint32_t segment_count) {
  graph_edge& e = pools_.edges[res_.edge_count++];
  e.a = a;
  e.b = b;
  e.first_pixel = first;
  e.pixel_count = count;
  // In locals: a store to the edge (32 bits) could alias the workspace's fields, which the
  // clearance reads would then reload for every pixel.
  const cell<T>* const cells = &ws_.at(0, 0);
  const ptrdiff_t width = ws_.width();
  const graph_pixel* const px = pools_.pixels;
  auto clearance2_at = [cells, width](const graph_pixel& p) {
    return clearance2_of(cells[ptrdiff_t(p.y) * width + p.x]);
  };
  uint32_t min2 = 0xFFFFFFFFu;
  const uint32_t lo = segment > first ? segment : first;
  const uint32_t hi = segment + segment_count < first + count ? segment + segment_count : first + count;
  // No segment pixel in this edge: the joins are all it has.
  const uint32_t from = lo < hi ? lo : first, to = lo < hi ? hi : first + count;
  for (uint32_t k = from; k < to; ++k) {
    const uint32_t c2 = clearance2_at(px[k]);
    if (c2 < min2) min2 = c2;
  }
  e.min_clearance2 = min2;
  uint32_t diagonal = 0;
  for (uint32_t k = first + 1u; k < first + count; ++k)
    if (px[k - 1u].x != px[k].x && px[k - 1u].y != px[k].y) ++diagonal;
  const uint32_t straight = count == 0 ? 0u : count - 1u - diagonal;
  const uint64_t chain = uint64_t(straight) * 16u + (uint64_t(diagonal) * 2896u + 64u) / 128u;
  const uint64_t len =
      chain + centre_gap_q4(a, pools_.pixels[first]) + centre_gap_q4(b, pools_.pixels[first + count - 1u]);
  e.length_q4 = len > 0xFFFFFFFFu ? 0xFFFFFFFFu : static_cast<uint32_t>(len);
}

// The chain from the queue item `end` (touching b) back to a source (touching a).
template <typename T>
void builder<T>::add_edge(uint32_t a, uint32_t b, uint32_t end) {
  const graph_queue_item* q = pools_.queue;
  uint32_t count = 1, source = end;
  for (; q[source].parent != source; source = q[source].parent) ++count;
  const graph_pixel ca = centre_pixel(a), cb = centre_pixel(b);
  const graph_pixel start = {q[source].x, q[source].y}, last = {q[end].x, q[end].y};
  const uint32_t join_a = join_count(ca, start), join_b = join_count(cb, last);
  if (res_.edge_count == pools_.max_edges || pools_.max_pixels - res_.pixel_count < join_a + count + join_b) {
    res_.truncated = true;
    return;
  }
  const uint32_t first = res_.pixel_count;
  store_join(ca, start, join_a, true);
  const uint32_t segment = store_chain(end, count);
  store_join(cb, last, join_b, false);
  add_stored_edge(a, b, first, join_a + count + join_b, segment, count);
}

template void builder<int16_t>::extract_edges();
template void builder<int8_t>::extract_edges();

}  // namespace graph_detail
}  // namespace topogrid
