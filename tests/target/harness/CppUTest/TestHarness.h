#ifndef TOPOGRID_TARGET_HARNESS_TEST_HARNESS_H
#define TOPOGRID_TARGET_HARNESS_TEST_HARNESS_H
// The subset of CppUTest's TestHarness.h that the variant suite (tests/variants) uses, for the
// boards. The CppUTest the build finds is the distribution's host library (x86-64 archives
// only), and CppUTest's own platform layer wants a hosted system (processes, clocks, files), so
// this header stands in for it on the include path of the board's image (tests/variants/
// CMakeLists.txt) and the suite's sources stay the same on the host and on a board
// (docs/design.md, "How the core is organised"). Same macros, same meaning: a failed check
// reports the file, the line and the test, and ends that test; the run goes on with the next
// one, and the image exits with the number of failed tests (0 = pass).
#include <stddef.h>

namespace topogrid_harness {

using test_function = void (*)();

// One TEST: linked into the list the runner walks, by a static object of each test.
struct registered_test {
  const char* group;
  const char* name;
  const char* file;
  size_t line;
  test_function run;
  registered_test* next;
  registered_test(const char* group, const char* name, const char* file, size_t line, test_function run);
};

// Counts a check; on `failed`, reports and ends the current test (does not return).
void check(bool failed, const char* what, const char* text, const char* file, size_t line);
void check_longs(long expected, long actual, const char* text, const char* file, size_t line);
void check_unsigned(unsigned long expected, unsigned long actual, const char* text, const char* file,
                    size_t line);
void check_strings(const char* expected, const char* actual, const char* text, const char* file, size_t line);

// Runs every registered test; returns the number that failed.
int run_all();

}  // namespace topogrid_harness

// The base of every TEST_GROUP; a group may define setup() and teardown() of its own.
class Utest {
 public:
  void setup() {}
  void teardown() {}
};

// UtestShell::getCurrent()->assertEquals(...), as tests/support/status_equal.h calls it.
class UtestShell {
 public:
  static UtestShell* getCurrent();
  void assertEquals(bool failed, const char* expected, const char* actual, const char* text, const char* file,
                    size_t line);
};

#define TEST_GROUP(group) struct TEST_GROUP_CppUTestGroup##group : public ::Utest

#define TEST(group, name)                                                        \
  struct TEST_##group##_##name##_Test : public TEST_GROUP_CppUTestGroup##group { \
    void testBody();                                                             \
  };                                                                             \
  static void TEST_##group##_##name##_run() {                                    \
    TEST_##group##_##name##_Test test;                                           \
    test.setup();                                                                \
    test.testBody();                                                             \
    test.teardown();                                                             \
  }                                                                              \
  static ::topogrid_harness::registered_test TEST_##group##_##name##_registered( \
      #group, #name, __FILE__, __LINE__, TEST_##group##_##name##_run);           \
  void TEST_##group##_##name##_Test::testBody()

#define CHECK_TEXT(condition, text) \
  ::topogrid_harness::check(!(condition), "CHECK(" #condition ") failed", (text), __FILE__, __LINE__)
#define CHECK(condition) CHECK_TEXT(condition, nullptr)
#define CHECK_TRUE(condition) \
  ::topogrid_harness::check(!(condition), "CHECK_TRUE(" #condition ") failed", nullptr, __FILE__, __LINE__)
#define FAIL(text) ::topogrid_harness::check(true, "FAIL", (text), __FILE__, __LINE__)
#define LONGS_EQUAL_TEXT(expected, actual, text)                                                            \
  ::topogrid_harness::check_longs(static_cast<long>(expected), static_cast<long>(actual), (text), __FILE__, \
                                  __LINE__)
#define LONGS_EQUAL(expected, actual) LONGS_EQUAL_TEXT(expected, actual, nullptr)
#define UNSIGNED_LONGS_EQUAL_TEXT(expected, actual, text)                  \
  ::topogrid_harness::check_unsigned(static_cast<unsigned long>(expected), \
                                     static_cast<unsigned long>(actual), (text), __FILE__, __LINE__)
#define UNSIGNED_LONGS_EQUAL(expected, actual) UNSIGNED_LONGS_EQUAL_TEXT(expected, actual, nullptr)
#define STRCMP_EQUAL_TEXT(expected, actual, text) \
  ::topogrid_harness::check_strings((expected), (actual), (text), __FILE__, __LINE__)
#define STRCMP_EQUAL(expected, actual) STRCMP_EQUAL_TEXT(expected, actual, nullptr)

#endif
