// PNG through libpng. libpng reports errors by calling an error function that must not
// return; ours records the message and longjmps back to the setjmp in the decoder/encoder.
// Everything that must survive the jump is declared before the setjmp, and no C++ object with
// a destructor lives in a frame the jump crosses (the read callback holds none). The file is
// read through libpng's read callback, so only the bytes libpng asks for are read, and the
// header is judged before the raster is allocated.
#include <png.h>
#include <setjmp.h>
#include <string.h>

#include <vector>

#include "image_decode.h"
#include "topogrid_host/atomic_file.h"
#include "topogrid_host/image.h"

namespace topogrid_host {
namespace {

struct png_context {
  std::string message;
  input_file* input = nullptr;  // reading
  bool read_failed = false;
  std::string* output = nullptr;  // writing: the encoded bytes
};

[[noreturn]] void on_png_error(png_structp png, png_const_charp msg) {
  auto* ctx = static_cast<png_context*>(png_get_error_ptr(png));
  ctx->message = msg ? msg : "libpng error";
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}  // warnings (e.g. bad sRGB profiles) are harmless here

void read_from_file(png_structp png, png_bytep out, png_size_t length) {
  auto* ctx = static_cast<png_context*>(png_get_io_ptr(png));
  size_t got = 0;
  if (!ctx->input->read(out, length, got)) {
    ctx->read_failed = true;
    png_error(png, "read error");
  }
  if (got < length) png_error(png, "truncated PNG");
}

void write_to_memory(png_structp png, png_bytep data, png_size_t length) {
  auto* ctx = static_cast<png_context*>(png_get_io_ptr(png));
  ctx->output->append(reinterpret_cast<const char*>(data), length);
}

void flush_nothing(png_structp) {}

// Frees libpng's read structures however the decoder ends (return, jump or exception).
struct png_read_guard {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~png_read_guard() {
    if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
  }
};

bool has_extension(const std::string& path, const char* ext) {
  const size_t n = strlen(ext);
  if (path.size() < n) return false;
  for (size_t i = 0; i < n; ++i) {
    const char c = path[path.size() - n + i];
    if ((c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c) != ext[i]) return false;
  }
  return true;
}

}  // namespace

std::string decode_png(input_file& file, image_sink& sink) {
  const std::string& path = file.path();
  png_byte signature[8];
  size_t got = 0;
  if (!file.read(signature, sizeof signature, got)) return file_error(path, "read error");
  if (got < 8 || png_sig_cmp(signature, 0, 8) != 0) return file_error(path, "not a PNG file");

  png_context ctx;
  ctx.input = &file;
  png_read_guard guard;
  std::vector<png_byte> raster;  // a whole interlaced image, or one row
  std::vector<png_bytep> rows;
  std::vector<uint16_t> samples;
  std::string refused, size_problem;
  guard.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &ctx, on_png_error, on_png_warning);
  if (!guard.png) return file_error(path, "libpng cannot start");
  guard.info = png_create_info_struct(guard.png);
  if (!guard.info) return file_error(path, "libpng cannot start");
  png_structp png = guard.png;
  png_infop info = guard.info;
  if (setjmp(png_jmpbuf(png))) {
    if (ctx.read_failed) return file_error(path, "read error");
    return file_error(path, "malformed PNG: " + ctx.message);
  }
  png_set_read_fn(png, &ctx, read_from_file);
  png_set_sig_bytes(png, 8);
  // Our own limits decide, with our own message (libpng's default caps sides at 10^6).
  png_set_user_limits(png, PNG_UINT_31_MAX, PNG_UINT_31_MAX);
  png_read_info(png, info);
  const png_uint_32 w = png_get_image_width(png, info);
  const png_uint_32 h = png_get_image_height(png, info);
  size_problem = check_image_size(w, h);
  if (!size_problem.empty()) return file_error(path, size_problem);
  // Deflate expands at most about 1032:1, so the file bounds the image it can hold: a header
  // that claims more is refused before anything is allocated (a file of a few bytes could
  // otherwise make us allocate gigabytes). Measured on the stored rows (their own bit depth,
  // one filter byte each), before any expansion; interlacing adds less than the margin of 2.
  constexpr uint64_t deflate_max_ratio = 1032;
  const uint64_t stored_bytes = (uint64_t(png_get_rowbytes(png, info)) + 1) * h;
  if (stored_bytes / (2 * deflate_max_ratio) > file.size())
    return file_error(path, "truncated PNG: too small a file for the size its header claims");
  const bool interlaced = png_get_interlace_type(png, info) != PNG_INTERLACE_NONE;
  png_set_expand(png);  // palette -> RGB, grey < 8 bit -> 8 bit, tRNS -> alpha
  const int passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const int channels = png_get_channels(png, info);
  const int depth = png_get_bit_depth(png, info);
  const size_t row_bytes = png_get_rowbytes(png, info);
  image_header header;
  header.width = static_cast<int32_t>(w);
  header.height = static_cast<int32_t>(h);
  header.channels = channels;
  header.maxval = depth == 16 ? 65535u : 255u;
  header.decode_bytes = (interlaced ? uint64_t(row_bytes) * h : row_bytes) +
                        uint64_t(w) * uint64_t(channels) * sizeof(uint16_t);
  refused = sink.header(header);
  if (!refused.empty()) return file_error(path, refused);

  const size_t row_samples = static_cast<size_t>(w) * static_cast<size_t>(channels);
  samples.resize(row_samples);
  auto emit = [&](png_uint_32 y, const png_byte* r) {
    for (size_t i = 0; i < row_samples; ++i)
      samples[i] = depth == 16 ? static_cast<uint16_t>((r[2 * i] << 8) | r[2 * i + 1]) : r[i];
    sink.row(static_cast<int32_t>(y), samples.data());
  };
  if (interlaced) {
    // Every pass touches every row: the whole raster is needed before any row is final.
    raster.resize(row_bytes * h);
    rows.resize(h);
    for (png_uint_32 y = 0; y < h; ++y) rows[y] = raster.data() + y * row_bytes;
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
    for (png_uint_32 y = 0; y < h; ++y) emit(y, rows[y]);
  } else {
    (void)passes;
    raster.resize(row_bytes);
    for (png_uint_32 y = 0; y < h; ++y) {
      png_read_row(png, raster.data(), nullptr);
      emit(y, raster.data());
    }
    png_read_end(png, nullptr);
  }
  return "";
}

std::string decode_image(input_file& file, image_sink& sink) {
  const std::string& path = file.path();
  if (has_extension(path, ".png")) return decode_png(file, sink);
  if (has_extension(path, ".pgm")) return decode_pgm(file, sink);
  // Another name: the magic bytes decide.
  unsigned char magic[2] = {0, 0};
  size_t got = 0;
  if (!file.read(magic, 2, got) || !file.rewind()) return file_error(path, "read error");
  if (got == 2 && magic[0] == 0x89 && magic[1] == 'P') return decode_png(file, sink);
  if (got == 2 && magic[0] == 'P') return decode_pgm(file, sink);
  return file_error(path, "unknown image format (expected PGM or PNG)");
}

namespace {

// Encodes to memory; "" and the bytes, or the problem.
std::string encode_png(int32_t width, int32_t height, int color_type, int channels,
                       const std::vector<uint8_t>& pixels, std::string& encoded) {
  if (width < 1 || height < 1 ||
      pixels.size() !=
          static_cast<size_t>(width) * static_cast<size_t>(height) * static_cast<size_t>(channels))
    return "bad picture size";
  png_context ctx;
  ctx.output = &encoded;
  std::vector<png_const_bytep> rows(static_cast<size_t>(height));
  for (int32_t y = 0; y < height; ++y)
    rows[static_cast<size_t>(y)] =
        pixels.data() + static_cast<size_t>(y) * static_cast<size_t>(width) * static_cast<size_t>(channels);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &ctx, on_png_error, on_png_warning);
  if (!png) return "libpng cannot start";
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return "libpng cannot start";
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return "PNG encoding failed: " + ctx.message;
  }
  png_set_write_fn(png, &ctx, write_to_memory, flush_nothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, color_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // One filter for every row: libpng's adaptive choice tries all five per row and costs more
  // than deflate itself; "up" suits pictures of maps (long runs repeated from row to row) and
  // gives files of about the same size. The decoded pixels do not depend on the filter.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_write_info(png, info);
  png_write_rows(png, const_cast<png_bytepp>(rows.data()), static_cast<png_uint_32>(height));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return "";
}

std::string write_png(const std::string& path, int32_t width, int32_t height, int color_type, int channels,
                      const std::vector<uint8_t>& pixels) {
  std::string encoded;
  const std::string problem = encode_png(width, height, color_type, channels, pixels, encoded);
  if (!problem.empty()) return path + ": " + problem;
  return write_file_atomically(path, encoded);
}

}  // namespace

result<std::string> encode_png_rgb(int32_t width, int32_t height, const std::vector<uint8_t>& rgb) {
  std::string encoded;
  const std::string problem = encode_png(width, height, PNG_COLOR_TYPE_RGB, 3, rgb, encoded);
  if (!problem.empty()) return result<std::string>::failure(problem);
  return result<std::string>::success(std::move(encoded));
}

std::string write_png_rgb(const std::string& path, int32_t width, int32_t height,
                          const std::vector<uint8_t>& rgb) {
  return write_png(path, width, height, PNG_COLOR_TYPE_RGB, 3, rgb);
}

std::string write_png_grey(const std::string& path, int32_t width, int32_t height,
                           const std::vector<uint8_t>& grey, const std::vector<uint8_t>* alpha) {
  if (!alpha) return write_png(path, width, height, PNG_COLOR_TYPE_GRAY, 1, grey);
  if (alpha->size() != grey.size()) return path + ": alpha size differs from the image";
  std::vector<uint8_t> ga(grey.size() * 2);
  for (size_t i = 0; i < grey.size(); ++i) {
    ga[2 * i] = grey[i];
    ga[2 * i + 1] = (*alpha)[i];
  }
  return write_png(path, width, height, PNG_COLOR_TYPE_GRAY_ALPHA, 2, ga);
}

}  // namespace topogrid_host
