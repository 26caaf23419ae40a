// Map files: map_server YAML + image, plain images, raw grids.
#include <math.h>
#include <yaml-cpp/yaml.h>

#include <stdio.h>

#include <memory>
#include <set>

#include "file_bytes.h"
#include "image_decode.h"
#include "occupancy_sink.h"
#include "topogrid_host/big_buffer.h"
#include "topogrid_host/map.h"
#include "topogrid_host/numbers.h"

namespace topogrid_host {
namespace {

using map_result = result<occupancy_map>;

bool has_extension(const std::string& path, const char* ext) {
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return false;
  std::string e = path.substr(dot + 1);
  for (char& c : e) c = static_cast<char>(tolower(static_cast<unsigned char>(c)));
  return e == ext;
}

std::string folder_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash == 0 ? 1 : slash);
}

std::string n2s(double v) {
  char text[32];
  snprintf(text, sizeof text, "%g", v);
  return text;
}

// A YAML problem that becomes "FILE: problem".
struct yaml_problem {
  std::string what;
};

// A plain decimal number (numbers.h): "0x10", ".inf" or "1_000" are refused, not guessed.
double number_of(const YAML::Node& n, const std::string& what) {
  double v = 0;
  if (!n.IsScalar() || !parse_decimal(n.Scalar(), v)) throw yaml_problem{what + " is not a number"};
  return v;
}

double number_field(const YAML::Node& doc, const char* key, bool required, double fallback) {
  const YAML::Node n = doc[key];
  if (!n.IsDefined() || n.IsNull()) {
    if (required) throw yaml_problem{std::string("missing '") + key + "'"};
    return fallback;
  }
  return number_of(n, std::string("'") + key + "'");
}

bool negate_field(const YAML::Node& doc) {
  const YAML::Node n = doc["negate"];
  if (!n.IsDefined() || n.IsNull()) return false;
  double v = 0;  // Nav2: an int, or failing that a bool
  if (n.IsScalar() && parse_decimal(n.Scalar(), v)) {
    if (v != 0 && v != 1) throw yaml_problem{"'negate' is neither 0/1 nor a bool"};
    return v != 0;
  }
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    throw yaml_problem{"'negate' is neither 0/1 nor a bool"};
  }
}

map_mode mode_field(const YAML::Node& doc) {
  const YAML::Node n = doc["mode"];
  if (!n.IsDefined() || n.IsNull()) return map_mode::trinary;
  std::string s;
  try {
    s = n.as<std::string>();
  } catch (const YAML::Exception&) {
    throw yaml_problem{"'mode' is not a string"};
  }
  if (s == "trinary") return map_mode::trinary;
  if (s == "scale") return map_mode::scale;
  if (s == "raw") return map_mode::raw;
  throw yaml_problem{"unknown mode '" + s + "' (trinary, scale or raw)"};
}

map_result map_from_image(const std::string& image_path, const map_interpretation& how,
                          const header_check& check) {
  input_file file;
  std::string err = file.open(image_path);
  if (!err.empty()) return map_result::failure(err);
  occupancy_map m;
  m.interpretation = how;
  m.image_path = image_path;
  m.sources.push_back(file.identity());
  occupancy_sink sink(m, check);
  err = decode_image(file, sink);
  if (!err.empty()) return map_result::failure(err);
  return map_result::success(std::move(m));
}

// Keys of the top-level map, each once: yaml-cpp keeps one of two equal keys silently.
void refuse_duplicate_keys(const YAML::Node& doc) {
  std::set<std::string> seen;
  for (const auto& kv : doc) {
    if (!kv.first.IsScalar()) throw yaml_problem{"a key that is not a plain name"};
    if (!seen.insert(kv.first.Scalar()).second)
      throw yaml_problem{"duplicate key '" + kv.first.Scalar() + "'"};
  }
}

}  // namespace

map_result read_yaml_map(const std::string& yaml_path, const header_check& check) {
  input_file yaml;
  const std::string open_error = yaml.open(yaml_path);
  if (!open_error.empty()) return map_result::failure(open_error);
  result<std::string> text = yaml.read_rest(max_yaml_bytes, "a map_server YAML");
  if (!text.ok()) return map_result::failure(text.error);
  map_interpretation how;
  std::string image_path;
  double resolution = 0, ox = 0, oy = 0, oyaw = 0;
  try {
    const YAML::Node doc = YAML::Load(text.value);
    if (!doc.IsMap()) throw yaml_problem{"not a map_server YAML (no key: value map)"};
    refuse_duplicate_keys(doc);
    const YAML::Node image_node = doc["image"];
    if (!image_node.IsDefined() || image_node.IsNull()) throw yaml_problem{"missing 'image'"};
    try {
      image_path = image_node.as<std::string>();
    } catch (const YAML::Exception&) {
      throw yaml_problem{"'image' is not a file name"};
    }
    if (image_path.empty()) throw yaml_problem{"'image' is empty"};
    if (image_path[0] != '/')
      image_path = folder_of(yaml_path) + "/" + image_path;  // Nav2: relative to the YAML

    resolution = number_field(doc, "resolution", true, 0);
    if (!(resolution > 0)) throw yaml_problem{"'resolution' must be positive"};
    if (!within(resolution, min_resolution_m, max_resolution_m))
      throw yaml_problem{"'resolution' " + n2s(resolution) + " is outside " + n2s(min_resolution_m) + " .. " +
                         n2s(max_resolution_m) + " metres per pixel"};

    const YAML::Node origin = doc["origin"];
    if (!origin.IsDefined() || origin.IsNull()) throw yaml_problem{"missing 'origin'"};
    if (!origin.IsSequence() || origin.size() != 3) throw yaml_problem{"'origin' must be [x, y, yaw]"};
    double o[3];
    static const char* const names[3] = {"x", "y", "yaw"};
    for (size_t i = 0; i < 3; ++i) {
      const std::string what = std::string("'origin' ") + names[i];
      o[i] = number_of(origin[i], what);
      if (!within(o[i], -max_origin_m, max_origin_m))
        throw yaml_problem{what + " " + n2s(o[i]) + " is outside -" + n2s(max_origin_m) + " .. " +
                           n2s(max_origin_m)};
    }
    ox = o[0];
    oy = o[1];
    oyaw = o[2];

    how.occupied_thresh = number_field(doc, "occupied_thresh", false, how.occupied_thresh);
    how.free_thresh = number_field(doc, "free_thresh", false, how.free_thresh);
    if (how.occupied_thresh < 0 || how.occupied_thresh > 1 || how.free_thresh < 0 || how.free_thresh > 1)
      throw yaml_problem{"thresholds must lie in [0, 1]"};
    if (how.free_thresh > how.occupied_thresh) throw yaml_problem{"free_thresh is above occupied_thresh"};
    how.negate = negate_field(doc);
    how.mode = mode_field(doc);
    if (how.mode == map_mode::scale && !(how.free_thresh < how.occupied_thresh))
      throw yaml_problem{"scale mode needs free_thresh < occupied_thresh"};
  } catch (const yaml_problem& p) {
    return map_result::failure(file_error(yaml_path, p.what));
  } catch (const YAML::Exception& e) {
    return map_result::failure(
        file_error(yaml_path, "malformed YAML (line " + std::to_string(e.mark.line + 1) + ")"));
  }

  map_result m = map_from_image(image_path, how, check);
  if (!m.ok()) return map_result::failure(file_error(yaml_path, "its image " + m.error));
  m.value.sources.insert(m.value.sources.begin(), yaml.identity());
  m.value.resolution = resolution;
  m.value.origin_x = ox;
  m.value.origin_y = oy;
  m.value.origin_yaw = oyaw;
  return m;
}

map_result read_plain_image_map(const std::string& image_path, const header_check& check) {
  return map_from_image(image_path, map_interpretation{}, check);
}

map_result read_map(const std::string& path, const header_check& check) {
  if (has_extension(path, "yaml") || has_extension(path, "yml")) return read_yaml_map(path, check);
  return read_plain_image_map(path, check);
}

namespace {

// The raw file's bytes when it holds exactly width*height cells of `cell_bytes` each.
result<std::string> raw_cells(const std::string& path, int32_t width, int32_t height, size_t cell_bytes) {
  const std::string size_problem = check_image_size(width, height);
  if (!size_problem.empty()) return result<std::string>::failure(file_error(path, size_problem));
  input_file file;
  const std::string err = file.open(path);
  if (!err.empty()) return result<std::string>::failure(err);
  const size_t need = static_cast<size_t>(width) * static_cast<size_t>(height) * cell_bytes;
  // Judged on the file's size before a byte is read.
  if (file.size() != need)
    return result<std::string>::failure(
        file_error(path, "holds " + std::to_string(file.size()) + " bytes, a " + std::to_string(width) + "x" +
                             std::to_string(height) + " grid needs " + std::to_string(need)));
  return file.read_rest(need, "the grid");
}

size_t source_row(int32_t row, int32_t height, row_order order) {
  return static_cast<size_t>(order == row_order::bottom_up ? height - 1 - row : row);
}

}  // namespace

map_result read_raw_occupancy_grid(const std::string& path, int32_t width, int32_t height, row_order order) {
  result<std::string> bytes = raw_cells(path, width, height, 1);
  if (!bytes.ok()) return map_result::failure(bytes.error);
  occupancy_map m;
  m.width = width;
  m.height = height;
  m.image_path = path;
  m.cells.resize(bytes.value.size());
  for (int32_t row = 0; row < height; ++row) {
    const size_t from = source_row(row, height, order) * static_cast<size_t>(width);
    for (int32_t col = 0; col < width; ++col) {
      const int8_t v =
          static_cast<int8_t>(static_cast<unsigned char>(bytes.value[from + static_cast<size_t>(col)]));
      if (v < -1 || v > 100)
        return map_result::failure(
            file_error(path, "cell value " + std::to_string(v) + " is not -1 or 0..100"));
      m.cells[static_cast<size_t>(row) * static_cast<size_t>(width) + static_cast<size_t>(col)] = v;
    }
  }
  return map_result::success(std::move(m));
}

result<log_odds_map> read_raw_log_odds(const std::string& path, int32_t width, int32_t height,
                                       log_odds_type type, row_order order) {
  const size_t cell_bytes = type == log_odds_type::int16 ? 2 : 1;
  result<std::string> bytes = raw_cells(path, width, height, cell_bytes);
  if (!bytes.ok()) return result<log_odds_map>::failure(bytes.error);
  log_odds_map m;
  m.width = width;
  m.height = height;
  m.cells.resize(static_cast<size_t>(width) * static_cast<size_t>(height));
  const unsigned char* p = reinterpret_cast<const unsigned char*>(bytes.value.data());
  for (int32_t row = 0; row < height; ++row) {
    const size_t from = source_row(row, height, order) * static_cast<size_t>(width);
    for (int32_t col = 0; col < width; ++col) {
      const size_t i = from + static_cast<size_t>(col);
      const int16_t v = type == log_odds_type::int16
                            ? static_cast<int16_t>(p[2 * i] | (p[2 * i + 1] << 8))  // little-endian
                            : static_cast<int8_t>(p[i]);
      m.cells[static_cast<size_t>(row) * static_cast<size_t>(width) + static_cast<size_t>(col)] = v;
    }
  }
  return result<log_odds_map>::success(std::move(m));
}

}  // namespace topogrid_host
