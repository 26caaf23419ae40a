// The run settings' names, choices and map-free checks (settings.h).
#include "topogrid_host/settings.h"

#include <math.h>
#include <stdlib.h>

#include "topogrid_host/numbers.h"

namespace topogrid_host {
namespace {

struct setting_names {
  setting s;
  const char* keyword;
  const char* option;
};
constexpr setting_names names[] = {
    {setting::none, "", ""},
    {setting::robot_radius, "robot_radius", "--robot-radius"},
    {setting::px, "px", "--px"},
    {setting::origin, "origin", "--origin"},
    {setting::origin_world, "origin_world", "--origin-world"},
    {setting::range, "range", "--range"},
    {setting::egvg, "egvg", "--egvg"},
    {setting::all_occupied, "all_occupied", "--all-occupied"},
    {setting::unknown, "unknown", "--unknown"},
    {setting::median, "median", "--median"},
    {setting::smooth, "smooth", "--smooth"},
    {setting::keep, "keep", "--keep"},
    {setting::leaves, "leaves", "--leaves"},
    {setting::merge, "merge", "--merge"},
    {setting::workspace, "workspace", "--workspace"},
    {setting::simd, "simd", "--simd"},
    {setting::max_memory, "max_memory", "--max-memory"},
};

const setting_names& names_of(setting s) {
  for (const setting_names& n : names)
    if (n.s == s) return n;
  return names[0];
}

template <typename E>
struct named {
  E value;
  const char* name;
};

constexpr named<topogrid::unknown_policy> unknown_names[] = {
    {topogrid::unknown_policy::free, "free"}, {topogrid::unknown_policy::occupied, "occupied"}};
constexpr named<topogrid::keep_mode> keep_names[] = {{topogrid::keep_mode::nearest, "nearest"},
                                                     {topogrid::keep_mode::largest, "largest"},
                                                     {topogrid::keep_mode::all, "all"}};
constexpr named<topogrid::leaf_rule> leaf_names[] = {{topogrid::leaf_rule::robot, "robot"},
                                                     {topogrid::leaf_rule::paper, "paper"}};

template <typename E, size_t N>
const char* name_of(const named<E> (&table)[N], E v) {
  for (const named<E>& n : table)
    if (n.value == v) return n.name;
  return "?";
}

// Sets `out` from `text`, or lists the names the choice takes ("a, b or c").
template <typename E, size_t N>
bool choice_from(const named<E> (&table)[N], const std::string& text, E& out, std::string& expected) {
  expected.clear();
  for (size_t i = 0; i < N; ++i) {
    if (text == table[i].name) {
      out = table[i].value;
      return true;
    }
    expected += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(table[i].name);
  }
  return false;
}

}  // namespace

const char* setting_name(setting s) {
  return names_of(s).keyword;
}
const char* setting_option(setting s) {
  return names_of(s).option;
}
std::string setting_label(setting s, setting_style style) {
  return style == setting_style::option ? setting_option(s) : setting_name(s);
}

const char* unknown_policy_name(topogrid::unknown_policy u) {
  return name_of(unknown_names, u);
}
const char* keep_mode_name(topogrid::keep_mode k) {
  return name_of(keep_names, k);
}
const char* leaf_rule_name(topogrid::leaf_rule l) {
  return name_of(leaf_names, l);
}
bool unknown_policy_from(const std::string& text, topogrid::unknown_policy& out, std::string& expected) {
  return choice_from(unknown_names, text, out, expected);
}
bool keep_mode_from(const std::string& text, topogrid::keep_mode& out, std::string& expected) {
  return choice_from(keep_names, text, out, expected);
}
bool leaf_rule_from(const std::string& text, topogrid::leaf_rule& out, std::string& expected) {
  return choice_from(leaf_names, text, out, expected);
}

bool simd_level_from(const std::string& text, topogrid::simd_level& out, std::string& expected) {
  expected.clear();
  for (uint8_t i = 0; i < topogrid::simd_level_count; ++i) {
    const auto level = static_cast<topogrid::simd_level>(i);
    if (text == topogrid::simd_level_name(level)) {
      out = level;
      return true;
    }
    expected += (i == 0 ? "" : i + 1 == topogrid::simd_level_count ? " or " : ", ") +
                std::string(topogrid::simd_level_name(level));
  }
  return false;
}

topogrid::simd_level simd_from_environment(std::string& note, std::string& error) {
  note.clear();
  error.clear();
  topogrid::simd_level level = topogrid::simd_level::automatic;
  const char* wanted = getenv("TOPOGRID_SIMD");
  const bool baseline = getenv("TOPOGRID_VEDM_BASELINE") != nullptr;
  if (wanted && *wanted) {
    std::string expected;
    if (!simd_level_from(wanted, level, expected))
      error = std::string("TOPOGRID_SIMD: expected ") + expected + ", got '" + wanted + "'";
    if (baseline) note = "TOPOGRID_VEDM_BASELINE is deprecated and ignored: TOPOGRID_SIMD is set";
    return level;
  }
  if (baseline) {
    // The core no longer reads it; for one release it means what it meant: the SSE2 code.
    note = "TOPOGRID_VEDM_BASELINE is deprecated: it now means --simd sse2 (use TOPOGRID_SIMD=sse2)";
    return topogrid::simd_available(topogrid::simd_level::sse2) ? topogrid::simd_level::sse2
                                                                : topogrid::simd_level::automatic;
  }
  return level;
}

std::string simd_unavailable(topogrid::simd_level level, setting_style style) {
  if (topogrid::simd_available(level)) return "";
  const std::string name = topogrid::simd_level_name(level);
  return setting_label(setting::simd, style) + ": " + name + " is not available (this " +
         (level == topogrid::simd_level::avx2 ? "CPU has no AVX2" : "build or CPU has no " + name + " code") +
         "; the best here is " + topogrid::simd_level_name(topogrid::simd_resolve(topogrid::simd_level::automatic)) +
         ")";
}

run_error check_settings(const run_settings& s, setting_style style) {
  using topogrid::status;
  auto refuse = [&](status code, setting field, const std::string& what) {
    return run_error{code, field, setting_label(field, style) + what};
  };
  if (!s.robot_radius) return refuse(status::bad_robot_radius, setting::robot_radius, " is required");
  // Lengths: finite, not negative; r and L also not zero.
  struct length_check {
    const std::optional<double>& v;
    setting field;
    status code;
    const char* zero;  // the message for 0, or null when 0 is let through (to the pipeline)
  };
  const length_check lengths[] = {
      {s.robot_radius, setting::robot_radius, status::bad_robot_radius, nullptr},
      {s.range, setting::range, status::bad_range, ": r must be positive"},
      {s.egvg, setting::egvg, status::bad_argument, ": L must be positive"},
  };
  for (const length_check& l : lengths) {
    if (!l.v) continue;
    if (!within(*l.v, -1e308, 1e308)) return refuse(l.code, l.field, ": not a finite number");
    if (*l.v < 0) return refuse(l.code, l.field, ": negative length " + number_text(*l.v));
  }
  for (const length_check& l : lengths)
    if (l.v && *l.v == 0 && l.zero) return refuse(l.code, l.field, l.zero);
  if (s.origin_px && s.origin_world)
    return run_error{status::bad_argument, setting::origin_world,
                     setting_label(setting::origin, style) + " and " + setting_label(setting::origin_world, style) +
                         " exclude each other"};
  if (s.origin_px && (s.origin_px->x != floor(s.origin_px->x) || s.origin_px->y != floor(s.origin_px->y)))
    return refuse(status::bad_argument, setting::origin, ": pixel coordinates must be integers");
  if (s.origin_world && (!within(s.origin_world->x, -1e308, 1e308) || !within(s.origin_world->y, -1e308, 1e308)))
    return refuse(status::bad_argument, setting::origin_world, ": not a finite number");
  for (const auto& k : {std::make_pair(setting::median, s.median), std::make_pair(setting::smooth, s.smooth)})
    if (k.second != 0 && k.second != 3 && k.second != 5)
      return refuse(status::bad_argument, k.first,
                    ": kernel size must be 3 or 5, got '" + std::to_string(k.second) + "'");
  const std::string simd = simd_unavailable(s.simd, style);
  if (!simd.empty()) return run_error{status::bad_argument, setting::simd, simd};
  return run_error{};
}

}  // namespace topogrid_host
