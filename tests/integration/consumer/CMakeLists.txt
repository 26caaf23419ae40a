# A project that uses topogrid the three CMake ways a user would:
#   cmake -S . -B b -DTOPOGRID_SOURCE_DIR=/path/to/topogrid     (add_subdirectory)
#   cmake -S . -B b -DCMAKE_PREFIX_PATH=/path/to/prefix         (find_package, installed)
#   cmake -S . -B b -Dtopogrid_DIR=/path/to/build               (find_package, build tree)
# CONSUMER_MAP (a map_server YAML) adds the host component and a program that reads the map;
# CONSUMER_EXTRA_COMPONENT asks for one more component (the test of an unknown one).
cmake_minimum_required(VERSION 3.20)
project(topogrid_consumer LANGUAGES C CXX)

if(TOPOGRID_SOURCE_DIR)
  add_subdirectory(${TOPOGRID_SOURCE_DIR} topogrid EXCLUDE_FROM_ALL)
else()
  set(components core graph c port)
  if(CONSUMER_MAP)
    list(APPEND components host)
  endif()
  find_package(topogrid 0.3 REQUIRED COMPONENTS ${components} ${CONSUMER_EXTRA_COMPONENT})
endif()

add_executable(consumer_cpp consumer.cpp)
target_compile_features(consumer_cpp PRIVATE cxx_std_17)
target_link_libraries(consumer_cpp PRIVATE topogrid::graph)

add_executable(consumer_c consumer.c)
set_target_properties(consumer_c PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(consumer_c PRIVATE -Wall -Wextra -Werror -pedantic)
target_link_libraries(consumer_c PRIVATE topogrid::c)

# Firmware code (the C example) on the host through the port API: topogrid::port is stdout.
add_executable(consumer_example_c ${CMAKE_CURRENT_SOURCE_DIR}/../../../examples/c/main.c)
set_target_properties(consumer_example_c PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_link_libraries(consumer_example_c PRIVATE topogrid::c topogrid::port)

if(CONSUMER_MAP)
  add_executable(consumer_host consumer_host.cpp)
  target_compile_features(consumer_host PRIVATE cxx_std_17)
  target_compile_definitions(consumer_host PRIVATE "CONSUMER_MAP=\"${CONSUMER_MAP}\"")
  target_link_libraries(consumer_host PRIVATE topogrid::host)
endif()
