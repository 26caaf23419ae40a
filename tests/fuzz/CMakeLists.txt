# The fuzz targets built with the project's compiler and a replay main (replay_main.cpp), so
# that the committed regression inputs and the seed corpora cut from the maps run under ctest
# (and under ASan + UBSan in host-debug). The libFuzzer builds themselves are made by
# run-fuzz.sh with clang++, outside CMake: see that script.
find_package(Python3 COMPONENTS Interpreter)

function(topogrid_fuzz_replay name)
  add_executable(fuzz_replay_${name} replay_main.cpp fuzz_${name}.cpp)
  target_compile_options(fuzz_replay_${name} PRIVATE -Wall -Wextra -Wshadow -Werror)
  target_link_libraries(fuzz_replay_${name} PRIVATE ${ARGN})
  # git keeps no empty folder: a target without committed regressions replays its seeds only.
  set(inputs "")
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    set(inputs "'${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}'")
  endif()
  if(Python3_FOUND)
    set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
    add_test(NAME fuzz_replay_${name}
             COMMAND bash -c "'${Python3_EXECUTABLE}' '${CMAKE_CURRENT_SOURCE_DIR}/make-seeds.py' '${seeds}-${name}' >/dev/null && '$<TARGET_FILE:fuzz_replay_${name}>' ${inputs} '${seeds}-${name}/${name}'")
  elseif(inputs)
    add_test(NAME fuzz_replay_${name} COMMAND fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
endfunction()

topogrid_fuzz_replay(core topogrid_core)
if(TARGET topogrid_graph)
  topogrid_fuzz_replay(graph topogrid_graph topogrid_core_internal)
  target_include_directories(fuzz_replay_graph PRIVATE ${PROJECT_SOURCE_DIR}/tests/graph ${PROJECT_SOURCE_DIR}/tests/support)
endif()
if(TARGET topogrid_host)
  topogrid_fuzz_replay(readers topogrid_host)
  target_include_directories(fuzz_replay_readers PRIVATE ${PROJECT_SOURCE_DIR}/port/host/src)
endif()
