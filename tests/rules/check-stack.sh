#!/usr/bin/env bash
# The stack bound of the core and the graph module on Cortex-M4: builds topogrid_core and
# topogrid_graph with the cortex-m4 toolchain file and the preset's build type (MinSizeRel),
# adding -fcallgraph-info=su, whose .ci files hold each function's frame (the .su figure) and
# its call sites. stack_depth.py then sums the frames along the deepest call chain under
# extract_skeleton and build_graph and fails on a chain over BOUND, a frame that is not static,
# recursion, or a call whose depth is unknown.
#
#   tests/rules/check-stack.sh [BUILD_DIR] [BOUND]     exit 0 ok, 1 over the bound, 77 no toolchain
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build/stack-m4}
bound=${2:-512}
command -v arm-none-eabi-g++ >/dev/null || { echo "arm-none-eabi-g++ not found: skipped"; exit 77; }

# No compiler launcher: a ccache hit (CMAKE_CXX_COMPILER_LAUNCHER in the environment) writes no
# .ci files.
cmake -S "$root" -B "$build" -DCMAKE_TOOLCHAIN_FILE="$root/toolchains/cortex-m4.cmake" \
  -DCMAKE_C_COMPILER_LAUNCHER= -DCMAKE_CXX_COMPILER_LAUNCHER= \
  -DCMAKE_BUILD_TYPE=MinSizeRel -DCMAKE_CXX_FLAGS_MINSIZEREL="-Os -DNDEBUG -fcallgraph-info=su" \
  -DTOPOGRID_BUILD_TESTS=OFF >"$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
targets=(topogrid_core)
[[ -f $root/core/graph/CMakeLists.txt ]] && targets+=(topogrid_graph)
cmake --build "$build" --target "${targets[@]}" -j2 >"$build.build.log" 2>&1 || { tail -n 30 "$build.build.log"; exit 1; }

mapfile -t files < <(find "$build/core" -name '*.ci' | sort)
[[ ${#files[@]} -gt 0 ]] || { echo "no .ci files under $build/core"; exit 1; }
exec python3 "$here/stack_depth.py" "$bound" \
  "topogrid::status topogrid::extract_skeleton,topogrid::status topogrid::build_graph" "${files[@]}"
