// The web page's binding (docs/web.md): the command line's run, by value, for the page's Web
// Worker (web/site/worker.js). The map's image arrives as bytes in the module's memory (a PGM,
// decoded by the host's own decoder through page_file.h) or as samples the page decoded (a PNG,
// web/site/png.js); the options arrive as the command line's (cli_options, by value); the run
// is the host's run_pipeline; the outputs are the host's writers, the Nav2 route's GeoJSON
// among them. What the binding adds is the YAML's fields, checked by the worker (js-yaml), and
// the picture's pixels for drawing.
#include <emscripten/emscripten.h>
#include <emscripten/heap.h>
#include <stdint.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../../port/host/src/image_decode.h"
#include "../../port/host/src/occupancy_sink.h"
#include "page_file.h"
#include "topogrid_host/graph_formats.h"
#include "topogrid_host/map.h"
#include "topogrid_host/outputs.h"
#include "topogrid_host/pipeline.h"

namespace topogrid_host {

// The version as port/host/src/cli_options.cpp has it, whose option parser (CLI11) would
// double the module's size and is not needed here: the page passes the options by value (the
// choices' names come from port/host/src/settings.cpp, as the command line's).
const char* cli_version() {
  return "topogrid " TOPOGRID_VERSION;
}

// The host's decode_image picks PNG or PGM; in the page a PNG never reaches C++ (the worker
// decodes it), so only the PGM decoder is linked.
std::string decode_png(input_file& file, image_sink&) {
  return file_error(file.path(), "PNG files are decoded by the page, not here");
}
std::string decode_image(input_file& file, image_sink& sink) {
  return decode_pgm(file, sink);
}

// --max-memory's default as port/host/src/machine_memory.cpp takes it where emscripten's sysconf
// answers (the RAM is the heap's maximum; there is no cgroup file), without reading the system.
uint64_t default_max_memory_bytes() {
  return uint64_t(emscripten_get_heap_max()) / 2;
}

}  // namespace topogrid_host

namespace {

using namespace topogrid_host;

enum text_kind {
  text_error,
  text_json,
  text_nodelink,
  text_graphml,
  text_notes,
  text_times,
  text_geojson,
  text_count
};

struct web_state {
  occupancy_map map;
  pipeline_output run;
  bool have_run = false;
  std::string texts[text_count];
};
web_state g;
// image_sink keeps a reference to its header check: one that outlives every sink.
const header_check no_check;

int fail(std::string message) {
  g.texts[text_error] = std::move(message);
  return 1;
}

void reset_map(const char* image_path, int mode, int negate, double occupied, double free_thresh) {
  g.map = occupancy_map();
  g.have_run = false;
  g.map.image_path = image_path;
  g.map.interpretation.mode = static_cast<map_mode>(mode);
  g.map.interpretation.negate = negate != 0;
  g.map.interpretation.occupied_thresh = occupied;
  g.map.interpretation.free_thresh = free_thresh;
}

std::string times_json(const step_times_us& t, int64_t writing_us) {
  auto item = [](const char* name, int64_t us) {
    return std::string("\"") + name + "\":" + std::to_string(us);
  };
  return "{" + item("origin", t.origin) + "," + item("filter", t.filter) + "," +
         item("wavefront", t.wavefront) + "," + item("vedm", t.vedm) + "," + item("edges", t.edges) + "," +
         item("graph", t.graph) + "," + item("writing", writing_us) + "}";
}

}  // namespace

extern "C" {

// The map's image as the bytes of a PGM file named `path` (the host's decoder and messages).
EMSCRIPTEN_KEEPALIVE int tgw_load_pgm(const char* path, const uint8_t* bytes, int size, int mode, int negate,
                                      double occupied, double free_thresh) {
  reset_map(path, mode, negate, occupied, free_thresh);
  const topogrid_web::page_file_scope page_file(path, bytes, static_cast<size_t>(size));
  input_file file;
  std::string err = file.open(path);
  if (!err.empty()) return fail(err);
  occupancy_sink sink(g.map, no_check);
  err = decode_pgm(file, sink);
  return err.empty() ? 0 : fail(err);
}

// The map's image as decoded samples (a PNG the page decoded): width * height * channels
// values, row 0 on top, each at most maxval.
EMSCRIPTEN_KEEPALIVE int tgw_load_samples(const char* path, int width, int height, int channels, int maxval,
                                          const uint16_t* samples, int mode, int negate, double occupied,
                                          double free_thresh) {
  reset_map(path, mode, negate, occupied, free_thresh);
  const std::string size_problem = check_image_size(width, height);
  if (!size_problem.empty()) return fail(file_error(path, size_problem));
  occupancy_sink sink(g.map, no_check);
  image_header h;
  h.width = width;
  h.height = height;
  h.channels = channels;
  h.maxval = static_cast<uint32_t>(maxval);
  sink.header(h);
  const size_t row = static_cast<size_t>(width) * static_cast<size_t>(channels);
  for (int32_t y = 0; y < height; ++y) sink.row(y, samples + row * static_cast<size_t>(y));
  return 0;
}

// check_image_size's answer for a PNG header the page reads ("" when the size is fine).
EMSCRIPTEN_KEEPALIVE const char* tgw_check_image_size(int width, int height) {
  g.texts[text_error] = check_image_size(width, height);
  return g.texts[text_error].c_str();
}

// A YAML map's world frame (after a load).
EMSCRIPTEN_KEEPALIVE void tgw_set_world(double resolution, double origin_x, double origin_y,
                                        double origin_yaw) {
  g.map.resolution = resolution;
  g.map.origin_x = origin_x;
  g.map.origin_y = origin_y;
  g.map.origin_yaw = origin_yaw;
}

// One run on the loaded map, with the command line's options by value: `map_name` as the
// command line is given the map (messages and the JSON's "map" name it); lengths in the map's
// unit (metres with a resolution, unless px) and NaN where the option is not given; origin_x
// < 0 for the default origin; merge and unknown -1 for their defaults by input kind. 0, or 1
// with the error in tgw_text(0), in the command line's words.
EMSCRIPTEN_KEEPALIVE int tgw_run(const char* map_name, double robot_radius, double range, double egvg, int px,
                                 int origin_x, int origin_y, int leaves, int merge, int unknown,
                                 int all_occupied) {
  using clock_type = std::chrono::steady_clock;
  // The last run's workspace, graph and texts go before the new run's come, so that a run holds
  // one of each at a time (the heap only grows for the largest run).
  g.have_run = false;
  g.run = pipeline_output();
  for (std::string& t : g.texts) std::string().swap(t);
  cli_options o;
  o.map_path = map_name;
  o.json_path = "-";  // the page shows and offers every output: no "nothing written" note
  o.lengths_in_px = px != 0;
  const struct {
    const char* option;
    double value;
    std::optional<double>& into;
  } lengths[] = {{"--robot-radius", robot_radius, o.robot_radius},
                 {"--range", range, o.range},
                 {"--egvg", egvg, o.egvg}};
  for (const auto& l : lengths) {
    if (std::isnan(l.value)) continue;
    if (l.value < 0) return fail(std::string(l.option) + ": negative length " + std::to_string(l.value));
    l.into = l.value;
  }
  if (!o.robot_radius) return fail("--robot-radius is required (see topogrid --help)");
  if (origin_x >= 0 && origin_y >= 0) o.origin_px = point2{double(origin_x), double(origin_y)};
  o.leaves = leaves ? topogrid::leaf_rule::paper : topogrid::leaf_rule::robot;
  if (merge >= 0) o.merge = merge != 0;
  if (unknown >= 0) o.unknown = unknown ? topogrid::unknown_policy::occupied : topogrid::unknown_policy::free;
  o.all_occupied = all_occupied != 0;
  if (g.map.width <= 0) return fail(o.map_path + ": no map loaded");
  result<pipeline_output> ran = run_pipeline(g.map, o);
  if (!ran.ok()) return fail(ran.error);
  g.run = std::move(ran.value);
  g.have_run = true;
  const auto t = clock_type::now();
  g.texts[text_json] = graph_json(g.map, o, g.run);
  g.texts[text_nodelink] = graph_node_link_json(g.map, g.run);
  g.texts[text_graphml] = graph_graphml(g.map, g.run);
  const int64_t writing =
      std::chrono::duration_cast<std::chrono::microseconds>(clock_type::now() - t).count();
  for (const std::string& note : run_notes(g.map, o, g.run))
    g.texts[text_notes] += "topogrid: " + note + "\n";
  g.texts[text_times] = times_json(g.run.times, writing);
  return 0;
}

// The last run's Nav2 route graph as `--geojson` writes it (`--geojson-cost` when cost is not
// 0), into tgw_text(6): made on demand, since the route costs about as much as the graph. 0, or
// 1 with the command line's error in tgw_text(0) (`map_name` as tgw_run's).
EMSCRIPTEN_KEEPALIVE int tgw_geojson(const char* map_name, int cost) {
  g.texts[text_geojson].clear();
  if (!g.have_run) return fail(std::string(map_name) + ": no run to make a route of");
  std::string problem = geojson_map_problem(g.map);
  route_graph route;
  if (problem.empty()) {
    route = run_route(g.run);
    problem = geojson_route_problem(route);
  }
  if (!problem.empty()) return fail(std::string(map_name) + ": " + problem);
  g.texts[text_geojson] = run_route_geojson(g.map, route, cost != 0);
  return 0;
}

// 0 the error line, 1 the graph JSON, 2 node-link JSON, 3 GraphML, 4 the notes (stderr lines),
// 5 the per-step times (JSON, microseconds), 6 the route GeoJSON (tgw_geojson).
EMSCRIPTEN_KEEPALIVE const char* tgw_text(int which) {
  return which >= 0 && which < text_count ? g.texts[which].c_str() : "";
}
EMSCRIPTEN_KEEPALIVE int tgw_text_length(int which) {
  return which >= 0 && which < text_count ? static_cast<int>(g.texts[which].size()) : 0;
}

// The loaded map: its size and cells (-1, 0..100), for drawing.
EMSCRIPTEN_KEEPALIVE int tgw_width() {
  return g.map.width;
}
EMSCRIPTEN_KEEPALIVE int tgw_height() {
  return g.map.height;
}
EMSCRIPTEN_KEEPALIVE const int8_t* tgw_cells() {
  return g.map.cells.data();
}
// The last run's picture, for the page to draw: rows [y0, y1) as RGBA words into `rgba`
// (width words a row), a few rows at a time into a buffer the page reuses, so that no
// map-sized buffer is added to the module's memory. 1 before a run. Each pixel takes its word
// from `palette`, with the precedence of the command line's pictures (pictures.cpp): the kept
// skeleton (palette[514]) over the skeleton (513) over seeds (512) over the reached zone (the
// cell's tinted grey, 256 + cell value as a byte) over the map (its grey, the cell value as a
// byte). The colours are the page's (web/site/worker.js); this loop, over 16 M pixels on a
// 4000 x 4000 map, is the binding's.
EMSCRIPTEN_KEEPALIVE int tgw_picture_rows(const uint32_t* palette, int y0, int y1, uint32_t* rgba) {
  if (!g.have_run || y0 < 0 || y1 > g.map.height) return 1;
  const size_t width = static_cast<size_t>(g.map.width);
  // The word of each flag byte inside the zone box: 0 the map's grey, 1 tinted, 2.. the others.
  uint8_t kind_of[256];
  for (int f = 0; f < 256; ++f) {
    uint8_t kind = 0;
    if (f & topogrid::flag::reached) kind = 1;
    if (f & topogrid::flag::seed) kind = 2;
    if (f & topogrid::flag::edge) kind = (f & topogrid::flag::graph_keep) ? 4 : 3;
    kind_of[f] = kind;
  }
  const uint32_t* grey = palette;
  const uint32_t* tinted = palette + 256;
  const uint32_t* special = palette + 512 - 2;
  const topogrid::workspace<int16_t>& ws = g.run.ws;
  const topogrid::zone_box& box = ws.box();
  for (int32_t yy = y0; yy < y1; ++yy) {
    const size_t y = static_cast<size_t>(yy);
    const uint8_t* cells = reinterpret_cast<const uint8_t*>(g.map.cells.data()) + y * width;
    uint32_t* out = rgba + static_cast<size_t>(yy - y0) * width;
    const bool in_rows = yy >= box.y0 && yy <= box.y1 && box.x0 <= box.x1;
    const size_t x0 = in_rows ? static_cast<size_t>(box.x0) : width;
    const size_t x1 = in_rows ? static_cast<size_t>(box.x1) + 1 : width;
    for (size_t x = 0; x < x0; ++x) out[x] = grey[cells[x]];
    if (in_rows) {
      const topogrid::cell<int16_t>* c = &ws.at(0, yy);
      for (size_t x = x0; x < x1; ++x) {
        const uint8_t kind = kind_of[static_cast<uint8_t>(c[x].flags)];
        out[x] = kind == 0 ? grey[cells[x]] : kind == 1 ? tinted[cells[x]] : special[kind];
      }
    }
    for (size_t x = x1; x < width; ++x) out[x] = grey[cells[x]];
  }
  return 0;
}

}  // extern "C"
