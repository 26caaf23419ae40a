#ifndef TOPOGRID_HOST_NUMBERS_H
#define TOPOGRID_HOST_NUMBERS_H
// One number syntax for the command line and the YAML: an optional sign, decimal digits with
// an optional fraction, an optional exponent; nothing around it. No hex (strtod's 0x1p3), no
// inf or nan, no padding, no digit separators. The value must also be finite as a double.
#include <stdint.h>

#include <string>

namespace topogrid_host {

// True and the value when `text` is such a number.
bool parse_decimal(const std::string& text, double& value);

// A memory size: decimal digits with an optional K, M, G or T suffix (powers of 1024), e.g.
// 800M (--max-memory). False when it is malformed or does not fit in 64 bits.
bool parse_memory_size(const std::string& text, uint64_t& bytes);

// A number as the user would have written it: integers plainly ("500", not "500.000000"),
// others by %g.
std::string number_text(double v);

// A double that is finite and lies within [lo, hi], so that converting it cannot overflow.
inline bool within(double v, double lo, double hi) {
  return v >= lo && v <= hi;  // false for NaN
}

}  // namespace topogrid_host

#endif
