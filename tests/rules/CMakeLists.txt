# The rules tests: both sides of every documented limit (README "Limits"), and the stack bound
# of the core and graph functions on Cortex-M4 (check-stack.sh, skipped when arm-none-eabi-g++
# is missing).
add_executable(rules_tests main.cpp test_limits.cpp)
target_include_directories(rules_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(rules_tests PRIVATE topogrid_core topogrid_core_internal PkgConfig::CPPUTEST)
add_test(NAME rules_tests COMMAND rules_tests -v)

# Builds the core and the graph module for Cortex-M4 in its own directory (a nested CMake
# run of the cross toolchain) and checks the worst call chain's stack against 768 bytes (the
# graph module's deepest chain, under step 9, is 764 bytes at 0.2.0: little headroom, so more
# inlining there shows up here first).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME stack_bound_cortex_m4
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-stack.sh ${CMAKE_CURRENT_BINARY_DIR}/stack-m4 768)
  set_tests_properties(stack_bound_cortex_m4 PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
