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
#include <stdint.h>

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

// Decimal digits of v < 100000 at `p` (as std::to_chars writes them); returns the end. Two
// digits per table look-up: the pixel lists of a large graph are millions of these.
inline char* put_digits(char* p, uint32_t v) {
  static const char pairs[] =
      "0001020304050607080910111213141516171819202122232425262728293031323334353637383940414243444546474849"
      "5051525354555657585960616263646566676869707172737475767778798081828384858687888990919293949596979899";
  auto two = [&](uint32_t d) {
    p[0] = pairs[2 * d];
    p[1] = pairs[2 * d + 1];
    p += 2;
  };
  if (v < 10) {
    *p++ = static_cast<char>('0' + v);
  } else if (v < 100) {
    two(v);
  } else if (v < 1000) {
    *p++ = static_cast<char>('0' + v / 100);
    two(v % 100);
  } else if (v < 10000) {
    two(v / 100);
    two(v % 100);
  } else {
    *p++ = static_cast<char>('0' + v / 10000);
    two(v / 100 % 100);
    two(v % 100);
  }
  return p;
}

// put_fixed(out, v_q4 / 16.0, q4_decimals) in integer arithmetic, the same text: a 16th of a
// pixel is exactly 625 ten-thousandths, so the 4 decimals are exact and no rounding differs.
inline void put_q4(std::string& out, int64_t v_q4) {  // |v_q4| < 2^40: a graph's 32-bit fields
  char buf[24];
  char* p = buf;
  if (v_q4 < 0) *p++ = '-';  // never "-0": a negative value is at least 1/16 away from 0
  const uint64_t e4 = (v_q4 < 0 ? 0u - uint64_t(v_q4) : uint64_t(v_q4)) * 625u;
  p = std::to_chars(p, buf + sizeof buf, e4 / 10000u).ptr;
  uint32_t frac = static_cast<uint32_t>(e4 % 10000u);
  if (frac) {
    *p++ = '.';
    int digits = 4;
    while (frac % 10u == 0) {
      frac /= 10u;
      --digits;
    }
    for (int i = digits - 1; i >= 0; --i, frac /= 10u) p[i] = static_cast<char>('0' + frac % 10u);
    p += digits;
  }
  out.append(buf, p);
}

// put_fixed(out, sqrt(squared), root_decimals) for integer squared distances, remembered: the
// clearances of a graph take few distinct values, and each formatting of a double costs some
// hundreds of instructions. The text is put_fixed's own, so a look-up changes no digit.
class root_texts {
 public:
  void put(std::string& out, uint32_t squared) {
    slot& s = slots_[squared % slot_count];
    if (!s.used || s.squared != squared) {
      std::string t;
      put_fixed(t, sqrt(static_cast<double>(squared)), root_decimals);
      s.used = true;
      s.squared = squared;
      s.length = static_cast<uint8_t>(t.size() < sizeof s.text ? t.size() : 0);
      if (s.length) t.copy(s.text, s.length);
      if (!s.length) {  // never for a uint32 (at most 65536 and 2 decimals); kept exact anyway
        s.used = false;
        out += t;
        return;
      }
    }
    out.append(s.text, s.length);
  }

 private:
  static constexpr uint32_t slot_count = 1024;
  struct slot {
    bool used = false;
    uint8_t length = 0;
    uint32_t squared = 0;
    char text[16];
  };
  slot slots_[slot_count];
};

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
