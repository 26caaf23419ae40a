// Steps 6-10: from the core's edge pixels to a graph. See graph.h for the contract.
//
// The steps live in their own files, sharing the builder of internal.h: step 6 in components.cpp,
// step 7 in vertices.cpp, step 8 in clusters.cpp, step 9 in segments.cpp; step 10 (degrees,
// merging of degree-2 chains, counts), the robot leaf rule and build_graph, which runs them in
// order, here.
//
// - The robot leaf rule (graph_params::leaves, docs/graph.md "Dead ends"): a dead end is the
//   chain from a degree-1 vertex t (its tip) through degree-2 vertices to its junction j. It is
//   dropped when the tip's clearance disk sticks out of the junction's by less than 2D or by
//   less than half the junction's clearance: reach = |t - j| + clearance(t) - clearance(j) (the
//   straight distance between the centres, not the chain's length: the junction's disk is free
//   space, so a tip disk inside it is in the robot's sight; a noisy chain wiggles), dropped
//   when reach < 2D or 2 reach < clearance(j). The robot at j already covers that place: a corner
//   branch of a room sticks out by 0.41 (clearance(j) - clearance(t)) at a right corner. All
//   the dead ends of the graph are judged against the same graph, then dropped together (so a
//   hall end's two corner spurs go in the same pass and the junction becomes the dead end), and
//   that repeats until no dead end goes. Only dead ends go, so cycles never change; a junction
//   all of whose edges go stays as a lone vertex; a path with two tips is judged from the tip
//   with less clearance, the other end standing for the junction, so one vertex always stays.
//   When nothing more goes, each tip moves along its own chain to its place, where the branch it
//   ends (a corner branch cut off from its junction) leaves the corridor's axis (place_tip), and
//   the passes start again.
// - Fragments (leaf_rule::robot): a graph component whose edges add up to less than 2D (a lone
//   vertex, a piece of a pruned branch) is dropped when the robot can drive from one of its
//   vertices to a component above it (longer, or a fragment with a bigger disk): a flood through
//   8-connected pixels of clearance above D from the vertex's centre pixel, within a window of
//   radius clearance + 8D around it, to a chain pixel of such a component or the disk around one
//   of its vertices from which the robot drives straight to it. A room behind a gap narrower than
//   2D keeps its own component: the gap's pixels have clearance D or less. A fragment with no
//   vertex of clearance above D is dropped too (when a longer component exists): the robot would
//   touch an obstacle wherever it stood on it. The window's two bitmaps (visited, targets) live
//   in the vertex-pixel pool and the flood in the queue, both free in step 10; when they are too
//   small the fragment stays.
// Choices where the paper leaves room are explained at the top of each step's file (docs/graph.md
// explains them for users).
#include "internal.h"
#include "topogrid/detail/variant_levels.h"
#include "topogrid/params.h"

namespace topogrid {
namespace graph_detail {

// Runs the steps in order (the bits each step leaves are described in internal.h).
template <typename T>
void builder<T>::run() {
  keep_components();   // step 6 (in robot mode after the passages step 5's M' cut: passages.cpp)
  detect_vertices();   // step 7
  cluster_vertices();  // step 8
  extract_edges();     // step 9
  finish_graph();      // step 10
  clear_bits(flag::graph_mark);
  unjoin_passages();   // the core's bits as step 5 left them
}

template <typename T>
void builder<T>::count_degrees() {
  for (uint32_t v = 0; v < res_.vertex_count; ++v) {
    pools_.vertices[v].degree = 0;
    work()[v].edges = first_edges{none_id, none_id};
  }
  for (uint32_t i = 0; i < res_.edge_count; ++i) {
    const graph_edge& e = pools_.edges[i];
    if (e.a == none_id) continue;
    const uint32_t ends[2] = {e.a, e.b};
    for (uint32_t v : ends) {
      first_edges& w = work()[v].edges;
      if (w.edge0 == none_id)
        w.edge0 = i;
      else if (w.edge1 == none_id)
        w.edge1 = i;
      ++pools_.vertices[v].degree;
    }
  }
}

// From a degree-1 vertex along its dead end (count_degrees's edge0/edge1) to the first vertex
// whose degree is not 2, which it returns; length_q4 is the dead end's length. With remove, the
// dead end's edges and every vertex on it but the last are marked removed (a = none_id, link =
// none_id). Bounded by the edge count (a chain through degree-2 vertices cannot come back).
template <typename T>
uint32_t builder<T>::walk_dead_end(uint32_t tip, uint32_t& length_q4, bool remove) {
  uint64_t length = 0;
  uint32_t v = tip, e = work()[tip].edges.edge0;
  for (uint32_t steps = 0; steps < res_.edge_count; ++steps) {
    length += pools_.edges[e].length_q4;
    const uint32_t next = other_end(e, v);
    if (remove) {
      work()[v].link = none_id;
      pools_.edges[e].a = pools_.edges[e].b = none_id;
      pools_.edges[e].pixel_count = 0;
    }
    v = next;
    if (pools_.vertices[v].degree != 2) break;
    const first_edges& w = work()[v].edges;
    e = w.edge0 == e ? w.edge1 : w.edge0;
  }
  length_q4 = length > 0xFFFFFFFFu ? 0xFFFFFFFFu : static_cast<uint32_t>(length);
  return v;
}

namespace {

// prune_leaves's verdict bits: the dead end goes in this pass; its tip's place is settled (the
// walk of place_tip stopped on the score before the junction, so its chain up to there, and the
// answer, stay as long as the tip does).
constexpr uint32_t verdict_goes = 1u, verdict_placed = 2u;

// A clearance (squared px) as a distance in 1/16 px: the floor of sqrt(256 c2). place_tip takes
// one per chain pixel it walks, so below 4096 px (c2 < 2^24: 256 c2 fits 32 bits) the root is
// taken in 32-bit words from 2^30 down, not in isqrt64's 64-bit ones from 2^62: on the 32-bit
// targets each step of that loop is one instruction, not two to four. The same root either way.
uint64_t clearance_q4(uint32_t c2) {
  if (c2 >= (1u << 24)) return isqrt64(uint64_t(c2) * graph_q4_one * graph_q4_one);
  uint32_t v = c2 << 8, r = 0, bit = 1u << 30;
  while (bit > v) bit >>= 2;
  for (; bit != 0; bit >>= 2) {
    if (v >= r + bit) {
      v -= r + bit;
      r = (r >> 1) + bit;
    } else {
      r >>= 1;
    }
  }
  return r;
}

}  // namespace

// True when the dead end from `tip` goes (the rule above), on the graph count_degrees saw.
template <typename T>
bool builder<T>::judge_dead_end(uint32_t tip) {
  uint32_t length_q4 = 0;
  const uint32_t j = walk_dead_end(tip, length_q4, false);
  const graph_vertex& t = pools_.vertices[tip];
  const graph_vertex& jv = pools_.vertices[j];
  // How far the tip lies from the junction: straight, not along the chain, because the question is
  // whether the tip's disk lies inside the junction's (and a noisy chain wiggles).
  const int64_t dx = int64_t(t.x_q4) - jv.x_q4, dy = int64_t(t.y_q4) - jv.y_q4;
  const uint64_t distance_q4 = isqrt64(static_cast<uint64_t>(dx * dx + dy * dy));
  // A path with two tips: judged once, from the end with less clearance (ties: the later id).
  if (jv.degree == 1 && (jv.clearance2 < t.clearance2 || (jv.clearance2 == t.clearance2 && j > tip)))
    return false;
  // 2D in 1/16 px: D is robot_radius_half_px / 2 px.
  const uint64_t two_d_q4 = uint64_t(ws_.robot_radius_half_px()) * graph_q4_one;
  const uint64_t out = distance_q4 + clearance_q4(t.clearance2), junction = clearance_q4(jv.clearance2);
  if (out < junction + two_d_q4) return true;  // sticks out by less than 2D
  return 2u * (out - junction) < junction;     // ... or by less than half the junction's clearance
}

// place_tip's cut: the edges from the tip up to best_edge go (link none_id, for drop_removed),
// with the degree-2 vertices between them.
template <typename T>
void builder<T>::drop_chain_before(uint32_t tip, uint32_t best_edge) {
  uint32_t v = tip, e = work()[tip].edges.edge0;
  while (e != best_edge) {
    const uint32_t next = other_end(e, v);
    pools_.edges[e].a = pools_.edges[e].b = none_id;
    pools_.edges[e].pixel_count = 0;
    if (v != tip) work()[v].link = none_id;
    const first_edges& w = work()[next].edges;
    e = w.edge0 == e ? w.edge1 : w.edge0;
    v = next;
  }
  if (v != tip) work()[v].link = none_id;
}

// place_tip's edge `ed` after its cut at the new tip `tip`: the length of what is left of the
// chain (the steps and the far end's gap to its centre) and its narrowest pixel, never below the
// segment's (the far join is not counted, as in step 9).
template <typename T>
void builder<T>::measure_cut_chain(graph_edge& ed, uint32_t tip) {
  uint32_t diagonal = 0, min2 = 0xFFFFFFFFu;
  for (uint32_t k = 0; k < ed.pixel_count; ++k) {
    const graph_pixel& q = pools_.pixels[ed.first_pixel + k];
    const uint32_t c2 = clearance2(q.x, q.y);
    if (c2 < min2) min2 = c2;
    if (k != 0 && q.x != pools_.pixels[ed.first_pixel + k - 1u].x && q.y != pools_.pixels[ed.first_pixel + k - 1u].y)
      ++diagonal;
  }
  if (min2 > ed.min_clearance2) ed.min_clearance2 = min2;
  const uint32_t straight = ed.pixel_count - 1u - diagonal;
  const uint32_t far = ed.a == tip ? ed.b : ed.a;
  const graph_pixel& far_end = pools_.pixels[ed.first_pixel + (ed.a == tip ? ed.pixel_count - 1u : 0u)];
  const int64_t gx = int64_t(far_end.x) * graph_q4_one - pools_.vertices[far].x_q4;
  const int64_t gy = int64_t(far_end.y) * graph_q4_one - pools_.vertices[far].y_q4;
  const uint64_t len = uint64_t(straight) * 16u + (uint64_t(diagonal) * 2896u + 64u) / 128u +
                       isqrt64(static_cast<uint64_t>(gx * gx + gy * gy));
  ed.length_q4 = len > 0xFFFFFFFFu ? 0xFFFFFFFFu : static_cast<uint32_t>(len);
}

// The place of a kept dead end (docs/graph.md "Dead ends on the axis"): the pixel p of its chain,
// from the tip t to the pixel before its junction, with the largest 3 c(p) - |t - p| (c: clearance)
// among those whose disk t's sticks out of by less than the rule's bounds (less than 2D, or less
// than c(p) / 2: the robot at p sees t's place). Along a corridor's axis c is constant and the
// score falls by 1 per pixel; along a corner branch, towards the axis, c grows by sin(theta / 2)
// per pixel at a corner of angle theta (0.71 at a right one) and the score rises: its top is where
// the branch leaves the axis, the place a robot would turn around. The walk stops 2D of score
// below the top seen (2D past the top along an axis), at the junction, or at the other tip.
// Returns true when the tip moved: the edges and degree-2 vertices between the tip and p are
// removed (link none_id, for drop_removed) and the tip becomes p, a vertex of one pixel whose
// edge starts at p.
template <typename T>
bool builder<T>::place_tip(uint32_t tip) {
  const graph_vertex t = pools_.vertices[tip];
  const int64_t tip_q4 = int64_t(clearance_q4(t.clearance2));
  const int64_t two_d_q4 = int64_t(ws_.robot_radius_half_px()) * graph_q4_one;
  const int64_t stop_q4 = two_d_q4;
  int64_t best = 3 * tip_q4, peak = best;
  uint32_t best_edge = none_id, best_k = 0, best_from = none_id;
  bool stopped = false;
  uint32_t v = tip, e = work()[tip].edges.edge0;
  for (uint32_t steps = 0; steps < res_.edge_count; ++steps) {
    const graph_edge& ed = pools_.edges[e];
    const uint32_t next = other_end(e, v);
    const bool forward = ed.a == v;
    bool last = pools_.vertices[next].degree != 2;
    // The last edge's final pixel lies next to the junction: the rule judged that place already.
    const uint32_t n = last && ed.pixel_count != 0 ? ed.pixel_count - 1u : ed.pixel_count;
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t k = forward ? i : ed.pixel_count - 1u - i;
      const graph_pixel& p = pools_.pixels[ed.first_pixel + k];
      const int64_t c = int64_t(clearance_q4(clearance2(p.x, p.y)));
      const int64_t dx = int64_t(p.x) * graph_q4_one - t.x_q4, dy = int64_t(p.y) * graph_q4_one - t.y_q4;
      const uint64_t d2 = static_cast<uint64_t>(dx * dx + dy * dy);
      // d = floor(sqrt(d2)) only where a test needs it: past the top the score falls, and most
      // pixels take the stop test alone, score + stop < peak <=> d >= 3c + stop - peak + 1.
      const int64_t stop_at = 3 * c + stop_q4 - peak + 1;
      if (stop_at <= 0 || d2 >= static_cast<uint64_t>(stop_at) * static_cast<uint64_t>(stop_at)) {
        last = stopped = true;
        break;
      }
      // The score beats the best (best <= peak, so it may beat the peak too) <=> d < 3c - best.
      const int64_t beat = 3 * c - best;
      if (beat <= 0 || d2 >= static_cast<uint64_t>(beat) * static_cast<uint64_t>(beat)) continue;
      const int64_t d = int64_t(isqrt64(d2));
      const int64_t score = 3 * c - d;
      if (score > peak) peak = score;
      const int64_t sticks = d + tip_q4 - c;
      if (sticks < two_d_q4 || 2 * sticks < c) {
        best = score;
        best_edge = e;
        best_k = k;
        best_from = v;
      }
    }
    if (last) break;
    const first_edges& w = work()[next].edges;
    e = w.edge0 == e ? w.edge1 : w.edge0;
    v = next;
  }
  if (best_edge == none_id) {
    if (stopped) work()[tip].verdict |= verdict_placed;
    return false;
  }
  drop_chain_before(tip, best_edge);
  graph_edge& ed = pools_.edges[best_edge];
  if (ed.a == best_from) {
    ed.a = tip;
    ed.first_pixel += best_k;
    ed.pixel_count -= best_k;
  } else {
    ed.b = tip;
    ed.pixel_count = best_k + 1u;
  }
  const graph_pixel p = pools_.pixels[ed.first_pixel + (ed.a == tip ? 0u : ed.pixel_count - 1u)];
  pools_.vertices[tip] = graph_vertex{int32_t(p.x) * int32_t(graph_q4_one), int32_t(p.y) * int32_t(graph_q4_one),
                                      clearance2(p.x, p.y), 1, 1};
  work()[tip].edges = first_edges{best_edge, none_id};
  measure_cut_chain(ed, tip);
  // The other tip of a path walks this chain too: its place is judged again.
  uint32_t length_q4 = 0;
  const uint32_t j = walk_dead_end(tip, length_q4, false);
  if (pools_.vertices[j].degree == 1) work()[j].verdict &= ~verdict_placed;
  return true;
}

template <typename T>
void builder<T>::prune_leaves() {
  if (params_.leaves != leaf_rule::robot || ws_.robot_radius_half_px() == 0) return;
  for (uint32_t v = 0; v < res_.vertex_count; ++v) work()[v].verdict = 0;
  for (;;) {
    count_degrees();
    uint32_t dropped = 0;
    for (uint32_t v = 0; v < res_.vertex_count; ++v) {
      const bool go = pools_.vertices[v].degree == 1 && judge_dead_end(v);
      work()[v].verdict = (work()[v].verdict & verdict_placed) | (go ? verdict_goes : 0u);
    }
    for (uint32_t v = 0; v < res_.vertex_count; ++v) {
      if ((work()[v].verdict & verdict_goes) == 0) continue;
      work()[v].verdict = 0;
      uint32_t length_q4 = 0;
      walk_dead_end(v, length_q4, true);
      ++dropped;
    }
    if (dropped != 0) {
      res_.pruned_leaves += dropped;
      drop_removed();
      continue;
    }
    // Nothing left to drop: each dead end to its place; a moved tip is judged again.
    uint32_t moved = 0;
    for (uint32_t v = 0; v < res_.vertex_count; ++v)
      if (pools_.vertices[v].degree == 1 && work()[v].link != none_id && (work()[v].verdict & verdict_placed) == 0 &&
          place_tip(v))
        ++moved;
    if (moved == 0) return;
    drop_removed();
  }
}

// Union-find root of v over the edges (component.parent, set by drop_fragments).
template <typename T>
uint32_t builder<T>::component_root(uint32_t v) {
  cluster_work* w = work();
  while (static_cast<uint32_t>(w[v].component.parent) != v) {
    w[v].component.parent = w[static_cast<uint32_t>(w[v].component.parent)].component.parent;
    v = static_cast<uint32_t>(w[v].component.parent);
  }
  return v;
}

template <typename T>
void builder<T>::drop_fragments() {
  if (params_.leaves != leaf_rule::robot || ws_.robot_radius_half_px() == 0) return;
  cluster_work* w = work();
  const uint64_t two_d_q4 = uint64_t(ws_.robot_radius_half_px()) * graph_q4_one;
  // component: parent, then root, and the root's total edge length (q4); verdict: drop the root.
  // peak: at the root, the largest clearance of the component's vertices.
  for (uint32_t v = 0; v < res_.vertex_count; ++v) {
    w[v].component = component_length{v, 0};
    w[v].peak = component_peak{0, 0};
    w[v].verdict = 0;
  }
  for (uint32_t i = 0; i < res_.edge_count; ++i) {
    const uint32_t ra = component_root(pools_.edges[i].a), rb = component_root(pools_.edges[i].b);
    if (ra != rb) w[ra < rb ? rb : ra].component.parent = ra < rb ? ra : rb;
  }
  for (uint32_t v = 0; v < res_.vertex_count; ++v) {
    const uint32_t root = component_root(v);
    w[v].component.parent = root;
    if (pools_.vertices[v].clearance2 > w[root].peak.clearance2) w[root].peak.clearance2 = pools_.vertices[v].clearance2;
  }
  for (uint32_t i = 0; i < res_.edge_count; ++i)
    w[w[pools_.edges[i].a].component.parent].component.length_q4 += pools_.edges[i].length_q4;
  auto fragment = [&](uint32_t v) { return w[w[v].component.parent].component.length_q4 < two_d_q4; };
  // A fragment none of whose vertices has a clearance above D is no place for the robot, which
  // would touch an obstacle wherever it stood on it (the flood below crosses no such pixel): it
  // goes when the graph has a longer component, so that the graph never ends empty.
  const uint64_t half2 = uint64_t(ws_.robot_radius_half_px()) * ws_.robot_radius_half_px();
  bool longer = false;
  for (uint32_t v = 0; v < res_.vertex_count && !longer; ++v) longer = !fragment(v);
  auto touching = [&](uint32_t root) { return 4u * uint64_t(w[root].peak.clearance2) <= half2; };
  bool any = false;
  for (uint32_t p = 0; p < res_.vertex_count; ++p) {
    const uint32_t root = static_cast<uint32_t>(w[p].component.parent);
    if (!fragment(p) || w[root].verdict != 0) continue;
    if ((longer && touching(root)) || reaches_longer_component(p, root)) {
      w[root].verdict = 1;
      ++res_.dropped_fragments;
      any = true;
    }
  }
  if (!any) return;
  for (uint32_t v = 0; v < res_.vertex_count; ++v)
    if (w[static_cast<uint32_t>(w[v].component.parent)].verdict != 0) w[v].link = none_id;
  for (uint32_t i = 0; i < res_.edge_count; ++i) {
    graph_edge& e = pools_.edges[i];
    if (w[e.a].link == none_id) {
      e.a = e.b = none_id;
      e.pixel_count = 0;
    }
  }
  drop_removed();
}

// The window of reaches_longer_component: two bitmaps of side x side pixels from (x0, y0),
// visited = words [0, words), targets = [words, 2 words), in the vertex-pixel pool (two uint32_t
// words per entry). Word k is one of the two words of entry k / 2 (read as words, never through
// a pointer that walks past one member).
struct fragment_window {
  graph_vertex_pixel* entries;
  uint32_t words;
  int32_t x0, y0, side;
  uint32_t& word(uint32_t k) const {
    graph_vertex_pixel& e = entries[k / 2u];
    return (k & 1u) ? e.link : e.key;
  }
  bool index(int32_t x, int32_t y, uint32_t& i) const {
    if (x < x0 || y < y0 || x >= x0 + side || y >= y0 + side) return false;
    i = static_cast<uint32_t>(y - y0) * static_cast<uint32_t>(side) + static_cast<uint32_t>(x - x0);
    return true;
  }
  void set(uint32_t first_word, uint32_t i) const { word(first_word + i / 32u) |= 1u << (i % 32u); }
  bool has(uint32_t first_word, uint32_t i) const { return ((word(first_word + i / 32u) >> (i % 32u)) & 1u) != 0; }
};

// The flood of drop_fragments from vertex p of the fragment `root` (component: roots, lengths and
// peaks, as set there).
template <typename T>
bool builder<T>::reaches_longer_component(uint32_t p, uint32_t root) {
  const graph_pixel c = centre_pixel(p);
  // The flood crosses pixels of clearance above D: D^2 < clearance2, in half pixels half_px^2 <
  // 4 clearance2. At a clearance of exactly D the robot touches the obstacle: the middle of a door
  // whose jambs are 2D apart, which step 5 blocks (M = 2D - 1), and the flood does not pass there
  // either. It starts at the vertex, where the robot may touch (clearance D or more).
  const uint64_t half2 = uint64_t(ws_.robot_radius_half_px()) * ws_.robot_radius_half_px();
  auto occupiable = [&](int32_t x, int32_t y) {
    return ws_.box().contains(x, y) && (flags(x, y) & flag::reached) &&
           half2 < 4u * uint64_t(clearance2(x, y));
  };
  if (!ws_.box().contains(c.x, c.y) || !(flags(c.x, c.y) & flag::reached) ||
      half2 > 4u * uint64_t(clearance2(c.x, c.y)))
    return false;
  const int32_t radius =
      static_cast<int32_t>(isqrt64(pools_.vertices[p].clearance2) + 4u * ws_.robot_radius_half_px() + 1u);
  const int32_t side = 2 * radius + 1;
  const uint32_t bits = static_cast<uint32_t>(side) * static_cast<uint32_t>(side);
  const uint32_t words = (bits + 31u) / 32u;
  if (words > pools_.max_vertex_pixels) return false;  // two uint32_t words per entry: room for both
  if (words > res_.vertex_pixels_used) res_.vertex_pixels_used = words;  // pools sized as reported suffice
  const int32_t x0 = int32_t(c.x) - radius, y0 = int32_t(c.y) - radius;
  const fragment_window win = {pools_.vertex_pixels, words, x0, y0, side};
  for (uint32_t k = 0; k < 2u * words; ++k) win.word(k) = 0;
  if (!mark_fragment_targets(win, c, radius, root)) return false;
  graph_queue_item* q = pools_.queue;
  uint32_t tail = 0;
  uint32_t i0 = 0;
  win.index(c.x, c.y, i0);
  win.set(0, i0);
  q[tail++] = graph_queue_item{c.x, c.y, 0};
  for (uint32_t head = 0; head < tail; ++head) {
    const graph_queue_item it = q[head];
    uint32_t i = 0;
    win.index(it.x, it.y, i);
    if (win.has(words, i)) return true;
    for (int k = 0; k < 8; ++k) {
      const int32_t nx = it.x + n8_dx[k], ny = it.y + n8_dy[k];
      uint32_t j = 0;
      if (!win.index(nx, ny, j) || win.has(0, j) || !occupiable(nx, ny)) continue;
      if (tail == pools_.max_queue) return false;
      win.set(0, j);
      q[tail++] = graph_queue_item{static_cast<uint16_t>(nx), static_cast<uint16_t>(ny), head};
      note_queue(tail);
    }
  }
  return false;
}

// The targets of the flood from centre pixel c of a vertex of the fragment `root`: inside the
// window, the chain pixels of the components above the fragment (longer ones; among fragments,
// the larger peak clearance, then the smaller root) and, around each of their vertices, the
// disk of radius c(v) - D - 1 px (rounded down): from any pixel of it the robot drives straight
// to v touching nothing (every point within c(v) - D - 1 of v has clearance above D). Along a jagged wall a piece of a corner branch
// can lie far from what is left of its room's graph (the room's centre vertex, say, clearance
// 10D, with the branches that led to it dropped as dead ends), but never far from that vertex's
// disk. False when there is no target.
template <typename T>
bool builder<T>::mark_fragment_targets(const fragment_window& win, const graph_pixel& c, int32_t radius,
                                       uint32_t root) {
  const cluster_work* w = work();
  const uint64_t two_d_q4 = uint64_t(ws_.robot_radius_half_px()) * graph_q4_one;
  const uint32_t d_px = (ws_.robot_radius_half_px() + 1u) / 2u + 1u;  // D + 1 px, rounded up
  auto above = [&](uint32_t v) {
    const uint32_t r = static_cast<uint32_t>(w[v].component.parent);
    if (w[r].component.length_q4 >= two_d_q4) return true;
    if (r == root) return false;
    const uint32_t peak = w[r].peak.clearance2, own = w[root].peak.clearance2;
    return peak > own || (peak == own && r < root);
  };
  bool any_target = false;
  for (uint32_t v = 0; v < res_.vertex_count; ++v) {
    if (!above(v)) continue;
    const graph_pixel q = centre_pixel(v);
    const uint32_t c_px = isqrt64(pools_.vertices[v].clearance2);
    const int32_t r = c_px > d_px ? static_cast<int32_t>(c_px - d_px) : 0;
    const int32_t dx0 = int32_t(q.x) - int32_t(c.x), dy0 = int32_t(q.y) - int32_t(c.y);
    if (dx0 > radius + r || -dx0 > radius + r || dy0 > radius + r || -dy0 > radius + r) continue;
    for (int32_t dy = -r; dy <= r; ++dy) {
      const int32_t half = static_cast<int32_t>(isqrt64(uint64_t(int64_t(r) * r - int64_t(dy) * dy)));
      for (int32_t dx = -half; dx <= half; ++dx) {
        uint32_t i = 0;
        if (!win.index(int32_t(q.x) + dx, int32_t(q.y) + dy, i)) continue;
        win.set(win.words, i);
        any_target = true;
      }
    }
  }
  for (uint32_t e = 0; e < res_.edge_count; ++e) {
    const graph_edge& ed = pools_.edges[e];
    if (!above(ed.a)) continue;
    // Its pixels lie within its length of a's centre: skip an edge that cannot reach the window.
    const int64_t ax = pools_.vertices[ed.a].x_q4 - int64_t(c.x) * graph_q4_one;
    const int64_t ay = pools_.vertices[ed.a].y_q4 - int64_t(c.y) * graph_q4_one;
    const int64_t span = int64_t(ed.length_q4) + 2 * int64_t(radius + 2) * int64_t(graph_q4_one);
    if (ax * ax + ay * ay > span * span) continue;
    for (uint32_t k = 0; k < ed.pixel_count; ++k) {
      uint32_t i = 0;
      const graph_pixel& q = pools_.pixels[ed.first_pixel + k];
      if (!win.index(q.x, q.y, i)) continue;
      win.set(win.words, i);
      any_target = true;
    }
  }
  return any_target;
}

// Renumbers the vertices left (those whose link is not none_id) and drops the removed edges
// (a == none_id), keeping both in order.
template <typename T>
void builder<T>::drop_removed() {
  uint32_t nv = 0;
  for (uint32_t v = 0; v < res_.vertex_count; ++v) {
    if (work()[v].link == none_id) continue;
    work()[v].link = nv;
    pools_.vertices[nv] = pools_.vertices[v];
    work()[nv].verdict = work()[v].verdict;  // prune_leaves's settled places follow their tips
    ++nv;
  }
  uint32_t ne = 0;
  for (uint32_t i = 0; i < res_.edge_count; ++i) {
    graph_edge e = pools_.edges[i];
    if (e.a == none_id) continue;
    e.a = work()[e.a].link;
    e.b = work()[e.b].link;
    pools_.edges[ne++] = e;
  }
  for (uint32_t v = 0; v < nv; ++v) work()[v].link = v;
  res_.vertex_count = nv;
  res_.edge_count = ne;
}

// Copies an edge's chain to the pixel pool's free end, oriented to start at vertex `from`.
template <typename T>
void builder<T>::append_chain(const graph_edge& e, uint32_t from) {
  for (uint32_t k = 0; k < e.pixel_count; ++k) {
    const uint32_t src = e.a == from ? e.first_pixel + k : e.first_pixel + e.pixel_count - 1u - k;
    pools_.pixels[res_.pixel_count++] = pools_.pixels[src];
  }
}

// Replaces the two edges at degree-2 vertex v (u - v - w, u != w) by one edge u - w.
template <typename T>
bool builder<T>::merge_at(uint32_t v) {
  cluster_work& wv = work()[v];
  graph_edge& e1 = pools_.edges[wv.edges.edge0];
  graph_edge& e2 = pools_.edges[wv.edges.edge1];
  const uint32_t u = e1.a == v ? e1.b : e1.a;
  const uint32_t w = e2.a == v ? e2.b : e2.a;
  if (u == w) return false;  // would make a loop u - u: keep the cycle visible
  const uint32_t need = e1.pixel_count + 1u + e2.pixel_count;
  if (pools_.max_pixels - res_.pixel_count < need) compact_pixels();  // reuse the merged chains' room
  if (pools_.max_pixels - res_.pixel_count < need) {
    res_.truncated = true;
    return false;
  }
  const uint32_t first = res_.pixel_count;
  append_chain(e1, u);
  pools_.pixels[res_.pixel_count++] = centre_pixel(v);
  append_chain(e2, v);
  if (res_.pixel_count > res_.pixels_used) res_.pixels_used = res_.pixel_count;
  e1.a = u;
  e1.b = w;
  e1.first_pixel = first;
  e1.pixel_count = need;
  e1.length_q4 = e1.length_q4 + e2.length_q4;
  if (e2.min_clearance2 < e1.min_clearance2) e1.min_clearance2 = e2.min_clearance2;
  const uint32_t gone = wv.edges.edge1;
  e2.a = e2.b = none_id;
  e2.pixel_count = 0;
  first_edges& ww = work()[w].edges;
  if (ww.edge0 == gone) ww.edge0 = wv.edges.edge0;
  if (ww.edge1 == gone) ww.edge1 = wv.edges.edge0;
  pools_.vertices[v].degree = 0;
  wv.link = none_id;  // removed
  return true;
}

template <typename T>
void builder<T>::merge_degree2() {
  for (uint32_t v = 0; v < res_.vertex_count; ++v) {
    if (pools_.vertices[v].degree != 2 || work()[v].edges.edge1 == none_id) continue;
    if (merge_at(v)) ++res_.merged_vertices;
  }
  drop_removed();
}

// Moves the live chains (edges whose a is not none_id) down over the ones merging and the leaf
// rule left behind, in order of position, using the vertex-pixel pool (free after step 9) to
// sort them. Skipped if that pool is too small.
template <typename T>
void builder<T>::compact_pixels() {
  if (res_.edge_count > pools_.max_vertex_pixels) return;
  graph_vertex_pixel* order = pools_.vertex_pixels;
  uint32_t live = 0;
  for (uint32_t i = 0; i < res_.edge_count; ++i)
    if (pools_.edges[i].a != none_id) order[live++] = graph_vertex_pixel{pools_.edges[i].first_pixel, i};
  sort_by_key(order, live);
  uint32_t used = 0;
  for (uint32_t k = 0; k < live; ++k) {
    graph_edge& e = pools_.edges[order[k].link];
    for (uint32_t p = 0; p < e.pixel_count; ++p) pools_.pixels[used + p] = pools_.pixels[e.first_pixel + p];
    e.first_pixel = used;
    used += e.pixel_count;
  }
  res_.pixel_count = used;
}

template <typename T>
void builder<T>::count_components() {
  cluster_work* w = work();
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

template <typename T>
void builder<T>::finish_graph() {
  res_.vertices_used = res_.vertex_count;
  res_.edges_used = res_.edge_count;
  res_.pixels_used = res_.pixel_count;
  if (has_robot_leaves) prune_leaves();
  count_degrees();
  if (has_merge && params_.merge_degree2) {
    merge_degree2();
    count_degrees();
  }
  if (has_robot_leaves) drop_fragments();
  count_degrees();
  if ((has_robot_leaves || has_merge) &&
      (res_.pruned_leaves != 0 || res_.merged_vertices != 0 || res_.dropped_fragments != 0))
    compact_pixels();
  count_components();
}

}  // namespace graph_detail

template <typename T>
status build_graph(workspace<T>& ws, const graph_params& params, const graph_pools& pools,
                   graph_result& result) {
  result = graph_result();
  const status bound = ws.check();
  if (bound != status::ok) return bound;
  if (pools.vertices == nullptr || pools.edges == nullptr || pools.pixels == nullptr ||
      pools.vertex_pixels == nullptr || pools.clusters == nullptr || pools.queue == nullptr ||
      pools.max_vertices == 0 || pools.max_edges == 0 || pools.max_pixels == 0 ||
      pools.max_vertex_pixels == 0 || pools.max_queue == 0)
    return status::bad_argument;
  if ((params.leaves != leaf_rule::robot && params.leaves != leaf_rule::paper) || params.loop_min_chain < 6 ||
      params.max_touched < 2 || params.max_touched > graph_max_touched ||
      params.cluster_l1 > params.cluster_l1_off_axis || params.cluster_l1_off_axis > graph_max_cluster_l1)
    return status::bad_argument;  // loops shorter than 6 pixels could not be split into three edges
  if (!graph_detail::features_held(params)) return status::unsupported;  // a left-out feature (features.h)
  if (ws.stage() < 5) return status::not_ready;
  if (ws.robot_radius_half_px() > max_half_px) return status::bad_robot_radius;  // a caller wrote it
  // The one lookup of the scans' variant: at the level step 3 resolved for this workspace.
  const auto& scans = graph_detail::scan_variant_for<T>(ws.state().simd);
  result.scans_ran = scans.level;
  graph_detail::builder<T>(ws, params, pools, result, scans).run();
  return result.truncated ? status::truncated : status::ok;
}

template status build_graph<int16_t>(workspace<int16_t>&, const graph_params&, const graph_pools&,
                                     graph_result&);
template status build_graph<int8_t>(workspace<int8_t>&, const graph_params&, const graph_pools&,
                                    graph_result&);

template <typename T>
uint32_t detail::graph_scan_levels() {
  return detail::levels_of(graph_detail::scan_table<T>());
}

template uint32_t detail::graph_scan_levels<int16_t>();
template uint32_t detail::graph_scan_levels<int8_t>();

}  // namespace topogrid
