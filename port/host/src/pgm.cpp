// PGM reader: a small parser rather than libnetpbm. libnetpbm reports errors through
// pm_error, which exits the process unless a process-global jmp_buf is set, and a longjmp
// out of it leaks the library's row buffers and open FILE; and every PGM variant maps use
// (P5 8/16-bit, P2) is a few lines to read exactly. The header is judged (size limits, the
// bytes the file holds, the caller's check) before the raster is allocated or read, and the
// raster is read row by row, never past what the header announces.
#include <ctype.h>

#include <vector>

#include "image_decode.h"

namespace topogrid_host {
namespace {

// A PGM header with comments longer than this is not a map.
constexpr uint64_t max_pgm_header_bytes = 65536;

// Buffered sequential reading of an input file.
class byte_stream {
 public:
  explicit byte_stream(input_file& f) : file_(f), buffer_(1 << 16) {}
  // The next byte, or -1 at the end of the file (or on a read error: failed() tells).
  int peek() {
    if (pos_ == end_ && !fill()) return -1;
    return buffer_[pos_];
  }
  int get() {
    const int c = peek();
    if (c >= 0) {
      ++pos_;
      ++consumed_;
    }
    return c;
  }
  bool read_exact(uint8_t* out, size_t n) {
    while (n > 0) {
      if (pos_ == end_ && !fill()) return false;
      const size_t take = end_ - pos_ < n ? end_ - pos_ : n;
      std::copy(buffer_.begin() + static_cast<std::ptrdiff_t>(pos_),
                buffer_.begin() + static_cast<std::ptrdiff_t>(pos_ + take), out);
      pos_ += take;
      consumed_ += take;
      out += take;
      n -= take;
    }
    return true;
  }
  bool failed() const { return failed_; }
  uint64_t consumed() const { return consumed_; }

 private:
  bool fill() {
    size_t got = 0;
    if (!file_.read(buffer_.data(), buffer_.size(), got)) failed_ = true;
    pos_ = 0;
    end_ = got;
    return got > 0;
  }
  input_file& file_;
  std::vector<uint8_t> buffer_;
  size_t pos_ = 0, end_ = 0;
  uint64_t consumed_ = 0;
  bool failed_ = false;
};

bool is_separator(int c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// Whitespace and '#' comments (to the end of the line) between tokens.
void skip_separators(byte_stream& in) {
  for (;;) {
    const int c = in.peek();
    if (c == '#') {
      while (in.peek() >= 0 && in.peek() != '\n' && in.peek() != '\r') in.get();
    } else if (is_separator(c)) {
      in.get();
    } else {
      return;
    }
  }
}

// A decimal number of at most 10 digits that ends at a separator, a comment or the end of the
// file (a P2 file's last sample).
bool read_number(byte_stream& in, int64_t& out) {
  skip_separators(in);
  size_t digits = 0;
  out = 0;
  while (in.peek() >= 0 && isdigit(in.peek())) {
    if (++digits > 10) return false;
    out = out * 10 + (in.get() - '0');
  }
  if (digits == 0) return false;
  const int next = in.peek();
  return next < 0 || is_separator(next) || next == '#';
}

}  // namespace

std::string decode_pgm(input_file& file, image_sink& sink) {
  const std::string& path = file.path();
  byte_stream in(file);
  const int p = in.get(), kind = in.get();
  if (p != 'P' || (kind != '5' && kind != '2')) return file_error(path, "not a PGM file (expected P5 or P2)");
  // The magic is a token of its own: "P540 40 255" is not a 40 x 255 image.
  if (!is_separator(in.peek()) && in.peek() != '#') return file_error(path, "malformed PGM header");
  const bool binary = kind == '5';
  int64_t w = 0, h = 0, maxval = 0;
  const bool header_ok = read_number(in, w) && read_number(in, h) && read_number(in, maxval);
  if (in.failed()) return file_error(path, "read error");
  if (in.consumed() > max_pgm_header_bytes) return file_error(path, "PGM header longer than 64 KiB");
  if (!header_ok) return file_error(path, "malformed PGM header");
  const std::string size_problem = check_image_size(w, h);
  if (!size_problem.empty()) return file_error(path, size_problem);
  if (maxval < 1 || maxval > 65535) return file_error(path, "PGM maxval out of 1..65535");

  const size_t width = static_cast<size_t>(w);
  const uint64_t count = static_cast<uint64_t>(w) * static_cast<uint64_t>(h);
  const size_t sample_bytes = maxval > 255 ? 2 : 1;
  // The raster must fit in the file before anything is allocated: P5 exactly, P2 at least a
  // digit and a separator per sample (the last one may end the file).
  const uint64_t left = file.size() > in.consumed() ? file.size() - in.consumed() : 0;
  if (binary ? left < 1 + count * sample_bytes : (left + 1) / 2 < count)
    return file_error(path,
                      binary && left == 0 ? "truncated PGM (no pixel data)" : "truncated PGM pixel data");

  image_header header;
  header.width = static_cast<int32_t>(w);
  header.height = static_cast<int32_t>(h);
  header.channels = 1;
  header.maxval = static_cast<uint32_t>(maxval);
  header.decode_bytes = width * (sample_bytes + sizeof(uint16_t)) + (1 << 16);
  const std::string refused = sink.header(header);
  if (!refused.empty()) return file_error(path, refused);

  std::vector<uint16_t> row(width);
  if (binary) {
    in.get();  // exactly one whitespace byte separates maxval from the raster
    std::vector<uint8_t> raw(width * sample_bytes);
    for (int32_t y = 0; y < header.height; ++y) {
      if (!in.read_exact(raw.data(), raw.size()))
        return file_error(path, in.failed() ? "read error" : "truncated PGM pixel data");
      if (sample_bytes == 1) {
        uint8_t highest = 0;  // a loop the compiler vectorises: no sample stored on the way
        for (size_t x = 0; x < width; ++x) highest = raw[x] > highest ? raw[x] : highest;
        if (highest > header.maxval) return file_error(path, "PGM sample above maxval");
        sink.row8(y, raw.data(), width);
        continue;
      }
      uint32_t highest = 0;
      for (size_t x = 0; x < width; ++x) {
        // 16-bit samples are big-endian (netpbm).
        const uint32_t v = sample_bytes == 2 ? (uint32_t(raw[2 * x]) << 8) | raw[2 * x + 1] : raw[x];
        highest = v > highest ? v : highest;
        row[x] = static_cast<uint16_t>(v);
      }
      if (highest > header.maxval) return file_error(path, "PGM sample above maxval");
      sink.row(y, row.data());
    }
  } else {
    for (int32_t y = 0; y < header.height; ++y) {
      for (size_t x = 0; x < width; ++x) {
        int64_t v = 0;
        skip_separators(in);
        if (in.peek() < 0) return file_error(path, in.failed() ? "read error" : "truncated PGM pixel data");
        if (!read_number(in, v)) return file_error(path, "malformed PGM sample");
        if (v > maxval) return file_error(path, "PGM sample above maxval");
        row[x] = static_cast<uint16_t>(v);
      }
      sink.row(y, row.data());
    }
  }
  return "";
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

namespace {

// Collects the rows into an image (read_pgm, read_png, read_image).
class image_collector : public image_sink {
 public:
  image_collector(image& img, const header_check& check) : image_sink(check), img_(img) {}
  void start(const image_header& h) override {
    img_.width = h.width;
    img_.height = h.height;
    img_.channels = h.channels;
    img_.maxval = h.maxval;
    row_samples_ = static_cast<size_t>(h.width) * static_cast<size_t>(h.channels);
    img_.samples.resize(row_samples_ * static_cast<size_t>(h.height));
  }
  void row(int32_t y, const uint16_t* samples) override {
    std::copy(samples, samples + row_samples_,
              img_.samples.begin() + static_cast<std::ptrdiff_t>(row_samples_ * static_cast<size_t>(y)));
  }

 private:
  image& img_;
  size_t row_samples_ = 0;
};

using decoder = std::string (*)(input_file&, image_sink&);

result<image> read_with(const std::string& path, const header_check& check, decoder decode) {
  input_file file;
  std::string err = file.open(path);
  if (!err.empty()) return result<image>::failure(err);
  image img;
  image_collector sink(img, check);
  err = decode(file, sink);
  if (!err.empty()) return result<image>::failure(err);
  return result<image>::success(std::move(img));
}

}  // namespace

result<image> read_pgm(const std::string& path, const header_check& check) {
  return read_with(path, check, decode_pgm);
}

result<image> read_png(const std::string& path, const header_check& check) {
  return read_with(path, check, decode_png);
}

result<image> read_image(const std::string& path, const header_check& check) {
  return read_with(path, check, decode_image);
}

}  // namespace topogrid_host
