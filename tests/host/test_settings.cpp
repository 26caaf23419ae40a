// The run settings (port/host's settings.h): the checks give a status and the setting's name,
// the variant level comes from --simd or TOPOGRID_SIMD (the command line wins), an unavailable
// level is an option error naming it, and the JSON says the level that ran.
#include <nlohmann/json.hpp>

#include "cli_run.h"
#include "topogrid/version.h"
#include "topogrid_host/cli_options.h"
#include "topogrid_host/map.h"
#include "topogrid_host/pipeline.h"
#include "topogrid_host/settings.h"

// CppUTest last: its leak-checking macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace topogrid_host;

namespace {

std::string pillars() {
  return std::string(TOPOGRID_TEST_DATA_DIR) + "/maps/tb3_world.yaml";
}

// The JSON's first line and the parsed document of `topogrid MAP -r 0.2 ARGS -o -`.
struct json_run {
  host_test::cli_result r;
  std::string first_line;
  nlohmann::json doc;
};

json_run run_json(std::vector<std::string> args, const std::string& env = "") {
  std::vector<std::string> all = {pillars(), "-r", "0.2", "-o", "-"};
  all.insert(all.end(), args.begin(), args.end());
  json_run j;
  j.r = host_test::run_cli(all, 60, env.empty() ? "" : "export " + env);
  if (j.r.exit_code == 0) {
    // The graph JSON's header: "{\n" then the line with format, version, generator, simd.
    const size_t start = j.r.out.find('\n') + 1;
    j.first_line = j.r.out.substr(start, j.r.out.find('\n', start) - start);
    j.doc = nlohmann::json::parse(j.r.out);
  }
  return j;
}

}  // namespace

TEST_GROUP(Settings){};

TEST(Settings, ChecksNameTheSettingAndItsStatus) {
  run_settings s;
  run_error e = check_settings(s, setting_style::keyword);
  CHECK(e.status == topogrid::status::bad_robot_radius);
  CHECK(e.field == setting::robot_radius);
  s.robot_radius = -0.2;
  e = check_settings(s, setting_style::keyword);
  CHECK(e.field == setting::robot_radius);
  STRCMP_EQUAL("robot_radius: negative length -0.2", e.message.c_str());
  STRCMP_EQUAL("--robot-radius: negative length -0.2", check_settings(s, setting_style::option).message.c_str());
  s.robot_radius = 0.2;
  s.range = 0.0;
  e = check_settings(s, setting_style::keyword);
  CHECK(e.status == topogrid::status::bad_range);
  CHECK(e.field == setting::range);
  s.range.reset();
  s.origin_px = point2{1.5, 2};
  e = check_settings(s, setting_style::keyword);
  CHECK(e.status == topogrid::status::bad_argument);
  CHECK(e.field == setting::origin);
  s.origin_px.reset();
  s.median = 4;
  CHECK(check_settings(s, setting_style::keyword).field == setting::median);
  s.median = 3;
  CHECK(check_settings(s, setting_style::keyword).ok());
}

TEST(Settings, PipelineErrorsCarryTheSetting) {
  const result<occupancy_map> m = read_map(pillars());
  CHECK_TRUE(m.ok());
  run_settings s;
  s.robot_radius = 0.2;
  s.origin_px = point2{double(m.value.width), 0};  // one past the last column
  pipeline_input in;
  in.name = "MAP";
  in.style = setting_style::keyword;
  run_error why;
  const result<pipeline_output> r = run_pipeline(m.value, s, in, &why);
  CHECK_FALSE(r.ok());
  CHECK(why.status == topogrid::status::origin_outside);
  CHECK(why.field == setting::origin);
  STRCMP_EQUAL(r.error.c_str(), why.message.c_str());
  s.origin_px.reset();
  s.robot_radius = 0.01;  // under one pixel at 0.05 m/px
  CHECK_FALSE(run_pipeline(m.value, s, in, &why).ok());
  CHECK(why.field == setting::robot_radius);
  CHECK(why.status == topogrid::status::bad_robot_radius);
  CHECK_TRUE_TEXT(why.message.rfind("MAP: robot_radius is under one pixel", 0) == 0, why.message.c_str());
}

TEST(Settings, EveryLevelRunsOrIsRefusedByName) {
  for (uint8_t i = 0; i < topogrid::simd_level_count; ++i) {
    const auto level = static_cast<topogrid::simd_level>(i);
    const std::string name = topogrid::simd_level_name(level);
    const json_run j = run_json({"--simd", name});
    if (topogrid::simd_available(level)) {
      LONGS_EQUAL_TEXT(0, j.r.exit_code, j.r.err.c_str());
      STRCMP_EQUAL(topogrid::simd_level_name(topogrid::simd_resolve(level)),
                   j.doc.at("simd").get<std::string>().c_str());
    } else {
      LONGS_EQUAL(2, j.r.exit_code);
      LONGS_EQUAL(1, j.r.err_lines());
      CHECK_TRUE_TEXT(j.r.err.find("--simd: " + name + " is not available") != std::string::npos, j.r.err.c_str());
      CHECK(j.r.out.empty());
    }
  }
}

TEST(Settings, TheJsonNamesTheLevelRightAfterTheGenerator) {
  const json_run j = run_json({});
  LONGS_EQUAL_TEXT(0, j.r.exit_code, j.r.err.c_str());
  const std::string resolved = topogrid::simd_level_name(topogrid::simd_resolve(topogrid::simd_level::automatic));
  const std::string expected = std::string("\"generator\":\"topogrid ") + TOPOGRID_VERSION_STRING +
                               "\",\"simd\":\"" + resolved + "\"";
  CHECK_TRUE_TEXT(j.first_line.find(expected) != std::string::npos, j.first_line.c_str());
  CHECK(resolved != "auto");
}

TEST(Settings, TheEnvironmentAsksAndTheCommandLineWins) {
  json_run j = run_json({}, "TOPOGRID_SIMD=plain");
  LONGS_EQUAL_TEXT(0, j.r.exit_code, j.r.err.c_str());
  STRCMP_EQUAL("plain", j.doc.at("simd").get<std::string>().c_str());
  const std::string best = topogrid::simd_level_name(topogrid::simd_resolve(topogrid::simd_level::automatic));
  j = run_json({"--simd", "auto"}, "TOPOGRID_SIMD=plain");
  STRCMP_EQUAL(best.c_str(), j.doc.at("simd").get<std::string>().c_str());
  j = run_json({}, "TOPOGRID_SIMD=fastest");
  LONGS_EQUAL(2, j.r.exit_code);
  CHECK_TRUE_TEXT(j.r.err.find("TOPOGRID_SIMD: expected auto, plain") != std::string::npos, j.r.err.c_str());
  // The same outputs at every level (the variants are bit-exact): the graph part of the JSON.
  const json_run plain = run_json({"--simd", "plain"});
  const json_run automatic = run_json({});
  CHECK(plain.doc.at("vertices") == automatic.doc.at("vertices"));
  CHECK(plain.doc.at("edges") == automatic.doc.at("edges"));
}

TEST(Settings, TheDeprecatedBaselineVariableMeansSse2) {
  json_run j = run_json({}, "TOPOGRID_VEDM_BASELINE=1");
  LONGS_EQUAL_TEXT(0, j.r.exit_code, j.r.err.c_str());
  CHECK_TRUE_TEXT(j.r.err.find("TOPOGRID_VEDM_BASELINE is deprecated") != std::string::npos, j.r.err.c_str());
  if (topogrid::simd_available(topogrid::simd_level::sse2))
    STRCMP_EQUAL("sse2", j.doc.at("simd").get<std::string>().c_str());
  j = run_json({}, "TOPOGRID_VEDM_BASELINE=1 TOPOGRID_SIMD=plain");
  STRCMP_EQUAL("plain", j.doc.at("simd").get<std::string>().c_str());
  CHECK(j.r.err.find("ignored") != std::string::npos);
}

TEST(Settings, TimeSaysTheLevel) {
  const host_test::cli_result r = host_test::run_cli({pillars(), "-r", "0.2", "--simd", "plain", "--time"});
  LONGS_EQUAL_TEXT(0, r.exit_code, r.err.c_str());
  CHECK_TRUE_TEXT(r.err.find("simd: plain (step 3 ") != std::string::npos, r.err.c_str());
}
