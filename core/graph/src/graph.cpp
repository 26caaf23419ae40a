// Steps 6-10: from the core's edge pixels to a graph. See graph.h for the contract.
//
// Choices where the paper leaves room (docs/graph.md explains them for users):
// - "Skeleton pixel" = an edge pixel (flag::edge) of the kept component(s) (flag::graph_keep).
// - Step 7's contour is the ring of the 16 pixels at Chebyshev distance 2. It is 4-connected,
//   so an 8-connected edge cannot cross it without putting a pixel on it; the crossings are the
//   runs of skeleton pixels along the ring. A pixel is a vertex unless there are exactly two
//   runs: one run is an end, three or more a junction, and zero a lone blob of skeleton (a
//   round room: a place with no passage) or a ring full of skeleton (a wide blob).
// - Step 8 joins vertex pixels at L1 <= 3, or L1 = 4 off the row and column, with a union-find
//   whose pairs come from a 41-pixel window read in the flags image: linear in practice.
// - Step 9: a segment touches a cluster when one of its pixels is 8-adjacent to a skeleton
//   pixel of the cluster's vertex pixels or zone. Segments touching a single cluster at one end
//   only are pruned and counted. A segment from a cluster back to itself is kept when its chain
//   is a real loop (at least loop_min_chain pixels: a corridor ring around a block met at a
//   single junction), as a triangle through two new vertices; a shorter one (the paper's "edge
//   linking a vertex to itself") is pruned. A segment touching no cluster is a closed ring with
//   no vertex: kept the same way, with a third new vertex at its first pixel, if long enough. A segment touching k >= 3 clusters
//   (the second clustering rule broken) gives k - 1 edges from the first cluster it touches, so
//   that the graph stays connected.
// - Lengths: each chain step counts 16 (straight) or 16*sqrt(2) (diagonal, summed exactly as
//   round(d * 2896 / 128)), plus the straight-line distances from the centre of a to the first
//   pixel and from the last pixel to the centre of b (integer square root), all in 1/16 px.
#include "topogrid/graph.h"

namespace topogrid {
namespace {

constexpr uint32_t none_id = 0xFFFFFFFFu;
// Step 9: a segment from a cluster back to itself is a real loop (kept as a cycle) when its chain
// has at least this many pixels: four clustering radii (3 px), about the smallest ring a robot of
// D >= 2 px can drive around a pillar. Shorter ones are spurs bent back to their own vertex.
constexpr uint32_t loop_min_chain = 12;
constexpr uint8_t graph_bits = flag::graph_vertex | flag::graph_zone | flag::graph_mark | flag::graph_keep;
// A pixel of step 9's segments has edge and graph_keep and none of the others.
constexpr uint8_t segment_bits = flag::edge | flag::graph_keep | flag::graph_vertex | flag::graph_zone | flag::graph_mark;

// The contour of step 7, in order around the pixel.
constexpr int8_t ring_dx[16] = {-2, -1, 0, 1, 2, 2, 2, 2, 2, 1, 0, -1, -2, -2, -2, -2};
constexpr int8_t ring_dy[16] = {-2, -2, -2, -2, -2, -1, 0, 1, 2, 2, 2, 2, 2, 1, 0, -1};
constexpr int8_t n8_dx[8] = {-1, 0, 1, -1, 1, -1, 0, 1};
constexpr int8_t n8_dy[8] = {-1, -1, -1, 0, 0, 1, 1, 1};
// The pixel and its 4-neighbours: the zone of L1 radius 1.
constexpr int8_t l1_dx[5] = {0, -1, 1, 0, 0};
constexpr int8_t l1_dy[5] = {0, 0, 0, -1, 1};

inline uint32_t round_div_u64(uint64_t a, uint64_t n) { return static_cast<uint32_t>((2u * a + n) / (2u * n)); }

inline uint32_t isqrt64(uint64_t v) {
  uint64_t r = 0;
  uint64_t bit = uint64_t(1) << 62;
  while (bit > v) bit >>= 2;
  while (bit != 0) {
    if (v >= r + bit) {
      v -= r + bit;
      r = (r >> 1) + bit;
    } else {
      r >>= 1;
    }
    bit >>= 2;
  }
  return static_cast<uint32_t>(r);
}

// Sorts work entries by key (heapsort: no recursion, no extra storage).
void sort_by_key(graph_vertex_pixel* a, uint32_t n) {
  if (n < 2) return;
  auto sift = [a](uint32_t root, uint32_t end) {
    while (2u * root + 1u < end) {
      uint32_t child = 2u * root + 1u;
      if (child + 1u < end && a[child + 1u].key > a[child].key) ++child;
      if (a[root].key >= a[child].key) return;
      const graph_vertex_pixel t = a[root];
      a[root] = a[child];
      a[child] = t;
      root = child;
    }
  };
  for (uint32_t i = n / 2u; i-- > 0;) sift(i, n);
  for (uint32_t end = n - 1u; end > 0; --end) {
    const graph_vertex_pixel t = a[0];
    a[0] = a[end];
    a[end] = t;
    sift(0, end);
  }
}

// Union-find whose parents always have a smaller index than their children.
uint32_t find_root(graph_vertex_pixel* e, uint32_t i) {
  while (e[i].link != i) {
    e[i].link = e[e[i].link].link;  // path halving
    i = e[i].link;
  }
  return i;
}

template <typename T>
class builder {
 public:
  builder(workspace<T>& ws, const graph_params& params, const graph_pools& pools, graph_result& res)
      : ws_(ws), params_(params), pools_(pools), res_(res) {}

  // Bits 4-7 are cleared as the scans pass (graph_mark is always clear between two runs: the
  // core's step 3 starts from zero flags, and every run ends by clearing it). A run makes one
  // pass over the zone box (step 6) and four over the skeleton's bounding box (steps 7, 8, 9
  // and the final clear of graph_mark).
  void run() {
    keep_components();       // step 6
    detect_vertices();       // step 7
    cluster_vertices();      // step 8
    extract_edges();         // step 9
    finish_graph();          // step 10
    clear_bits(flag::graph_mark);
  }

 private:
  using flags_t = typename coord_traits<T>::flags_type;

  workspace<T>& ws_;
  const graph_params& params_;
  const graph_pools& pools_;
  graph_result& res_;
  uint32_t vertex_pixel_count_ = 0;  // step 7's pixels in pools.vertex_pixels (before centres)
  uint32_t lookup_count_ = 0;        // entries sorted for cluster_at (vertex pixels + centres)
  // The bounding box of all edge pixels (step 6). Every later pass looks only at edge pixels (or
  // clears bits that only edge pixels carry), so it scans this box rather than the whole zone.
  zone_box skeleton_box_ = {0, 0, -1, -1};

  // ---- pixel helpers ----
  uint8_t flags(int32_t x, int32_t y) const { return ws_.flags_at(x, y); }
  void set(int32_t x, int32_t y, uint8_t bits) {
    cell<T>& c = ws_.at(x, y);
    c.flags = static_cast<flags_t>(c.flags | bits);
  }
  void unset(int32_t x, int32_t y, uint8_t bits) {
    cell<T>& c = ws_.at(x, y);
    c.flags = static_cast<flags_t>(c.flags & static_cast<flags_t>(~bits));
  }
  bool skeleton(int32_t x, int32_t y) const {
    return (flags(x, y) & (flag::edge | flag::graph_keep)) == (flag::edge | flag::graph_keep);
  }
  // Flags of the 8 neighbours of (x, y), in n8 order, 0 outside the box: by pointer offsets
  // away from the box border (the flood fills of steps 6 and 9 spend their time here).
  void neighbour_flags(int32_t x, int32_t y, uint8_t out[8]) const {
    const zone_box& b = ws_.box;
    if (x > b.x0 && x < b.x1 && y > b.y0 && y < b.y1) {
      const ptrdiff_t w = ws_.width;
      const cell<T>* p = &ws_.at(x, y);
      for (int k = 0; k < 8; ++k) out[k] = static_cast<uint8_t>(p[n8_dy[k] * w + n8_dx[k]].flags);
      return;
    }
    for (int k = 0; k < 8; ++k) out[k] = flags(x + n8_dx[k], y + n8_dy[k]);
  }
  // A skeleton pixel of step 9's segments: not a vertex pixel, not in a zone, not yet visited.
  static bool is_free_segment(uint8_t f) {
    return (f & segment_bits) == (flag::edge | flag::graph_keep);
  }

  uint32_t clearance2(int32_t x, int32_t y) const {
    const cell<T>& c = ws_.at(x, y);
    if (c.dx == coord_traits<T>::none) return 0;
    const int32_t dx = c.dx;
    const int32_t dy = c.dy;
    return static_cast<uint32_t>(dx * dx + dy * dy);
  }
  uint32_t key(int32_t x, int32_t y) const {
    return static_cast<uint32_t>(y) * static_cast<uint32_t>(ws_.width) + static_cast<uint32_t>(x);
  }
  int32_t key_x(uint32_t k) const { return static_cast<int32_t>(k % static_cast<uint32_t>(ws_.width)); }
  int32_t key_y(uint32_t k) const { return static_cast<int32_t>(k / static_cast<uint32_t>(ws_.width)); }

  // One pass over the zone box, row by row: clears the bits `clear` of every cell, then calls
  // f(x, y, cell) for the cells whose flags masked by `mask` equal `want`. The whole-box passes
  // are most of the module's time on large maps, so the loop is kept tight (row pointers, the
  // test inline, f only for the few cells it selects).
  template <typename F>
  void scan(const zone_box& box, uint8_t clear, uint8_t mask, uint8_t want, F f) {
    const flags_t keep = static_cast<flags_t>(~static_cast<flags_t>(clear));
    const int32_t x0 = box.x0, x1 = box.x1;
    for (int32_t y = box.y0; y <= box.y1; ++y) {
      cell<T>* row = &ws_.at(0, y);
      if (clear != 0) {
        for (int32_t x = x0; x <= x1; ++x) {
          row[x].flags = static_cast<flags_t>(row[x].flags & keep);
          if ((row[x].flags & mask) == want) f(x, y, row[x]);
        }
      } else {
        for (int32_t x = x0; x <= x1; ++x)
          if ((row[x].flags & mask) == want) f(x, y, row[x]);
      }
    }
  }

  void clear_bits(uint8_t bits) {
    scan(skeleton_box_, bits, 0, 1, [](int32_t, int32_t, cell<T>&) {});  // selects no cell
  }

  void note_queue(uint32_t n) {
    if (n > res_.queue_used) res_.queue_used = n;
  }

  // ---- step 6 ----
  struct component {
    uint32_t pixels;
    uint32_t nearest2;
  };

  // Flood fill through 8-connected edge pixels lacking `bit`, setting it. The queue is a ring:
  // it only holds the front of the fill. If the ring is full, the pixels it cannot take stay
  // unmarked (they will look like another component) and the result is marked truncated.
  component fill(int32_t sx, int32_t sy, uint8_t bit) {
    component comp = {0, 0xFFFFFFFFu};
    graph_queue_item* q = pools_.queue;
    const uint32_t cap = pools_.max_queue;
    uint32_t head = 0, size = 0;
    auto push = [&](int32_t x, int32_t y) {
      if (size == cap) {
        res_.truncated = true;
        return;
      }
      set(x, y, bit);
      q[(head + size) % cap] = graph_queue_item{static_cast<uint16_t>(x), static_cast<uint16_t>(y), 0};
      ++size;
      note_queue(size);
    };
    push(sx, sy);
    while (size != 0) {
      const graph_queue_item it = q[head];
      head = (head + 1u) % cap;
      --size;
      ++comp.pixels;
      const int32_t ox = static_cast<int32_t>(it.x) - ws_.origin_x;
      const int32_t oy = static_cast<int32_t>(it.y) - ws_.origin_y;
      const uint32_t d2 = static_cast<uint32_t>(ox * ox + oy * oy);
      if (d2 < comp.nearest2) comp.nearest2 = d2;
      uint8_t around[8];
      neighbour_flags(it.x, it.y, around);
      for (int k = 0; k < 8; ++k)
        if ((around[k] & flag::edge) && !(around[k] & bit)) push(it.x + n8_dx[k], it.y + n8_dy[k]);
    }
    return comp;
  }

  void keep_components() {
    int32_t best_x = -1, best_y = -1;
    component best = {0, 0xFFFFFFFFu};
    const bool all = params_.keep == keep_mode::all;
    // Clears the previous run's vertices, zones and keep bits on the way.
    constexpr uint8_t stale = graph_bits & static_cast<uint8_t>(~flag::graph_mark);
    skeleton_box_ = zone_box{ws_.box.x1 + 1, ws_.box.y1 + 1, ws_.box.x0 - 1, ws_.box.y0 - 1};
    scan(ws_.box, stale, flag::edge, flag::edge, [&](int32_t x, int32_t y, cell<T>& cl) {
      if (x < skeleton_box_.x0) skeleton_box_.x0 = x;
      if (x > skeleton_box_.x1) skeleton_box_.x1 = x;
      if (y < skeleton_box_.y0) skeleton_box_.y0 = y;
      skeleton_box_.y1 = y;
      if (all) {
        cl.flags = static_cast<flags_t>(cl.flags | flag::graph_keep);
        ++res_.kept_pixels;
      }
      if (cl.flags & flag::graph_mark) return;
      const component c = fill(x, y, flag::graph_mark);
      ++res_.skeleton_components;
      const bool better = params_.keep == keep_mode::largest ? c.pixels > best.pixels
                                                             : c.nearest2 < best.nearest2;
      if (best_x < 0 || better) {
        best = c;
        best_x = x;
        best_y = y;
      }
    });
    if (!all && best_x >= 0) res_.kept_pixels = fill(best_x, best_y, flag::graph_keep).pixels;
    // Step 7's pass clears the marks of these fills.
  }

  // ---- step 7 ----
  // Skeleton bits of the 16 contour pixels (bit k = ring_dx/dy[k]) and of the 8 neighbours
  // (bit k = n8_dx/dy[k]). Away from the box border the cells are read by pointer offsets.
  void read_around(int32_t x, int32_t y, const cell<T>& c, uint32_t& ring, uint32_t& n8) const {
    constexpr flags_t both = flag::edge | flag::graph_keep;
    ring = 0;
    n8 = 0;
    const zone_box& b = ws_.box;
    if (x - 2 >= b.x0 && x + 2 <= b.x1 && y - 2 >= b.y0 && y + 2 <= b.y1) {
      const ptrdiff_t w = ws_.width;
      const cell<T>* p = &c;
      for (int k = 0; k < 16; ++k)
        if ((p[ring_dy[k] * w + ring_dx[k]].flags & both) == both) ring |= 1u << k;
      for (int k = 0; k < 8; ++k)
        if ((p[n8_dy[k] * w + n8_dx[k]].flags & both) == both) n8 |= 1u << k;
      return;
    }
    for (int k = 0; k < 16; ++k)
      if (skeleton(x + ring_dx[k], y + ring_dy[k])) ring |= 1u << k;
    for (int k = 0; k < 8; ++k)
      if (skeleton(x + n8_dx[k], y + n8_dy[k])) n8 |= 1u << k;
  }

  static uint32_t popcount16(uint32_t v) {
    uint32_t n = 0;
    for (; v != 0; v &= v - 1u) ++n;
    return n;
  }

  void detect_vertices() {
    constexpr flags_t both = flag::edge | flag::graph_keep;
    // Clears step 6's marks on the way.
    scan(skeleton_box_, flag::graph_mark, both, both, [&](int32_t x, int32_t y, cell<T>& c) {
      uint32_t ring = 0, n8 = 0;
      read_around(x, y, c, ring, n8);
      // Runs of skeleton pixels along the contour = pixels on whose predecessor is off.
      const uint32_t pred = ((ring << 1) | (ring >> 15)) & 0xFFFFu;
      if (popcount16(ring & ~pred) != 2) c.flags = static_cast<flags_t>(c.flags | flag::graph_vertex);
      if (popcount16(n8) >= 7) {  // an edge locally wider than two pixels
        c.flags = static_cast<flags_t>(c.flags | flag::graph_vertex);
        for (int k = 0; k < 8; ++k)
          if (n8 & (1u << k)) set(x + n8_dx[k], y + n8_dy[k], flag::graph_vertex);
      }
    });
  }

  // ---- step 8 ----
  // Index of the vertex pixel with this key among the first n entries (sorted), or none_id.
  uint32_t find_key(uint32_t k, uint32_t n) const {
    uint32_t lo = 0, hi = n;
    const graph_vertex_pixel* e = pools_.vertex_pixels;
    while (lo < hi) {
      const uint32_t mid = lo + (hi - lo) / 2u;
      if (e[mid].key < k)
        lo = mid + 1u;
      else
        hi = mid;
    }
    return (lo < n && e[lo].key == k) ? lo : none_id;
  }

  void mark_zone(int32_t x, int32_t y) {
    for (int k = 0; k < 5; ++k)
      if (ws_.box.contains(x + l1_dx[k], y + l1_dy[k])) set(x + l1_dx[k], y + l1_dy[k], flag::graph_zone);
  }

  void cluster_vertices() {
    graph_vertex_pixel* e = pools_.vertex_pixels;
    uint32_t n = 0;
    // Collect in raster order, so the entries are sorted by key.
    scan(skeleton_box_, 0, flag::graph_vertex, flag::graph_vertex, [&](int32_t x, int32_t y, cell<T>& c) {
      ++res_.vertex_pixels;
      if (n == pools_.max_vertex_pixels) {
        // not clustered: it stays a plain skeleton pixel
        c.flags = static_cast<flags_t>(c.flags & static_cast<flags_t>(~flag::graph_vertex));
        res_.truncated = true;
        return;
      }
      e[n] = graph_vertex_pixel{key(x, y), n};
      ++n;
    });
    vertex_pixel_count_ = n;
    // Join each pixel with the earlier ones (in raster order) in its clustering window.
    for (uint32_t i = 0; i < n; ++i) {
      const int32_t x = key_x(e[i].key), y = key_y(e[i].key);
      for (int32_t dy = -4; dy <= 0; ++dy) {
        const int32_t ady = -dy;
        const int32_t reach = 4 - ady;
        for (int32_t dx = -reach; dx <= (dy == 0 ? -1 : reach); ++dx) {
          const int32_t adx = dx < 0 ? -dx : dx;
          if ((dx == 0 && ady == 4) || (dy == 0 && adx == 4)) continue;  // on-axis: L1 <= 3 only
          if (!(flags(x + dx, y + dy) & flag::graph_vertex)) continue;
          const uint32_t j = find_key(key(x + dx, y + dy), n);
          if (j == none_id) continue;
          const uint32_t ri = find_root(e, i), rj = find_root(e, j);
          if (ri < rj)
            e[rj].link = ri;
          else if (rj < ri)
            e[ri].link = rj;
        }
      }
    }
    // Cluster ids in order of each cluster's first pixel. Parents are earlier, so after one
    // in-order pass every parent is a root, and a root's id is set before its children read it.
    for (uint32_t i = 0; i < n; ++i) e[i].link = e[e[i].link].link;
    uint32_t clusters = 0;
    for (uint32_t i = 0; i < n; ++i) {
      if (e[i].link == i) {
        if (clusters < pools_.max_vertices) {
          e[i].link = clusters++;
        } else {
          e[i].link = none_id;
          res_.truncated = true;
        }
      } else {
        e[i].link = e[e[i].link].link;
      }
    }
    res_.vertex_count = clusters;
    // Centres by mean.
    for (uint32_t c = 0; c < clusters; ++c) {
      pools_.clusters[c] = graph_cluster_work{0, 0, none_id, none_id, c, 0xFFFFFFFFu};
      pools_.vertices[c] = graph_vertex{0, 0, 0, 0, 0};
    }
    for (uint32_t i = 0; i < n; ++i) {
      if (e[i].link == none_id) continue;
      graph_cluster_work& w = pools_.clusters[e[i].link];
      w.sum_x += key_x(e[i].key);
      w.sum_y += key_y(e[i].key);
      ++pools_.vertices[e[i].link].pixel_count;
    }
    uint32_t total = n;
    for (uint32_t c = 0; c < clusters; ++c) {
      graph_vertex& v = pools_.vertices[c];
      const graph_cluster_work& w = pools_.clusters[c];
      const uint64_t sx = static_cast<uint64_t>(w.sum_x), sy = static_cast<uint64_t>(w.sum_y);
      v.x_q4 = static_cast<int32_t>(round_div_u64(sx * graph_q4_one, v.pixel_count));
      v.y_q4 = static_cast<int32_t>(round_div_u64(sy * graph_q4_one, v.pixel_count));
      const int32_t cx = static_cast<int32_t>(round_div_u64(sx, v.pixel_count));
      const int32_t cy = static_cast<int32_t>(round_div_u64(sy, v.pixel_count));
      // The centre belongs to its cluster (paper): a vertex pixel with a zone, findable by key.
      if (total < pools_.max_vertex_pixels) {
        e[total++] = graph_vertex_pixel{key(cx, cy), c};
        set(cx, cy, flag::graph_vertex);
        mark_zone(cx, cy);
      } else {
        res_.truncated = true;
      }
      v.clearance2 = (flags(cx, cy) & flag::reached) ? clearance2(cx, cy) : none_id;
    }
    for (uint32_t i = 0; i < n; ++i)
      if (e[i].link != none_id) mark_zone(key_x(e[i].key), key_y(e[i].key));
    // A centre that was not reached: the clearance of the cluster's pixel nearest to it.
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t c = e[i].link;
      if (c == none_id || pools_.vertices[c].clearance2 != none_id) continue;
      const int32_t ddx = key_x(e[i].key) * 16 - pools_.vertices[c].x_q4;
      const int32_t ddy = key_y(e[i].key) * 16 - pools_.vertices[c].y_q4;
      const uint32_t d2 = static_cast<uint32_t>(ddx * ddx + ddy * ddy);
      graph_cluster_work& w = pools_.clusters[c];
      if (d2 < w.spare) {
        w.spare = d2;
        w.edge1 = e[i].key;  // edge0/edge1 are free until step 10
      }
    }
    for (uint32_t c = 0; c < clusters; ++c) {
      graph_vertex& v = pools_.vertices[c];
      graph_cluster_work& w = pools_.clusters[c];
      if (v.clearance2 == none_id) v.clearance2 = clearance2(key_x(w.edge1), key_y(w.edge1));
      w.edge1 = none_id;
      w.spare = 0;
    }
    lookup_count_ = total;
    sort_by_key(e, total);
    res_.vertex_pixels_used = total;
  }

  // Cluster of a vertex or zone pixel (zone pixels lie at L1 1 from a vertex pixel or centre).
  uint32_t cluster_at(int32_t x, int32_t y) const {
    for (int k = 0; k < 5; ++k) {
      const int32_t nx = x + l1_dx[k], ny = y + l1_dy[k];
      if (!(flags(nx, ny) & flag::graph_vertex)) continue;
      const uint32_t i = find_key(key(nx, ny), lookup_count_);
      if (i != none_id && pools_.vertex_pixels[i].link != none_id) return pools_.vertex_pixels[i].link;
    }
    return none_id;
  }

  // ---- step 9 ----
  static constexpr int max_touched = 8;
  struct touched_set {
    uint32_t ids[max_touched];
    int count = 0;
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
  template <typename F>
  void for_touched(int32_t x, int32_t y, F f) const {
    uint8_t around[8];
    neighbour_flags(x, y, around);
    for (int k = 0; k < 8; ++k) {
      const uint8_t fl = around[k];
      if ((fl & (flag::edge | flag::graph_keep)) != (flag::edge | flag::graph_keep)) continue;
      if (!(fl & (flag::graph_vertex | flag::graph_zone))) continue;
      const int32_t nx = x + n8_dx[k], ny = y + n8_dy[k];
      const uint32_t c = cluster_at(nx, ny);
      if (c != none_id) f(c);
    }
  }
  bool touches(int32_t x, int32_t y, uint32_t cluster) const {
    bool hit = false;
    for_touched(x, y, [&](uint32_t c) { hit = hit || c == cluster; });
    return hit;
  }

  // Breadth-first fill of one segment from the first `sources` items already in the queue
  // (marked, parent = themselves). Returns the segment's size, or none_id if the queue is full.
  template <typename Visit>
  uint32_t grow(uint32_t sources, Visit visit) {
    graph_queue_item* q = pools_.queue;
    uint32_t tail = sources;
    for (uint32_t head = 0; head < tail; ++head) {
      const graph_queue_item it = q[head];
      visit(head);
      uint8_t around[8];
      neighbour_flags(it.x, it.y, around);
      for (int k = 0; k < 8; ++k) {
        if (!is_free_segment(around[k])) continue;
        const int32_t nx = it.x + n8_dx[k], ny = it.y + n8_dy[k];
        if (tail == pools_.max_queue) return none_id;
        set(nx, ny, flag::graph_mark);
        q[tail++] = graph_queue_item{static_cast<uint16_t>(nx), static_cast<uint16_t>(ny), head};
      }
    }
    note_queue(tail);
    return tail;
  }

  void extract_edges() {
    graph_queue_item* q = pools_.queue;
    scan(skeleton_box_, 0, segment_bits, flag::edge | flag::graph_keep, [&](int32_t x, int32_t y, cell<T>&) {
        ++res_.segments;
        // Pass 1: the whole segment and the clusters it touches.
        set(x, y, flag::graph_mark);
        q[0] = graph_queue_item{static_cast<uint16_t>(x), static_cast<uint16_t>(y), 0};
        touched_set touched;
        const uint32_t size = grow(1, [&](uint32_t i) {
          for_touched(q[i].x, q[i].y, [&](uint32_t c) { touched.add(c); });
        });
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
        uint32_t sources = 0;
        for (uint32_t i = 0; i < size; ++i) {
          unset(q[i].x, q[i].y, flag::graph_mark);
          if (touches(q[i].x, q[i].y, a)) q[sources++] = q[i];
        }
        for (uint32_t i = 0; i < sources; ++i) {
          q[i].parent = i;
          set(q[i].x, q[i].y, flag::graph_mark);
        }
        bool done[max_touched] = {};
        grow(sources, [&](uint32_t i) {
          for_touched(q[i].x, q[i].y, [&](uint32_t c) {
            for (int t = 1; t < touched.count; ++t) {
              if (done[t] || touched.ids[t] != c) continue;
              done[t] = true;
              add_edge(a, c, i);
            }
          });
        });
    });
  }

  // The chain of a segment (q[0, size)) that leaves a vertex and comes back to it: from the first
  // pixel with is_end, breadth first, to the last pixel reached with is_end (the farthest along
  // the segment). Pixels with blocked stay marked and out of the fill. Returns the chain's length
  // (its last item in far_end), or 0 when the segment has no end pixel.
  template <typename IsEnd, typename Blocked>
  uint32_t loop_chain(uint32_t size, IsEnd is_end, Blocked blocked, uint32_t& far_end) {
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
    grow(1, [&](uint32_t i) {
      if (is_end(q[i].x, q[i].y)) far_end = i;
    });
    uint32_t count = 1;
    for (uint32_t i = far_end; q[i].parent != i; i = q[i].parent) ++count;
    return count;
  }

  // Turns a loop chain from vertex a back to a into the triangle a - v1 - v2 - a, with two new
  // one-pixel vertices at 1/3 and 2/3 of the chain: the cycle is kept and the graph stays
  // simple (no self-loop, no parallel edges). With new_a, vertex a is made first at that pixel.
  bool split_loop(uint32_t a, uint32_t far_end, uint32_t count, const graph_pixel* new_a) {
    if (count < loop_min_chain) return false;
    const uint32_t vertices = new_a ? 3u : 2u;
    if (pools_.max_vertices - res_.vertex_count < vertices || pools_.max_edges - res_.edge_count < 3u ||
        pools_.max_pixels - res_.pixel_count < count) {
      res_.truncated = true;  // a real loop, but no room for it: left out
      return false;
    }
    if (new_a) a = add_chain_vertex(*new_a);
    const uint32_t first = store_chain(far_end, count);
    const uint32_t cut1 = count / 3u, cut2 = 2u * count / 3u;
    const uint32_t v1 = add_chain_vertex(pools_.pixels[first + cut1]);
    const uint32_t v2 = add_chain_vertex(pools_.pixels[first + cut2]);
    add_stored_edge(a, v1, first, cut1);
    add_stored_edge(v1, v2, first + cut1 + 1u, cut2 - cut1 - 1u);
    add_stored_edge(v2, a, first + cut2 + 1u, count - cut2 - 1u);
    return true;
  }

  // A segment whose ends both touch cluster a. A real loop (a ring corridor around a block met
  // at a single junction) is kept as a triangle; a short one (a spur bent back to its own
  // vertex: the paper's "edge linking a vertex to itself") is left pruned.
  bool keep_loop(uint32_t a, uint32_t size) {
    uint32_t far_end = 0;
    const uint32_t count = loop_chain(
        size, [&](int32_t x, int32_t y) { return touches(x, y, a); }, [](int32_t, int32_t) { return false; }, far_end);
    return split_loop(a, far_end, count, nullptr);
  }

  // A segment touching no cluster: a closed ring with no vertex on it (a round pillar in a round
  // room). Its first pixel s in raster order becomes a vertex with the zone of L1 radius 1, like
  // a one-pixel cluster; the rest is a loop from s back to s.
  bool keep_ring(uint32_t size) {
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
  uint32_t add_chain_vertex(const graph_pixel& p) {
    const uint32_t v = res_.vertex_count++;
    pools_.vertices[v] = graph_vertex{int32_t(p.x) * int32_t(graph_q4_one), int32_t(p.y) * int32_t(graph_q4_one),
                                      clearance2(p.x, p.y), 1, 0};
    pools_.clusters[v] = graph_cluster_work{p.x, p.y, none_id, none_id, v, 0};
    set(p.x, p.y, flag::graph_vertex);
    return v;
  }

  uint32_t centre_gap_q4(uint32_t v, const graph_pixel& p) const {
    const int64_t dx = static_cast<int64_t>(p.x) * 16 - pools_.vertices[v].x_q4;
    const int64_t dy = static_cast<int64_t>(p.y) * 16 - pools_.vertices[v].y_q4;
    return isqrt64(static_cast<uint64_t>(dx * dx + dy * dy));
  }

  // Copies the chain from the queue item `end` back to its source into the pixel pool, source
  // first; `count` is its length (the caller checked the room). Returns its first index.
  uint32_t store_chain(uint32_t end, uint32_t count) {
    const graph_queue_item* q = pools_.queue;
    const uint32_t first = res_.pixel_count;
    uint32_t i = end;
    for (uint32_t k = count; k-- > 0; i = q[i].parent) pools_.pixels[first + k] = graph_pixel{q[i].x, q[i].y};
    res_.pixel_count += count;
    return first;
  }

  // The edge a -> b along pixels[first, first + count), already in the pool and 8-connected.
  void add_stored_edge(uint32_t a, uint32_t b, uint32_t first, uint32_t count) {
    graph_edge& e = pools_.edges[res_.edge_count++];
    e.a = a;
    e.b = b;
    e.first_pixel = first;
    e.pixel_count = count;
    e.min_clearance2 = 0xFFFFFFFFu;
    uint32_t straight = 0, diagonal = 0;
    for (uint32_t k = 0; k < count; ++k) {
      const graph_pixel& p = pools_.pixels[first + k];
      const uint32_t c2 = clearance2(p.x, p.y);
      if (c2 < e.min_clearance2) e.min_clearance2 = c2;
      if (k == 0) continue;
      const graph_pixel& prev = pools_.pixels[first + k - 1u];
      if (prev.x != p.x && prev.y != p.y)
        ++diagonal;
      else
        ++straight;
    }
    const uint64_t chain = uint64_t(straight) * 16u + (uint64_t(diagonal) * 2896u + 64u) / 128u;
    const uint64_t len = chain + centre_gap_q4(a, pools_.pixels[first]) + centre_gap_q4(b, pools_.pixels[first + count - 1u]);
    e.length_q4 = len > 0xFFFFFFFFu ? 0xFFFFFFFFu : static_cast<uint32_t>(len);
  }

  // The chain from the queue item `end` (touching b) back to a source (touching a).
  void add_edge(uint32_t a, uint32_t b, uint32_t end) {
    const graph_queue_item* q = pools_.queue;
    uint32_t count = 1;
    for (uint32_t i = end; q[i].parent != i; i = q[i].parent) ++count;
    if (res_.edge_count == pools_.max_edges || pools_.max_pixels - res_.pixel_count < count) {
      res_.truncated = true;
      return;
    }
    add_stored_edge(a, b, store_chain(end, count), count);
  }

  // ---- step 10 ----
  void count_degrees() {
    for (uint32_t v = 0; v < res_.vertex_count; ++v) {
      pools_.vertices[v].degree = 0;
      pools_.clusters[v].edge0 = pools_.clusters[v].edge1 = none_id;
    }
    for (uint32_t i = 0; i < res_.edge_count; ++i) {
      const graph_edge& e = pools_.edges[i];
      if (e.a == none_id) continue;
      const uint32_t ends[2] = {e.a, e.b};
      for (uint32_t v : ends) {
        graph_cluster_work& w = pools_.clusters[v];
        if (w.edge0 == none_id)
          w.edge0 = i;
        else if (w.edge1 == none_id)
          w.edge1 = i;
        ++pools_.vertices[v].degree;
      }
    }
  }

  // Copies an edge's chain to the pixel pool's free end, oriented to start at vertex `from`.
  void append_chain(const graph_edge& e, uint32_t from) {
    for (uint32_t k = 0; k < e.pixel_count; ++k) {
      const uint32_t src = e.a == from ? e.first_pixel + k : e.first_pixel + e.pixel_count - 1u - k;
      pools_.pixels[res_.pixel_count++] = pools_.pixels[src];
    }
  }

  // Replaces the two edges at degree-2 vertex v (u - v - w, u != w) by one edge u - w.
  bool merge_at(uint32_t v) {
    graph_cluster_work& wv = pools_.clusters[v];
    graph_edge& e1 = pools_.edges[wv.edge0];
    graph_edge& e2 = pools_.edges[wv.edge1];
    const uint32_t u = e1.a == v ? e1.b : e1.a;
    const uint32_t w = e2.a == v ? e2.b : e2.a;
    if (u == w) return false;  // would make a loop u - u: keep the cycle visible
    const uint32_t need = e1.pixel_count + 1u + e2.pixel_count;
    if (pools_.max_pixels - res_.pixel_count < need) {
      res_.truncated = true;
      return false;
    }
    const uint32_t first = res_.pixel_count;
    append_chain(e1, u);
    const graph_vertex& c = pools_.vertices[v];
    pools_.pixels[res_.pixel_count++] =
        graph_pixel{static_cast<uint16_t>((c.x_q4 + 8) / 16), static_cast<uint16_t>((c.y_q4 + 8) / 16)};
    append_chain(e2, v);
    e1.a = u;
    e1.b = w;
    e1.first_pixel = first;
    e1.pixel_count = need;
    e1.length_q4 = e1.length_q4 + e2.length_q4;
    if (e2.min_clearance2 < e1.min_clearance2) e1.min_clearance2 = e2.min_clearance2;
    const uint32_t gone = wv.edge1;
    e2.a = e2.b = none_id;
    graph_cluster_work& ww = pools_.clusters[w];
    if (ww.edge0 == gone) ww.edge0 = wv.edge0;
    if (ww.edge1 == gone) ww.edge1 = wv.edge0;
    pools_.vertices[v].degree = 0;
    wv.link = none_id;  // removed
    return true;
  }

  void merge_degree2() {
    for (uint32_t v = 0; v < res_.vertex_count; ++v) {
      const graph_cluster_work& w = pools_.clusters[v];
      if (pools_.vertices[v].degree != 2 || w.edge1 == none_id) continue;
      if (merge_at(v)) ++res_.merged_vertices;
    }
    // Renumber the vertices that are left, then drop the removed edges.
    uint32_t nv = 0;
    for (uint32_t v = 0; v < res_.vertex_count; ++v) {
      if (pools_.clusters[v].link == none_id) continue;
      pools_.clusters[v].link = nv;
      pools_.vertices[nv] = pools_.vertices[v];
      ++nv;
    }
    uint32_t ne = 0;
    for (uint32_t i = 0; i < res_.edge_count; ++i) {
      graph_edge e = pools_.edges[i];
      if (e.a == none_id) continue;
      e.a = pools_.clusters[e.a].link;
      e.b = pools_.clusters[e.b].link;
      pools_.edges[ne++] = e;
    }
    res_.vertex_count = nv;
    res_.edge_count = ne;
    compact_pixels();
  }

  // Moves the live chains down over the ones merging left behind, in order of position, using
  // the vertex-pixel pool (free after step 9) to sort them. Skipped if that pool is too small.
  void compact_pixels() {
    if (res_.edge_count > pools_.max_vertex_pixels) return;
    graph_vertex_pixel* order = pools_.vertex_pixels;
    for (uint32_t i = 0; i < res_.edge_count; ++i) order[i] = graph_vertex_pixel{pools_.edges[i].first_pixel, i};
    sort_by_key(order, res_.edge_count);
    uint32_t used = 0;
    for (uint32_t k = 0; k < res_.edge_count; ++k) {
      graph_edge& e = pools_.edges[order[k].link];
      for (uint32_t p = 0; p < e.pixel_count; ++p) pools_.pixels[used + p] = pools_.pixels[e.first_pixel + p];
      e.first_pixel = used;
      used += e.pixel_count;
    }
    res_.pixel_count = used;
  }

  void count_components() {
    graph_cluster_work* w = pools_.clusters;
    for (uint32_t v = 0; v < res_.vertex_count; ++v) w[v].link = v;
    auto root = [w](uint32_t v) {
      while (w[v].link != v) {
        w[v].link = w[w[v].link].link;
        v = w[v].link;
      }
      return v;
    };
    uint32_t components = res_.vertex_count;
    for (uint32_t i = 0; i < res_.edge_count; ++i) {
      const uint32_t ra = root(pools_.edges[i].a), rb = root(pools_.edges[i].b);
      if (ra == rb) continue;
      w[ra < rb ? rb : ra].link = ra < rb ? ra : rb;
      --components;
    }
    res_.components = components;
    res_.cycles = res_.edge_count + components - res_.vertex_count;
  }

  void finish_graph() {
    count_degrees();
    if (params_.merge_degree2) {
      merge_degree2();
      count_degrees();
    }
    count_components();
  }
};

}  // namespace

template <typename T>
status build_graph(workspace<T>& ws, const graph_params& params, const graph_pools& pools, graph_result& result) {
  result = graph_result();
  if (ws.cells == nullptr) return status::bad_argument;
  if (pools.vertices == nullptr || pools.edges == nullptr || pools.pixels == nullptr ||
      pools.vertex_pixels == nullptr || pools.clusters == nullptr || pools.queue == nullptr ||
      pools.max_vertices == 0 || pools.max_edges == 0 || pools.max_pixels == 0 ||
      pools.max_vertex_pixels == 0 || pools.max_queue == 0)
    return status::bad_argument;
  if (ws.stage < 5) return status::not_ready;
  builder<T>(ws, params, pools, result).run();
  return result.truncated ? status::truncated : status::ok;
}

template status build_graph<int16_t>(workspace<int16_t>&, const graph_params&, const graph_pools&, graph_result&);
template status build_graph<int8_t>(workspace<int8_t>&, const graph_params&, const graph_pools&, graph_result&);

}  // namespace topogrid
