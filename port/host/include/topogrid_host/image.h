#ifndef TOPOGRID_HOST_IMAGE_H
#define TOPOGRID_HOST_IMAGE_H
// Decoded raster images (PGM, PNG) and the PNG writer the pictures use.
#include <stdint.h>

#include <string>
#include <type_traits>
#include <vector>

#include "topogrid_host/result.h"

namespace topogrid_host {

// Size limits of every reader, checked on the header before anything is allocated:
// a side the core cannot address, or a pixel count no map of a building needs.
constexpr int64_t max_image_side = 32767;
constexpr int64_t max_image_pixels = int64_t(1) << 28;

// Returns "" when width x height is acceptable, otherwise the problem (without the file name).
std::string check_image_size(int64_t width, int64_t height);

struct image {
  int32_t width = 0;
  int32_t height = 0;
  int32_t channels = 1;           // 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA
  uint32_t maxval = 255;          // largest sample value (255, 65535, or a PGM's maxval)
  std::vector<uint16_t> samples;  // row-major, row 0 at the top, `channels` samples per pixel

  bool has_alpha() const { return channels == 2 || channels == 4; }
  const uint16_t* pixel(int32_t x, int32_t y) const {
    return &samples[(static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) *
                    static_cast<size_t>(channels)];
  }
};

// What a reader knows once it has read an image's header, before it allocates its raster.
struct image_header {
  int32_t width = 0;
  int32_t height = 0;
  int32_t channels = 1;  // after expansion (palette -> RGB, tRNS -> alpha)
  uint32_t maxval = 255;
  uint64_t decode_bytes = 0;  // what the reader itself will hold while decoding (a whole
                              // raster for an interlaced PNG, a few rows otherwise)
};
// Called by a reader with the header, before the raster is read: "" to go on, or the problem
// (the read then fails with "FILE: problem"). The command checks its memory budget here.
// A non-owning view of any callable std::string(const image_header&) (not std::function, whose
// header the tests' leak-checking macros break): the callable must outlive the read call.
class header_check {
 public:
  header_check() = default;
  template <typename F, typename = typename std::enable_if<
                            !std::is_same<typename std::decay<F>::type, header_check>::value>::type>
  header_check(const F& f)  // NOLINT(google-explicit-constructor): passed as a lambda
      : callable_(&f), call_([](const void* c, const image_header& h) -> std::string {
          return (*static_cast<const F*>(c))(h);
        }) {}
  explicit operator bool() const { return call_ != nullptr; }
  std::string operator()(const image_header& h) const { return call_(callable_, h); }

 private:
  const void* callable_ = nullptr;
  std::string (*call_)(const void*, const image_header&) = nullptr;
};

// Binary (P5, 8 or 16 bit) and plain (P2) greymaps. Only the bytes the header announces are
// read; bytes after the raster are ignored (netpbm allows several images in one file).
result<image> read_pgm(const std::string& path, const header_check& check = {});
// Any PNG libpng reads: palette and low bit depths are expanded, tRNS becomes alpha.
result<image> read_png(const std::string& path, const header_check& check = {});
// By the file's first bytes (PNG signature or "P5"/"P2"); the file is opened once.
result<image> read_image(const std::string& path, const header_check& check = {});

// 8-bit RGB, row-major, 3 bytes per pixel, encoded in memory (the SVG embeds it).
result<std::string> encode_png_rgb(int32_t width, int32_t height, const std::vector<uint8_t>& rgb);
// 8-bit RGB, row-major, 3 bytes per pixel, written atomically. Returns "" or the error line.
std::string write_png_rgb(const std::string& path, int32_t width, int32_t height,
                          const std::vector<uint8_t>& rgb);
// 8-bit greyscale (tests build PNG maps with it).
std::string write_png_grey(const std::string& path, int32_t width, int32_t height,
                           const std::vector<uint8_t>& grey, const std::vector<uint8_t>* alpha = nullptr);

}  // namespace topogrid_host

#endif
