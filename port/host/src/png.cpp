// PNG through libpng. libpng reports errors by calling an error function that must not
// return; ours records the message and longjmps back to the setjmp in the reader/writer.
// Everything that must survive the jump is declared before the setjmp, and the file is read
// into memory first, so a jump leaks nothing and never leaves a file half written.
#include <png.h>
#include <setjmp.h>
#include <string.h>

#include "file_bytes.h"
#include "topogrid_host/atomic_file.h"
#include "topogrid_host/image.h"

namespace topogrid_host {
namespace {

struct png_context {
  std::string message;
  const std::string* input = nullptr;  // reading: the whole file
  size_t pos = 0;
  std::string* output = nullptr;  // writing: the encoded bytes
};

[[noreturn]] void on_png_error(png_structp png, png_const_charp msg) {
  auto* ctx = static_cast<png_context*>(png_get_error_ptr(png));
  ctx->message = msg ? msg : "libpng error";
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}  // warnings (e.g. bad sRGB profiles) are harmless here

void read_from_memory(png_structp png, png_bytep out, png_size_t length) {
  auto* ctx = static_cast<png_context*>(png_get_io_ptr(png));
  if (ctx->input->size() - ctx->pos < length) png_error(png, "truncated PNG");
  memcpy(out, ctx->input->data() + ctx->pos, length);
  ctx->pos += length;
}

void write_to_memory(png_structp png, png_bytep data, png_size_t length) {
  auto* ctx = static_cast<png_context*>(png_get_io_ptr(png));
  ctx->output->append(reinterpret_cast<const char*>(data), length);
}

void flush_nothing(png_structp) {}

}  // namespace

result<image> read_png(const std::string& path) {
  using R = result<image>;
  result<std::string> file = read_file_bytes(path);
  if (!file.ok()) return R::failure(file.error);
  if (file.value.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(file.value.data()), 0, 8) != 0)
    return R::failure(file_error(path, "not a PNG file"));

  png_context ctx;
  ctx.input = &file.value;
  image img;
  std::vector<png_byte> raster;
  std::vector<png_bytep> rows;
  std::string size_problem;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &ctx, on_png_error, on_png_warning);
  if (!png) return R::failure(file_error(path, "libpng cannot start"));
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return R::failure(file_error(path, "libpng cannot start"));
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return R::failure(file_error(path, "malformed PNG: " + ctx.message));
  }
  png_set_read_fn(png, &ctx, read_from_memory);
  // Our own limits decide, with our own message (libpng's default caps sides at 10^6).
  png_set_user_limits(png, PNG_UINT_31_MAX, PNG_UINT_31_MAX);
  png_read_info(png, info);
  const png_uint_32 w = png_get_image_width(png, info);
  const png_uint_32 h = png_get_image_height(png, info);
  size_problem = check_image_size(w, h);
  if (!size_problem.empty()) {
    png_destroy_read_struct(&png, &info, nullptr);
    return R::failure(file_error(path, size_problem));
  }
  // Deflate expands at most about 1032:1, so the file bounds the image it can hold: a header
  // that claims more is refused before anything is allocated (a file of a few bytes could
  // otherwise make us allocate gigabytes). Measured on the stored rows (their own bit depth,
  // one filter byte each), before any expansion; interlacing adds less than the margin of 2.
  constexpr size_t deflate_max_ratio = 1032;
  const size_t stored_bytes = (png_get_rowbytes(png, info) + 1) * h;
  if (stored_bytes / (2 * deflate_max_ratio) > file.value.size()) {
    png_destroy_read_struct(&png, &info, nullptr);
    return R::failure(file_error(path, "truncated PNG: too small a file for the size its header claims"));
  }
  png_set_expand(png);  // palette -> RGB, grey < 8 bit -> 8 bit, tRNS -> alpha
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const int channels = png_get_channels(png, info);
  const int depth = png_get_bit_depth(png, info);
  const size_t row_bytes = png_get_rowbytes(png, info);
  raster.resize(row_bytes * h);
  rows.resize(h);
  for (png_uint_32 y = 0; y < h; ++y) rows[y] = raster.data() + y * row_bytes;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);

  img.width = static_cast<int32_t>(w);
  img.height = static_cast<int32_t>(h);
  img.channels = channels;
  img.maxval = depth == 16 ? 65535u : 255u;
  const size_t count = static_cast<size_t>(w) * h * static_cast<size_t>(channels);
  img.samples.resize(count);
  for (png_uint_32 y = 0; y < h; ++y) {
    const png_byte* r = rows[y];
    uint16_t* out = &img.samples[static_cast<size_t>(y) * w * static_cast<size_t>(channels)];
    for (size_t i = 0; i < static_cast<size_t>(w) * static_cast<size_t>(channels); ++i)
      out[i] = depth == 16 ? static_cast<uint16_t>((r[2 * i] << 8) | r[2 * i + 1]) : r[i];
  }
  return R::success(std::move(img));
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
