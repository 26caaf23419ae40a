// The built `topogrid` and the files around it (issue: nothing overwritten that should not be,
// no abort, no unbounded read): an output that is an input, a symlink, a device node, a FIFO,
// two outputs on one file, names that are not UTF-8, inputs that never end, the memory budget,
// absurd numbers, and a run ended by a signal.
#include <dirent.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <nlohmann/json.hpp>
#include <thread>

#include "cli_run.h"
#include "host_fixture.h"
#include "topogrid_host/map.h"
#include "topogrid_host/pipeline.h"

// CppUTest last: its leak-checking macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using host_test::cli_result;
using host_test::run_cli;
using host_test::scratch_dir;

namespace {

std::string bundled(const std::string& name) {
  return std::string(TOPOGRID_TEST_DATA_DIR) + "/maps/" + name;
}

// Refused: exit 1 (2 for a bad command line), one line on stderr that mentions `problem`.
void check_refused(const cli_result& r, const std::string& problem, int code = 1) {
  LONGS_EQUAL_TEXT(code, r.exit_code, r.err.c_str());
  CHECK_TRUE_TEXT(r.err.find(problem) != std::string::npos, r.err.c_str());
  LONGS_EQUAL_TEXT(1, r.err_lines(), r.err.c_str());
}

bool is_json_graph(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  return !j.is_discarded() && j.value("format", "") == "topogrid-graph";
}

// A 300 x 300 room full of 2 x 2 pillars 6 px apart: a dense skeleton, a graph of thousands of
// vertices, so that small graph pools are not enough.
std::string pillar_room_pgm(int pitch = 6) {
  const int side = 300;
  std::vector<unsigned char> px(side * side, 254);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x)
      if (x == 0 || y == 0 || x == side - 1 || y == side - 1 || (x % pitch < 2 && y % pitch < 2))
        px[static_cast<size_t>(y * side + x)] = 0;
  return host_test::pgm_bytes(side, side, px);
}

// A 3000 x 3000 free square with one diagonal wall: 63 MB of grid and workspace.
std::string big_map_pgm() {
  const int side = 3000;
  std::vector<unsigned char> px(static_cast<size_t>(side) * side, 254);
  for (int i = 0; i < side; ++i) px[static_cast<size_t>(i) * side + static_cast<size_t>(i)] = 0;
  return host_test::pgm_bytes(side, side, px);
}

mode_t mode_of(const std::string& path) {
  struct stat st;
  return lstat(path.c_str(), &st) == 0 ? st.st_mode : 0;
}

}  // namespace

TEST_GROUP(Outputs) {
  scratch_dir dir;
  std::string map_bytes;
  std::string map;  // a plain copy of tb3_world.pgm in the scratch folder
  void setup() override {
    map_bytes = host_test::read_all(bundled("tb3_world.pgm"));
    map = dir.write("map.pgm", map_bytes);
  }
  std::vector<std::string> args(std::vector<std::string> extra) {
    std::vector<std::string> a = {map, "--robot-radius", "3"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
};

TEST(Outputs, OutputThatIsTheMapIsRefusedAndTheMapKept) {
  check_refused(run_cli(args({"--json", map})), "is the input file");
  CHECK(host_test::read_all(map) == map_bytes);
  CHECK((dir.files() == std::vector<std::string>{"map.pgm"}));
}

TEST(Outputs, OutputThatIsTheImageOfAYamlIsRefused) {
  dir.write("m.yaml", host_test::yaml_text("map.pgm"));
  for (const char* option : {"--json", "--svg", "--png", "--dump-vedm", "--nodelink", "--graphml"}) {
    check_refused(run_cli({dir.file("m.yaml"), "--robot-radius", "0.15", option, map}), "is the input file");
    check_refused(run_cli({dir.file("m.yaml"), "--robot-radius", "0.15", option, dir.file("m.yaml")}),
                  "is the input file");
  }
  CHECK(host_test::read_all(map) == map_bytes);
}

// By device and inode, not by name: another name of the map is still the map.
TEST(Outputs, HardLinkAndSymlinkToTheMapAreRefused) {
  CHECK(link(map.c_str(), dir.file("hard.pgm").c_str()) == 0);
  CHECK(symlink(map.c_str(), dir.file("soft.json").c_str()) == 0);
  check_refused(run_cli(args({"--json", dir.file("hard.pgm")})), "is the input file");
  check_refused(run_cli(args({"--json", dir.file("soft.json")})), "is the input file");
  check_refused(run_cli(args({"--json", dir.path() + "/./map.pgm"})), "is the input file");
  CHECK(host_test::read_all(map) == map_bytes);
}

// "--json -" with standard output appended to the map (the shell opened it, nothing lost yet).
TEST(Outputs, StandardOutputThatIsTheMapIsRefused) {
  const cli_result r = run_cli({map, "--robot-radius", "3", "--json", "-"}, 60, "exec >>'" + map + "'");
  check_refused(r, "is the input file");
  CHECK(host_test::read_all(map) == map_bytes);
}

TEST(Outputs, TwoOutputsOnOneFileAreRefused) {
  check_refused(run_cli(args({"--json", dir.file("g.json"), "--nodelink", dir.file("g.json")})),
                "name the same file");
  CHECK(symlink(dir.file("g.json").c_str(), dir.file("alias.json").c_str()) == 0);
  dir.write("g.json", "old");
  check_refused(run_cli(args({"--json", dir.file("g.json"), "--graphml", dir.file("alias.json")})),
                "name the same file");
  STRCMP_EQUAL("old", host_test::read_all(dir.file("g.json")).c_str());
  check_refused(run_cli(args({"--json", "-", "--nodelink", "-"})), "name the same file");
}

TEST(Outputs, SymlinkedOutputReplacesItsTargetAndKeepsLinkAndMode) {
  const std::string target = dir.write("target.json", "old");
  CHECK(chmod(target.c_str(), 0640) == 0);
  CHECK(symlink("target.json", dir.file("link.json").c_str()) == 0);
  const cli_result r = run_cli(args({"--json", dir.file("link.json")}));
  LONGS_EQUAL_TEXT(0, r.exit_code, r.err.c_str());
  CHECK(S_ISLNK(mode_of(dir.file("link.json"))));
  CHECK(is_json_graph(host_test::read_all(target)));
  LONGS_EQUAL(0640, mode_of(target) & 07777);
  CHECK((dir.files() == std::vector<std::string>{"link.json", "map.pgm", "target.json"}));
}

TEST(Outputs, HardLinkedOutputIsRewrittenForEveryName) {
  const std::string a = dir.write("a.json", "old");
  CHECK(link(a.c_str(), dir.file("b.json").c_str()) == 0);
  LONGS_EQUAL_TEXT(0, run_cli(args({"--json", a})).exit_code, "run");
  CHECK(is_json_graph(host_test::read_all(dir.file("b.json"))));
}

TEST(Outputs, DanglingSymlinkIsNotWrittenThrough) {
  CHECK(symlink(dir.file("missing.json").c_str(), dir.file("dangling.json").c_str()) == 0);
  check_refused(run_cli(args({"--json", dir.file("dangling.json")})), "symlink to a missing file");
}

// A device node is written into, never replaced: the node stays a device (made here, not
// /dev/null itself; mknod needs root, so the test is skipped otherwise).
TEST(Outputs, DeviceNodeStaysADevice) {
  if (geteuid() != 0) TEST_EXIT;
  const std::string node = dir.file("null");
  if (mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) TEST_EXIT;  // no mknod here (a container)
  const cli_result r = run_cli(args({"--json", node, "--png", node + "2", "--svg", dir.file("g.svg")}));
  LONGS_EQUAL_TEXT(0, r.exit_code, r.err.c_str());
  CHECK(S_ISCHR(mode_of(node)));
  struct stat st;
  CHECK(stat(node.c_str(), &st) == 0 && st.st_rdev == makedev(1, 3));
}

TEST(Outputs, FifoIsWrittenIntoAndStaysAFifo) {
  const std::string fifo = dir.file("pipe");
  CHECK(mkfifo(fifo.c_str(), 0600) == 0);
  std::string received;
  std::thread reader([&] { received = host_test::read_all(fifo); });
  const cli_result r = run_cli(args({"--json", fifo}));
  reader.join();
  LONGS_EQUAL_TEXT(0, r.exit_code, r.err.c_str());
  CHECK(S_ISFIFO(mode_of(fifo)));
  CHECK(is_json_graph(received));
}

TEST(Outputs, MissingOrReadOnlyFolderIsReportedBeforeTheRun) {
  check_refused(run_cli(args({"--json", dir.file("none/g.json"), "--time"})), "no such folder");
  const std::string ro = dir.file("ro");
  CHECK(mkdir(ro.c_str(), 0500) == 0);
  if (geteuid() != 0) {  // root writes into a 0500 folder anyway
    const cli_result r = run_cli(args({"--json", ro + "/g.json", "--time"}));
    check_refused(r, "cannot create a file in");
    CHECK(r.err.find("time ") == std::string::npos);  // refused before any step ran
  }
  rmdir(ro.c_str());
}

TEST(Outputs, EmptyOutputNameIsRefused) {
  check_refused(run_cli(args({"--json", ""})), "--json: empty file name", 2);
}

TEST(Outputs, RepeatedOptionIsRefused) {
  check_refused(run_cli(args({"--robot-radius", "4"})), "--robot-radius given more than once", 2);
}

// The JSON library refuses strings that are not UTF-8; the name is escaped instead (\xNN).
TEST(Outputs, MapNameThatIsNotUtf8) {
  const std::string odd = dir.write("m\xff\xfe.pgm", map_bytes);
  const cli_result r = run_cli({odd, "--robot-radius", "3", "--json", "-", "--svg", dir.file("g.svg")});
  LONGS_EQUAL_TEXT(0, r.exit_code, r.err.c_str());
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const std::string file = j["map"]["file"];
  CHECK_TRUE_TEXT(file.find("m\\xFF\\xFE.pgm") != std::string::npos, file.c_str());
}

TEST(Outputs, OutputNameThatIsNotUtf8) {
  const cli_result r = run_cli(args({"--json", dir.file("g\xff.json")}));
  LONGS_EQUAL_TEXT(0, r.exit_code, r.err.c_str());
  CHECK(is_json_graph(host_test::read_all(dir.file("g\xff.json"))));
}

// Inputs that never end or never start: refused at once, nothing read.
TEST(Outputs, EndlessInputsAreRefused) {
  check_refused(run_cli({"/dev/zero", "--robot-radius", "2"}, 20), "/dev/zero: is a character device");
  dir.write("z.yaml", host_test::yaml_text("/dev/zero"));
  check_refused(run_cli({dir.file("z.yaml"), "--robot-radius", "2"}, 20), "is a character device");
  const std::string fifo = dir.file("in.pgm");
  CHECK(mkfifo(fifo.c_str(), 0600) == 0);
  check_refused(run_cli({fifo, "--robot-radius", "2"}, 20), "is a FIFO");
  const std::string yaml_fifo = dir.file("in.yaml");
  CHECK(mkfifo(yaml_fifo.c_str(), 0600) == 0);
  check_refused(run_cli({yaml_fifo, "--robot-radius", "2"}, 20), "is a FIFO");
}

// An allocation the memory budget let through and the system refused: one line, exit 1, no
// abort. Address space is limited under the shell; the sanitizers reserve terabytes of it.
TEST(Outputs, FailedAllocationIsOneLine) {
#if defined(__SANITIZE_ADDRESS__)
  TEST_EXIT;
#endif
  const std::string big = dir.write("big.pgm", big_map_pgm());
  const cli_result r =
      run_cli({big, "--robot-radius", "2", "--max-memory", "64G", "--json", dir.file("g.json")}, 60,
              "ulimit -v 60000");
  check_refused(r, "big.pgm: out of memory");
  CHECK((dir.files() == std::vector<std::string>{"big.pgm", "map.pgm"}));
}

// Whether the process holds a file open in `folder` (its output's temporary file, which has no
// name there: /proc shows it as "FOLDER/#INODE (deleted)").
bool holds_file_in(pid_t pid, const std::string& folder) {
  const std::string fds = "/proc/" + std::to_string(pid) + "/fd";
  bool found = false;
  if (DIR* d = opendir(fds.c_str())) {
    while (dirent* e = readdir(d)) {
      char target[4096];
      const ssize_t n = readlink((fds + "/" + e->d_name).c_str(), target, sizeof target - 1);
      if (n <= 0) continue;
      target[n] = '\0';
      found = found || std::string(target).compare(0, folder.size() + 1, folder + "/") == 0;
    }
    closedir(d);
  }
  return found;
}

// Starts a run on a large map (busy long enough), waits until its output file is open, ends it
// with `sig`, and checks that nothing but the inputs (or, had it finished, the whole output)
// is left in the folder.
void check_signal_leaves_no_temporary(scratch_dir& dir, int sig) {
  const std::string big = dir.write("big.pgm", big_map_pgm());
  const pid_t pid = fork();
  if (pid == 0) {
    if (!freopen("/dev/null", "w", stderr)) _exit(125);  // an input redirection, not an output option
    execl(TOPOGRID_BINARY, TOPOGRID_BINARY, big.c_str(), "--robot-radius", "2", "--json",
          dir.file("g.json").c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  bool open_seen = false;
  for (int i = 0; i < 2000 && !open_seen; ++i) {
    open_seen = holds_file_in(pid, dir.path());
    if (!open_seen) usleep(5000);
  }
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  CHECK(open_seen);
  if (WIFSIGNALED(status)) LONGS_EQUAL(sig, WTERMSIG(status));
  CHECK((dir.files() == std::vector<std::string>{"big.pgm", "map.pgm"}) ||
        (dir.files() == std::vector<std::string>{"big.pgm", "g.json", "map.pgm"}));  // finished first
}

TEST(Outputs, SignalLeavesNoTemporaryFile) {
  check_signal_leaves_no_temporary(dir, SIGTERM);
}

// SIGKILL cannot be caught: the output's temporary file has no name until it is complete.
TEST(Outputs, KillLeavesNoTemporaryFile) {
  check_signal_leaves_no_temporary(dir, SIGKILL);
}

TEST_GROUP(MemoryBudget) {
  scratch_dir dir;
};

// The estimate is checked on the header: one byte under it is refused before the raster is
// read; exactly at it, the graph pools have no room to grow and the graph is truncated with a
// warning; with room, the run is whole.
TEST(MemoryBudget, JustUnderAndOverTheLimit) {
  const std::string map = dir.write("pillars.pgm", pillar_room_pgm());
  uint64_t need = 0;
  const topogrid_host::result<topogrid_host::occupancy_map> m =
      topogrid_host::read_map(map, [&](const topogrid_host::image_header& h) {
        topogrid_host::cli_options o;
        o.json_path = "x";
        need = h.decode_bytes + topogrid_host::run_memory_bytes(h.width, h.height, o);
        return std::string();
      });
  CHECK(m.ok() && need > 0);
  auto run = [&](uint64_t limit) {
    return run_cli(
        {map, "--robot-radius", "1", "--json", dir.file("g.json"), "--max-memory", std::to_string(limit)});
  };
  check_refused(run(need - 1), "more than --max-memory");
  CHECK((dir.files() == std::vector<std::string>{"pillars.pgm"}));
  const cli_result at = run(need);
  LONGS_EQUAL_TEXT(0, at.exit_code, at.err.c_str());
  CHECK_TRUE_TEXT(at.err.find("graph truncated: its pools reached --max-memory") != std::string::npos,
                  at.err.c_str());
  const nlohmann::json truncated = nlohmann::json::parse(host_test::read_all(dir.file("g.json")));
  STRCMP_EQUAL("truncated", truncated["status"].get<std::string>().c_str());
  const cli_result room = run(need + (uint64_t(64) << 20));
  LONGS_EQUAL_TEXT(0, room.exit_code, room.err.c_str());
  CHECK(room.err.find("truncated") == std::string::npos);
  const nlohmann::json whole = nlohmann::json::parse(host_test::read_all(dir.file("g.json")));
  STRCMP_EQUAL("ok", whole["status"].get<std::string>().c_str());
  CHECK(whole["vertices"].size() > truncated["vertices"].size());
  CHECK(whole["vertices"].size() > 1000);
}

// Pillars 6 px apart: a cluster of vertex pixels at every crossing, more than the first pools
// hold (2 x (edge pixels / 8 + 1024)), so the pools must grow for the graph to be whole.
TEST(MemoryBudget, PoolsGrowToTheGraph) {
  using namespace topogrid_host;
  const result<occupancy_map> m = read_map(dir.write("pillars.pgm", pillar_room_pgm()));
  result<cli_options> o = parse_cli({"pillars.pgm", "--robot-radius", "1"});
  CHECK(m.ok() && o.ok());
  const result<pipeline_output> r = run_pipeline(m.value, o.value);
  CHECK_TRUE_TEXT(r.ok(), r.error.c_str());
  CHECK_FALSE(r.value.truncated);
  const uint32_t first_capacity = 2 * (r.value.ws.edges() / 8 + 1024);
  CHECK_TRUE_TEXT(
      r.value.graph.vertex_pixels_used > first_capacity,
      (std::to_string(r.value.graph.vertex_pixels_used) + " vs " + std::to_string(first_capacity)).c_str());
}

TEST(MemoryBudget, MalformedSizeIsRefused) {
  for (const char* bad : {"", "12X", "0", "1.5G", "99999999999999999999", "-1", " 5", "0x10"}) {
    const cli_result r = run_cli({"m.pgm", "--robot-radius", "1", "--max-memory", bad});
    LONGS_EQUAL_TEXT(2, r.exit_code, bad);
    CHECK_TRUE_TEXT(r.err.find("--max-memory") != std::string::npos, r.err.c_str());
  }
}

TEST_GROUP(AbsurdNumbers) {
  scratch_dir dir;
  std::string yaml(const std::string& resolution, const std::string& origin = "[0.0, 0.0, 0.0]") {
    dir.write("map.pgm", host_test::read_all(bundled("tb3_world.pgm")));
    return dir.write("m.yaml", host_test::yaml_text("map.pgm", "", resolution, origin));
  }
};

TEST(AbsurdNumbers, OriginFarOutside) {
  const std::string tb3 = bundled("tb3_world.yaml");
  check_refused(run_cli({tb3, "--robot-radius", "0.15", "--origin", "1e300,10"}),
                "origin (1e+300, 10) is outside");
  check_refused(run_cli({tb3, "--robot-radius", "0.15", "--origin", "-9223372036854775809,0"}), "is outside");
  check_refused(run_cli({tb3, "--robot-radius", "0.15", "--origin-world", "-1e308,-1e308"}),
                "--origin-world (-1e+308, -1e+308) m is outside the map");
}

TEST(AbsurdNumbers, NumbersThatAreNotPlainDecimals) {
  const std::string tb3 = bundled("tb3_world.yaml");
  for (const char* bad : {"0x10", "inf", "nan", " 5", "5 ", "1e999", "+", "1e", "1_0"}) {
    const cli_result r = run_cli({tb3, "--robot-radius", bad});
    LONGS_EQUAL_TEXT(2, r.exit_code, bad);
    CHECK_TRUE_TEXT(r.err.find("is not a number") != std::string::npos, r.err.c_str());
  }
}

TEST(AbsurdNumbers, YamlResolutionOutOfRangeIsBlamedOnTheYaml) {
  for (const char* res : {"1e306", "1e300", "1e-300", "0.0000001"}) {
    const std::string y = yaml(res);
    check_refused(run_cli({y, "--robot-radius", "0.15"}), "m.yaml: 'resolution'");
  }
  check_refused(run_cli({yaml("1e4", "[1e300, 0, 0]"), "--robot-radius", "0.15"}), "'origin' x");
  check_refused(run_cli({yaml("0x10"), "--robot-radius", "0.15"}), "'resolution' is not a number");
  check_refused(run_cli({yaml("0.05", "[.inf, 0, 0]"), "--robot-radius", "0.15"}),
                "'origin' x is not a number");
}

TEST(AbsurdNumbers, DuplicateYamlKey) {
  dir.write("map.pgm", host_test::read_all(bundled("tb3_world.pgm")));
  const std::string y = dir.write("m.yaml", host_test::yaml_text("map.pgm", "resolution: 0.1\n"));
  check_refused(run_cli({y, "--robot-radius", "0.15"}), "duplicate key 'resolution'");
}
