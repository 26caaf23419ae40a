# The web page (preset wasm, docs/web.md): the core, the graph module and the host's run and
# writers (those that need no third-party library but header-only CLI11) as one WebAssembly
# module with its JavaScript loader, and the static site around it in build/wasm/site/.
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

# Debian's CLI11 is header-only, under /usr/include/CLI; emscripten's sysroot must not see the
# rest of /usr/include (glibc's headers), so the parser's folder is offered alone.
set(cli11_dir ${CMAKE_CURRENT_BINARY_DIR}/cli11)
if(NOT EXISTS ${cli11_dir}/CLI)
  if(NOT EXISTS /usr/include/CLI/CLI.hpp)
    message(FATAL_ERROR "web/: CLI11's headers are missing (toolchains/install-deps.sh base: libcli11-dev)")
  endif()
  file(MAKE_DIRECTORY ${cli11_dir})
  file(CREATE_LINK /usr/include/CLI ${cli11_dir}/CLI SYMBOLIC)
endif()

# core/capi adds libgcc to the graph module of every cross build (for Arm's 64-bit division
# helpers); emscripten has none and needs none (compiler-rt is linked by default).
get_target_property(graph_links topogrid_graph INTERFACE_LINK_LIBRARIES)
if(graph_links)
  list(REMOVE_ITEM graph_links gcc)
  set_target_properties(topogrid_graph PROPERTIES INTERFACE_LINK_LIBRARIES "${graph_links}")
endif()

set(host_src ${PROJECT_SOURCE_DIR}/port/host/src)
add_executable(topogrid_web
  src/topogrid_web.cpp
  ${host_src}/cli_options.cpp
  ${host_src}/numbers.cpp
  ${host_src}/big_buffer.cpp
  ${host_src}/file_bytes.cpp
  ${host_src}/pgm.cpp
  ${host_src}/occupancy.cpp
  ${host_src}/pipeline.cpp
  ${host_src}/graph_json.cpp
  ${host_src}/graph_formats.cpp
  ${host_src}/run_notes.cpp)
target_include_directories(topogrid_web PRIVATE ${PROJECT_SOURCE_DIR}/port/host/include)
target_include_directories(topogrid_web SYSTEM PRIVATE ${cli11_dir})
target_link_libraries(topogrid_web PRIVATE topogrid_graph topogrid_core)
target_compile_definitions(topogrid_web PRIVATE TOPOGRID_VERSION="${PROJECT_VERSION}")
# The host code reports errors by exceptions (the core has none): WebAssembly's own.
# Ahead of every file: std::to_chars for double, which emscripten's libc++ lacks (src/
# to_chars_double.h); its <cmath> also gives numbers.cpp the std::isfinite that glibc's
# <math.h> declares and emscripten's does not.
target_compile_options(topogrid_web PRIVATE -Wall -Wextra -Wshadow -Werror -fwasm-exceptions
  -include ${CMAKE_CURRENT_SOURCE_DIR}/src/to_chars_double.h)
set(web_exports _malloc _free)
string(REPLACE ";" "," web_exports "${web_exports}")
target_link_options(topogrid_web PRIVATE -fwasm-exceptions
  -sMODULARIZE=1 -sEXPORT_NAME=createTopogrid -sENVIRONMENT=web,worker,node
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=64MB -sMAXIMUM_MEMORY=4GB -sTOTAL_STACK=1MB
  -sEXPORTED_FUNCTIONS=${web_exports} -sEXPORTED_RUNTIME_METHODS=FS,UTF8ToString,stringToUTF8,lengthBytesUTF8)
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
add_custom_target(topogrid_site ALL DEPENDS ${site_outputs} ${site}/js-yaml.min.js topogrid_web)

if(TOPOGRID_BUILD_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/web/CMakeLists.txt)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/web ${CMAKE_BINARY_DIR}/tests/web)
endif()
