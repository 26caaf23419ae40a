// The runner of the board's build of the variant suite (CppUTest/TestHarness.h here): runs every
// TEST in turn, reports each failure as CppUTest does (file, line, test, message) and a summary,
// and returns the number of failed tests, which the port hands to QEMU as its exit status.
#include <setjmp.h>
#include <stdio.h>
#include <string.h>

#include "CppUTest/TestHarness.h"
#include "hosted.h"
#include "topogrid/port.h"

namespace topogrid_harness {
namespace {

registered_test* g_tests = nullptr;  // the last registered first, as CppUTest runs them
const registered_test* g_current = nullptr;
unsigned long g_checks = 0;
// A failed check jumps back to the runner: the rest of the test does not run. What the test had
// allocated stays allocated (no destructor runs), a cost only a failing run pays.
jmp_buf g_end_of_test;

void write(const char* text) {
  topogrid_port_write(text);
}

// The first lines of a failure: where, which test, and the check's message if it has one.
void report(const char* text, const char* file, size_t line) {
  char head[200];
  snprintf(head, sizeof head, "\n%s:%lu: error: Failure in TEST(%s, %s)\n", file,
           static_cast<unsigned long>(line), g_current->group, g_current->name);
  write(head);
  if (text != nullptr) {
    write("\tMessage: ");
    write(text);
    write("\n");
  }
}

[[noreturn]] void end_test() {
  longjmp(g_end_of_test, 1);
}

[[noreturn]] void fail_equal(const char* expected, const char* actual, const char* text, const char* file,
                             size_t line) {
  report(text, file, line);
  write("\texpected <");
  write(expected);
  write(">\n\tbut was  <");
  write(actual);
  write(">\n");
  end_test();
}

template <typename V>
void check_numbers(V expected, V actual, const char* format, const char* text, const char* file,
                   size_t line) {
  ++g_checks;
  if (expected == actual) return;
  char want[24], got[24];
  snprintf(want, sizeof want, format, expected);
  snprintf(got, sizeof got, format, actual);
  fail_equal(want, got, text, file, line);
}

}  // namespace

registered_test::registered_test(const char* group_, const char* name_, const char* file_, size_t line_,
                                 test_function run_)
    : group(group_), name(name_), file(file_), line(line_), run(run_), next(g_tests) {
  g_tests = this;
}

void check(bool failed, const char* what, const char* text, const char* file, size_t line) {
  ++g_checks;
  if (!failed) return;
  report(text, file, line);
  write("\t");
  write(what);
  write("\n");
  end_test();
}

void check_longs(long expected, long actual, const char* text, const char* file, size_t line) {
  check_numbers(expected, actual, "%ld", text, file, line);
}

void check_unsigned(unsigned long expected, unsigned long actual, const char* text, const char* file,
                    size_t line) {
  check_numbers(expected, actual, "%lu", text, file, line);
}

void check_strings(const char* expected, const char* actual, const char* text, const char* file,
                   size_t line) {
  UtestShell::getCurrent()->assertEquals(strcmp(expected, actual) != 0, expected, actual, text, file, line);
}

int run_all() {
  static int tests = 0, failed = 0;  // static: kept across the jump back from a failure
  char line[200];
  for (const registered_test* t = g_tests; t != nullptr; t = t->next) {
    g_current = t;
    ++tests;
    snprintf(line, sizeof line, "TEST(%s, %s)\n", t->group, t->name);
    write(line);
    if (setjmp(g_end_of_test) == 0) {
      t->run();
    } else {
      ++failed;
    }
  }
  if (failed != 0) {
    snprintf(line, sizeof line, "\nErrors (%d failures, %d tests, %d ran, %lu checks)\n", failed, tests,
             tests, g_checks);
  } else {
    snprintf(line, sizeof line, "\nOK (%d tests, %d ran, %lu checks)\n", tests, tests, g_checks);
  }
  write(line);
  snprintf(line, sizeof line, "heap used %lu of %lu bytes, stack used %lu bytes\n",
           static_cast<unsigned long>(heap_used()), static_cast<unsigned long>(heap_size()),
           static_cast<unsigned long>(topogrid_port_stack_used()));
  write(line);
  return failed;
}

}  // namespace topogrid_harness

UtestShell* UtestShell::getCurrent() {
  static UtestShell shell;
  return &shell;
}

void UtestShell::assertEquals(bool failed, const char* expected, const char* actual, const char* text,
                              const char* file, size_t line) {
  ++topogrid_harness::g_checks;
  if (failed) topogrid_harness::fail_equal(expected, actual, text, file, line);
}

int main() {
  topogrid_port_init();
  return topogrid_harness::run_all();
}
