#ifndef TOPOGRID_HOST_IMAGE_DECODE_H
#define TOPOGRID_HOST_IMAGE_DECODE_H
// The image decoders behind read_pgm / read_png / read_image and the map readers: they judge
// the header from the first bytes, then hand the raster over row by row, so a map reader can
// turn each row into cells without holding the whole decoded image.
#include <stdint.h>

#include <string>
#include <vector>

#include "file_bytes.h"
#include "topogrid_host/image.h"

namespace topogrid_host {

class image_sink {
 public:
  explicit image_sink(const header_check& check) : check_(check) {}
  virtual ~image_sink() = default;
  // Called by the decoders with the header, before the raster is read: the caller's check,
  // then start(). "" to go on, or the problem.
  std::string header(const image_header& h) {
    if (check_) {
      const std::string problem = check_(h);
      if (!problem.empty()) return problem;
    }
    start(h);
    return "";
  }
  // Row y (top first): width * channels samples, each within maxval.
  virtual void row(int32_t y, const uint16_t* samples) = 0;
  // The same for 8-bit samples (maxval <= 255), as the file holds them: widened for row()
  // unless the sink reads bytes itself (occupancy_sink: one table look-up a pixel).
  virtual void row8(int32_t y, const uint8_t* samples, size_t count) {
    wide_.assign(samples, samples + count);
    row(y, wide_.data());
  }

 protected:
  virtual void start(const image_header& h) = 0;

 private:
  const header_check& check_;
  std::vector<uint16_t> wide_;
};

// Each returns "" or the error line "PATH: problem".
std::string decode_pgm(input_file& file, image_sink& sink);
std::string decode_png(input_file& file, image_sink& sink);
// By the first bytes.
std::string decode_image(input_file& file, image_sink& sink);

}  // namespace topogrid_host

#endif
