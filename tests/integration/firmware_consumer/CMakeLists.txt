# A firmware project outside topogrid's tree, written as docs/integration.md tells a user:
# the target's toolchain file and the package from an installed prefix, one
# target_link_libraries line. Its program is the C++ firmware example.
#   cmake -S . -B b -DCMAKE_TOOLCHAIN_FILE=<prefix>/share/topogrid/toolchains/cortex-m4.cmake \
#         -DCMAKE_PREFIX_PATH=<prefix> -DEXAMPLES_DIR=<topogrid>/examples
# BOARD_DIR: a folder with a memory.ld of one's own, found before the prefix's (own board).
# EXTRA_COMPONENTS: more components to ask for (the test of one the prefix lacks).
cmake_minimum_required(VERSION 3.20)
project(topogrid_firmware_consumer LANGUAGES C CXX)

find_package(topogrid 0.3 REQUIRED COMPONENTS graph port ${EXTRA_COMPONENTS})

add_executable(firmware ${EXAMPLES_DIR}/firmware/main.cpp)
set_target_properties(firmware PROPERTIES SUFFIX .elf)
target_compile_features(firmware PRIVATE cxx_std_17)
target_compile_options(firmware PRIVATE -Wall -Wextra -Werror)
if(BOARD_DIR)
  target_link_options(firmware PRIVATE -L${BOARD_DIR})
endif()
target_link_libraries(firmware PRIVATE topogrid::graph topogrid::port)
