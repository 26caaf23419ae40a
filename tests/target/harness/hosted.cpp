// What the C and C++ libraries need from the board in the variant suite's image, and only there
// (the firmware images link no C library, so that any heap use fails to link): a heap in a
// static arena, stdout on the port's console, and the end of the run. The suite's sources use
// std::vector, std::string and snprintf as on the host; the core under test still uses none.
#include <errno.h>
#include <stddef.h>
#include <stdint.h>
#include <sys/stat.h>

#include "hosted.h"
#include "topogrid/port.h"

#ifndef TOPOGRID_HARNESS_HEAP_BYTES
#error "TOPOGRID_HARNESS_HEAP_BYTES must give the heap's size (tests/variants/CMakeLists.txt)"
#endif

namespace {

alignas(8) unsigned char g_heap[TOPOGRID_HARNESS_HEAP_BYTES];
size_t g_heap_used = 0;

[[noreturn]] void stop(const char* why) {
  topogrid_port_write("\nabort: ");
  topogrid_port_write(why);
  topogrid_port_write("\n");
  topogrid_port_exit(0xAB);
}

}  // namespace

size_t topogrid_harness::heap_used() {
  return g_heap_used;
}

size_t topogrid_harness::heap_size() {
  return sizeof g_heap;
}

extern "C" {

void* _sbrk(ptrdiff_t increment) {
  const size_t left = sizeof g_heap - g_heap_used;
  if (increment > 0 && static_cast<size_t>(increment) > left) {
    errno = ENOMEM;
    return reinterpret_cast<void*>(-1);
  }
  void* start = g_heap + g_heap_used;
  g_heap_used += static_cast<size_t>(increment);
  return start;
}

// stdout and stderr alike: the console takes NUL-terminated text, so a piece at a time.
int _write(int, const char* data, int size) {
  char piece[129];
  for (int done = 0; done < size;) {
    int n = 0;
    while (n < 128 && done + n < size) {
      piece[n] = data[done + n];
      ++n;
    }
    piece[n] = '\0';
    topogrid_port_write(piece);
    done += n;
  }
  return size;
}

int _read(int, char*, int) {
  return 0;
}

int _close(int) {
  return -1;
}

int _fstat(int, struct stat* st) {
  st->st_mode = S_IFCHR;
  return 0;
}

int _isatty(int) {
  return 1;
}

int _lseek(int, int, int) {
  return 0;
}

int _kill(int, int) {
  errno = EINVAL;
  return -1;
}

int _getpid() {
  return 1;
}

void _exit(int status) {
  topogrid_port_exit(status);
}

}  // extern "C"

// libstdc++'s reports of misuse and exhaustion, which would throw: without exceptions the run
// stops, with a status no test run gives.
namespace std {
void __throw_bad_alloc() {
  stop("out of memory (heap of TOPOGRID_HARNESS_HEAP_BYTES)");
}
void __throw_length_error(const char* what) {
  stop(what);
}
void __throw_logic_error(const char* what) {
  stop(what);
}
void __throw_out_of_range(const char* what) {
  stop(what);
}
void __throw_out_of_range_fmt(const char* what, ...) {
  stop(what);
}
void __throw_bad_array_new_length() {
  stop("bad array new length");
}
}  // namespace std
