# The web page (preset wasm, docs/web.md): the core, the graph module and the host's run and
# writers (the files of port/host that need no third-party library) as one WebAssembly module
# with its JavaScript loader, and the static site around it in build/wasm/site/. The host code
# is built for size (-Os; the module's size is measured in docs/benchmarks.md), the core and
# the graph module as every Release build.
find_program(TOPOGRID_NPM npm REQUIRED)
find_program(TOPOGRID_NODE NAMES node nodejs REQUIRED)

# The page's JavaScript packages (js-yaml; playwright-core for the browser test), pinned by
# web/package-lock.json, installed by `npm ci` into the build folder.
set(npm_dir ${CMAKE_CURRENT_BINARY_DIR}/npm)
set(npm_stamp ${npm_dir}/node_modules/.package-lock.json)
add_custom_command(OUTPUT ${npm_stamp}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${npm_dir}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${npm_dir}
  COMMAND ${TOPOGRID_NPM} ci --prefix ${npm_dir} --no-audit --no-fund --loglevel=error
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "npm ci (web/package-lock.json)")
add_custom_target(topogrid_web_npm DEPENDS ${npm_stamp})

# core/capi adds libgcc to the graph module of every cross build (for Arm's 64-bit division
# helpers); emscripten has none and needs none (compiler-rt is linked by default).
get_target_property(graph_links topogrid_graph INTERFACE_LINK_LIBRARIES)
if(graph_links)
  list(REMOVE_ITEM graph_links gcc)
  set_target_properties(topogrid_graph PROPERTIES INTERFACE_LINK_LIBRARIES "${graph_links}")
endif()

set(host_src ${PROJECT_SOURCE_DIR}/port/host/src)
# Not linked: file_bytes.cpp (src/page_file.cpp reads the page's bytes instead) and
# machine_memory.cpp (src/topogrid_web.cpp has the heap's own), whose system calls would bring
# emscripten's file system into the loader.
add_executable(topogrid_web
  src/topogrid_web.cpp
  src/page_file.cpp
  ${host_src}/numbers.cpp
  ${host_src}/big_buffer.cpp
  ${host_src}/pgm.cpp
  ${host_src}/occupancy.cpp
  ${host_src}/pipeline.cpp
  ${host_src}/settings.cpp
  ${host_src}/default_origin.cpp
  ${host_src}/graph_pools.cpp
  ${host_src}/memory_budget.cpp
  ${host_src}/workspace_ahead.cpp
  ${host_src}/graph_json.cpp
  ${host_src}/graph_formats.cpp
  ${host_src}/route_graph.cpp
  ${host_src}/route_geojson.cpp
  ${host_src}/route_output.cpp
  ${host_src}/run_notes.cpp)
target_include_directories(topogrid_web PRIVATE ${PROJECT_SOURCE_DIR}/port/host/include)
target_link_libraries(topogrid_web PRIVATE topogrid_graph topogrid_core topogrid_core_internal)
target_compile_definitions(topogrid_web PRIVATE TOPOGRID_VERSION="${PROJECT_VERSION}")
# The host code reports errors by exceptions (the core has none): WebAssembly's own.
# Ahead of every file: std::to_chars for double, which emscripten's libc++ lacks (src/
# to_chars_double.h); its <cmath> also gives numbers.cpp the std::isfinite that glibc's
# <math.h> declares and emscripten's does not.
target_compile_options(topogrid_web PRIVATE -Os -Wall -Wextra -Wshadow -Werror -fwasm-exceptions
  -include ${CMAKE_CURRENT_SOURCE_DIR}/src/to_chars_double.h)
# The binding's per-pixel layer runs on every cell of the map: built for speed.
set_source_files_properties(src/topogrid_web.cpp PROPERTIES COMPILE_OPTIONS -O2)
set(web_exports _malloc _free)
string(REPLACE ";" "," web_exports "${web_exports}")
target_link_options(topogrid_web PRIVATE -fwasm-exceptions
  -sMODULARIZE=1 -sEXPORT_NAME=createTopogrid -sENVIRONMENT=web,worker,node
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=64MB -sMAXIMUM_MEMORY=4GB -sTOTAL_STACK=1MB
  -sEXPORTED_FUNCTIONS=${web_exports} -sEXPORTED_RUNTIME_METHODS=UTF8ToString,stringToUTF8,lengthBytesUTF8)
set_target_properties(topogrid_web PROPERTIES OUTPUT_NAME topogrid SUFFIX .js
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/site)

# The static site: the page, its scripts and js-yaml beside the module.
set(site ${CMAKE_BINARY_DIR}/site)
file(GLOB site_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/site/*)
set(site_outputs)
foreach(f ${site_files})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${site}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${site}/${name} DEPENDS ${f})
  list(APPEND site_outputs ${site}/${name})
endforeach()
set(js_yaml ${npm_dir}/node_modules/js-yaml/dist/js-yaml.min.js)
add_custom_command(OUTPUT ${site}/js-yaml.min.js
  COMMAND ${CMAKE_COMMAND} -E copy ${js_yaml} ${site}/js-yaml.min.js
  DEPENDS ${npm_stamp})
# The example behind the page's "Open the example" button: the AWS small house (MIT-0,
# tests/data/maps/ATTRIBUTION.md).
foreach(name aws_small_house.yaml aws_small_house.pgm)
  add_custom_command(OUTPUT ${site}/examples/${name}
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/tests/data/maps/${name} ${site}/examples/${name}
    DEPENDS ${PROJECT_SOURCE_DIR}/tests/data/maps/${name})
  list(APPEND site_outputs ${site}/examples/${name})
endforeach()
add_custom_target(topogrid_site ALL DEPENDS ${site_outputs} ${site}/js-yaml.min.js topogrid_web)

if(TOPOGRID_BUILD_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/web/CMakeLists.txt)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/web ${CMAKE_BINARY_DIR}/tests/web)
endif()
