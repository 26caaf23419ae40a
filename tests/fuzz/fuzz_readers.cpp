// Fuzz target: the host map readers (port/host) on arbitrary bytes. The readers take paths,
// so each input is written to a file in a private temporary folder first.
//
// Input: the first byte picks the reader, the rest is the file:
//   0 PGM (read_pgm, read_image, read_plain_image_map)   1 PNG (the same three, .png)
//   2 map_server YAML (read_yaml_map), beside a valid 3 x 2 image.pgm it may name
//   3 raw OccupancyGrid (two size bytes, then the cells)  4 raw log-odds (two size bytes, a
//     type byte, then the cells)
//   5 paths and file kinds: a kind byte (an ordinary file, a symlink or a hard link to it, a
//     FIFO, a folder, a missing file, a symlink to /dev/zero, a dangling symlink), an extension
//     byte (.pgm .png .yaml none), a byte for "named by a YAML", a name length and the name's
//     bytes (any but '/' and NUL: not UTF-8, newlines, spaces), then the file's bytes
// Checks: no crash, no sanitizer report, no exception out of a reader, no wait (a FIFO or a
// device is refused before it is read); a success is consistent (sizes within the documented
// limits, as many cells as width x height, OccupancyGrid values -1 or 0..100, samples within
// maxval); a failure says why; a link reads as the file it names.
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>

#include <dirent.h>
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "fuzz_support.h"
#include "topogrid_host/image.h"
#include "topogrid_host/map.h"

namespace {

using namespace topogrid_host;

// The scratch folder's path for remove_work_dir, which runs at exit, when a std::string may be
// gone already.
char g_work_dir[32];

// A run leaves nothing in /tmp: the folder and what the cases left in it go when the process
// ends (libFuzzer's end of run and the replay's both exit normally).
void remove_work_dir() {
  if (DIR* d = opendir(g_work_dir)) {
    while (const dirent* e = readdir(d)) {
      if (std::strcmp(e->d_name, ".") != 0 && std::strcmp(e->d_name, "..") != 0)
        unlink((std::string(g_work_dir) + "/" + e->d_name).c_str());
    }
    closedir(d);
  }
  rmdir(g_work_dir);
}

const std::string& work_dir() {
  static const std::string dir = [] {
    char tmpl[] = "/tmp/topogrid-fuzz-XXXXXX";
    const char* d = mkdtemp(tmpl);
    FUZZ_CHECK(d != nullptr);
    std::snprintf(g_work_dir, sizeof g_work_dir, "%s", d);
    std::atexit(remove_work_dir);
    std::string s(d);
    // The image a fuzzed YAML may name: P5, 3 x 2, one free, one occupied, one unknown pixel per row.
    std::FILE* f = std::fopen((s + "/image.pgm").c_str(), "wb");
    FUZZ_CHECK(f != nullptr);
    std::fputs("P5\n3 2\n255\n\xfe\x00\xcd\xfe\x00\xcd", f);
    std::fclose(f);
    return s;
  }();
  return dir;
}

std::string write_input(const char* name, const uint8_t* data, size_t size) {
  const std::string path = work_dir() + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  FUZZ_CHECK(f != nullptr);
  if (size) FUZZ_CHECK(std::fwrite(data, 1, size, f) == size);
  std::fclose(f);
  return path;
}

void check_image(const result<image>& r) {
  if (!r.ok()) return;
  const image& im = r.value;
  FUZZ_CHECK(check_image_size(im.width, im.height).empty());
  FUZZ_CHECK(im.channels >= 1 && im.channels <= 4);
  FUZZ_CHECK(im.maxval >= 1 && im.maxval <= 65535);
  FUZZ_CHECK(im.samples.size() == size_t(im.width) * size_t(im.height) * size_t(im.channels));
  for (uint16_t s : im.samples) FUZZ_CHECK(s <= im.maxval);
}

void check_map(const result<occupancy_map>& r) {
  if (!r.ok()) return;
  const occupancy_map& m = r.value;
  FUZZ_CHECK(check_image_size(m.width, m.height).empty());
  FUZZ_CHECK(m.cells.size() == size_t(m.width) * size_t(m.height));
  for (int8_t v : m.cells) FUZZ_CHECK(v == -1 || (v >= 0 && v <= 100));
  if (m.resolution) FUZZ_CHECK(*m.resolution > 0);
}

void read_picture(const char* name, const uint8_t* data, size_t size, bool png) {
  const std::string path = write_input(name, data, size);
  const result<image> direct = png ? read_png(path) : read_pgm(path);
  check_image(direct);
  const result<image> dispatched = read_image(path);
  check_image(dispatched);
  FUZZ_CHECK(direct.ok() == dispatched.ok());
  if (direct.ok()) FUZZ_CHECK(direct.value.samples == dispatched.value.samples);
  const result<occupancy_map> as_map = read_plain_image_map(path);
  check_map(as_map);
  FUZZ_CHECK(as_map.ok() == direct.ok());
}

bool mentions(const result<occupancy_map>& r, const char* problem) {
  return !r.ok() && r.error.find(problem) != std::string::npos;
}

void paths_and_kinds(const uint8_t* data, size_t size) {
  topogrid_fuzz::byte_reader in(data, size);
  const uint8_t kind = in.u8() % 8, ext = in.u8() % 4;
  const bool via_yaml = in.u8() & 1;
  const size_t name_length = in.u8() % 64;
  std::string name = "n";  // never empty, never "." or ".."
  for (size_t i = 0; i < name_length && in.rest_size() > 0; ++i) {
    char c = static_cast<char>(in.u8());
    // A YAML names its image by text: keep that name to bytes a plain YAML scalar holds as is.
    if (c == '/' || c == '\0' || (via_yaml && (c < 0x21 || c > 0x7e || c == '"' || c == '\\' || c == '#')))
      c = '_';
    name += c;
  }
  static const char* const extensions[] = {".pgm", ".png", ".yaml", ""};
  name += extensions[ext];
  const std::string file = work_dir() + "/kind-" + name, real = work_dir() + "/real" + extensions[ext];
  const std::string bytes(reinterpret_cast<const char*>(in.rest()), in.rest_size());
  write_input(("real" + std::string(extensions[ext])).c_str(), in.rest(), in.rest_size());
  unlink(file.c_str());
  rmdir(file.c_str());
  bool readable = true;
  const char* problem = nullptr;
  switch (kind) {
    case 0:
      write_input(("kind-" + name).c_str(), in.rest(), in.rest_size());
      break;
    case 1:
      FUZZ_CHECK(symlink(real.c_str(), file.c_str()) == 0);
      break;
    case 2:
      FUZZ_CHECK(link(real.c_str(), file.c_str()) == 0);
      break;
    case 3:
      FUZZ_CHECK(mkfifo(file.c_str(), 0600) == 0);
      readable = false;
      problem = "is a FIFO";
      break;
    case 4:
      FUZZ_CHECK(mkdir(file.c_str(), 0700) == 0);
      readable = false;
      problem = "is a directory";
      break;
    case 5:
      readable = false;
      problem = "no such file";
      break;
    case 6:
      FUZZ_CHECK(symlink("/dev/zero", file.c_str()) == 0);
      readable = false;
      problem = "is a character device";
      break;
    default:
      FUZZ_CHECK(symlink((work_dir() + "/missing").c_str(), file.c_str()) == 0);
      readable = false;
      problem = "no such file";
      break;
  }
  // Named by a YAML: as the image (the YAML's own name is ordinary).
  std::string path = file;
  if (via_yaml) {
    const std::string yaml = "image: \"" + file + "\"\nresolution: 0.05\norigin: [0, 0, 0]\n";
    path = write_input("paths.yaml", reinterpret_cast<const uint8_t*>(yaml.data()), yaml.size());
  }
  const result<occupancy_map> m = read_map(path);
  check_map(m);
  if (!m.ok()) FUZZ_CHECK(m.error.compare(0, path.size() + 2, path + ": ") == 0);
  if (problem) FUZZ_CHECK(mentions(m, problem));
  if (readable && !via_yaml) {
    // A link reads exactly as the file it names.
    const result<occupancy_map> direct = read_map(real);
    FUZZ_CHECK(direct.ok() == m.ok());
    if (m.ok()) FUZZ_CHECK(direct.value.cells == m.value.cells);
  }
  unlink(file.c_str());
  rmdir(file.c_str());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const uint8_t kind = data[0] % 6;
  ++data;
  --size;
  switch (kind) {
    case 0:
      read_picture("input.pgm", data, size, false);
      break;
    case 1:
      read_picture("input.png", data, size, true);
      break;
    case 2: {
      // A YAML naming other files of the machine could make the reader wait on a device
      // (/dev/zero): keep the fuzzed paths inside the work folder.
      const std::string text(reinterpret_cast<const char*>(data), size);
      if (text.find('/') != std::string::npos || text.find("..") != std::string::npos) return 0;
      const result<occupancy_map> m = read_yaml_map(write_input("map.yaml", data, size));
      check_map(m);
      if (m.ok()) FUZZ_CHECK(m.value.resolution.has_value());
      break;
    }
    case 3:
    case 4: {
      if (size < 3) return 0;
      const int32_t w = data[0] % 64, h = data[1] % 64;  // 0 too: must be refused
      const std::string path = write_input("grid.raw", data + 3, size - 3);
      if (kind == 3) {
        const result<occupancy_map> m =
            read_raw_occupancy_grid(path, w, h, data[2] & 1 ? row_order::top_down : row_order::bottom_up);
        check_map(m);
        if (m.ok())
          FUZZ_CHECK(m.value.width == w && m.value.height == h && size - 3 == size_t(w) * size_t(h));
      } else {
        const log_odds_type t = data[2] & 1 ? log_odds_type::int16 : log_odds_type::int8;
        const result<log_odds_map> m =
            read_raw_log_odds(path, w, h, t, data[2] & 2 ? row_order::bottom_up : row_order::top_down);
        if (m.ok()) {
          FUZZ_CHECK(m.value.width == w && m.value.height == h);
          FUZZ_CHECK(m.value.cells.size() == size_t(w) * size_t(h));
          FUZZ_CHECK(size - 3 == size_t(w) * size_t(h) * (t == log_odds_type::int16 ? 2u : 1u));
        } else {
          FUZZ_CHECK(!m.error.empty());
        }
      }
      break;
    }
    case 5:
      paths_and_kinds(data, size);
      break;
  }
  return 0;
}
