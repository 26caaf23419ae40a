// The workspace made ahead, its pages touched on a second thread (workspace_ahead.h).
#include "topogrid_host/workspace_ahead.h"

#include <system_error>
#include <utility>

#include "run_clock.h"
#include "topogrid_host/pipeline.h"

namespace topogrid_host {

workspace_ahead::~workspace_ahead() {
  finish();
}

void workspace_ahead::start(int32_t width, int32_t height) {
  finish();
  storage_ = big_buffer<topogrid::cell<int16_t>>(static_cast<size_t>(width) * static_cast<size_t>(height));
  width_ = width;
  height_ = height;
  char* const bytes = reinterpret_cast<char*>(storage_.data());
  const size_t size = storage_.size() * sizeof(topogrid::cell<int16_t>);
  try {
    toucher_ = std::thread([this, bytes, size] {
      const auto t = clock_type::now();
      // One write a 4 KiB page faults it in (a whole huge page where the kernel gave one).
      for (size_t i = 0; i < size; i += 4096) static_cast<volatile char*>(bytes)[i] = 0;
      touch_us_ = micros_since(t);
    });
  } catch (const std::system_error&) {
    // No second thread: the core touches the pages itself, as without workspace_ahead.
  }
}

void workspace_ahead::finish() {
  if (toucher_.joinable()) toucher_.join();
}

big_buffer<topogrid::cell<int16_t>> workspace_ahead::take(int32_t width, int32_t height,
                                                          step_times_us& times) {
  const auto t = clock_type::now();
  finish();
  times.ahead_wait = micros_since(t);
  times.ahead_touch = touch_us_;
  if (width != width_ || height != height_) return {};
  width_ = height_ = 0;
  return std::move(storage_);
}

}  // namespace topogrid_host
