#ifndef TOPOGRID_HOST_RESULT_H
#define TOPOGRID_HOST_RESULT_H
// A value or one error line ("FILE: problem"). Host readers return this instead of throwing,
// so the command line can print the line and exit without a stack of catch blocks.
#include <string>
#include <utility>

namespace topogrid_host {

template <typename T>
struct result {
  T value{};
  std::string error;  // empty on success
  bool ok() const { return error.empty(); }

  static result success(T v) {
    result r;
    r.value = std::move(v);
    return r;
  }
  static result failure(std::string message) {
    result r;
    r.error = std::move(message);
    return r;
  }
};

}  // namespace topogrid_host

#endif
