# WebAssembly (wasm32) through Debian's emscripten 3.1.6 (toolchains/install-deps.sh wasm): the
# core, the graph module and the host's writers as one module for the web page (web/,
# docs/web.md), and the target tests' firmware run under node (tests/web/).
set(TOPOGRID_TARGET wasm)
set(TOPOGRID_EMSCRIPTEN_ROOT /usr/share/emscripten CACHE PATH "emscripten's folder (Debian's package)")
include(${TOPOGRID_EMSCRIPTEN_ROOT}/cmake/Modules/Platform/Emscripten.cmake)

# emcc's JavaScript passes require Debian's node-acorn (/usr/share/nodejs), which a node that
# is not Debian's own (NodeSource's, for one) does not search: the link steps get NODE_PATH.
set(TOPOGRID_NODE_PATH /usr/share/nodejs)
set(ENV{NODE_PATH} ${TOPOGRID_NODE_PATH})
set(CMAKE_C_LINKER_LAUNCHER ${CMAKE_COMMAND} -E env NODE_PATH=${TOPOGRID_NODE_PATH})
set(CMAKE_CXX_LINKER_LAUNCHER ${CMAKE_COMMAND} -E env NODE_PATH=${TOPOGRID_NODE_PATH})
