# The host port: map readers (map_server YAML, PGM, PNG, raw grids), the atomic file writer,
# and the `topogrid` command. Host code: the C++ standard library and Debian's libraries.
find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 2 REQUIRED CONFIG)  # Debian's libcli11-dev: the option parser
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo fontconfig)  # libcairo2-dev: the pictures, PNG and SVG

add_library(topogrid_host STATIC
  src/file_bytes.cpp
  src/numbers.cpp
  src/big_buffer.cpp
  src/atomic_file.cpp
  src/pgm.cpp
  src/png.cpp
  src/occupancy.cpp
  src/map_files.cpp)
target_include_directories(topogrid_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(topogrid_host PUBLIC PNG::PNG topogrid_core PRIVATE yaml-cpp)
target_compile_options(topogrid_host PRIVATE -Wall -Wextra -Wshadow -Werror)

# The Nav2 route graph and its GeoJSON: the core and the graph module only (no yaml, png or
# cairo), so the web page's WebAssembly build can compile these two files as they are (docs/ros.md).
add_library(topogrid_route STATIC src/route_graph.cpp src/route_geojson.cpp)
target_include_directories(topogrid_route PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(topogrid_route PUBLIC topogrid_core topogrid_graph)
target_compile_options(topogrid_route PRIVATE -Wall -Wextra -Wshadow -Werror)

# The command: steps 1-5 from the core, 6-10 from the graph module (core/graph).
add_library(topogrid_cli STATIC
  src/settings.cpp
  src/cli_options.cpp
  src/pipeline.cpp
  src/default_origin.cpp
  src/workspace_ahead.cpp
  src/graph_pools.cpp
  src/memory_budget.cpp
  src/machine_memory.cpp
  src/graph_json.cpp
  src/run_notes.cpp
  src/graph_formats.cpp
  src/route_output.cpp
  src/pictures.cpp)
find_package(Threads REQUIRED)  # workspace_ahead.h
target_link_libraries(topogrid_cli PUBLIC topogrid_host topogrid_core topogrid_graph topogrid_route Threads::Threads
  PRIVATE CLI11::CLI11 PkgConfig::CAIRO topogrid_core_internal)
# The version from project(VERSION), the one source of it (cmake/version.h.in).
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in ${PROJECT_BINARY_DIR}/generated/topogrid/version.h @ONLY)
target_include_directories(topogrid_cli PUBLIC ${PROJECT_BINARY_DIR}/generated)
target_compile_options(topogrid_cli PRIVATE -Wall -Wextra -Wshadow -Werror)

add_executable(topogrid src/main.cpp)
target_link_libraries(topogrid PRIVATE topogrid_cli)
target_compile_options(topogrid PRIVATE -Wall -Wextra -Wshadow -Werror)
