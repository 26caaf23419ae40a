# Host benchmarks (no asserted times: this is not a test). run-host-bench.sh drives them.
#   bench_steps   per-step times of the pipeline on one grid (CSV rows)
#   bench_memory  memory bandwidth of this machine, for the roofline estimate
add_executable(bench_steps bench_steps.cpp bench_grids.cpp)
target_include_directories(bench_steps PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(bench_steps PRIVATE TOPOGRID_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
target_link_libraries(bench_steps PRIVATE topogrid_core topogrid_core_internal topogrid_host)
if(TARGET topogrid_graph)
  target_link_libraries(bench_steps PRIVATE topogrid_graph)
  target_compile_definitions(bench_steps PRIVATE TOPOGRID_BENCH_GRAPH=1)
endif()

add_executable(bench_memory bench_memory.cpp)

foreach(t bench_steps bench_memory)
  target_compile_options(${t} PRIVATE -Wall -Wextra -Wshadow -Wconversion)
endforeach()
