#ifndef TOPOGRID_WEB_TO_CHARS_DOUBLE_H
#define TOPOGRID_WEB_TO_CHARS_DOUBLE_H
// std::to_chars for double, which the host's writers use (port/host/src/number_text.h) and
// emscripten 3.1.6's libc++ lacks (only its integer overloads exist). Included ahead of every
// host file of the wasm module (web/CMakeLists.txt). The texts are the C++17 ones, as the
// host's libstdc++ writes them:
//  - fixed with a precision: printf's "%.*f", exact decimal rounding of the binary value
//    (musl's printf, like glibc's, rounds the exact value);
//  - shortest: the fewest significant digits that read back as the same double (the
//    correctly rounded ones, found by trying 1 to 17 digits), written in the style of "%f" or
//    "%e", whichever is shorter, "%f" on a tie.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>

namespace std {

inline to_chars_result topogrid_web_copy(char* first, char* last, const char* text, size_t n) {
  if (n > static_cast<size_t>(last - first)) return {last, errc::value_too_large};
  memcpy(first, text, n);
  return {first + n, errc()};
}

inline to_chars_result to_chars(char* first, char* last, double v, chars_format, int precision) {
  // The common case without printf: v * 10^precision rounds to an integer N below 2^50. The
  // exact product is then within 2^-4 of N (half an ulp), so N is also the exact value rounded
  // to the nearest integer, and N / 10^precision the exact decimal rounding of v: N's digits
  // with the point put in. (Multiples of 1/16 px at 4 decimals are exact products.)
  static const double powers[] = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12};
  if (precision >= 0 && precision <= 12) {
    const double scaled = v * powers[precision];
    if (fabs(scaled) < 1125899906842624.0 && scaled == trunc(scaled)) {  // 2^50
      char digits[32];
      int n = 0;
      unsigned long long u = static_cast<unsigned long long>(fabs(scaled));
      do {
        digits[n++] = static_cast<char>('0' + u % 10u);
        u /= 10u;
      } while (u != 0);
      while (n <= precision) digits[n++] = '0';  // at least one digit before the point
      char text[48];
      int k = 0;
      if (signbit(v)) text[k++] = '-';  // "-0.000" for a negative v that rounds to zero, as printf
      for (int i = n - 1; i >= 0; --i) {
        text[k++] = digits[i];
        if (i == precision && precision > 0) text[k++] = '.';
      }
      return topogrid_web_copy(first, last, text, static_cast<size_t>(k));
    }
  }
  char text[400];  // DBL_MAX in %f has 309 integer digits; the host asks for at most 12 decimals
  const int n = snprintf(text, sizeof text, "%.*f", precision, v);
  if (n < 0 || n >= static_cast<int>(sizeof text)) return {last, errc::value_too_large};
  return topogrid_web_copy(first, last, text, static_cast<size_t>(n));
}

inline to_chars_result to_chars(char* first, char* last, double v) {
  if (isnan(v)) return topogrid_web_copy(first, last, signbit(v) ? "-nan" : "nan", signbit(v) ? 4 : 3);
  if (isinf(v)) return topogrid_web_copy(first, last, v < 0 ? "-inf" : "inf", v < 0 ? 4 : 3);
  if (v == 0) return topogrid_web_copy(first, last, signbit(v) ? "-0" : "0", signbit(v) ? 2 : 1);
  char e[48];
  for (int p = 1; p <= 17; ++p) {
    snprintf(e, sizeof e, "%.*e", p - 1, v);
    if (strtod(e, nullptr) == v) break;
  }
  // e: [-]d[.ddd]e(+|-)XX
  const char* s = e;
  const bool negative = *s == '-';
  if (negative) ++s;
  char digits[24];
  int count = 0;
  for (; *s != 'e'; ++s)
    if (*s != '.') digits[count++] = *s;
  const int exponent = atoi(s + 1);
  char sci[48], fixed[400];
  int ns = 0, nf = 0;
  if (negative) sci[ns++] = fixed[nf++] = '-';
  sci[ns++] = digits[0];
  if (count > 1) {
    sci[ns++] = '.';
    for (int i = 1; i < count; ++i) sci[ns++] = digits[i];
  }
  ns += snprintf(sci + ns, sizeof sci - static_cast<size_t>(ns), "e%c%02d", exponent < 0 ? '-' : '+',
                 exponent < 0 ? -exponent : exponent);
  if (exponent >= 0) {
    for (int i = 0; i <= exponent; ++i) fixed[nf++] = i < count ? digits[i] : '0';
    if (count > exponent + 1) {
      fixed[nf++] = '.';
      for (int i = exponent + 1; i < count; ++i) fixed[nf++] = digits[i];
    }
  } else {
    fixed[nf++] = '0';
    fixed[nf++] = '.';
    for (int i = 0; i < -exponent - 1; ++i) fixed[nf++] = '0';
    for (int i = 0; i < count; ++i) fixed[nf++] = digits[i];
  }
  return nf <= ns ? topogrid_web_copy(first, last, fixed, static_cast<size_t>(nf))
                  : topogrid_web_copy(first, last, sci, static_cast<size_t>(ns));
}

}  // namespace std

#endif
