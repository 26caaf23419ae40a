// Negative control for check-symbols.sh: on a core without an FPU this needs soft-float
// helpers and malloc/free, so the check must fail on it. Never linked into anything.
#include <stddef.h>

// Declared here: the RISC-V toolchain ships no C library headers.
extern "C" void* malloc(size_t size);
extern "C" void free(void* p);

float* volatile g_probe_buffer;  // the pointer escapes, so malloc/free cannot be elided

extern "C" float rules_probe(float a, int n) {
  float* p = static_cast<float*>(malloc(sizeof(float)));
  g_probe_buffer = p;
  *p = a * static_cast<float>(n) + 0.5f;
  const float r = *p / 3.0f;
  free(g_probe_buffer);
  return r;
}
