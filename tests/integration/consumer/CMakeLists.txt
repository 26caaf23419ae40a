# A project that uses topogrid the two CMake ways a user would:
#   cmake -S . -B b -DTOPOGRID_SOURCE_DIR=/path/to/topogrid     (add_subdirectory)
#   cmake -S . -B b -DCMAKE_PREFIX_PATH=/path/to/prefix         (find_package, installed)
cmake_minimum_required(VERSION 3.20)
project(topogrid_consumer LANGUAGES C CXX)

if(TOPOGRID_SOURCE_DIR)
  add_subdirectory(${TOPOGRID_SOURCE_DIR} topogrid EXCLUDE_FROM_ALL)
else()
  find_package(topogrid 0.2 REQUIRED)
endif()

add_executable(consumer_cpp consumer.cpp)
target_compile_features(consumer_cpp PRIVATE cxx_std_17)
target_link_libraries(consumer_cpp PRIVATE topogrid::graph)

add_executable(consumer_c consumer.c)
set_target_properties(consumer_c PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(consumer_c PRIVATE -Wall -Wextra -Werror -pedantic)
target_link_libraries(consumer_c PRIVATE topogrid::c)
