// Verilator testbench of hls/rtl/vedm_stream.sv: streams frames through the RTL with random
// valid/ready bubbles, back to back without reset, and compares every output vector with the
// core's step 4. Then streams one full W x H frame without bubbles and prints its cycle count.
// Exit status 0 only when every vector matches. Built once per parameter set (VEDM_W, VEDM_H,
// VEDM_CW) by tests/hls/CMakeLists.txt.
#include <stdio.h>
#include <stdlib.h>

#include <random>
#include <string>

#include "frame_cases.h"
#include VEDM_MODEL_HEADER

namespace {

const int none_rtl = -(1 << (VEDM_CW - 1));

int sign_extend(uint32_t v) {
  const uint32_t m = 1u << (VEDM_CW - 1);
  v &= (m << 1) - 1;
  return static_cast<int>(v ^ m) - static_cast<int>(m);
}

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

  // Streams one frame; returns "" or the first problem. in_pct / out_pct: chance (percent) that
  // the source offers a pixel / the sink takes one in a cycle. `cycles` gets first input to last
  // output, inclusive.
  std::string run(const hls_check::frame_case& c, int in_pct, int out_pct, uint64_t& cycles) {
    if (c.w == 0) return c.name + ": the core run failed";
    m_.cfg_w = static_cast<uint16_t>(c.w);
    m_.cfg_h = static_cast<uint16_t>(c.h);
    const size_t n = c.classes.size();
    size_t sent = 0, got = 0;
    uint64_t first = 0, t = 0;
    std::uniform_int_distribution<int> pct(0, 99);
    const uint64_t limit = 40 * static_cast<uint64_t>(n) + 1000;
    while (got < n) {
      if (++t > limit) return c.name + ": timeout after " + std::to_string(got) + " outputs";
      m_.in_valid = sent < n && pct(rng_) < in_pct;
      m_.in_class = m_.in_valid ? c.classes[sent] : static_cast<uint8_t>(rng_() & 3);  // noise when idle
      m_.out_ready = pct(rng_) < out_pct;
      m_.clk = 0;
      m_.eval();
      const bool in_fire = m_.in_valid && m_.in_ready;
      const bool out_fire = m_.out_valid && m_.out_ready;
      const int dx = sign_extend(m_.out_dx), dy = sign_extend(m_.out_dy);
      const bool last = m_.out_last;
      m_.clk = 1;
      m_.eval();
      if (in_fire) {
        if (sent == 0) first = t;
        ++sent;
      }
      if (!out_fire) continue;
      const size_t p = got;
      const int want_dx = c.dx[p] == -32768 ? none_rtl : c.dx[p];
      const int want_dy = c.dy[p] == -32768 ? none_rtl : c.dy[p];
      if (dx != want_dx || dy != want_dy) {
        return c.name + ": pixel (" + std::to_string(p % static_cast<size_t>(c.w)) + "," +
               std::to_string(p / static_cast<size_t>(c.w)) + ") rtl (" + std::to_string(dx) + "," +
               std::to_string(dy) + ") core (" + std::to_string(want_dx) + "," + std::to_string(want_dy) +
               ")";
      }
      if (last != (got + 1 == n)) return c.name + ": out_last at output " + std::to_string(got);
      ++got;
    }
    cycles = t - first + 1;
    return sent == n ? "" : c.name + ": outputs ended before all inputs were taken";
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
};

}  // namespace

int main(int argc, char** argv) {
  const std::string maps = argc > 1 ? argv[1] : "tests/data/maps";
  auto cases = hls_check::standard_cases(VEDM_W, VEDM_H, 40, maps);
  for (uint32_t s = 0; s < 6; ++s)
    cases.push_back(hls_check::random_case(900 + s, 1 + static_cast<int>(s % 3), VEDM_H, 20, false));
  int repeated = 0;
  for (const auto& c : cases) repeated += c.pairs > 1;
  if (repeated < 8) {
    printf("FAIL only %d frames need a repeated pair of passes\n", repeated);
    return 1;
  }
  bench b(7);
  int failures = 0;
  size_t pixels = 0;
  for (size_t i = 0; i < cases.size(); ++i) {
    uint64_t cycles = 0;
    const int in_pct = i % 4 == 0 ? 100 : 70, out_pct = i % 4 == 1 ? 100 : 60;
    const std::string diff = b.run(cases[i], in_pct, out_pct, cycles);
    if (!diff.empty()) {
      printf("FAIL %s\n", diff.c_str());
      ++failures;
    }
    pixels += cases[i].classes.size();
    if (getenv("VEDM_TB_TRACE"))
      fprintf(stderr, "%zu %s %llu %s\n", i, cases[i].name.c_str(), static_cast<unsigned long long>(cycles),
              diff.c_str());
  }
  // Throughput: a full frame, no bubbles, that one pair of passes completes. The design's
  // claim is 5 clocks per pixel (two sub-passes per pass, one pixel per clock each, and the
  // read-out) plus one turnaround per row and a fill of a few clocks.
  const hls_check::frame_case full = hls_check::random_case(4242, VEDM_W, VEDM_H, 10, false, true);
  uint64_t cycles = 0;
  const std::string diff = b.run(full, 100, 100, cycles);
  const uint64_t steps = 5ull * VEDM_W * VEDM_H + VEDM_H;
  if (!diff.empty() || full.pairs != 1 || cycles > steps + 4) {
    printf("FAIL full frame: %s cycles %llu\n", diff.c_str(), static_cast<unsigned long long>(cycles));
    ++failures;
  }
  printf(
      "vedm_stream W=%d H=%d CW=%d: %zu frames (%d with a repeated pair), %zu pixels with bubbles, %d "
      "failures\n",
      VEDM_W, VEDM_H, VEDM_CW, cases.size(), repeated, pixels, failures);
  printf("full %dx%d frame without bubbles: %llu cycles = 5*w*h + h + %llu (first input to last output)\n",
         VEDM_W, VEDM_H, static_cast<unsigned long long>(cycles),
         static_cast<unsigned long long>(cycles - steps));
  printf("%s\n", failures ? "FAIL" : "PASS");
  return failures ? 1 : 0;
}
