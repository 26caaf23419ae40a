#include "topogrid_host/numbers.h"

#include <errno.h>
#include <math.h>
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

}  // namespace topogrid_host
