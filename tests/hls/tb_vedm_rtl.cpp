// Verilator testbench of hls/rtl/vedm_stream.sv: streams frames through the RTL back to back,
// without reset, the source and the sink independent of each other (the source offers the next
// frame as soon as the last pixel of one is taken) and with random valid/ready bubbles on both
// sides, and compares every output vector with the core's step 4. Then measures the clocks of
// one full W x H frame alone (first input to last output) and of full frames in a stream (the
// distance between the last outputs of consecutive frames). Exit status 0 only when every
// vector (and, with VEDM_EDGE, every step-5 flag: the core's edge_test with each case's D and
// L) matches. Built once per parameter set (VEDM_W, VEDM_H, VEDM_CW, VEDM_BANKS, VEDM_EDGE) by
// tests/hls/CMakeLists.txt.
#include <stdio.h>
#include <stdlib.h>

#include <random>
#include <string>
#include <vector>

#include "frame_cases.h"
#include VEDM_MODEL_HEADER

namespace {

const int none_rtl = -(1 << (VEDM_CW - 1));

int sign_extend(uint32_t v) {
  const uint32_t m = 1u << (VEDM_CW - 1);
  v &= (m << 1) - 1;
  return static_cast<int>(v ^ m) - static_cast<int>(m);
}

struct stream_result {
  std::vector<std::string> problems;  // the first problem of each failing frame
  std::vector<uint64_t> first_in;     // per frame: clock of its first input
  std::vector<uint64_t> last_out;     // per frame: clock of its last output
};

class bench {
 public:
  explicit bench(uint32_t seed) : rng_(seed) {
    m_.clk = 0;
    m_.rst = 1;
    m_.in_valid = 0;
    m_.out_ready = 0;
    for (int i = 0; i < 4; ++i) tick();
    m_.rst = 0;
  }

  // Streams the frames back to back. in_pct / out_pct: chance (percent) that the source offers
  // a pixel / the sink takes one in a clock (100: always).
  stream_result run(const std::vector<const hls_check::frame_case*>& frames, int in_pct, int out_pct) {
    stream_result r;
    r.first_in.assign(frames.size(), 0);
    r.last_out.assign(frames.size(), 0);
    size_t in_frame = 0, in_pixel = 0, out_frame = 0, out_pixel = 0;
    uint64_t total = 0;
    for (const auto* f : frames) total += f->classes.size();
    const uint64_t limit = 40 * total + 2000;
    std::string problem;  // of the frame being received
    std::uniform_int_distribution<int> pct(0, 99);
    for (uint64_t t = 0; out_frame < frames.size(); ++t, ++now_) {
      if (t > limit) {
        r.problems.push_back("timeout in frame " + std::to_string(out_frame) + " (" + frames[out_frame]->name +
                             ") after " + std::to_string(out_pixel) + " outputs");
        return r;
      }
      const bool offering = in_frame < frames.size() && pct(rng_) < in_pct;
      if (in_frame < frames.size()) {
        m_.cfg_w = static_cast<uint16_t>(frames[in_frame]->w);
        m_.cfg_h = static_cast<uint16_t>(frames[in_frame]->h);
        m_.cfg_d = static_cast<uint16_t>(frames[in_frame]->robot_half);
        m_.cfg_l = static_cast<uint16_t>(frames[in_frame]->egvg_half);
      }
      m_.in_valid = offering;
      m_.in_class = offering ? frames[in_frame]->classes[in_pixel] : static_cast<uint8_t>(rng_() & 3);
      m_.out_ready = pct(rng_) < out_pct;
      m_.clk = 0;
      m_.eval();
      const bool in_fire = m_.in_valid && m_.in_ready;
      const bool out_fire = m_.out_valid && m_.out_ready;
      const int dx = sign_extend(m_.out_dx), dy = sign_extend(m_.out_dy);
      const bool last = m_.out_last, edge = m_.out_edge;
      m_.clk = 1;
      m_.eval();
      if (in_fire) {
        if (in_pixel == 0) r.first_in[in_frame] = now_;
        if (++in_pixel == frames[in_frame]->classes.size()) {
          ++in_frame;
          in_pixel = 0;
        }
      }
      if (!out_fire) continue;
      const hls_check::frame_case& c = *frames[out_frame];
      const size_t p = out_pixel;
      const int want_dx = c.dx[p] == -32768 ? none_rtl : c.dx[p];
      const int want_dy = c.dy[p] == -32768 ? none_rtl : c.dy[p];
      const bool end = p + 1 == c.classes.size();
      if (problem.empty() && (dx != want_dx || dy != want_dy)) {
        problem = c.name + ": pixel (" + std::to_string(p % static_cast<size_t>(c.w)) + "," +
                  std::to_string(p / static_cast<size_t>(c.w)) + ") rtl (" + std::to_string(dx) + "," +
                  std::to_string(dy) + ") core (" + std::to_string(want_dx) + "," + std::to_string(want_dy) + ")";
      }
      if (problem.empty() && VEDM_EDGE && edge != (c.edge[p] != 0)) {
        problem = c.name + ": pixel (" + std::to_string(p % static_cast<size_t>(c.w)) + "," +
                  std::to_string(p / static_cast<size_t>(c.w)) + ") edge flag rtl " + std::to_string(edge) +
                  " core " + std::to_string(c.edge[p]) + " (D " + std::to_string(c.robot_half) + ", L " +
                  std::to_string(c.egvg_half) + ")";
      }
      if (problem.empty() && last != end) problem = c.name + ": out_last at output " + std::to_string(p);
      if (end) {
        r.last_out[out_frame] = now_;
        if (!problem.empty()) r.problems.push_back(problem);
        problem.clear();
        ++out_frame;
        out_pixel = 0;
      } else {
        ++out_pixel;
      }
    }
    return r;
  }

  // Clocks with nothing offered, so the next run starts from an idle circuit.
  void idle(int n) {
    m_.in_valid = 0;
    m_.out_ready = 1;
    for (int i = 0; i < n; ++i) {
      tick();
      ++now_;
    }
  }

 private:
  void tick() {
    m_.clk = 0;
    m_.eval();
    m_.clk = 1;
    m_.eval();
  }
  VEDM_MODEL m_;
  std::mt19937 rng_;
  uint64_t now_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  const std::string maps = argc > 1 ? argv[1] : "tests/data/maps";
  auto cases = hls_check::standard_cases(VEDM_W, VEDM_H, 40, maps);
  for (uint32_t s = 0; s < 6; ++s)
    cases.push_back(hls_check::random_case(900 + s, 1 + static_cast<int>(s % 3), VEDM_H, 20, false));
  int repeated = 0;
  size_t edges = 0, egvg_frames = 0;
  for (const auto& c : cases) {
    repeated += c.pairs > 1;
    for (uint8_t e : c.edge) edges += e;
    egvg_frames += c.egvg_half != 0;
    if (c.w == 0) {
      printf("FAIL %s: the core run failed\n", c.name.c_str());
      return 1;
    }
  }
  if (repeated < 8) {
    printf("FAIL only %d frames need a repeated pair of passes\n", repeated);
    return 1;
  }
  if (VEDM_EDGE && (edges < 1000 || egvg_frames < 10)) {
    printf("FAIL only %zu edge pixels, %zu frames with the Extended GVG rule\n", edges, egvg_frames);
    return 1;
  }
  // Debugging: VEDM_TB_ONLY=i or i-j streams only cases i..j, without bubbles.
  const char* only = getenv("VEDM_TB_ONLY");
  size_t lo = 0, hi = cases.size();
  if (only) {
    char* end = nullptr;
    lo = strtoul(only, &end, 10);
    hi = *end == '-' ? strtoul(end + 1, nullptr, 10) + 1 : lo + 1;
  }
  bench b(7);
  int failures = 0;
  size_t pixels = 0;
  // Three streams of every case: with bubbles on both sides, with a slow sink, without bubbles.
  static const int rates[][2] = {{70, 60}, {100, 35}, {100, 100}};
  for (const auto& rate : rates) {
    std::vector<const hls_check::frame_case*> frames;
    for (size_t i = 0; i < cases.size(); ++i)
      if (i >= lo && i < hi) frames.push_back(&cases[i]);
    const stream_result r = b.run(frames, only ? 100 : rate[0], only ? 100 : rate[1]);
    for (const auto& p : r.problems) printf("FAIL (in %d%% out %d%%) %s\n", rate[0], rate[1], p.c_str());
    failures += static_cast<int>(r.problems.size());
    for (const auto* f : frames) pixels += f->classes.size();
    if (only) fprintf(stderr, "pairs of the first: %d\n", frames[0]->pairs);
    b.idle(8);
  }
  // Clocks per frame: full frames that one pair of passes completes, without bubbles; first
  // alone (first input to last output), then a stream of them (last output to last output).
  std::vector<hls_check::frame_case> full;
  for (uint32_t s = 0; s < 4; ++s) full.push_back(hls_check::random_case(4242 + s, VEDM_W, VEDM_H, 10, false, true));
  for (const auto& f : full) {
    if (f.pairs != 1) {
      printf("FAIL full frame %s needs %d pairs\n", f.name.c_str(), f.pairs);
      ++failures;
    }
  }
  std::vector<const hls_check::frame_case*> one = {&full[0]}, four;
  for (const auto& f : full) four.push_back(&f);
  b.idle(8);
  const stream_result alone = b.run(one, 100, 100);
  b.idle(8);
  const stream_result streamed = b.run(four, 100, 100);
  // A frame that needs a second pair of passes (a single-seed zone, its size from the seed),
  // three times in a stream: its cost per frame, last output to last output.
  const hls_check::frame_case twice = hls_check::single_seed_case(3001, VEDM_W, VEDM_H);
  std::vector<const hls_check::frame_case*> mixed = {&twice, &twice, &twice};
  b.idle(8);
  const stream_result with_repeat = b.run(mixed, 100, 100);
  for (const auto& p : alone.problems) printf("FAIL %s\n", p.c_str());
  for (const auto& p : streamed.problems) printf("FAIL %s\n", p.c_str());
  for (const auto& p : with_repeat.problems) printf("FAIL %s\n", p.c_str());
  failures += static_cast<int>(alone.problems.size() + streamed.problems.size() + with_repeat.problems.size());
  const uint64_t wh = static_cast<uint64_t>(VEDM_W) * VEDM_H;
  const uint64_t single = alone.last_out[0] - alone.first_in[0] + 1;
  const uint64_t period = streamed.last_out[3] - streamed.last_out[2];
  // The design's claims: alone 4 clocks per pixel for the sub-passes and 1 for the read-out (2
  // with step 5, whose window trails the reads by a row: 2 * (w + 1) more), plus at most 8 per
  // row; in a stream 4 per pixel with two frame stores (the read-out overlaps the next frame's
  // passes), or the sum with one, plus as much.
  const uint64_t readout = VEDM_EDGE ? 2 : 1, alone_pp = 4 + readout;
  const uint64_t per_pixel = VEDM_BANKS == 2 ? 4 : alone_pp;
  const uint64_t extra = 8 * VEDM_H + (VEDM_EDGE ? 2 * VEDM_W : 0) + 64;
  if (single > alone_pp * wh + extra || period > per_pixel * wh + extra) {
    printf("FAIL clocks per frame: alone %llu, in a stream %llu\n", static_cast<unsigned long long>(single),
           static_cast<unsigned long long>(period));
    ++failures;
  }
  printf("vedm_stream W=%d H=%d CW=%d BANKS=%d EDGE=%d: %zu frames (%d with a repeated pair, %zu edge pixels, %zu "
         "with the Extended GVG rule) streamed 3 times, %zu pixels, %d failures\n",
         VEDM_W, VEDM_H, VEDM_CW, VEDM_BANKS, VEDM_EDGE, cases.size(), repeated, edges, egvg_frames, pixels, failures);
  printf("full %dx%d frame alone: %llu cycles = %llu*w*h + %lld (first input to last output)\n", VEDM_W, VEDM_H,
         static_cast<unsigned long long>(single), static_cast<unsigned long long>(alone_pp),
         static_cast<long long>(single - alone_pp * wh));
  printf("full %dx%d frames in a stream: %llu cycles per frame = %llu*w*h + %lld\n", VEDM_W, VEDM_H,
         static_cast<unsigned long long>(period), static_cast<unsigned long long>(per_pixel),
         static_cast<long long>(period - per_pixel * wh));
  const uint64_t twice_period = with_repeat.last_out[2] - with_repeat.last_out[1];
  const uint64_t twice_wh = static_cast<uint64_t>(twice.w) * static_cast<uint64_t>(twice.h);
  printf("%dx%d frames needing %d pairs in a stream: %llu cycles per frame = %.2f*w*h\n", twice.w, twice.h,
         twice.pairs, static_cast<unsigned long long>(twice_period),
         static_cast<double>(twice_period) / static_cast<double>(twice_wh));
  printf("%s\n", failures ? "FAIL" : "PASS");
  return failures ? 1 : 0;
}
