// PGM reader: a small parser rather than libnetpbm. libnetpbm reports errors through
// pm_error, which exits the process unless a process-global jmp_buf is set, and a longjmp
// out of it leaks the library's row buffers and open FILE; and every PGM variant maps use
// (P5 8/16-bit, P2) is a few lines to read exactly. Every length is checked against the
// bytes actually present, and the size limits are checked on the header before allocating.
#include <ctype.h>

#include "file_bytes.h"
#include "topogrid_host/image.h"

namespace topogrid_host {
namespace {

struct pgm_cursor {
  const std::string& bytes;
  size_t pos = 0;

  bool at_end() const { return pos >= bytes.size(); }
  // Whitespace and '#' comments (to the end of the line) between header tokens.
  void skip_separators() {
    while (!at_end()) {
      const unsigned char c = static_cast<unsigned char>(bytes[pos]);
      if (c == '#') {
        while (!at_end() && bytes[pos] != '\n' && bytes[pos] != '\r') ++pos;
      } else if (isspace(c)) {
        ++pos;
      } else {
        break;
      }
    }
  }
  // A decimal number of at most 10 digits; false when there is none or it is too long.
  bool number(int64_t& out) {
    skip_separators();
    size_t digits = 0;
    out = 0;
    while (!at_end() && isdigit(static_cast<unsigned char>(bytes[pos]))) {
      if (++digits > 10) return false;
      out = out * 10 + (bytes[pos] - '0');
      ++pos;
    }
    if (digits == 0) return false;
    // A number must end at a separator or at the end of the file (P2 last sample).
    return at_end() || isspace(static_cast<unsigned char>(bytes[pos])) || bytes[pos] == '#';
  }
};

}  // namespace

result<image> read_pgm(const std::string& path) {
  using R = result<image>;
  result<std::string> file = read_file_bytes(path);
  if (!file.ok()) return R::failure(file.error);
  const std::string& bytes = file.value;
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2'))
    return R::failure(file_error(path, "not a PGM file (expected P5 or P2)"));
  const bool binary = bytes[1] == '5';
  pgm_cursor in{bytes, 2};
  int64_t w = 0, h = 0, maxval = 0;
  if (!in.number(w) || !in.number(h) || !in.number(maxval))
    return R::failure(file_error(path, "malformed PGM header"));
  const std::string size_problem = check_image_size(w, h);
  if (!size_problem.empty()) return R::failure(file_error(path, size_problem));
  if (maxval < 1 || maxval > 65535) return R::failure(file_error(path, "PGM maxval out of 1..65535"));

  image img;
  img.width = static_cast<int32_t>(w);
  img.height = static_cast<int32_t>(h);
  img.channels = 1;
  img.maxval = static_cast<uint32_t>(maxval);
  const size_t count = static_cast<size_t>(w) * static_cast<size_t>(h);

  if (binary) {
    // Exactly one whitespace byte separates maxval from the raster.
    if (in.at_end()) return R::failure(file_error(path, "truncated PGM (no pixel data)"));
    ++in.pos;
    const size_t sample_bytes = maxval > 255 ? 2 : 1;
    const size_t need = count * sample_bytes;
    if (bytes.size() - in.pos < need) return R::failure(file_error(path, "truncated PGM pixel data"));
    img.samples.resize(count);
    const unsigned char* p = reinterpret_cast<const unsigned char*>(bytes.data()) + in.pos;
    for (size_t i = 0; i < count; ++i) {
      // 16-bit samples are big-endian (netpbm).
      const uint32_t v = sample_bytes == 2 ? (uint32_t(p[2 * i]) << 8) | p[2 * i + 1] : p[i];
      if (v > img.maxval) return R::failure(file_error(path, "PGM sample above maxval"));
      img.samples[i] = static_cast<uint16_t>(v);
    }
  } else {
    // Every plain sample takes a digit and a separator (the last one may end the file): a header
    // that claims more than the file can hold is refused before anything is allocated.
    if ((bytes.size() - in.pos + 1) / 2 < count)
      return R::failure(file_error(path, "truncated PGM pixel data"));
    img.samples.resize(count);
    for (size_t i = 0; i < count; ++i) {
      int64_t v = 0;
      in.skip_separators();
      if (in.at_end()) return R::failure(file_error(path, "truncated PGM pixel data"));
      if (!in.number(v)) return R::failure(file_error(path, "malformed PGM sample"));
      if (v > maxval) return R::failure(file_error(path, "PGM sample above maxval"));
      img.samples[i] = static_cast<uint16_t>(v);
    }
  }
  return R::success(std::move(img));
}

std::string check_image_size(int64_t width, int64_t height) {
  if (width < 1 || height < 1)
    return "image size " + std::to_string(width) + "x" + std::to_string(height) + " is empty";
  if (width > max_image_side || height > max_image_side)
    return "image size " + std::to_string(width) + "x" + std::to_string(height) + " over the limit (side > " +
           std::to_string(max_image_side) + ")";
  if (width * height > max_image_pixels)
    return "image size " + std::to_string(width) + "x" + std::to_string(height) +
           " over the limit (more than 2^28 pixels)";
  return "";
}

static bool ends_with_ci(const std::string& s, const char* suffix) {
  const std::string suf(suffix);
  if (s.size() < suf.size()) return false;
  for (size_t i = 0; i < suf.size(); ++i)
    if (tolower(static_cast<unsigned char>(s[s.size() - suf.size() + i])) != suf[i]) return false;
  return true;
}

result<image> read_image(const std::string& path) {
  if (ends_with_ci(path, ".png")) return read_png(path);
  if (ends_with_ci(path, ".pgm")) return read_pgm(path);
  // Unknown extension: look at the magic bytes (read_file_bytes gives missing-file errors).
  const result<std::string> bytes = read_file_bytes(path);
  if (!bytes.ok()) return result<image>::failure(bytes.error);
  const std::string& b = bytes.value;
  if (b.size() >= 2 && static_cast<unsigned char>(b[0]) == 0x89 && b[1] == 'P') return read_png(path);
  if (b.size() >= 2 && b[0] == 'P') return read_pgm(path);
  return result<image>::failure(file_error(path, "unknown image format (expected PGM or PNG)"));
}

}  // namespace topogrid_host
