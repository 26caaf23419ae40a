// The graph module as a build without its optional features has it (CMake options
// TOPOGRID_GRAPH_*, all OFF here: tests/graph/CMakeLists.txt compiles the module's sources for
// this test alone): parameters that ask for a left-out feature are refused with unsupported and
// an empty result, never answered with another graph; the paper's parameters build sound graphs.
// (That such a build gives the graph a full one gives for the same parameters is what the
// preset cortex-m0plus-small's target test shows, tests/target/check-smallest.sh.)
#include <CppUTest/TestHarness.h>

#include "graph_fixture.h"
#include "status_equal.h"

using namespace topogrid_test;

namespace {

// A hall with a block in it: one ring corridor, dead ends at its corners.
drawn_grid hall_with_block() {
  drawn_grid g(80, 80, kFree);
  g.box(0, 0, 79, 79);
  g.rect(20, 20, 59, 59, kWall);
  return g;
}

// What every build holds: the paper's dead ends, no merging, no loop kept.
pipeline_options paper_options() {
  pipeline_options o;
  o.graph.leaves = topogrid::leaf_rule::paper;
  o.graph.merge_degree2 = false;
  o.graph.loop_min_chain = topogrid::graph_no_loops;
  return o;
}

void check_refused(const pipeline_options& o, const char* what) {
  const built_graph b = run_pipeline(hall_with_block(), 10, 40, o);
  STATUS_EQUAL(topogrid::status::ok, b.skeleton_status);
  CHECK_TEXT(b.status == topogrid::status::unsupported, what);
  LONGS_EQUAL_TEXT(0, b.result.vertex_count, what);
  LONGS_EQUAL_TEXT(0, b.result.edge_count, what);
  LONGS_EQUAL_TEXT(0, b.result.skeleton_components, what);  // nothing ran
}

}  // namespace

TEST_GROUP(graph_features){};

TEST(graph_features, each_left_out_feature_is_refused) {
  pipeline_options o = paper_options();
  o.graph.leaves = topogrid::leaf_rule::robot;
  check_refused(o, "leaf_rule::robot");
  o = paper_options();
  o.graph.merge_degree2 = true;
  check_refused(o, "merge_degree2");
  o = paper_options();
  o.graph.loop_min_chain = 12;
  check_refused(o, "loop_min_chain 12");
  check_refused(pipeline_options(), "the default parameters (robot leaves, loops)");
}

TEST(graph_features, a_bad_parameter_is_still_a_bad_argument) {
  pipeline_options o = paper_options();
  o.graph.max_touched = 1;
  const built_graph b = run_pipeline(hall_with_block(), 10, 40, o);
  STATUS_EQUAL(topogrid::status::bad_argument, b.status);
}

TEST(graph_features, the_paper_parameters_build_a_sound_graph) {
  for (int mode = 0; mode < 2; ++mode) {
    pipeline_options o = paper_options();
    if (mode == 1) o.max_edge_list = 1u << 16;  // given, and unused by a build without the list
    const built_graph b = run_pipeline(hall_with_block(), 10, 40, o);
    STATUS_EQUAL(topogrid::status::ok, b.status);
    const std::string defects = graph_defects(b);
    CHECK_TEXT(defects.empty(), (defects + "\n" + b.picture).c_str());
    LONGS_EQUAL_TEXT(1, b.result.cycles, b.picture.c_str());  // the ring around the block
    LONGS_EQUAL(0, b.result.loops_kept);
    LONGS_EQUAL(0, b.result.pruned_leaves);
    LONGS_EQUAL(0, b.result.merged_vertices);
  }
}
