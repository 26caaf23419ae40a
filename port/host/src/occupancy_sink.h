#ifndef TOPOGRID_HOST_OCCUPANCY_SINK_H
#define TOPOGRID_HOST_OCCUPANCY_SINK_H
// The image decoders' sink that writes occupancy cells (no decoded image is kept): the command
// line's map reader (map_files.cpp) and the web page's binding (web/src/topogrid_web.cpp).
#include <stddef.h>
#include <stdint.h>

#include <memory>

#include "image_decode.h"
#include "topogrid_host/big_buffer.h"
#include "topogrid_host/map.h"

namespace topogrid_host {

// Decodes the image row by row straight into cells (no decoded image is kept).
class occupancy_sink : public image_sink {
 public:
  occupancy_sink(occupancy_map& m, const header_check& check) : image_sink(check), map_(m) {}
  void start(const image_header& h) override {
    map_.width = h.width;
    map_.height = h.height;
    table_.reset(new occupancy_table(h.channels, h.maxval, map_.interpretation));
    const size_t count = static_cast<size_t>(h.width) * static_cast<size_t>(h.height);
    map_.cells.reserve(count);
    advise_huge_pages(map_.cells.data(), count);  // before resize() touches the pages
    map_.cells.resize(count);
  }
  void row(int32_t y, const uint16_t* samples) override {
    table_->convert_row(samples, map_.width,
                        &map_.cells[static_cast<size_t>(y) * static_cast<size_t>(map_.width)]);
  }
  void row8(int32_t y, const uint8_t* samples, size_t count) override {
    if (!table_->convert_grey8(samples, map_.width,
                               &map_.cells[static_cast<size_t>(y) * static_cast<size_t>(map_.width)]))
      image_sink::row8(y, samples, count);
  }

 private:
  occupancy_map& map_;
  std::unique_ptr<occupancy_table> table_;
};

}  // namespace topogrid_host

#endif
