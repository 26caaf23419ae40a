#ifndef TOPOGRID_HOST_MAP_H
#define TOPOGRID_HOST_MAP_H
// Occupancy maps as the host reads them: ROS map_server YAML + image, plain PGM/PNG images,
// and raw grids. Every reader gives nav_msgs/OccupancyGrid values (-1 unknown, 0..100) in
// IMAGE row order: row 0 is the top of the picture (docs/design.md, "Units and coordinates": y down). The
// world frame of a YAML map follows map_server: the origin is the lower-left corner of the lower-left pixel.
//
// Pixel -> occupancy follows Nav2's map_io (nav2_map_server/src/map_io.cpp):
//   shade = mean of the colour channels / maxval (grey counts as three equal channels; in
//           trinary mode an alpha channel, opaque = maxval, joins the mean as a fourth);
//   occ   = negate ? shade : 1 - shade;
//   trinary: occupied_thresh < occ -> 100, occ < free_thresh -> 0, otherwise -1;
//   scale:   not fully opaque -> -1, then as trinary, and in between
//            rint((occ - free) / (occupied - free) * 100);
//   raw:     round(shade * 255) when it lies in 0..100, otherwise -1 (negate ignored).
// The comparisons are strict (Nav2), not ROS 1's >= / <=: a pixel exactly at a threshold is
// unknown. They are made on the integer numerator, (channels * maxval - sum) against
// threshold * channels * maxval, so that "exactly at the threshold" does not depend on how
// 1 - shade rounds.
#include <stdint.h>

#include <optional>
#include <string>
#include <vector>

#include "topogrid_host/image.h"
#include "topogrid_host/result.h"

namespace topogrid_host {

enum class map_mode { trinary, scale, raw };

struct map_interpretation {
  map_mode mode = map_mode::trinary;
  bool negate = false;
  double occupied_thresh = 0.65;  // ROS 1 map_saver defaults, also used for plain images
  double free_thresh = 0.196;
};

const char* map_mode_name(map_mode m);

// A file a map was read from, as the file system knows it: outputs are compared with inputs by
// device and inode, not by name (a symlink, a hard link or "./" would fool a name).
struct source_file {
  std::string path;
  uint64_t device = 0;
  uint64_t inode = 0;
};

struct world_point {
  double x, y;
};

struct occupancy_map {
  int32_t width = 0;
  int32_t height = 0;
  std::vector<int8_t> cells;                          // width*height, row 0 = top of the image
  std::optional<double> resolution;                   // metres per pixel; none for a plain image or raw grid
  double origin_x = 0, origin_y = 0, origin_yaw = 0;  // map_server origin (yaw is carried, not applied)
  map_interpretation interpretation;
  std::string image_path;            // the file the cells came from
  std::vector<source_file> sources;  // every file read: the YAML, its image

  int8_t at(int32_t col, int32_t row) const {
    return cells[static_cast<size_t>(row) * static_cast<size_t>(width) + static_cast<size_t>(col)];
  }
  bool has_world() const { return resolution.has_value(); }
  // World coordinates of a (possibly fractional) pixel position whose integer values are
  // pixel centres: x = origin_x + (col + 0.5) * res, y = origin_y + (height - row - 0.5) * res.
  world_point pixel_to_world(double col, double row) const;
  // The pixel that contains a world point (floor, so points left of the origin give -1, ...).
  // False when the point is so far away (or not a number) that no integer holds its pixel.
  bool world_to_pixel(double wx, double wy, int64_t& col, int64_t& row) const;
};

// Turns decoded image pixels into OccupancyGrid values.
std::vector<int8_t> image_to_occupancy(const image& img, const map_interpretation& how);

// Image pixels -> OccupancyGrid values through a table over the channel sum (every mode's
// value depends only on that sum and, in scale mode, on whether the pixel is opaque): the
// same values as image_to_occupancy, at a table look-up per pixel.
class occupancy_table {
 public:
  occupancy_table(int32_t channels, uint32_t maxval, const map_interpretation& how);
  // `width` pixels of `channels` samples each -> `width` cells.
  void convert_row(const uint16_t* samples, int32_t width, int8_t* cells) const;
  // The same for grey 8-bit samples; false (nothing written) for other images.
  bool convert_grey8(const uint8_t* samples, int32_t width, int8_t* cells) const;

 private:
  int32_t channels_;
  uint32_t maxval_;
  bool fold_alpha_, scale_needs_opaque_;
  std::vector<int8_t> by_sum_;
  std::vector<int8_t> by_grey8_;  // a grey 8-bit image: by_sum_[3 * sample], for 0 .. maxval
  // by_grey8_ as up to max_runs runs of equal values over 0 .. maxval (trinary maps have three:
  // occupied, unknown, free), which x86 hosts convert 16 samples at a time by compares; run_count_
  // 0 when it has more (scale and raw modes).
  static constexpr int max_runs = 4;
  int run_count_ = 0;
  uint8_t run_first_[max_runs] = {};  // the run's first sample value
  int8_t run_value_[max_runs] = {};
};

// Limits of the YAML reader: a map_server YAML is a few lines; numbers a map can mean.
constexpr size_t max_yaml_bytes = size_t(1) << 20;
constexpr double min_resolution_m = 1e-6;  // metres per pixel
constexpr double max_resolution_m = 1e4;
constexpr double max_origin_m = 1e9;  // |origin x|, |origin y|: world coordinates stay exact enough

// A map_server YAML: image (absolute or relative to the YAML's folder), resolution, origin
// [x, y, yaw] (required), negate (0/1 or a bool), occupied_thresh, free_thresh (default
// 0.65 / 0.196 when absent), mode (trinary by default). Numbers are plain decimals (no hex, no
// .inf), a key appears once, the file is at most max_yaml_bytes.
result<occupancy_map> read_yaml_map(const std::string& yaml_path, const header_check& check = {});
// A PGM or PNG with no YAML: trinary, negate 0, thresholds 0.65 / 0.196, no resolution.
result<occupancy_map> read_plain_image_map(const std::string& image_path, const header_check& check = {});
// Dispatches on the extension: .yaml/.yml, otherwise a plain image.
result<occupancy_map> read_map(const std::string& path, const header_check& check = {});

// Raw grids: exactly width*height cells, no header.
enum class row_order { bottom_up, top_down };
// nav_msgs/OccupancyGrid data: int8, -1 or 0..100 (anything else is an error). Its rows run
// from the world origin up (OccupancyGrid convention), so by default they are flipped into
// image order.
result<occupancy_map> read_raw_occupancy_grid(const std::string& path, int32_t width, int32_t height,
                                              row_order order = row_order::bottom_up);

// Log-odds grids (int8 or int16 little-endian), kept as int16 for the core's log-odds
// binarization (occupied above 0). Rows are taken as image rows (top first) by default.
struct log_odds_map {
  int32_t width = 0;
  int32_t height = 0;
  std::vector<int16_t> cells;
};
enum class log_odds_type { int8, int16 };
result<log_odds_map> read_raw_log_odds(const std::string& path, int32_t width, int32_t height,
                                       log_odds_type type, row_order order = row_order::top_down);

}  // namespace topogrid_host

#endif
