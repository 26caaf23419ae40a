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

# WebAssembly SIMD (128-bit; Chrome 91, Firefox 89, Safari 16.4 and later): the core's SSE2
# paths compile to it through emscripten's <emmintrin.h>, which on real-4000 halves step 4's time
# against the plain loops (docs/benchmarks.md). TOPOGRID_SIMD=OFF takes the plain loops, as
# elsewhere; the wasm tests check whichever was built against the host. Sign extension and
# non-trapping float-to-int conversions (every browser with SIMD has them) spare the code their
# emulation (docs/benchmarks.md, "The web page").
set(CMAKE_C_FLAGS_INIT "-msimd128 -msse2 -msign-ext -mnontrapping-fptoint")
set(CMAKE_CXX_FLAGS_INIT "-msimd128 -msse2 -msign-ext -mnontrapping-fptoint")
