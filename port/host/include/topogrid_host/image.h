#ifndef TOPOGRID_HOST_IMAGE_H
#define TOPOGRID_HOST_IMAGE_H
// Decoded raster images (PGM, PNG) and the PNG writer the pictures use.
#include <stdint.h>

#include <string>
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

// Binary (P5, 8 or 16 bit) and plain (P2) greymaps.
result<image> read_pgm(const std::string& path);
// Any PNG libpng reads: palette and low bit depths are expanded, tRNS becomes alpha.
result<image> read_png(const std::string& path);
// By extension (.pgm / .png, any case); otherwise by the file's first bytes.
result<image> read_image(const std::string& path);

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
