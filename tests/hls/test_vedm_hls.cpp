// C simulation of the HLS kernel (hls/include/topogrid_hls/vedm_hls.h): its vectors must equal
// the core's step 4 bit for bit, on random grids and on crops of the bundled maps; with step 5
// (hls/include/topogrid_hls/edge_hls.h) its flags must equal the core's edge_test.
#include <memory>
#include <string>

#include "CppUTest/CommandLineTestRunner.h"
#include "CppUTest/TestHarness.h"
#include "frame_cases.h"
#include "topogrid_hls/edge_hls.h"
#include "topogrid_hls/vedm_hls.h"

namespace {

using topogrid_hls::top_max_h;
using topogrid_hls::top_max_w;

struct kernel_io {
  topogrid_hls::top_in_stream in;
  topogrid_hls::top_out_stream out;
  topogrid_hls::vec16 frame[top_max_w * top_max_h];
};

enum class entry { frame_template, top_level };

// Streams one case through the kernel; returns "" or a description of the first difference.
std::string run_and_compare(const hls_check::frame_case& c, entry how) {
  if (c.w == 0) return c.name + ": the core run failed";
  std::unique_ptr<kernel_io> io(new kernel_io());
  for (uint8_t k : c.classes) io->in.write(k);
  if (how == entry::top_level) {
    topogrid_hls::vedm_top(io->in, io->out, c.w, c.h);
  } else {
    topogrid_hls::vedm_frame<top_max_w, top_max_h>(io->in, io->out, io->frame, c.w, c.h);
  }
  const size_t n = c.classes.size();
  if (!io->in.empty() || io->out.size() != n || io->in.misuse() || io->out.misuse())
    return c.name + ": the kernel did not read and write exactly one word per pixel";
  for (size_t i = 0; i < n; ++i) {
    const topogrid_hls::vec16 v = io->out.read();
    const size_t p = i;
    if (v.dx != c.dx[p] || v.dy != c.dy[p]) {
      return c.name + ": pixel (" + std::to_string(p % static_cast<size_t>(c.w)) + "," +
             std::to_string(p / static_cast<size_t>(c.w)) + ") kernel (" + std::to_string(v.dx) + "," +
             std::to_string(v.dy) + ") core (" + std::to_string(c.dx[p]) + "," + std::to_string(c.dy[p]) +
             ")";
    }
  }
  return "";
}

struct edge_io {
  topogrid_hls::top_in_stream in;
  topogrid_hls::top_edge_out_stream out;
  topogrid_hls::vec16 frame[top_max_w * top_max_h];
};

// Steps 4 and 5 through the kernel with the case's D and L; "" or the first difference. `edges`
// counts the flags set.
std::string run_edge_and_compare(const hls_check::frame_case& c, entry how, size_t& edges) {
  if (c.w == 0) return c.name + ": the core run failed";
  std::unique_ptr<edge_io> io(new edge_io());
  for (uint8_t k : c.classes) io->in.write(k);
  if (how == entry::top_level) {
    topogrid_hls::vedm_edge_top(io->in, io->out, c.w, c.h, c.robot_half, c.egvg_half);
  } else {
    topogrid_hls::vedm_edge_frame<top_max_w, top_max_h>(io->in, io->out, io->frame, c.w, c.h, c.robot_half,
                                                         c.egvg_half);
  }
  const size_t n = c.classes.size();
  if (!io->in.empty() || io->out.size() != n || io->in.misuse() || io->out.misuse())
    return c.name + ": the kernel did not read and write exactly one word per pixel";
  for (size_t p = 0; p < n; ++p) {
    const topogrid_hls::edge_out o = io->out.read();
    if (o.v.dx != c.dx[p] || o.v.dy != c.dy[p] || o.edge != c.edge[p]) {
      return c.name + ": pixel (" + std::to_string(p % static_cast<size_t>(c.w)) + "," +
             std::to_string(p / static_cast<size_t>(c.w)) + ") kernel edge " + std::to_string(o.edge) + " core " +
             std::to_string(c.edge[p]) + " (D " + std::to_string(c.robot_half) + ", L " +
             std::to_string(c.egvg_half) + ")";
    }
    edges += o.edge;
  }
  return "";
}

size_t vectors_in(const hls_check::frame_case& c) {
  size_t k = 0;
  for (int16_t d : c.dx) k += d != topogrid_hls::none;
  return k;
}

}  // namespace

TEST_GROUP(vedm_hls){};

TEST(vedm_hls, matches_core_on_random_grids_and_map_crops) {
  const auto cases = hls_check::standard_cases(top_max_w, top_max_h, 60, TOPOGRID_MAPS_DIR);
  size_t vectors = 0;
  int repeated = 0;
  for (const auto& c : cases) {
    const std::string diff = run_and_compare(c, entry::frame_template);
    if (!diff.empty()) FAIL(diff.c_str());
    vectors += vectors_in(c);
    repeated += c.pairs > 1;
  }
  CHECK(cases.size() >= 60 + 24 + 8 * 3);
  CHECK(vectors > 100000);  // the comparison is not vacuous
  CHECK(repeated >= 8);     // nor is the repeat of the passes
}

TEST(vedm_hls, top_level_matches_core) {
  for (uint32_t seed = 1; seed <= 6; ++seed) {
    const auto c = hls_check::random_case(seed, top_max_w, top_max_h, 8, seed % 2 == 0);
    const std::string diff = run_and_compare(c, entry::top_level);
    if (!diff.empty()) FAIL(diff.c_str());
  }
}

TEST(vedm_hls, thin_and_tiny_frames) {
  static const int shapes[][2] = {{1, 1}, {1, 2}, {2, 1}, {1, 40}, {40, 1}, {2, 2}, {3, 128}, {128, 3}};
  uint32_t seed = 500;
  for (const auto& s : shapes) {
    for (int occ = 5; occ <= 65; occ += 30) {
      const auto c = hls_check::random_case(seed++, s[0], s[1], occ, seed % 2 == 0);
      const std::string diff = run_and_compare(c, entry::frame_template);
      if (!diff.empty()) FAIL(diff.c_str());
    }
  }
}

TEST(vedm_hls, edge_flags_match_core) {
  const auto cases = hls_check::standard_cases(top_max_w, top_max_h, 60, TOPOGRID_MAPS_DIR);
  size_t edges = 0;
  int egvg = 0;
  for (size_t i = 0; i < cases.size(); ++i) {
    const std::string diff = run_edge_and_compare(cases[i], i % 10 == 0 ? entry::top_level : entry::frame_template, edges);
    if (!diff.empty()) FAIL(diff.c_str());
    egvg += cases[i].egvg_half != 0;
  }
  CHECK(edges > 10000);  // not vacuous: thin passages
  CHECK(egvg >= 20);     // and the Extended GVG rule
}

int main(int argc, char** argv) {
  return CommandLineTestRunner::RunAllTests(argc, argv);
}
