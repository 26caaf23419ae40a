#ifndef TOPOGRID_HLS_STREAM_H
#define TOPOGRID_HLS_STREAM_H
// The pixel stream of the HLS kernel. Under an HLS tool it is hls::stream<T>; everywhere else a
// small fixed-capacity FIFO with the same member functions (read, write, empty, full, size), so
// the kernel's source is the same in C simulation and in synthesis.
//
// C simulation runs the kernel to completion in one call, so the testbench's FIFOs must hold a
// whole frame: the capacity is a template parameter, and the caller owns the object.
#include <stddef.h>
#include <stdint.h>

#if defined(__SYNTHESIS__) || defined(TOPOGRID_HAVE_HLS_STREAM)
#include <hls_stream.h>
namespace topogrid_hls {
template <typename T, size_t CAPACITY = 2>
using stream = hls::stream<T>;
}  // namespace topogrid_hls
#else
namespace topogrid_hls {

template <typename T, size_t CAPACITY = 2>
class stream {
 public:
  bool empty() const { return count_ == 0; }
  bool full() const { return count_ == CAPACITY; }
  size_t size() const { return count_; }

  // As hls::stream, reading an empty stream or writing a full one is the caller's bug; here it
  // is caught (reads give T(), writes are dropped) and counted, so a testbench can check it.
  T read() {
    if (empty()) {
      ++misuse_;
      return T();
    }
    const T v = slots_[head_];
    head_ = (head_ + 1) % CAPACITY;
    --count_;
    return v;
  }
  void write(const T& v) {
    if (full()) {
      ++misuse_;
      return;
    }
    slots_[(head_ + count_) % CAPACITY] = v;
    ++count_;
  }
  uint32_t misuse() const { return misuse_; }

 private:
  T slots_[CAPACITY];
  size_t head_ = 0;
  size_t count_ = 0;
  uint32_t misuse_ = 0;
};

}  // namespace topogrid_hls
#endif

#endif
