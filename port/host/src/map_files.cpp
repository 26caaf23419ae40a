// Map files: map_server YAML + image, plain images, raw grids.
#include <math.h>
#include <yaml-cpp/yaml.h>

#include "file_bytes.h"
#include "topogrid_host/map.h"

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

// A YAML problem that becomes "FILE: problem".
struct yaml_problem {
  std::string what;
};

double number_field(const YAML::Node& doc, const char* key, bool required, double fallback) {
  const YAML::Node n = doc[key];
  if (!n.IsDefined() || n.IsNull()) {
    if (required) throw yaml_problem{std::string("missing '") + key + "'"};
    return fallback;
  }
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw yaml_problem{std::string("'") + key + "' is not a number"};
  }
  if (!std::isfinite(v)) throw yaml_problem{std::string("'") + key + "' is not a finite number"};
  return v;
}

bool negate_field(const YAML::Node& doc) {
  const YAML::Node n = doc["negate"];
  if (!n.IsDefined() || n.IsNull()) return false;
  try {
    return n.as<int>() != 0;  // Nav2: an int, or failing that a bool
  } catch (const YAML::Exception&) {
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

map_result map_from_image(const std::string& image_path, const map_interpretation& how) {
  result<image> img = read_image(image_path);
  if (!img.ok()) return map_result::failure(img.error);
  occupancy_map m;
  m.width = img.value.width;
  m.height = img.value.height;
  m.cells = image_to_occupancy(img.value, how);
  m.interpretation = how;
  m.image_path = image_path;
  return map_result::success(std::move(m));
}

}  // namespace

map_result read_yaml_map(const std::string& yaml_path) {
  result<std::string> text = read_file_bytes(yaml_path);
  if (!text.ok()) return map_result::failure(text.error);
  map_interpretation how;
  std::string image_path;
  double resolution = 0, ox = 0, oy = 0, oyaw = 0;
  try {
    const YAML::Node doc = YAML::Load(text.value);
    if (!doc.IsMap()) throw yaml_problem{"not a map_server YAML (no key: value map)"};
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

    const YAML::Node origin = doc["origin"];
    if (!origin.IsDefined() || origin.IsNull()) throw yaml_problem{"missing 'origin'"};
    if (!origin.IsSequence() || origin.size() != 3) throw yaml_problem{"'origin' must be [x, y, yaw]"};
    double o[3];
    for (size_t i = 0; i < 3; ++i) {
      try {
        o[i] = origin[i].as<double>();
      } catch (const YAML::Exception&) {
        throw yaml_problem{"'origin' holds something that is not a number"};
      }
      if (!std::isfinite(o[i])) throw yaml_problem{"'origin' is not finite"};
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

  map_result m = map_from_image(image_path, how);
  if (!m.ok()) return map_result::failure(file_error(yaml_path, "its image " + m.error));
  m.value.resolution = resolution;
  m.value.origin_x = ox;
  m.value.origin_y = oy;
  m.value.origin_yaw = oyaw;
  return m;
}

map_result read_plain_image_map(const std::string& image_path) {
  return map_from_image(image_path, map_interpretation{});
}

map_result read_map(const std::string& path) {
  if (has_extension(path, "yaml") || has_extension(path, "yml")) return read_yaml_map(path);
  return read_plain_image_map(path);
}

namespace {

// The raw file's bytes when it holds exactly width*height cells of `cell_bytes` each.
result<std::string> raw_cells(const std::string& path, int32_t width, int32_t height, size_t cell_bytes) {
  const std::string size_problem = check_image_size(width, height);
  if (!size_problem.empty()) return result<std::string>::failure(file_error(path, size_problem));
  result<std::string> bytes = read_file_bytes(path);
  if (!bytes.ok()) return bytes;
  const size_t need = static_cast<size_t>(width) * static_cast<size_t>(height) * cell_bytes;
  if (bytes.value.size() != need)
    return result<std::string>::failure(file_error(
        path, "holds " + std::to_string(bytes.value.size()) + " bytes, a " + std::to_string(width) + "x" +
                  std::to_string(height) + " grid needs " + std::to_string(need)));
  return bytes;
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
