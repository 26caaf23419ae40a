// Every bad input gives one error line that starts with the file's name; none crashes.
#include <sys/stat.h>
#include <zlib.h>

#include "host_fixture.h"
#include "topogrid_host/image.h"
#include "topogrid_host/map.h"

// CppUTest last: its leak-checking macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace topogrid_host;
using host_test::scratch_dir;

namespace {

// The error must be one line, name `file` first, and mention `problem`.
void check_error(const std::string& error, const std::string& file, const std::string& problem) {
  CHECK_FALSE(error.empty());
  CHECK_TRUE_TEXT(error.compare(0, file.size() + 2, file + ": ") == 0, error.c_str());
  CHECK_TRUE_TEXT(error.find(problem) != std::string::npos, error.c_str());
  CHECK(error.find('\n') == std::string::npos);
}

void put_be32(std::string& s, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) s += static_cast<char>((v >> shift) & 0xFF);
}

// A PNG chunk with its CRC.
std::string chunk(const char* type, const std::string& data) {
  std::string body = std::string(type, 4) + data;
  std::string out;
  put_be32(out, static_cast<uint32_t>(data.size()));
  out += body;
  put_be32(out, static_cast<uint32_t>(
                    crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
  return out;
}

// A PNG whose header claims w x h (8-bit grey) followed by an empty IDAT: only the header matters.
std::string png_claiming(uint32_t w, uint32_t h) {
  std::string ihdr;
  put_be32(ihdr, w);
  put_be32(ihdr, h);
  ihdr += std::string("\x08\x00\x00\x00\x00", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", "") + chunk("IEND", "");
}

}  // namespace

TEST_GROUP(BadInputs) {
  scratch_dir dir;
  std::string good_png() {
    const std::string p = dir.file("good.png");
    std::vector<uint8_t> grey(64 * 64);
    for (size_t i = 0; i < grey.size(); ++i) grey[i] = static_cast<uint8_t>(i * 7);
    CHECK(write_png_grey(p, 64, 64, grey).empty());
    return p;
  }
};

TEST(BadInputs, MissingFile) {
  const std::string p = dir.file("nothing.yaml");
  check_error(read_map(p).error, p, "no such file");
}

TEST(BadInputs, YamlNamingAMissingImage) {
  const std::string y = dir.write("m.yaml", host_test::yaml_text("gone.pgm"));
  const std::string e = read_map(y).error;
  check_error(e, y, "gone.pgm: no such file");
}

TEST(BadInputs, MalformedYaml) {
  const std::string y = dir.write("m.yaml", "image: [unclosed\nresolution: 0.05\n");
  check_error(read_map(y).error, y, "malformed YAML");
}

TEST(BadInputs, YamlWithoutResolution) {
  const std::string y = dir.write("m.yaml", "image: m.pgm\norigin: [0, 0, 0]\n");
  check_error(read_map(y).error, y, "missing 'resolution'");
}

TEST(BadInputs, YamlNonNumericResolution) {
  const std::string y = dir.write("m.yaml", host_test::yaml_text("m.pgm", "", "fine"));
  check_error(read_map(y).error, y, "'resolution' is not a number");
}

TEST(BadInputs, YamlNegativeResolution) {
  const std::string y = dir.write("m.yaml", host_test::yaml_text("m.pgm", "", "-0.05"));
  check_error(read_map(y).error, y, "'resolution' must be positive");
}

TEST(BadInputs, YamlOriginWithTwoNumbers) {
  const std::string y = dir.write("m.yaml", host_test::yaml_text("m.pgm", "", "0.05", "[1.0, 2.0]"));
  check_error(read_map(y).error, y, "'origin' must be [x, y, yaw]");
}

TEST(BadInputs, YamlNonNumericThreshold) {
  const std::string y = dir.write("m.yaml", host_test::yaml_text("m.pgm", "occupied_thresh: high\n"));
  check_error(read_map(y).error, y, "'occupied_thresh' is not a number");
}

TEST(BadInputs, YamlUnknownMode) {
  const std::string y = dir.write("m.yaml", host_test::yaml_text("m.pgm", "mode: fuzzy\n"));
  check_error(read_map(y).error, y, "unknown mode 'fuzzy'");
}

TEST(BadInputs, TruncatedPgm) {
  std::string bytes = host_test::pgm_bytes(10, 10, std::vector<unsigned char>(100, 254));
  bytes.resize(bytes.size() - 1);
  const std::string p = dir.write("t.pgm", bytes);
  check_error(read_map(p).error, p, "truncated PGM");
}

TEST(BadInputs, MalformedPgmHeader) {
  const std::string p = dir.write("h.pgm", "P5\n10 ten\n255\n");
  check_error(read_map(p).error, p, "malformed PGM header");
}

TEST(BadInputs, NotAPgm) {
  const std::string p = dir.write("x.pgm", "GIF89a");
  check_error(read_map(p).error, p, "not a PGM file");
}

TEST(BadInputs, PgmSideOverTheLimit) {
  const std::string p = dir.write("big.pgm", "P5\n40000 1\n255\n");
  check_error(read_map(p).error, p, "over the limit (side > 32767)");
}

TEST(BadInputs, PgmPixelCountOverTheLimit) {
  const std::string p = dir.write("big.pgm", "P5\n20000 20000\n255\n");
  check_error(read_map(p).error, p, "more than 2^28 pixels");
}

TEST(BadInputs, PgmSampleAboveMaxval) {
  const std::string p = dir.write("s.pgm", host_test::pgm_bytes(2, 1, {3, 200}, 100));
  check_error(read_map(p).error, p, "above maxval");
}

TEST(BadInputs, TruncatedPng) {
  std::string bytes = host_test::read_all(good_png());
  bytes.resize(bytes.size() / 2);
  const std::string p = dir.write("t.png", bytes);
  check_error(read_map(p).error, p, "malformed PNG");
}

TEST(BadInputs, MalformedPng) {
  std::string bytes = host_test::read_all(good_png());
  for (size_t i = 40; i < bytes.size(); ++i)
    bytes[i] = static_cast<char>(bytes[i] ^ 0x5A);  // corrupt after IHDR
  const std::string p = dir.write("m.png", bytes);
  check_error(read_map(p).error, p, "malformed PNG");
}

TEST(BadInputs, NotAPng) {
  const std::string p = dir.write("x.png", "not a png at all");
  check_error(read_map(p).error, p, "not a PNG file");
}

TEST(BadInputs, PngSideOverTheLimit) {
  const std::string p = dir.write("big.png", png_claiming(40000, 1));
  check_error(read_map(p).error, p, "over the limit (side > 32767)");
}

TEST(BadInputs, PngPixelCountOverTheLimit) {
  const std::string p = dir.write("big.png", png_claiming(20000, 20000));
  check_error(read_map(p).error, p, "more than 2^28 pixels");
}

// Within the limits, but more than the file can hold: refused before the raster is allocated
// (16000 x 16000 x 8 bytes would be 2 GiB from a file of 60 bytes).
TEST(BadInputs, PngClaimingMoreThanItsFileCanHold) {
  const std::string p = dir.write("bomb.png", png_claiming(16000, 16000));
  check_error(read_map(p).error, p, "too small a file for the size its header claims");
}

TEST(BadInputs, PlainPgmClaimingMoreSamplesThanItsFileHolds) {
  const std::string p = dir.write("p2.pgm", "P2\n16000 16000\n255\n0 1 2\n");
  check_error(read_map(p).error, p, "truncated PGM pixel data");
}

TEST(BadInputs, RawGridOfTheWrongSize) {
  const std::string p = dir.write("g.bin", std::string(5, '\0'));
  check_error(read_raw_occupancy_grid(p, 2, 2).error, p, "a 2x2 grid needs 4");
}

TEST(BadInputs, RawGridValueOutOfRange) {
  const std::string p = dir.write("g.bin", std::string("\x00\x65", 2));  // 101
  check_error(read_raw_occupancy_grid(p, 2, 1).error, p, "cell value 101");
}

TEST(BadInputs, DirectoryInsteadOfAFile) {
  check_error(read_map(dir.path()).error, dir.path(), "is a directory");
}

// Inputs that are not ordinary files are refused before a byte is read: a device never ends, a
// FIFO without a writer never starts.
TEST(BadInputs, DeviceAsMapOrImage) {
  check_error(read_map("/dev/zero").error, "/dev/zero", "is a character device, not an ordinary file");
  const std::string y = dir.write("m.yaml", host_test::yaml_text("/dev/urandom"));
  check_error(read_map(y).error, y, "/dev/urandom: is a character device");
  check_error(read_raw_occupancy_grid("/dev/zero", 2, 2).error, "/dev/zero", "is a character device");
}

TEST(BadInputs, FifoAsMapOrYaml) {
  const std::string fifo = dir.file("f.pgm");
  CHECK(mkfifo(fifo.c_str(), 0600) == 0);
  check_error(read_map(fifo).error, fifo, "is a FIFO (pipe), not an ordinary file");
  const std::string yaml_fifo = dir.file("f.yaml");
  CHECK(mkfifo(yaml_fifo.c_str(), 0600) == 0);
  check_error(read_map(yaml_fifo).error, yaml_fifo, "is a FIFO");
}

TEST(BadInputs, YamlOverTheSizeCap) {
  std::string text = host_test::yaml_text("m.pgm");
  text += "# " + std::string(max_yaml_bytes, 'x') + "\n";
  const std::string y = dir.write("big.yaml", text);
  check_error(read_map(y).error, y, "more than a map_server YAML needs");
}

TEST(BadInputs, PgmMagicRunningIntoItsWidth) {
  const std::string p = dir.write("p.pgm", "P540 40 255\n" + std::string(40 * 255, '\xfe'));
  check_error(read_map(p).error, p, "malformed PGM header");
}

TEST(BadInputs, PgmHeaderOfEndlessComments) {
  std::string bytes = "P5\n";
  for (int i = 0; i < 2000; ++i) bytes += "# a comment line that goes on and on\n";
  const std::string p = dir.write("c.pgm", bytes + "2 2\n255\n\xfe\xfe\xfe\xfe");
  check_error(read_map(p).error, p, "PGM header longer than 64 KiB");
}

// A big file whose header announces a small image: only the announced bytes are decoded, the
// rest (netpbm allows more images after the first) is ignored.
TEST(BadInputs, PgmWithTrailingBytesReadsOnlyItsRaster) {
  const std::string p =
      dir.write("t.pgm", host_test::pgm_bytes(2, 1, {254, 0}) + std::string(size_t(1) << 20, '\x01'));
  const result<occupancy_map> m = read_map(p);
  CHECK_TRUE_TEXT(m.ok(), m.error.c_str());
  CHECK((m.value.cells == std::vector<int8_t>{0, 100}));
}

TEST(BadInputs, InputsAreRecordedForSameFileChecks) {
  const std::string img = dir.write("m.pgm", host_test::pgm_bytes(2, 1, {254, 0}));
  const std::string y = dir.write("m.yaml", host_test::yaml_text("m.pgm"));
  const result<occupancy_map> m = read_map(y);
  CHECK_TRUE_TEXT(m.ok(), m.error.c_str());
  LONGS_EQUAL(2, m.value.sources.size());
  struct stat st;
  CHECK(stat(img.c_str(), &st) == 0);
  CHECK(m.value.sources[1].inode == static_cast<uint64_t>(st.st_ino));
  CHECK(stat(y.c_str(), &st) == 0);
  CHECK(m.value.sources[0].inode == static_cast<uint64_t>(st.st_ino));
}
