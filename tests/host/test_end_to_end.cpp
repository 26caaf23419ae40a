// End to end on every real map: the bundled ones (tests/data/maps) and the GPL ones in
// ../shared/maps when that folder exists (read in place, never copied). Each run's JSON must
// validate against the format of docs/design.md (with every edge's polyline meeting its two
// vertices), and its counts must match golden_summary.tsv, so that a change to the pipeline cannot
// alter a real map's graph silently. Each map runs in both leaf modes: `paper` (--leaves paper,
// which merges nothing: the paper's exact graphs) and `robot` (the defaults).
// To accept new counts on purpose: TOPOGRID_UPDATE_GOLDEN=1 ./host_tests -g EndToEnd
#include <dirent.h>
#include <stdlib.h>
#include <ctype.h>
#include <math.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "host_fixture.h"
#include "run_helpers.h"

// CppUTest last: its leak-checking macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

namespace {

// The maps' YAML files in a folder, sorted; none when it does not exist.
std::vector<std::string> yaml_files(const std::string& folder) {
  std::vector<std::string> names;
  if (DIR* d = opendir(folder.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > 5 && n.compare(n.size() - 5, 5, ".yaml") == 0) names.push_back(n);
    }
    closedir(d);
  }
  std::sort(names.begin(), names.end());
  return names;
}

// The settings every map runs with: a 0.15 m robot (a small platform such as a TurtleBot),
// every skeleton component kept, and the defaults of a saved map (unknown occupied, the range
// covering the whole map, the origin nearest the centre), which each run checks it was given.
const std::vector<std::string> run_options = {"--robot-radius", "0.15", "--keep", "all"};

void check_saved_map_defaults(const std::string& name, const nlohmann::json& j) {
  const nlohmann::json defaults = {"origin", "range", "unknown"};
  CHECK_TRUE_TEXT(j["defaults"] == defaults, (name + ": " + j["defaults"].dump()).c_str());
  STRCMP_EQUAL("occupied", j["params"]["unknown"].get<std::string>().c_str());
  const double diagonal = ceil(hypot(j["width"].get<double>(), j["height"].get<double>()));
  DOUBLES_EQUAL(diagonal, j["params"]["range_px"].get<double>(), 0);
}

struct leaf_mode {
  const char* name;  // the golden's key prefix
  std::vector<std::string> options;
};
const leaf_mode leaf_modes[] = {{"paper/", {"--leaves", "paper"}}, {"robot/", {}}};

std::string summary_line(const std::string& key, const nlohmann::json& j) {
  return key + "\t" + std::to_string(j["vertices"].size()) + "\t" + std::to_string(j["edges"].size()) + "\t" +
         std::to_string(j["graph"]["cycles"].get<int>());
}

std::map<std::string, std::string> read_golden() {
  std::map<std::string, std::string> lines;
  std::ifstream in(TOPOGRID_GOLDEN_FILE);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    lines[line.substr(0, line.find('\t'))] = line;
  }
  return lines;
}

void run_folder(const std::string& folder, const std::string& prefix, const leaf_mode& mode,
                std::vector<std::string>& summary) {
  for (const std::string& name : yaml_files(folder)) {
    std::vector<std::string> args = {folder + "/" + name};
    args.insert(args.end(), run_options.begin(), run_options.end());
    args.insert(args.end(), mode.options.begin(), mode.options.end());
    std::string error;
    const nlohmann::json j = host_test::run_to_json(args, error);
    CHECK_TRUE_TEXT(error.empty(), error.c_str());
    const std::string problem = host_test::validate_graph_json(j);
    CHECK_TRUE_TEXT(problem.empty(), (name + ": " + problem).c_str());
    STRCMP_EQUAL("ok", j["status"].get<std::string>().c_str());
    check_saved_map_defaults(name, j);
    CHECK_TRUE_TEXT(j["vertices"].size() >= 2, name.c_str());  // every real map has some structure
    summary.push_back(summary_line(mode.name + prefix + name.substr(0, name.size() - 5), j));
  }
}

}  // namespace

TEST_GROUP(EndToEnd){};

TEST(EndToEnd, EveryMapValidatesAndMatchesTheGoldenSummary) {
  std::vector<std::string> summary;
  const bool shared = !yaml_files(TOPOGRID_SHARED_MAPS_DIR).empty();
  for (const leaf_mode& mode : leaf_modes) {
    run_folder(std::string(TOPOGRID_TEST_DATA_DIR) + "/maps", "bundled/", mode, summary);
    if (shared) run_folder(TOPOGRID_SHARED_MAPS_DIR, "shared/", mode, summary);
  }
  CHECK(summary.size() >= 16);

  if (getenv("TOPOGRID_UPDATE_GOLDEN")) {
    std::ofstream out(TOPOGRID_GOLDEN_FILE);
    out << "# mode/map\tvertices\tedges\tcycles  (topogrid --robot-radius 0.15 --keep all: a saved map's "
           "defaults; paper: --leaves paper, robot: the defaults)\n";
    for (const std::string& line : summary) out << line << "\n";
    return;
  }
  const std::map<std::string, std::string> golden = read_golden();
  for (const std::string& line : summary) {
    const std::string key = line.substr(0, line.find('\t'));
    const auto it = golden.find(key);
    CHECK_TRUE_TEXT(it != golden.end(), ("no golden line for " + key).c_str());
    if (it != golden.end()) STRCMP_EQUAL(it->second.c_str(), line.c_str());
  }
}

namespace {

// The longest run of digits after a decimal point in a JSON text.
size_t most_decimals(const std::string& text) {
  size_t most = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '.') continue;
    size_t k = i + 1;
    while (k < text.size() && isdigit(static_cast<unsigned char>(text[k]))) ++k;
    most = std::max(most, k - i - 1);
  }
  return most;
}

std::string map_json_text(const std::vector<std::string>& args) {
  using namespace topogrid_host;
  const result<cli_options> o = parse_cli(args);
  const result<occupancy_map> m = read_map(o.value.map_path);
  const result<pipeline_output> r = run_pipeline(m.value, o.value);
  CHECK_TRUE_TEXT(r.ok(), r.error.c_str());
  return graph_json(m.value, o.value, r.value);
}

}  // namespace

// Version 2's layout: one header member group per line, then one vertex or edge per line, and
// no float noise (0.05 m/px resolves a 16th of a pixel with 3 decimals; px values use 4 at most).
TEST(EndToEnd, CompactJsonOneVertexOrEdgePerLine) {
  const std::string text =
      map_json_text({std::string(TOPOGRID_TEST_DATA_DIR) + "/maps/nav2_warehouse.yaml", "-r", "0.2"});
  const nlohmann::json j = nlohmann::json::parse(text);
  const size_t lines = static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
  const size_t header_lines = 10;  // "{", 7 header lines, "vertices":[ ... "edges":[ ... "]", "}"
  LONGS_EQUAL(header_lines + j["vertices"].size() + j["edges"].size(), lines);
  CHECK(j["edges"].size() > 50);
  CHECK_TRUE_TEXT(most_decimals(text) <= 4, text.substr(0, 400).c_str());
  for (const auto& e : j["edges"]) {
    CHECK(text.find("\"id\":" + std::to_string(e["id"].get<int>()) + ",\"a\":") != std::string::npos);
  }
}

// A plain image is a local grid: the paper's defaults (unknown free, range min(w, h)).
TEST(EndToEnd, PlainImageKeepsThePapersDefaults) {
  std::string error;
  const nlohmann::json j =
      host_test::run_to_json({std::string(TOPOGRID_TEST_DATA_DIR) + "/maps/tb3_world.pgm", "-r", "3"}, error);
  CHECK_TRUE_TEXT(error.empty(), error.c_str());
  STRCMP_EQUAL("free", j["params"]["unknown"].get<std::string>().c_str());
  LONGS_EQUAL(384, j["params"]["range_px"].get<int>());
  CHECK(j["resolution"].is_null());
  CHECK(!j["params"].contains("robot_radius_m"));
  CHECK(j["defaults"] == nlohmann::json({"origin", "range", "unknown"}));
  STRCMP_EQUAL("", host_test::validate_graph_json(j).c_str());
}

// What the user gives is not a default, and is not listed as one.
TEST(EndToEnd, GivenSettingsAreNotDefaults) {
  std::string error;
  const nlohmann::json j =
      host_test::run_to_json({std::string(TOPOGRID_TEST_DATA_DIR) + "/maps/tb3_world.yaml", "-r", "0.15",
                              "--unknown", "free", "--range=5", "--origin", "191,191"},
                             error);
  CHECK_TRUE_TEXT(error.empty(), error.c_str());
  CHECK(j["defaults"].empty());
  STRCMP_EQUAL("free", j["params"]["unknown"].get<std::string>().c_str());
  LONGS_EQUAL(100, j["params"]["range_px"].get<int>());  // 5 m at 0.05 m/px
  DOUBLES_EQUAL(5.0, j["params"]["range_m"].get<double>(), 0);
  CHECK(j["map"]["origin"] == nlohmann::json({-10.0, -10.0, 0.0}));
}

// ---- pictures: the legend and the scale bar are drawn ----

namespace {

struct rendered {
  topogrid_host::occupancy_map map;
  topogrid_host::pipeline_output run;
};

rendered run_map(const std::vector<std::string>& args) {
  using namespace topogrid_host;
  const result<cli_options> o = parse_cli(args);
  rendered r;
  r.map = read_map(o.value.map_path).value;
  result<pipeline_output> p = run_pipeline(r.map, o.value);
  CHECK_TRUE_TEXT(p.ok(), p.error.c_str());
  r.run = std::move(p.value);
  return r;
}

// Pixels of exactly colour c in rows [y0, y1).
size_t count_colour(const topogrid_host::picture& pic, topogrid_host::rgb8 c, int32_t y0, int32_t y1) {
  size_t n = 0;
  for (int32_t y = y0; y < y1; ++y)
    for (int32_t x = 0; x < pic.width; ++x) {
      const uint8_t* p =
          &pic.rgb[(static_cast<size_t>(y) * static_cast<size_t>(pic.width) + static_cast<size_t>(x)) * 3u];
      n += p[0] == c.r && p[1] == c.g && p[2] == c.b;
    }
  return n;
}

// The longest horizontal run of black pixels in rows [y0, y1).
int32_t longest_black_run(const topogrid_host::picture& pic, int32_t y0, int32_t y1) {
  int32_t best = 0;
  for (int32_t y = y0; y < y1; ++y) {
    int32_t run = 0;
    for (int32_t x = 0; x < pic.width; ++x) {
      const uint8_t* p =
          &pic.rgb[(static_cast<size_t>(y) * static_cast<size_t>(pic.width) + static_cast<size_t>(x)) * 3u];
      run = (p[0] == 0 && p[1] == 0 && p[2] == 0) ? run + 1 : 0;
      best = std::max(best, run);
    }
  }
  return best;
}

}  // namespace

TEST_GROUP(Pictures){};

TEST(Pictures, PngHasALegendOfEveryColourAndAScaleBarInMetres) {
  const rendered r = run_map({std::string(TOPOGRID_TEST_DATA_DIR) + "/maps/tb3_world.yaml", "-r", "0.15"});
  const topogrid_host::picture pic = topogrid_host::render_png_picture(r.map, r.run);
  LONGS_EQUAL(3, pic.scale);  // 384 px map, enlarged 3 times
  LONGS_EQUAL(384 * 3, pic.map_height);
  CHECK(pic.height > pic.map_height + 40);  // the legend strip below the map
  // Every legend colour stands in the strip, as a swatch of at least 8 x 8 exact pixels
  // (antialiasing touches only the rims).
  const std::vector<topogrid_host::rgb8> legend = {{245, 245, 245},  // free
                                                   {175, 175, 175},  // unknown
                                                   {35, 35, 35},     // occupied
                                                   {235, 130, 30},
                                                   {250, 165, 200},
                                                   {225, 70, 150},
                                                   {150, 0, 20},
                                                   {0, 150, 60},
                                                   topogrid_host::degree_colour(1),
                                                   topogrid_host::degree_colour(2),
                                                   topogrid_host::degree_colour(3),
                                                   topogrid_host::degree_colour(4)};
  for (const topogrid_host::rgb8& c : legend) {
    const size_t n = count_colour(pic, c, pic.map_height, pic.height);
    CHECK_TRUE_TEXT(n >= 20, ("legend colour " + std::to_string(c.r) + "," + std::to_string(c.g) + "," +
                              std::to_string(c.b) + ": " + std::to_string(n) + " px")
                                 .c_str());
  }
  // The scale bar: a solid black bar whose length is 1, 2 or 5 times a power of ten metres.
  const int32_t bar = longest_black_run(pic, pic.map_height, pic.height);
  CHECK_TRUE_TEXT(bar >= 40, std::to_string(bar).c_str());
  const double metres = bar * 0.05 / pic.scale;
  const double mantissa = metres / pow(10.0, floor(log10(metres) + 1e-9));
  CHECK_TRUE_TEXT(fabs(mantissa - 1) < 0.02 || fabs(mantissa - 2) < 0.04 || fabs(mantissa - 5) < 0.1,
                  std::to_string(metres).c_str());
  // And none of the legend is painted over the map: the map area's top-left pixel is unknown grey.
  LONGS_EQUAL(175, pic.rgb[0]);
}

// cairo writes SVG colours as percentages: "rgb(0%,35.294118%,100%)".
std::string cairo_svg_colour(topogrid_host::rgb8 c) {
  auto pct = [](uint8_t v) {
    char buf[32];
    snprintf(buf, sizeof buf, "%.6f", v * 100.0 / 255.0);
    std::string s = buf;
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s + "%";
  };
  return "rgb(" + pct(c.r) + "," + pct(c.g) + "," + pct(c.b) + ")";
}

TEST(Pictures, SvgDrawsTheLegendAndTheGraphAsVectors) {
  const rendered r = run_map({std::string(TOPOGRID_TEST_DATA_DIR) + "/maps/tb3_world.yaml", "-r", "0.15"});
  const std::string svg = topogrid_host::svg_picture(r.map, r.run);
  CHECK(svg.find("<svg") != std::string::npos);
  CHECK(svg.find("width=\"1152px\"") != std::string::npos);
  CHECK(svg.find("data:image/png;base64,") != std::string::npos);  // the map layers
  CHECK(svg.find("<symbol") != std::string::npos);                 // the legend's glyphs
  for (uint32_t degree = 1; degree <= 4; ++degree) {
    const std::string colour = cairo_svg_colour(topogrid_host::degree_colour(degree));
    CHECK_TRUE_TEXT(svg.find(colour) != std::string::npos, colour.c_str());
  }
}
