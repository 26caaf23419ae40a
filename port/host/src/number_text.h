#ifndef TOPOGRID_HOST_NUMBER_TEXT_H
#define TOPOGRID_HOST_NUMBER_TEXT_H
// Numbers and strings as the graph outputs write them (graph JSON, node-link JSON, GraphML):
// appended to a std::string with std::to_chars, so a 4000x4000 map's graph is written without
// a DOM and without printf's locale work, and every format prints the same digits.
//
// Rounding (README.md, "Outputs"): pixel positions and lengths are multiples of
// 1/16 px and print exactly (4 decimals at most); square roots of integer squared distances
// print to 1/100 px; metres print to the decimals that resolve 1/16 px (metre_decimals), so a
// 0.05 m map gives 0.001 m and no float noise such as -0.025000000000000355.
#include <math.h>

#include <charconv>
#include <string>

namespace topogrid_host {

constexpr int q4_decimals = 4;    // 1/16 = 0.0625: exact in 4 decimals
constexpr int root_decimals = 2;  // sqrt of an integer: 1/100 px

// Decimals that resolve a 16th of a pixel in metres: 3 for 0.05 m/px, 2 for 1 m/px.
inline int metre_decimals(double resolution) {
  const double d = ceil(-log10(resolution / 16.0) - 1e-9);
  return d < 0 ? 0 : d > 12 ? 12 : static_cast<int>(d);
}

inline void put_int(std::string& out, long long v) {
  char buf[24];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

// Fixed decimals, trailing zeros dropped ("1.5", "2", never "-0").
inline void put_fixed(std::string& out, double v, int decimals) {
  char buf[64];
  std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (r.ec != std::errc()) {  // beyond 1e40 or so: never a map quantity, but stay valid JSON
    r = std::to_chars(buf, buf + sizeof buf, v);
  } else if (decimals > 0) {
    while (r.ptr[-1] == '0') --r.ptr;
    if (r.ptr[-1] == '.') --r.ptr;
  }
  const char* begin = buf;
  if (r.ptr - buf == 2 && buf[0] == '-' && buf[1] == '0') ++begin;
  out.append(begin, static_cast<size_t>(r.ptr - begin));
}

// The shortest digits that read back as the same double (the map's own numbers: 0.05, 0.196).
inline void put_shortest(std::string& out, double v) {
  char buf[32];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

// A JSON string: quotes, backslashes and control characters escaped; other bytes as given.
inline void put_json_string(std::string& out, const std::string& s) {
  static const char hex[] = "0123456789abcdef";
  out += '"';
  for (const char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20) {
      out += "\\u00";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  out += '"';
}

}  // namespace topogrid_host

#endif
