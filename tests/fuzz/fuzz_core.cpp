// Fuzz target: steps 3-5 (extract_skeleton) on arbitrary grids and parameters, in both
// workspace modes (int16, int8) and with both input cell types (int8, int16).
//
// Besides "no crash, no undefined behaviour", it checks the core against a plain model:
//   - the status is the one the documented parameter ranges give (params.h, status.h);
//   - the reached pixels are exactly the 4-connected free pixels within range of the origin
//     (every free pixel of the disk for step 3'), the seeds exactly the occupied pixels next
//     to them (every occupied pixel of the disk for step 3');
//   - every edge pixel is reached; the counts match the flags;
//   - every vector of a reached pixel points to a seed; none when there is no seed; every
//     reached pixel has one when there is a seed (step 3's zone, and each free part of step
//     3' disk, touches a seed then);
//   - int8 and int16 workspaces agree wherever int8 accepts the zone, and int8 refuses only
//     zones wider than 128; int8 and int16 input cells of equal value give equal results.
//
// Input: one option byte (0xFF: parameters far out of range, status codes only), then the
// grid and parameters of fuzz_grid.h.
#include <stddef.h>
#include <stdint.h>

#include <vector>

#include "fuzz_grid.h"
#include "topogrid/steps.h"

namespace {

using namespace topogrid;
using namespace topogrid_fuzz;

// The expected status of extract_skeleton, from the ranges params.h and status.h document.
template <typename T>
status model_status(const fuzz_case& c, bool origin_occupied) {
  const skeleton_params& p = c.params;
  if (c.width < 1 || c.height < 1 || c.width > 32767 || c.height > 32767) return status::bad_size;
  if (p.origin_x < 0 || p.origin_y < 0 || p.origin_x >= c.width || p.origin_y >= c.height)
    return status::origin_outside;
  if (p.range_px < 1 || p.range_px > 32767) return status::bad_range;
  if (p.robot_radius_half_px < 2 || p.robot_radius_half_px > 65535) return status::bad_robot_radius;
  if (p.egvg_distance_half_px > 65535) return status::bad_range;
  const int64_t reach = int64_t(p.range_px) + 1;
  const int64_t x0 = p.origin_x - reach < 0 ? 0 : p.origin_x - reach;
  const int64_t x1 = p.origin_x + reach > c.width - 1 ? c.width - 1 : p.origin_x + reach;
  const int64_t y0 = p.origin_y - reach < 0 ? 0 : p.origin_y - reach;
  const int64_t y1 = p.origin_y + reach > c.height - 1 ? c.height - 1 : p.origin_y + reach;
  const int64_t limit = sizeof(T) == 1 ? 128 : 32767;
  if (x1 - x0 + 1 > limit || y1 - y0 + 1 > limit) return status::zone_too_large;
  if (!p.all_occupied && origin_occupied) return status::origin_occupied;
  return status::ok;
}

// Reference flags (reached / seed) for the whole grid.
std::vector<uint8_t> model_flags(const fuzz_case& c) {
  const skeleton_params& p = c.params;
  const int32_t w = c.width, h = c.height;
  auto occupied = [&](int32_t x, int32_t y) { return model_occupied(c.value(x, y), p.binarize); };
  auto in_disk = [&](int32_t x, int32_t y) {
    const int64_t dx = x - p.origin_x, dy = y - p.origin_y;
    return dx * dx + dy * dy <= int64_t(p.range_px) * p.range_px;
  };
  std::vector<uint8_t> f(size_t(w) * size_t(h), 0);
  auto at = [&](int32_t x, int32_t y) -> uint8_t& { return f[size_t(y) * size_t(w) + size_t(x)]; };
  if (p.all_occupied) {
    for (int32_t y = 0; y < h; ++y)
      for (int32_t x = 0; x < w; ++x)
        if (in_disk(x, y)) at(x, y) = occupied(x, y) ? flag::seed : flag::reached;
    return f;
  }
  std::vector<int32_t> queue;
  queue.push_back(p.origin_y * w + p.origin_x);
  at(p.origin_x, p.origin_y) = flag::reached;
  for (size_t head = 0; head < queue.size(); ++head) {
    const int32_t x = queue[head] % w, y = queue[head] / w;
    const int32_t nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
    for (int k = 0; k < 4; ++k) {
      if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h) continue;
      if (at(nx[k], ny[k]) || !in_disk(nx[k], ny[k]) || occupied(nx[k], ny[k])) continue;
      at(nx[k], ny[k]) = flag::reached;
      queue.push_back(ny[k] * w + nx[k]);
    }
  }
  for (int32_t y = 0; y < h; ++y)
    for (int32_t x = 0; x < w; ++x) {
      if (at(x, y) || !occupied(x, y)) continue;
      for (int32_t j = y - 1; j <= y + 1; ++j)
        for (int32_t i = x - 1; i <= x + 1; ++i)
          if (i >= 0 && j >= 0 && i < w && j < h && (at(i, j) & flag::reached)) at(x, y) = flag::seed;
    }
  return f;
}

template <typename T>
struct run_result {
  status s = status::ok;
  std::vector<cell<T>> storage;
  workspace<T> ws;
};

template <typename T, typename V>
run_result<T> run(const fuzz_case& c, const std::vector<V>& cells) {
  run_result<T> r;
  r.storage.resize(size_t(c.width) * size_t(c.height));
  FUZZ_CHECK(workspace_init(r.ws, r.storage.data(), r.storage.size(), c.width, c.height) == status::ok);
  r.s = extract_skeleton(view_of(c, cells), c.params, r.ws);
  FUZZ_CHECK(r.s == check_params<T>(c.width, c.height, c.params) || r.s == status::origin_occupied);
  return r;
}

template <typename T>
bool has_vector_value(const cell<T>& c) {
  return c.dx != coord_traits<T>::none;
}

// The invariants of one successful run against the model's flags.
template <typename T>
void check_run(const fuzz_case& c, const run_result<T>& r, const std::vector<uint8_t>& model) {
  const workspace<T>& ws = r.ws;
  FUZZ_CHECK(ws.stage() == 5);
  uint32_t reached = 0, seeds = 0, edges = 0;
  for (int32_t y = 0; y < c.height; ++y)
    for (int32_t x = 0; x < c.width; ++x) {
      const uint8_t f = ws.flags_at(x, y);
      const uint8_t m = model[size_t(y) * size_t(c.width) + size_t(x)];
      FUZZ_CHECK((f & (flag::reached | flag::seed)) == m);
      FUZZ_CHECK((f & ~flag::core_mask) == 0);
      if (f & flag::edge) FUZZ_CHECK(f & flag::reached);
      reached += (f & flag::reached) ? 1u : 0u;
      seeds += (f & flag::seed) ? 1u : 0u;
      edges += (f & flag::edge) ? 1u : 0u;
    }
  FUZZ_CHECK(reached == ws.reached() && seeds == ws.seeds() && edges == ws.edges());
  for (int32_t y = ws.box().y0; y <= ws.box().y1; ++y)
    for (int32_t x = ws.box().x0; x <= ws.box().x1; ++x) {
      const cell<T>& cl = ws.at(x, y);
      if (cl.flags & flag::seed) FUZZ_CHECK(cl.dx == 0 && cl.dy == 0);
      if (!(cl.flags & flag::reached)) continue;
      if (!has_vector_value(cl)) {
        // Step 4 repeats its passes until no reached pixel is left without a vector (fuzz
        // finding 1, tests/fuzz/README.md), which only a zone without seeds can stop short of.
        FUZZ_CHECK(seeds == 0);
        continue;
      }
      FUZZ_CHECK(seeds != 0);
      const int32_t sx = x + cl.dx, sy = y + cl.dy;
      FUZZ_CHECK(sx >= 0 && sy >= 0 && sx < c.width && sy < c.height);
      FUZZ_CHECK(ws.flags_at(sx, sy) & flag::seed);
    }
}

template <typename A, typename B>
void check_same(const run_result<A>& a, const run_result<B>& b) {
  FUZZ_CHECK(a.ws.box().x0 == b.ws.box().x0 && a.ws.box().x1 == b.ws.box().x1);
  FUZZ_CHECK(a.ws.box().y0 == b.ws.box().y0 && a.ws.box().y1 == b.ws.box().y1);
  FUZZ_CHECK(a.ws.reached() == b.ws.reached() && a.ws.seeds() == b.ws.seeds() && a.ws.edges() == b.ws.edges());
  for (int32_t y = a.ws.box().y0; y <= a.ws.box().y1; ++y)
    for (int32_t x = a.ws.box().x0; x <= a.ws.box().x1; ++x) {
      const auto& ca = a.ws.at(x, y);
      const auto& cb = b.ws.at(x, y);
      FUZZ_CHECK(uint32_t(ca.flags) == uint32_t(cb.flags));
      if (!(ca.flags & (flag::reached | flag::seed))) continue;
      FUZZ_CHECK(has_vector_value(ca) == has_vector_value(cb));
      if (has_vector_value(ca)) FUZZ_CHECK(ca.dx == cb.dx && ca.dy == cb.dy);
    }
}

// Parameters far outside the ranges: only the status matters, on a small buffer.
void fuzz_wild_sizes(byte_reader& in) {
  skeleton_params p;
  const int32_t w = int32_t(in.u32()), h = int32_t(in.u32());
  p.origin_x = int32_t(in.u32());
  p.origin_y = int32_t(in.u32());
  p.range_px = int32_t(in.u32());
  p.robot_radius_half_px = in.u32();
  p.egvg_distance_half_px = in.u32();
  fuzz_case c;
  c.width = w;
  c.height = h;
  c.params = p;
  FUZZ_CHECK(check_params<int16_t>(w, h, p) == model_status<int16_t>(c, false));
  FUZZ_CHECK(check_params<int8_t>(w, h, p) == model_status<int8_t>(c, false));
  cell<int16_t> storage[16];
  workspace<int16_t> ws;
  const status s = workspace_init(ws, storage, 16, w, h);
  const bool size_ok = w >= 1 && h >= 1 && w <= 32767 && h <= 32767;
  FUZZ_CHECK(s == (!size_ok              ? status::bad_size
                   : int64_t(w) * h > 16 ? status::buffer_too_small
                                         : status::ok));
  FUZZ_CHECK(workspace_init(ws, static_cast<cell<int16_t>*>(nullptr), 16, 1, 1) == status::bad_argument);
  // Steps called out of order are refused.
  workspace<int16_t> fresh;
  FUZZ_CHECK(workspace_init(fresh, storage, 16, 4, 4) == status::ok);
  FUZZ_CHECK(vector_distance_map(fresh) == status::not_ready);
  FUZZ_CHECK(edge_test(fresh, p) == status::not_ready);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  byte_reader in(data, size);
  const uint8_t opt = in.u8();
  if (opt == 0xFF) {
    fuzz_wild_sizes(in);
    return 0;
  }
  fuzz_case c;
  decode_case(opt, in, c);
  const skeleton_params& p = c.params;
  const bool origin_in = p.origin_x >= 0 && p.origin_y >= 0 && p.origin_x < c.width && p.origin_y < c.height;
  const bool origin_occ = origin_in && model_occupied(c.value(p.origin_x, p.origin_y), p.binarize);

  const run_result<int16_t> w16 = run<int16_t>(c, c.cells8);
  const run_result<int8_t> w8 = run<int8_t>(c, c.cells8);
  FUZZ_CHECK(w16.s == model_status<int16_t>(c, origin_occ));
  FUZZ_CHECK(w8.s == model_status<int8_t>(c, origin_occ));

  fuzz_case c16 = c;
  c16.params = c.params16();
  const run_result<int16_t> w16_in16 = run<int16_t>(c16, c.cells16);
  const run_result<int8_t> w8_in16 = run<int8_t>(c16, c.cells16);
  FUZZ_CHECK(w16_in16.s == w16.s && w8_in16.s == w8.s);

  if (w16.s != status::ok) return 0;
  const std::vector<uint8_t> model = model_flags(c);
  check_run(c, w16, model);
  check_same(w16, w16_in16);
  if (w8.s == status::ok) {
    check_run(c, w8, model);
    check_same(w16, w8);
    check_same(w8, w8_in16);
  }
  return 0;
}
