// topogrid: occupancy map in, skeleton graph (JSON), vector field and pictures out.
// Every failure is one line on stderr naming the file and the problem, and exit status 1 (2 for
// a bad command line); an exception (bad_alloc included) becomes such a line, never an abort.
// Outputs are checked before the run (atomic_file.h: none may be an input or another output,
// every folder must take a file), written whole, and renamed into place together at the end.
#include <stdio.h>

#include <chrono>
#include <functional>
#include <list>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "topogrid_host/atomic_file.h"
#include "topogrid_host/cli_options.h"
#include "topogrid_host/graph_formats.h"
#include "topogrid_host/map.h"
#include "topogrid_host/outputs.h"
#include "topogrid_host/pipeline.h"

namespace {

using namespace topogrid_host;
using clock_type = std::chrono::steady_clock;

constexpr int exit_usage = 2;
constexpr int exit_failure = 1;

// The file an unexpected failure is blamed on (the map once it is known).
std::string current_file = "topogrid";

int fail(const std::string& line, int code) {
  fprintf(stderr, "topogrid: %s\n", line.c_str());
  return code;
}

int64_t micros_since(clock_type::time_point start) {
  return std::chrono::duration_cast<std::chrono::microseconds>(clock_type::now() - start).count();
}

void print_times(const pipeline_output& r, int64_t reading, int64_t writing) {
  const step_times_us& t = r.times;
  auto line = [](const char* what, int64_t us) {
    fprintf(stderr, "time %s: %lld us\n", what, static_cast<long long>(us));
  };
  // The level the run resolved, then the variant each of steps 3, 4 and 5 ran (workspace.h).
  const topogrid::workspace_state& st = r.ws.state();
  fprintf(stderr, "simd: %s (step 3 %s, step 4 %s, step 5 %s)\n", topogrid::simd_level_name(st.simd),
          topogrid::simd_level_name(st.ran[0]), topogrid::simd_level_name(st.ran[1]),
          topogrid::simd_level_name(st.ran[2]));
  line("reading", reading);
  // On the second thread, at the same time as reading and origin: not part of the wall time
  // unless the main thread waited for it before step 3 (the next line).
  line("workspace first touch (second thread)", t.ahead_touch);
  line("waiting for it", t.ahead_wait);
  line("origin", t.origin);
  line("step 1 (filters)", t.filter);
  line("step 3 (wavefront)", t.wavefront);
  line("step 4 (vEDM)", t.vedm);
  line("step 5 (edge test)", t.edges);
  line("steps 6-10 (graph)", t.graph);
  line("writing", writing);
}

uint64_t mib(uint64_t bytes) {
  return (bytes + (uint64_t(1) << 20) - 1) >> 20;
}

// A file name as JSON text can carry it: valid UTF-8 is kept, every other byte is written as
// the four characters \xNN (Python's "backslashreplace"), so no name is refused.
std::string utf8_or_escaped(const std::string& name) {
  std::string out;
  const auto* s = reinterpret_cast<const unsigned char*>(name.data());
  const size_t n = name.size();
  for (size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    bool valid = len > 0 && i + len <= n;
    for (size_t k = 1; valid && k < len; ++k) valid = (s[i + k] & 0xC0) == 0x80;
    if (valid && len > 1) {
      // Overlong forms, surrogates and code points past U+10FFFF are not UTF-8 either.
      uint32_t cp = c & (0x7F >> len);
      for (size_t k = 1; k < len; ++k) cp = (cp << 6) | (s[i + k] & 0x3F);
      const uint32_t least[5] = {0, 0, 0x80, 0x800, 0x10000};
      valid = cp >= least[len] && cp <= 0x10FFFF && !(cp >= 0xD800 && cp <= 0xDFFF);
    }
    if (valid) {
      out.append(name, i, len);
      i += len;
    } else {
      char esc[5];
      snprintf(esc, sizeof esc, "\\x%02X", c);
      out += esc;
      ++i;
    }
  }
  return out;
}

struct planned_output {
  planned_output(const char* opt, const std::string& p, std::function<std::string()> make)
      : option(opt), path(p), bytes(std::move(make)) {}
  const char* option;
  const std::string& path;
  std::function<std::string()> bytes;  // made after the run
  output_file file;
};

int run(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  const result<cli_options> parsed = parse_cli(args);
  if (!parsed.ok()) return fail(parsed.error + " (see topogrid --help)", exit_usage);
  const cli_options& o = parsed.value;
  if (o.help) {
    fputs(cli_usage().c_str(), stdout);
    return 0;
  }
  if (o.version) {
    printf("%s\n", cli_version());
    return 0;
  }
  current_file = o.map_path;
  if (!o.environment_note.empty()) fprintf(stderr, "topogrid: warning: %s\n", o.environment_note.c_str());
  install_output_cleanup();

  occupancy_map map;
  pipeline_output r;
  std::optional<route_graph> route;  // the Nav2 route, made once for --geojson and the pictures
  const auto route_of_run = [&]() -> const route_graph* {
    if (o.geojson_path.empty()) return nullptr;
    if (!route) route = run_route(r);
    return &*route;
  };
  std::list<planned_output> outputs;
  const auto add = [&](const char* option, const std::string& path, std::function<std::string()> bytes) {
    if (!path.empty()) outputs.emplace_back(option, path, std::move(bytes));
  };
  add("--dump-vedm", o.vedm_path, [&] { return vedm_dump(r); });
  add("--svg", o.svg_path, [&] { return svg_picture(map, r, route_of_run()); });
  add("--png", o.png_path, [&]() -> std::string {
    const picture pic = render_png_picture(map, r, route_of_run());
    result<std::string> png = encode_png_rgb(pic.width, pic.height, pic.rgb);
    if (!png.ok()) throw std::runtime_error(png.error);
    return std::move(png.value);
  });
  add("--nodelink", o.nodelink_path, [&] { return graph_node_link_json(map, r); });
  add("--graphml", o.graphml_path, [&] { return graph_graphml(map, r); });
  add("--geojson", o.geojson_path, [&]() -> std::string {
    const route_graph& g = *route_of_run();
    const std::string problem = geojson_route_problem(g);
    if (!problem.empty()) throw std::runtime_error(problem);
    return run_route_geojson(map, g, o.geojson_cost);
  });
  add("--json", o.json_path, [&] {
    cli_options shown = o;  // the file name as JSON can hold it
    shown.map_path = utf8_or_escaped(o.map_path);
    return graph_json(map, shown, r);
  });

  // Before any work: every output can be written, and no two are one file.
  for (auto i = outputs.begin(); i != outputs.end(); ++i) {
    const std::string err = i->file.prepare(i->path);
    if (!err.empty()) return fail(err, exit_failure);
    for (auto k = outputs.begin(); k != i; ++k)
      if (i->file.same_as(k->file))
        return fail(
            i->path + ": " + i->option + " and " + k->option + " name the same file (" + k->path + ")",
            exit_failure);
  }

  // The budget is checked on the image's header, before its raster is read; then the
  // workspace is made ahead, on the second core, while the raster is read (pipeline.h).
  const uint64_t budget = max_memory_bytes(o);
  workspace_ahead ahead;
  const auto check_memory = [&](const image_header& h) -> std::string {
    const uint64_t need = h.decode_bytes + run_memory_bytes(h.width, h.height, o);
    if (need <= budget) {
      ahead.start(h.width, h.height);
      return "";
    }
    return "a " + std::to_string(h.width) + "x" + std::to_string(h.height) + " map needs about " +
           std::to_string(mib(need)) + " MiB, more than --max-memory (" + std::to_string(mib(budget)) +
           " MiB" + (o.max_memory_bytes ? "" : ", half the RAM") + ")";
  };
  const auto t_read = clock_type::now();
  result<occupancy_map> read = read_map(o.map_path, check_memory);
  const int64_t reading_us = micros_since(t_read);
  if (!read.ok()) return fail(read.error, exit_failure);
  map = std::move(read.value);
  if (!o.geojson_path.empty() && !geojson_map_problem(map).empty())
    return fail(o.map_path + ": " + geojson_map_problem(map), exit_failure);
  for (planned_output& out : outputs)
    for (const source_file& in : map.sources)
      if (out.file.same_as(in))
        return fail(out.path + ": is the input file " + in.path + " (" + out.option + " would overwrite it)",
                    exit_failure);

  pipeline_input in;
  in.name = o.map_path;
  in.ahead = &ahead;
  in.output_bytes = output_memory_bytes(map.width, map.height, o);
  result<pipeline_output> ran = run_pipeline(map, o, in);
  if (!ran.ok()) return fail(ran.error, exit_failure);
  r = std::move(ran.value);
  for (const std::string& note : run_notes(map, o, r)) fprintf(stderr, "topogrid: %s\n", note.c_str());

  // Every output is written whole first, then all are renamed into place: a failure leaves
  // none of them half done (a device or stdout, written straight into, excepted).
  const auto t_write = clock_type::now();
  for (planned_output& out : outputs) {
    const std::string err = out.file.write(out.bytes());
    if (!err.empty()) return fail(err, exit_failure);
  }
  for (planned_output& out : outputs) {
    const std::string err = out.file.commit();
    if (!err.empty()) return fail(err, exit_failure);
  }
  if (o.time) print_times(r, reading_us, micros_since(t_write));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::bad_alloc&) {
    return fail(current_file + ": out of memory (see --max-memory)", exit_failure);
  } catch (const std::exception& e) {
    return fail(current_file + ": " + e.what(), exit_failure);
  } catch (...) {
    return fail(current_file + ": unexpected error", exit_failure);
  }
}
