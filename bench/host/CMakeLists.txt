# Host benchmarks: per-step times of the pipeline (no asserted times: this is not a test).
add_executable(bench_steps bench_steps.cpp)
target_include_directories(bench_steps PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(bench_steps PRIVATE TOPOGRID_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
target_link_libraries(bench_steps PRIVATE topogrid_core)
if(TARGET topogrid_graph)
  target_link_libraries(bench_steps PRIVATE topogrid_graph)
  target_compile_definitions(bench_steps PRIVATE TOPOGRID_BENCH_GRAPH=1)
endif()
