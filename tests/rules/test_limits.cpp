// Both sides of every documented limit (README, "Limits"): the largest accepted value runs the
// whole of steps 3-5 and gives exact vectors, the next one is refused with its status code
// before any pixel is touched. Grids at the side limit are one or two pixels high, so the
// tests stay small.
#include <CppUTest/TestHarness.h>

#include <vector>

#include "drawn_grid.h"
#include "status_equal.h"
#include "topogrid/detail/workspace_access.h"
#include "topogrid/steps.h"

using namespace topogrid;
using topogrid_test::drawn_grid;
using topogrid_test::kWall;
using topogrid_test::owned_workspace;
using topogrid_test::params_at;

namespace {

template <typename T>
status run_steps(const drawn_grid& g, const skeleton_params& p, owned_workspace<T>& w) {
  return extract_skeleton(g.view(), p, w.ws);
}

template <typename T>
status run_steps_view(const grid_view<int8_t>& v, const skeleton_params& p, owned_workspace<T>& w) {
  return extract_skeleton(v, p, w.ws);
}

}  // namespace

TEST_GROUP(GridSide){};

TEST(GridSide, LargestSideAcceptedInBothDirections) {
  STATUS_EQUAL(status::ok, check_params<int16_t>(max_side, 1, params_at(0, 0, 10, 2)));
  STATUS_EQUAL(status::ok, check_params<int16_t>(1, max_side, params_at(0, 0, 10, 2)));
  STATUS_EQUAL(status::ok, check_params<int8_t>(max_side, 1, params_at(0, 0, 10, 2)));
  std::vector<cell<int16_t>> storage(max_side);
  workspace<int16_t> ws;
  STATUS_EQUAL(status::ok, workspace_init(ws, storage.data(), storage.size(), max_side, 1));
  STATUS_EQUAL(status::ok, workspace_init(ws, storage.data(), storage.size(), 1, max_side));
}

TEST(GridSide, OnePastTheLargestSideRefused) {
  STATUS_EQUAL(status::bad_size, check_params<int16_t>(max_side + 1, 1, params_at(0, 0, 10, 2)));
  STATUS_EQUAL(status::bad_size, check_params<int16_t>(1, max_side + 1, params_at(0, 0, 10, 2)));
  STATUS_EQUAL(status::bad_size, check_params<int8_t>(max_side + 1, 1, params_at(0, 0, 10, 2)));
  std::vector<cell<int16_t>> storage(max_side + 1);
  workspace<int16_t> ws;
  STATUS_EQUAL(status::bad_size, workspace_init(ws, storage.data(), storage.size(), max_side + 1, 1));
  STATUS_EQUAL(status::bad_size, workspace_init(ws, storage.data(), storage.size(), 1, max_side + 1));
  STATUS_EQUAL(status::bad_size, check_params<int16_t>(0, 1, params_at(0, 0, 10, 2)));
  STATUS_EQUAL(status::bad_size, check_params<int16_t>(1, 0, params_at(0, 0, 10, 2)));
}

// A 32767 x 2 grid, walls at both ends of the top row, origin at the left end, range the
// whole width: the int16 zone box is 32767 wide, and the vectors reach across all of it.
TEST(GridSide, WholePipelineAtTheLargestSideGivesExactVectors) {
  drawn_grid g(max_side, 2);
  g.at(0, 0) = kWall;
  g.at(max_side - 1, 0) = kWall;
  owned_workspace<int16_t> w(max_side, 2);
  const skeleton_params p = params_at(1, 1, max_side, 65535);
  STATUS_EQUAL(status::ok, run_steps(g, p, w));
  LONGS_EQUAL(max_side, w.ws.box().width());
  LONGS_EQUAL(2, w.ws.seeds());
  LONGS_EQUAL(2 * max_side - 2, w.ws.reached());
  // The far pixel of the bottom row, x = 32766: its nearest seed is the right wall, (0, -1).
  const cell<int16_t>& far = w.ws.at(max_side - 1, 1);
  LONGS_EQUAL(0, far.dx);
  LONGS_EQUAL(-1, far.dy);
  // The middle of the bottom row, x = 16383: equally far from both walls (16383 px); the
  // vector points to one of them.
  const cell<int16_t>& mid = w.ws.at(16383, 1);
  CHECK((mid.dx == -16383 || mid.dx == 16383) && mid.dy == -1);
  // Where the two walls' vectors meet, their difference is about 32766 px: its square must
  // not overflow (M^2 ~ 1.07e9 against 2D^2 = 65535^2 ~ 4.29e9: not an edge for the largest D).
  LONGS_EQUAL(0, w.ws.edges());
  skeleton_params small = p;
  small.robot_radius_half_px = 2;
  STATUS_EQUAL(status::ok, edge_test(w.ws, small));
  CHECK(w.ws.edges() > 0);
}

TEST_GROUP(ZoneBox){};

// int8: the zone box (the disk of radius r + 1 around the origin, clipped) is at most 128 wide.
TEST(ZoneBox, Int8AcceptsA128Box) {
  STATUS_EQUAL(status::ok, check_params<int8_t>(128, 1, params_at(0, 0, 127, 2)));        // 0 .. 127
  STATUS_EQUAL(status::ok, check_params<int8_t>(200, 200, params_at(100, 100, 62, 2)));   // 2 * 63 + 1 = 127
  STATUS_EQUAL(status::ok, check_params<int8_t>(128, 128, params_at(64, 64, 32767, 2)));  // any r, clipped
}

TEST(ZoneBox, Int8RefusesA129Box) {
  STATUS_EQUAL(status::zone_too_large, check_params<int8_t>(129, 1, params_at(0, 0, 128, 2)));
  STATUS_EQUAL(status::zone_too_large, check_params<int8_t>(1, 129, params_at(0, 0, 128, 2)));
  STATUS_EQUAL(status::zone_too_large, check_params<int8_t>(200, 200, params_at(100, 100, 63, 2)));  // 129
  // int16 takes the same zone.
  STATUS_EQUAL(status::ok, check_params<int16_t>(129, 1, params_at(0, 0, 128, 2)));
}

// At 128 the int8 vectors reach +-127 and the span stack links 0 .. 127: the run matches int16.
TEST(ZoneBox, Int8At128MatchesInt16) {
  drawn_grid g(128, 2);
  g.at(0, 0) = kWall;
  g.at(127, 0) = kWall;
  const skeleton_params p = params_at(1, 1, 200, 2);
  owned_workspace<int8_t> w8(128, 2);
  owned_workspace<int16_t> w16(128, 2);
  STATUS_EQUAL(status::ok, run_steps(g, p, w8));
  STATUS_EQUAL(status::ok, run_steps(g, p, w16));
  LONGS_EQUAL(w16.ws.reached(), w8.ws.reached());
  LONGS_EQUAL(w16.ws.edges(), w8.ws.edges());
  for (int32_t x = 0; x < 128; ++x) {
    LONGS_EQUAL(w16.ws.at(x, 1).dx, w8.ws.at(x, 1).dx);
    LONGS_EQUAL(w16.ws.at(x, 1).dy, w8.ws.at(x, 1).dy);
    LONGS_EQUAL(w16.ws.at(x, 1).flags, w8.ws.at(x, 1).flags);
  }
  // x = 1, bottom row: nearest seed (0, 0), vector (-1, -1); x = 126: (127, 0), vector (1, -1).
  LONGS_EQUAL(-1, w8.ws.at(1, 1).dx);
  LONGS_EQUAL(1, w8.ws.at(126, 1).dx);
}

TEST(ZoneBox, Int8RefusalTouchesNoPixel) {
  drawn_grid g(129, 1);
  owned_workspace<int8_t> w(129, 1);
  for (auto& c : w.storage) c.flags = 0x55;
  STATUS_EQUAL(status::zone_too_large, run_steps(g, params_at(0, 0, 128, 2), w));
  for (const auto& c : w.storage) LONGS_EQUAL(0x55, c.flags);
  LONGS_EQUAL(0, w.ws.stage());
}

TEST_GROUP(RobotSize){};

TEST(RobotSize, HalfPixelRange) {
  STATUS_EQUAL(status::bad_robot_radius, check_params<int16_t>(10, 10, params_at(5, 5, 5, 0)));
  STATUS_EQUAL(status::bad_robot_radius, check_params<int16_t>(10, 10, params_at(5, 5, 5, 1)));
  STATUS_EQUAL(status::ok, check_params<int16_t>(10, 10, params_at(5, 5, 5, 2)));
  STATUS_EQUAL(status::ok, check_params<int16_t>(10, 10, params_at(5, 5, 5, 65535)));
  STATUS_EQUAL(status::bad_robot_radius, check_params<int16_t>(10, 10, params_at(5, 5, 5, 65536)));
  STATUS_EQUAL(status::bad_robot_radius, check_params<int16_t>(10, 10, params_at(5, 5, 5, 0xFFFFFFFFu)));
}

// edge_test checks D on its own (it can be called again with another D).
TEST(RobotSize, EdgeTestAloneChecksTheRange) {
  drawn_grid g(10, 10);
  g.box(0, 0, 9, 9);
  owned_workspace<int16_t> w(10, 10);
  skeleton_params p = params_at(5, 5, 20, 2);
  STATUS_EQUAL(status::ok, run_steps(g, p, w));
  p.robot_radius_half_px = 1;
  STATUS_EQUAL(status::bad_robot_radius, edge_test(w.ws, p));
  p.robot_radius_half_px = 65536;
  STATUS_EQUAL(status::bad_robot_radius, edge_test(w.ws, p));
  p.robot_radius_half_px = 65535;
  STATUS_EQUAL(status::ok, edge_test(w.ws, p));
  LONGS_EQUAL(0, w.ws.edges());  // nothing is 32767 px wide here
}

TEST_GROUP(Range){};

TEST(Range, RangeAndEgvgLimits) {
  STATUS_EQUAL(status::bad_range, check_params<int16_t>(10, 10, params_at(5, 5, 0, 2)));
  STATUS_EQUAL(status::bad_range, check_params<int16_t>(10, 10, params_at(5, 5, -1, 2)));
  STATUS_EQUAL(status::ok, check_params<int16_t>(10, 10, params_at(5, 5, 1, 2)));
  STATUS_EQUAL(status::ok, check_params<int16_t>(10, 10, params_at(5, 5, max_side, 2)));
  STATUS_EQUAL(status::bad_range, check_params<int16_t>(10, 10, params_at(5, 5, max_side + 1, 2)));
  skeleton_params p = params_at(5, 5, 5, 2);
  p.egvg_distance_half_px = 65535;
  STATUS_EQUAL(status::ok, check_params<int16_t>(10, 10, p));
  p.egvg_distance_half_px = 65536;
  STATUS_EQUAL(status::bad_range, check_params<int16_t>(10, 10, p));
}

TEST(Range, RangeOneReachesTheFourNeighbours) {
  drawn_grid g(5, 5);
  owned_workspace<int16_t> w(5, 5);
  STATUS_EQUAL(status::ok, run_steps(g, params_at(2, 2, 1, 2), w));
  LONGS_EQUAL(5, w.ws.reached());
  LONGS_EQUAL(0, w.ws.seeds());
}

TEST(Range, OriginOutsideOnEverySide) {
  STATUS_EQUAL(status::origin_outside, check_params<int16_t>(10, 10, params_at(-1, 5, 5, 2)));
  STATUS_EQUAL(status::origin_outside, check_params<int16_t>(10, 10, params_at(10, 5, 5, 2)));
  STATUS_EQUAL(status::origin_outside, check_params<int16_t>(10, 10, params_at(5, -1, 5, 2)));
  STATUS_EQUAL(status::origin_outside, check_params<int16_t>(10, 10, params_at(5, 10, 5, 2)));
  STATUS_EQUAL(status::ok, check_params<int16_t>(10, 10, params_at(9, 9, 5, 2)));
}

// The workspace keeps everything private, but a state can still come from outside: the C API
// restores one from its struct, which its caller may write (written here as it does, through
// topogrid/detail/workspace_access.h). So every stage checks the size and the box against what
// the storage was bound for. Under the
// host-debug preset (ASan) a missing check is an overflow report, not only a wrong status.
TEST_GROUP(WorkspaceBounds){};

TEST(WorkspaceBounds, AChangedSizeIsRefusedByEveryStage) {
  drawn_grid g(20, 20);
  g.box(0, 0, 19, 19);
  std::vector<cell<int16_t>> storage(20 * 20);  // exactly the grid: any overrun leaves the vector
  workspace<int16_t> ws;
  STATUS_EQUAL(status::ok, workspace_init(ws, storage.data(), storage.size(), 20, 20));
  LONGS_EQUAL(400, ws.capacity());
  const skeleton_params p = params_at(10, 10, 30, 2);
  drawn_grid taller(20, 40);
  detail::workspace_access<int16_t>::set_size(ws, 20, 40);
  STATUS_EQUAL(status::bad_size, wavefront(taller.view(), p, ws));
  detail::workspace_access<int16_t>::set_size(ws, 20, 20);
  STATUS_EQUAL(status::ok, wavefront(g.view(), p, ws));
  detail::workspace_access<int16_t>::set_size(ws, 30, 20);
  STATUS_EQUAL(status::bad_size, vector_distance_map(ws));
  detail::workspace_access<int16_t>::set_size(ws, 10, 20);  // smaller is refused too: the box was made for 20 columns
  STATUS_EQUAL(status::bad_size, vector_distance_map(ws));
  detail::workspace_access<int16_t>::set_size(ws, 20, 20);
  STATUS_EQUAL(status::ok, vector_distance_map(ws));
  detail::state_of(ws).box.y1 = 25;
  STATUS_EQUAL(status::bad_size, edge_test(ws, p));
  detail::state_of(ws).box.y1 = 19;
  detail::state_of(ws).box.x0 = -1;
  STATUS_EQUAL(status::bad_size, edge_test(ws, p));
  detail::state_of(ws).box.x0 = 0;
  STATUS_EQUAL(status::ok, edge_test(ws, p));
  CHECK(ws.edges() > 0);
}

TEST(WorkspaceBounds, AFailedInitLeavesNothingToRunOn) {
  std::vector<cell<int16_t>> storage(10);
  workspace<int16_t> ws;
  STATUS_EQUAL(status::buffer_too_small, workspace_init(ws, storage.data(), storage.size(), 4, 3));
  LONGS_EQUAL(0, ws.capacity());
  CHECK(ws.data() == nullptr);
  detail::workspace_access<int16_t>::set_size(ws, 2, 2);  // a caller ignoring the status, shrinking the grid
  detail::state_of(ws).stage = 4;
  STATUS_EQUAL(status::bad_argument, vector_distance_map(ws));
  STATUS_EQUAL(status::bad_argument, edge_test(ws, params_at(0, 0, 5, 2)));
}

TEST(WorkspaceBounds, StaticWorkspaceIsTheWorkspace) {
  static static_workspace<int8_t, 24, 16> sws;
  LONGS_EQUAL(24 * 16, sws.capacity());
  LONGS_EQUAL(24, sws.width());
  LONGS_EQUAL(16, sws.height());
  drawn_grid g(24, 16);
  g.box(0, 0, 23, 15);
  const skeleton_params p = params_at(12, 8, 30, 2);
  STATUS_EQUAL(status::ok, wavefront(g.view(), p, sws));  // no view: the state stays in sws
  STATUS_EQUAL(status::ok, vector_distance_map(sws));
  STATUS_EQUAL(status::ok, edge_test(sws, p));
  LONGS_EQUAL(5, sws.stage());
  workspace<int8_t>& as_base = sws;
  CHECK(as_base.edges() > 0);
  LONGS_EQUAL(as_base.edges(), topogrid_test::count_flag(sws, flag::edge));
}

TEST(WorkspaceBounds, SizesSaturateInsteadOfWrapping) {
  CHECK(workspace_bytes<int16_t>(SIZE_MAX / 2, 2) == SIZE_MAX);
  CHECK(workspace_bytes<int8_t>(2, SIZE_MAX / 2) == SIZE_MAX);
  CHECK(workspace_bytes<int16_t>(32767, 32767) == size_mul(size_mul(32767, 32767), 6));
  CHECK(size_mul(0, SIZE_MAX) == 0);
  CHECK(size_add(SIZE_MAX - 1, 1) == SIZE_MAX);
  CHECK(size_add(SIZE_MAX, 0) == SIZE_MAX);
  CHECK(size_add(SIZE_MAX - 1, 2) == SIZE_MAX);
}

TEST_GROUP(Stride){};

// A row stride narrower than the grid, or one whose last row lies beyond int32 indexing, is
// refused before any cell is read (grid_view::at computes y * stride in int32).
TEST(Stride, NarrowOrOverflowingStrideRefused) {
  drawn_grid g(10, 3);
  owned_workspace<int16_t> w(10, 3);
  std::vector<int8_t> out(30);
  topogrid::grid_view<int8_t> v = g.view();
  v.stride = 9;
  STATUS_EQUAL(status::bad_argument, run_steps_view(v, params_at(1, 1, 5, 2), w));
  STATUS_EQUAL(status::bad_argument, median_filter(v, out.data(), 3));
  v.stride = -10;
  STATUS_EQUAL(status::bad_argument, run_steps_view(v, params_at(1, 1, 5, 2), w));
  v.stride = 1 << 30;  // row 2 would start at 2^31
  STATUS_EQUAL(status::bad_argument, run_steps_view(v, params_at(1, 1, 5, 2), w));
  STATUS_EQUAL(status::bad_argument, binomial_smooth(v, out.data(), 3, log_odds_binarization()));
  v.stride = 10;
  STATUS_EQUAL(status::ok, run_steps_view(v, params_at(1, 1, 5, 2), w));
  v.stride = 0;
  STATUS_EQUAL(status::ok, run_steps_view(v, params_at(1, 1, 5, 2), w));
}

TEST(Stride, LargestStrideThatFitsAccepted) {
  topogrid::grid_view<int8_t> v;
  v.width = 10;
  v.height = 3;
  v.stride = (INT32_MAX - 10) / 2;  // the largest that keeps row 2 (2 * stride + 9) within int32
  CHECK(v.stride_fits());
  v.stride += 1;
  CHECK_FALSE(v.stride_fits());
}

TEST_GROUP(FuzzFinding){};

namespace {

template <typename T>
int reached_without_vector(const owned_workspace<T>& w) {
  int k = 0;
  for (int32_t y = 0; y < w.ws.height(); ++y)
    for (int32_t x = 0; x < w.ws.width(); ++x)
      k += (w.ws.flags_at(x, y) & flag::reached) && !w.ws.has_vector(x, y);
  return k;
}

template <typename T>
void check_smallest_finding() {
  drawn_grid g(5, 3);
  g.at(0, 2) = kWall;
  owned_workspace<T> w(5, 3);
  STATUS_EQUAL(status::ok, run_steps(g, params_at(2, 0, 2, 2), w));
  LONGS_EQUAL(1, w.ws.seeds());
  LONGS_EQUAL(9, w.ws.reached());
  LONGS_EQUAL(0, reached_without_vector(w));
  // Through (1, 1), whose vector (-1, 1) the backward pass gives after (2, 2) was done.
  LONGS_EQUAL(-2, w.ws.at(2, 2).dx);
  LONGS_EQUAL(0, w.ws.at(2, 2).dy);
}

}  // namespace

// tests/fuzz/README.md, finding 1: one forward and one backward pass leave (2, 2) without a
// vector although the seed (0, 2) is 2 px away through reached pixels; step 4 repeats the pair.
TEST(FuzzFinding, EveryReachedPixelGetsAVectorWhenThereAreSeeds) {
  check_smallest_finding<int16_t>();
  check_smallest_finding<int8_t>();
}

// Without a seed in the zone there is nothing to propagate: every reached pixel stays without
// a vector, and step 4 stops after one pair of passes instead of looping.
TEST(FuzzFinding, ZoneWithoutSeedsKeepsNoVectors) {
  drawn_grid g(9, 7);
  owned_workspace<int16_t> w(9, 7);
  STATUS_EQUAL(status::ok, run_steps(g, params_at(4, 3, 3, 2), w));
  LONGS_EQUAL(0, w.ws.seeds());
  LONGS_EQUAL(static_cast<long>(w.ws.reached()), reached_without_vector(w));
}
