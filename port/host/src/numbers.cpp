#include "topogrid_host/numbers.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

namespace topogrid_host {

bool parse_decimal(const std::string& text, double& value) {
  size_t i = 0;
  const size_t n = text.size();
  auto digits = [&]() {
    const size_t start = i;
    while (i < n && text[i] >= '0' && text[i] <= '9') ++i;
    return i - start;
  };
  if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
  size_t mantissa = digits();
  if (i < n && text[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  if (i != n) return false;
  // The syntax is checked above; strtod only converts ("C" locale digits: the syntax admits no
  // locale-specific decimal mark, and the host tools never call setlocale).
  errno = 0;
  char* end = nullptr;
  const double v = strtod(text.c_str(), &end);
  if (end != text.c_str() + n || !std::isfinite(v)) return false;
  value = v;
  return true;
}

bool parse_memory_size(const std::string& text, uint64_t& bytes) {
  size_t digits = 0;
  uint64_t v = 0;
  while (digits < text.size() && text[digits] >= '0' && text[digits] <= '9') {
    const uint64_t d = static_cast<uint64_t>(text[digits] - '0');
    if (v > (UINT64_MAX - d) / 10) return false;
    v = v * 10 + d;
    ++digits;
  }
  if (digits == 0 || text.size() > digits + 1) return false;
  int shift = 0;
  if (text.size() == digits + 1) {
    switch (text[digits]) {
      case 'K':
      case 'k':
        shift = 10;
        break;
      case 'M':
      case 'm':
        shift = 20;
        break;
      case 'G':
      case 'g':
        shift = 30;
        break;
      case 'T':
      case 't':
        shift = 40;
        break;
      default:
        return false;
    }
  }
  if (shift && v > (UINT64_MAX >> shift)) return false;
  bytes = v << shift;
  return true;
}

std::string number_text(double v) {
  char text[32];
  if (within(v, -1e15, 1e15) && v == floor(v))
    snprintf(text, sizeof text, "%lld", static_cast<long long>(v));
  else
    snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace topogrid_host
