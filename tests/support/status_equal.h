#ifndef TOPOGRID_TESTS_STATUS_EQUAL_H
#define TOPOGRID_TESTS_STATUS_EQUAL_H
// STATUS_EQUAL(expected, actual): the one way the tests assert a status, for the C++
// topogrid::status and the C API's topogrid_status alike. Each side is evaluated once; a
// failure prints both by name and value ("expected <bad_size (-1)> but was <ok (0)>").
#include <CppUTest/TestHarness.h>
#include <stdint.h>
#include <stdio.h>

#include "topogrid/status.h"

namespace topogrid_test {

struct status_value {
  long value;
};

inline status_value as_status(topogrid::status s) {
  return status_value{static_cast<int8_t>(s)};
}
inline status_value as_status(long s) {
  return status_value{s};
}

struct status_text {
  char text[48];
  explicit status_text(status_value s) {
    const char* name = s.value >= INT8_MIN && s.value <= INT8_MAX
                           ? topogrid::status_name(static_cast<topogrid::status>(s.value))
                           : "unknown_status";
    snprintf(text, sizeof text, "%s (%ld)", name, s.value);
  }
};

inline void status_equal(status_value expected, status_value actual, const char* file, size_t line) {
  UtestShell::getCurrent()->assertEquals(expected.value != actual.value, status_text(expected).text,
                                         status_text(actual).text, "status", file, line);
}

}  // namespace topogrid_test

#define STATUS_EQUAL(expected, actual)                                                              \
  topogrid_test::status_equal(topogrid_test::as_status(expected), topogrid_test::as_status(actual), \
                              __FILE__, __LINE__)

#endif
