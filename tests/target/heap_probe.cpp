// Negative control for the no-heap guarantee: a firmware image that calls malloc. Its link
// must fail (no C library, no _sbrk, no `end`); the test target.no_heap_link checks that.
#include <stddef.h>

// Declared here: the RISC-V toolchain ships no C library headers.
extern "C" void* malloc(size_t size);
extern "C" void free(void* p);

void* volatile g_kept;  // the pointer escapes, so the allocation cannot be elided

int main() {
  g_kept = malloc(16);
  return g_kept != nullptr ? 0 : 1;
}
