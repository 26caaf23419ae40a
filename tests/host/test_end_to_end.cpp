// End to end on every real map: the bundled ones (tests/data/maps) and the GPL ones in
// ../shared/maps when that folder exists (read in place, never copied). Each run's JSON must
// validate against design.md's format (with every edge's polyline meeting its two vertices), and
// its counts must match golden_summary.tsv, so that a change to the pipeline cannot alter a real
// map's graph silently. Each map runs in both leaf modes: `paper` (--leaves paper --no-merge, the
// paper's exact graphs, the golden of before the robot leaf rule) and `robot` (the defaults).
// To accept new counts on purpose: TOPOGRID_UPDATE_GOLDEN=1 ./host_tests -g EndToEnd
#include <dirent.h>
#include <stdlib.h>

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
// unknown space treated as an obstacle, every skeleton component kept.
const std::vector<std::string> run_options = {"--robot-radius", "0.15",   "--unknown",
                                              "occupied",       "--keep", "all"};

struct leaf_mode {
  const char* name;  // the golden's key prefix
  std::vector<std::string> options;
};
const leaf_mode leaf_modes[] = {{"paper/", {"--leaves", "paper", "--no-merge"}}, {"robot/", {}}};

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
    out << "# mode/map\tvertices\tedges\tcycles  (topogrid --robot-radius 0.15 --unknown occupied --keep all;"
           " paper: --leaves paper --no-merge, robot: the defaults)\n";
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
