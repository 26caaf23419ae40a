# Tests of the wasm preset (docs/web.md):
#  - wasm32 as one more bit-exact target: the target tests' firmware (tests/target/
#    firmware_main.cpp, the same embedded crops and pools) built with emscripten and run under
#    node; its per-pixel hashes and graph lines must equal the same source built for the host;
#  - the page in headless chromium (browser_test.mjs): its JSON against the command line's.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(TOPOGRID_HOST_CXX NAMES g++ c++ REQUIRED)

set(target_dir ${PROJECT_SOURCE_DIR}/tests/target)
set(maps ${PROJECT_SOURCE_DIR}/tests/data/maps)  # the browser test's
# The host references: the specifications alone, as the boards' (tests/target).
include(${PROJECT_SOURCE_DIR}/cmake/topogrid_host_reference.cmake)
set(core_sources ${topogrid_reference_core_sources})
set(graph_sources ${topogrid_reference_graph_sources})
# emscripten 3.1.6's loader takes node 18+'s fetch for a URL fetcher and fails on a path.
set(node_run ${TOPOGRID_NODE} --no-experimental-fetch)

include(${target_dir}/firmware_images.cmake)

# wasm_firmware(<name> MODE ... CASES ...): one image of firmware_images.cmake for node (its
# RAM and stack budgets are the boards' link limits: none here).
function(wasm_firmware name)
  cmake_parse_arguments(img "" "MODE;MAX_W;MAX_H;POOLS;RAM_BUDGET;STACK_SIZE" "CASES" ${ARGN})
  topogrid_firmware_maps(${name}_wasm gen ${img_CASES})
  set(defs TOPOGRID_FW_MAX_W=${img_MAX_W} TOPOGRID_FW_MAX_H=${img_MAX_H} TOPOGRID_FW_GRAPH=1
           "TOPOGRID_FW_POOLS=${img_POOLS}")
  if(img_MODE STREQUAL "int8")
    list(APPEND defs TOPOGRID_FW_INT8=1)
  endif()

  set(fw wasm_fw_${name})
  add_executable(${fw} ${target_dir}/firmware_main.cpp ${PROJECT_SOURCE_DIR}/port/stdio/port_stdio.cpp ${gen})
  set_target_properties(${fw} PROPERTIES SUFFIX .js)
  target_include_directories(${fw} PRIVATE ${target_dir} ${PROJECT_SOURCE_DIR}/port/include)
  target_compile_definitions(${fw} PRIVATE ${defs})
  target_compile_options(${fw} PRIVATE $<TARGET_PROPERTY:topogrid_rules,INTERFACE_COMPILE_OPTIONS>)
  target_link_libraries(${fw} PRIVATE topogrid_graph topogrid_core)
  target_link_options(${fw} PRIVATE -sENVIRONMENT=node -sEXIT_RUNTIME=1 -sTOTAL_STACK=1MB)

  set(host ${CMAKE_CURRENT_BINARY_DIR}/host_${name})
  set(expected ${CMAKE_CURRENT_BINARY_DIR}/${name}.expected)
  list(TRANSFORM defs PREPEND -D OUTPUT_VARIABLE host_defs)
  add_custom_command(OUTPUT ${expected}
    COMMAND ${TOPOGRID_HOST_CXX} -std=c++17 -O2 -Wall -Wextra -Werror ${host_defs} -I${target_dir}
            -I${PROJECT_SOURCE_DIR}/core/skeleton/include -I${PROJECT_SOURCE_DIR}/core/graph/include
            ${topogrid_reference_core_flags}
            -I${PROJECT_SOURCE_DIR}/port/include ${target_dir}/firmware_main.cpp
            ${PROJECT_SOURCE_DIR}/port/stdio/port_stdio.cpp ${gen} ${core_sources} ${graph_sources} -o ${host}
    COMMAND ${host} > ${expected}
    DEPENDS ${target_dir}/firmware_main.cpp ${target_dir}/firmware_case.h ${gen} ${core_sources} ${graph_sources}
    COMMENT "Building and running the host reference of ${name}")
  add_custom_target(${name}_wasm_reference ALL DEPENDS ${expected})
  add_test(NAME wasm.${name}
    COMMAND sh ${target_dir}/run_and_compare.sh ${expected} 300 ${CMAKE_CURRENT_BINARY_DIR}/${name}.node.log
            ${node_run} $<TARGET_FILE:${fw}>)
  set_tests_properties(wasm.${name} PROPERTIES TIMEOUT 400 LABELS wasm)
endfunction()

topogrid_firmware_images(wasm_firmware)

# The page in headless chromium, against the host's command line (built by the host preset:
# tests/run-tests.sh wasm builds it first).
set(TOPOGRID_WEB_CLI ${PROJECT_SOURCE_DIR}/build/host/bin/topogrid CACHE FILEPATH
    "the host's topogrid, the reference of the browser test")
add_test(NAME wasm.browser
  COMMAND ${TOPOGRID_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs --site ${CMAKE_BINARY_DIR}/site
          --cli ${TOPOGRID_WEB_CLI} --maps ${maps} --npm ${npm_dir})
set_tests_properties(wasm.browser PROPERTIES TIMEOUT 300 LABELS "wasm;browser")

# std::to_chars for double (web/src/to_chars_double.h) against the host's libstdc++.
add_executable(wasm_to_chars_compare to_chars_compare.cpp)
set_target_properties(wasm_to_chars_compare PROPERTIES SUFFIX .js)
target_compile_options(wasm_to_chars_compare PRIVATE -include ${PROJECT_SOURCE_DIR}/web/src/to_chars_double.h)
target_link_options(wasm_to_chars_compare PRIVATE -sENVIRONMENT=node -sEXIT_RUNTIME=1)
set(to_chars_expected ${CMAKE_CURRENT_BINARY_DIR}/to_chars.expected)
add_custom_command(OUTPUT ${to_chars_expected}
  COMMAND ${TOPOGRID_HOST_CXX} -std=c++17 -O2 ${CMAKE_CURRENT_SOURCE_DIR}/to_chars_compare.cpp
          -o ${CMAKE_CURRENT_BINARY_DIR}/host_to_chars_compare
  COMMAND ${CMAKE_CURRENT_BINARY_DIR}/host_to_chars_compare > ${to_chars_expected}
  DEPENDS to_chars_compare.cpp
  COMMENT "Formatting the host's std::to_chars reference")
add_custom_target(to_chars_reference ALL DEPENDS ${to_chars_expected})
add_test(NAME wasm.to_chars
  COMMAND sh -c "\"$0\" --no-experimental-fetch \"$1\" > \"$2\" && cmp \"$2\" \"$3\" && wc -l < \"$2\""
          ${TOPOGRID_NODE} $<TARGET_FILE:wasm_to_chars_compare> ${CMAKE_CURRENT_BINARY_DIR}/to_chars.wasm.txt
          ${to_chars_expected})
set_tests_properties(wasm.to_chars PROPERTIES TIMEOUT 120 LABELS wasm)
