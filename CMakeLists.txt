cmake_minimum_required(VERSION 3.20)
project(topogrid VERSION 0.3.0 LANGUAGES C CXX)

# topogrid: occupancy grid -> vector distance map -> skeleton -> graph.
# The same tree builds the host tools and tests (preset `host`, `host-debug`) and the
# bare-metal firmware images (presets `cortex-m0plus`, `cortex-m4`, `cortex-m7`, `rv32`).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

get_directory_property(topogrid_has_parent PARENT_DIRECTORY)
if(topogrid_has_parent)
  set(topogrid_is_top OFF)
else()
  set(topogrid_is_top ON)
endif()

option(TOPOGRID_BUILD_TESTS "Build the tests" ${topogrid_is_top})
option(TOPOGRID_BUILD_HOST "Build the host port (command line, map readers)" ${topogrid_is_top})
option(TOPOGRID_SANITIZE "Build everything with ASan and UBSan" OFF)
option(TOPOGRID_INSTALL "Install rules and package files (find_package, pkg-config)" ${topogrid_is_top})
option(TOPOGRID_BUILD_EXAMPLES "Build the examples in examples/" ${topogrid_is_top})
option(TOPOGRID_BUILD_PYTHON "Build the Python package's extension (python/, needs pybind11)" OFF)

if(CMAKE_CROSSCOMPILING)
  set(TOPOGRID_BUILD_HOST OFF)
endif()

if(TOPOGRID_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# The rules of core/ (docs/design.md, "Rules of the core"): warnings as errors, no exceptions, no RTTI.
add_library(topogrid_rules INTERFACE)
target_compile_options(topogrid_rules INTERFACE
  -Wall -Wextra -Wconversion -Wshadow -Werror -fno-exceptions -fno-rtti
  $<$<COMPILE_LANGUAGE:CXX>:-fno-threadsafe-statics>)

# The Python extension is a shared object: the static libraries it links must be PIC.
if(TOPOGRID_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# The variant levels this build holds (options TOPOGRID_SIMD, TOPOGRID_PORTABLE), for the core
# and the tests that hold the variants to the specifications.
include(cmake/topogrid_variants.cmake)
# The graph module's optional features (TOPOGRID_GRAPH_*), each ON unless a small part needs it out.
include(cmake/topogrid_graph_features.cmake)
add_subdirectory(core)
# Preset wasm (toolchains/wasm.cmake): the web page's module and its tests (web/, docs/web.md);
# no board port, host tools or examples exist for emscripten.
if(EMSCRIPTEN AND EXISTS ${PROJECT_SOURCE_DIR}/web/CMakeLists.txt)
  if(TOPOGRID_BUILD_TESTS)
    enable_testing()
  endif()
  add_subdirectory(web)
  return()
endif()
# The port API for this build (port/CMakeLists.txt: stdout on a host, the board when cross).
add_subdirectory(port)
if(TOPOGRID_BUILD_HOST AND EXISTS ${PROJECT_SOURCE_DIR}/port/host/CMakeLists.txt)
  add_subdirectory(port/host)
endif()
if(TARGET topogrid_host AND NOT TARGET topogrid::host)
  add_library(topogrid::host ALIAS topogrid_host)
endif()
if(TOPOGRID_BUILD_PYTHON AND TOPOGRID_BUILD_HOST)
  add_subdirectory(python)
endif()
include(cmake/topogrid_kit.cmake)
if(TOPOGRID_INSTALL)
  include(cmake/topogrid_install.cmake)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/hls/CMakeLists.txt AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(hls)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

if(TOPOGRID_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# After the tests: the examples register their runs with ctest when tests are on.
if(TOPOGRID_BUILD_EXAMPLES AND EXISTS ${PROJECT_SOURCE_DIR}/examples/CMakeLists.txt)
  add_subdirectory(examples)
endif()
