// topogrid._core: the host port's map readers, pipeline and JSON writer (port/host) for the
// Python package. The package's Python layer (python/topogrid/__init__.py) checks the types of
// its arguments and turns the results into numpy arrays; this file fills the host's run
// settings (settings.h) from the arguments, as the command line's parser fills them from argv,
// and runs the same pipeline, so that a run from Python is the command line's run
// (docs/python.md).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <math.h>
#include <stdint.h>
#include <time.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "topogrid/status.h"
#include "topogrid_host/cli_options.h"
#include "topogrid_host/map.h"
#include "topogrid_host/outputs.h"
#include "topogrid_host/pipeline.h"
#include "topogrid_host/units.h"

namespace py = pybind11;
using namespace topogrid_host;

namespace {

using map_ptr = std::shared_ptr<const occupancy_map>;

// One finished run: what graph_json needs (the map's metadata, the options, the output) kept
// together, so Graph.to_json() is the command line's writer on the very same run.
struct run_state {
  map_ptr map;
  cli_options options;
  pipeline_output out;
  uintptr_t grid_address = 0;  // the first cell the pipeline read (zero-copy check)
  // When the pipeline started and ended (steady clock, ns): two threads' runs overlap in time
  // only if the GIL was released meanwhile (python/tests/test_gil.py).
  int64_t started_ns = 0, finished_ns = 0;
  int64_t cpu_ns = 0;  // the calling thread's CPU time in the pipeline (bench/python)
};

int64_t thread_cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return int64_t(t.tv_sec) * 1000000000 + t.tv_nsec;
}

int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

py::tuple load(const std::string& path) {
  result<occupancy_map> r;
  {
    py::gil_scoped_release unlocked;
    r = read_map(path);
  }
  if (!r.ok()) return py::make_tuple(py::none(), r.error);
  return py::make_tuple(std::make_shared<const occupancy_map>(std::move(r.value)), "");
}

// Map metadata for a numpy grid: no cells (the pipeline reads the array), a world frame only
// with a resolution.
map_ptr array_map(int32_t width, int32_t height, std::optional<double> resolution, double ox, double oy,
                  double yaw) {
  auto m = std::make_shared<occupancy_map>();
  m->width = width;
  m->height = height;
  m->resolution = resolution;
  m->origin_x = ox;
  m->origin_y = oy;
  m->origin_yaw = yaw;
  return m;
}

// A grey (uint8) image -> OccupancyGrid values, as the command line reads a plain PGM.
py::array_t<int8_t> grey_to_occupancy(py::array_t<uint8_t, py::array::c_style> grey) {
  if (grey.ndim() != 2) throw py::value_error("bad_size: a grey image is a 2-D array");
  image img;
  img.height = static_cast<int32_t>(grey.shape(0));
  img.width = static_cast<int32_t>(grey.shape(1));
  img.channels = 1;
  img.maxval = 255;
  img.samples.assign(grey.data(), grey.data() + grey.size());
  const std::vector<int8_t> cells = image_to_occupancy(img, map_interpretation());
  py::array_t<int8_t> out({grey.shape(0), grey.shape(1)});
  std::copy(cells.begin(), cells.end(), out.mutable_data());
  return out;
}

// A refused argument: (None, status, field, message), the setting named by its keyword.
py::tuple refused(topogrid::status status, setting field, const std::string& message) {
  return py::make_tuple(py::none(), topogrid::status_name(status),
                        field == setting::none ? py::object(py::none()) : py::object(py::str(setting_name(field))),
                        message);
}

// The extract() arguments the binding receives, already of the right Python types.
struct run_arguments {
  double robot_radius = 0;
  bool px = false;
  std::optional<std::pair<double, double>> origin, origin_world;
  std::optional<double> range, egvg;
  bool all_occupied = false;
  std::optional<std::string> unknown, keep, leaves, simd;
  int median = 0, smooth = 0;
  std::optional<bool> merge;
  std::string workspace = "int16";
};

// Fills the settings; "" or the refusal's message (with the field in `field`).
std::string fill_settings(const run_arguments& a, run_settings& s, setting& field, std::string& note) {
  s.robot_radius = a.robot_radius;
  s.lengths_in_px = a.px;
  if (a.origin) s.origin_px = point2{a.origin->first, a.origin->second};
  if (a.origin_world) s.origin_world = point2{a.origin_world->first, a.origin_world->second};
  s.range = a.range;
  s.egvg = a.egvg;
  s.all_occupied = a.all_occupied;
  s.median = a.median;
  s.smooth = a.smooth;
  s.merge = a.merge;
  std::string expected;
  auto bad_choice = [&](setting f, const std::string& text) {
    field = f;
    return std::string(setting_name(f)) + "='" + text + "': expected " + expected;
  };
  if (a.unknown) {
    topogrid::unknown_policy u = topogrid::unknown_policy::free;
    if (!unknown_policy_from(*a.unknown, u, expected)) return bad_choice(setting::unknown, *a.unknown);
    s.unknown = u;
  }
  if (a.keep && !keep_mode_from(*a.keep, s.keep, expected)) return bad_choice(setting::keep, *a.keep);
  if (a.leaves && !leaf_rule_from(*a.leaves, s.leaves, expected)) return bad_choice(setting::leaves, *a.leaves);
  if (a.workspace == "int8") {
    s.workspace = workspace_mode::int8;
  } else if (a.workspace != "int16") {
    expected = "int16 or int8";
    return bad_choice(setting::workspace, a.workspace);
  }
  if (a.simd) {
    if (!simd_level_from(*a.simd, s.simd, expected)) return bad_choice(setting::simd, *a.simd);
  } else {
    // As the command line: without simd=, TOPOGRID_SIMD (or the deprecated variable) may ask.
    std::string error;
    s.simd = simd_from_environment(note, error);
    if (!error.empty()) {
      field = setting::simd;
      return error;
    }
  }
  return "";
}

// Runs the pipeline with the GIL released. Returns (run, "ok", None, note) or
// (None, status, field, message); field is the refused setting's keyword (None: the map or the run).
py::tuple run(map_ptr map, std::optional<py::array_t<int8_t, py::array::c_style>> grid, const std::string& name,
              const run_arguments& args) {
  auto state = std::make_unique<run_state>();
  setting field = setting::none;
  std::string note;
  const std::string problem = fill_settings(args, state->options, field, note);
  if (!problem.empty()) return refused(topogrid::status::bad_argument, field, problem);
  state->options.map_path = name;
  state->map = map;

  pipeline_input in;
  in.name = name;
  in.style = setting_style::keyword;
  if (grid) {
    if (grid->ndim() != 2 || grid->shape(0) != map->height || grid->shape(1) != map->width)
      throw py::value_error("bad_size: the grid is not the map's shape");
    in.cells = grid->data();
  } else {
    in.cells = map->cells.data();
  }
  state->grid_address = reinterpret_cast<uintptr_t>(in.cells);

  run_error why;
  result<pipeline_output> r;
  {
    py::gil_scoped_release unlocked;
    const int64_t cpu0 = thread_cpu_ns();
    state->started_ns = steady_ns();
    r = run_pipeline(*map, state->options, in, &why);
    state->finished_ns = steady_ns();
    state->cpu_ns = thread_cpu_ns() - cpu0;
  }
  if (!r.ok()) return refused(why.status, why.field, r.error);
  state->out = std::move(r.value);
  return py::make_tuple(py::cast(state.release(), py::return_value_policy::take_ownership), "ok", py::none(),
                        note);
}

template <typename T>
py::array_t<T> vector_array(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::dict vertices(const run_state& s) {
  const auto& vs = s.out.vertices;
  std::vector<double> x, y, wx, wy, clearance;
  std::vector<uint32_t> degree;
  for (const topogrid::graph_vertex& v : vs) {
    x.push_back(q4_to_px(v.x_q4));
    y.push_back(q4_to_px(v.y_q4));
    clearance.push_back(sqrt(static_cast<double>(v.clearance2)));
    degree.push_back(v.degree);
    if (s.map->has_world()) {
      const world_point w = s.map->pixel_to_world(x.back(), y.back());
      wx.push_back(w.x);
      wy.push_back(w.y);
    }
  }
  py::dict d;
  d["x"] = vector_array(x);
  d["y"] = vector_array(y);
  d["clearance_px"] = vector_array(clearance);
  d["degree"] = vector_array(degree);
  if (s.map->has_world()) {
    d["wx"] = vector_array(wx);
    d["wy"] = vector_array(wy);
  }
  return d;
}

py::dict edges(const run_state& s) {
  const auto& es = s.out.edges;
  std::vector<uint32_t> a, b;
  std::vector<double> length, clearance;
  std::vector<int64_t> start{0};
  std::vector<int32_t> pixels;
  std::vector<double> world;
  for (const topogrid::graph_edge& e : es) {
    a.push_back(e.a);
    b.push_back(e.b);
    length.push_back(q4_to_px(e.length_q4));
    clearance.push_back(sqrt(static_cast<double>(e.min_clearance2)));
    for (uint32_t k = 0; k < e.pixel_count; ++k) {
      const topogrid::graph_pixel& p = s.out.pixels[e.first_pixel + k];
      pixels.push_back(p.x);
      pixels.push_back(p.y);
      if (s.map->has_world()) {
        const world_point w = s.map->pixel_to_world(p.x, p.y);
        world.push_back(w.x);
        world.push_back(w.y);
      }
    }
    start.push_back(start.back() + e.pixel_count);
  }
  py::dict d;
  d["a"] = vector_array(a);
  d["b"] = vector_array(b);
  d["length_px"] = vector_array(length);
  d["min_clearance_px"] = vector_array(clearance);
  d["pixel_start"] = vector_array(start);
  d["pixels"] = vector_array(pixels).reshape({static_cast<py::ssize_t>(pixels.size() / 2), py::ssize_t(2)});
  if (s.map->has_world())
    d["world"] = vector_array(world).reshape({static_cast<py::ssize_t>(world.size() / 2), py::ssize_t(2)});
  return d;
}

// The vector field as vedm_dump writes it: (dx, dy) per pixel, "no vector" where none.
py::array_t<int16_t> vedm_field(const run_state& s) {
  const topogrid::workspace<int16_t>& ws = s.out.ws;
  py::array_t<int16_t> a(
      {static_cast<py::ssize_t>(ws.height()), static_cast<py::ssize_t>(ws.width()), py::ssize_t(2)});
  int16_t* p = a.mutable_data();
  const int16_t none = topogrid::coord_traits<int16_t>::none;
  for (int32_t y = 0; y < ws.height(); ++y) {
    for (int32_t x = 0; x < ws.width(); ++x) {
      const bool has = ws.has_vector(x, y);
      *p++ = has ? ws.at(x, y).dx : none;
      *p++ = has ? ws.at(x, y).dy : none;
    }
  }
  return a;
}

py::array_t<uint8_t> flags(const run_state& s) {
  const topogrid::workspace<int16_t>& ws = s.out.ws;
  py::array_t<uint8_t> a({static_cast<py::ssize_t>(ws.height()), static_cast<py::ssize_t>(ws.width())});
  uint8_t* p = a.mutable_data();
  for (int32_t y = 0; y < ws.height(); ++y)
    for (int32_t x = 0; x < ws.width(); ++x) *p++ = ws.flags_at(x, y);
  return a;
}

py::dict counts(const run_state& s) {
  const topogrid::graph_result& g = s.out.graph;
  py::dict d;
  d["reached"] = s.out.ws.reached();
  d["seeds"] = s.out.ws.seeds();
  d["edge_pixels"] = s.out.ws.edges();
  d["skeleton_components"] = g.skeleton_components;
  d["kept_pixels"] = g.kept_pixels;
  d["vertex_pixels"] = g.vertex_pixels;
  d["segments"] = g.segments;
  d["pruned_dangling"] = g.pruned_dangling;
  d["pruned_self_loops"] = g.pruned_self_loops;
  d["loops_kept"] = g.loops_kept;
  d["pruned_multi"] = g.pruned_multi;
  d["pruned_leaves"] = g.pruned_leaves;
  d["dropped_fragments"] = g.dropped_fragments;
  d["merged_vertices"] = g.merged_vertices;
  d["joined_passages"] = g.joined_passages;
  d["components"] = g.components;
  d["cycles"] = g.cycles;
  d["vertices"] = g.vertex_count;
  d["edges"] = g.edge_count;
  d["pixels"] = g.pixel_count;
  // Peak pool use (what a firmware's static pools must hold; docs/graph.md).
  d["vertices_used"] = g.vertices_used;
  d["edges_used"] = g.edges_used;
  d["pixels_used"] = g.pixels_used;
  d["vertex_pixels_used"] = g.vertex_pixels_used;
  d["queue_used"] = g.queue_used;
  return d;
}

py::dict params(const run_state& s) {
  const topogrid::skeleton_params& p = s.out.params;
  py::dict d;
  d["robot_radius_px"] = p.robot_radius_half_px / 2.0;
  d["range_px"] = p.range_px;
  d["egvg_px"] = p.egvg_distance_half_px ? py::cast(p.egvg_distance_half_px / 2.0) : py::none();
  d["wavefront"] = !p.all_occupied;
  d["unknown"] = unknown_policy_name(p.binarize.unknown);
  d["leaves"] = leaf_rule_name(s.out.graph_params.leaves);
  d["merge"] = s.out.graph_params.merge_degree2;
  d["workspace"] = s.options.workspace == workspace_mode::int8 ? "int8" : "int16";
  return d;
}

py::dict times(const run_state& s) {
  const step_times_us& t = s.out.times;
  py::dict d;
  d["origin_us"] = t.origin;
  d["filter_us"] = t.filter;
  d["wavefront_us"] = t.wavefront;
  d["vedm_us"] = t.vedm;
  d["edges_us"] = t.edges;
  d["graph_us"] = t.graph;
  return d;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "topogrid's host pipeline (port/host) for the topogrid package; use the package, not this module.";

  py::class_<occupancy_map, std::shared_ptr<occupancy_map>>(m, "CoreMap")
      .def_readonly("width", &occupancy_map::width)
      .def_readonly("height", &occupancy_map::height)
      .def_readonly("resolution", &occupancy_map::resolution)
      .def_readonly("origin_x", &occupancy_map::origin_x)
      .def_readonly("origin_y", &occupancy_map::origin_y)
      .def_readonly("origin_yaw", &occupancy_map::origin_yaw)
      .def_readonly("image_path", &occupancy_map::image_path)
      .def_property_readonly("mode",
                             [](const occupancy_map& mp) { return map_mode_name(mp.interpretation.mode); })
      .def_property_readonly("negate", [](const occupancy_map& mp) { return mp.interpretation.negate; })
      .def_property_readonly("occupied_thresh",
                             [](const occupancy_map& mp) { return mp.interpretation.occupied_thresh; })
      .def_property_readonly("free_thresh",
                             [](const occupancy_map& mp) { return mp.interpretation.free_thresh; })
      // The cells in place: a read-only view whose base keeps the map alive.
      .def_property_readonly("cells", [](py::object self) {
        const occupancy_map& mp = self.cast<const occupancy_map&>();
        py::array_t<int8_t> a({static_cast<py::ssize_t>(mp.height), static_cast<py::ssize_t>(mp.width)},
                              mp.cells.data(), self);
        py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
        return a;
      });

  py::class_<run_state>(m, "CoreRun")
      .def("vertices", &vertices)
      .def("edges", &edges)
      .def("vedm", &vedm_field)
      .def("flags", &flags)
      .def("counts", &counts)
      .def("params", &params)
      .def("times", &times)
      .def("json", [](const run_state& s) { return graph_json(*s.map, s.options, s.out); })
      // The command line's --geojson file: ("", text), or (message, "") when it cannot be written.
      .def(
          "geojson",
          [](const run_state& s, bool cost) {
            if (!s.map->has_world())
              return std::make_tuple(std::string("--geojson needs a resolution (a map_server YAML, or resolution=): "
                                                 "a grid without one has no metres"),
                                     std::string());
            const route_graph route = run_route(s.out);
            if (route.segments.empty())
              return std::make_tuple(std::string("the graph has no edges, and the Nav2 Route Server refuses a "
                                                 "route graph without edges"),
                                     std::string());
            return std::make_tuple(std::string(), run_route_geojson(*s.map, route, cost));
          },
          py::arg("cost"))
      .def_property_readonly(
          "origin_px",
          [](const run_state& s) { return std::make_tuple(s.out.params.origin_x, s.out.params.origin_y); })
      .def_property_readonly("map_origin",
                             [](const run_state& s) {
                               return std::make_tuple(s.map->origin_x, s.map->origin_y, s.map->origin_yaw);
                             })
      .def_property_readonly("origin_default", [](const run_state& s) { return s.out.origin_was_default; })
      .def_property_readonly("defaults", [](const run_state& s) { return defaulted_settings(s.out); })
      .def_property_readonly("truncated", [](const run_state& s) { return s.out.truncated; })
      .def_property_readonly("simd",
                             [](const run_state& s) { return topogrid::simd_level_name(s.out.ws.state().simd); })
      .def_property_readonly("simd_ran",
                             [](const run_state& s) {
                               const topogrid::workspace_state& st = s.out.ws.state();
                               return std::make_tuple(topogrid::simd_level_name(st.ran[0]),
                                                      topogrid::simd_level_name(st.ran[1]),
                                                      topogrid::simd_level_name(st.ran[2]));
                             })
      .def_property_readonly("grid_address", [](const run_state& s) { return s.grid_address; })
      .def_property_readonly("cpu_ns", [](const run_state& s) { return s.cpu_ns; })
      .def_property_readonly("interval_ns",
                             [](const run_state& s) { return std::make_tuple(s.started_ns, s.finished_ns); });

  m.def("load_map", &load, py::arg("path"));
  m.def("array_map", &array_map);
  m.def("grey_to_occupancy", &grey_to_occupancy, py::arg("grey").noconvert());
  py::class_<run_arguments>(m, "RunArguments")
      .def(py::init<>())
      .def_readwrite("robot_radius", &run_arguments::robot_radius)
      .def_readwrite("px", &run_arguments::px)
      .def_readwrite("origin", &run_arguments::origin)
      .def_readwrite("origin_world", &run_arguments::origin_world)
      .def_readwrite("range", &run_arguments::range)
      .def_readwrite("egvg", &run_arguments::egvg)
      .def_readwrite("all_occupied", &run_arguments::all_occupied)
      .def_readwrite("unknown", &run_arguments::unknown)
      .def_readwrite("keep", &run_arguments::keep)
      .def_readwrite("leaves", &run_arguments::leaves)
      .def_readwrite("simd", &run_arguments::simd)
      .def_readwrite("median", &run_arguments::median)
      .def_readwrite("smooth", &run_arguments::smooth)
      .def_readwrite("merge", &run_arguments::merge)
      .def_readwrite("workspace", &run_arguments::workspace);
  m.def("run", &run, py::arg("map"), py::arg("grid").noconvert(), py::arg("name"), py::arg("args"));
  m.def("version", [] { return std::string(cli_version()).substr(sizeof "topogrid " - 1); });
  m.attr("NO_VECTOR") = topogrid::coord_traits<int16_t>::none;
  m.attr("FLAG_REACHED") = topogrid::flag::reached;
  m.attr("FLAG_SEED") = topogrid::flag::seed;
  m.attr("FLAG_EDGE") = topogrid::flag::edge;
}
