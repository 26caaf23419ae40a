// topogrid: occupancy map in, skeleton graph (JSON), vector field and pictures out.
// Every failure is one line on stderr naming the file and the problem, and a non-zero exit;
// output files are written under temporary names and renamed only when whole.
#include <stdio.h>

#include <string>
#include <vector>

#include "topogrid_host/atomic_file.h"
#include "topogrid_host/cli_options.h"
#include "topogrid_host/graph_formats.h"
#include "topogrid_host/map.h"
#include "topogrid_host/outputs.h"
#include "topogrid_host/pipeline.h"

namespace {

constexpr int exit_usage = 2;
constexpr int exit_failure = 1;

int fail(const std::string& line, int code) {
  fprintf(stderr, "topogrid: %s\n", line.c_str());
  return code;
}

void print_times(const topogrid_host::step_times_us& t) {
  fprintf(stderr, "time step 1 (filters): %lld us\n", static_cast<long long>(t.filter));
  fprintf(stderr, "time step 3 (wavefront): %lld us\n", static_cast<long long>(t.wavefront));
  fprintf(stderr, "time step 4 (vEDM): %lld us\n", static_cast<long long>(t.vedm));
  fprintf(stderr, "time step 5 (edge test): %lld us\n", static_cast<long long>(t.edges));
  fprintf(stderr, "time steps 6-10 (graph): %lld us\n", static_cast<long long>(t.graph));
}

}  // namespace

int main(int argc, char** argv) {
  using namespace topogrid_host;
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

  const result<occupancy_map> map = read_map(o.map_path);
  if (!map.ok()) return fail(map.error, exit_failure);
  const result<pipeline_output> run = run_pipeline(map.value, o);
  if (!run.ok()) return fail(run.error, exit_failure);
  const pipeline_output& r = run.value;
  if (o.time) print_times(r.times);
  for (const std::string& note : run_notes(map.value, o, r)) fprintf(stderr, "topogrid: %s\n", note.c_str());

  // Every file is written whole or not at all; a failing one does not undo those before it.
  if (!o.vedm_path.empty()) {
    const std::string err = write_file_atomically(o.vedm_path, vedm_dump(r));
    if (!err.empty()) return fail(err, exit_failure);
  }
  if (!o.svg_path.empty()) {
    const std::string err = write_file_atomically(o.svg_path, svg_picture(map.value, r));
    if (!err.empty()) return fail(err, exit_failure);
  }
  if (!o.png_path.empty()) {
    const picture pic = render_png_picture(map.value, r);
    const std::string err = write_png_rgb(o.png_path, pic.width, pic.height, pic.rgb);
    if (!err.empty()) return fail(err, exit_failure);
  }
  if (!o.nodelink_path.empty()) {
    const std::string err = write_file_atomically(o.nodelink_path, graph_node_link_json(map.value, r));
    if (!err.empty()) return fail(err, exit_failure);
  }
  if (!o.graphml_path.empty()) {
    const std::string err = write_file_atomically(o.graphml_path, graph_graphml(map.value, r));
    if (!err.empty()) return fail(err, exit_failure);
  }
  if (!o.json_path.empty()) {
    const std::string text = graph_json(map.value, o, r);
    if (o.json_path == "-") {
      if (fwrite(text.data(), 1, text.size(), stdout) != text.size() || fflush(stdout) != 0)
        return fail("stdout: write failed", exit_failure);
    } else {
      const std::string err = write_file_atomically(o.json_path, text);
      if (!err.empty()) return fail(err, exit_failure);
    }
  }
  return 0;
}
