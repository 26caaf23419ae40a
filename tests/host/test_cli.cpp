// The built `topogrid` binary: bad arguments and inputs end with one stderr line, a non-zero
// exit code and no output file (not even a temporary one); good runs write the documented formats.
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "host_fixture.h"

// CppUTest last: its leak-checking macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using host_test::scratch_dir;

namespace {

struct run_result {
  int exit_code;
  std::string err;
  std::string out;
};

run_result run_topogrid(const std::string& args) {
  scratch_dir logs;
  const std::string cmd =
      std::string(TOPOGRID_BINARY) + " " + args + " >" + logs.file("out") + " 2>" + logs.file("err");
  const int status = std::system(cmd.c_str());
  run_result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = host_test::read_all(logs.file("err"));
  r.out = host_test::read_all(logs.file("out"));
  return r;
}

std::string tb3_yaml() {
  return std::string(TOPOGRID_TEST_DATA_DIR) + "/maps/tb3_world.yaml";
}

}  // namespace

TEST_GROUP(Cli) {
  scratch_dir dir;
  std::string outputs() {
    return " --json " + dir.file("g.json") + " --svg " + dir.file("g.svg") + " --png " + dir.file("g.png") +
           " --dump-vedm " + dir.file("g.vedm");
  }
  // Non-zero exit, exactly one line on stderr mentioning `problem`, and `dir` left as it was.
  void check_refused(const std::string& args, const std::string& problem,
                     const std::vector<std::string>& files_before) {
    const run_result r = run_topogrid(args + outputs());
    CHECK(r.exit_code != 0);
    CHECK_TRUE_TEXT(r.err.find(problem) != std::string::npos, r.err.c_str());
    LONGS_EQUAL(1, std::count(r.err.begin(), r.err.end(), '\n'));
    CHECK(dir.files() == files_before);
  }
};

TEST(Cli, NonNumericOption) {
  check_refused(tb3_yaml() + " --robot-radius abc", "'abc' is not a number", {});
}

TEST(Cli, NegativeRobotSize) {
  check_refused(tb3_yaml() + " --robot-radius -0.2", "negative length", {});
}

TEST(Cli, MissingRobotSize) {
  check_refused(tb3_yaml(), "--robot-radius is required", {});
}

TEST(Cli, UnknownOption) {
  check_refused(tb3_yaml() + " --robot-radius 0.2 --fast", "unknown option --fast", {});
}

TEST(Cli, OriginOutsideTheGrid) {
  check_refused(tb3_yaml() + " --robot-radius 0.2 --origin 500,10",
                "origin (500, 10) is outside the 384x384 grid", {});
}

TEST(Cli, OriginOnAnOccupiedPixel) {
  dir.write("wall.pgm", host_test::pgm_bytes(3, 1, {254, 0, 254}));
  check_refused(dir.file("wall.pgm") + " --robot-radius 1 --origin 1,0", "is an occupied pixel",
                {"wall.pgm"});
}

TEST(Cli, RobotUnderOnePixel) {
  check_refused(tb3_yaml() + " --robot-radius 0.01", "under one pixel", {});
}

TEST(Cli, MissingMap) {
  check_refused(dir.file("none.yaml") + " --robot-radius 0.2", "none.yaml: no such file", {});
}

TEST(Cli, TruncatedImage) {
  std::string bytes = host_test::pgm_bytes(10, 10, std::vector<unsigned char>(100, 254));
  bytes.resize(bytes.size() - 3);
  dir.write("t.pgm", bytes);
  check_refused(dir.file("t.pgm") + " --robot-radius 1", "truncated PGM", {"t.pgm"});
}

TEST(Cli, UnwritableOutputLeavesNothing) {
  const run_result r =
      run_topogrid(tb3_yaml() + " --robot-radius 0.2 --json " + dir.file("no/such/folder/g.json"));
  CHECK(r.exit_code != 0);
  CHECK_TRUE_TEXT(r.err.find("g.json: no such folder") != std::string::npos, r.err.c_str());
  CHECK(dir.files().empty());
}

TEST(Cli, GoodRunWritesEveryOutput) {
  const run_result r =
      run_topogrid(tb3_yaml() + " --robot-radius 0.15 --unknown occupied --time" + outputs());
  LONGS_EQUAL(0, r.exit_code);
  CHECK((dir.files() == std::vector<std::string>{"g.json", "g.png", "g.svg", "g.vedm"}));
  for (const char* step : {"step 1 ", "step 3 ", "step 4 ", "step 5 ", "steps 6-10 "})
    CHECK_TRUE_TEXT(r.err.find(std::string("time ") + step) != std::string::npos, r.err.c_str());
  const nlohmann::json j = nlohmann::json::parse(host_test::read_all(dir.file("g.json")));
  STRCMP_EQUAL("topogrid-graph", j["format"].get<std::string>().c_str());
  STRCMP_EQUAL("occupied", j["params"]["unknown"].get<std::string>().c_str());
  DOUBLES_EQUAL(3.0, j["params"]["robot_radius_px"].get<double>(), 0);  // 0.15 m / 0.05 m
  CHECK(j["vertices"].size() > 3);
  // vEDM dump: header, then 384 * 384 pairs of int16.
  const std::string v = host_test::read_all(dir.file("g.vedm"));
  const std::string header = "TGVEDM1\n384 384\n";
  CHECK(v.compare(0, header.size(), header) == 0);
  LONGS_EQUAL(header.size() + 384u * 384u * 4u, v.size());
  // The origin pixel was reached and is not a seed: it has a vector, not (-32768, -32768).
  const size_t at =
      header.size() +
      (static_cast<size_t>(j["origin_px"][1].get<int>()) * 384u + j["origin_px"][0].get<size_t>()) * 4u;
  CHECK(!(v[at] == 0 && static_cast<unsigned char>(v[at + 1]) == 0x80));
  // Pixel (0, 0) is outside the walls and unknown (occupied here), not reached: no vector.
  CHECK(v[header.size()] == 0 && static_cast<unsigned char>(v[header.size() + 1]) == 0x80);
  const std::string png = host_test::read_all(dir.file("g.png"));
  CHECK(png.compare(0, 4, "\x89PNG") == 0);
  CHECK(host_test::read_all(dir.file("g.svg")).find("<svg") != std::string::npos);
}

TEST(Cli, JsonToStdout) {
  const run_result r = run_topogrid(tb3_yaml() + " --robot-radius 0.15 --json -");
  LONGS_EQUAL(0, r.exit_code);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["origin_default"].get<bool>());
  CHECK_TRUE_TEXT(r.err.find("the free pixel nearest the grid centre") != std::string::npos, r.err.c_str());
}

// ---- conventions: --version, --opt=value, short forms, repeats refused ----

TEST(Cli, Version) {
  const run_result r = run_topogrid("--version");
  LONGS_EQUAL(0, r.exit_code);
  CHECK_TRUE_TEXT(r.out.compare(0, 9, "topogrid ") == 0 && r.out.back() == '\n', r.out.c_str());
  CHECK(r.err.empty());
}

TEST(Cli, HelpStatesTheDefaultsByInputKind) {
  const run_result r = run_topogrid("--help");
  LONGS_EQUAL(0, r.exit_code);
  for (const char* text : {"-r,--robot-radius", "-o,--json", "--version",
                           "YAML map (a saved map): --unknown occupied, --range the whole map",
                           "plain PGM/PNG image (a local grid, as in the paper): --unknown free"})
    CHECK_TRUE_TEXT(r.out.find(text) != std::string::npos, text);
}

TEST(Cli, EqualsFormAndShortFormsGiveTheSameGraph) {
  const run_result a = run_topogrid(tb3_yaml() + " -r 0.15 -o " + dir.file("a.json"));
  const run_result b = run_topogrid(tb3_yaml() + " --robot-radius=0.15 --json=" + dir.file("b.json"));
  LONGS_EQUAL(0, a.exit_code);
  LONGS_EQUAL(0, b.exit_code);
  const std::string ja = host_test::read_all(dir.file("a.json"));
  CHECK(ja.size() > 1000);
  CHECK(ja == host_test::read_all(dir.file("b.json")));
}

TEST(Cli, RepeatedOptionRefused) {
  check_refused(tb3_yaml() + " -r 0.1 --robot-radius 0.2", "--robot-radius given more than once", {});
}

TEST(Cli, RepeatedFlagRefused) {
  check_refused(tb3_yaml() + " -r 2 --px --px", "--px given more than once", {});
}

TEST(Cli, SecondMapRefused) {
  check_refused(tb3_yaml() + " " + tb3_yaml() + " -r 0.2", "a second map", {});
}

// ---- defaults by input kind, printed once ----

TEST(Cli, SavedMapDefaultsPrintedOnce) {
  const run_result r = run_topogrid(tb3_yaml() + " -r 0.15 -o " + dir.file("g.json"));
  LONGS_EQUAL(0, r.exit_code);
  LONGS_EQUAL(1, std::count(r.err.begin(), r.err.end(), '\n'));  // one line: the defaults
  for (const char* text : {"defaults for a YAML map", "--unknown occupied", "--range 544 px (the whole map)",
                           "the free pixel nearest the grid centre"})
    CHECK_TRUE_TEXT(r.err.find(text) != std::string::npos, r.err.c_str());
  const nlohmann::json j = nlohmann::json::parse(host_test::read_all(dir.file("g.json")));
  CHECK(j["defaults"] == nlohmann::json({"origin", "range", "unknown"}));
}

TEST(Cli, PlainImageDefaultsPrintedOnce) {
  const std::string pgm = std::string(TOPOGRID_TEST_DATA_DIR) + "/maps/tb3_world.pgm";
  const run_result r = run_topogrid(pgm + " -r 3 -o " + dir.file("g.json"));
  LONGS_EQUAL(0, r.exit_code);
  LONGS_EQUAL(1, std::count(r.err.begin(), r.err.end(), '\n'));
  for (const char* text : {"defaults for a plain image", "--unknown free", "--range 384 px"})
    CHECK_TRUE_TEXT(r.err.find(text) != std::string::npos, r.err.c_str());
}

TEST(Cli, NothingChosenNothingPrinted) {
  const run_result r = run_topogrid(
      tb3_yaml() + " -r 0.15 --unknown occupied --range 10 --origin 191,191 -o " + dir.file("g.json"));
  LONGS_EQUAL(0, r.exit_code);
  STRCMP_EQUAL("", r.err.c_str());
}

// ---- warnings: one line each, exit 0 ----

TEST(Cli, WarnsWhenTheRobotFitsNowhere) {
  // A 5 m robot on the 19 m TurtleBot3 arena, whose passages are under 1.5 m wide.
  const run_result r = run_topogrid(tb3_yaml() + " -r 5 -o " + dir.file("g.json"));
  LONGS_EQUAL(0, r.exit_code);
  CHECK_TRUE_TEXT(r.err.find("warning: ") != std::string::npos, r.err.c_str());
  CHECK_TRUE_TEXT(r.err.find("the robot (radius 5.00 m (100.0 px)) is larger than every free region") !=
                      std::string::npos,
                  r.err.c_str());
  LONGS_EQUAL(0, nlohmann::json::parse(host_test::read_all(dir.file("g.json")))["vertices"].size());
}

TEST(Cli, WarnsWhenNoOutputIsRequested) {
  const run_result r = run_topogrid(tb3_yaml() + " -r 0.15 --unknown occupied --range 10 --origin 191,191");
  LONGS_EQUAL(0, r.exit_code);
  CHECK_TRUE_TEXT(r.err.find("warning: no output requested: nothing written") != std::string::npos,
                  r.err.c_str());
  LONGS_EQUAL(1, std::count(r.err.begin(), r.err.end(), '\n'));
  CHECK(r.out.empty());
}

TEST(Cli, WarnsThatTheYawIsIgnored) {
  const std::string image = std::string(TOPOGRID_TEST_DATA_DIR) + "/maps/tb3_world.pgm";
  dir.write("yaw.yaml", host_test::yaml_text(image, "", "0.05", "[-10.0, -10.0, 0.7]"));
  const run_result r = run_topogrid(dir.file("yaw.yaml") + " -r 0.15 -o " + dir.file("g.json"));
  LONGS_EQUAL(0, r.exit_code);
  CHECK_TRUE_TEXT(r.err.find("the map's origin yaw (0.7000 rad) is ignored") != std::string::npos,
                  r.err.c_str());
  const nlohmann::json j = nlohmann::json::parse(host_test::read_all(dir.file("g.json")));
  DOUBLES_EQUAL(0.7, j["map"]["origin"][2].get<double>(), 0);
}

// ---- --origin-world answers in metres ----

TEST(Cli, OriginWorldOutsideTheMapInMetres) {
  check_refused(
      tb3_yaml() + " -r 0.15 --origin-world 100,2.5",
      "--origin-world (100.000, 2.500) m is outside the map (x -10.000 .. 9.200 m, y -10.000 .. 9.200 m)",
      {});
}

TEST(Cli, OriginWorldOnAnOccupiedPixelInMetres) {
  // Pixel (0, 0), the top-left corner, is unknown: occupied for a saved map.
  check_refused(tb3_yaml() + " -r 0.15 --origin-world -9.975,9.175",
                "--origin-world (-9.975, 9.175) m is on an occupied pixel (0, 0)", {});
}
