#ifndef TOPOGRID_FUZZ_SUPPORT_H
#define TOPOGRID_FUZZ_SUPPORT_H
// Shared by the fuzz targets: a reader that turns the fuzzer's bytes into parameters (running
// out of bytes gives zeros, so every input is a valid case), and the invariant check that
// aborts, so that libFuzzer (or the replay driver) reports the input that broke it.
#include <stddef.h>
#include <stdint.h>

#include <cstdio>
#include <cstdlib>

namespace topogrid_fuzz {

class byte_reader {
 public:
  byte_reader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  uint8_t u8() { return pos_ < size_ ? data_[pos_++] : 0; }
  uint16_t u16() { return static_cast<uint16_t>(u8() | (u8() << 8)); }
  uint32_t u32() { return static_cast<uint32_t>(u16()) | (static_cast<uint32_t>(u16()) << 16); }
  // The bytes not read yet.
  const uint8_t* rest() const { return data_ + pos_; }
  size_t rest_size() const { return pos_ < size_ ? size_ - pos_ : 0; }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

[[noreturn]] inline void invariant_failed(const char* what, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: invariant failed: %s\n", file, line, what);
  std::abort();
}

}  // namespace topogrid_fuzz

#define FUZZ_CHECK(cond)                                                       \
  do {                                                                         \
    if (!(cond)) ::topogrid_fuzz::invariant_failed(#cond, __FILE__, __LINE__); \
  } while (0)

#endif
