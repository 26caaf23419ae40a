// Map readers: every mode, negate, thresholds exactly at the boundary, PGM variants, PNG
// (grey, RGB, alpha), PNG and PGM of the same map, raw grids.

#include "host_fixture.h"
#include "topogrid_host/image.h"
#include "topogrid_host/map.h"

// CppUTest last: its leak-checking macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace topogrid_host;
using host_test::scratch_dir;

namespace {

std::vector<int8_t> cells_of(const result<occupancy_map>& m) {
  if (!m.ok()) FAIL(m.error.c_str());
  return m.value.cells;
}

}  // namespace

TEST_GROUP(MapReaders) {
  scratch_dir dir;
  // A one-row map of the given greys, read through a YAML with `extra` lines.
  std::vector<int8_t> yaml_row(const std::vector<unsigned char>& greys, const std::string& extra) {
    dir.write("row.pgm", host_test::pgm_bytes(static_cast<int>(greys.size()), 1, greys));
    return cells_of(read_yaml_map(dir.write("row.yaml", host_test::yaml_text("row.pgm", extra))));
  }
};

TEST(MapReaders, TrinaryWithMapSaverGreys) {
  // map_saver's 0 / 205 / 254 with 0.65 / 0.196: 205 gives occ = 50/255 = 0.196078 > 0.196,
  // so it is unknown, not free.
  const std::vector<int8_t> c = yaml_row({0, 205, 254, 100}, "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const std::vector<int8_t> want = {100, -1, 0, -1};
  CHECK(c == want);
}

TEST(MapReaders, FreeThreshQuarterReads205AsFree) {
  const std::vector<int8_t> c = yaml_row({205}, "occupied_thresh: 0.65\nfree_thresh: 0.25\n");
  LONGS_EQUAL(0, c[0]);
}

TEST(MapReaders, NegateReversesBlackAndWhite) {
  const std::vector<int8_t> plain = yaml_row({0, 254}, "negate: 0\n");
  const std::vector<int8_t> neg = yaml_row({0, 254}, "negate: 1\n");
  const std::vector<int8_t> neg_bool = yaml_row({0, 254}, "negate: true\n");
  CHECK((plain == std::vector<int8_t>{100, 0}));
  CHECK((neg == std::vector<int8_t>{0, 100}));
  CHECK(neg == neg_bool);
}

TEST(MapReaders, ThresholdsExactlyAtTheBoundaryAreUnknown) {
  // 0.6 * 255 = 153 and 0.2 * 255 = 51 exactly. Grey 102 has occ = 153/255 (not above 0.6),
  // grey 101 has 154/255 (above); grey 204 has 51/255 (not below 0.2), grey 205 50/255.
  const std::vector<int8_t> c = yaml_row({102, 101, 204, 205}, "occupied_thresh: 0.6\nfree_thresh: 0.2\n");
  const std::vector<int8_t> want = {-1, 100, -1, 0};
  CHECK(c == want);
}

TEST(MapReaders, ScaleModeMapsBetweenThresholdsLinearly) {
  // Grey 153: occ = 0.4, halfway between 0.2 and 0.6 -> 50. Grey 0 -> 100, 255 -> 0.
  const std::vector<int8_t> c =
      yaml_row({153, 0, 255, 180}, "mode: scale\noccupied_thresh: 0.6\nfree_thresh: 0.2\n");
  LONGS_EQUAL(50, c[0]);
  LONGS_EQUAL(100, c[1]);
  LONGS_EQUAL(0, c[2]);
  // Grey 180: occ = 75/255 = 0.2941 -> rint(23.53) = 24.
  LONGS_EQUAL(24, c[3]);
}

TEST(MapReaders, RawModeKeepsValuesUpTo100AndIgnoresNegate) {
  const std::vector<int8_t> c = yaml_row({0, 37, 100, 101, 255}, "mode: raw\nnegate: 1\n");
  const std::vector<int8_t> want = {0, 37, 100, -1, -1};
  CHECK(c == want);
}

TEST(MapReaders, PngAlphaJoinsTheMeanInTrinaryAndMeansUnknownInScale) {
  // Grey 254 with alpha 0: trinary shade = (3*254 + 0) / (4*255), occ = 0.253 -> unknown;
  // opaque 254 -> free. Scale: any transparency -> unknown.
  const std::string png = dir.file("alpha.png");
  const std::vector<uint8_t> grey = {254, 254, 0};
  const std::vector<uint8_t> alpha = {0, 255, 255};
  STRCMP_EQUAL("", write_png_grey(png, 3, 1, grey, &alpha).c_str());
  dir.write("tri.yaml", host_test::yaml_text("alpha.png"));
  dir.write("scale.yaml", host_test::yaml_text("alpha.png", "mode: scale\n"));
  CHECK((cells_of(read_yaml_map(dir.file("tri.yaml"))) == std::vector<int8_t>{-1, 0, 100}));
  CHECK((cells_of(read_yaml_map(dir.file("scale.yaml"))) == std::vector<int8_t>{-1, 0, 100}));
  // Alpha 128 on black: trinary mean (0+0+0+128)/4 -> occ 0.87 -> occupied; scale: unknown.
  const std::vector<uint8_t> grey2 = {0};
  const std::vector<uint8_t> alpha2 = {128};
  STRCMP_EQUAL("", write_png_grey(png, 1, 1, grey2, &alpha2).c_str());
  LONGS_EQUAL(100, cells_of(read_yaml_map(dir.file("tri.yaml")))[0]);
  LONGS_EQUAL(-1, cells_of(read_yaml_map(dir.file("scale.yaml")))[0]);
}

TEST(MapReaders, PngRgbChannelsAreAveraged) {
  const std::string png = dir.file("rgb.png");
  // (0, 255, 255): mean 170, occ 0.333 -> unknown; (254,254,254) free; (0,0,30): mean 10 -> occupied.
  const std::vector<uint8_t> rgb = {0, 255, 255, 254, 254, 254, 0, 0, 30};
  STRCMP_EQUAL("", write_png_rgb(png, 3, 1, rgb).c_str());
  CHECK((cells_of(read_plain_image_map(png)) == std::vector<int8_t>{-1, 0, 100}));
}

TEST(MapReaders, Pgm16BitAndOddMaxval) {
  // 16-bit big-endian samples: 0 occupied, 65535 free, 32768 unknown.
  std::string p16 = "P5 3 1 65535\n";
  const unsigned char s16[] = {0, 0, 0xFF, 0xFF, 0x80, 0x00};
  p16.append(reinterpret_cast<const char*>(s16), sizeof s16);
  CHECK((cells_of(read_plain_image_map(dir.write("a16.pgm", p16))) == std::vector<int8_t>{100, 0, -1}));
  // maxval 10: 10 is white (free), 0 black, 5 unknown.
  CHECK((cells_of(read_plain_image_map(dir.write("m10.pgm", host_test::pgm_bytes(3, 1, {10, 0, 5}, 10)))) ==
         std::vector<int8_t>{0, 100, -1}));
}

TEST(MapReaders, PlainAsciiPgm) {
  const std::string p2 = "P2\n# comment\n3 2\n255\n0 254 205\n254 254\n0\n";
  const result<occupancy_map> m = read_plain_image_map(dir.write("a.pgm", p2));
  CHECK((cells_of(m) == std::vector<int8_t>{100, 0, -1, 0, 0, 100}));
  LONGS_EQUAL(3, m.value.width);
  LONGS_EQUAL(2, m.value.height);
}

TEST(MapReaders, PlainImageUsesSaverDefaultsAndHasNoResolution) {
  const result<occupancy_map> m = read_map(dir.write("p.pgm", host_test::pgm_bytes(2, 1, {0, 254})));
  CHECK(m.ok());
  CHECK(!m.value.has_world());
  CHECK(m.value.interpretation.mode == map_mode::trinary);
  CHECK(!m.value.interpretation.negate);
  DOUBLES_EQUAL(0.65, m.value.interpretation.occupied_thresh, 0);
  DOUBLES_EQUAL(0.196, m.value.interpretation.free_thresh, 0);
}

TEST(MapReaders, YamlFieldsAndImageRelativeToTheYamlFolder) {
  dir.write("m.pgm", host_test::pgm_bytes(2, 2, {0, 254, 254, 0}));
  const result<occupancy_map> m =
      read_map(dir.write("m.yaml", host_test::yaml_text("m.pgm", "negate: 0\n", "0.1", "[-1.5, 2.25, 0.3]")));
  CHECK_TRUE_TEXT(m.ok(), m.error.c_str());
  DOUBLES_EQUAL(0.1, *m.value.resolution, 0);
  DOUBLES_EQUAL(-1.5, m.value.origin_x, 0);
  DOUBLES_EQUAL(2.25, m.value.origin_y, 0);
  DOUBLES_EQUAL(0.3, m.value.origin_yaw, 0);
  STRCMP_EQUAL(dir.file("m.pgm").c_str(), m.value.image_path.c_str());
  // Image row order: row 0 is the top row of the file.
  CHECK((m.value.cells == std::vector<int8_t>{100, 0, 0, 100}));
}

TEST(MapReaders, PngAndPgmOfTheSameMapGiveTheSameGrid) {
  const std::string pgm = std::string(TOPOGRID_TEST_DATA_DIR) + "/maps/tb3_world.pgm";
  const result<image> img = read_pgm(pgm);
  CHECK_TRUE_TEXT(img.ok(), img.error.c_str());
  std::vector<uint8_t> grey(img.value.samples.begin(), img.value.samples.end());
  const std::string png = dir.file("tb3_world.png");
  STRCMP_EQUAL("", write_png_grey(png, img.value.width, img.value.height, grey).c_str());
  const result<occupancy_map> a = read_plain_image_map(pgm);
  const result<occupancy_map> b = read_plain_image_map(png);
  CHECK(a.ok() && b.ok());
  LONGS_EQUAL(a.value.width, b.value.width);
  LONGS_EQUAL(a.value.height, b.value.height);
  CHECK(a.value.cells == b.value.cells);
  // And the map is not trivially uniform.
  CHECK(std::count(a.value.cells.begin(), a.value.cells.end(), 100) > 100);
  CHECK(std::count(a.value.cells.begin(), a.value.cells.end(), 0) > 100);
}

TEST(MapReaders, RawOccupancyGridIsFlippedIntoImageRows) {
  // OccupancyGrid data: row 0 is the bottom (the world origin's row).
  const std::string raw =
      std::string("\x00\x64", 2) + std::string("\xff\x32", 2);  // bottom: 0 100, top: -1 50
  const result<occupancy_map> m = read_raw_occupancy_grid(dir.write("g.bin", raw), 2, 2);
  CHECK((cells_of(m) == std::vector<int8_t>{-1, 50, 0, 100}));
  const result<occupancy_map> td = read_raw_occupancy_grid(dir.file("g.bin"), 2, 2, row_order::top_down);
  CHECK((cells_of(td) == std::vector<int8_t>{0, 100, -1, 50}));
}

TEST(MapReaders, RawLogOddsInt8AndInt16LittleEndian) {
  const result<log_odds_map> a =
      read_raw_log_odds(dir.write("l8.bin", std::string("\x80\x7f\x00", 3)), 3, 1, log_odds_type::int8);
  CHECK(a.ok());
  CHECK((a.value.cells == std::vector<int16_t>{-128, 127, 0}));
  const result<log_odds_map> b = read_raw_log_odds(
      dir.write("l16.bin", std::string("\x00\x80\xff\x7f\x34\x12", 6)), 3, 1, log_odds_type::int16);
  CHECK(b.ok());
  CHECK((b.value.cells == std::vector<int16_t>{-32768, 32767, 0x1234}));
}

// The grey 8-bit path (16 samples at a time by compares on x86 when the table is a few runs)
// against the general per-sample path, for every sample value, at several row offsets (the
// 16-sample blocks and the tail), in each mode and with negate.
TEST(MapReaders, Grey8PathEqualsTheGeneralPathForEverySample) {
  struct setting {
    map_mode mode;
    bool negate;
    double occupied, free;
  };
  const setting settings[] = {{map_mode::trinary, false, 0.65, 0.196}, {map_mode::trinary, true, 0.65, 0.196},
                              {map_mode::trinary, false, 0.9, 0.1},    {map_mode::trinary, false, 1.0, 0.0},
                              {map_mode::scale, false, 0.65, 0.196},   {map_mode::raw, false, 0.65, 0.196}};
  for (const setting& s : settings) {
    map_interpretation how;
    how.mode = s.mode;
    how.negate = s.negate;
    how.occupied_thresh = s.occupied;
    how.free_thresh = s.free;
    const occupancy_table table(1, 255, how);
    for (int shift = 0; shift < 17; ++shift) {
      const int width = 256 + shift;
      std::vector<uint8_t> grey(static_cast<size_t>(width));
      std::vector<uint16_t> wide(static_cast<size_t>(width));
      for (int x = 0; x < width; ++x) wide[static_cast<size_t>(x)] = grey[static_cast<size_t>(x)] = static_cast<uint8_t>(x + 7 * shift);
      std::vector<int8_t> fast(static_cast<size_t>(width), 55), general(static_cast<size_t>(width), 66);
      CHECK(table.convert_grey8(grey.data(), width, fast.data()));
      table.convert_row(wide.data(), width, general.data());
      CHECK(fast == general);
    }
  }
}
