#include <fstream>
#include <string>

#include "topogrid_host/map.h"

#include <CppUTest/CommandLineTestRunner.h>

int main(int argc, char** argv) {
  // yaml-cpp and the iostreams allocate some static state on first use and keep it; do that
  // first use here, so CppUTest's per-test leak check sees only what a test itself leaks.
  (void)topogrid_host::read_map(std::string(TOPOGRID_TEST_DATA_DIR) + "/maps/tb3_world.yaml");
  std::ifstream warm(std::string(TOPOGRID_TEST_DATA_DIR) + "/maps/tb3_world.yaml");
  std::string line;
  std::getline(warm, line);
  return CommandLineTestRunner::RunAllTests(argc, argv);
}
