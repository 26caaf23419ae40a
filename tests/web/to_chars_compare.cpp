// web/src/to_chars_double.h against the host's libstdc++: prints std::to_chars of 60 000
// doubles (fixed at 0 to 12 decimals, and shortest) of the kinds the writers print (16ths of
// a pixel, world coordinates at 0.05 m/px, metres of 16ths, square roots) and of random bit
// patterns. Built for the host (the reference) and for wasm32 with the header included ahead
// (tests/web/CMakeLists.txt); the two outputs must be equal byte for byte.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>

int main() {
  std::mt19937_64 rng(42);
  for (int i = 0; i < 60000; ++i) {
    double v = 0;
    switch (i % 5) {
      case 0: v = static_cast<double>(static_cast<int64_t>(rng() % 2000000) - 1000000) / 16.0; break;
      case 1: v = -12.5 + (static_cast<double>(rng() % 100000) + 0.5) * 0.05; break;
      case 2: v = static_cast<double>(rng() % 1000000) * 0.0625 * 0.05; break;
      case 3: v = std::sqrt(static_cast<double>(rng() % 100000)); break;
      default: {
        const uint64_t bits = rng();
        std::memcpy(&v, &bits, sizeof v);
        if (!std::isfinite(v) || std::fabs(v) > 1e15) v = 1e-7 * static_cast<double>(rng() % 1000);
      }
    }
    char text[512];
    std::to_chars_result r = std::to_chars(text, text + sizeof text - 1, v, std::chars_format::fixed,
                                           static_cast<int>(rng() % 13));
    *r.ptr = '\0';
    std::printf("%s ", text);
    r = std::to_chars(text, text + sizeof text - 1, v);
    *r.ptr = '\0';
    std::printf("%s\n", text);
  }
  return 0;
}
