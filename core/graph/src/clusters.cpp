// Step 8: clusters of vertex pixels, their centres and zones.
//
// - Step 8 joins vertex pixels at L1 <= cluster_l1, or <= cluster_l1_off_axis off the row and
//   column (the paper's 3 and 4 by default), with a union-find whose pairs come from a window
//   (41 pixels by default) looked up in the sorted vertex pixels by one cursor per row of the
//   window: linear in practice.
#include "internal.h"

namespace topogrid {
namespace graph_detail {
namespace {

// The pixel and its 4-neighbours: the zone of L1 radius 1.
constexpr int8_t l1_dx[5] = {0, -1, 1, 0, 0};
constexpr int8_t l1_dy[5] = {0, 0, 0, -1, 1};

inline uint32_t round_div_u64(uint64_t a, uint64_t n) {
  return static_cast<uint32_t>((2u * a + n) / (2u * n));
}

// Union-find whose parents always have a smaller index than their children.
uint32_t find_root(graph_vertex_pixel* e, uint32_t i) {
  while (e[i].link != i) {
    e[i].link = e[e[i].link].link;  // path halving
    i = e[i].link;
  }
  return i;
}

}  // namespace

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

// Index of the vertex pixel with this key among the first n entries (sorted), or none_id.
template <typename T>
uint32_t builder<T>::find_key(uint32_t k, uint32_t n) const {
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

template <typename T>
void builder<T>::mark_zone(int32_t x, int32_t y) {
  for (int k = 0; k < 5; ++k)
    if (ws_.box().contains(x + l1_dx[k], y + l1_dy[k])) set(x + l1_dx[k], y + l1_dy[k], flag::graph_zone);
}

// Step 8 in its order: the vertex pixels step 7 marked, the unions of those within the clustering
// distance, the clusters' ids, their centres and zones, then the table cluster_at looks up.
template <typename T>
void builder<T>::cluster_vertices() {
  const uint32_t n = collect_vertex_pixels();
  vertex_pixel_count_ = n;
  join_close_pixels(n);
  const uint32_t clusters = number_clusters(n);
  res_.vertex_count = clusters;
  bool shared_key = false;
  const uint32_t total = place_centres(n, clusters, shared_key);
  const graph_vertex_pixel* const e = pools_.vertex_pixels;
  for (uint32_t i = 0; i < n; ++i)
    if (e[i].link != none_id) mark_zone(key_x(e[i].key), key_y(e[i].key));
  unreached_centre_clearances(n, clusters);
  lookup_count_ = total;
  sort_lookup(n, total, shared_key);
  res_.vertex_pixels_used = total;
}

// The pixels with graph_vertex into pools.vertex_pixels, in raster order (so sorted by key), each
// its own parent; returns how many. A pixel the pool has no room for loses the bit.
template <typename T>
uint32_t builder<T>::collect_vertex_pixels() {
  graph_vertex_pixel* e = pools_.vertex_pixels;
  uint32_t n = 0;
  auto collect = [&](int32_t x, int32_t y, cell<T>& c) {
    ++res_.vertex_pixels;
    if (n == pools_.max_vertex_pixels) {
      // not clustered: it stays a plain skeleton pixel
      c.flags = static_cast<flags_t>(c.flags & static_cast<flags_t>(~flag::graph_vertex));
      res_.truncated = true;
      return;
    }
    e[n] = graph_vertex_pixel{key(x, y), n};
    ++n;
  };
  if (vertex_plane_on_) {
    // Step 7's record of its vertex pixels, word by word in raster order (most words are 0): the
    // cells' flags read only for those.
    const uint32_t* const vertices = vertex_plane();
    const uint32_t stride = plane_row_bits_ >> 5;
    const int32_t rows = skeleton_box_.height() + 2 * plane_margin;
    for (int32_t r = 0; r < rows; ++r) {
      const uint32_t* const row = vertices + static_cast<size_t>(r) * stride;
      const int32_t y = skeleton_box_.y0 - plane_margin + r;
      for (uint32_t i = 0; i < stride; ++i) {
        for (uint32_t w = row[i]; w != 0; w &= w - 1u) {
          const uint32_t bit = lowest_set(w);
          const int32_t x = skeleton_box_.x0 - plane_margin + static_cast<int32_t>(32u * i + bit);
          collect(x, y, ws_.at(x, y));
        }
      }
    }
    vertex_plane_on_ = false;  // the edges pool's storage is step 9's from here on
  } else {
    scan_skeleton(0, flag::graph_vertex, flag::graph_vertex, collect);
  }
  return n;
}

// Joins each pixel with the earlier ones (in raster order) in its clustering window. The window's
// vertex pixels of row y + dy are a run of the sorted entries, found from a cursor per row
// offset: the run's first key only grows with i, so each cursor moves n times in all (41
// flag reads and a binary search per hit before; the entries are the pixels with graph_vertex).
template <typename T>
void builder<T>::join_close_pixels(uint32_t n) {
  graph_vertex_pixel* e = pools_.vertex_pixels;
  const int32_t on_axis = static_cast<int32_t>(params_.cluster_l1);
  const int32_t window = static_cast<int32_t>(params_.cluster_l1_off_axis);
  const int32_t last_x = ws_.width() - 1;
  uint32_t cursor[graph_max_cluster_l1 + 1] = {};
  for (uint32_t i = 0; i < n; ++i) {
    const int32_t x = key_x(e[i].key), y = key_y(e[i].key);
    for (int32_t dy = -window; dy <= 0; ++dy) {
      if (y + dy < 0) continue;
      const int32_t ady = -dy;
      const int32_t reach = window - ady;
      const int32_t first_x = x - reach < 0 ? 0 : x - reach;
      const int32_t end_x = dy == 0 ? x - 1 : (x + reach > last_x ? last_x : x + reach);
      if (end_x < first_x) continue;
      uint32_t& j = cursor[ady];
      const uint32_t first_key = key(first_x, y + dy), end_key = key(end_x, y + dy);
      while (j < n && e[j].key < first_key) ++j;
      for (uint32_t k = j; k < n && e[k].key <= end_key; ++k) {
        const int32_t dx = key_x(e[k].key) - x;
        const int32_t adx = dx < 0 ? -dx : dx;
        if ((dx == 0 && ady > on_axis) || (dy == 0 && adx > on_axis)) continue;  // on-axis: L1 <= cluster_l1
        const uint32_t ri = find_root(e, i), rj = find_root(e, k);
        if (ri < rj)
          e[rj].link = ri;
        else if (rj < ri)
          e[ri].link = rj;
      }
    }
  }
}

// Cluster ids in order of each cluster's first pixel, in the entries' links (none_id past the
// vertex pool); returns the number of clusters. Parents are earlier, so after one in-order pass
// every parent is a root, and a root's id is set before its children read it.
template <typename T>
uint32_t builder<T>::number_clusters(uint32_t n) {
  graph_vertex_pixel* e = pools_.vertex_pixels;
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
  return clusters;
}

// The vertices: centre by mean, pixel count, the centre as a vertex pixel of its cluster with its
// zone (an entry after the n pixels), and the clearance at the centre (none_id when the centre
// was not reached). Returns the entries in use; shared_key tells whether a centre lies on another
// cluster's vertex pixel or on another centre (see sort_lookup).
template <typename T>
uint32_t builder<T>::place_centres(uint32_t n, uint32_t clusters, bool& shared_key) {
  graph_vertex_pixel* e = pools_.vertex_pixels;
  for (uint32_t c = 0; c < clusters; ++c) {
    cluster_work& w = work()[c];
    w.sums = coordinate_sums{0, 0};
    w.nearest = nearest_pixel{none_id, 0xFFFFFFFFu};
    w.link = c;
    w.verdict = 0;
    pools_.vertices[c] = graph_vertex{0, 0, 0, 0, 0};
  }
  for (uint32_t i = 0; i < n; ++i) {
    if (e[i].link == none_id) continue;
    coordinate_sums& sums = work()[e[i].link].sums;
    sums.x += key_x(e[i].key);
    sums.y += key_y(e[i].key);
    ++pools_.vertices[e[i].link].pixel_count;
  }
  uint32_t total = n;
  for (uint32_t c = 0; c < clusters; ++c) {
    graph_vertex& v = pools_.vertices[c];
    const coordinate_sums& sums = work()[c].sums;
    const uint64_t sx = static_cast<uint64_t>(sums.x), sy = static_cast<uint64_t>(sums.y);
    v.x_q4 = static_cast<int32_t>(round_div_u64(sx * graph_q4_one, v.pixel_count));
    v.y_q4 = static_cast<int32_t>(round_div_u64(sy * graph_q4_one, v.pixel_count));
    const int32_t cx = static_cast<int32_t>(round_div_u64(sx, v.pixel_count));
    const int32_t cy = static_cast<int32_t>(round_div_u64(sy, v.pixel_count));
    // The centre belongs to its cluster (paper): a vertex pixel with a zone, findable by key.
    if (total < pools_.max_vertex_pixels) {
      if (flags(cx, cy) & flag::graph_vertex) {  // a vertex pixel or an earlier centre
        const uint32_t i = find_key(key(cx, cy), n);
        if (i == none_id || e[i].link != c) shared_key = true;
      }
      e[total++] = graph_vertex_pixel{key(cx, cy), c};
      set(cx, cy, flag::graph_vertex);
      mark_zone(cx, cy);
    } else {
      res_.truncated = true;
    }
    v.clearance2 = (flags(cx, cy) & flag::reached) ? clearance2(cx, cy) : none_id;
  }
  return total;
}

// A centre that was not reached takes the clearance of its cluster's pixel nearest to it.
template <typename T>
void builder<T>::unreached_centre_clearances(uint32_t n, uint32_t clusters) {
  const graph_vertex_pixel* e = pools_.vertex_pixels;
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t c = e[i].link;
    if (c == none_id || pools_.vertices[c].clearance2 != none_id) continue;
    const int32_t ddx = key_x(e[i].key) * int32_t(graph_q4_one) - pools_.vertices[c].x_q4;
    const int32_t ddy = key_y(e[i].key) * int32_t(graph_q4_one) - pools_.vertices[c].y_q4;
    const uint32_t d2 = static_cast<uint32_t>(ddx * ddx + ddy * ddy);
    nearest_pixel& nearest = work()[c].nearest;
    if (d2 < nearest.d2_q4) nearest = nearest_pixel{e[i].key, d2};
  }
  for (uint32_t c = 0; c < clusters; ++c) {
    graph_vertex& v = pools_.vertices[c];
    cluster_work& w = work()[c];
    if (v.clearance2 == none_id) v.clearance2 = clearance2(key_x(w.nearest.key), key_y(w.nearest.key));
    w.edges = first_edges{none_id, none_id};
  }
}

// Sorts cluster_at's entries by key: the first n (the vertex pixels) are in raster order already,
// so only the centres after them are sorted, then merged in from the back, held in the edges pool
// (free in step 8; an edge's a and b take an entry's key and link). Equal keys are then entries
// alike (a centre on one of its own cluster's pixels), in whatever order. When a key is shared by
// two clusters (shared_key), the order sort_by_key gives them decides which one cluster_at finds
// first, so that sort runs on all of them, as it does when the edges pool cannot hold the centres.
template <typename T>
void builder<T>::sort_lookup(uint32_t n, uint32_t total, bool shared_key) {
  graph_vertex_pixel* const e = pools_.vertex_pixels;
  const uint32_t m = total - n;
  if (shared_key || m > pools_.max_edges) {
    sort_by_key(e, total);
    return;
  }
  sort_by_key(e + n, m);
  graph_edge* const held = pools_.edges;
  for (uint32_t j = 0; j < m; ++j) {
    held[j].a = e[n + j].key;
    held[j].b = e[n + j].link;
  }
  uint32_t i = n, j = m, k = total;
  while (j > 0) {
    if (i > 0 && e[i - 1u].key > held[j - 1u].a) {
      e[--k] = e[--i];
    } else {
      --j;
      e[--k] = graph_vertex_pixel{held[j].a, held[j].b};
    }
  }
}

// Cluster of a vertex or zone pixel (zone pixels lie at L1 1 from a vertex pixel or centre).
template <typename T>
uint32_t builder<T>::cluster_at(int32_t x, int32_t y) const {
  for (int k = 0; k < 5; ++k) {
    const int32_t nx = x + l1_dx[k], ny = y + l1_dy[k];
    if (!(flags(nx, ny) & flag::graph_vertex)) continue;
    const uint32_t i = find_key(key(nx, ny), lookup_count_);
    if (i != none_id && pools_.vertex_pixels[i].link != none_id) return pools_.vertex_pixels[i].link;
  }
  return none_id;
}

template void builder<int16_t>::cluster_vertices();
template void builder<int16_t>::mark_zone(int32_t, int32_t);
template uint32_t builder<int16_t>::cluster_at(int32_t, int32_t) const;
template void builder<int8_t>::cluster_vertices();
template void builder<int8_t>::mark_zone(int32_t, int32_t);
template uint32_t builder<int8_t>::cluster_at(int32_t, int32_t) const;

}  // namespace graph_detail
}  // namespace topogrid
