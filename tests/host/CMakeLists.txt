# Host port tests: map readers, bad inputs, coordinates, the command line (the built binary),
# and end to end on the bundled maps (and the GPL maps in ../shared/maps, read in place).
add_executable(host_tests
  main.cpp
  test_map_readers.cpp
  test_bad_inputs.cpp
  test_coordinates.cpp
  test_cli.cpp
  test_end_to_end.cpp
  test_outputs.cpp
  test_default_origin.cpp
  test_settings.cpp
  test_route.cpp)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
target_include_directories(host_tests PRIVATE ${PROJECT_SOURCE_DIR}/port/host/src)  # number_text.h
target_link_libraries(host_tests PRIVATE topogrid_cli ZLIB::ZLIB nlohmann_json::nlohmann_json PkgConfig::CPPUTEST)
target_compile_definitions(host_tests PRIVATE
  TOPOGRID_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data"
  TOPOGRID_SHARED_MAPS_DIR="${PROJECT_SOURCE_DIR}/../shared/maps"
  TOPOGRID_GOLDEN_FILE="${CMAKE_CURRENT_SOURCE_DIR}/golden_summary.tsv"
  TOPOGRID_BINARY="$<TARGET_FILE:topogrid>")
add_dependencies(host_tests topogrid)
add_test(NAME host_tests COMMAND host_tests -v)
# The golden summary with step 4's SSE2 baseline path (tests/core/CMakeLists.txt says why).
add_test(NAME host_tests.vedm_baseline COMMAND host_tests -v -g EndToEnd)
set_tests_properties(host_tests.vedm_baseline PROPERTIES ENVIRONMENT TOPOGRID_VEDM_BASELINE=1)
# The Nav2 route GeoJSON against the Route Server loader's rules, the distance map and the
# graph's connectivity, on every bundled map and on synthetic curved corridors (docs/ros.md).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME host_tests.nav2_route
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/nav2_route_check.py $<TARGET_FILE:topogrid>)
endif()
